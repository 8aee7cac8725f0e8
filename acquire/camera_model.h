// The camera that filmed a capture, as a pinhole (no lens distortion), and the way back from a
// pixel to the point on the capture model's motion plane that it shows (paper II.B.1: the
// tracked pixels become the metric motion curve).
//
// Conventions: pixel coordinates x right, y down, the centre of the top-left pixel at (0, 0)
// (OpenCV's); the camera frame x right, y down, z forward; world metres, +Y up.
// `from_scene_camera` reproduces the renderer's camera (engine/camera.h: a look-at from position
// to target with +Y up, the vertical field of view over the image height, square pixels, the
// principal point at the image centre), so frames of `crowd render` map back exactly.
#pragma once
#include <optional>

#include <glm/mat3x3.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "retarget/scene/scene.h"

namespace crowd::acquire {

struct PinholeCamera {
  int width = 0, height = 0;     // px
  double fx = 0.0, fy = 0.0;     // px: focal lengths
  double cx = 0.0, cy = 0.0;     // px: principal point
  glm::dvec3 position{0.0};      // world, m
  glm::dmat3 world_to_camera{1.0};  // rows: the camera's x (right), y (down), z (forward) in world

  // The world point shown at `pixel` on the plane through `point` with unit `normal`, or nullopt
  // when the ray runs parallel to the plane or meets it behind the camera.
  std::optional<glm::dvec3> on_plane(glm::dvec2 pixel, glm::dvec3 point, glm::dvec3 normal) const;
  // Where a world point appears (px), or nullopt behind the camera.
  std::optional<glm::dvec2> project(glm::dvec3 world) const;
};

// Throws InputError for a camera looking straight up or down, or a size that is not positive.
PinholeCamera from_scene_camera(const retarget::CameraSpec& camera, int width, int height);

// The same pose with intrinsics given explicitly (fx, fy > 0).
PinholeCamera with_intrinsics(PinholeCamera camera, double fx, double fy, double cx, double cy);

}  // namespace crowd::acquire
