#include "acquire/camera_model.h"

#include <random>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <glm/glm.hpp>

#include "engine/camera.h"
#include "retarget/scene/input_error.h"

namespace crowd::acquire {
namespace {

// Where the renderer puts a world point: clip space by its matrices, then the viewport (pixel
// centres at +0.5, OpenCV's pixel (0, 0) at the centre of the top-left pixel).
glm::dvec2 rendered_pixel(const retarget::CameraSpec& camera, int width, int height, glm::vec3 world) {
  const auto m = engine::camera_matrices(camera, static_cast<float>(width) / static_cast<float>(height));
  const glm::vec4 clip = m.view_projection * glm::vec4(world, 1.0f);
  const glm::dvec2 ndc(clip.x / clip.w, clip.y / clip.w);
  return {(ndc.x + 1.0) * 0.5 * width - 0.5, (ndc.y + 1.0) * 0.5 * height - 0.5};
}

TEST(PinholeCamera, ProjectsWhereTheRendererDraws) {
  std::mt19937 random(11);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  for (int trial = 0; trial < 20; ++trial) {
    retarget::CameraSpec camera;
    camera.position = glm::vec3(3.0f * u(random), 1.5f + u(random), 4.0f + u(random));
    camera.target = glm::vec3(u(random), 1.0f + 0.5f * u(random), u(random));
    camera.fov_y = 0.5f + 0.4f * u(random);
    const int width = 640 + 200 * trial % 600, height = 360 + 50 * trial % 300;
    const PinholeCamera pinhole = from_scene_camera(camera, width, height);
    for (int p = 0; p < 20; ++p) {
      const glm::vec3 world = camera.target + glm::vec3(u(random), u(random), u(random)) * 0.5f;
      const auto mine = pinhole.project(glm::dvec3(world));
      ASSERT_TRUE(mine);
      const glm::dvec2 theirs = rendered_pixel(camera, width, height, world);
      EXPECT_NEAR(mine->x, theirs.x, 0.02) << "trial " << trial;
      EXPECT_NEAR(mine->y, theirs.y, 0.02) << "trial " << trial;
    }
  }
}

TEST(PinholeCamera, APixelGoesBackOntoThePlaneItShows) {
  retarget::CameraSpec camera;
  camera.position = {0.3f, 1.4f, 1.5f};
  camera.target = {0.2f, 1.3f, 0.0f};
  const PinholeCamera pinhole = from_scene_camera(camera, 1280, 720);
  const glm::dvec3 normal = glm::normalize(glm::dvec3(0.1, 0.2, 1.0));
  const glm::dvec3 on_plane(0.1, 1.2, 0.05);
  for (const glm::dvec3 offset : {glm::dvec3(0.0), glm::dvec3(0.2, -0.1, 0.0), glm::dvec3(-0.3, 0.25, 0.0)}) {
    // A point of the plane: move within it.
    const glm::dvec3 tangent = glm::normalize(glm::cross(normal, glm::dvec3(0.0, 1.0, 0.0)));
    const glm::dvec3 bitangent = glm::cross(normal, tangent);
    const glm::dvec3 point = on_plane + offset.x * tangent + offset.y * bitangent;
    const auto pixel = pinhole.project(point);
    ASSERT_TRUE(pixel);
    const auto back = pinhole.on_plane(*pixel, on_plane, normal);
    ASSERT_TRUE(back);
    EXPECT_NEAR(glm::distance(*back, point), 0.0, 1e-9);
  }
  // A plane seen edge-on, and one behind the camera, give nothing.
  EXPECT_FALSE(pinhole.on_plane({640.0, 360.0}, pinhole.position, glm::dvec3(pinhole.world_to_camera[0][0], pinhole.world_to_camera[1][0], pinhole.world_to_camera[2][0])));
  EXPECT_FALSE(pinhole.on_plane({640.0, 360.0}, glm::dvec3(0.0, 0.0, 5.0), glm::dvec3(0.0, 0.0, 1.0)));
  EXPECT_FALSE(pinhole.project(glm::dvec3(0.3, 1.4, 3.0)));
}

TEST(PinholeCamera, TheImageCentreLooksAtTheTarget) {
  retarget::CameraSpec camera;
  camera.position = {1.0f, 2.0f, 3.0f};
  camera.target = {0.0f, 1.0f, 0.0f};
  const PinholeCamera pinhole = from_scene_camera(camera, 101, 51);
  const auto centre = pinhole.project(glm::dvec3(camera.target));
  ASSERT_TRUE(centre);
  EXPECT_NEAR(centre->x, 50.0, 1e-9);
  EXPECT_NEAR(centre->y, 25.0, 1e-9);
  // +Y in the world is up the image.
  EXPECT_LT(pinhole.project(glm::dvec3(camera.target) + glm::dvec3(0.0, 0.1, 0.0))->y, 25.0);
}

TEST(PinholeCamera, RejectsCamerasThatCannotBeInverted) {
  retarget::CameraSpec down;
  down.position = {0.0f, 5.0f, 0.0f};
  down.target = {0.0f, 0.0f, 0.0f};
  EXPECT_THROW((void)from_scene_camera(down, 640, 480), retarget::InputError);
  EXPECT_THROW((void)from_scene_camera(retarget::CameraSpec{}, 0, 480), retarget::InputError);
  EXPECT_THROW((void)with_intrinsics(from_scene_camera(retarget::CameraSpec{}, 640, 480), 0.0, 500.0, 320.0, 240.0),
               retarget::InputError);
  const PinholeCamera k = with_intrinsics(from_scene_camera(retarget::CameraSpec{}, 640, 480), 800.0, 810.0, 300.0, 250.0);
  EXPECT_EQ(k.fx, 800.0);
  EXPECT_EQ(k.cy, 250.0);
}

}  // namespace
}  // namespace crowd::acquire
