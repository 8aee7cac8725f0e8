// Unit directions and the rotations between them, the small vocabulary the CPU reference IK
// and the joint limits are written in. Every function here is
// total: on any finite input it returns a finite, unit (or identity) result, never NaN, and the
// degenerate cases (zero vectors, opposite directions) take a stated, deterministic fallback.
#pragma once
#include <glm/gtc/quaternion.hpp>
#include <glm/vec3.hpp>

namespace crowd::retarget {

// Vectors shorter than this (m) have no direction: well above the point where squaring a float
// underflows, well below any bone or distance the method works with.
inline constexpr float kMinDirectionLength = 1e-12f;

// `v` scaled to unit length, or `fallback` (expected unit) when `v` is shorter than
// kMinDirectionLength.
glm::vec3 safe_normalize(glm::vec3 v, glm::vec3 fallback);

// A unit vector perpendicular to `v` (any length > 0; a zero `v` gives +X): the cross product of
// `v` with the coordinate axis it is least aligned with, so it is deterministic and well
// conditioned.
glm::vec3 any_perpendicular(glm::vec3 v);

// Angle between two directions (any lengths), radians in [0, π]; 0 when either is zero. Computed
// with atan2, accurate near 0 and π where acos is not.
float angle_between(glm::vec3 a, glm::vec3 b);

// The shortest-arc rotation taking unit `from` to unit `to` (axis along from × to). Directions
// within 1e-7 rad of each other give the identity; directions within 1e-7 rad of opposite have
// no unique shortest arc and give the rotation by π about any_perpendicular(from).
glm::quat minimal_rotation(glm::vec3 from, glm::vec3 to);

// `direction` rotated by `angle` radians about unit `axis`, right-handed (Rodrigues' formula).
glm::vec3 rotate_about(glm::vec3 direction, glm::vec3 axis, float angle);

}  // namespace crowd::retarget
