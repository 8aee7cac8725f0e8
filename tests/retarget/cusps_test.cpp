#include "retarget/method/cusps.h"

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

using ::testing::Contains;
using ::testing::ElementsAre;
using ::testing::ElementsAreArray;
using ::testing::HasSubstr;
using ::testing::IsEmpty;
using ::testing::StartsWith;
using ::testing::ThrowsMessage;

constexpr SignificanceMeasure kMeasures[] = {SignificanceMeasure::KCosine, SignificanceMeasure::KCurvature,
                                             SignificanceMeasure::OneCurvature};

std::vector<int> shifted(const std::vector<int>& indices, int shift, int n) {
  std::vector<int> out;
  for (const int i : indices) out.push_back(((i - shift) % n + n) % n);
  std::sort(out.begin(), out.end());
  return out;
}

// A closed star-like curve with corners of several sharpnesses between smooth bulges, irregularly
// sampled (seeded), so that no two values tie by symmetry.
std::vector<glm::vec3> irregular_curve() {
  std::mt19937 random(11);
  std::uniform_real_distribution<double> jitter(0.6, 1.4);
  const double tips[] = {1.0, 0.55, 0.9, 0.5, 1.1, 0.6, 0.8};
  std::vector<glm::vec3> points;
  const int lobes = 7, per_lobe = 16;
  for (int lobe = 0; lobe < lobes; ++lobe) {
    for (int s = 0; s < per_lobe; ++s) {
      const double u = (s + 0.5 * (jitter(random) - 1.0)) / per_lobe;  // 0..1 across a lobe
      const double angle = 2.0 * test::kPi * (lobe + u) / lobes;
      // A corner at u = 0 (|u − 0.5| largest) and a round bulge in between.
      const double r = 1.0 + tips[lobe] * (0.5 - std::abs(u - 0.5)) * (1.0 + 0.3 * std::sin(6.0 * u));
      points.emplace_back(static_cast<float>(r * std::cos(angle)), static_cast<float>(r * std::sin(angle)), 0.0f);
    }
  }
  return points;
}

// An out-and-back stroke along a slanted line in 3D (a punch): `out` steps of 0.02 m out, the
// turn sample repeated `pause` extra times, then back along a line `drift` m off the way out.
std::vector<glm::vec3> punch(int out, int pause, float drift = 0.0f) {
  const glm::vec3 direction = glm::normalize(glm::vec3(0.8f, 0.3f, -0.52f));
  const glm::vec3 side = glm::normalize(glm::cross(direction, glm::vec3(0, 1, 0)));
  std::vector<glm::vec3> points;
  for (int i = 0; i <= out; ++i) points.push_back(0.02f * float(i) * direction);
  for (int i = 0; i < pause; ++i) points.push_back(points.back());
  for (int i = out - 1; i >= 0; --i)
    points.push_back(0.02f * float(i) * direction + drift * float(out - i) / float(out) * side);
  return points;
}

// --- turning points ---------------------------------------------------------------------------

TEST(TurningPoints, AnOutAndBackStrokeKeepsItsTurnWithEitherDetector) {
  // The turn is sample 10; with one repeated sample there, the chord ratio sees c = 0 around it.
  for (const int pause : {0, 1, 3}) {
    for (const float drift : {0.0f, 0.004f}) {
      const auto points = punch(10, pause, drift);
      const CuspDetection paper = detect_cusps_chord_ratio(points, false, {.k = 3, .threshold = 0.25f});
      EXPECT_THAT(paper.cusps, Contains(10)) << "pause " << pause << " drift " << drift;
      EXPECT_EQ(paper.cusps.size(), 1u) << "pause " << pause << " drift " << drift;
      const CuspDetection teh_chin = detect_dominant_points_teh_chin(points, false);
      EXPECT_THAT(teh_chin.cusps, Contains(10)) << "pause " << pause << " drift " << drift;
    }
  }
  // Without the rule the repeated turn sample is invisible to the chord ratio: c = 0 next to it.
  const auto points = punch(10, 1);
  const CuspDetection paper = detect_cusps_chord_ratio(points, false, {.k = 3, .threshold = 0.25f});
  EXPECT_LT(paper.significance[10], 1e-5f);
  EXPECT_THAT(paper.turning_points, ElementsAre(10));
}

