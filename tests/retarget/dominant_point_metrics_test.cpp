#include "retarget/method/dominant_point_metrics.h"

#include <cmath>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "retarget/scene/input_error.h"
#include "tests/retarget/curve_shapes.h"

namespace crowd::retarget {
namespace {

using ::testing::HasSubstr;
using ::testing::StartsWith;
using ::testing::ThrowsMessage;

// A zigzag whose samples lie 1 off the x axis: with only the ends dominant the errors are 1, 0, 1.
const std::vector<glm::vec3> kZigzag = {{0, 0, 0}, {1, 1, 0}, {2, 0, 0}, {3, -1, 0}, {4, 0, 0}};
// The square [0, 2]² with its side midpoints, counter-clockwise from (0, 0).
const std::vector<glm::vec3> kSquare = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {2, 1, 0},
                                        {2, 2, 0}, {1, 2, 0}, {0, 2, 0}, {0, 1, 0}};

TEST(DominantPointMetrics, OpenCurveByHand) {
  const DominantPointMetrics metrics = dominant_point_metrics(kZigzag, false, std::vector<int>{});
  EXPECT_EQ(metrics.points, 5);
  EXPECT_EQ(metrics.dominant, 2);  // the ends, implicitly
  EXPECT_DOUBLE_EQ(metrics.compression_ratio, 2.5);
  EXPECT_DOUBLE_EQ(metrics.integral_square_error, 2.0);  // 1² + 0² + (−1)²
  EXPECT_DOUBLE_EQ(metrics.max_error, 1.0);
  ASSERT_TRUE(metrics.figure_of_merit.has_value());
  EXPECT_DOUBLE_EQ(*metrics.figure_of_merit, 1.25);
  // Listing the ends changes nothing.
  const DominantPointMetrics explicit_ends = dominant_point_metrics(kZigzag, false, std::vector<int>{0, 4});
  EXPECT_EQ(explicit_ends.dominant, 2);
  EXPECT_DOUBLE_EQ(explicit_ends.integral_square_error, 2.0);
  // With the peak dominant: chords (0,0)-(1,1) and (1,1)-(4,0); errors 0 and the distances of (2,0)
  // and (3,−1) to the line x + 3y = 4: 2/√10 and 4/√10.
  const DominantPointMetrics peak = dominant_point_metrics(kZigzag, false, std::vector<int>{1});
  EXPECT_EQ(peak.dominant, 3);
  EXPECT_NEAR(peak.integral_square_error, (4.0 + 16.0) / 10.0, 1e-12);
  EXPECT_NEAR(peak.max_error, 4.0 / std::sqrt(10.0), 1e-12);
}

TEST(DominantPointMetrics, ClosedCurveByHandIncludingTheWrap) {
  const DominantPointMetrics corners = dominant_point_metrics(kSquare, true, std::vector<int>{0, 2, 4, 6});
  EXPECT_EQ(corners.dominant, 4);
  EXPECT_DOUBLE_EQ(corners.compression_ratio, 2.0);
  EXPECT_EQ(corners.integral_square_error, 0.0);
  EXPECT_EQ(corners.max_error, 0.0);
  EXPECT_FALSE(corners.figure_of_merit.has_value());  // ISE 0: FOM infinite, reported as none
  // The diagonal (0,0)-(2,2) both ways: (1,0), (2,1), (1,2), (0,1) lie 1/√2 off, (2,0) and (0,2) √2.
  const DominantPointMetrics diagonal = dominant_point_metrics(kSquare, true, std::vector<int>{0, 4});
  EXPECT_NEAR(diagonal.integral_square_error, 4 * 0.5 + 2 * 2.0, 1e-12);
  EXPECT_NEAR(diagonal.max_error, std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(*diagonal.figure_of_merit, 4.0 / 6.0, 1e-12);
  // The wrap bracket: 6 -> 0 covers sample 7 only.
  const DominantPointMetrics wrap = dominant_point_metrics(kSquare, true, std::vector<int>{2, 6});
  EXPECT_NEAR(wrap.integral_square_error, 6.0, 1e-12);
}

TEST(DominantPointMetrics, SegmentDistancesCountWhatLiesBeyondTheChordsEnds) {
  // An out-and-back: samples beyond the chord's far end are on its line (error 0) but 1 and 2
  // from its segment.
  const std::vector<glm::vec3> back = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {3, 0, 0}, {4, 0, 0}, {3, 0, 0}, {2, 0, 0}};
  const DominantPointMetrics lines = dominant_point_metrics(back, false, std::vector<int>{});
  EXPECT_DOUBLE_EQ(lines.integral_square_error, 0.0);
  const DominantPointMetrics segments = dominant_point_metrics(back, false, std::vector<int>{}, ErrorMeasure::Segment);
  EXPECT_DOUBLE_EQ(segments.integral_square_error, 0.0 + 0.0 + 1.0 + 4.0 + 1.0);  // (3,0), (4,0), (3,0) beyond (2,0)
  EXPECT_DOUBLE_EQ(segments.max_error, 2.0);
  // Where every sample projects inside its chord the two measures agree.
  for (const auto& dominant : {std::vector<int>{}, std::vector<int>{1}, std::vector<int>{2}}) {
    const auto a = dominant_point_metrics(kZigzag, false, dominant);
    const auto b = dominant_point_metrics(kZigzag, false, dominant, ErrorMeasure::Segment);
    EXPECT_DOUBLE_EQ(a.integral_square_error, b.integral_square_error);
  }
  for (const auto measure : {ErrorMeasure::Line, ErrorMeasure::Segment})
    EXPECT_EQ(parse_error_measure(to_string(measure), "--error-to"), measure);
  EXPECT_THAT([] { (void)parse_error_measure("chord", "--error-to"); },
              ThrowsMessage<InputError>(StartsWith("--error-to: expected \"line\" or \"segment\", got \"chord\"")));
}

TEST(DominantPointMetrics, CoincidentBracketMeasuresToThePoint) {
  const std::vector<glm::vec3> loop = {{0, 0, 0}, {1, 0, 0}, {0, 0, 0}, {0, 3, 0}};
  const DominantPointMetrics metrics = dominant_point_metrics(loop, true, std::vector<int>{0, 2});
  EXPECT_DOUBLE_EQ(metrics.integral_square_error, 1.0 + 9.0);
  EXPECT_DOUBLE_EQ(metrics.max_error, 3.0);
}

TEST(DominantPointMetrics, InvariantUnderMotionsScaledByScaleAndStartShift) {
  const auto points = test::polygon(7, 6, 1.0f, 0.3);
  const std::vector<int> dominant = {0, 5, 13, 19, 27, 33};
  const DominantPointMetrics reference = dominant_point_metrics(points, true, dominant);
  ASSERT_GT(reference.integral_square_error, 0.01);
  for (const double scale : {1.0, 0.01, 37.0}) {
    // The offset grows with the scale so that float rounding stays the same relative size.
    const auto moved = test::transformed(points, test::rotation(0.9, {0.3, -1, 2}), scale, glm::dvec3(5, -3, 8) * scale);
    const DominantPointMetrics metrics = dominant_point_metrics(moved, true, dominant);
    EXPECT_EQ(metrics.dominant, reference.dominant);
    EXPECT_DOUBLE_EQ(metrics.compression_ratio, reference.compression_ratio);
    EXPECT_NEAR(metrics.integral_square_error, reference.integral_square_error * scale * scale,
                1e-5 * reference.integral_square_error * scale * scale);
    EXPECT_NEAR(metrics.max_error, reference.max_error * scale, 1e-5 * reference.max_error * scale);
  }
  const int shift = 10, n = static_cast<int>(points.size());
  std::vector<int> moved_indices;
  for (const int d : dominant) moved_indices.push_back((d - shift + n) % n);
  std::sort(moved_indices.begin(), moved_indices.end());
  const DominantPointMetrics shifted = dominant_point_metrics(test::rotated_start(points, shift), true, moved_indices);
  EXPECT_NEAR(shifted.integral_square_error, reference.integral_square_error, 1e-12);
  EXPECT_DOUBLE_EQ(shifted.max_error, reference.max_error);
}

TEST(DominantPointMetrics, ReproducesWuOnTheChromosome) {
  const auto chromosome = test::chromosome();
  if (!chromosome) GTEST_SKIP() << "shared data absent: " << test::chromosome_path();
  // Wu (Pattern Recognition 36, 2003): 17 points, ISE 5.01, E_max 0.64 on this curve.
  const std::vector<int> wu = {1, 10, 14, 16, 22, 27, 29, 31, 33, 37, 43, 46, 48, 50, 53, 55, 59};
  const DominantPointMetrics metrics = dominant_point_metrics(chromosome->points, true, wu);
  std::cout << "[chromosome] Wu 17 points: CR " << metrics.compression_ratio << ", ISE "
            << metrics.integral_square_error << ", E_max " << metrics.max_error << "\n";
  EXPECT_EQ(metrics.dominant, 17);
  EXPECT_NEAR(metrics.compression_ratio, 60.0 / 17.0, 1e-12);
  EXPECT_NEAR(metrics.integral_square_error, 5.012, 1e-3);
  EXPECT_NEAR(metrics.max_error, 0.640, 1e-3);
}

TEST(DominantPointMetrics, RejectsBadIndicesByPosition) {
  const auto metrics = [](std::vector<int> dominant, bool closed = true) {
    return [dominant = std::move(dominant), closed] { (void)dominant_point_metrics(kSquare, closed, dominant); };
  };
  EXPECT_THAT(metrics({0, 4, 3}), ThrowsMessage<InputError>(StartsWith("dominant[2]: expected indices in strictly increasing order, got 3 after 4")));
  EXPECT_THAT(metrics({0, 4, 4}), ThrowsMessage<InputError>(StartsWith("dominant[2]: expected indices in strictly increasing")));
  EXPECT_THAT(metrics({-1, 4}), ThrowsMessage<InputError>(StartsWith("dominant[0]: expected a sample index from 0 to 7, got -1")));
  EXPECT_THAT(metrics({0, 8}), ThrowsMessage<InputError>(StartsWith("dominant[1]: expected a sample index from 0 to 7, got 8")));
  EXPECT_THAT(metrics({3}), ThrowsMessage<InputError>(StartsWith("dominant: expected at least 2 dominant points on a closed curve, got 1")));
  EXPECT_NO_THROW(metrics({3}, false)());
  EXPECT_THAT([] { (void)dominant_point_metrics(std::vector<glm::vec3>(2), false, std::vector<int>{}); },
              ThrowsMessage<InputError>(HasSubstr("expected at least 3 samples, got 2")));
  std::vector<glm::vec3> bad = kSquare;
  bad[5].z = NAN;
  EXPECT_THAT([&] { (void)dominant_point_metrics(bad, true, std::vector<int>{0, 4}); },
              ThrowsMessage<InputError>(HasSubstr("points[5]: expected finite coordinates")));
}

}  // namespace
}  // namespace crowd::retarget
