// The orbit camera and the cursor ray, against analytic cases and invariants.
#include <cmath>

#include <gtest/gtest.h>
#include <glm/glm.hpp>

#include "engine/camera.h"
#include "engine/viewer/orbit_camera.h"

namespace {

using crowd::engine::viewer::OrbitCamera;
using crowd::retarget::CameraSpec;

CameraSpec spec_at(glm::vec3 position, glm::vec3 target) {
  CameraSpec spec;
  spec.position = position;
  spec.target = target;
  spec.fov_y = 0.8f;
  return spec;
}

void expect_near(glm::vec3 a, glm::vec3 b, float tolerance, const char* what) {
  EXPECT_LT(glm::length(a - b), tolerance) << what << ": (" << a.x << ", " << a.y << ", " << a.z << ") vs (" << b.x
                                           << ", " << b.y << ", " << b.z << ")";
}

TEST(OrbitCamera, KeepsTheScenesCamera) {
  const CameraSpec scene = spec_at({3, 12, 29}, {0, 0.3f, 1});
  const CameraSpec kept = OrbitCamera(scene).spec();
  expect_near(kept.position, scene.position, 1e-4f, "position");
  expect_near(kept.target, scene.target, 1e-6f, "target");
  EXPECT_EQ(kept.fov_y, scene.fov_y);
}

TEST(OrbitCamera, OrbitTurnsAboutTheTargetAtTheSameDistance) {
  OrbitCamera camera(spec_at({0, 0, 10}, {0, 0, 0}));
  camera.orbit(1.5707963f, 0.0f);  // a quarter turn about +Y: from +Z to +X
  expect_near(camera.spec().position, {10, 0, 0}, 1e-4f, "quarter turn");
  camera.orbit(0.0f, 10.0f);  // far past the pole: pitch stops short of it
  const CameraSpec up = camera.spec();
  EXPECT_NEAR(glm::length(up.position - up.target), 10.0f, 1e-4f);
  EXPECT_NEAR(std::asin(up.position.y / 10.0f), OrbitCamera::kMaxPitch, 1e-4f);
}

TEST(OrbitCamera, PanMovesTargetAndEyeTogetherAcrossTheView) {
  OrbitCamera camera(spec_at({0, 0, 10}, {0, 0, 0}));
  // Dragging right by a viewport height moves the scene right: the target goes left by the
  // height of the view at the target's depth (2 · d · tan(fov / 2)).
  camera.pan({720.0f, 0.0f}, 720.0f);
  const float view_height = 2.0f * 10.0f * std::tan(0.4f);
  const CameraSpec moved = camera.spec();
  expect_near(moved.target, {-view_height, 0, 0}, 1e-4f, "target");
  expect_near(moved.position - moved.target, {0, 0, 10}, 1e-4f, "eye offset");
  camera.pan({0.0f, 360.0f}, 720.0f);  // dragging down moves the target up
  EXPECT_NEAR(camera.spec().target.y, 0.5f * view_height, 1e-4f);
}

TEST(OrbitCamera, ZoomScalesTheDistanceWithinLimits) {
  OrbitCamera camera(spec_at({0, 0, 10}, {0, 0, 0}));
  camera.zoom(1.0f);
  EXPECT_NEAR(camera.distance(), 8.8f, 1e-4f);
  camera.zoom(-2.0f);
  EXPECT_NEAR(camera.distance(), 10.0f / 0.88f, 1e-3f);
  camera.zoom(1000.0f);
  EXPECT_FLOAT_EQ(camera.distance(), OrbitCamera::kMinDistance);
}

TEST(OrbitCamera, FramingPutsTheWholeSphereInView) {
  for (const float aspect : {0.5f, 1.0f, 16.0f / 9.0f}) {
    OrbitCamera camera(spec_at({5, 3, 2}, {0, 0, 0}));
    const glm::vec3 center(4, 1, -7);
    const float radius = 6.0f;
    camera.frame(center, radius, aspect);
    const auto m = crowd::engine::camera_matrices(camera.spec(), aspect);
    for (const auto& plane : m.frustum)
      EXPECT_GE(glm::dot(glm::vec3(plane), center) + plane.w, radius * 0.999f) << "aspect " << aspect;
  }
}

TEST(PixelRay, ThroughTheCentreIsTheViewAxisAndThroughAProjectionHitsThePoint) {
  const CameraSpec camera = spec_at({2, 5, 9}, {0, 1, 0});
  const glm::vec2 size(640, 360);
  const auto centre = crowd::engine::viewer::pixel_ray(camera, 0.5f * size, size);
  expect_near(centre.direction, glm::normalize(camera.target - camera.position), 1e-5f, "centre ray");
  const auto m = crowd::engine::camera_matrices(camera, size.x / size.y);
  const glm::vec3 point(1.5f, 0.2f, -2.0f);
  const auto projected = crowd::engine::viewer::project_to_pixel(m.view_projection, point, size);
  ASSERT_TRUE(projected);
  const glm::vec2 pixel = *projected;
  const auto ray = crowd::engine::viewer::pixel_ray(camera, pixel, size);
  const glm::vec3 to_point = point - ray.origin;
  EXPECT_LT(glm::length(to_point - glm::dot(to_point, ray.direction) * ray.direction), 1e-4f);
  glm::vec3 hit;
  ASSERT_TRUE(crowd::engine::viewer::intersect_plane(ray, point, {0, 0, 1}, hit));
  expect_near(hit, point, 1e-4f, "plane hit");
  EXPECT_FALSE(crowd::engine::viewer::project_to_pixel(m.view_projection, 2.0f * camera.position - camera.target, size))
      << "a point behind the eye";
  EXPECT_FALSE(crowd::engine::viewer::intersect_plane(ray, camera.position + 10.0f * (camera.position - point),
                                                      glm::normalize(camera.position - point), hit))
      << "a plane behind the eye";
}

}  // namespace