TEST(TurningPoints, TheTurningAngleIsTheThreshold) {
  // Two straight arms meeting at P_10, turning by just over and just under kTurningAngle (float
  // rounding of the points moves the measured angle by ~1e-7 rad, so the margin is 1e-4 rad);
  // arms of unequal length, so the chord ratio stays small (≈ 0.06) and only rule 3 can fire.
  for (const float margin : {1e-4f, -1e-4f}) {
    const float turn = kTurningAngle + margin;
    std::vector<glm::vec3> points;
    for (int i = 0; i <= 10; ++i) points.emplace_back(0.3f * float(i), 0.0f, 0.0f);
    const glm::vec3 back(std::cos(turn), std::sin(turn), 0.0f);
    for (int i = 1; i <= 4; ++i) points.push_back(points[10] + 0.03f * float(i) * back);
    const CuspDetection detection = detect_cusps_chord_ratio(points, false, {.k = 3, .threshold = 0.25f});
    EXPECT_LT(detection.significance[10], 0.1f);
    if (margin > 0.0f)
      EXPECT_THAT(detection.turning_points, ElementsAre(10));
    else
      EXPECT_THAT(detection.turning_points, IsEmpty());
    EXPECT_EQ(detection.cusps, detection.turning_points);
  }
}

TEST(TurningPoints, InvariantUnderSimilarityAndAbsentFromSmoothOrCorneredCurves) {
  const auto points = punch(12, 2, 0.003f);
  const auto reference = detect_cusps_chord_ratio(points, false, {.k = 2, .threshold = 0.25f}).cusps;
  const auto moved = test::transformed(points, test::rotation(1.1, {0.2, 1, 0.4}), 7.5, {3, -2, 1});
  EXPECT_EQ(detect_cusps_chord_ratio(moved, false, {.k = 2, .threshold = 0.25f}).cusps, reference);
  // A circle turns smoothly and a square turns by 90°: no turning points on either.
  EXPECT_THAT(detect_cusps_chord_ratio(test::circle(60, 1.0f), true, {.k = 3, .threshold = 0.25f}).turning_points,
              IsEmpty());
  EXPECT_THAT(detect_dominant_points_teh_chin(test::square(5, 1.0f), true).turning_points, IsEmpty());
}

// --- the paper's chord-length ratio -------------------------------------------------------------

TEST(ChordRatio, CircleHasTheAnalyticConstantCurvatureAndNoCusps) {
  const int n = 72;
  const auto points = test::circle(n, 2.0f, {3.0f, -1.0f, 0.0f});
  for (const int k : {1, 3, 9, 20}) {
    const double theta = k * 2.0 * test::kPi / n;
    const double expected = (1.0 - std::cos(theta)) / (2.0 * std::sin(theta));
    for (int i = 0; i < n; ++i)
      EXPECT_NEAR(chord_ratio_curvature(points, true, i, k), expected, 2e-6 * (1.0 + expected)) << "k " << k << " i " << i;
    const CuspDetection detection = detect_cusps_chord_ratio(points, true, {.k = k, .threshold = 0.0f});
    EXPECT_THAT(detection.cusps, IsEmpty()) << "k " << k;
  }
}

TEST(ChordRatio, SinglePointRejectsMissingNeighbours) {
  const auto points = test::square(3, 3.0f);  // 12 samples
  EXPECT_NO_THROW((void)chord_ratio_curvature(points, true, 0, 5));
  EXPECT_THAT([&] { (void)chord_ratio_curvature(points, true, 0, 6); },
              ThrowsMessage<InputError>(StartsWith("chord ratio: sample 0 with k 6: expected 0 <= i < 12 and both neighbours on the closed curve")));
  EXPECT_THAT([&] { (void)chord_ratio_curvature(points, false, 2, 3); }, ThrowsMessage<InputError>(HasSubstr("open curve")));
  EXPECT_THAT([&] { (void)chord_ratio_curvature(points, false, 9, 3); }, ThrowsMessage<InputError>(HasSubstr("open curve")));
  EXPECT_THAT([&] { (void)chord_ratio_curvature(points, true, 12, 1); }, ThrowsMessage<InputError>(HasSubstr("sample 12")));
  EXPECT_THAT([&] { (void)chord_ratio_curvature(points, true, 3, 0); }, ThrowsMessage<InputError>(HasSubstr("with k 0")));
  EXPECT_EQ(chord_ratio_curvature(points, false, 3, 3), 0.5f);  // the corner (3, 0)
}

