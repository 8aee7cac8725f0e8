// The reachable area of a chain with joint limits (paper IV.B: "only in the area within the
// scope the point can be effective"), as the sector of retarget/method/reach.h that the solver driving
// the chain really reaches. Bone lengths alone overstate it: a tentacle whose joints bend 35° at
// most cannot fold back onto its base, nor lean far from the vertical; an elbow that never
// straightens past its rest bend stops short of the full length.
//
//   - Two-bone chains solved analytically (retarget/ik/ik_two_bone.h): exact, two_bone_reach.
//   - Chains without limits: the shell of their lengths, exact (retarget/method/reach.h, chain_reach).
//   - Other limited chains (FABRIK or CCD with hinges and cones) have no closed form. Their
//     sector is estimated conservatively against the solver itself, from the rest pose, with the
//     scene's tolerance and iteration cap (a target counts as reached when the solver ends
//     within the tolerance of it):
//       1. Along 2 + (kRings − 1) × kAzimuths directions about the axis (the direction from the
//          root to the rest effector), on rings kRingStep apart from the axis to its antipode,
//          the distances the solver reaches are sampled at kDistanceSamples steps out to the
//          chain's length; each direction's longest run of reached samples gives its interval,
//          its ends refined by bisection.
//       2. A ring's interval is the intersection of its directions'; a band of rings j0 … j1 (a
//          cone about the axis when j0 = 0, every direction when it also reaches the antipode)
//          takes the intersection of its rings'; of these the largest by volume,
//          (cos ψ_low − cos ψ_high)(max³ − min³), is kept. A band need not hold the axis: a
//          tentacle reaches worst straight along its rest line, where it would have to curl up.
//       3. It is shrunk by kMargin of its thickness and of its angular width at each side, then
//          checked at kCheckPoints points spread through it; every point the solver misses
//          moves the band's edge nearest to it (in the band's own coordinates) past it by
//          kShrink / 2 of the band, so a patch the solver handles badly is cut out wherever it
//          sits (near a tentacle's rest line a cone becomes a band), at most kChecks times.
//          What remains is reported: every miss inside it is still counted by the crowd's
//          statistics.
//     The estimate depends on the chain's shape (limits, rest directions, length ratios), so a
//     crowd works it out once per kind and chain and scales it by each character's length
//     (scaled_reach), for characters whose chain is a scaled copy of the kind's.
#pragma once
#include <glm/vec3.hpp>

#include "retarget/ik/ik_chain.h"
#include "retarget/method/reach.h"

namespace crowd::retarget {

enum class ChainSolverKind { TwoBone, Fabrik, Ccd };

// The sector the chain's solver reaches, about the chain's root (rig.rest_positions.front()),
// in the chain-root frame (the root at the origin). `pole` is the two-bone solver's; `ik` the
// iterative solvers' tolerance and cap. Deterministic.
ReachLimits solver_reach(const ChainRig& rig, ChainSolverKind solver, glm::vec3 pole, const IkOptions& ik);

}  // namespace crowd::retarget
