// The chain the CPU reference IK solves (the paper's step
// II.B.3, "given the target location of terminal effector, computer will calculate the data
// information of joint automatically"): what the solvers take and report, the parts FABRIK and
// CCD share, and the joint rotations of a solved chain. The solvers themselves are in
// ik_two_bone.h, ik_fabrik.h and ik_ccd.h.
//
// A chain of n bones has joints 0 … n: joint 0 is the chain's root (it never moves), joint n the
// end effector, bone i runs from joint i to joint i + 1. Positions are in any one frame the caller
// likes (world, character or chain-root): the solvers commute with translation, rotation,
// uniform scale and mirroring of the whole problem. Lengths in metres.
//
// Frames (how limits and rotations are measured when the solvers work on positions only; the
// paper is silent). Each joint i has a global orientation G_i. G_{-1} = root_frame, the frame of
// the chain root's parent, which the solve holds still. Joint i's local rotation L_i is the
// shortest-arc (swing-only, zero-twist) rotation that takes bone i's rest direction to its current
// direction seen from the parent frame:
//   L_i = minimal_rotation(rest_direction_i, inverse(G_{i-1}) · d_i),   G_i = G_{i-1} · L_i,
// with d_i the unit direction from joint i to joint i + 1. Bone i's limit (retarget/
// joint_limits.h) is evaluated in G_{i-1}. The end effector's local rotation is the identity
// (it has no bone in the chain); so is that of a zero-length bone, which has no direction.
// Twist about a bone is therefore never invented: a hinge whose axis is perpendicular to its rest
// direction turns exactly about its axis.
#pragma once
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/vec3.hpp>

#include "retarget/ik/joint_limits.h"
#include "retarget/method/reach.h"
#include "retarget/scene/skeleton.h"

namespace crowd::retarget {

// The per-solve view of a chain: spans over storage the caller owns (a ChainRig, or GPU-shaped
// arrays). Sizes: lengths n >= 1; rest_directions n; limits n, or empty for none.
struct IkChain {
  std::span<const float> lengths;                // m, each >= 0
  std::span<const glm::vec3> rest_directions;    // unit, bone i's rest direction in G_{i-1}'s frame
  std::span<const JointLimit> limits;            // bone i's limit (LimitKind::None: free)
  glm::quat root_frame{1.0f, 0.0f, 0.0f, 0.0f};  // G_{-1}, unit

  std::size_t bones() const { return lengths.size(); }
};

enum class IkStatus {
  Reached,       // the effector is within the tolerance of the target
  OutOfReach,    // no pose reaches the target: it lies beyond the chain's length or inside its
                 // minimum reach (retarget/method/reach.h); the effector is as near as the solver got
  Limited,       // reachable in principle, but a joint limit was active in the final pose (or,
                 // for two-bone IK, softening held the effector short)
  IterationCap,  // reachable, no limit active, but the iterations ran out (or stalled) first
};

std::string to_string(IkStatus status);  // "reached", "out_of_reach", "limited", "iteration_cap"

struct IkResult {
  IkStatus status = IkStatus::Reached;
  float error = 0.0f;  // m, distance from the solved effector to the target
  int iterations = 0;  // iterations run (0: solved without iterating)
};

// FABRIK and CCD.
struct IkOptions {
  float tolerance = 1e-4f;  // m, > 0: the effector error that counts as reached
  int max_iterations = 32;  // >= 0; one iteration is one inward and one outward pass (FABRIK) or
                            // one sweep over all joints (CCD)
};

// Joint rotations of a posed chain (positions: n + 1): local[i] = L_i and global[i] = G_i as
// defined above (each span n + 1 long; the end effector's entry included). Throws
// std::invalid_argument on a size mismatch. Never allocates.
void chain_rotations(const IkChain& chain, std::span<const glm::vec3> positions, std::span<glm::quat> local,
                     std::span<glm::quat> global);

// Everything the solvers need about one skeleton chain, owned: built once per character, since
// lengths depend on its proportions.
struct ChainRig {
  std::vector<float> lengths;              // m, with proportions
  std::vector<glm::vec3> rest_directions;  // unit; +Y for a zero-length bone
  std::vector<JointLimit> limits;          // from the skeleton, one per bone
  std::vector<glm::vec3> rest_positions;   // the chain's joints at rest, character frame, with
                                           // proportions (the usual seed for FABRIK and CCD)

