#include "retarget/method/vectorize.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include "retarget/scene/float_text.h"
#include "retarget/scene/input_error.h"
#include "retarget/method/segment_distance.h"
#include "retarget/method/symmetric_eigen.h"

namespace crowd::retarget {
namespace {

using DVec3 = glm::dvec3;

// The samples in playback order, indexed by unwrapped playback position: on a closed curve
// position n is the start again, and positions before 0 or past n wrap.
class PlayedCurve {
 public:
  PlayedCurve(const RawCurve& curve, const PlaybackOrder& playback) : closed_(curve.closed) {
    points_.reserve(playback.order.size());
    for (const int sample : playback.order) points_.emplace_back(curve.points[sample]);
  }
  int size() const { return static_cast<int>(points_.size()); }
  bool closed() const { return closed_; }
  DVec3 operator[](int position) const {
    const int n = size();
    return points_[((position % n) + n) % n];
  }

 private:
  std::vector<DVec3> points_;
  bool closed_;
};

// A stretch between two breaks [first, last] (playback positions). Tangent windows stay inside
// [lo_limit, hi_limit]: the stretch itself where it ends at a cusp or an open curve's end, the
// neighbouring stretch up to its cusp where a closed curve's start (not a cusp) is crossed.
struct Stretch {
  int first;
  int last;
  int lo_limit;
  int hi_limit;
};

// Distance from q to the line through p along `direction` (unit, or zero: distance to p).
double distance_to_line(DVec3 q, DVec3 p, DVec3 direction) {
  const DVec3 offset = q - p;
  return glm::length(offset - glm::dot(offset, direction) * direction);
}

DVec3 unit_or_zero(DVec3 v) { return glm::dot(v, v) > 0.0 ? v / glm::length(v) : DVec3(0.0); }

// The tangent direction at position p (unit, or zero when every sample in reach coincides).
DVec3 tangent(const PlayedCurve& curve, const Stretch& stretch, int p, int window) {
  const int lo = std::max(p - window, stretch.lo_limit);
  const int hi = std::min(p + window, stretch.hi_limit);
  if (const DVec3 chord = unit_or_zero(curve[hi] - curve[lo]); glm::dot(chord, chord) > 0.0) return chord;
  for (int step = 1; p + step <= hi || p - step >= lo; ++step) {
    if (p + step <= hi)
      if (const DVec3 d = unit_or_zero(curve[p + step] - curve[p]); glm::dot(d, d) > 0.0) return d;
    if (p - step >= lo)
      if (const DVec3 d = unit_or_zero(curve[p] - curve[p - step]); glm::dot(d, d) > 0.0) return d;
  }
  return DVec3(0.0);
}

// Paper III.B on one stretch: appends the vertices after stretch.first, up to and including last.
void fit_tangents(const PlayedCurve& curve, const Stretch& stretch, double distance, int window,
                  std::vector<int>& positions, std::vector<FittedTangent>& tangents) {
  int p = stretch.first;
  DVec3 direction = tangent(curve, stretch, p, window);
  tangents.push_back({p, glm::vec3(direction)});
  for (int j = p + 1; j < stretch.last; ++j) {
    if (distance_to_line(curve[j], curve[p], direction) < distance) continue;
    positions.push_back(j);
    p = j;
    direction = tangent(curve, stretch, p, window);
    tangents.push_back({p, glm::vec3(direction)});
  }
  positions.push_back(stretch.last);
}

// Largest distance of the samples first..last to their least-squares line.
double least_squares_error(const PlayedCurve& curve, int first, int last) {
  const DVec3 origin = curve[first];  // centred on a sample, so large coordinates do not cancel
  DVec3 centroid(0.0);
  for (int j = first; j <= last; ++j) centroid += curve[j] - origin;
  centroid /= static_cast<double>(last - first + 1);
  Matrix3d covariance{};
  for (int j = first; j <= last; ++j) {
    const DVec3 d = curve[j] - origin - centroid;
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) covariance[r][c] += d[r] * d[c];
  }
  const DVec3 axis = unit_or_zero(symmetric_eigen(covariance).vectors[2]);  // the principal axis
  double worst = 0.0;
  for (int j = first; j <= last; ++j)
    worst = std::max(worst, distance_to_line(curve[j] - origin, centroid, axis));
  return worst;
}

// Paper IV.A on one stretch: appends the segment ends after stretch.first, up to and including last.
void fit_least_squares(const PlayedCurve& curve, const Stretch& stretch, double distance, std::vector<int>& positions) {
  int first = stretch.first;
  for (int end = first + 2; end <= stretch.last; ++end) {
    if (least_squares_error(curve, first, end) <= distance) continue;
    positions.push_back(end - 1);
    first = end - 1;
  }
  positions.push_back(stretch.last);
}

// The guarantee (vectorize.h, step 4): appends to `out` the vertices after `first` up to and
// including `last`, splitting the segment at its farthest sample while one lies beyond D.
// Distances closer than this times the coordinates' magnitude are ties, broken toward the earlier
// sample: about 8 float steps, what rounding the input points can move a distance by, so that a
// moved copy of a curve cannot pick the other of two (nearly) symmetric samples.
constexpr double kTieFraction = 1e-6;

double magnitude(DVec3 p) { return std::max({std::abs(p.x), std::abs(p.y), std::abs(p.z)}); }

void split_to_distance(const PlayedCurve& curve, int first, int last, double distance, std::vector<int>& out) {
  int farthest = -1;
  double worst = 0.0;
  const double tie = kTieFraction * std::max(magnitude(curve[first]), magnitude(curve[last]));
  for (int j = first + 1; j < last; ++j) {
    const double d = distance_to_segment(curve[j], curve[first], curve[last]);
    if (d > distance && (farthest < 0 || d > worst + tie + kTieFraction * magnitude(curve[j]))) {
      worst = d;
      farthest = j;
    }
  }
  if (farthest >= 0) {
    split_to_distance(curve, first, farthest, distance, out);
    split_to_distance(curve, farthest, last, distance, out);
  } else {
    out.push_back(last);
  }
}

void validate(const RawCurve& curve, const VectorizeOptions& options) {
  // Checked before the parameters: a curve that never moves has no k or D that would fit it, and
  // saying so beats a complaint about k.
  const glm::vec3 first = curve.points.front();
  if (std::all_of(curve.points.begin(), curve.points.end(), [&](glm::vec3 p) { return p == first; }))
    throw InputError("curve: all " + std::to_string(curve.points.size()) + " samples are the same point (" +
                     shown_float(first.x) + ", " + shown_float(first.y) + ", " + shown_float(first.z) +
                     "): the effector never moved, so there is no motion to vectorize");
  if (!std::isfinite(options.distance) || options.distance <= 0.0f)
    throw InputError("distance: expected the fitting threshold D in metres, a finite number > 0, got " +
                     shown_float(options.distance));
  if (options.fit == FitMethod::Tangent && options.tangent_window < 1)
    throw InputError("tangent window: expected an integer >= 1, got " + std::to_string(options.tangent_window));
  if (options.cusp_method == CuspMethod::ChordRatio)
    validate_chord_ratio_parameters(options.chord_ratio, static_cast<int>(curve.points.size()), curve.closed);
}

}  // namespace

