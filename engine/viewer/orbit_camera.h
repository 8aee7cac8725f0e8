// The viewer's camera: orbits a target point at a distance, with yaw about +Y and pitch above
// the ground plane. Pure math (no window), so it is tested without a display.
#pragma once
#include <optional>

#include <glm/glm.hpp>

#include "retarget/scene/scene.h"

namespace crowd::engine::viewer {

struct Ray {
  glm::vec3 origin{0.0f};
  glm::vec3 direction{0.0f, 0.0f, -1.0f};  // unit
};

class OrbitCamera {
 public:
  // Takes position and target from the scene's camera; the orbit keeps them.
  explicit OrbitCamera(const retarget::CameraSpec& spec);

  retarget::CameraSpec spec() const;
  float distance() const { return distance_; }

  // Turns the view about the target (rad). Pitch stays within ±kMaxPitch so the view never flips.
  void orbit(float yaw_delta, float pitch_delta);
  // Moves the target in the view plane by `pixels` of a viewport `viewport_height` pixels tall,
  // so the point under the cursor follows it.
  void pan(glm::vec2 pixels, float viewport_height);
  // Each step moves 12% closer (negative steps move away), between kMinDistance and the far plane.
  void zoom(float steps);
  // Looks at a sphere so that it fills the view (both directions of a viewport of `aspect`).
  void frame(glm::vec3 center, float radius, float aspect);

  static constexpr float kMaxPitch = 1.5f;      // rad, about 86°
  static constexpr float kMinDistance = 0.2f;   // m

 private:
  glm::vec3 target_;
  float distance_;
  float yaw_;
  float pitch_;
  float fov_y_, near_, far_;
};

// Width over height of a view of `size` (a zero height counts as 1).
inline float aspect_of(glm::vec2 size) { return size.x / (size.y > 0.0f ? size.y : 1.0f); }

// Where world point `p` appears in a view of `size` (origin top left, the units of `size`), or
// nullopt when it is behind the eye.
std::optional<glm::vec2> project_to_pixel(const glm::mat4& view_projection, glm::vec3 p, glm::vec2 size);

// The ray from the eye through window pixel `pixel` (origin top left) of a viewport of `size`.
Ray pixel_ray(const retarget::CameraSpec& camera, glm::vec2 pixel, glm::vec2 size);

// Where `ray` meets the plane through `point` with normal `normal`; false when parallel or behind.
bool intersect_plane(const Ray& ray, glm::vec3 point, glm::vec3 normal, glm::vec3& hit);

}  // namespace crowd::engine::viewer
