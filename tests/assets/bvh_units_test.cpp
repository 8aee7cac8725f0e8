// default_bvh_units and parse_bvh_units: the size of a file's unit, guessed or given.
#include <filesystem>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "assets/bvh.h"
#include "tests/assets/bvh_test_files.h"

namespace crowd::assets {
namespace {

using ::testing::StartsWith;
using testing::input_error;

TEST(BvhUnits, CmuClipsAreInCmuUnits) {
  for (const auto& path : testing::kCmuClips) {
    if (!std::filesystem::exists(path)) GTEST_SKIP() << "shared data absent: " << path;
    EXPECT_FLOAT_EQ(default_bvh_units(load_bvh(path)), 0.0254f / 0.45f) << path;
  }
}

// A hierarchy with the root `hip_height` units above its only End Site, and CMU's names or not.
BvhMotion standing(float hip_height, bool cmu_names) {
  BvhMotion motion;
  motion.joints.push_back({"Hips", -1, glm::vec3(0.0f), {BvhChannel::Xposition, BvhChannel::Yposition,
                                                         BvhChannel::Zposition, BvhChannel::Zrotation,
                                                         BvhChannel::Yrotation, BvhChannel::Xrotation}, false});
  const char* names[] = {cmu_names ? "LowerBack" : "Spine", cmu_names ? "LHipJoint" : "LeftUpLeg"};
  motion.joints.push_back({names[0], 0, glm::vec3(0.0f, 1.0f, 0.0f), {BvhChannel::Zrotation, BvhChannel::Yrotation, BvhChannel::Xrotation}, false});
  motion.joints.push_back({names[1], 0, glm::vec3(0.0f, -hip_height, 0.0f), {BvhChannel::Zrotation, BvhChannel::Yrotation, BvhChannel::Xrotation}, false});
  motion.joints.push_back({std::string(names[1]) + "_end", 2, glm::vec3(0.0f), {}, true});
  motion.frame_count = 1;
  motion.frame_time = 0.01f;
  motion.values.assign(12, 0.0f);
  return motion;
}

TEST(BvhUnits, OtherFilesAreCentimetresOrMetresByTheirHipHeight) {
  EXPECT_FLOAT_EQ(default_bvh_units(standing(17.0f, true)), 0.0254f / 0.45f);
  EXPECT_FLOAT_EQ(default_bvh_units(standing(17.0f, false)), 0.01f);  // CMU's height, not its names
  EXPECT_FLOAT_EQ(default_bvh_units(standing(95.0f, true)), 0.01f);   // CMU's names, a centimetre height
  EXPECT_FLOAT_EQ(default_bvh_units(standing(0.95f, false)), 1.0f);
  EXPECT_FLOAT_EQ(default_bvh_units(parse_bvh(testing::motionbuilder_bvh(), "mb.bvh")), 0.01f);  // hips 50 up
}

TEST(BvhUnits, UnitsAreNamedOrANumberOfMetres) {
  EXPECT_FLOAT_EQ(parse_bvh_units("cm", "--units"), 0.01f);
  EXPECT_FLOAT_EQ(parse_bvh_units("m", "--units"), 1.0f);
  EXPECT_FLOAT_EQ(parse_bvh_units("in", "--units"), 0.0254f);
  EXPECT_FLOAT_EQ(parse_bvh_units("0.056444", "--units"), 0.056444f);
  for (const char* bad : {"yd", "0", "-1", "nan", "inf", "", "1cm"})
    EXPECT_THAT(input_error([&] { (void)parse_bvh_units(bad, "--units"); }),
                StartsWith(std::string("--units ") + bad + ": expected cm, m, in or metres per unit (a number > 0)"));
}

}  // namespace
}  // namespace crowd::assets