Vectorization vectorize(const RawCurve& curve, const VectorizeOptions& options) {
  Vectorization result;
  result.playback = playback_order(curve, options.start);  // validates the curve first
  validate(curve, options);
  result.cusps = options.cusp_method == CuspMethod::ChordRatio
                     ? detect_cusps_chord_ratio(curve.points, curve.closed, options.chord_ratio)
                     : detect_dominant_points_teh_chin(curve.points, curve.closed, options.measure);

  const int n = static_cast<int>(curve.points.size());
  std::vector<int> position_of(n);
  for (int p = 0; p < n; ++p) position_of[result.playback.order[p]] = p;
  std::vector<bool> cusp_at(n + 1, false);  // by playback position; n: the start again (closed)
  std::vector<int> breaks;
  for (const int sample : result.cusps.cusps) {
    cusp_at[position_of[sample]] = true;
    if (position_of[sample] != 0) breaks.push_back(position_of[sample]);
  }
  std::sort(breaks.begin(), breaks.end());
  const int last = curve.closed ? n : n - 1;
  if (curve.closed) cusp_at[n] = cusp_at[0];
  // Around a closed curve's start (not a cusp) the tangent window may reach into the neighbouring
  // stretch as far as its cusp; with no cusp at all, only the window's size limits it.
  const int before_start = breaks.empty() ? -n : breaks.back() - n;
  const int after_end = breaks.empty() ? 2 * n : breaks.front() + n;
  breaks.insert(breaks.begin(), 0);
  breaks.push_back(last);

  const PlayedCurve played(curve, result.playback);
  const double distance = options.distance;
  // The tangent window may not reach around a closed curve onto itself.
  const int window = curve.closed ? std::min(options.tangent_window, (n - 1) / 2) : options.tangent_window;
  std::vector<int> positions = {0};
  for (std::size_t b = 0; b + 1 < breaks.size(); ++b) {
    const int first = breaks[b], end = breaks[b + 1];
    const bool soft_first = curve.closed && first == 0 && !cusp_at[0];
    const bool soft_last = curve.closed && end == n && !cusp_at[n];
    const Stretch stretch{first, end, soft_first ? before_start : first, soft_last ? after_end : end};
    if (options.fit == FitMethod::Tangent)
      fit_tangents(played, stretch, distance, window, positions, result.tangents);
    else
      fit_least_squares(played, stretch, distance, positions);
  }
  // Step 4: no raw sample farther than D from its segment of the polyline.
  std::vector<int> within_distance = {0};
  for (std::size_t v = 0; v + 1 < positions.size(); ++v)
    split_to_distance(played, positions[v], positions[v + 1], distance, within_distance);
  positions = std::move(within_distance);
  if (curve.closed) positions.pop_back();  // position n is the start: the implicit wrap segment

  result.positions = std::move(positions);
  for (const int p : result.positions) {
    result.vertices.push_back(result.playback.order[p]);
    result.is_cusp.push_back(cusp_at[p]);
  }
  return result;
}

