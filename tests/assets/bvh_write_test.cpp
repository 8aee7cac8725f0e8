// write_bvh: what it writes reads back to the same motion, bit for bit, for the shared CMU clips
// and the MotionBuilder-style file; motions parse_bvh could not have returned are refused.
#include <bit>
#include <cstdint>
#include <limits>
#include <filesystem>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "assets/bvh.h"
#include "tests/assets/bvh_test_files.h"

namespace crowd::assets {
namespace {

using ::testing::StartsWith;
using testing::input_error;

std::vector<std::uint32_t> bits(const std::vector<float>& values) {
  std::vector<std::uint32_t> out;
  for (const float v : values) out.push_back(std::bit_cast<std::uint32_t>(v));
  return out;
}

std::vector<std::uint32_t> bits(const glm::vec3& v) { return bits(std::vector<float>{v.x, v.y, v.z}); }

void expect_same_motion(const BvhMotion& a, const BvhMotion& b) {
  ASSERT_EQ(a.joints.size(), b.joints.size());
  for (std::size_t j = 0; j < a.joints.size(); ++j) {
    SCOPED_TRACE(a.joints[j].name);
    EXPECT_EQ(a.joints[j].name, b.joints[j].name);
    EXPECT_EQ(a.joints[j].parent, b.joints[j].parent);
    EXPECT_EQ(a.joints[j].end_site, b.joints[j].end_site);
    EXPECT_EQ(a.joints[j].channels, b.joints[j].channels);
    EXPECT_EQ(bits(a.joints[j].offset), bits(b.joints[j].offset));
  }
  EXPECT_EQ(a.frame_count, b.frame_count);
  EXPECT_EQ(std::bit_cast<std::uint32_t>(a.frame_time), std::bit_cast<std::uint32_t>(b.frame_time));
  EXPECT_TRUE(bits(a.values) == bits(b.values)) << "the values differ";
}

void expect_round_trip(const BvhMotion& motion) {
  const std::string text = write_bvh(motion);
  const BvhMotion again = parse_bvh(text, "written.bvh");
  expect_same_motion(motion, again);
  EXPECT_EQ(write_bvh(again), text);
}

TEST(BvhWrite, TheSharedCmuClipsReadBackExactly) {
  for (const auto& path : testing::kCmuClips) {
    if (!std::filesystem::exists(path)) GTEST_SKIP() << "shared data absent: " << path;
    SCOPED_TRACE(path.string());
    expect_round_trip(load_bvh(path));
  }
}

TEST(BvhWrite, TheMotionBuilderStyleFileReadsBackExactly) {
  const BvhMotion motion = parse_bvh(testing::motionbuilder_bvh(), "mb.bvh");
  expect_round_trip(motion);
  // Written in the reader's plainest dialect: LF only, tabs, one row per frame.
  const std::string text = write_bvh(motion);
  EXPECT_EQ(text.find('\r'), std::string::npos);
  EXPECT_THAT(text, StartsWith("HIERARCHY\nROOT mixamorig:Hips\n{\n\tOFFSET 1.5 -2 0.25\n"
                               "\tCHANNELS 6 Yposition Zrotation Xposition Xrotation Zposition Yrotation\n"));
  EXPECT_NE(text.find("\t\t\t\tEnd Site\n\t\t\t\t{\n\t\t\t\t\tOFFSET -20 0 0\n\t\t\t\t}\n"), std::string::npos);
  EXPECT_NE(text.find("MOTION\nFrames: 3\nFrame Time: 0.0333333\n90 0 0"), std::string::npos);
}

TEST(BvhWrite, AMotionTheReaderCouldNotHaveReturnedIsRefused) {
  const BvhMotion good = parse_bvh(testing::motionbuilder_bvh(), "mb.bvh");
  const auto refused = [&](auto&& change) {
    BvhMotion motion = good;
    change(motion);
    return input_error([&] { (void)write_bvh(motion); });
  };
  EXPECT_THAT(refused([](BvhMotion& m) { m.joints[2].name = "mixamorig:Spine"; }),
              StartsWith("BVH: joint 2 \"mixamorig:Spine\": the name is used twice"));
  EXPECT_THAT(refused([](BvhMotion& m) { m.joints[4].name = "tip"; }),
              StartsWith("BVH: joint 4 \"tip\": an End Site is named \"<parent name>_end\""));
  EXPECT_THAT(refused([](BvhMotion& m) { m.joints[6].parent = 3; }),
              StartsWith("BVH: joint 6 \"mixamorig:LeftUpLeg_end\": its parent is not the previous joint or one of its ancestors"));
  EXPECT_THAT(refused([](BvhMotion& m) { m.joints[5].parent = 4; }),
              StartsWith("BVH: joint 5 \"mixamorig:LeftUpLeg\": its parent is an End Site, which has no children"));
  EXPECT_THAT(refused([](BvhMotion& m) { m.joints[1].channels.pop_back(); }),
              StartsWith("BVH: joint 1 \"mixamorig:Spine\": expected 3 or 6 channels"));
  EXPECT_THAT(refused([](BvhMotion& m) { m.values[7] = std::numeric_limits<float>::quiet_NaN(); }),
              StartsWith("BVH: value 7 is not finite"));
  EXPECT_THAT(refused([](BvhMotion& m) { m.values.pop_back(); }),
              StartsWith("BVH: expected 63 values (frames x channels), got 62"));
  EXPECT_THAT(refused([](BvhMotion& m) { m.joints[0].name = "Hips {"; }),
              StartsWith("BVH: joint 0 \"Hips {\": expected a non-empty name on one line"));
}

}  // namespace
}  // namespace crowd::assets
