// The whole per-frame step for one character (paper II.B steps 4–7 and II.B.3, IV.B): sample
// the stored VectorCurve at the character's time, scale it by the bone-length ratio, place its
// start on the character's end effector, map it through the grid onto the character's target
// surface (retarget/method/target_surface.h), limit it to the chain's reach (clamp, drop or fit), and
// solve the chain. This is the CPU reference that the GPU crowd is held to.
//
// Frames: the curve lives in the standard model's chain-root frame (root at the origin). A
// character's chain-root frame has its origin at the chain root's rest position and the
// character's axes (the chain root's parent frame is not turned at rest), so a mapped point q is
// the character-frame target chain_root + q. Results are in the character frame.
//
// Decisions: by default the curve's start is placed where the character's effector is when it
// takes the pose the curve starts from, i.e. ratio × start in its chain-root frame; step 5's
// offset is then zero and the step reduces to sharing the chain-root frame, so a scaled copy of
// the standard model follows the scaled curve exactly. StartPlacement::RestEffector moves the
// start onto the effector at rest instead (the literal reading; poor for rests at full
// extension, like arm2's, which push half of a curve out of reach). Every frame is solved from
// the rest pose, not from the previous frame, so a frame's result depends on its time alone
// (random access, and the GPU needs no history). Two-bone chains whose limits it honours (none,
// or a hinge on the mid joint: retarget/ik/ik_two_bone.h) use the analytic solver with the chain's
// pole; other chains use FABRIK (CCD on request) with joint limits and a higher iteration cap
// than a warm-started solver would need.
#pragma once
#include <optional>
#include <span>
#include <string>
#include <vector>

#include <glm/gtc/quaternion.hpp>
#include <glm/vec3.hpp>

#include "retarget/method/curve_sampling.h"
#include "retarget/method/curve_scaling.h"
#include "retarget/method/grid_mapping.h"
#include "retarget/ik/ik_chain.h"
#include "retarget/method/reach.h"
#include "retarget/method/reach_fit.h"
#include "retarget/scene/skeleton.h"
#include "retarget/method/target_surface.h"
#include "retarget/method/vector_curve.h"

namespace crowd::retarget {

// Auto: analytic two-bone where it honours the chain's limits (solves_two_bone), else FABRIK.
enum class ChainSolver { Auto, Fabrik, Ccd };

// What a drive works out once for its skeleton's own proportions, for the many characters whose
// chain is a scaled copy of it: the reach of a scaled chain is the scaled reach (exactly for the
// closed forms, to the estimate's margin for the others), and a fit to it (ReachMode::Fit) of a
// target that scales with the chain (scaled, or a sphere about the chain root sized by its reach)
// is the same fit, its chart lengths scaled.
struct DriveTemplate {
  std::vector<float> lengths;  // the chain's bone lengths this was worked out for (m)
  ReachLimits reach;           // in the chain-root frame
  std::optional<FitTransform> fit;
  FitReport fit_report;
};

struct CharacterRetargetOptions {
  RatioMethod ratio = RatioMethod::TotalLength;
  PlaybackMode playback = PlaybackMode::Auto;
  TargetSpec target;            // the target surface, its cells, the reach mode, step 5
  CharacterPlacement character; // where the character stands (for targets given in the world)
  bool mirrored = false;        // the drive follows the mirrored curve: its patch is mirrored too
  float time_offset = 0.0f;     // s of curve time added (phase)
  float speed = 1.0f;           // curve seconds per second
  ChainSolver solver = ChainSolver::Auto;
  IkOptions ik{1e-4f, 64};
  float soften = 0.0f;          // two-bone softening (retarget/ik/ik_two_bone.h)
  // Worked out for the skeleton's proportions: used when the character's chain is a scaled copy,
  // else (or when null) everything is worked out for this character.
  const DriveTemplate* drive_template = nullptr;
};

// The template of `chain` at `skeleton`'s own proportions, following `curve`, for `options`.
DriveTemplate make_drive_template(const VectorCurve& curve, const Skeleton& skeleton, const Chain& chain,
                                  const CharacterRetargetOptions& options);

// Everything about one character that does not change from frame to frame. Built once.
struct CharacterRetarget {
  ChainRig rig;               // the driven chain with the character's proportions
  glm::vec3 chain_root{0.0f}; // character frame (m)
  glm::vec3 pole{0.0f, 0.0f, 1.0f};
  float ratio = 1.0f;
  Placement placement;
  GridMapping mapping;        // stored curve -> the character's chain-root frame
  ReachLimits reach;          // about the chain root, in the chain-root frame
  bool two_bone = false;      // solved by the analytic two-bone solver (else FABRIK or CCD)
  FitReport fit;              // what ReachMode::Fit did (nothing otherwise)
  CharacterRetargetOptions options;  // drive_template cleared: it belongs to the caller
};

// Throws InputError when the curve has no standard model lengths, the chain is not the
// skeleton's, the proportions are bad, or the target cannot be built.
CharacterRetarget make_character_retarget(const VectorCurve& curve, const Skeleton& skeleton, const Chain& chain,
                                          const Proportions& proportions, const CharacterRetargetOptions& options = {});

// How the target of a frame came about.
enum class ReachOutcome { Inside, Clamped, Dropped };

std::string to_string(ReachOutcome outcome);  // "inside", "clamped", "dropped"

struct RetargetStep {
  glm::vec3 mapped_target{0.0f};  // character frame, before the reach is applied
  glm::vec3 target{0.0f};         // character frame, after it: what the chain was solved for
  MappingCase mapping_case = MappingCase::Cell;  // of the curve point this frame
  ReachOutcome reach = ReachOutcome::Inside;
  bool clamped = false;           // reach == Clamped
  IkResult ik;                    // status, error (effector to target, m) and iterations
};

// One frame at `time` seconds. Writes the chain's joints (n + 1, root to effector, character
// frame) and their local and global rotations (n + 1 each; retarget/ik/ik_chain.h) into the
// caller's spans. Never allocates; never produces NaN for finite inputs.
RetargetStep retarget_step(const VectorCurve& curve, const CharacterRetarget& character, float time,
                           std::span<glm::vec3> joints, std::span<glm::quat> local_rotations,
                           std::span<glm::quat> global_rotations);

}  // namespace crowd::retarget
