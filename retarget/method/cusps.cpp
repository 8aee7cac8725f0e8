#include "retarget/method/cusps.h"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <limits>

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include "retarget/scene/float_text.h"
#include "retarget/method/curve.h"
#include "retarget/scene/input_error.h"

namespace crowd::retarget {
namespace {

using DVec3 = glm::dvec3;
// The error float rounding can put into a product of two point differences, per unit of
// coordinate magnitude and length: each coordinate carries up to FLT_EPSILON / 2 relative error,
// a difference twice that, a cross product of two differences about 2√3 times it per factor.
// Generous by a factor of ~2 so that noise never reads as a real difference.
constexpr double kRoundingFactor = 8.0 * FLT_EPSILON;


// Sample index i + offset, wrapped on a closed curve (the caller keeps it in range on an open one).
int at(int i, int offset, int n, bool closed) {
  const int j = i + offset;
  return closed ? ((j % n) + n) % n : j;
}

double magnitude(DVec3 a, DVec3 b, DVec3 c) {
  const DVec3 m = glm::max(glm::max(glm::abs(a), glm::abs(b)), glm::abs(c));
  return std::max({m.x, m.y, m.z});
}

struct ChordRatio {
  double value = 0.0;
  double error = 0.0;  // how far float rounding of the three points can move `value`
};

ChordRatio chord_ratio(std::span<const glm::vec3> points, bool closed, int i, int k) {
  const int n = static_cast<int>(points.size());
  const DVec3 before(points[at(i, -k, n, closed)]);
  const DVec3 p(points[i]);
  const DVec3 after(points[at(i, k, n, closed)]);
  const DVec3 chord = after - before;
  const double length2 = glm::dot(chord, chord);
  const DVec3 offset = p - before;
  if (length2 == 0.0)
    return {glm::dot(offset, offset) > 0.0 ? std::numeric_limits<double>::infinity() : 0.0, 0.0};
  const double length = std::sqrt(length2);
  // eqs. 1–4: d = |A x + B y + C| / L is |offset × chord| / L, so c = d / L = |offset × chord| / L².
  const double value = glm::length(glm::cross(offset, chord)) / length2;
  const double scale = kRoundingFactor * magnitude(before, p, after);
  return {value, scale * ((length + glm::length(offset)) / length2 + 2.0 * value / length)};
}

// --- Teh–Chin -----------------------------------------------------------------------------------

// Whether the curve does not turn at sample i (step c): its two steps are parallel and point the
// same way within float rounding, or one of them has zero length.
bool zero_one_curvature(std::span<const glm::vec3> points, bool closed, int i) {
  const int n = static_cast<int>(points.size());
  const DVec3 a(points[at(i, -1, n, closed)]), p(points[i]), b(points[at(i, 1, n, closed)]);
  const DVec3 u = p - a, v = b - p;
  const double lu = glm::length(u), lv = glm::length(v);
  if (lu == 0.0 || lv == 0.0) return true;
  return glm::dot(u, v) > 0.0 && glm::length(glm::cross(u, v)) <= kRoundingFactor * magnitude(a, p, b) * (lu + lv);
}

double angle_between(DVec3 u, DVec3 v) {
  if (glm::dot(u, u) == 0.0 || glm::dot(v, v) == 0.0) return 0.0;
  return std::atan2(glm::length(glm::cross(u, v)), glm::dot(u, v));
}

// Step a: the largest k before the chord stops growing or d/l stops growing in magnitude.
int region_of_support(std::span<const glm::vec3> points, bool closed, int i) {
  const int n = static_cast<int>(points.size());
  const int k_max = closed ? (n - 1) / 2 : std::min(i, n - 1 - i);
  const DVec3 p(points[i]);
  const auto chord = [&](int k, DVec3& normal) {  // returns l²; normal = (p − before) × chord = d · l · n̂
    const DVec3 before(points[at(i, -k, n, closed)]);
    const DVec3 c = DVec3(points[at(i, k, n, closed)]) - before;
    normal = glm::cross(p - before, c);
    return glm::dot(c, c);
  };
  int k = 1;
  DVec3 normal;
  double length2 = chord(1, normal);
  while (k < k_max) {
    DVec3 next_normal;
    const double next_length2 = chord(k + 1, next_normal);
    if (length2 >= next_length2) break;  // (a)
    if (glm::dot(normal, normal) > 0.0) {  // (b), only while d_ik ≠ 0
      // d/l = |normal| / l²; compared cross-multiplied so that exact ties on digital curves stay exact.
      if (glm::dot(normal, next_normal) <= 0.0) break;  // d changes sign or vanishes: d/l decreased
      if (glm::length(normal) * next_length2 >= glm::length(next_normal) * length2) break;
    }
    ++k;
    normal = next_normal;
    length2 = next_length2;
  }
  return k;
}

double significance(std::span<const glm::vec3> points, bool closed, int i, int k, SignificanceMeasure measure) {
  const int n = static_cast<int>(points.size());
  const DVec3 p(points[i]);
  switch (measure) {
    case SignificanceMeasure::KCosine: {
      const DVec3 a = DVec3(points[at(i, -k, n, closed)]) - p;
      const DVec3 b = DVec3(points[at(i, k, n, closed)]) - p;
      const double norms2 = glm::dot(a, a) * glm::dot(b, b);
      return norms2 > 0.0 ? std::clamp(glm::dot(a, b) / std::sqrt(norms2), -1.0, 1.0) : -1.0;
    }
    case SignificanceMeasure::KCurvature: {
      DVec3 behind(0.0), ahead(0.0);
      const auto unit = [](DVec3 v) { return glm::dot(v, v) > 0.0 ? glm::normalize(v) : DVec3(0.0); };
      for (int j = 0; j < k; ++j) {
        behind += unit(DVec3(points[at(i, -j, n, closed)]) - DVec3(points[at(i, -j - 1, n, closed)]));
        ahead += unit(DVec3(points[at(i, j + 1, n, closed)]) - DVec3(points[at(i, j, n, closed)]));
      }
      return angle_between(behind, ahead);
    }
    case SignificanceMeasure::OneCurvature:
      return angle_between(p - DVec3(points[at(i, -1, n, closed)]), DVec3(points[at(i, 1, n, closed)]) - p);
  }
  return 0.0;
}

// Step f: thins runs of adjacent survivors (cyclic on a closed curve).
void thin_adjacent_runs(std::vector<char>& kept, const std::vector<double>& value, const std::vector<int>& support,
                        bool closed) {
  const int n = static_cast<int>(kept.size());
  int first_gap = -1;
  for (int i = 0; i < n && first_gap < 0; ++i)
    if (!kept[i]) first_gap = i;
  if (first_gap < 0) return;  // every point survived: nothing to tell apart
  std::vector<int> run;
  const auto finish = [&] {
    if (run.size() == 2) {
      const int a = run[0], b = run[1];
      const bool keep_first = value[a] > value[b] || (value[a] == value[b] && support[a] >= support[b]);
      kept[keep_first ? b : a] = 0;
    } else if (run.size() > 2) {
      for (std::size_t r = 1; r + 1 < run.size(); ++r) kept[run[r]] = 0;
    }
    run.clear();
  };
  // From just after a gap once around (closed) or left to right (open), so no run is split.
  const int begin = closed ? first_gap + 1 : 0;
  for (int step = 0; step < n; ++step) {
    const int i = (begin + step) % n;
    if (kept[i]) {
      run.push_back(i);
    } else {
      finish();
    }
  }
  finish();
}

// Rule 3: the turning points at support s that no cusp within ±s already marks, merged into
// detection.cusps. A run of consecutive equal samples (a pause) counts as one sample, its first.
void add_turning_points(std::span<const glm::vec3> points, bool closed, int s, CuspDetection& detection) {
  const int n = static_cast<int>(points.size());
  std::vector<int> runs;  // the first sample of each run, in curve order
  for (int i = 0; i < n; ++i)
    if (i == 0 ? !(closed && points[0] == points[n - 1]) : points[i] != points[i - 1]) runs.push_back(i);
  if (closed && !runs.empty() && runs.front() != 0) {
    // The run that wraps over the end starts at its last part's first sample: rotate it first.
    std::rotate(runs.begin(), runs.end() - 1, runs.end());
  }
  const int m = static_cast<int>(runs.size());
  if (m < 3 || 2 * s + 1 > m) return;  // too few distinct samples for a window of ±s
  const auto run_at = [&](int r) { return runs[static_cast<std::size_t>(at(r, 0, m, closed))]; };
  // Per run: the turning angle (-1 where not evaluated), how much the path folds back there
  // (1 − |a + b| / (|a| + |b|): 1 at the apex of an exact reversal, less beside it, where one arm
  // is short), and how far float rounding of the three points can move either (the cross
  // product's rounding error over the arms' lengths, as in chord_ratio).
  std::vector<double> turn(m, -1.0), fold(m, 0.0), error(m, 0.0);
  for (int r = 0; r < m; ++r) {
    if (!closed && (r - s < 0 || r + s >= m)) continue;
    const DVec3 a(points[run_at(r - s)]), p(points[runs[r]]), b(points[run_at(r + s)]);
    const DVec3 in = p - a, out = b - p;
    const double in_length = glm::length(in), out_length = glm::length(out);
    turn[r] = angle_between(in, out);
    fold[r] = 1.0 - glm::length(in + out) / (in_length + out_length);
    error[r] = kRoundingFactor * magnitude(a, p, b) * (1.0 / in_length + 1.0 / out_length);
  }
  const auto near_cusp = [&](int i) {
    for (const int c : detection.cusps) {
      const int d = std::abs(c - i);
      if ((closed ? std::min(d, n - d) : d) <= s) return true;
    }
    return false;
  };
  const auto turning = [&](int r) { return turn[r] >= static_cast<double>(kTurningAngle); };
  for (int r = 0; r < m; ++r) {
    if (!turning(r) || near_cusp(runs[r])) continue;
    // The apex among the turning runs within ±s: the one that folds most (the first of equals).
    bool apex = true;
    for (int offset = -s; offset <= s && apex; ++offset) {
      const int q = at(r, offset, m, closed);
      if (offset == 0 || q < 0 || q >= m || !turning(q)) continue;
      const double tolerance = error[r] + error[q];
      apex = !(fold[q] > fold[r] + tolerance) && !(offset < 0 && fold[q] >= fold[r] - tolerance);
    }
    if (apex) detection.turning_points.push_back(runs[r]);
  }
  std::sort(detection.turning_points.begin(), detection.turning_points.end());
  detection.cusps.insert(detection.cusps.end(), detection.turning_points.begin(), detection.turning_points.end());
  std::sort(detection.cusps.begin(), detection.cusps.end());
}

}  // namespace

float chord_ratio_curvature(std::span<const glm::vec3> points, bool closed, int i, int k) {
  const int n = static_cast<int>(points.size());
  const bool inside = closed ? (k >= 1 && k <= (n - 1) / 2) : (k >= 1 && i - k >= 0 && i + k < n);
  if (i < 0 || i >= n || !inside)
    throw InputError("chord ratio: sample " + std::to_string(i) + " with k " + std::to_string(k) +
                     ": expected 0 <= i < " + std::to_string(n) + " and both neighbours on the " +
                     (closed ? "closed curve (k <= (n - 1) / 2)" : "open curve"));
  return static_cast<float>(chord_ratio(points, closed, i, k).value);
}

void validate_chord_ratio_parameters(const ChordRatioParameters& parameters, int n, bool closed) {
  const int k_max = closed ? (n - 1) / 2 : n - 1;
  if (parameters.k < 1 || parameters.k > k_max)
    throw InputError("k: expected an integer from 1 to " + std::to_string(k_max) + " for " +
                     (closed ? "a closed" : "an open") + " curve of " + std::to_string(n) + " samples, got " +
                     std::to_string(parameters.k));
  if (!std::isfinite(parameters.threshold) || parameters.threshold < 0.0f)
    throw InputError("threshold: expected a finite number >= 0, got " + shown_float(parameters.threshold));
}

CuspDetection detect_cusps_chord_ratio(std::span<const glm::vec3> points, bool closed,
                                       const ChordRatioParameters& parameters) {
  validate_curve_points(points);
  const int n = static_cast<int>(points.size());
  validate_chord_ratio_parameters(parameters, n, closed);
  const int k = parameters.k;

  std::vector<ChordRatio> ratio(n);
  CuspDetection detection;
  detection.significance.assign(n, 0.0f);
  detection.support.assign(n, 0);
  const auto evaluated = [&](int i) { return closed || (i >= k && i + k < n); };
  for (int i = 0; i < n; ++i) {
    if (!evaluated(i)) continue;
    ratio[i] = chord_ratio(points, closed, i, k);
    detection.significance[i] = static_cast<float>(ratio[i].value);
    detection.support[i] = k;
  }
  for (int i = 0; i < n; ++i) {
    // A point where the curve does not bend (c within rounding of 0) is no cusp, even at threshold 0.
    // Compared as floats, the precision the threshold was given in: c = 0.2 passes threshold 0.2.
    if (!evaluated(i) || !(detection.significance[i] >= parameters.threshold) || !(ratio[i].value > ratio[i].error))
      continue;
    bool maximum = true;
    for (int offset = -k; offset <= k && maximum; ++offset) {
      const int j = at(i, offset, n, closed);
      if (offset == 0 || j < 0 || j >= n || !evaluated(j)) continue;
      const double tolerance = ratio[i].error + ratio[j].error;
      // inf − inf is NaN: two hairpins are equal, so the earlier one wins.
      const bool both_infinite = std::isinf(ratio[i].value) && std::isinf(ratio[j].value);
      const bool larger = !both_infinite && ratio[j].value > ratio[i].value + tolerance;
      const bool as_large = both_infinite || ratio[j].value >= ratio[i].value - tolerance;
      maximum = !larger && !(offset < 0 && as_large);
    }
    if (maximum) detection.cusps.push_back(i);
  }
  add_turning_points(points, closed, k, detection);
  return detection;
}

CuspDetection detect_dominant_points_teh_chin(std::span<const glm::vec3> points, bool closed,
                                              SignificanceMeasure measure) {
  validate_curve_points(points);
  const int n = static_cast<int>(points.size());
  const auto interior = [&](int i) { return closed || (i > 0 && i < n - 1); };

  std::vector<int> support(n, 0);
  std::vector<double> value(n, 0.0);
  std::vector<char> candidate(n, 0);
  for (int i = 0; i < n; ++i) {
    if (!interior(i)) continue;
    support[i] = region_of_support(points, closed, i);
    value[i] = significance(points, closed, i, support[i], measure);
    candidate[i] = !zero_one_curvature(points, closed, i);
  }

  std::vector<char> survived(n, 0);  // step d
  for (int i = 0; i < n; ++i) {
    if (!candidate[i]) continue;
    bool maximum = true;
    for (int offset = 1; offset <= support[i] / 2 && maximum; ++offset) {
      const int before = at(i, -offset, n, closed), after = at(i, offset, n, closed);
      maximum = !(candidate[before] && value[before] > value[i]) && !(candidate[after] && value[after] > value[i]);
    }
    survived[i] = maximum;
  }

  std::vector<char> kept = survived;  // step e
  for (int i = 0; i < n; ++i) {
    if (!survived[i] || support[i] != 1) continue;
    for (const int offset : {-1, 1}) {
      const int j = at(i, offset, n, closed);
      if (j < 0 || j >= n || !survived[j]) continue;
      if (value[j] > value[i] || (value[j] == value[i] && (support[j] > 1 || offset < 0))) kept[i] = 0;
    }
  }
  if (measure == SignificanceMeasure::OneCurvature) thin_adjacent_runs(kept, value, support, closed);

  CuspDetection detection;
  detection.support = support;
  detection.significance.resize(n);
  for (int i = 0; i < n; ++i) {
    detection.significance[i] = static_cast<float>(value[i]);
    if (kept[i]) detection.cusps.push_back(i);
  }
  add_turning_points(points, closed, 1, detection);
  return detection;
}

std::string to_string(SignificanceMeasure measure) {
  switch (measure) {
    case SignificanceMeasure::KCosine: return "k-cosine";
    case SignificanceMeasure::KCurvature: return "k-curvature";
    case SignificanceMeasure::OneCurvature: return "1-curvature";
  }
  return "k-cosine";
}

SignificanceMeasure parse_significance_measure(std::string_view name, const std::string& where) {
  for (const auto measure :
       {SignificanceMeasure::KCosine, SignificanceMeasure::KCurvature, SignificanceMeasure::OneCurvature})
    if (name == to_string(measure)) return measure;
  throw InputError(where + ": expected \"k-cosine\", \"k-curvature\" or \"1-curvature\", got \"" + std::string(name) +
                   "\"");
}

}  // namespace crowd::retarget
