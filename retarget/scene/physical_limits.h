// The range of every number the program reads (scenes, skeletons, stored curves, curve samples,
// BVH and glTF files, after conversion to metres), documented in scenes/README.md. Inside it the
// method's single-precision arithmetic (squares of lengths, products of scales and offsets, on
// the CPU and the GPU alike) stays finite; outside it a typo would come back as NaN poses
// reported as success.
#pragma once

namespace crowd::retarget {

// |x| <= this for every coordinate, length, angle, time, rate and factor read: 1,000 km, far
// beyond any crowd, and a square of it (1e12) is far below the float range.
inline constexpr float kMaxMagnitude = 1e6f;
// Characters' overall and limb size factors: below a thousandth a bone has no length the solver
// can turn.
inline constexpr float kMinScale = 1e-3f;
// motion.tolerance (m): below this no float position can be told apart at a crowd's scale.
inline constexpr float kMinTolerance = 1e-7f;

}  // namespace crowd::retarget
