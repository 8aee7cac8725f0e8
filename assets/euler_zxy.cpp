// Quaternion -> BVH Euler angles, order Zrotation Xrotation Yrotation (R = Rz · Rx · Ry).
//
// With R = Rz(z) Rx(x) Ry(y), row 2 of R is (−cos x sin y, sin x, cos x cos y): x comes from
// atan2(sin x, |cos x|), well conditioned at every x (an arcsine of R21 loses half the digits
// near ±90°), and y from row 2 as long as cos x is not negligible. z is then the angle of
// R · Ry(y)ᵀ · Rx(x)ᵀ, a rotation about Z: whatever rounding went into x and y, z absorbs it, so
// the three angles rebuild R to double precision even where y's atan2 sees mostly noise.
#include <cmath>

#include <glm/gtc/quaternion.hpp>
#include <glm/mat3x3.hpp>

#include "assets/animation_export.h"

namespace crowd::assets {
namespace {

constexpr double kDegreesPerRadian = 180.0 / 3.14159265358979323846;
// cos x below this is gimbal lock: y is set to 0. Rebuilding then misses R by at most
// π · kGimbalCosine rad (the y turn left to z about an axis kGimbalCosine off Z), and a float
// quaternion of an exact lock carries rounding noise of about 1e-8 here, which must not turn
// into an arbitrary y.
constexpr double kGimbalCosine = 1e-7;

}  // namespace

EulerZxy euler_zxy_degrees(const glm::dquat& rotation) {
  const glm::dmat3 m = glm::mat3_cast(glm::normalize(rotation));  // m[column][row]
  const double r20 = m[0][2], r21 = m[1][2], r22 = m[2][2];
  const double cos_x = std::hypot(r20, r22);
  const double x = std::atan2(r21, cos_x);
  const double y = cos_x < kGimbalCosine ? 0.0 : std::atan2(-r20, r22);
  const glm::dmat3 rest = m * glm::transpose(glm::mat3_cast(glm::angleAxis(x, glm::dvec3(1, 0, 0)) *
                                                            glm::angleAxis(y, glm::dvec3(0, 1, 0))));
  const double z = std::atan2(rest[0][1], rest[0][0]);
  return {z * kDegreesPerRadian, x * kDegreesPerRadian, y * kDegreesPerRadian};
}

}  // namespace crowd::assets
