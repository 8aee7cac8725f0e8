// Whether every coordinate of a point is a finite number: the first check the method's steps make
// of what they are given (a NaN or infinity would otherwise come back as a pose reported as
// success).
#pragma once
#include <cmath>

#include <glm/vec3.hpp>

namespace crowd::retarget {

inline bool finite(glm::vec3 p) { return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z); }

}  // namespace crowd::retarget
