// What an acquisition needs to know about the capture besides the frames (paper II.B.1: "record
// the size of capture object and this movement joints chains"): the camera, where the capture
// model's chain root stood and which way it faced, the plane its effector moved in, the model
// itself (skeleton, chain, bone lengths as captured) and the frame rate.
//
// The motion plane is the chain-root frame's z = plane_z plane: the chain root's XY plane, facing
// where the model faces, as a 2D stored curve's plane is (retarget/method/curve.h). The curve comes out
// in that frame: origin at the chain root, the model's axes, metres.
#pragma once
#include <optional>
#include <string>

#include <glm/vec3.hpp>

#include "acquire/camera_model.h"
#include "retarget/method/curve.h"
#include "retarget/scene/scene.h"

namespace crowd::acquire {

struct CaptureRig {
  PinholeCamera camera;
  glm::dvec3 chain_root{0.0};   // world, m
  double yaw = 0.0;             // rad about +Y: the model's heading (0 faces +Z)
  double plane_z = 0.0;         // m: the motion plane's offset along the model's facing
  retarget::StandardModel model;
  double fps = 30.0;
  std::optional<glm::vec3> marker_color;  // linear RGB, when the model's effector carries a marker
  std::string description;      // where all this came from, for messages and the CSV's comments

  // A world point in the chain-root frame.
  glm::dvec3 to_chain_root(glm::dvec3 world) const;
  // The motion plane in the world: a point on it and its unit normal.
  glm::dvec3 plane_point() const;
  glm::dvec3 plane_normal() const;
};

// The rig of a scene that rendered the frames: its camera at its image size, its frame rate,
// and character `character` (of the crowd the scene generates) as the capture model: its kind's
// driven chain, with the character's scale and limb factors in the bone lengths, its marker's
// colour. InputError for a character that does not exist, a scene without motion, or a kind
// that does not play its curve as stored on its chain root's XY plane (a target patch of its
// own, a 3D curve): one camera recovers a curve on a known plane only.
CaptureRig rig_from_scene(const retarget::Scene& scene, int character, const std::string& scene_name);

// A rig given piece by piece: a builtin skeleton's chain (at scale 1) standing with its origin at
// `origin` facing `yaw`, and a camera.
CaptureRig rig_from_model(const retarget::StandardModel& model, const retarget::Skeleton& skeleton,
                          glm::dvec3 origin, double yaw, const PinholeCamera& camera, double fps);

}  // namespace crowd::acquire
