#include "retarget/character_retarget.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <glm/geometric.hpp>

#include "retarget/ik_ccd.h"
#include "retarget/ik_fabrik.h"
#include "retarget/ik_two_bone.h"
#include "retarget/input_error.h"
#include "retarget/limited_reach.h"

namespace crowd::retarget {
namespace {

glm::vec3 chain_pole(const Chain& chain) { return chain.pole.value_or(glm::vec3(0.0f, 0.0f, 1.0f)); }

bool uses_two_bone(const ChainRig& rig, const CharacterRetargetOptions& options) {
  return options.solver == ChainSolver::Auto && solves_two_bone(rig.view());
}

ChainSolverKind solver_kind(const ChainRig& rig, const CharacterRetargetOptions& options) {
  if (uses_two_bone(rig, options)) return ChainSolverKind::TwoBone;
  return options.solver == ChainSolver::Ccd ? ChainSolverKind::Ccd : ChainSolverKind::Fabrik;
}

// The factor that makes `from` into `to` when every bone is scaled by one factor, or 0.
float uniform_factor(std::span<const float> from, std::span<const float> to) {
  if (from.size() != to.size()) return 0.0f;
  double from_total = 0.0, to_total = 0.0;
  for (std::size_t i = 0; i < from.size(); ++i) {
    from_total += from[i];
    to_total += to[i];
  }
  if (!(from_total > 0.0)) return 0.0f;
  const double factor = to_total / from_total;
  for (std::size_t i = 0; i < from.size(); ++i)
    if (std::abs(to[i] - factor * from[i]) > 1e-5 * to_total) return 0.0f;
  return static_cast<float>(factor);
}

}  // namespace

ChainReachTemplate chain_reach_template(const Skeleton& skeleton, const Chain& chain,
                                        const CharacterRetargetOptions& options) {
  const ChainRig rig = make_chain_rig(skeleton, chain);
  return {rig.lengths, solver_reach(rig, solver_kind(rig, options), chain_pole(chain), options.ik)};
}

CharacterRetarget make_character_retarget(const VectorCurve& curve, const Skeleton& skeleton, const Chain& chain,
                                          const Proportions& proportions, const CharacterRetargetOptions& options) {
  if (curve.model.bone_lengths.empty())
    throw InputError("the stored curve has no standard model bone lengths (model.bone_lengths) to scale by");
  if (curve.vertices.empty()) throw InputError("the stored curve has no vertices");
  ChainRig rig = make_chain_rig(skeleton, chain, proportions);
  const glm::vec3 chain_root = rig.rest_positions.front();
  const float ratio = bone_length_ratio(rig.lengths, curve.model.bone_lengths, options.ratio);

  // Step 5: the curve's start goes onto the character's effector: by default in the pose the
  // curve starts from (the standard model's effector was at the start, so the scaled character's
  // is at ratio × start), or at rest (see the header).
  PlacementInput input;
  input.ratio = ratio;
  input.curve_start = curve.vertices.front().position;
  input.target_root = glm::vec3(0.0f);
  input.target_effector = options.place_on_rest_effector ? rig.rest_positions.back() - chain_root
                                                         : ratio * curve.vertices.front().position;
  const Placement placement = make_placement(input);
  const glm::vec3 pole = chain_pole(chain);
  const bool two_bone = uses_two_bone(rig, options);
  const float factor = options.reach_template ? uniform_factor(options.reach_template->lengths, rig.lengths) : 0.0f;
  const ReachLimits reach = factor > 0.0f ? scaled_reach(options.reach_template->reach, factor)
                                          : solver_reach(rig, solver_kind(rig, options), pole, options.ik);
  CharacterRetarget character{std::move(rig),
                              chain_root,
                              pole,
                              ratio,
                              placement,
                              make_character_mapping(curve.surface, curve.grid, placement),
                              reach,
                              two_bone,
                              options};
  character.options.reach_template = nullptr;  // used up: the template belongs to the caller
  return character;
}

RetargetStep retarget_step(const VectorCurve& curve, const CharacterRetarget& character, float time,
                           std::span<glm::vec3> joints, std::span<glm::quat> local_rotations,
                           std::span<glm::quat> global_rotations) {
  const auto& rig = character.rig;
  const auto& options = character.options;
  if (joints.size() != rig.rest_positions.size())
    throw std::invalid_argument("retarget_step: joints must hold the chain's bones + 1 positions");

  RetargetStep step;
  const glm::vec3 sample = sample_vector_curve(curve, time * options.speed + options.time_offset, options.playback);
  glm::vec3 local_target = map_point(character.mapping, sample);  // steps 4–7, chain-root frame
  step.mapped_target = character.chain_root + local_target;
  step.clamped = clamp_to_reach(local_target, character.reach);  // IV.B: only reachable targets
  step.target = character.chain_root + local_target;

  std::copy(rig.rest_positions.begin(), rig.rest_positions.end(), joints.begin());
  const IkChain chain = rig.view();
  if (character.two_bone) {
    TwoBoneOptions two_bone;
    two_bone.pole = character.pole;
    two_bone.soften = options.soften;
    step.ik = solve_two_bone(chain, joints, step.target, two_bone);
  } else if (options.solver == ChainSolver::Ccd) {
    step.ik = solve_ccd(chain, step.target, options.ik, joints);
  } else {
    step.ik = solve_fabrik(chain, step.target, options.ik, joints);
  }
  chain_rotations(chain, joints, local_rotations, global_rotations);
  return step;
}

}  // namespace crowd::retarget
