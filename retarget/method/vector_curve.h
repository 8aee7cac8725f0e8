// VectorCurve: the ONE stored curve (paper II.B step 2, III.B): the vertices of the vectorized
// motion with their captured times, which of them are cusps, start and end, the motion surface
// and source grid, and the standard model's chain lengths. This small JSON file is the whole
// "database" that every character of a crowd is driven from.
//
// Contract: positions in metres in the standard model's chain-root frame; times in seconds,
// strictly increasing, the first vertex's time is the curve's start time. `start` and `end` index
// `vertices` (paper III.B: e_start / e_end); vertices are stored in playback order starting at
// `start`. For a closed curve playback wraps from the last vertex to the first.
#pragma once
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include <glm/vec3.hpp>

#include "retarget/method/curve.h"
#include "retarget/method/motion_surface.h"

namespace crowd::retarget {

struct CurveVertex {
  glm::vec3 position{0.0f};  // m
  float time = 0.0f;         // s, the captured time of the sample this vertex came from
  bool cusp = false;         // a dominant point (paper III.A), always kept as a vertex
  int source_index = -1;     // index of the RawCurve sample it came from (0-based), -1 unknown
};

// The source region's grid (paper III.C): M × N cells over the rectangle [u0, u1] × [v0, v1] of
// the motion surface's chart that bounds the curve (with a margin).
struct SourceGrid {
  int rows = 8;     // M, cells along v
  int columns = 8;  // N, cells along u
  float u0 = 0.0f, u1 = 1.0f, v0 = 0.0f, v1 = 1.0f;
};

struct VectorizeParameters {
  std::string cusp_method = "paper";  // "paper" (chord-length ratio) or "teh-chin"
  int k = 0;                          // paper: region of support; 0 for teh-chin
  float threshold = 0.0f;             // paper: curvature threshold
  std::string fit_method = "tangent"; // "tangent" or "least-squares"
  float distance = 0.0f;              // D (m): the fitting threshold
  std::string start = "smallest-x";   // "smallest-x" (the paper) or "curve-order"
  std::string measure = "k-cosine";   // teh-chin: "k-cosine", "k-curvature" or "1-curvature"
  int tangent_window = 2;             // tangent fit: samples each side for the tangent
};

struct VectorCurve {
  static constexpr int kVersion = 1;
  int dimension = 2;
  bool closed = false;
  std::vector<CurveVertex> vertices;
  int start = 0;
  int end = 0;
  float period = 0.0f;  // s, closed curves: one loop from vertices[start] back to it (> the span
                        // of the vertex times: the wrap segment takes the rest); 0 for open curves
  MotionSurface surface;
  SourceGrid grid;
  StandardModel model;
  VectorizeParameters parameters;  // how it was made, for the record
  float duration() const;          // s, playback length (closed: includes the wrap segment)
};

// JSON (format in docs/vector_curve.md). Round-trips exactly: floats are written with enough
// digits (max_digits10) to read back bit-identical. Reading is strict like scenes: unknown fields,
// wrong types, a wrong version, non-increasing times, start/end out of range are InputErrors
// naming the file, line and field. The writer refuses (InputError, naming the field) a curve that
// would not read back, e.g. non-increasing times or a closed curve without a period.
std::string write_vector_curve_json(const VectorCurve& curve);
VectorCurve parse_vector_curve_json(std::string_view text, const std::string& source);
VectorCurve load_vector_curve(const std::filesystem::path& path);

}  // namespace crowd::retarget
