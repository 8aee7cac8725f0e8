// Analytic two-bone IK: the closed-form solve for a root, a middle joint and an end effector,
// such as the paper's two-link arm (IV.B, Fig. 1: shoulder, elbow, effector) or a leg (hip,
// knee, ankle). Per-frame kernel: works in the caller's spans, never allocates, no iterations.
//
// The chain's frames are retarget/ik/ik_chain.h's: the root joint turns by the shortest arc from
// its bone's rest direction r0 (no twist), and the mid joint turns about a hinge in the frame
// the root's bone carries. With the forearm's local direction
//   f(θ) = cos θ · ref + sin θ · (axis × ref)
// the hinge is
//   - the mid joint's own hinge limit when it has one: its axis, ref the forearm's rest direction
//     made perpendicular to the axis (as retarget/ik/joint_limits.h measures it), θ in [min, max];
//   - otherwise a virtual one that bends toward the pole: axis = normalize(p⊥ × r0) with p⊥ the
//     pole's part perpendicular to r0 (any_perpendicular(r0) when there is none), ref = r0,
//     θ in [0, π]: at rest the mid joint moves toward the pole, and every distance in
//     [|l1 − l2|, l1 + l2] is reached.
// Then the solve, a function of the target alone (the current pose is not read):
//   1. the target's distance d from the root, softened (below), is brought into the distances
//      the hinge's range allows, [d_lo, d_hi] (two_bone_reach), with
//      d(θ)² = l1² + l2² + 2 l1 l2 · r0·f(θ) = l1² + l2² + 2 l1 l2 ρ cos(θ − φ);
//   2. θ solves d(θ) = d: of the candidates φ ± acos(κ) those inside the range; of two, the one on
//      the side of φ holding the larger part of the range (a side fixed per chain, so the bend
//      never flips from one side to the other while both are open); when neither is inside (d
//      was brought to an end of [d_lo, d_hi]), the range's end whose distance is nearer d;
//   3. the root's rotation Q is the shortest arc from r0 that carries the local effector
//      e = l1 r0 + l2 f(θ) onto the target's direction t: reflecting e in the plane
//      perpendicular to r0 gives e'; the plane that reflects e' onto d·t has the normal
//      m ∝ e' − d·t, and Q = (reflection in m) ∘ (reflection in r0), a rotation about r0 × m that
//      takes r0 to u = −r0 + 2 (m·r0) m: exactly the shortest arc r0 → u. It is unique, so the
//      elbow never flips when the target crosses the pole's line, or passes to the other side of
//      the root. The one exception is the direction that needs u = −r0 (the upper bone pointing
//      exactly against its rest direction), where the shortest arc is undefined and the solve
//      jumps (to the rotation by π about any_perpendicular(r0)).
// So the hinge limit is honoured exactly (the forearm lies in the hinge plane, θ in range): a
// two-bone chain needs no iterative solver. A chain with a limit on its root joint, or a cone on
// its mid joint, is not for this solver (solves_two_bone is false): FABRIK takes it.
//
// Out of reach: the effector goes to the nearest distance the hinge allows, along the direction
// to the target (OutOfReach beyond [|l1 − l2|, l1 + l2], Limited inside it, where only the hinge
// holds it back). A target on the root takes the rest effector's direction.
//
// Soft IK ("soften" s in [0, 1], 0 = off; values outside are clamped): within the last s × d_hi
// of reach the effector's distance d becomes ds + (d_hi − ds)(1 − exp(−(d − ds) / (d_hi − ds))),
// with ds = max(d_hi (1 − s), d_lo): it approaches full extension smoothly (equal in value and
// slope at ds) and never snaps straight. A target held short this way reports Limited.
//
// Everything commutes with translation, rotation, uniform scale and mirroring of the whole
// problem (root, root frame, target, pole). Degenerate inputs take deterministic fallbacks,
// never NaN: zero-length bones, a zero pole, a hinge axis along r0 (the distance is then the same
// for every θ, and θ is the range's end nearest 0).
#pragma once
#include <span>

#include <glm/vec3.hpp>

#include "retarget/ik/ik_chain.h"
#include "retarget/method/reach.h"

namespace crowd::retarget {

struct TwoBoneOptions {
  glm::vec3 pole{0.0f, 0.0f, 1.0f};  // the way the mid joint bends at rest (positions' frame); any length
  float soften = 0.0f;               // fraction of the reach that is softened, [0, 1]
};

// Whether solve_two_bone takes `chain`: 2 bones, no limit on the root joint, and none or a hinge
// on the mid joint.
bool solves_two_bone(const IkChain& chain);

// The distances from `root` that solve_two_bone reaches, in every direction: [d_lo, d_hi] as
// above (for a chain without limits, [|l1 − l2|, l1 + l2]). `chain` must satisfy
// solves_two_bone (else std::invalid_argument).
ReachLimits two_bone_reach(const IkChain& chain, glm::vec3 pole, glm::vec3 root = glm::vec3(0.0f));

// positions (3): in, the root (kept); out, the solved pose. Throws std::invalid_argument unless
// solves_two_bone(chain) and positions has 3 entries. The result's iterations are 0.
IkResult solve_two_bone(const IkChain& chain, std::span<glm::vec3> positions, glm::vec3 target,
                        const TwoBoneOptions& options);

}  // namespace crowd::retarget
