// Quality of a set of dominant points on a curve (the measures of the dominant-point literature
// that started with Teh and Chin 1989, used to compare cusp detectors and vectorizations):
//   - points n and dominant points n_d;
//   - compression ratio CR = n / n_d;
//   - integral square error ISE = Σ e_j², e_j the distance of sample j to the line through the
//     two dominant points that bracket it (along the curve);
//   - maximum error E_max = max e_j;
//   - figure of merit FOM = CR / ISE.
// Decisions:
//   - e_j is measured, by default, to the infinite line through the bracketing pair, as in the
//     literature (this reproduces the published ISE 5.01 of Wu's 17 points on the chromosome
//     curve); when the pair coincides, to that point. In 3D, the distance to the line in space.
//     ErrorMeasure::Segment measures it to the segment between the pair instead (the polyline a
//     VectorCurve plays): never less than the line distance, and what the vectorization's
//     guarantee (retarget/method/vectorize.h) bounds by D.
//   - Open curves: both end samples are always dominant (a polyline cannot leave them out); they
//     are added when missing and n_d counts them. Closed curves: the last dominant point brackets
//     the samples up to the first one around the wrap; at least 2 dominant points.
//   - ISE = 0 (every sample on its chord) makes FOM infinite: reported as no value (nullopt), so
//     that it prints as JSON null; likewise an ISE so small that CR / ISE overflows a double.
// Contract: indices 0-based, strictly increasing, in [0, n); points finite, at least 3. Anything
// else is an InputError naming the offending index ("dominant[3]: ...").
#pragma once
#include <optional>
#include <span>
#include <string>
#include <string_view>

#include <glm/vec3.hpp>

namespace crowd::retarget {

struct DominantPointMetrics {
  int points = 0;
  int dominant = 0;
  double compression_ratio = 0.0;
  double integral_square_error = 0.0;       // in squared units of the points (m²)
  double max_error = 0.0;                   // in units of the points (m)
  std::optional<double> figure_of_merit;    // nullopt when the ISE is 0 (FOM infinite)
};

enum class ErrorMeasure { Line, Segment };

std::string to_string(ErrorMeasure measure);  // "line", "segment"
// The inverse; anything else is an InputError naming `where` and the accepted names.
ErrorMeasure parse_error_measure(std::string_view name, const std::string& where);

DominantPointMetrics dominant_point_metrics(std::span<const glm::vec3> points, bool closed,
                                            std::span<const int> dominant, ErrorMeasure measure = ErrorMeasure::Line);

}  // namespace crowd::retarget