TEST(ChordRatio, RightAngleApexIsOneHalf) {
  const auto points = test::square(6, 6.0f);  // integer samples, corners at 0, 6, 12, 18
  for (const int k : {1, 2, 6})
    for (const int corner : {0, 6, 12, 18}) EXPECT_FLOAT_EQ(chord_ratio_curvature(points, true, corner, k), 0.5f);
  EXPECT_EQ(chord_ratio_curvature(points, true, 3, 2), 0.0f);  // mid-side
}

TEST(ChordRatio, PolygonCornersAreTheCusps) {
  for (const int corners : {3, 4, 5, 6, 8}) {
    const int per_side = 9;
    const auto points = test::polygon(corners, per_side, 1.5f, 0.3);
    std::vector<int> expected;
    for (int c = 0; c < corners; ++c) expected.push_back(c * per_side);
    const CuspDetection detection = detect_cusps_chord_ratio(points, true, {.k = 3, .threshold = 0.1f});
    EXPECT_THAT(detection.cusps, ElementsAreArray(expected)) << corners << " corners";
    // The apex value is 1 / (2 tan(φ / 2)) for interior angle φ = π − 2π / corners.
    const double phi = test::kPi - 2.0 * test::kPi / corners;
    EXPECT_NEAR(detection.significance[per_side], 1.0 / (2.0 * std::tan(phi / 2.0)), 1e-5);
    EXPECT_THAT(detection.support, ::testing::Each(3));
  }
}

TEST(ChordRatio, ThresholdSelectsTheSharperCorners) {
  // A right-angle corner (c = 0.5) and a 150° corner (c = 1 / (2 tan 75°) ≈ 0.134) on an open polyline.
  std::vector<glm::vec3> points;
  for (int i = 0; i <= 10; ++i) points.emplace_back(i, 0, 0);                      // 0..10 along x
  for (int i = 1; i <= 10; ++i) points.emplace_back(10, i, 0);                     // corner at 10
  const glm::vec3 d(-std::sin(test::kPi / 6), std::cos(test::kPi / 6), 0);         // turn 30° at 20
  for (int i = 1; i <= 10; ++i) points.push_back(glm::vec3(10, 10, 0) + float(i) * d);
  EXPECT_THAT(detect_cusps_chord_ratio(points, false, {.k = 4, .threshold = 0.1f}).cusps, ElementsAre(10, 20));
  EXPECT_THAT(detect_cusps_chord_ratio(points, false, {.k = 4, .threshold = 0.3f}).cusps, ElementsAre(10));
  EXPECT_THAT(detect_cusps_chord_ratio(points, false, {.k = 4, .threshold = 0.6f}).cusps, IsEmpty());
}

TEST(ChordRatio, OpenCurveEndsAreNotEvaluatedAndStraightLinesHaveNoCusps) {
  std::vector<glm::vec3> line;
  for (int i = 0; i < 20; ++i) line.emplace_back(0.3f * float(i), -0.7f * float(i), 0.1f * float(i));
  const CuspDetection detection = detect_cusps_chord_ratio(line, false, {.k = 3, .threshold = 0.0f});
  EXPECT_THAT(detection.cusps, IsEmpty());
  EXPECT_THAT(std::vector<int>(detection.support.begin(), detection.support.begin() + 4), ElementsAre(0, 0, 0, 3));
  EXPECT_EQ(detection.support[16], 3);
  EXPECT_EQ(detection.support[17], 0);
  EXPECT_EQ(detection.significance[0], 0.0f);
}

