#include "retarget/method/character_retarget.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <glm/geometric.hpp>

#include "retarget/ik/ik_ccd.h"
#include "retarget/ik/ik_fabrik.h"
#include "retarget/ik/ik_two_bone.h"
#include "retarget/scene/input_error.h"
#include "retarget/method/limited_reach.h"
#include "retarget/method/reach_drop.h"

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

// Whether the target grows with the chain, so that one fit serves every scaled copy of it.
bool scales_with_chain(const TargetSpec& target) {
  return target.kind == TargetKind::Scaled ||
         (target.kind == TargetKind::Sphere && target.sphere.about_chain_root && !(target.sphere.radius > 0.0f));
}

// Everything before the per-frame step that depends on the character's proportions.
struct Setup {
  ChainRig rig;
  glm::vec3 chain_root{0.0f};
  float ratio = 1.0f;
  Placement placement;
  bool two_bone = false;
  ReachLimits reach;
};

Setup setup(const VectorCurve& curve, const Skeleton& skeleton, const Chain& chain, const Proportions& proportions,
            const CharacterRetargetOptions& options, float template_factor) {
  if (curve.model.bone_lengths.empty())
    throw InputError("the stored curve has no standard model bone lengths (model.bone_lengths) to scale by");
  if (curve.vertices.empty()) throw InputError("the stored curve has no vertices");
  Setup s{make_chain_rig(skeleton, chain, proportions)};
  s.chain_root = s.rig.rest_positions.front();
  s.ratio = bone_length_ratio(s.rig.lengths, curve.model.bone_lengths, options.ratio);
  // Step 5: the curve's start goes onto the character's effector: by default in the pose the
  // curve starts from (the standard model's effector was at the start, so the scaled character's
  // is at ratio × start), or at rest (see the header).
  PlacementInput input;
  input.ratio = s.ratio;
  input.curve_start = curve.vertices.front().position;
  input.target_root = glm::vec3(0.0f);
  input.target_effector = options.target.placement == StartPlacement::RestEffector
                              ? s.rig.rest_positions.back() - s.chain_root
                              : s.ratio * curve.vertices.front().position;
  s.placement = make_placement(input);
  s.two_bone = uses_two_bone(s.rig, options);
  s.reach = template_factor > 0.0f
                ? scaled_reach(options.drive_template->reach, template_factor)
                : solver_reach(s.rig, solver_kind(s.rig, options), chain_pole(chain), options.ik);
  return s;
}

TargetContext target_context(const VectorCurve& curve, const Setup& s, const CharacterRetargetOptions& options) {
  TargetContext context;
  context.curve = &curve;
  context.placement = s.placement;
  context.chain_root = s.chain_root;
  context.max_reach = s.reach.max_reach;
  context.character = options.character;
  context.mirrored = options.mirrored;
  return context;
}

}  // namespace

DriveTemplate make_drive_template(const VectorCurve& curve, const Skeleton& skeleton, const Chain& chain,
                                  const CharacterRetargetOptions& options) {
  CharacterRetargetOptions own = options;
  own.drive_template = nullptr;
  const Setup s = setup(curve, skeleton, chain, Proportions{}, own, 0.0f);
  DriveTemplate result{s.rig.lengths, s.reach, std::nullopt, FitReport{}};
  if (options.target.reach == ReachMode::Fit && scales_with_chain(options.target)) {
    FitTransform transform;
    (void)fit_to_reach(make_target_mapping(options.target, target_context(curve, s, own)), fit_samples(curve), s.reach,
                       options.target.fit_margin, transform, result.fit_report);
    result.fit = transform;
  }
  return result;
}

CharacterRetarget make_character_retarget(const VectorCurve& curve, const Skeleton& skeleton, const Chain& chain,
                                          const Proportions& proportions, const CharacterRetargetOptions& options) {
  const DriveTemplate* shared = options.drive_template;
  const float factor =
      shared ? uniform_factor(shared->lengths, skeleton.chain_bone_lengths(chain, proportions)) : 0.0f;
  Setup s = setup(curve, skeleton, chain, proportions, options, factor);
  GridMapping mapping = make_target_mapping(options.target, target_context(curve, s, options));
  FitReport fit;
  if (options.target.reach == ReachMode::Fit) {
    if (factor > 0.0f && shared->fit) {
      mapping = apply_fit(mapping, *shared->fit, factor);
      fit = shared->fit_report;
      fit.moved *= factor;
    } else {
      FitTransform transform;
      mapping = fit_to_reach(mapping, fit_samples(curve), s.reach, options.target.fit_margin, transform, fit);
    }
  }
  CharacterRetarget character{std::move(s.rig), s.chain_root, chain_pole(chain), s.ratio, s.placement,
                              std::move(mapping), s.reach,    s.two_bone,        fit,     options};
  character.options.drive_template = nullptr;  // used up: the template belongs to the caller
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
  const float curve_time = time * options.speed + options.time_offset;
  const MappedPoint mapped =
      map_point_traced(character.mapping, sample_vector_curve(curve, curve_time, options.playback));  // steps 4–7
  step.mapped_target = character.chain_root + mapped.position;
  step.mapping_case = mapped.mapping_case;
  glm::vec3 local_target = mapped.position;
  // IV.B: only reachable targets are effective.
  if (options.target.reach == ReachMode::Drop) {
    const DropResult held =
        drop_unreachable(curve, character.mapping, character.reach, curve_time, options.playback, mapped.position);
    local_target = held.target;
    step.reach = held.dropped ? ReachOutcome::Dropped : held.clamped ? ReachOutcome::Clamped : ReachOutcome::Inside;
  } else if (clamp_to_reach(local_target, character.reach)) {
    step.reach = ReachOutcome::Clamped;
  }
  step.clamped = step.reach == ReachOutcome::Clamped;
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

std::string to_string(ReachOutcome outcome) {
  switch (outcome) {
    case ReachOutcome::Inside: return "inside";
    case ReachOutcome::Clamped: return "clamped";
    case ReachOutcome::Dropped: break;
  }
  return "dropped";
}

}  // namespace crowd::retarget
