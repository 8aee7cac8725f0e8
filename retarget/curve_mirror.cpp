#include "retarget/curve_mirror.h"

namespace crowd::retarget {

VectorCurve mirror_vector_curve(const VectorCurve& curve) {
  VectorCurve mirrored = curve;
  for (auto& vertex : mirrored.vertices) vertex.position = mirror_x(vertex.position);
  MotionSurface& surface = mirrored.surface;
  surface.origin = mirror_x(surface.origin);
  surface.center = mirror_x(surface.center);
  surface.u_axis = -mirror_x(surface.u_axis);
  surface.v_axis = mirror_x(surface.v_axis);
  mirrored.grid.u0 = -curve.grid.u1;
  mirrored.grid.u1 = -curve.grid.u0;
  return mirrored;
}

}  // namespace crowd::retarget
