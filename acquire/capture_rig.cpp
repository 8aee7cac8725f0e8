#include "acquire/capture_rig.h"

#include <cmath>

#include <glm/geometric.hpp>

#include "retarget/scene/crowd.h"
#include "retarget/method/crowd_motion.h"
#include "retarget/scene/input_error.h"
#include "retarget/method/motion_surface.h"

namespace crowd::acquire {
namespace {

// The character frame's +Z (its facing) and +X in the world, for a heading about +Y.
glm::dvec3 facing(double yaw) { return {std::sin(yaw), 0.0, std::cos(yaw)}; }
glm::dvec3 left(double yaw) { return {std::cos(yaw), 0.0, -std::sin(yaw)}; }

}  // namespace

glm::dvec3 CaptureRig::to_chain_root(glm::dvec3 world) const {
  const glm::dvec3 d = world - chain_root;
  return {glm::dot(d, left(yaw)), d.y, glm::dot(d, facing(yaw))};
}

glm::dvec3 CaptureRig::plane_point() const { return chain_root + plane_z * facing(yaw); }
glm::dvec3 CaptureRig::plane_normal() const { return facing(yaw); }

CaptureRig rig_from_scene(const retarget::Scene& scene, int character, const std::string& scene_name) {
  using retarget::InputError;
  const auto crowd = retarget::generate_crowd(scene.characters, scene.seed, scene.motion);
  if (character < 0 || character >= static_cast<int>(crowd.size()))
    throw InputError("--character " + std::to_string(character) + ": " + scene_name + " has " +
                     std::to_string(crowd.size()) + " character(s), numbered from 0");
  const retarget::Character& model_character = crowd[static_cast<std::size_t>(character)];
  const retarget::KindSpec& kind = scene.characters.kinds[static_cast<std::size_t>(model_character.kind)];
  const retarget::Chain* chain = kind.skeleton.find_chain(kind.chain);
  if (!chain) throw InputError(scene_name + ": kind \"" + kind.name + "\" has no chain to capture");
  const retarget::Proportions proportions = retarget::character_proportions(scene.characters, model_character);
  // One camera recovers a curve on a known plane: the capture model's curve must lie on its
  // chain root's XY plane, as a 2D stored curve played on the scaled surface does.
  const std::string who = scene_name + ": kind \"" + kind.name + "\"";
  if (scene.motion.enabled) {
    if (kind.target.kind != retarget::TargetKind::Scaled)
      throw InputError(who + " maps the curve onto a " + (kind.target.kind == retarget::TargetKind::Plane ? "plane" : "sphere") +
                       " patch of its own; a capture model plays its curve as stored (\"target\": \"scaled\"), on its chain root's plane");
    const auto& surface = scene.motion.curve.surface;
    const glm::vec3 normal = glm::cross(surface.u_axis, surface.v_axis);
    if (surface.kind != retarget::SurfaceKind::Plane || std::abs(glm::normalize(normal).z) < 0.9999f ||
        std::abs(surface.origin.z) > 1e-4f)
      throw InputError(who + " plays a curve that does not lie on its chain root's XY plane (" + scene.motion.curve_source +
                       "); one camera recovers a curve on a known plane only: capture a 2D curve");
  }

  CaptureRig rig;
  rig.camera = from_scene_camera(scene.camera, scene.render.width, scene.render.height);
  const glm::vec3 root = kind.skeleton.rest_positions(proportions)[static_cast<std::size_t>(chain->joints.front())];
  rig.chain_root = glm::dvec3(retarget::character_to_world(model_character, root));
  rig.yaw = model_character.yaw;
  rig.model.skeleton = kind.skeleton.name;
  rig.model.chain = chain->name;
  rig.model.bone_lengths = kind.skeleton.chain_bone_lengths(*chain, proportions);
  rig.fps = scene.render.fps;
  if (kind.marker) rig.marker_color = kind.marker->color;
  rig.description = "camera and capture model of " + scene_name + " (character " + std::to_string(character) +
                    ", kind " + kind.name + ")";
  return rig;
}

CaptureRig rig_from_model(const retarget::StandardModel& model, const retarget::Skeleton& skeleton, glm::dvec3 origin,
                          double yaw, const PinholeCamera& camera, double fps) {
  const retarget::Chain* chain = skeleton.find_chain(model.chain);
  if (!chain) throw retarget::InputError("--model: skeleton " + skeleton.name + " has no chain '" + model.chain + "'");
  CaptureRig rig;
  rig.camera = camera;
  const glm::dvec3 root(skeleton.rest_positions()[static_cast<std::size_t>(chain->joints.front())]);
  rig.chain_root = origin + root.x * left(yaw) + glm::dvec3(0.0, root.y, 0.0) + root.z * facing(yaw);
  rig.yaw = yaw;
  rig.model = model;
  rig.fps = fps;
  rig.description = "model " + model.skeleton + ":" + model.chain;
  return rig;
}

}  // namespace crowd::acquire
