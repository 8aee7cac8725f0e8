// Reachability (paper IV.B: "the movement of virtual arm has the problem of reach ability, we
// must limit the area of mapping motion curve, and only in the area within the scope the point
// can be effective"). The reachable area is modelled as a sector of a spherical shell about the
// chain root: distances [min_reach, max_reach], directions between min_angle and max_angle from
// `axis` (a cone, or a band about the axis when min_angle > 0).
//   - A chain without joint limits reaches exactly the shell of its bone lengths l_i, in every
//     direction (chain_reach):
//       max_reach = Σ l_i,   min_reach = max(0, 2 · max_i l_i − Σ l_i)
//     (the longest bone folded back over all the others).
//   - A chain with limits reaches less: retarget/method/limited_reach.h works its sector out (exactly
//     for a two-bone chain with an elbow hinge, by an estimate checked against the solver for
//     others).
// A mapped curve point outside the sector is moved to the nearest point of it along its ray
// (distance) after turning it onto the sector's cone (direction).
//
// Decisions: the move keeps the point's direction when only the distance is out, which is the
// nearest reachable point for a spherical shell; a direction outside the band turns toward it in
// the plane of the axis and the point (a point on the axis line itself: in the plane of the axis
// and the fallback direction). A point exactly at the root (with min_reach > 0) has no direction
// and goes to root + min_reach · the fallback direction (turned into the band). A point within
// kReachTolerance (relative) of the shell or kConeTolerance of the cone counts as reachable and is
// left alone, so clamping is idempotent: a clamped point, whose distance is the bound up to float
// rounding, is not counted as moved again (this holds when coordinates are of the order of the
// reach, as in the chain-root frame the pipeline clamps in).
#pragma once
#include <span>

#include <glm/vec3.hpp>

namespace crowd::retarget {

inline constexpr float kReachTolerance = 1e-6f;  // relative to the bound being tested
inline constexpr float kConeTolerance = 1e-6f;   // rad
inline constexpr float kAllDirections = 3.14159265f;  // a max_angle that holds every direction

struct ReachLimits {
  glm::vec3 root{0.0f};   // chain root, in the frame of the points (m)
  float min_reach = 0.0f; // m, 0 <= min_reach <= max_reach
  float max_reach = 0.0f; // m
  glm::vec3 axis{0.0f, 1.0f, 0.0f};  // unit: the sector's centre direction
  float min_angle = 0.0f;            // rad, [0, max_angle]: directions at least this far from `axis`
  float max_angle = kAllDirections;  // rad, (0, π]: directions within this of `axis`
  // Unit direction used for a point exactly at the root: straight down, where an arm or leg
  // hangs at rest, and inside the XY plane of 2D curves.
  glm::vec3 fallback_direction{0.0f, -1.0f, 0.0f};
};

// Whether `point` lies in the sector (within the tolerances). Does not allocate or throw.
bool within_reach(glm::vec3 point, const ReachLimits& limits);

// The sector scaled about its root by `factor` (> 0): distances times factor, directions kept.
ReachLimits scaled_reach(const ReachLimits& limits, float factor);

// The sector with `fraction` of its thickness taken off each end, and of its angular width off
// each edge that limits directions (an open edge, 0 or π, stays).
ReachLimits shrunk_reach(const ReachLimits& limits, float fraction);

// Whether the sector leaves out some directions (max_angle < π or min_angle > 0).
bool limits_directions(const ReachLimits& limits);

// The reach of a chain about `root`. Throws InputError when the chain is empty or a length is
// negative or not finite.
ReachLimits chain_reach(std::span<const float> bone_lengths, glm::vec3 root = glm::vec3(0.0f));

// Moves `point` into the sector (see the decisions above) when it lies outside it beyond the
// tolerances; returns whether it moved. Does not allocate or throw; `limits`
// must satisfy its field contract (chain_reach's result does).
bool clamp_to_reach(glm::vec3& point, const ReachLimits& limits);

// Clamps every point in place; returns the fraction of points moved (the reported "clamped
// fraction"), 0 for an empty span.
float clamp_to_reach(std::span<glm::vec3> points, const ReachLimits& limits);

}  // namespace crowd::retarget
