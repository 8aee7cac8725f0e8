#include "acquire/camera_model.h"

#include <cmath>

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

#include "retarget/scene/input_error.h"

namespace crowd::acquire {

std::optional<glm::dvec3> PinholeCamera::on_plane(glm::dvec2 pixel, glm::dvec3 point, glm::dvec3 normal) const {
  const glm::dvec3 in_camera((pixel.x - cx) / fx, (pixel.y - cy) / fy, 1.0);
  // world_to_camera is a rotation: its transpose takes camera directions to the world.
  const glm::dvec3 ray = glm::normalize(glm::transpose(world_to_camera) * in_camera);
  const double facing = glm::dot(ray, normal);
  if (std::abs(facing) < 1e-12) return std::nullopt;
  const double distance = glm::dot(point - position, normal) / facing;
  if (!(distance > 0.0)) return std::nullopt;
  return position + distance * ray;
}

std::optional<glm::dvec2> PinholeCamera::project(glm::dvec3 world) const {
  const glm::dvec3 p = world_to_camera * (world - position);
  if (!(p.z > 0.0)) return std::nullopt;
  return glm::dvec2(cx + fx * p.x / p.z, cy + fy * p.y / p.z);
}

PinholeCamera from_scene_camera(const retarget::CameraSpec& camera, int width, int height) {
  using retarget::InputError;
  if (width <= 0 || height <= 0) throw InputError("camera: expected a positive image size");
  const glm::dvec3 position(camera.position), target(camera.target);
  const glm::dvec3 forward = glm::normalize(target - position);
  if (std::abs(forward.y) > 0.999) throw InputError("camera: looks straight up or down; its up (+Y) is undefined");
  if (!(camera.fov_y > 0.0f) || !(camera.fov_y < 3.14159f)) throw InputError("camera: expected a field of view in (0°, 180°)");
  const glm::dvec3 right = glm::normalize(glm::cross(forward, glm::dvec3(0.0, 1.0, 0.0)));
  const glm::dvec3 down = glm::cross(forward, right);
  PinholeCamera pinhole;
  pinhole.width = width;
  pinhole.height = height;
  // The renderer maps the vertical field of view onto the image height, pixel centres at +0.5.
  pinhole.fy = 0.5 * height / std::tan(0.5 * static_cast<double>(camera.fov_y));
  pinhole.fx = pinhole.fy;
  pinhole.cx = 0.5 * width - 0.5;
  pinhole.cy = 0.5 * height - 0.5;
  pinhole.position = position;
  // glm matrices are column-major: build the transpose, whose columns are the camera axes.
  pinhole.world_to_camera = glm::transpose(glm::dmat3(right, down, forward));
  return pinhole;
}

PinholeCamera with_intrinsics(PinholeCamera camera, double fx, double fy, double cx, double cy) {
  if (!(fx > 0.0) || !(fy > 0.0) || !std::isfinite(cx) || !std::isfinite(cy))
    throw retarget::InputError("--intrinsics: expected focal lengths fx, fy > 0 and a finite principal point");
  camera.fx = fx;
  camera.fy = fy;
  camera.cx = cx;
  camera.cy = cy;
  return camera;
}

}  // namespace crowd::acquire
