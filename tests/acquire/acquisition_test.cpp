#include "acquire/acquisition.h"

#include <cmath>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <glm/glm.hpp>
#include <opencv2/imgproc.hpp>

#include "acquire/frame_sequence.h"
#include "retarget/scene/input_error.h"
#include "tests/acquire/synthetic_frames.h"

namespace crowd::acquire {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

const cv::Scalar kMarkerBgr(60, 210, 40);

// arm2 standing at the origin facing +Z, filmed head-on from 1.2 m.
CaptureRig head_on(int width, int height) {
  retarget::CameraSpec camera;
  camera.position = {0.25f, 1.4f, 1.2f};
  camera.target = {0.25f, 1.4f, 0.0f};
  camera.fov_y = 0.9f;
  const auto skeleton = *retarget::builtin_skeleton("arm2");
  return rig_from_model({"arm2", "arm", {0.3f, 0.25f}}, skeleton, glm::dvec3(0.0), 0.0, from_scene_camera(camera, width, height), 30.0);
}

// Chain-root points of a circle of 0.12 m about (0.25, 0), and where the camera sees them.
struct Truth {
  std::vector<glm::dvec3> points;
  std::vector<cv::Point2d> pixels;
};
Truth circle_truth(const CaptureRig& rig, int count) {
  Truth truth;
  for (int i = 0; i < count; ++i) {
    const double a = 2.0 * CV_PI * i / count;
    const glm::dvec3 p(0.25 + 0.12 * std::cos(a), 0.12 * std::sin(a), 0.0);
    truth.points.push_back(p);
    const auto pixel = rig.camera.project(rig.chain_root + p);
    truth.pixels.push_back({pixel->x, pixel->y});
  }
  return truth;
}

AcquireOptions keyed() {
  AcquireOptions options;
  options.candidates.key = ColourKey{};
  options.candidates.key->bgr = {60, 210, 40};
  return options;
}

TEST(Acquisition, PixelsBecomeTheCurveOnTheMotionPlaneInTheChainRootFrame) {
  const CaptureRig rig = head_on(480, 360);
  const Truth truth = circle_truth(rig, 36);
  const FrameSequence sequence = test::moving_marker(truth.pixels, {480, 360}, 9.0, kMarkerBgr);
  const Acquisition got = acquire_from_sequence(sequence, nullptr, rig, keyed());
  EXPECT_EQ(got.matched, 36);
  ASSERT_EQ(got.curve.points.size(), 36u);
  EXPECT_EQ(got.curve.dimension, 2);
  EXPECT_EQ(got.curve.model.skeleton, "arm2");
  EXPECT_EQ(got.curve.model.bone_lengths, (std::vector<float>{0.3f, 0.25f}));
  // One pixel is about 3.7 mm at this distance; the centres come out well under a pixel off.
  for (std::size_t i = 0; i < truth.points.size(); ++i) {
    EXPECT_NEAR(glm::distance(glm::dvec3(got.curve.points[i]), truth.points[i]), 0.0, 1.5e-3) << "frame " << i;
    EXPECT_EQ(got.curve.points[i].z, 0.0f);
    EXPECT_FLOAT_EQ(got.curve.times[i], static_cast<float>(static_cast<double>(i) / 30.0));
  }
  EXPECT_THAT(got.comments.front(), HasSubstr("frames 0-35 at 30 fps, 36 matched, 0 bridged"));
}

TEST(Acquisition, FramesOfAnotherSizeButTheSameAspectScaleTheCamera) {
  const CaptureRig rig = head_on(960, 720);
  const CaptureRig small = head_on(480, 360);
  const Truth truth = circle_truth(small, 24);
  const FrameSequence sequence = test::moving_marker(truth.pixels, {480, 360}, 9.0, kMarkerBgr);
  const Acquisition got = acquire_from_sequence(sequence, nullptr, rig, keyed());
  for (std::size_t i = 0; i < truth.points.size(); ++i)
    EXPECT_NEAR(glm::distance(glm::dvec3(got.curve.points[i]), truth.points[i]), 0.0, 1.5e-3) << "frame " << i;
  EXPECT_THAT([&] { (void)acquire_from_sequence(sequence, nullptr, head_on(640, 360), keyed()); },
              ThrowsMessage<retarget::InputError>(HasSubstr("the frames are 480x360, but the camera (model arm2:arm) films 640x360")));
}

TEST(Acquisition, RefusesAStillSequence) {
  const FrameSequence still = test::moving_marker(std::vector<cv::Point2d>(10, {200.0, 150.0}), {480, 360}, 9.0, kMarkerBgr);
  EXPECT_THAT([&] { (void)acquire_from_sequence(still, nullptr, head_on(480, 360), keyed()); },
              ThrowsMessage<retarget::InputError>(HasSubstr("synthetic: nothing moves in its 10 frames")));
}

TEST(Acquisition, RefusesWhenNothingMovingHasTheMarkersColour) {
  const CaptureRig rig = head_on(480, 360);
  const FrameSequence sequence = test::moving_marker(circle_truth(rig, 12).pixels, {480, 360}, 9.0, cv::Scalar(200, 60, 40));
  EXPECT_THAT([&] { (void)acquire_from_sequence(sequence, nullptr, rig, keyed()); },
              ThrowsMessage<retarget::InputError>(HasSubstr("but none has the marker's colour (sRGB 40, 210, 60")));
}

TEST(Acquisition, ALostTrackIsReportedNotInvented) {
  const CaptureRig rig = head_on(480, 360);
  FrameSequence sequence = test::moving_marker(circle_truth(rig, 30).pixels, {480, 360}, 9.0, kMarkerBgr);
  const cv::Mat background = test::textured_background({480, 360});
  for (int i = 10; i < 20; ++i) background.copyTo(sequence.frames[static_cast<std::size_t>(i)]);  // gone for 10 frames
  EXPECT_THAT([&] { (void)acquire_from_sequence(sequence, nullptr, rig, keyed()); },
              ThrowsMessage<retarget::InputError>(HasSubstr("synthetic frame 10: the track was lost: no candidate matched for more than 8 frames")));
}

TEST(Acquisition, RefusesTooFewFramesToLearnABackgroundFrom) {
  const CaptureRig rig = head_on(480, 360);
  auto arc = circle_truth(rig, 30).pixels;  // a sixth of the circle, in steps a track can follow
  arc.resize(5);
  const FrameSequence five = test::moving_marker(arc, {480, 360}, 9.0, kMarkerBgr);
  arc.resize(4);
  const FrameSequence four = test::moving_marker(arc, {480, 360}, 9.0, kMarkerBgr);
  EXPECT_THAT([&] { (void)acquire_from_sequence(four, nullptr, rig, keyed()); },
              ThrowsMessage<retarget::InputError>(HasSubstr("synthetic: 4 frames are too few to learn the background from (at least 5)")));
  // Five is enough.
  EXPECT_EQ(acquire_from_sequence(five, nullptr, rig, keyed()).matched, 5);
}

TEST(Acquisition, RefusesMoreUntrackedFramesBeforeTheTrackThanABridgeSpans) {
  const CaptureRig rig = head_on(480, 360);
  const cv::Mat background = test::textured_background({480, 360});
  for (const int absent : {8, 9}) {  // --max-missed 8: 8 frames are left out, 9 are refused
    FrameSequence sequence = test::moving_marker(circle_truth(rig, 30).pixels, {480, 360}, 9.0, kMarkerBgr);
    for (int i = 0; i < absent; ++i) background.copyTo(sequence.frames[static_cast<std::size_t>(i)]);
    if (absent == 8) {
      const Acquisition got = acquire_from_sequence(sequence, nullptr, rig, keyed());
      EXPECT_EQ(got.untracked, 8);
      EXPECT_EQ(got.curve.points.size(), 22u);
    } else {
      EXPECT_THAT([&] { (void)acquire_from_sequence(sequence, nullptr, rig, keyed()); },
                  ThrowsMessage<LostTrackError>(HasSubstr("synthetic frame 0: the effector was not tracked in frames 0-8, before the track")));
    }
  }
}

TEST(Acquisition, ThePreviewShowsEveryFrame) {
  const CaptureRig rig = head_on(480, 360);
  const FrameSequence sequence = test::moving_marker(circle_truth(rig, 16).pixels, {480, 360}, 9.0, kMarkerBgr);
  std::vector<int> numbers;
  (void)acquire_from_sequence(sequence, nullptr, rig, keyed(), [&](int number, std::span<const unsigned char> png) {
    numbers.push_back(number);
    EXPECT_GT(png.size(), 1000u);
  });
  EXPECT_EQ(numbers.size(), 16u);
  EXPECT_EQ(numbers.back(), 15);
}

TEST(Acquisition, SrgbOfALinearColour) {
  EXPECT_EQ(srgb_bgr({1.0f, 0.0f, 0.0f}), (std::array<unsigned char, 3>{0, 0, 255}));
  EXPECT_EQ(srgb_bgr({0.0f, 0.214f, 1.0f})[1], 127);  // linear 0.214 is sRGB mid-grey
}

}  // namespace
}  // namespace crowd::acquire
