// Vectorization (paper II.B step 2, III.B and IV.A): a RawCurve becomes the few vertices of the
// stored VectorCurve.
//
// 1. Playback order (retarget/method/playback_order.h): the start e_start and end e_end (paper step 3).
// 2. Cusps (retarget/method/cusps.h, paper III.A): found on the curve in its captured order, by the
//    paper's chord-length ratio (k, threshold) or by Teh–Chin (parameter-free).
// 3. Line fitting, each stretch between consecutive breaks on its own; the breaks are the start,
//    the cusps and the end (open) or the start again (closed), and all of them are vertices.
//    - Tangent (paper III.B, default): from the stretch's first sample draw the tangent; walk on
//      until a sample lies at distance ≥ D from that tangent line; it becomes a vertex and the
//      next tangent is drawn there; the stretch's last sample ends it. (The paper says "d = D";
//      samples are discrete, so the first one that reaches D is taken: on a smooth curve the
//      polyline then strays about D / 4 from it.)
//      Tangent at sample p: the direction of the chord from sample p − w to sample p + w
//      (w = tangent_window), a central difference that averages out capture noise; clipped at
//      cusps and at an open curve's ends, so that the tangent at a cusp sees only its own side of
//      the corner (one-sided there). A closed curve's start is not a break for the tangent unless
//      it is a cusp. A zero chord (the window closes on itself) falls back to the nearest step of
//      non-zero length; with none, the distance to the sample itself is used.
//    - Least squares (paper IV.A, option): grow a segment sample by sample while the least-squares
//      line of its samples (principal axis through their centroid) keeps every one of them within
//      D; the last sample that fits ends the segment and starts the next.
//    In both, a vertex is a sample (not its projection on a fitted line), so it keeps its
//    captured time and playback keeps the captured speed.
// 4. The guarantee: every raw sample lies within D of the polyline's segment between the two
//    vertices that bracket it in playback order. The tangent fit measures D to a line through a
//    stretch's vertex, not to the chord that the polyline draws, so a chord may stray further
//    (up to about 2 D on a smooth arc, more at a sharp turn inside a stretch); such a segment is
//    split at its farthest sample, and the halves again, until every sample is within D.
// Closed curves: vertices run in playback order from the start; the segment from the last
// vertex back to the start is implicit (VectorCurve's wrap segment).
// Properties: a straight stretch gives its two ends only; a polygon sampled along its sides,
// with its corners as cusps, gives its corners (and the start where it is not a corner).
//
// Contract: the curve must satisfy RawCurve's contract (≥ 3 samples, strictly increasing times)
// and move (a curve whose samples are all one point is an InputError that says so); options are
// validated: D > 0 and finite ("distance"), tangent_window ≥ 1, the chord-ratio k and
// threshold as in validate_chord_ratio_parameters ("k", "threshold"). Violations are InputError
// naming the parameter.
#pragma once
#include <string>
#include <string_view>
#include <vector>

#include "retarget/method/curve.h"
#include "retarget/method/cusps.h"
#include "retarget/method/playback_order.h"
#include "retarget/method/vector_curve.h"

namespace crowd::retarget {

enum class CuspMethod { ChordRatio, TehChin };
enum class FitMethod { Tangent, LeastSquares };

struct VectorizeOptions {
  StartRule start = StartRule::SmallestX;
  CuspMethod cusp_method = CuspMethod::ChordRatio;
  ChordRatioParameters chord_ratio;                        // CuspMethod::ChordRatio
  SignificanceMeasure measure = SignificanceMeasure::KCosine;  // CuspMethod::TehChin
  FitMethod fit = FitMethod::Tangent;
  float distance = 0.0f;   // D (m), > 0: no default, it depends on the curve's size and noise
  int tangent_window = 2;  // w (samples each side), FitMethod::Tangent; ≥ 1
};

// A tangent line the tangent fit drew (paper III.B, Fig. 3): through the sample at playback
// position `position`, along unit `direction` (zero when every sample in reach coincides).
struct FittedTangent {
  int position = 0;
  glm::vec3 direction{0.0f};
};

struct Vectorization {
  PlaybackOrder playback;
  std::vector<FittedTangent> tangents;  // FitMethod::Tangent: every tangent, in playback order
  CuspDetection cusps;          // sample indices of the RawCurve, in its captured order
  std::vector<int> vertices;    // RawCurve sample index of each vertex, in playback order
  std::vector<int> positions;   // playback position of each vertex (positions.front() == 0)
  std::vector<bool> is_cusp;    // per vertex
};

Vectorization vectorize(const RawCurve& curve, const VectorizeOptions& options);

// The vertices as stored in a VectorCurve: position and playback time of the sample, its cusp flag
// and its sample index. `vectorization` must come from vectorize(curve, ...).
std::vector<CurveVertex> vector_vertices(const RawCurve& curve, const Vectorization& vectorization);

// The options as recorded in VectorCurve::parameters.
VectorizeParameters recorded_parameters(const VectorizeOptions& options);

std::string to_string(CuspMethod method);  // "paper", "teh-chin"
std::string to_string(FitMethod method);   // "tangent", "least-squares"
std::string to_string(StartRule rule);     // "smallest-x", "curve-order"
// The inverses; anything else is an InputError naming `where` and the accepted names.
CuspMethod parse_cusp_method(std::string_view name, const std::string& where);
FitMethod parse_fit_method(std::string_view name, const std::string& where);
StartRule parse_start_rule(std::string_view name, const std::string& where);

}  // namespace crowd::retarget
