#include "acquire/foreground.h"

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include "retarget/scene/input_error.h"
#include "tests/acquire/synthetic_frames.h"

namespace crowd::acquire {
namespace {

const cv::Size kSize(320, 240);
constexpr double kRadius = 12.0;

struct Coverage {
  double marker = 0.0;      // share of the marker's disc that is foreground
  double background = 0.0;  // share of the rest that is
};

Coverage coverage(const cv::Mat& mask, cv::Point2d centre) {
  cv::Mat disc = cv::Mat::zeros(mask.size(), CV_8UC1);
  cv::circle(disc, cv::Point(static_cast<int>(centre.x), static_cast<int>(centre.y)), static_cast<int>(kRadius - 2), 255, cv::FILLED);
  cv::Mat outside = cv::Mat::zeros(mask.size(), CV_8UC1);
  outside.setTo(255);
  cv::circle(outside, cv::Point(static_cast<int>(centre.x), static_cast<int>(centre.y)), static_cast<int>(kRadius + 3), 0, cv::FILLED);
  return {static_cast<double>(cv::countNonZero(mask & disc)) / cv::countNonZero(disc),
          static_cast<double>(cv::countNonZero(mask & outside)) / cv::countNonZero(outside)};
}

class ForegroundModels : public ::testing::TestWithParam<Subtractor> {};

TEST_P(ForegroundModels, FindTheMovingMarkerAndNothingElse) {
  // Twice round a circle: every pixel of the path is covered in a few frames only, and the
  // crossing points twice.
  const auto path = test::circle_path({160.0, 120.0}, 70.0, 40, 2.0);
  const FrameSequence sequence = test::moving_marker(path, kSize, kRadius, cv::Scalar(60, 210, 40));
  ForegroundOptions options;
  options.subtractor = GetParam();
  const auto masks = foreground_masks(sequence, std::nullopt, options);
  ASSERT_EQ(masks.size(), path.size());
  for (std::size_t i = 0; i < path.size(); ++i) {
    const Coverage c = coverage(masks[i], path[i]);
    EXPECT_GT(c.marker, 0.95) << "frame " << i;
    EXPECT_LT(c.background, 0.002) << "frame " << i;
  }
}

INSTANTIATE_TEST_SUITE_P(Subtractors, ForegroundModels, ::testing::Values(Subtractor::Mog2, Subtractor::Knn),
                         [](const auto& param_info) { return param_info.param == Subtractor::Mog2 ? "Mog2" : "Knn"; });

TEST(Foreground, AGivenBackgroundFrameIsTheModel) {
  const auto path = test::circle_path({160.0, 120.0}, 70.0, 10);
  const FrameSequence sequence = test::moving_marker(path, kSize, kRadius, cv::Scalar(60, 210, 40));
  const auto masks = foreground_masks(sequence, test::textured_background(kSize), ForegroundOptions{});
  for (std::size_t i = 0; i < path.size(); ++i) {
    const Coverage c = coverage(masks[i], path[i]);
    EXPECT_GT(c.marker, 0.95) << "frame " << i;
    EXPECT_LT(c.background, 0.002) << "frame " << i;
  }
  EXPECT_THROW((void)foreground_masks(sequence, cv::Mat(10, 10, CV_8UC3), ForegroundOptions{}), retarget::InputError);
}

TEST(Foreground, NothingMovesInAStill) {
  FrameSequence still = test::moving_marker(std::vector<cv::Point2d>(12, {100.0, 100.0}), kSize, kRadius, cv::Scalar(60, 210, 40));
  for (const cv::Mat& mask : foreground_masks(still, std::nullopt, ForegroundOptions{})) EXPECT_EQ(cv::countNonZero(mask), 0);
}

TEST(Foreground, NoiseDoesNotBecomeForeground) {
  const auto path = test::circle_path({160.0, 120.0}, 70.0, 30);
  FrameSequence sequence = test::moving_marker(path, kSize, kRadius, cv::Scalar(60, 210, 40));
  cv::RNG rng(5);
  for (cv::Mat& frame : sequence.frames) {
    cv::Mat noise(frame.size(), CV_16SC3);
    rng.fill(noise, cv::RNG::NORMAL, 0.0, 8.0);
    cv::Mat noisy;
    frame.convertTo(noisy, CV_16SC3);
    noisy += noise;
    noisy.convertTo(frame, CV_8UC3);
  }
  const auto masks = foreground_masks(sequence, std::nullopt, ForegroundOptions{});
  for (std::size_t i = 0; i < path.size(); ++i) {
    const Coverage c = coverage(masks[i], path[i]);
    EXPECT_GT(c.marker, 0.9) << "frame " << i;
    EXPECT_LT(c.background, 0.01) << "frame " << i;
  }
}

}  // namespace
}  // namespace crowd::acquire
