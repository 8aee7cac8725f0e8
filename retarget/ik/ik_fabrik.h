// FABRIK, Forward And Backward Reaching Inverse Kinematics (Aristidou and Lasenby, "FABRIK: A
// fast, iterative solver for the Inverse Kinematics problem", Graphical Models 73(5), 2011): the
// CPU reference for chains of any length (the paper's IV.B IK solver for the general
// chain). Per-frame kernel: works in the caller's spans, never allocates.
//
// Decisions the FABRIK paper leaves open, taken here:
//  - Joint limits (retarget/ik/ik_chain.h: bone i's limit in its parent frame G_{i-1}) are applied
//    per joint in both passes. Outward (root to tip) each parent frame is already final, so the
//    limit is applied exactly; this pass ends every iteration, so the returned pose always meets
//    every limit. Inward (tip to root) bone i's limit is applied against the parent bone that
//    joint i would form with the old position of joint i - 1 (the old frames are still valid
//    there). Without it a one-sided hinge (an elbow bending 0 … 170°) that the inward pass bent
//    the wrong way would be clamped straight by every outward pass and never recover; with it,
//    most limited targets are reached (tests/retarget/ik_fabrik_test.cpp). Inward limits cost
//    O(n) each (the old frame is rebuilt from the root), so a fully limited chain costs O(n²)
//    per iteration.
//  - The seed is the caller's current pose; it is first made valid (exact lengths, limits) by
//    one outward pass. Seeding with the rest pose every frame makes the solution a function of
//    the target alone (no history, no frame-to-frame drift); seeding with the previous frame's
//    pose converges in fewer iterations. The same inputs give bit-identical outputs (on one build).
//  - A target beyond the chain's length with no limits on the chain: the chain is laid straight
//    toward it without iterating (the exact optimum; no jitter between frames).
//  - Early exit: as soon as the effector is within the tolerance, or when an iteration moves
//    the effector by less than 1e-3 × tolerance (stalled: out of reach, or held by limits).
//  - A zero-length bone keeps its two joints together; bones with no direction take a fallback
//    (inward: toward the root; outward: the rest direction in the parent frame), never NaN.
#pragma once
#include <span>

#include <glm/vec3.hpp>

#include "retarget/ik/ik_chain.h"

namespace crowd::retarget {

// Solves `chain` for `target`. positions (n + 1): in, the seed pose (positions[0] is the chain
// root and stays where it is); out, the solved pose, with every bone exactly its length (to
// float rounding) and every limit met. Throws std::invalid_argument on mismatched span sizes and
// InputError on a negative or non-finite length (retarget/method/reach.h's chain_reach).
IkResult solve_fabrik(const IkChain& chain, glm::vec3 target, const IkOptions& options,
                      std::span<glm::vec3> positions);

}  // namespace crowd::retarget
