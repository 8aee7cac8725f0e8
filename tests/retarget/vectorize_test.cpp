#include "retarget/method/vectorize.h"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <random>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "retarget/method/dominant_point_metrics.h"
#include "retarget/scene/input_error.h"
#include "tests/retarget/curve_shapes.h"

namespace crowd::retarget {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;
using ::testing::StartsWith;
using ::testing::ThrowsMessage;

VectorizeOptions paper(float distance, int k = 3, float threshold = 0.25f) {
  return {.chord_ratio = {.k = k, .threshold = threshold}, .distance = distance};
}

double distance_to_segment(glm::dvec3 p, glm::dvec3 a, glm::dvec3 b) {
  const glm::dvec3 ab = b - a;
  const double length2 = glm::dot(ab, ab);
  const double t = length2 > 0.0 ? std::clamp(glm::dot(p - a, ab) / length2, 0.0, 1.0) : 0.0;
  return glm::length(p - (a + t * ab));
}

// Largest distance of any sample to the polyline segment between the vertices that bracket it.
double polyline_deviation(const RawCurve& curve, const Vectorization& v) {
  const auto& order = v.playback.order;
  const int n = static_cast<int>(order.size());
  std::vector<int> ends = v.positions;
  ends.push_back(curve.closed ? n : n - 1);
  double worst = 0.0;
  for (std::size_t s = 0; s + 1 < ends.size(); ++s)
    for (int p = ends[s] + 1; p < ends[s + 1]; ++p)
      worst = std::max(worst, distance_to_segment(glm::dvec3(curve.points[order[p]]), glm::dvec3(curve.points[order[ends[s]]]),
                                                  glm::dvec3(curve.points[order[ends[s + 1] % n]])));
  return worst;
}

TEST(Vectorize, StraightLineGivesItsTwoEnds) {
  std::vector<glm::vec3> line;
  for (int i = 0; i < 25; ++i) line.emplace_back(1.0f + 0.37f * float(i), -2.0f + 0.11f * float(i), 0.05f * float(i));
  const RawCurve curve = test::curve_of(line, false, 3);
  for (const FitMethod fit : {FitMethod::Tangent, FitMethod::LeastSquares}) {
    for (const CuspMethod cusps : {CuspMethod::ChordRatio, CuspMethod::TehChin}) {
      VectorizeOptions options = paper(1e-4f);
      options.fit = fit;
      options.cusp_method = cusps;
      const Vectorization v = vectorize(curve, options);
      EXPECT_THAT(v.vertices, ElementsAre(0, 24)) << to_string(fit) << " " << to_string(cusps);
      EXPECT_THAT(v.is_cusp, ElementsAre(false, false));
    }
  }
}

TEST(Vectorize, OpenCurveStartingAtItsLargerXEndKeepsItsTimeOrder) {
  std::vector<glm::vec3> line;
  for (int i = 0; i < 10; ++i) line.emplace_back(5.0f - 0.5f * float(i), 0.2f * float(i), 0.0f);
  const RawCurve curve = test::curve_of(line, false);
  for (const StartRule rule : {StartRule::SmallestX, StartRule::CurveOrder}) {
    VectorizeOptions options = paper(0.01f);
    options.start = rule;
    const Vectorization v = vectorize(curve, options);
    EXPECT_THAT(v.vertices, ElementsAre(0, 9));
    const auto vertices = vector_vertices(curve, v);
    ASSERT_EQ(vertices.size(), 2u);
    EXPECT_EQ(vertices[0].source_index, 0);
    EXPECT_EQ(vertices[0].position, line[0]);
    EXPECT_FLOAT_EQ(vertices[0].time, curve.times[0]);
    EXPECT_FLOAT_EQ(vertices[1].time, curve.times[9]);
  }
}

TEST(Vectorize, AnOutAndBackStrokeKeepsItsTurningPoint) {
  // 0.2 m out, one repeated sample at the turn, 0.2 m back: without the turning-point rule the
  // polyline was its two ends and missed the turn by 0.196 m.
  std::vector<glm::vec3> stroke;
  for (int i = 0; i <= 10; ++i) stroke.emplace_back(0.1f + 0.02f * float(i), 0.05f * std::sin(0.0f), 0.0f);
  stroke.push_back(stroke.back());
  for (int i = 9; i >= 0; --i) stroke.emplace_back(0.1f + 0.02f * float(i) + 0.0004f, 0.0f, 0.0f);
  const RawCurve curve = test::curve_of(stroke, false);
  for (const CuspMethod method : {CuspMethod::ChordRatio, CuspMethod::TehChin}) {
    VectorizeOptions options = paper(0.005f);
    options.cusp_method = method;
    const Vectorization v = vectorize(curve, options);
    EXPECT_THAT(v.vertices, ElementsAre(0, 10, 21)) << to_string(method);
    EXPECT_LE(polyline_deviation(curve, v), 0.005) << to_string(method);
  }
}

TEST(Vectorize, SquareCornersAreItsVertices) {
  const RawCurve curve = test::curve_of(test::square(8, 2.0f), true);  // corners 0, 8, 16, 24
  for (const CuspMethod cusps : {CuspMethod::ChordRatio, CuspMethod::TehChin}) {
    for (const FitMethod fit : {FitMethod::Tangent, FitMethod::LeastSquares}) {
      VectorizeOptions options = paper(0.05f);
      options.cusp_method = cusps;
      options.fit = fit;
      const Vectorization v = vectorize(curve, options);
      EXPECT_EQ(v.playback.start(), 0) << "(0, 0): smallest x, then smallest y";
      EXPECT_THAT(v.vertices, ElementsAre(0, 8, 16, 24)) << to_string(cusps) << " " << to_string(fit);
      EXPECT_THAT(v.is_cusp, ElementsAre(true, true, true, true));
      // Starting mid-side adds the start as a fifth vertex, not a cusp.
      options.start = StartRule::CurveOrder;
      const Vectorization mid =
          vectorize(test::curve_of(test::rotated_start(test::square(8, 2.0f), 4), true), options);
      EXPECT_THAT(mid.vertices, ElementsAre(0, 4, 12, 20, 28)) << to_string(cusps) << " " << to_string(fit);
      EXPECT_THAT(mid.is_cusp, ElementsAre(false, true, true, true, true));
    }
  }
}

TEST(Vectorize, TangentFitOfACircleStepsByTheAngleThatReachesD) {
  // R = 1, one sample per degree, D = 0.01: the tangent's distance 1 − cos θ first reaches D at 9°
  // (8° gives 0.0097), so a vertex every 9 samples from the start (smallest x, sample 180).
  const RawCurve curve = test::curve_of(test::circle(360, 1.0f), true);
  const Vectorization v = vectorize(curve, paper(0.01f, 3, 0.5f));
  EXPECT_EQ(v.playback.start(), 180);
  ASSERT_EQ(v.positions.size(), 40u);
  for (std::size_t i = 0; i < v.positions.size(); ++i) EXPECT_EQ(v.positions[i], static_cast<int>(9 * i));
  EXPECT_LE(polyline_deviation(curve, v), 0.01 / 3.0);  // ≈ D / 4 on a smooth curve
}

TEST(Vectorize, LeastSquaresSegmentsFitAndNoVertexIsRedundant) {
  const RawCurve curve = test::curve_of(test::circle(180, 2.0f, {1, 1, 0}), true);
  VectorizeOptions options = paper(0.01f, 3, 0.5f);
  options.fit = FitMethod::LeastSquares;
  const Vectorization v = vectorize(curve, options);
  ASSERT_GE(v.positions.size(), 4u);
  const int n = 180;
  auto ends = v.positions;
  ends.push_back(n);
  // Whether samples first..last make one segment: within D of their least-squares line (the fit)
  // and of their chord (the guarantee), i.e. a stretch vectorize would not break.
  const auto fits = [&](int first, int last) {
    std::vector<glm::vec3> part;
    for (int p = first; p <= last; ++p) part.push_back(curve.points[v.playback.order[p % n]]);
    RawCurve segment = test::curve_of(part, false);
    VectorizeOptions single = options;
    single.start = StartRule::CurveOrder;
    single.chord_ratio.k = 1;  // segments may be short; an arc has no cusps at any k
    return vectorize(segment, single).vertices.size() == 2;
  };
  for (std::size_t s = 0; s + 1 < ends.size(); ++s) {
    EXPECT_TRUE(fits(ends[s], ends[s + 1])) << "segment " << s;
    // Merging a segment with the next one breaks the fit or the guarantee: no vertex is redundant.
    if (s + 2 < ends.size()) {
      EXPECT_FALSE(fits(ends[s], ends[s + 2])) << "segments " << s << " and " << s + 1;
    }
  }
  EXPECT_LE(polyline_deviation(curve, v), 0.01);
}

TEST(Vectorize, CuspsAreAlwaysVertices) {
  const RawCurve curve = test::curve_of(test::polygon(5, 12, 1.0f, 0.2), true);
  for (const FitMethod fit : {FitMethod::Tangent, FitMethod::LeastSquares}) {
    VectorizeOptions options = paper(10.0f, 3, 0.2f);  // D larger than the curve: only the breaks
    options.fit = fit;
    const Vectorization v = vectorize(curve, options);
    EXPECT_EQ(v.cusps.cusps, (std::vector<int>{0, 12, 24, 36, 48}));
    std::vector<int> sorted = v.vertices;
    std::sort(sorted.begin(), sorted.end());
    EXPECT_EQ(sorted, v.cusps.cusps) << to_string(fit);
    EXPECT_EQ(std::count(v.is_cusp.begin(), v.is_cusp.end(), true), 5);
  }
}

TEST(Vectorize, VertexListCarriesPlaybackTimesFlagsAndSources) {
  RawCurve curve = test::curve_of(test::rotated_start(test::square(4, 4.0f), 6), true, 2, 10.0f);
  curve.model.bone_lengths = {1.0f};
  const Vectorization v = vectorize(curve, paper(0.1f, 1, 0.25f));
  // Sample 10 of the shifted square is the corner (0, 0): the start. Times run on past the wrap.
  EXPECT_EQ(v.playback.start(), 10);
  EXPECT_THAT(v.vertices, ElementsAre(10, 14, 2, 6));
  const auto vertices = vector_vertices(curve, v);
  ASSERT_EQ(vertices.size(), 4u);
  EXPECT_FLOAT_EQ(vertices[0].time, 1.0f);
  EXPECT_FLOAT_EQ(vertices[1].time, 1.4f);
  EXPECT_FLOAT_EQ(vertices[2].time, 1.8f);  // sample 2 at 0.2 s, one period (1.6 s) later
  EXPECT_FLOAT_EQ(vertices[3].time, 2.2f);
  EXPECT_FLOAT_EQ(v.playback.period, 1.6f);
  for (const CurveVertex& vertex : vertices) {
    EXPECT_TRUE(vertex.cusp);
    EXPECT_EQ(vertex.position, curve.points[vertex.source_index]);
  }
}

TEST(Vectorize, InvariantUnderSimilarityWithDScaled) {
  const glm::mat3 stretch_x(2.0f, 0, 0, 0, 1.0f, 0, 0, 0, 1.0f);
  const RawCurve ellipse = test::curve_of(test::transformed(test::circle(200, 1.0f), stretch_x, 1.0, {0, 0, 0}), true);
  const RawCurve hexagon = test::curve_of(test::polygon(6, 15, 1.0f, 0.1), true);
  for (const RawCurve* curve : {&ellipse, &hexagon}) {
    for (const FitMethod fit : {FitMethod::Tangent, FitMethod::LeastSquares}) {
      VectorizeOptions options = paper(0.02f, 3, 0.2f);
      options.fit = fit;
      options.start = StartRule::CurveOrder;  // "smallest x" is not rotation invariant
      const Vectorization reference = vectorize(*curve, options);
      ASSERT_GE(reference.vertices.size(), 6u);
      const double scale = 3.5;
      RawCurve moved = *curve;
      moved.points = test::transformed(curve->points, test::rotation(0.8, {0, 0, 1}), scale, {-4, 9, 0});
      options.distance = static_cast<float>(options.distance * scale);
      EXPECT_EQ(vectorize(moved, options).vertices, reference.vertices) << to_string(fit);
    }
  }
}

TEST(Vectorize, ValidatesParametersByName) {
  const RawCurve curve = test::curve_of(test::square(3, 3.0f), true);
  const auto run = [&](VectorizeOptions options) { return [=] { (void)vectorize(curve, options); }; };
  EXPECT_THAT(run(paper(0.0f)), ThrowsMessage<InputError>(StartsWith("distance: expected the fitting threshold D in metres, a finite number > 0, got 0")));
  EXPECT_THAT(run(paper(-1.0f)), ThrowsMessage<InputError>(HasSubstr("got -1")));
  EXPECT_THAT(run(paper(INFINITY)), ThrowsMessage<InputError>(HasSubstr("got inf")));
  VectorizeOptions window = paper(0.1f);
  window.tangent_window = 0;
  EXPECT_THAT(run(window), ThrowsMessage<InputError>(StartsWith("tangent window: expected an integer >= 1, got 0")));
  EXPECT_THAT(run(paper(0.1f, 6)), ThrowsMessage<InputError>(StartsWith("k: expected an integer from 1 to 5 for a closed curve of 12 samples, got 6")));
  EXPECT_THAT(run(paper(0.1f, 2, -1.0f)), ThrowsMessage<InputError>(StartsWith("threshold:")));
  VectorizeOptions teh_chin = paper(0.1f, 99);
  teh_chin.cusp_method = CuspMethod::TehChin;  // k is the paper method's only
  EXPECT_NO_THROW(run(teh_chin)());
  RawCurve short_curve = curve;
  short_curve.points.resize(2);
  short_curve.times.resize(2);
  EXPECT_THAT([&] { (void)vectorize(short_curve, paper(0.1f)); },
              ThrowsMessage<InputError>(HasSubstr("expected at least 3 samples, got 2")));
}

TEST(Vectorize, EverySampleLiesWithinDOfItsPolylineSegment) {
  // Noisy wiggly curves, open and closed, in 2D and 3D, with both fits and both detectors: the
  // guarantee holds for the segment distance, which the metrics report as the maximum error.
  std::mt19937 random(5);
  std::normal_distribution<float> noise(0.0f, 0.004f);
  for (int trial = 0; trial < 12; ++trial) {
    const bool closed = trial % 2 == 0;
    std::vector<glm::vec3> points;
    for (int i = 0; i < 150; ++i) {
      const float t = 6.2831853f * float(i) / 150.0f;
      points.emplace_back(0.3f * std::cos(t) + 0.08f * std::cos(5.0f * t + float(trial)) + noise(random),
                          0.2f * std::sin(t) + 0.05f * std::sin(9.0f * t) + noise(random),
                          trial % 3 == 0 ? 0.0f : 0.1f * std::sin(3.0f * t) + noise(random));
    }
    const RawCurve curve = test::curve_of(points, closed, trial % 3 == 0 ? 2 : 3);
    for (const FitMethod fit : {FitMethod::Tangent, FitMethod::LeastSquares}) {
      for (const CuspMethod cusps : {CuspMethod::ChordRatio, CuspMethod::TehChin}) {
        VectorizeOptions options = paper(0.01f);
        options.fit = fit;
        options.cusp_method = cusps;
        const Vectorization v = vectorize(curve, options);
        EXPECT_LE(polyline_deviation(curve, v), 0.01) << trial << " " << to_string(fit) << " " << to_string(cusps);
        if (!closed && v.playback.start() == 0) {
          std::vector<int> dominant = v.vertices;
          std::sort(dominant.begin(), dominant.end());
          EXPECT_LE(dominant_point_metrics(curve.points, false, dominant, ErrorMeasure::Segment).max_error, 0.01);
        }
      }
    }
  }
}

TEST(Vectorize, ACurveThatNeverMovesIsRefusedSayingSo) {
  // k = 6 would not fit 5 samples either: the message must be about the motion, not about k.
  for (const bool closed : {false, true}) {
    const RawCurve still = test::curve_of(std::vector<glm::vec3>(5, glm::vec3(0.25f, -1.5f, 0.0f)), closed);
    for (const CuspMethod method : {CuspMethod::ChordRatio, CuspMethod::TehChin}) {
      VectorizeOptions options = paper(0.1f, 6);
      options.cusp_method = method;
      EXPECT_THAT([&] { (void)vectorize(still, options); },
                  ThrowsMessage<InputError>(StartsWith("curve: all 5 samples are the same point (0.25, -1.5, 0): "
                                                       "the effector never moved")));
    }
  }
  // One sample off the others is motion.
  std::vector<glm::vec3> almost(5, glm::vec3(0.0f));
  almost[2].x = 1e-3f;
  EXPECT_NO_THROW((void)vectorize(test::curve_of(almost, false), paper(1e-4f, 1)));
}

TEST(Vectorize, NamesAndRecordedParameters) {
  for (const auto m : {CuspMethod::ChordRatio, CuspMethod::TehChin}) EXPECT_EQ(parse_cusp_method(to_string(m), "--method"), m);
  for (const auto f : {FitMethod::Tangent, FitMethod::LeastSquares}) EXPECT_EQ(parse_fit_method(to_string(f), "--fit"), f);
  for (const auto s : {StartRule::SmallestX, StartRule::CurveOrder}) EXPECT_EQ(parse_start_rule(to_string(s), "--start"), s);
  EXPECT_THAT([] { (void)parse_cusp_method("tc", "--method"); },
              ThrowsMessage<InputError>(StartsWith("--method: expected \"paper\" or \"teh-chin\", got \"tc\"")));
  EXPECT_THAT([] { (void)parse_fit_method("ls", "--fit"); }, ThrowsMessage<InputError>(HasSubstr("\"least-squares\"")));
  EXPECT_THAT([] { (void)parse_start_rule("x", "--start"); }, ThrowsMessage<InputError>(HasSubstr("\"curve-order\"")));

  VectorizeOptions options = paper(0.25f, 4, 0.3f);
  options.fit = FitMethod::LeastSquares;
  const VectorizeParameters recorded = recorded_parameters(options);
  EXPECT_EQ(recorded.cusp_method, "paper");
  EXPECT_EQ(recorded.k, 4);
  EXPECT_EQ(recorded.threshold, 0.3f);
  EXPECT_EQ(recorded.fit_method, "least-squares");
  EXPECT_EQ(recorded.distance, 0.25f);
  EXPECT_EQ(recorded.start, "smallest-x");
  options.cusp_method = CuspMethod::TehChin;
  options.measure = SignificanceMeasure::OneCurvature;
  EXPECT_EQ(recorded_parameters(options).k, 0);
  EXPECT_EQ(recorded_parameters(options).measure, "1-curvature");
}

TEST(Vectorize, Chromosome) {
  const auto chromosome = test::chromosome();
  if (!chromosome) GTEST_SKIP() << "shared data absent: " << test::chromosome_path();
  struct Case {
    const char* name;
    VectorizeOptions options;
    int cusps;
    int vertices;
    double ise;
  };
  VectorizeOptions teh_chin = paper(1.0f);
  teh_chin.cusp_method = CuspMethod::TehChin;
  VectorizeOptions least_squares = paper(0.75f, 1, 0.2f);
  least_squares.fit = FitMethod::LeastSquares;
  // Regression values of this implementation; the ISE comes from dominant_point_metrics, which
  // reproduces published values on this curve. The paper's method runs with k = 1, threshold 0.2:
  // on a digital curve every 45° step then is a cusp candidate (c = 0.2), every right angle c = 0.5.
  const Case cases[] = {
      {"paper k=1 t=0.2 D=0.5 tangent", paper(0.5f, 1, 0.2f), 12, 27, 2.1459},
      {"paper k=1 t=0.2 D=0.75 least-squares", least_squares, 12, 18, 6.1560},
      {"teh-chin D=1 tangent", teh_chin, 15, 17, 6.2261},
  };
  for (const Case& c : cases) {
    const Vectorization v = vectorize(*chromosome, c.options);
    std::vector<int> dominant = v.vertices;
    std::sort(dominant.begin(), dominant.end());
    const DominantPointMetrics metrics = dominant_point_metrics(chromosome->points, true, dominant);
    std::cout << "[chromosome] " << c.name << ": points " << metrics.points << ", cusps " << v.cusps.cusps.size()
              << ", vertices " << metrics.dominant << ", CR " << metrics.compression_ratio << ", ISE "
              << metrics.integral_square_error << ", E_max " << metrics.max_error << ", FOM "
              << metrics.figure_of_merit.value_or(0.0) << "\n";
    EXPECT_EQ(static_cast<int>(v.cusps.cusps.size()), c.cusps) << c.name;
    EXPECT_EQ(metrics.dominant, c.vertices) << c.name;
    EXPECT_NEAR(metrics.integral_square_error, c.ise, 1e-3) << c.name;
    EXPECT_EQ(v.playback.start(), 47) << "(-4, 5): the smallest x, then the smaller y";
  }
  // Teh–Chin's 15 points plus the start (47) and one vertex the fit adds on the long stretch 36–42.
  EXPECT_EQ(vectorize(*chromosome, teh_chin).vertices,
            (std::vector<int>{47, 49, 53, 55, 59, 1, 10, 14, 17, 22, 25, 29, 31, 36, 41, 42, 46}));
}

}  // namespace
}  // namespace crowd::retarget
