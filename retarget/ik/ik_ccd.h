// Cyclic Coordinate Descent (Wang and Chen, "A combined optimization method for solving the
// inverse kinematics problem of mechanical manipulators", IEEE Trans. Robotics and Automation
// 7(4), 1991): the alternative to FABRIK for chains of any length (a scene picks it per kind),
// with the same interface, frames and limits (retarget/ik/ik_chain.h). Per-frame kernel: works in
// the caller's spans, never allocates.
//
// Decisions taken here:
//  - One iteration is one sweep from the joint next to the effector back to the root; at each
//    joint the rest of the chain turns rigidly by the shortest arc that points the effector at
//    the target.
//  - Limits: after each turn the bones from that joint outward are re-placed in their parent
//    frames with limits applied (ik_detail::place_outward), since turning a joint changes the
//    frames of everything beyond it. The sweep ends at the root, which re-places the whole
//    chain, so the returned pose meets every limit exactly and every bone has its exact length.
//    This costs O(n²) per sweep, nothing for the chains of at most a few dozen bones it serves.
//  - Seed, out-of-reach straightening, early exit and determinism as for FABRIK
//    (retarget/ik/ik_fabrik.h). A joint that coincides with the effector or the target turns no
//    further.
//  - When to choose it: CCD handles limits well (each joint turns on its own, so a limit never
//    fights the pass), but converges slowly for long chains near full extension, where it curls
//    the joints next to the effector first; FABRIK is the better default without limits.
#pragma once
#include <span>

#include <glm/vec3.hpp>

#include "retarget/ik/ik_chain.h"

namespace crowd::retarget {

// Solves `chain` for `target`; the contract of solve_fabrik (retarget/ik/ik_fabrik.h).
IkResult solve_ccd(const IkChain& chain, glm::vec3 target, const IkOptions& options,
                   std::span<glm::vec3> positions);

}  // namespace crowd::retarget