std::vector<CurveVertex> vector_vertices(const RawCurve& curve, const Vectorization& vectorization) {
  std::vector<CurveVertex> vertices;
  vertices.reserve(vectorization.vertices.size());
  for (std::size_t v = 0; v < vectorization.vertices.size(); ++v) {
    const int sample = vectorization.vertices[v];
    vertices.push_back({curve.points.at(sample), vectorization.playback.times.at(vectorization.positions[v]),
                        static_cast<bool>(vectorization.is_cusp[v]), sample});
  }
  return vertices;
}

VectorizeParameters recorded_parameters(const VectorizeOptions& options) {
  VectorizeParameters parameters;
  parameters.cusp_method = to_string(options.cusp_method);
  const bool chord = options.cusp_method == CuspMethod::ChordRatio;
  parameters.k = chord ? options.chord_ratio.k : 0;
  parameters.threshold = chord ? options.chord_ratio.threshold : 0.0f;
  parameters.fit_method = to_string(options.fit);
  parameters.distance = options.distance;
  parameters.start = to_string(options.start);
  parameters.measure = to_string(options.measure);
  parameters.tangent_window = options.tangent_window;
  return parameters;
}

std::string to_string(CuspMethod method) { return method == CuspMethod::ChordRatio ? "paper" : "teh-chin"; }
std::string to_string(FitMethod method) { return method == FitMethod::Tangent ? "tangent" : "least-squares"; }
std::string to_string(StartRule rule) { return rule == StartRule::SmallestX ? "smallest-x" : "curve-order"; }

namespace {
template <typename Enum>
Enum parse_name(std::string_view name, const std::string& where, Enum a, Enum b) {
  if (name == to_string(a)) return a;
  if (name == to_string(b)) return b;
  throw InputError(where + ": expected \"" + to_string(a) + "\" or \"" + to_string(b) + "\", got \"" +
                   std::string(name) + "\"");
}
}  // namespace

CuspMethod parse_cusp_method(std::string_view name, const std::string& where) {
  return parse_name(name, where, CuspMethod::ChordRatio, CuspMethod::TehChin);
}
FitMethod parse_fit_method(std::string_view name, const std::string& where) {
  return parse_name(name, where, FitMethod::Tangent, FitMethod::LeastSquares);
}
StartRule parse_start_rule(std::string_view name, const std::string& where) {
  return parse_name(name, where, StartRule::SmallestX, StartRule::CurveOrder);
}

}  // namespace crowd::retarget