TEST(ChordRatio, DegenerateChordsGiveNoNaN) {
  // Out and back: at samples 0 and 2 both neighbours coincide (L = 0) and the point lies off them.
  const std::vector<glm::vec3> hairpin = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {1, 0, 0}};
  const CuspDetection detection = detect_cusps_chord_ratio(hairpin, true, {.k = 1, .threshold = 0.25f});
  EXPECT_TRUE(std::isinf(detection.significance[0]));
  EXPECT_TRUE(std::isinf(detection.significance[2]));
  EXPECT_EQ(detection.significance[1], 0.0f);
  EXPECT_THAT(detection.cusps, ElementsAre(0, 2));
  const std::vector<glm::vec3> still(5, glm::vec3(1, 2, 3));
  for (const float value : detect_cusps_chord_ratio(still, true, {.k = 2, .threshold = 0.0f}).significance)
    EXPECT_EQ(value, 0.0f);
  for (const auto measure : kMeasures)
    for (const float value : detect_dominant_points_teh_chin(still, true, measure).significance)
      EXPECT_FALSE(std::isnan(value));
}

TEST(ChordRatio, InvariantUnderRotationTranslationScaleAndStartShift) {
  const auto points = irregular_curve();
  const ChordRatioParameters parameters{.k = 4, .threshold = 0.05f};
  const CuspDetection reference = detect_cusps_chord_ratio(points, true, parameters);
  ASSERT_GE(reference.cusps.size(), 5u);
  const auto same = [&](const std::vector<glm::vec3>& moved, const char* what) {
    const CuspDetection detection = detect_cusps_chord_ratio(moved, true, parameters);
    EXPECT_EQ(detection.cusps, reference.cusps) << what;
    for (std::size_t i = 0; i < points.size(); ++i)
      EXPECT_NEAR(detection.significance[i], reference.significance[i], 1e-4 * (1.0 + reference.significance[i])) << what;
  };
  same(test::transformed(points, test::rotation(0.7, {0, 0, 1}), 1.0, {0, 0, 0}), "2D rotation");
  same(test::transformed(points, test::rotation(2.1, {1, -2, 0.5}), 1.0, {0, 0, 0}), "3D rotation");
  same(test::transformed(points, glm::mat3(1.0f), 1.0, {12.5, -40.0, 3.0}), "translation");
  same(test::transformed(points, glm::mat3(1.0f), 0.013, {0, 0, 0}), "scale down");
  same(test::transformed(points, test::rotation(-1.3, {0.2, 1, 1}), 250.0, {-7, 3, 1}), "similarity");
  const int n = static_cast<int>(points.size()), shift = 37;
  EXPECT_EQ(detect_cusps_chord_ratio(test::rotated_start(points, shift), true, parameters).cusps,
            shifted(reference.cusps, shift, n));
}

TEST(ChordRatio, ValidatesParametersByName) {
  const auto points = test::circle(11, 1.0f);
  const auto detect = [&](int k, float threshold, bool closed) {
    return [=] { (void)detect_cusps_chord_ratio(points, closed, {.k = k, .threshold = threshold}); };
  };
  EXPECT_THAT(detect(0, 0.1f, true), ThrowsMessage<InputError>(StartsWith("k: expected an integer from 1 to 5 for a closed curve of 11 samples, got 0")));
  EXPECT_THAT(detect(6, 0.1f, true), ThrowsMessage<InputError>(HasSubstr("got 6")));
  EXPECT_NO_THROW(detect(5, 0.1f, true)());
  EXPECT_THAT(detect(11, 0.1f, false), ThrowsMessage<InputError>(StartsWith("k: expected an integer from 1 to 10 for an open curve")));
  EXPECT_NO_THROW(detect(10, 0.1f, false)());
  EXPECT_THAT(detect(2, -0.5f, true), ThrowsMessage<InputError>(StartsWith("threshold: expected a finite number >= 0, got -0.5")));
  EXPECT_THAT(detect(2, NAN, true), ThrowsMessage<InputError>(HasSubstr("got nan")));
  EXPECT_THAT([] { (void)detect_cusps_chord_ratio(std::vector<glm::vec3>(2), true, {}); },
              ThrowsMessage<InputError>(HasSubstr("expected at least 3 samples, got 2")));
  std::vector<glm::vec3> bad = points;
  bad[4].y = INFINITY;
  EXPECT_THAT([&] { (void)detect_cusps_chord_ratio(bad, true, {}); },
              ThrowsMessage<InputError>(HasSubstr("points[4]: expected finite coordinates")));
  EXPECT_THAT([&] { (void)detect_dominant_points_teh_chin(bad, true); },
              ThrowsMessage<InputError>(HasSubstr("points[4]: expected finite coordinates")));
}

