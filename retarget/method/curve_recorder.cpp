#include "retarget/method/curve_recorder.h"


#include "retarget/ik/ik_fabrik.h"
#include "retarget/ik/ik_two_bone.h"
#include "retarget/scene/input_error.h"
#include "retarget/method/reach.h"

namespace crowd::retarget {
namespace {

ChainRig model_rig(const StandardModel& model, glm::vec3& pole) {
  const auto skeleton = builtin_skeleton(model.skeleton);
  if (!skeleton) throw InputError("recording: the curve's standard model \"" + model.skeleton + "\" is not a shipped skeleton");
  const Chain* chain = skeleton->find_chain(model.chain);
  if (!chain) throw InputError("recording: skeleton \"" + model.skeleton + "\" has no chain \"" + model.chain + "\"");
  ChainRig rig = make_chain_rig(*skeleton, *chain);
  pole = chain->pole.value_or(glm::vec3(0.0f, 0.0f, 1.0f));
  if (model.bone_lengths.size() != rig.lengths.size())
    throw InputError("recording: the curve's model has " + std::to_string(model.bone_lengths.size()) +
                     " bone lengths but chain \"" + model.chain + "\" has " + std::to_string(rig.lengths.size()) + " bones");
  // The model's own lengths: the rest directions stay, the joints move out along them.
  rig.lengths = model.bone_lengths;
  for (std::size_t i = 0; i < rig.lengths.size(); ++i)
    rig.rest_positions[i + 1] = rig.rest_positions[i] + rig.rest_directions[i] * rig.lengths[i];
  return rig;
}

}  // namespace

CurveRecorder::CurveRecorder(const StandardModel& model, glm::vec3 chain_root_world)
    : root_(chain_root_world),
      rig_(model_rig(model, pole_)),
      reach_(solves_two_bone(rig_.view()) ? two_bone_reach(rig_.view(), pole_) : chain_reach(rig_.lengths)) {
  for (const glm::vec3& p : rig_.rest_positions) rest_local_.push_back(p - rig_.rest_positions.front());
  local_ = rest_local_;
  for (const glm::vec3& p : local_) joints_.push_back(root_ + p);
  curve_.dimension = 3;
  curve_.model = model;
}

bool CurveRecorder::drive(glm::vec3 world_point) {
  glm::vec3 target = world_point - root_;
  target.z = 0.0f;  // onto the motion plane
  const float distance = glm::length(target);
  // A hair inside the reach: a fully stretched target is reachable only up to rounding.
  if (distance > reach_.max_reach * 0.999f || distance < reach_.min_reach * 1.001f) return false;
  solve(target);
  return true;
}

void CurveRecorder::solve(glm::vec3 target) {
  // From the rest pose every time, so that a pose never depends on the mouse's history: the
  // analytic two-bone solve (its elbow hinge, or bending toward the chain's pole) where it
  // honours the model's limits, else FABRIK with them.
  local_ = rest_local_;
  if (solves_two_bone(rig_.view())) {
    TwoBoneOptions options;
    options.pole = pole_;
    solve_two_bone(rig_.view(), local_, target, options);
  } else {
    IkOptions options;
    options.tolerance = 1e-5f;
    options.max_iterations = 64;
    solve_fabrik(rig_.view(), target, options, local_);
  }
  for (std::size_t i = 0; i < local_.size(); ++i) joints_[i] = root_ + local_[i];
}

void CurveRecorder::follow(glm::vec3 chain_local_target) {
  glm::vec3 target = chain_local_target;
  clamp_to_reach(target, reach_);
  solve(target);
}

void CurveRecorder::begin() {
  recording_ = true;
  curve_.points.clear();
  curve_.times.clear();
}

bool CurveRecorder::sample(glm::vec3 world_point, float seconds) {
  if (!recording_ || !drive(world_point)) return false;
  const glm::vec3 effector = local_.back();
  if (!curve_.points.empty()) {
    if (glm::length(effector - curve_.points.back()) < kMinStep) return false;
    if (!(seconds - first_time_ > curve_.times.back())) return false;
  } else {
    first_time_ = seconds;
  }
  curve_.points.push_back(effector);
  curve_.times.push_back(seconds - first_time_);
  return true;
}

RawCurve CurveRecorder::end() {
  recording_ = false;
  RawCurve recorded = curve_;
  curve_.points.clear();
  curve_.times.clear();
  if (recorded.points.size() < kMinSamples)
    throw InputError("recording: " + std::to_string(recorded.points.size()) + " reachable samples, at least " +
                     std::to_string(kMinSamples) + " are needed (hold the button and move within Model-1's reach)");
  return recorded;
}

}  // namespace crowd::retarget
