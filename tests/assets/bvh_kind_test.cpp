// A scene kind whose skeleton is a BVH file ("skeleton": "bvh:PATH"): its joints, names and
// offsets in metres, the chains the scene names on it, and errors that name the field.
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "assets/bvh.h"
#include "assets/kind_assets.h"
#include "retarget/scene/scene.h"
#include "tests/assets/bvh_test_files.h"
#include "tests/support/scratch_folder.h"

namespace crowd::assets {
namespace {

using ::testing::HasSubstr;
using testing::input_error;
namespace fs = std::filesystem;

constexpr const char* kArm = R"("chains": [{"name": "right_arm", "joints": ["RightArm", "RightForeArm", "RightHand"]}])";

class BvhKind : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!fs::exists(testing::kCmuWave)) GTEST_SKIP() << "shared data absent: " << testing::kCmuWave;
    register_kind_assets();
  }
  // A scene beside the shared data, so "mocap/..." resolves against its folder.
  static retarget::Scene scene(const std::string& kind) {
    return retarget::parse_scene(R"({"characters": {"count": 3, "kinds": [)" + kind + "]}}",
                                 testing::kSharedData / "scene.json");
  }
};

void expect_the_file_scaled(const retarget::Skeleton& skeleton, const BvhMotion& motion, float units) {
  ASSERT_EQ(skeleton.joints.size(), motion.joints.size());
  float lowest = 0.0f;
  std::vector<float> height(motion.joints.size(), 0.0f);
  for (std::size_t j = 0; j < motion.joints.size(); ++j) {
    EXPECT_EQ(skeleton.joints[j].name, motion.joints[j].name);
    EXPECT_EQ(skeleton.joints[j].parent, motion.joints[j].parent);
    if (j == 0) continue;
    const glm::vec3 expected = motion.joints[j].offset * units;
    EXPECT_NEAR(glm::distance(skeleton.joints[j].rest_offset, expected), 0.0f, 1e-6f) << motion.joints[j].name;
    height[j] = height[static_cast<std::size_t>(motion.joints[j].parent)] + expected.y;
    lowest = std::min(lowest, height[j]);
  }
  // The root stands its rest pose on the ground: its height is its lowest joint's depth.
  EXPECT_FLOAT_EQ(skeleton.joints[0].rest_offset.x, motion.joints[0].offset.x * units);
  EXPECT_FLOAT_EQ(skeleton.joints[0].rest_offset.y, -lowest);
  EXPECT_FLOAT_EQ(skeleton.joints[0].rest_offset.z, motion.joints[0].offset.z * units);
}

TEST_F(BvhKind, TheCmuSkeletonStandsInCmuUnitsWithTheChainsTheSceneNames) {
  const auto s = scene(std::string(R"({"skeleton": "bvh:mocap/cmu_13_26_direct_traffic_wave.bvh", )") + kArm + "}");
  const retarget::KindSpec& kind = s.characters.kinds.at(0);
  ASSERT_TRUE(kind.asset);
  EXPECT_EQ(kind.asset->scheme, "bvh");
  EXPECT_EQ(kind.asset->path, testing::kCmuWave);
  EXPECT_FLOAT_EQ(kind.asset->units, 0.0254f / 0.45f);
  const auto* bvh = dynamic_cast<const BvhKindAsset*>(kind.asset.get());
  ASSERT_NE(bvh, nullptr);
  EXPECT_EQ(bvh->motion.frame_count, 3029);
  EXPECT_EQ(kind.name, "cmu_13_26_direct_traffic_wave");
  EXPECT_EQ(kind.skeleton.joints.size(), 38u);  // within the renderer's 64 joints a character
  EXPECT_EQ(kind.skeleton.joints[30].name, "RightArm");
  EXPECT_EQ(kind.skeleton.joints[35].name, "RightHandIndex1_end");
  expect_the_file_scaled(kind.skeleton, bvh->motion, 0.0254f / 0.45f);
  // CMU's toe End Site is 17.3 units below the hips at rest, and the head's top 9.3 above.
  EXPECT_NEAR(kind.skeleton.joints[0].rest_offset.y, 0.98f, 0.01f);
  float top = 0.0f;
  for (const glm::vec3& p : kind.skeleton.rest_positions()) top = std::max(top, p.y);
  EXPECT_NEAR(top, 1.50f, 0.02f);
  ASSERT_EQ(kind.skeleton.chains.size(), 1u);
  EXPECT_EQ(kind.chain, "right_arm");
  const retarget::Chain* arm = kind.skeleton.find_chain("right_arm");
  ASSERT_NE(arm, nullptr);
  EXPECT_THAT(kind.skeleton.chain_bone_lengths(*arm),
              ::testing::ElementsAre(::testing::FloatNear(6.1067f * 0.0254f / 0.45f, 1e-6f),
                                     ::testing::FloatNear(3.63052f * 0.0254f / 0.45f, 1e-6f)));
}

TEST_F(BvhKind, TheSceneMayGiveTheUnits) {
  const auto s = scene(std::string(R"({"skeleton": "bvh:mocap/cmu_13_26_direct_traffic_wave.bvh", "units": 0.01, )") +
                       kArm + "}");
  const retarget::KindSpec& kind = s.characters.kinds.at(0);
  EXPECT_FLOAT_EQ(kind.asset->units, 0.01f);
  expect_the_file_scaled(kind.skeleton, dynamic_cast<const BvhKindAsset&>(*kind.asset).motion, 0.01f);
}

TEST_F(BvhKind, ErrorsNameTheFieldAndTheFile) {
  const auto error = [&](const std::string& kind) { return input_error([&] { (void)scene(kind); }); };
  EXPECT_THAT(error(R"({"skeleton": "bvh:mocap/nobody.bvh"})"),
              HasSubstr("characters.kinds[0].skeleton: no such file: "));
  EXPECT_THAT(error(R"({"skeleton": "bvh:mocap/cmu_13_26_direct_traffic_wave.bvh",
                        "chains": [{"name": "arm", "joints": ["RightArm", "RightElbow"]}]})"),
              HasSubstr("RightElbow"));
  EXPECT_THAT(error(R"({"skeleton": "bvh:mocap/cmu_13_26_direct_traffic_wave.bvh", "units": -1})"),
              HasSubstr("characters.kinds[0].units"));
  // A malformed BVH: the scene's field, then the file's line.
  const fs::path bad = crowd::test::scratch_folder() / "bad.bvh";
  std::string text = testing::motionbuilder_bvh();
  text.resize(text.find("MOTION"));
  { std::ofstream(bad) << text << "MOTION\r\nFrames: 1\r\nFrame Time: 0.1\r\n1 2\r\n"; }
  const std::string message = error(R"({"skeleton": "bvh:)" + bad.string() + R"("})");
  fs::remove(bad);
  EXPECT_THAT(message, HasSubstr("characters.kinds[0].skeleton: "));
  EXPECT_THAT(message, HasSubstr(bad.string() + ":37: frame 0: expected 21 values (one per channel), got 2"));
}

}  // namespace
}  // namespace crowd::assets