// --- Teh and Chin -------------------------------------------------------------------------------

TEST(TehChin, SquareAndPolygonCornersByEveryMeasure) {
  for (const auto measure : kMeasures) {
    EXPECT_THAT(detect_dominant_points_teh_chin(test::square(5, 5.0f), true, measure).cusps, ElementsAre(0, 5, 10, 15))
        << to_string(measure);
    for (const int corners : {3, 5, 6}) {
      std::vector<int> expected;
      for (int c = 0; c < corners; ++c) expected.push_back(c * 7);
      EXPECT_THAT(detect_dominant_points_teh_chin(test::polygon(corners, 7, 2.0f, 0.2), true, measure).cusps,
                  ElementsAreArray(expected))
          << to_string(measure) << ", " << corners << " corners";
    }
  }
}

TEST(TehChin, CircleRegionOfSupportGrowsUntilTheChordIsADiameter) {
  // On a circle d/l keeps growing with k, so only (a) stops it: the chord P_{i−k}P_{i+k} is longest
  // at k = n / 4, when the region spans half the circle.
  const CuspDetection detection = detect_dominant_points_teh_chin(test::circle(40, 1.0f), true);
  EXPECT_THAT(detection.support, ::testing::Each(10));
}

TEST(TehChin, OpenCurvesKeepTheirEndsOutOfTheList) {
  std::vector<glm::vec3> l_shape;
  for (int i = 0; i <= 6; ++i) l_shape.emplace_back(i, 0, 0);
  for (int i = 1; i <= 6; ++i) l_shape.emplace_back(6, i, 0);
  for (const auto measure : kMeasures) {
    const CuspDetection detection = detect_dominant_points_teh_chin(l_shape, false, measure);
    EXPECT_THAT(detection.cusps, ElementsAre(6)) << to_string(measure);
    EXPECT_EQ(detection.support.front(), 0);
    EXPECT_EQ(detection.support.back(), 0);
  }
  std::vector<glm::vec3> line;
  for (int i = 0; i < 10; ++i) line.emplace_back(0.5f * float(i), 0.25f * float(i), 0);
  EXPECT_THAT(detect_dominant_points_teh_chin(line, false).cusps, IsEmpty());
}

TEST(TehChin, PlanarCurveIn3DMatches2D) {
  for (const auto& points : {test::square(4, 4.0f), test::polygon(6, 5, 1.0f, 0.1), test::polygon(5, 8, 3.0f, 0.4)}) {
    const auto lifted = test::transformed(points, test::rotation(1.1, {1, 1, 0}), 1.0, {0.5, 0, -2});
    for (const auto measure : kMeasures)
      EXPECT_EQ(detect_dominant_points_teh_chin(lifted, true, measure).cusps,
                detect_dominant_points_teh_chin(points, true, measure).cusps)
          << to_string(measure) << ", " << points.size() << " samples";
  }
}

