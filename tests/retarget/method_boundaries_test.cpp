// The method's thresholds, each tested exactly at its boundary and one float step to either side,
// on synthetic curves whose decisive numbers are exact in binary (small integers, 0.25, 0.5), so
// that a flipped comparison (< for <=) or a neighbourhood one sample too wide or too narrow changes
// the result:
//   - the tangent fit's distance D (vectorize.h: a sample at distance >= D becomes a vertex; the
//     paper's "d = D"),
//   - the least-squares fit's D (a segment whose worst sample is exactly D still fits) and the
//     guarantee's split (a sample exactly D from its chord is within D),
//   - the tangent window w (the chord from sample p - w to p + w),
//   - the chord-ratio threshold (paper III.A step 6: "greater than or equal to threshold"),
//   - the chord-ratio local maximum over +-k samples (cusps.h),
//   - Teh–Chin's region of support, which stops at equal chords (condition (a)) and at equal
//     d / l (condition (b)), and its non-maximum suppression over +-k_i / 2.
#include <cmath>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <glm/geometric.hpp>

#include "retarget/method/cusps.h"
#include "retarget/method/vectorize.h"
#include "tests/retarget/curve_shapes.h"

namespace crowd::retarget {
namespace {

using ::testing::Contains;
using ::testing::ElementsAre;
using ::testing::IsEmpty;
using ::testing::Not;

float below(float x) { return std::nextafter(x, 0.0f); }
float above(float x) { return std::nextafter(x, 2.0f * x); }

// Options that find no cusp on the gentle curves below (no chord ratio reaches 1e6, and none of
// them turns by kTurningAngle), so the fit alone places the vertices; the start is sample 0.
VectorizeOptions fit_only(FitMethod fit, float distance, int tangent_window = 2) {
  VectorizeOptions options;
  options.start = StartRule::CurveOrder;
  options.chord_ratio = {.k = 1, .threshold = 1e6f};
  options.fit = fit;
  options.distance = distance;
  options.tangent_window = tangent_window;
  return options;
}

std::vector<int> tangent_positions(const Vectorization& v) {
  std::vector<int> positions;
  for (const FittedTangent& t : v.tangents) positions.push_back(t.position);
  return positions;
}

void expect_direction(glm::vec3 direction, glm::dvec3 chord, const char* what) {
  const glm::dvec3 expected = glm::normalize(chord);
  EXPECT_NEAR(direction.x, expected.x, 1e-6) << what;
  EXPECT_NEAR(direction.y, expected.y, 1e-6) << what;
  EXPECT_NEAR(direction.z, expected.z, 1e-6) << what;
}

// --- vectorization ------------------------------------------------------------------------------

TEST(MethodBoundaries, TangentFitTakesASampleExactlyDFromTheTangent) {
  // The tangent at sample 0 runs along x (the chord to sample 2); sample 3 lies exactly 0.5 off it.
  const RawCurve curve =
      test::curve_of({{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {3, 0.5f, 0}, {4, 0.5f, 0}, {5, 0.5f, 0}, {6, 0.5f, 0}}, false);
  const Vectorization at = vectorize(curve, fit_only(FitMethod::Tangent, 0.5f));
  ASSERT_FALSE(at.tangents.empty());
  EXPECT_EQ(at.tangents[0].direction, glm::vec3(1, 0, 0));
  EXPECT_THAT(tangent_positions(at), ElementsAre(0, 3)) << "d = D: a vertex, and the next tangent is drawn there";
  EXPECT_THAT(at.positions, ElementsAre(0, 3, 6));
  // One float step more D: sample 3 is inside it, the walk runs on to the end (every sample is
  // then within D of the chord, so the guarantee adds nothing).
  const Vectorization inside = vectorize(curve, fit_only(FitMethod::Tangent, above(0.5f)));
  EXPECT_THAT(tangent_positions(inside), ElementsAre(0));
  EXPECT_THAT(inside.positions, ElementsAre(0, 6));
  const Vectorization outside = vectorize(curve, fit_only(FitMethod::Tangent, below(0.5f)));
  EXPECT_THAT(tangent_positions(outside), ElementsAre(0, 3));
  EXPECT_THAT(outside.positions, ElementsAre(0, 3, 6));
}

// Samples 0 … 6 zigzag about the x axis: y = 0, D, −D, 0, −D, D, 0 at x = −3 … 3. They are
// symmetric about x = 0 and their y sum to 0, so their least-squares line is the x axis exactly
// (diagonal covariance) and the worst of them lies exactly D from it, and from the chord 0–6.
// Sample 7 jumps far off, so no segment reaches past 6.
std::vector<glm::vec3> zigzag(float d, float middle = 0.0f) {
  return {{-3, 0, 0}, {-2, d, 0}, {-1, -d, 0}, {0, middle, 0}, {1, -d, 0}, {2, d, 0}, {3, 0, 0}, {4, 2, 0}};
}

TEST(MethodBoundaries, LeastSquaresSegmentWhoseWorstSampleIsExactlyDFits) {
  const float d = 0.25f;
  const Vectorization at = vectorize(test::curve_of(zigzag(d), false), fit_only(FitMethod::LeastSquares, d));
  // Segment 0–6 fits (worst distance == D), 0–7 does not; the guarantee leaves 0–6 alone since no
  // sample is farther than D from that chord (samples 1, 2, 4, 5 are exactly D from it).
  EXPECT_THAT(at.positions, ElementsAre(0, 6, 7));
  const Vectorization inside =
      vectorize(test::curve_of(zigzag(d), false), fit_only(FitMethod::LeastSquares, above(d)));
  EXPECT_THAT(inside.positions, ElementsAre(0, 6, 7));
  // Sample 3 moved 2⁻¹⁰ off the axis: the line follows it by a seventh of that, the samples on
  // the other side end a little more than D from it, and segment 0–6 no longer fits: the last
  // sample that fits, 5, ends the segment. (The chord 0–6 and D are unchanged.)
  for (const float middle : {1.0f / 1024.0f, -1.0f / 1024.0f}) {
    const Vectorization outside =
        vectorize(test::curve_of(zigzag(d, middle), false), fit_only(FitMethod::LeastSquares, d));
    EXPECT_THAT(outside.positions, Contains(5)) << middle;
    EXPECT_THAT(outside.positions, Not(ElementsAre(0, 6, 7))) << middle;
  }
}

TEST(MethodBoundaries, TangentWindowIsWSamplesEachSide) {
  // Every chord a window off by one would take has another direction: the tangent at sample 0 is
  // the chord 0 → w (the curve's start clips the window's other side), and the tangent at the
  // first vertex p is the chord p − w → p + w.
  const std::vector<glm::vec3> points = {{0, 0, 0},    {1, -0.25f, 0}, {2, 0, 0},    {3, 0.25f, 0}, {4, 0.5f, 0},
                                         {5, 0.75f, 0}, {6, 0.75f, 0},  {7, 1.5f, 0}, {8, 1.5f, 0}};
  const RawCurve curve = test::curve_of(points, false);
  const auto chord = [&](int from, int to) { return glm::dvec3(points[to]) - glm::dvec3(points[from]); };

  const Vectorization two = vectorize(curve, fit_only(FitMethod::Tangent, 0.5f, 2));
  ASSERT_THAT(tangent_positions(two), ElementsAre(0, 4));
  EXPECT_EQ(two.tangents[0].direction, glm::vec3(1, 0, 0));  // chord 0 → 2
  expect_direction(two.tangents[1].direction, chord(2, 6), "w = 2 at sample 4");
  EXPECT_THAT(two.positions, ElementsAre(0, 4, 8));

  const Vectorization one = vectorize(curve, fit_only(FitMethod::Tangent, 0.5f, 1));
  ASSERT_THAT(tangent_positions(one), ElementsAre(0, 3));
  expect_direction(one.tangents[0].direction, chord(0, 1), "w = 1 at sample 0");
  expect_direction(one.tangents[1].direction, chord(2, 4), "w = 1 at sample 3");
  EXPECT_THAT(one.positions, ElementsAre(0, 3, 8));

  const Vectorization three = vectorize(curve, fit_only(FitMethod::Tangent, 0.5f, 3));
  ASSERT_THAT(tangent_positions(three), ElementsAre(0, 7));
  expect_direction(three.tangents[0].direction, chord(0, 3), "w = 3 at sample 0");
  EXPECT_THAT(three.positions, ElementsAre(0, 6, 7, 8));
}

// --- the paper's chord-length ratio ------------------------------------------------------------

TEST(MethodBoundaries, ChordRatioExactlyAtTheThresholdIsACusp) {
  // A right angle at sample 4 with straight arms longer than k = 2: c = 0.5 exactly there.
  std::vector<glm::vec3> points;
  for (int i = 0; i <= 4; ++i) points.emplace_back(float(i), 0, 0);
  for (int i = 1; i <= 4; ++i) points.emplace_back(4, float(i), 0);
  const CuspDetection at = detect_cusps_chord_ratio(points, false, {.k = 2, .threshold = 0.5f});
  EXPECT_EQ(at.significance[4], 0.5f);
  EXPECT_THAT(at.cusps, ElementsAre(4));
  EXPECT_THAT(detect_cusps_chord_ratio(points, false, {.k = 2, .threshold = below(0.5f)}).cusps, ElementsAre(4));
  EXPECT_THAT(detect_cusps_chord_ratio(points, false, {.k = 2, .threshold = above(0.5f)}).cusps, IsEmpty());
}

// A straight run along x with two samples pushed off it, at `a` (by ya) and `b` (by yb).
std::vector<glm::vec3> two_bumps(int a, float ya, int b, float yb) {
  std::vector<glm::vec3> points;
  for (int i = 0; i < 20; ++i) points.emplace_back(float(i), 0.0f, 0.0f);
  points[static_cast<std::size_t>(a)].y = ya;
  points[static_cast<std::size_t>(b)].y = yb;
  return points;
}

TEST(MethodBoundaries, ChordRatioLocalMaximumLooksExactlyKSamplesEachWay) {
  // k = 3. A bump 1 off the line and one 2 off it on the other side, k or k + 1 samples apart.
  const ChordRatioParameters parameters{.k = 3, .threshold = 0.05f};
  const auto cusps = [&](const std::vector<glm::vec3>& points) {
    return detect_cusps_chord_ratio(points, false, parameters);
  };
  // The larger value exactly k after, then exactly k before: the smaller one is no maximum.
  const CuspDetection later = cusps(two_bumps(8, 1.0f, 11, -2.0f));
  ASSERT_LT(later.significance[8], later.significance[11]);
  EXPECT_THAT(later.cusps, ElementsAre(11));
  const CuspDetection earlier = cusps(two_bumps(8, -2.0f, 11, 1.0f));
  ASSERT_GT(earlier.significance[8], earlier.significance[11]);
  EXPECT_THAT(earlier.cusps, ElementsAre(8));
  // k + 1 apart they do not see each other: both are cusps.
  EXPECT_THAT(cusps(two_bumps(8, 1.0f, 12, -2.0f)).cusps, ElementsAre(8, 12));
  EXPECT_THAT(cusps(two_bumps(8, -2.0f, 12, 1.0f)).cusps, ElementsAre(8, 12));
  // Equal values (mirror images) exactly k apart: the earlier is the cusp; k + 1 apart, both.
  const CuspDetection equal = cusps(two_bumps(8, 1.0f, 11, -1.0f));
  EXPECT_FLOAT_EQ(equal.significance[8], equal.significance[11]);
  EXPECT_THAT(equal.cusps, ElementsAre(8));
  EXPECT_THAT(cusps(two_bumps(8, 1.0f, 12, -1.0f)).cusps, ElementsAre(8, 12));
}

// --- Teh–Chin -----------------------------------------------------------------------------------

TEST(MethodBoundaries, TehChinRegionOfSupportStopsAtEqualChords) {
  // An arch on two parallel walls: at its top (sample 3) the chords to samples 2 and 4 and to
  // samples 1 and 5 both have length 2, while P_3's distance from them grows (1, then 2), so
  // only condition (a), l_i1 >= l_i2, ends the region there: k_3 = 1.
  const std::vector<glm::vec3> arch = {{-1, -3, 0}, {-1, -2, 0}, {-1, -1, 0}, {0, 0, 0},
                                       {1, -1, 0},  {1, -2, 0},  {1, -3, 0}};
  EXPECT_EQ(detect_dominant_points_teh_chin(arch, false).support[3], 1);
  // A right angle at sample 4 with straight arms: the chord grows with k and d / l stays 1/2, so
  // only condition (b), d_i1 / l_i1 >= d_i2 / l_i2 with equality, ends the region: k_4 = 1.
  std::vector<glm::vec3> corner;
  for (int i = 4; i > 0; --i) corner.emplace_back(float(i), 0, 0);
  for (int i = 0; i <= 4; ++i) corner.emplace_back(0, float(i), 0);
  const CuspDetection detection = detect_dominant_points_teh_chin(corner, false);
  EXPECT_EQ(detection.support[4], 1);
  EXPECT_THAT(detection.cusps, ElementsAre(4));
}

TEST(MethodBoundaries, TehChinSuppressionReachesHalfTheRegionOfSupport) {
  // Regions of support 1, 2, 1, 1, 1 at samples 1 … 5, and k-cosine rising from sample 1 to 4.
  // Sample 2 (k = 2: neighbours within 2 / 2 = 1) is suppressed by sample 3, one sample away and
  // more significant. Sample 1 (k = 1: within 1 / 2 = 0, no neighbour) survives that step
  // although sample 2 beside it is more significant, and keeps its place since sample 2 did not
  // survive (step e); sample 3 (k = 1) then yields to sample 4 (step e).
  const std::vector<glm::vec3> points = {{2, 0, 0}, {4, 1, 0},  {6, 4, 0}, {7, 5, 0},
                                         {9, 2, 0}, {11, 5, 0}, {14, 8, 0}};
  const CuspDetection detection = detect_dominant_points_teh_chin(points, false);
  EXPECT_THAT(detection.support, ElementsAre(0, 1, 2, 1, 1, 1, 0));
  ASSERT_LT(detection.significance[1], detection.significance[2]);
  ASSERT_LT(detection.significance[2], detection.significance[3]);
  ASSERT_LT(detection.significance[3], detection.significance[4]);
  EXPECT_THAT(detection.cusps, ElementsAre(1, 4));
}

}  // namespace
}  // namespace crowd::retarget
