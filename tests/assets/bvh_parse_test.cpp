// parse_bvh: the hierarchy and motion of CMU's and MotionBuilder's dialects, and a message naming
// the file and line for each way a file can be malformed.
#include <filesystem>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "assets/bvh.h"
#include "retarget/scene/input_error.h"
#include "tests/assets/bvh_test_files.h"

namespace crowd::assets {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;
using ::testing::StartsWith;
using testing::input_error;
using testing::motionbuilder_bvh;
using C = BvhChannel;

std::string joint_names(const BvhMotion& motion) {
  std::string names;
  for (const BvhJoint& joint : motion.joints) names += (names.empty() ? "" : " ") + joint.name;
  return names;
}

TEST(BvhParse, ReadsTheCmuWaveWithItsMixedLineEnds) {
  if (!std::filesystem::exists(testing::kCmuWave)) GTEST_SKIP() << "shared data absent: " << testing::kCmuWave;
  const BvhMotion motion = load_bvh(testing::kCmuWave);
  ASSERT_EQ(motion.joints.size(), 38u);  // 31 joints and 7 End Sites
  EXPECT_EQ(motion.channel_count(), 96);
  EXPECT_EQ(motion.frame_count, 3029);
  EXPECT_FLOAT_EQ(motion.frame_time, 0.0083333f);  // written ".0083333"
  EXPECT_EQ(motion.values.size(), 3029u * 96u);
  const BvhJoint& hips = motion.joints[0];
  EXPECT_EQ(hips.name, "Hips");
  EXPECT_EQ(hips.parent, -1);
  EXPECT_THAT(hips.channels, ElementsAre(C::Xposition, C::Yposition, C::Zposition, C::Zrotation, C::Yrotation, C::Xrotation));
  const int hand = motion.find("RightHand");
  ASSERT_GE(hand, 0);
  EXPECT_EQ(motion.joints[static_cast<std::size_t>(motion.joints[static_cast<std::size_t>(hand)].parent)].name,
            "RightForeArm");
  EXPECT_EQ(motion.joints[static_cast<std::size_t>(hand)].offset, glm::vec3(-3.63052f, 0.0f, 0.0f));  // line 152
  const int toe_end = motion.find("LeftToeBase_end");
  ASSERT_GE(toe_end, 0);
  EXPECT_TRUE(motion.joints[static_cast<std::size_t>(toe_end)].end_site);
  EXPECT_TRUE(motion.joints[static_cast<std::size_t>(toe_end)].channels.empty());
  EXPECT_EQ(motion.joints[static_cast<std::size_t>(toe_end)].offset, glm::vec3(0.0f, -0.0f, 1.17993f));
  // The first row, line 188, starts "-0.2009 18.6574 0.9823 0 0 0 0 0 0 -21".
  EXPECT_THAT(std::vector<float>(motion.frame(0).begin(), motion.frame(0).begin() + 10),
              ElementsAre(-0.2009f, 18.6574f, 0.9823f, 0, 0, 0, 0, 0, 0, -21));
  EXPECT_FLOAT_EQ(motion.frame(3028)[95], motion.values.back());
  EXPECT_THROW((void)motion.frame(3029), std::out_of_range);
}

TEST(BvhParse, ReadsMotionBuilderStyleTextWithCrlfTabsAndAnyChannelOrder) {
  const BvhMotion motion = parse_bvh(motionbuilder_bvh(), "mb.bvh");
  EXPECT_EQ(joint_names(motion),
            "mixamorig:Hips mixamorig:Spine mixamorig:RightArm mixamorig:RightForeArm mixamorig:RightForeArm_end "
            "mixamorig:LeftUpLeg mixamorig:LeftUpLeg_end");
  std::vector<int> parents;
  for (const BvhJoint& joint : motion.joints) parents.push_back(joint.parent);
  EXPECT_THAT(parents, ElementsAre(-1, 0, 1, 2, 3, 0, 5));
  EXPECT_THAT(motion.joints[0].channels,
              ElementsAre(C::Yposition, C::Zrotation, C::Xposition, C::Xrotation, C::Zposition, C::Yrotation));
  EXPECT_THAT(motion.joints[1].channels, ElementsAre(C::Xrotation, C::Yrotation, C::Zrotation));
  EXPECT_THAT(motion.joints[2].channels,
              ElementsAre(C::Xposition, C::Yposition, C::Zposition, C::Zrotation, C::Xrotation, C::Yrotation));
  EXPECT_THAT(motion.joints[3].channels, ElementsAre(C::Zrotation, C::Xrotation, C::Yrotation));
  EXPECT_EQ(motion.joints[0].offset, glm::vec3(1.5f, -2.0f, 0.25f));
  EXPECT_EQ(motion.joints[4].offset, glm::vec3(-20.0f, 0.0f, 0.0f));
  EXPECT_TRUE(motion.joints[4].end_site);
  EXPECT_EQ(motion.frame_count, 3);
  EXPECT_FLOAT_EQ(motion.frame_time, 0.0333333f);
  EXPECT_EQ(motion.channel_count(), 21);
  EXPECT_FLOAT_EQ(motion.frame(1)[0], 91.5f);
  EXPECT_FLOAT_EQ(motion.frame(2)[3], -20.0f);
  EXPECT_FLOAT_EQ(motion.frame(2)[20], 35.0f);
}

TEST(BvhParse, LineEndsAndAByteOrderMarkDoNotChangeWhatIsRead) {
  std::string lf = motionbuilder_bvh();
  for (std::size_t at = lf.find("\r\n"); at != std::string::npos; at = lf.find("\r\n", at)) lf.erase(at, 1);
  const BvhMotion crlf = parse_bvh(motionbuilder_bvh(), "crlf.bvh");
  for (const std::string& text : {lf, "\xEF\xBB\xBF" + lf}) {
    const BvhMotion other = parse_bvh(text, "lf.bvh");
    EXPECT_EQ(joint_names(other), joint_names(crlf));
    EXPECT_EQ(other.values, crlf.values);
  }
}

// A malformed copy of the MotionBuilder-style file: `from` replaced by `to` (once).
std::string edited(const std::string& from, const std::string& to) {
  std::string text = motionbuilder_bvh();
  const std::size_t at = text.find(from);
  if (at == std::string::npos) throw std::logic_error("no \"" + from + "\" in the test file");
  return text.replace(at, from.size(), to);
}

std::string parse_error(const std::string& text) {
  return input_error([&] { (void)parse_bvh(text, "bad.bvh"); });
}

TEST(BvhParse, MalformedFilesAreRejectedNamingFileAndLine) {
  const std::string text = motionbuilder_bvh();
  // Truncated inside the hierarchy, and inside the motion.
  EXPECT_THAT(parse_error(text.substr(0, text.find("\tJOINT mixamorig:LeftUpLeg"))),
              StartsWith("bad.bvh:23: expected JOINT, End Site or '}' closing ROOT \"mixamorig:Hips\" (line 2), got the end of the file"));
  EXPECT_THAT(parse_error(text.substr(0, text.rfind("89\t12.5"))),
              StartsWith("bad.bvh:38: expected 3 rows of motion (Frames on line 35), got 2"));
  // A channel count that is not what the line lists, or not 3 or 6; an unknown or repeated channel.
  EXPECT_THAT(parse_error(edited("CHANNELS 3 Xrotation Yrotation Zrotation", "CHANNELS 3 Xrotation Yrotation")),
              StartsWith("bad.bvh:9: CHANNELS 3 of \"mixamorig:Spine\": expected 3 channel names on the line, got 2"));
  EXPECT_THAT(parse_error(edited("CHANNELS 3 Yrotation Xrotation Zrotation", "CHANNELS 2 Yrotation Xrotation")),
              StartsWith("bad.bvh:27: CHANNELS of \"mixamorig:LeftUpLeg\": expected 3 or 6 channels, got 2"));
  EXPECT_THAT(parse_error(edited("CHANNELS 3 Xrotation Yrotation Zrotation", "CHANNELS 3 Xrotation Yrotation Wrotation")),
              StartsWith("bad.bvh:9: CHANNELS of \"mixamorig:Spine\": unknown channel \"Wrotation\""));
  EXPECT_THAT(parse_error(edited("CHANNELS 3 Xrotation Yrotation Zrotation", "CHANNELS 3 Xrotation Yrotation Xrotation")),
              StartsWith("bad.bvh:9: CHANNELS of \"mixamorig:Spine\": channel \"Xrotation\" given twice"));
  // Values: NaN, too few, too many, and a Frames count that the rows do not match.
  EXPECT_THAT(parse_error(edited("91.5\t90", "91.5\tnan")),
              StartsWith("bad.bvh:38: frame 1, value 2: expected a finite number of magnitude at most 1e6, got \"nan\""));
  EXPECT_THAT(parse_error(edited("91.5\t90\t", "91.5\t")),
              StartsWith("bad.bvh:38: frame 1: expected 21 values (one per channel), got 20"));
  EXPECT_THAT(parse_error(edited("91.5\t90", "91.5\t1\t90")),
              StartsWith("bad.bvh:38: frame 1: expected 21 values (one per channel), got 22"));
  EXPECT_THAT(parse_error(edited("Frames:\t3", "Frames:\t2")),
              StartsWith("bad.bvh:39: expected the end of the file after 2 rows of motion (Frames on line 35), got another row"));
  EXPECT_THAT(parse_error(edited("Frames:\t3", "Frames:\t4")),
              StartsWith("bad.bvh:39: expected 4 rows of motion (Frames on line 35), got 3"));
  EXPECT_THAT(parse_error(edited("Frames:\t3", "Frames:\t0")),
              StartsWith("bad.bvh:35: Frames: expected a whole number of frames >= 1, got \"0\""));
  EXPECT_THAT(parse_error(edited("Frame time: 0.0333333", "Frame time: -1")),
              StartsWith("bad.bvh:36: Frame Time: expected a finite number of seconds > 0, got \"-1\""));
  // Hierarchy: an OFFSET that is not a number, a keyword out of place, a name used twice, two roots.
  EXPECT_THAT(parse_error(edited("OFFSET 0 10.5 -1.25", "OFFSET 0 inf -1.25")),
              StartsWith("bad.bvh:8: OFFSET of \"mixamorig:Spine\": expected a finite number of magnitude at most 1e6, got \"inf\""));
  EXPECT_THAT(parse_error(edited("\t\tOFFSET 8 -5 0", "\t\tOFSET 8 -5 0")),
              StartsWith("bad.bvh:26: expected OFFSET in JOINT \"mixamorig:LeftUpLeg\", got \"OFSET\""));
  EXPECT_THAT(parse_error(edited("JOINT mixamorig:LeftUpLeg", "JOINT mixamorig:Spine")),
              StartsWith("bad.bvh:24: the joint \"mixamorig:Spine\", repeats a name first given on line 6"));
  EXPECT_THAT(parse_error(edited("MOTION", "ROOT Other\r\n{\r\n}\r\nMOTION")),
              StartsWith("bad.bvh:34: expected MOTION, got a second ROOT"));
  EXPECT_THAT(parse_error("HIERARCHY\nMOTION\nFrames: 1\nFrame Time: 1\n1\n"),
              StartsWith("bad.bvh:2: expected ROOT, got MOTION (an empty hierarchy)"));
  EXPECT_THAT(parse_error(""), StartsWith("bad.bvh:1: expected HIERARCHY at the start of the file, got the end of the file"));
}

TEST(BvhParse, AHierarchyDeeperThanAnySkeletonIsRefusedNotOverflowingTheStack) {
  // 100 000 nested joints would take the recursive reader far past its stack.
  std::string text = "HIERARCHY\nROOT r\n{\nOFFSET 0 0 0\nCHANNELS 3 Xrotation Yrotation Zrotation\n";
  for (int i = 0; i < 100000; ++i) text += "JOINT j" + std::to_string(i) + "\n{\nOFFSET 0 1 0\nCHANNELS 3 Xrotation Yrotation Zrotation\n";
  EXPECT_THAT(parse_error(text), StartsWith("bad.bvh:4098: expected at most 1024 joints in the hierarchy, got more"));
  // 1024 joints are read.
  std::string deep = "HIERARCHY\nROOT r\n{\nOFFSET 0 0 0\nCHANNELS 3 Xrotation Yrotation Zrotation\n";
  for (int i = 1; i < 1024; ++i) deep += "JOINT j" + std::to_string(i) + "\n{\nOFFSET 0 1 0\nCHANNELS 3 Xrotation Yrotation Zrotation\n";
  for (int i = 0; i < 1024; ++i) deep += "}\n";
  deep += "MOTION\nFrames: 1\nFrame Time: 0.1\n";
  for (int i = 0; i < 3 * 1024; ++i) deep += "0 ";
  deep += "\n";
  EXPECT_EQ(parse_bvh(deep, "deep.bvh").joints.size(), 1024u);
}

TEST(BvhParse, AMissingFileIsNamed) {
  EXPECT_THAT(input_error([] { (void)load_bvh("/nonexistent/clip.bvh"); }), HasSubstr("/nonexistent/clip.bvh"));
}

}  // namespace
}  // namespace crowd::assets