TEST(TehChin, ExactlyInvariantUnderExactMotionsAndStartShift) {
  const auto chromosome = test::chromosome();
  if (!chromosome) GTEST_SKIP() << "shared data absent: " << test::chromosome_path();
  const std::vector<glm::vec3>& points = chromosome->points;
  const int n = static_cast<int>(points.size());
  // Integer translation, quarter turns, mirror-free scale by a power of two: exact in float, so
  // every tie stays a tie and the result must not change at all.
  const glm::mat3 quarter_turn(0, 1, 0, -1, 0, 0, 0, 0, 1);
  for (const auto measure : kMeasures) {
    const CuspDetection reference = detect_dominant_points_teh_chin(points, true, measure);
    EXPECT_EQ(detect_dominant_points_teh_chin(test::transformed(points, glm::mat3(1.0f), 1.0, {1000, -512, 0}), true, measure).cusps,
              reference.cusps);
    EXPECT_EQ(detect_dominant_points_teh_chin(test::transformed(points, quarter_turn, 1.0, {0, 0, 0}), true, measure).cusps,
              reference.cusps);
    EXPECT_EQ(detect_dominant_points_teh_chin(test::transformed(points, glm::mat3(1.0f), 0.125, {0, 0, 0}), true, measure).cusps,
              reference.cusps);
    for (const int shift : {1, 17, 59})
      EXPECT_EQ(detect_dominant_points_teh_chin(test::rotated_start(points, shift), true, measure).cusps,
                shifted(reference.cusps, shift, n))
          << to_string(measure) << " shift " << shift;
  }
}

TEST(TehChin, ChromosomeReproducesThePublishedResult) {
  const auto chromosome = test::chromosome();
  if (!chromosome) GTEST_SKIP() << "shared data absent: " << test::chromosome_path();
  const std::vector<glm::vec3>& points = chromosome->points;
  const struct {
    SignificanceMeasure measure;
    std::vector<int> dominant;
    double ise;
    double max_error;
  } expected[] = {
      // k-cosine: n_d = 15, ISE 7.20, E_max 0.74 as reported for Teh–Chin in the literature.
      {SignificanceMeasure::KCosine, {1, 10, 14, 17, 22, 25, 29, 31, 36, 42, 46, 49, 53, 55, 59}, 7.1958, 0.7428},
      {SignificanceMeasure::KCurvature, {1, 10, 14, 16, 18, 22, 25, 29, 31, 36, 42, 46, 49, 53, 55, 59}, 5.9144, 0.7071},
      {SignificanceMeasure::OneCurvature, {1, 10, 14, 17, 22, 25, 29, 31, 36, 42, 46, 49, 53, 55, 59}, 7.1958, 0.7428},
  };
  for (const auto& e : expected) {
    const CuspDetection detection = detect_dominant_points_teh_chin(points, true, e.measure);
    const DominantPointMetrics metrics = dominant_point_metrics(points, true, detection.cusps);
    std::cout << "[chromosome] Teh-Chin " << to_string(e.measure) << ": n_d " << metrics.dominant << ", CR "
              << metrics.compression_ratio << ", ISE " << metrics.integral_square_error << ", E_max "
              << metrics.max_error << ", FOM " << metrics.figure_of_merit.value_or(0.0) << "\n";
    EXPECT_EQ(detection.cusps, e.dominant) << to_string(e.measure);
    EXPECT_NEAR(metrics.integral_square_error, e.ise, 1e-3) << to_string(e.measure);
    EXPECT_NEAR(metrics.max_error, e.max_error, 1e-3) << to_string(e.measure);
  }
}

TEST(TehChin, ChromosomeRegionsOfSupport) {
  const auto chromosome = test::chromosome();
  if (!chromosome) GTEST_SKIP() << "shared data absent: " << test::chromosome_path();
  const CuspDetection detection = detect_dominant_points_teh_chin(chromosome->points, true);
  // A few points checked by hand: 0 at the tip (the chord stops growing at k = 1), 5 in the middle of
  // the long diagonal (d = 0 until the chord reaches past its ends), 17 at a broad corner.
  EXPECT_EQ(detection.support[0], 1);
  EXPECT_EQ(detection.support[5], 6);
  EXPECT_EQ(detection.support[17], 6);
  EXPECT_NEAR(detection.significance[53], std::cos(test::kPi / 4), 1e-6);  // a 45° hairpin, k = 1
}

TEST(SignificanceMeasure, NamesRoundTrip) {
  for (const auto measure : kMeasures) EXPECT_EQ(parse_significance_measure(to_string(measure), "--measure"), measure);
  EXPECT_THAT([] { (void)parse_significance_measure("cosine", "--measure"); },
              ThrowsMessage<InputError>(StartsWith("--measure: expected \"k-cosine\", \"k-curvature\" or \"1-curvature\", got \"cosine\"")));
}

}  // namespace
}  // namespace crowd::retarget
