// Building the ONE stored curve (paper II.B steps 1–3 and 6, III.A–C): a RawCurve is vectorized
// (cusps, then tangent or least-squares line fitting), its motion surface is fitted from the
// curve's shape, and the source grid is laid over the curve's region of that surface. The result
// is everything a crowd needs; the raw samples are not kept.
#pragma once
#include "retarget/method/curve.h"
#include "retarget/method/motion_surface.h"
#include "retarget/method/vector_curve.h"
#include "retarget/method/vectorize.h"

namespace crowd::retarget {

struct VectorCurveOptions {
  VectorizeOptions vectorize;
  SurfaceFitOptions surface;
  int grid_rows = 8;        // M: cells along the surface's v
  int grid_columns = 8;     // N: cells along u
  float grid_margin = 0.1f; // fraction of the curve's chart extent added on each side
};

struct BuiltVectorCurve {
  VectorCurve curve;
  Vectorization vectorization;  // how the raw samples were used (for metrics and plots)
};

// The standard model's chain root is the origin of the curve's frame (retarget/method/curve.h). Throws
// InputError for bad parameters (naming them) or a curve that cannot be vectorized.
BuiltVectorCurve build_vector_curve(const RawCurve& raw, const VectorCurveOptions& options);

}  // namespace crowd::retarget
