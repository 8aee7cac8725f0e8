// Joint limits for the CPU reference IK (the judge of the GPU solve). The paper's arm (IV.B) is
// set up with 3ds Max's IK solver and states no limits; these two kinds are ours: a hinge (one
// axis, a range of angles) and a cone (a swing limit about an axis).
//
// What a limit bounds. The limit of joint j bounds the direction of the bone from j to its child
// (j's outgoing bone; skeleton files allow a limit only on a joint with exactly one child),
// measured in j's parent frame: the frame of j's parent joint, which turns with the bone that
// ends at j (for a chain's root, the frame its parent holds still while the chain is solved).
// Rest rotations are identity, so at rest that frame is the character's, and the outgoing bone's
// rest direction is its child's rest offset, normalised.
//
// Hinge: the bone may point along rotate_about(rest, axis, θ) for θ in [min_angle, max_angle]
//   (radians, right-handed about `axis`, 0 = the rest direction). `axis` is unit and
//   perpendicular to the rest direction; apply_joint_limit uses only the part of the rest
//   direction perpendicular to the axis, so a slightly oblique axis cannot produce a non-unit
//   direction.
// Cone:  the angle between the bone and `axis` (unit) is at most max_angle (radians, [0, π]).
//
// Clamping takes the nearest allowed direction on the unit sphere (the shortest arc): for a
// hinge the direction is projected into the hinge plane and, when its angle lies outside the
// range, moved to the nearer end of the range measured around the circle.
#pragma once
#include <glm/vec3.hpp>

namespace crowd::retarget {

enum class LimitKind { None, Hinge, Cone };

struct JointLimit {
  LimitKind kind = LimitKind::None;
  glm::vec3 axis{0.0f, 1.0f, 0.0f};  // unit, in the parent frame
  float min_angle = 0.0f;            // rad, hinge only, in [-π, max_angle]
  float max_angle = 0.0f;            // rad; hinge: in [min_angle, π]; cone: half-angle in [0, π]
};

struct LimitedDirection {
  glm::vec3 direction{0.0f};  // unit, in the parent frame
  bool active = false;        // the limit moved the direction (by more than kLimitSlack)
};

// Directions within this angle (rad) of the allowed set count as inside it: the slack that float
// rounding needs so that clamping an already clamped direction reports no activity.
inline constexpr float kLimitSlack = 1e-5f;

// The nearest direction `limit` allows to `direction` (unit, parent frame). `rest_direction` is
// the bone's unit rest direction in the parent frame (the hinge's θ = 0; the cone's fallback
// when `direction` is exactly opposite its axis). LimitKind::None returns `direction`. Never
// allocates; total on finite input.
LimitedDirection apply_joint_limit(const JointLimit& limit, glm::vec3 rest_direction, glm::vec3 direction);

// The hinge angle of `direction`: the signed angle (rad, in [-π, π]) about unit `axis` from the
// rest direction's projection to `direction`'s projection onto the hinge plane; 0 when
// `direction` is along the axis.
float hinge_angle(glm::vec3 axis, glm::vec3 rest_direction, glm::vec3 direction);

// How far `direction` (unit) leaves the hinge plane of unit `axis`: the angle (rad, [0, π/2])
// between the direction and the plane.
float hinge_plane_deviation(glm::vec3 axis, glm::vec3 direction);

}  // namespace crowd::retarget
