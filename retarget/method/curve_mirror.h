// The stored curve mirrored across the YZ plane of its frame (x → −x): what a character's other
// arm follows when a scene drives the mirror chain (scenes/README.md, kinds[].mirror_chain).
//
// Exactly mirror-equivariant: every vertex and the surface are reflected, and the chart keeps its
// orientation by negating u (u_axis' = −M·u_axis, v_axis' = M·v_axis, so cross(u', v') = M·w
// and the reflected surface's normal is the reflected normal); the grid's u-range is negated and
// swapped to match. Sampling the mirrored curve gives the reflected sample, bit for bit.
#pragma once
#include <glm/vec3.hpp>

#include "retarget/method/vector_curve.h"

namespace crowd::retarget {

inline glm::vec3 mirror_x(glm::vec3 p) { return {-p.x, p.y, p.z}; }

VectorCurve mirror_vector_curve(const VectorCurve& curve);

// A surface and a grid mirrored the same way (a mirror chain's target patch).
MotionSurface mirror_surface(const MotionSurface& surface);
SourceGrid mirror_grid(const SourceGrid& grid);

}  // namespace crowd::retarget
