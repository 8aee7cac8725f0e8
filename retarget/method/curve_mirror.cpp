#include "retarget/method/curve_mirror.h"

namespace crowd::retarget {

MotionSurface mirror_surface(const MotionSurface& surface) {
  MotionSurface mirrored = surface;
  mirrored.origin = mirror_x(surface.origin);
  mirrored.center = mirror_x(surface.center);
  mirrored.u_axis = -mirror_x(surface.u_axis);
  mirrored.v_axis = mirror_x(surface.v_axis);
  return mirrored;
}

SourceGrid mirror_grid(const SourceGrid& grid) {
  SourceGrid mirrored = grid;
  mirrored.u0 = -grid.u1;
  mirrored.u1 = -grid.u0;
  return mirrored;
}

VectorCurve mirror_vector_curve(const VectorCurve& curve) {
  VectorCurve mirrored = curve;
  for (auto& vertex : mirrored.vertices) vertex.position = mirror_x(vertex.position);
  mirrored.surface = mirror_surface(curve.surface);
  mirrored.grid = mirror_grid(curve.grid);
  return mirrored;
}

}  // namespace crowd::retarget
