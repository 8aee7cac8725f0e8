#include "engine/viewer/orbit_camera.h"

#include <algorithm>
#include <cmath>

#include "engine/camera.h"

namespace crowd::engine::viewer {

OrbitCamera::OrbitCamera(const retarget::CameraSpec& spec)
    : target_(spec.target), fov_y_(spec.fov_y), near_(spec.near_plane), far_(spec.far_plane) {
  const glm::vec3 offset = spec.position - spec.target;
  distance_ = std::max(kMinDistance, glm::length(offset));
  const glm::vec3 d = offset / std::max(1e-6f, glm::length(offset));
  pitch_ = std::clamp(std::asin(std::clamp(d.y, -1.0f, 1.0f)), -kMaxPitch, kMaxPitch);
  yaw_ = std::atan2(d.x, d.z);
}

retarget::CameraSpec OrbitCamera::spec() const {
  retarget::CameraSpec spec;
  const glm::vec3 direction(std::cos(pitch_) * std::sin(yaw_), std::sin(pitch_), std::cos(pitch_) * std::cos(yaw_));
  spec.target = target_;
  spec.position = target_ + distance_ * direction;
  spec.fov_y = fov_y_;
  spec.near_plane = near_;
  spec.far_plane = far_;
  return spec;
}

void OrbitCamera::orbit(float yaw_delta, float pitch_delta) {
  yaw_ += yaw_delta;
  pitch_ = std::clamp(pitch_ + pitch_delta, -kMaxPitch, kMaxPitch);
}

void OrbitCamera::pan(glm::vec2 pixels, float viewport_height) {
  const retarget::CameraSpec s = spec();
  const glm::vec3 forward = glm::normalize(s.target - s.position);
  const glm::vec3 right = glm::normalize(glm::cross(forward, glm::vec3(0.0f, 1.0f, 0.0f)));
  const glm::vec3 up = glm::cross(right, forward);
  // Metres per pixel at the target's depth.
  const float scale = 2.0f * distance_ * std::tan(0.5f * fov_y_) / std::max(1.0f, viewport_height);
  target_ += (-pixels.x * right + pixels.y * up) * scale;
}

void OrbitCamera::zoom(float steps) {
  distance_ = std::clamp(distance_ * std::pow(0.88f, steps), kMinDistance, 0.9f * far_);
}

void OrbitCamera::frame(glm::vec3 center, float radius, float aspect) {
  target_ = center;
  const float half_fov = 0.5f * std::min(fov_y_, 2.0f * std::atan(std::tan(0.5f * fov_y_) * std::max(aspect, 1e-3f)));
  distance_ = std::clamp(1.05f * radius / std::sin(half_fov), kMinDistance, 0.9f * far_);
}

std::optional<glm::vec2> project_to_pixel(const glm::mat4& view_projection, glm::vec3 p, glm::vec2 size) {
  const glm::vec4 clip = view_projection * glm::vec4(p, 1.0f);
  if (clip.w <= 1e-4f) return std::nullopt;
  return (0.5f * glm::vec2(clip) / clip.w + 0.5f) * size;  // Vulkan clip space: y down
}

Ray pixel_ray(const retarget::CameraSpec& camera, glm::vec2 pixel, glm::vec2 size) {
  const auto m = camera_matrices(camera, aspect_of(size));
  const glm::mat4 inverse = glm::inverse(m.view_projection);
  // Vulkan clip space: y down, depth 0 (near) … 1 (far).
  const glm::vec2 ndc(2.0f * pixel.x / size.x - 1.0f, 2.0f * pixel.y / size.y - 1.0f);
  glm::vec4 near_point = inverse * glm::vec4(ndc, 0.0f, 1.0f);
  glm::vec4 far_point = inverse * glm::vec4(ndc, 1.0f, 1.0f);
  near_point /= near_point.w;
  far_point /= far_point.w;
  Ray ray;
  ray.origin = glm::vec3(near_point);
  ray.direction = glm::normalize(glm::vec3(far_point - near_point));
  return ray;
}

bool intersect_plane(const Ray& ray, glm::vec3 point, glm::vec3 normal, glm::vec3& hit) {
  const float denominator = glm::dot(ray.direction, normal);
  if (std::abs(denominator) < 1e-6f) return false;
  const float t = glm::dot(point - ray.origin, normal) / denominator;
  if (t < 0.0f) return false;
  hit = ray.origin + t * ray.direction;
  return true;
}

}  // namespace crowd::engine::viewer
