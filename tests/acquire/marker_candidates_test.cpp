#include "acquire/marker_candidates.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include "acquire/acquisition.h"
#include "retarget/scene/input_error.h"

namespace crowd::acquire {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

// One pixel of the given hue (degrees), fully saturated and bright, as 8-bit BGR.
cv::Vec3b of_hue(double degrees) {
  cv::Mat hsv(1, 1, CV_8UC3, cv::Scalar(degrees / 2.0, 255, 230)), bgr;
  cv::cvtColor(hsv, bgr, cv::COLOR_HSV2BGR);
  return bgr.at<cv::Vec3b>(0, 0);
}

bool keeps(const ColourKey& key, cv::Vec3b pixel) {
  const cv::Mat frame(1, 1, CV_8UC3, cv::Scalar(pixel[0], pixel[1], pixel[2]));
  return colour_mask(frame, key).at<unsigned char>(0, 0) == 255;
}

ColourKey key_of_hue(double degrees, double tolerance) {
  ColourKey key;
  const cv::Vec3b bgr = of_hue(degrees);
  key.bgr = {bgr[0], bgr[1], bgr[2]};
  key.hue_tolerance_deg = tolerance;
  return key;
}

TEST(ColourMask, AWindowAcrossRedWrapsRoundTheHueCircle) {
  const ColourKey red = key_of_hue(4.0, 20.0);  // the window is 344° … 24°
  EXPECT_TRUE(keeps(red, of_hue(4.0)));
  EXPECT_TRUE(keeps(red, of_hue(350.0)));  // across the wrap
  EXPECT_TRUE(keeps(red, of_hue(20.0)));
  EXPECT_FALSE(keeps(red, of_hue(40.0)));
  EXPECT_FALSE(keeps(red, of_hue(320.0)));
  EXPECT_FALSE(keeps(red, of_hue(180.0)));
}

TEST(ColourMask, GreyDarkAndUnsaturatedPixelsHaveNoHueToKeep) {
  const ColourKey green = key_of_hue(120.0, 20.0);
  EXPECT_TRUE(keeps(green, of_hue(120.0)));
  EXPECT_FALSE(keeps(green, {128, 128, 128}));  // grey: hue 0 by convention, no saturation
  EXPECT_FALSE(keeps(green, {0, 12, 0}));       // too dark to have a hue
  EXPECT_FALSE(keeps(green, {200, 215, 200}));  // a pale green: hardly saturated
  // Without a key every pixel passes.
  const cv::Mat frame(2, 2, CV_8UC3, cv::Scalar(10, 200, 30));
  EXPECT_EQ(cv::countNonZero(colour_mask(frame, std::nullopt)), 4);
}

TEST(ColourKey, AKeyWithoutAHueIsRefused) {
  ColourKey grey;
  grey.bgr = {128, 128, 128};
  EXPECT_THAT([&] { check_colour_key(grey); }, ThrowsMessage<retarget::InputError>(HasSubstr("the marker's colour, sRGB 128,128,128")));
  ColourKey dark;
  dark.bgr = {5, 10, 5};
  EXPECT_THROW(check_colour_key(dark), retarget::InputError);
  EXPECT_NO_THROW(check_colour_key(key_of_hue(120.0, 20.0)));
}

}  // namespace
}  // namespace crowd::acquire