  // The solvers' view, with the chain root's parent frame turned by `root_frame`.
  IkChain view(glm::quat root_frame = glm::quat(1.0f, 0.0f, 0.0f, 0.0f)) const;
};
// Throws InputError on bad proportions (Skeleton::check_proportions); `chain` must belong to
// `skeleton`.
ChainRig make_chain_rig(const Skeleton& skeleton, const Chain& chain, const Proportions& proportions = {});

// The parts FABRIK and CCD share. Each throws std::invalid_argument when the spans' sizes do not
// fit the chain, and otherwise never allocates.
namespace ik_detail {

// |a − b| (m) for any finite a and b whose distance is a float: in float, as the GPU computes it,
// unless the float sum of squares overflows (components past ~1.8e19, a target 1e30 away), which
// would report an infinite error and distance for a target that is merely far.
inline float distance_between(glm::vec3 a, glm::vec3 b) {
  const float distance = glm::length(a - b);
  return std::isinf(distance) ? static_cast<float>(glm::length(glm::dvec3(a) - glm::dvec3(b))) : distance;
}

// Throws unless positions has n + 1 entries, n >= 1, and the chain's spans have the sizes above;
// `solver` names the caller in the message.
void check_sizes(const IkChain& chain, std::span<const glm::vec3> positions, const char* solver);

// Whether any limit is not LimitKind::None.
bool has_limits(const IkChain& chain);

// G_{first-1}: the global frame that bone `first`'s limit is measured in, from positions[0 …
// first] (first = 0 gives root_frame).
glm::quat frame_before(const IkChain& chain, std::span<const glm::vec3> positions, std::size_t first);

// Re-places joints first + 1 … n outward from joint `first`: each bone keeps its current
// direction (a zero-length direction takes its rest direction), is limited in its parent frame
// and given its exact length. `frame` is G_{first-1}. Returns whether any limit was active.
bool place_outward(const IkChain& chain, std::span<glm::vec3> positions, std::size_t first, glm::quat frame);

// Lays the chain straight from its root toward `target` (all bones along one direction; the
// current effector's direction when the target sits on the root).
void stretch_toward(const IkChain& chain, std::span<glm::vec3> positions, glm::vec3 target);

// Whether the seed and the target lie on one line (every joint and the target within 1e-4 ×
// the chain's length of the line from the root along the chain) with the target short of full
// extension. FABRIK and CCD cannot leave that line: every pass keeps the joints on it, so a
// straight chain would never bend toward a target in front of it. bend_if_straight then bends
// the seed into a shallow arc (inner joints pushed off the line by up to 0.1 × the chain's
// length), deterministic and only ever in this case. The arc bends toward any_perpendicular of
// the line, or, when an inner joint has a hinge, within that hinge's plane toward the larger
// part of its range. The lengths are left to place_outward.
void bend_if_straight(const IkChain& chain, std::span<glm::vec3> positions, glm::vec3 target);

// The status of a finished solve.
IkStatus classify(float error, float tolerance, float target_distance, const ReachLimits& reach,
                  bool limited);

// An iteration that moves the effector by less than this fraction of the tolerance has stalled:
// at that pace the iterations left would not close the gap. This is how a target out of reach,
// or held off by a limit, ends before the cap.
inline constexpr float kStallFraction = 1e-3f;
// Passes against a limit without progress that end a solve. More than one lets a solve through
// a pass that gets worse before it gets better (more limited chains reach), but then chaotic
// cycles are cut at rounding-dependent points: with 2 the GPU crowd's limited humanoid arms
// ended up to 1.2 × the chain's length from the CPU reference's, with 1 within 2.2e-4 × it.
inline constexpr int kStuckPasses = 1;

// The solve FABRIK and CCD share; they differ only in `pass`, one iteration over `positions`
// that returns whether a limit was active at its end. An unlimited chain whose target is out of
// reach is laid straight toward it without iterating (no jitter between frames); a straight
// seed on the target's line is bent first; then passes run until the effector is within the
// tolerance, the iterations run out, it stalls, or a pass against a limit makes no progress.
template <typename Pass>
IkResult solve_iteratively(const IkChain& chain, glm::vec3 target, const IkOptions& options,
                           std::span<glm::vec3> positions, const char* solver, Pass&& pass) {
  check_sizes(chain, positions, solver);
  const std::size_t n = chain.bones();
  const glm::vec3 root = positions[0];
  const ReachLimits reach = chain_reach(chain.lengths, root);
  const float distance = distance_between(target, root);
  const float tolerance = std::max(options.tolerance, 0.0f);

  IkResult result;
  if (!has_limits(chain) && distance >= reach.max_reach) {
    stretch_toward(chain, positions, target);
    result.error = distance_between(positions[n], target);
    result.status = classify(result.error, tolerance, distance, reach, false);
    return result;
  }

  bend_if_straight(chain, positions, target);
  bool limited = place_outward(chain, positions, 0, chain.root_frame);
  result.error = distance_between(positions[n], target);
  int stuck = 0;  // consecutive passes against a limit that brought the effector no closer
  while (result.error > tolerance && result.iterations < options.max_iterations) {
    ++result.iterations;
    const glm::vec3 previous = positions[n];
    const float previous_error = result.error;
    limited = pass(positions);
    result.error = distance_between(positions[n], target);
    if (glm::length(positions[n] - previous) < kStallFraction * tolerance) break;
    // A pass that ends against a limit and does not bring the effector closer ends the solve:
    // with limits the passes can cycle around a target they cannot reach, and where such a
    // cycle is cut would otherwise depend on float rounding (the GPU crowd could not match the
    // CPU reference). Without limits FABRIK and CCD only get closer, so there the cap and the
    // stall rule suffice.
    stuck = limited && result.error >= previous_error ? stuck + 1 : 0;
    if (stuck >= kStuckPasses) break;
  }
  result.status = classify(result.error, tolerance, distance, reach, limited);
  return result;
}

}  // namespace ik_detail
}  // namespace crowd::retarget
