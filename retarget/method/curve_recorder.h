// Recording a curve by hand (paper IV.B, Fig. 9): "the position of mouse directly relate to the
// position of Model-1 arm terminal … record the movement of the curve. Then this movement can be
// mapped to Model-2". Model-1 is the standard model a curve names (its skeleton and chain, at
// the curve's bone lengths), standing with its chain root at a world point and facing +Z. Its
// motion plane is the chain-root frame's XY plane (z = 0), the plane the arm's hinge bends in.
//
// While recording, every target on the plane that the chain can reach moves the effector there
// (solved from the rest pose: two-bone IK toward the chain's pole for a two-bone chain, else
// FABRIK with the skeleton's limits) and becomes a sample of
// the RawCurve; targets out of reach leave the arm where it is and are not recorded. Window-free:
// the viewer turns the mouse into a point on the plane, tests call drive() directly.
#pragma once
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "retarget/method/curve.h"
#include "retarget/ik/ik_chain.h"
#include "retarget/method/reach.h"
#include "retarget/scene/skeleton.h"

namespace crowd::retarget {

class CurveRecorder {
 public:
  // Throws InputError when the model's skeleton is not a shipped one, has no such chain, or its
  // bone count differs from model.bone_lengths.
  CurveRecorder(const StandardModel& model, glm::vec3 chain_root_world);

  const StandardModel& model() const { return curve_.model; }
  glm::vec3 chain_root() const { return root_; }  // world
  glm::vec3 plane_normal() const { return {0.0f, 0.0f, 1.0f}; }  // world (Model-1 faces +Z)
  float max_reach() const { return reach_.max_reach; }
  float min_reach() const { return reach_.min_reach; }

  // Whether `world_point` (projected onto the plane) is reachable; if so the effector moves there.
  bool drive(glm::vec3 world_point);
  // Poses Model-1 for a target in its chain-root frame, off the plane too (to play a stored
  // curve back); out-of-reach targets are clamped to the reach. Not recorded.
  void follow(glm::vec3 chain_local_target);
  // Model-1's chain joints, world, root to effector (its current pose).
  const std::vector<glm::vec3>& joints() const { return joints_; }

  // Starts a new recording (the previous samples are dropped).
  void begin();
  // While recording: drives toward `world_point` and, when it was reachable and the effector moved
  // at least kMinStep since the last sample, records it at `seconds` (times must increase).
  // Returns whether a sample was added.
  bool sample(glm::vec3 world_point, float seconds);
  bool recording() const { return recording_; }
  // The samples so far, chain-root frame (m).
  const std::vector<glm::vec3>& samples() const { return curve_.points; }
  // Stops and returns the recording: a 3D open RawCurve in the chain-root frame, times from 0, the
  // model attached. Fewer than kMinSamples samples: InputError saying so (the recording is dropped).
  RawCurve end();

  static constexpr float kMinStep = 0.002f;  // m between recorded samples
  static constexpr std::size_t kMinSamples = 8;

 private:
  void solve(glm::vec3 chain_local_target);

  glm::vec3 root_;
  glm::vec3 pole_{0.0f, 0.0f, 1.0f};  // before rig_: its initializer sets it
  ChainRig rig_;
  ReachLimits reach_;              // about the chain root (the origin of the chain-root frame)
  std::vector<glm::vec3> rest_local_;  // chain-root frame rest pose, every solve's seed
  std::vector<glm::vec3> local_;   // chain-root frame pose
  std::vector<glm::vec3> joints_;  // world pose
  bool recording_ = false;
  float first_time_ = 0.0f;
  RawCurve curve_;
};

}  // namespace crowd::retarget
