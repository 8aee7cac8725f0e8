// bvh_joint_curve: a joint's track relative to a chain root as a RawCurve with its standard model.
#include <cmath>
#include <filesystem>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "assets/bvh.h"
#include "assets/bvh_curve.h"
#include "tests/assets/bvh_test_files.h"

namespace crowd::assets {
namespace {

using ::testing::ElementsAre;
using ::testing::FloatNear;
using ::testing::HasSubstr;
using ::testing::StartsWith;
using testing::input_error;

constexpr float kCmuUnit = 0.0254f / 0.45f;

BvhCurveOptions wave_options() {
  BvhCurveOptions options;
  options.source = testing::kCmuWave.string();
  options.joint = "RightHand";
  options.relative_to = "RightArm";
  options.first_frame = 184;
  options.last_frame = 255;
  options.metres_per_unit = kCmuUnit;
  return options;
}

TEST(BvhCurve, WorldAxesGiveTheJointMinusTheChainRootInMetres) {
  if (!std::filesystem::exists(testing::kCmuWave)) GTEST_SKIP() << "shared data absent: " << testing::kCmuWave;
  const BvhMotion motion = load_bvh(testing::kCmuWave);
  BvhCurveOptions options = wave_options();
  options.axes = BvhCurveAxes::World;
  const retarget::RawCurve curve = bvh_joint_curve(motion, options);
  EXPECT_EQ(curve.dimension, 3);
  EXPECT_FALSE(curve.closed);
  ASSERT_EQ(curve.points.size(), 72u);
  const auto hand = static_cast<std::size_t>(motion.find("RightHand"));
  const auto arm = static_cast<std::size_t>(motion.find("RightArm"));
  for (const int frame : {184, 200, 255}) {
    const BvhPose pose = bvh_pose(motion, frame);
    const glm::vec3 expected = (pose.positions[hand] - pose.positions[arm]) * kCmuUnit;
    const glm::vec3 got = curve.points[static_cast<std::size_t>(frame - 184)];
    EXPECT_NEAR(glm::distance(got, expected), 0.0f, 1e-6f) << frame;
  }
  // Frame 200 worked out by the independent script (bvh_pose_test): hand minus arm, in units.
  EXPECT_NEAR(curve.points[16].x, (-2.04068f + 5.49578f) * kCmuUnit, 1e-5f);
  EXPECT_NEAR(curve.points[16].y, (28.11544f - 23.84726f) * kCmuUnit, 1e-5f);
  EXPECT_NEAR(curve.points[16].z, (10.96007f - 6.33321f) * kCmuUnit, 1e-5f);
  EXPECT_FLOAT_EQ(curve.times.front(), 0.0f);
  EXPECT_NEAR(curve.times.back(), 71 * 0.0083333f, 1e-6f);
  // The chain's bones: RightForeArm's and RightHand's OFFSETs, (-6.1067, 0, 0) and (-3.63052, 0, 0).
  EXPECT_EQ(curve.model.skeleton, "cmu_13_26_direct_traffic_wave");
  EXPECT_EQ(curve.model.chain, "RightArm-RightHand");
  EXPECT_THAT(curve.model.bone_lengths, ElementsAre(FloatNear(6.1067f * kCmuUnit, 1e-6f), FloatNear(3.63052f * kCmuUnit, 1e-6f)));
}

TEST(BvhCurve, RootHeadingTakesOutOnlyTheTurnAboutUp) {
  if (!std::filesystem::exists(testing::kCmuWave)) GTEST_SKIP() << "shared data absent: " << testing::kCmuWave;
  const BvhMotion motion = load_bvh(testing::kCmuWave);
  BvhCurveOptions options = wave_options();
  const retarget::RawCurve heading = bvh_joint_curve(motion, options);
  options.axes = BvhCurveAxes::World;
  const retarget::RawCurve world = bvh_joint_curve(motion, options);
  ASSERT_EQ(heading.points.size(), world.points.size());
  for (std::size_t i = 0; i < world.points.size(); ++i) {
    const BvhPose pose = bvh_pose(motion, static_cast<int>(i) + 184);
    const glm::vec3 forward = pose.rotations.front() * glm::vec3(0.0f, 0.0f, 1.0f);
    const float yaw = std::atan2(forward.x, forward.z);
    const glm::vec3 w = world.points[i];
    const glm::vec3 expected(std::cos(yaw) * w.x - std::sin(yaw) * w.z, w.y, std::sin(yaw) * w.x + std::cos(yaw) * w.z);
    EXPECT_NEAR(glm::distance(heading.points[i], expected), 0.0f, 1e-5f) << i;
  }
}

// The hierarchy of the MotionBuilder-style file, one frame per root heading in `yaw_deg`, the
// arm bent the same way on each.
BvhMotion turning(std::initializer_list<float> yaw_deg) {
  BvhMotion motion = parse_bvh(testing::motionbuilder_bvh(), "mb.bvh");
  const std::vector<float> bent(motion.frame(2).begin(), motion.frame(2).end());
  motion.values.clear();
  for (const float yaw : yaw_deg) {
    std::vector<float> row = bent;
    row[1] = row[3] = 0.0f;  // root Zrotation and Xrotation: upright
    row[5] = yaw;            // root Yrotation
    motion.values.insert(motion.values.end(), row.begin(), row.end());
  }
  motion.frame_count = static_cast<int>(yaw_deg.size());
  return motion;
}

TEST(BvhCurve, ATurningBodyGivesTheSameCurveInTheRootHeadingFrame) {
  const BvhMotion motion = turning({0.0f, 90.0f, -135.0f, 180.0f});
  BvhCurveOptions options;
  options.source = "clips/mb_take.bvh";
  options.joint = "mixamorig:RightForeArm_end";
  options.relative_to = "mixamorig:Spine";
  options.metres_per_unit = 0.01f;
  const retarget::RawCurve curve = bvh_joint_curve(motion, options);
  ASSERT_EQ(curve.points.size(), 4u);
  for (std::size_t i = 1; i < 4; ++i) EXPECT_NEAR(glm::distance(curve.points[i], curve.points[0]), 0.0f, 1e-6f) << i;
  options.axes = BvhCurveAxes::World;
  const retarget::RawCurve world = bvh_joint_curve(motion, options);
  EXPECT_GT(glm::distance(world.points[1], world.points[0]), 0.1f);  // the turn is there in the world
  EXPECT_EQ(curve.model.skeleton, "mb_take");
  EXPECT_EQ(curve.model.chain, "mixamorig:Spine-mixamorig:RightForeArm_end");
  // RightArm (its OFFSET (-15, 5, 0)), RightForeArm (-25, 0, 0), the End Site (-20, 0, 0), in metres.
  EXPECT_THAT(curve.model.bone_lengths,
              ElementsAre(FloatNear(std::sqrt(250.0f) * 0.01f, 1e-6f), FloatNear(0.25f, 1e-6f), FloatNear(0.2f, 1e-6f)));
  EXPECT_THAT(curve.times, ElementsAre(0.0f, FloatNear(0.0333333f, 1e-7f), FloatNear(0.0666666f, 1e-6f), FloatNear(0.1f, 1e-6f)));
}

TEST(BvhCurve, BonesOfLengthZeroAddNoReachAndAreLeftOut) {
  if (!std::filesystem::exists(testing::kCmuWave)) GTEST_SKIP() << "shared data absent: " << testing::kCmuWave;
  const BvhMotion motion = load_bvh(testing::kCmuWave);
  BvhCurveOptions options = wave_options();
  options.relative_to = "Spine1";  // Spine1 -> RightShoulder (length 0) -> RightArm -> ...
  const retarget::RawCurve curve = bvh_joint_curve(motion, options);
  EXPECT_EQ(curve.model.bone_lengths.size(), 3u);
  EXPECT_NEAR(curve.model.bone_lengths.front(), std::sqrt(2.95373f * 2.95373f + 1.39649f * 1.39649f + 0.27346f * 0.27346f) * kCmuUnit, 1e-6f);
}

TEST(BvhCurve, BadRequestsNameTheOptionAndTheJoint) {
  const BvhMotion motion = parse_bvh(testing::motionbuilder_bvh(), "mb.bvh");
  BvhCurveOptions good;
  good.source = "mb.bvh";
  good.joint = "mixamorig:RightForeArm";
  good.relative_to = "mixamorig:Spine";
  const auto error = [&](auto&& change) {
    BvhCurveOptions options = good;
    change(options);
    return input_error([&] { (void)bvh_joint_curve(motion, options); });
  };
  EXPECT_EQ(error([](BvhCurveOptions&) {}), "no error");
  EXPECT_THAT(error([](BvhCurveOptions& o) { o.joint = "RightHand"; }),
              StartsWith("mb.bvh: joint \"RightHand\": no such joint; the file has 7 (mixamorig:Hips, mixamorig:Spine, "));
  EXPECT_THAT(error([](BvhCurveOptions& o) { o.joint = "MIXAMORIG:RIGHTFOREARM"; }),
              StartsWith("mb.bvh: joint \"MIXAMORIG:RIGHTFOREARM\": no such joint; did you mean \"mixamorig:RightForeArm\"?"));
  EXPECT_THAT(error([](BvhCurveOptions& o) { o.relative_to = "mixamorig:LeftUpLeg"; }),
              StartsWith("mb.bvh: relative-to \"mixamorig:LeftUpLeg\": not an ancestor of joint \"mixamorig:RightForeArm\" "
                         "(its ancestors: mixamorig:RightArm, mixamorig:Spine, mixamorig:Hips)"));
  EXPECT_THAT(error([](BvhCurveOptions& o) { o.relative_to = o.joint; }), HasSubstr("is the joint itself"));
  EXPECT_THAT(error([](BvhCurveOptions& o) { o.last_frame = 3; }),
              StartsWith("mb.bvh: frames 0-3: expected frames in 0-2 (the file has 3)"));
  EXPECT_THAT(error([](BvhCurveOptions& o) { o.first_frame = 1; }),
              StartsWith("mb.bvh: frames 1-2: expected at least 3 frames, got 2"));
  EXPECT_THAT(error([](BvhCurveOptions& o) { o.metres_per_unit = 0.0f; }), StartsWith("mb.bvh: units: expected"));
}

TEST(BvhCurve, AChainOfZeroLengthBonesIsRefused) {
  if (!std::filesystem::exists(testing::kCmuWave)) GTEST_SKIP() << "shared data absent: " << testing::kCmuWave;
  BvhCurveOptions options = wave_options();
  options.relative_to = "RightHand";
  options.joint = "RightFingerBase";
  EXPECT_THAT(input_error([&] { (void)bvh_joint_curve(load_bvh(testing::kCmuWave), options); }),
              HasSubstr("every bone between them has length 0"));
}

}  // namespace
}  // namespace crowd::assets
