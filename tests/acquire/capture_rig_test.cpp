#include "acquire/capture_rig.h"

#include <cmath>
#include <numbers>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <glm/glm.hpp>

#include "retarget/scene/crowd.h"
#include "retarget/method/crowd_motion.h"
#include "retarget/scene/input_error.h"

namespace crowd::acquire {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

retarget::Scene turned_scene() {
  return retarget::parse_scene(R"({
    "characters": {"kinds": [{"name": "m", "skeleton": "arm2", "marker": {"color": [0.2, 0.7, 0.1], "radius": 0.05}}],
                   "list": [{"position": [0.5, 0, -1], "facing_deg": 30, "scale": 1.2, "limbs": {"arm": 0.8}}]},
    "motion": {"curve": ")" CROWD_SOURCE_DIR R"(/scenes/curves/figure_eight.json"},
    "render": {"width": 640, "height": 360, "fps": 24}})",
                               "rig.json");
}

TEST(CaptureRig, FromASceneTakesTheCharacterAsCapturedAndItsChainRootFrame) {
  const retarget::Scene scene = turned_scene();
  const CaptureRig rig = rig_from_scene(scene, 0, "rig.json");
  const auto crowd = retarget::generate_crowd(scene.characters, scene.seed, scene.motion);
  const retarget::Proportions proportions = retarget::character_proportions(scene.characters, crowd[0]);
  const auto& skeleton = scene.characters.kinds[0].skeleton;
  // Bone lengths as captured: arm2's 0.3 and 0.25, times the scale and the limb factor.
  EXPECT_EQ(rig.model.skeleton, "arm2");
  EXPECT_EQ(rig.model.chain, "arm");
  EXPECT_EQ(rig.model.bone_lengths, skeleton.chain_bone_lengths(*skeleton.find_chain("arm"), proportions));
  EXPECT_NEAR(rig.model.bone_lengths[0], 0.3 * 1.2 * 0.8, 1e-6);
  EXPECT_EQ(rig.fps, 24.0);
  ASSERT_TRUE(rig.marker_color);
  EXPECT_EQ(*rig.marker_color, glm::vec3(0.2f, 0.7f, 0.1f));
  EXPECT_EQ(rig.camera.width, 640);
  // A chain-root point p is at chain_root + p in the character frame; the rig takes it back.
  const glm::vec3 root = skeleton.rest_positions(proportions)[0];
  for (const glm::vec3 p : {glm::vec3(0.0f), glm::vec3(0.3f, -0.1f, 0.0f), glm::vec3(-0.2f, 0.4f, 0.25f)}) {
    const glm::dvec3 world(retarget::character_to_world(crowd[0], root + p));
    const glm::dvec3 back = rig.to_chain_root(world);
    EXPECT_NEAR(glm::distance(back, glm::dvec3(p)), 0.0, 1e-6);
  }
  // The motion plane faces where the character faces (30° about +Y from +Z) through the root.
  const double yaw = 30.0 * std::numbers::pi / 180.0;
  EXPECT_NEAR(glm::distance(rig.plane_normal(), glm::dvec3(std::sin(yaw), 0.0, std::cos(yaw))), 0.0, 1e-6);
  EXPECT_NEAR(glm::distance(rig.plane_point(), rig.chain_root), 0.0, 1e-12);
}

TEST(CaptureRig, FromAModelStandsItWhereItIsTold) {
  const auto skeleton = *retarget::builtin_skeleton("arm2");
  const retarget::StandardModel model{"arm2", "arm", {0.3f, 0.25f}};
  const PinholeCamera camera = from_scene_camera(retarget::CameraSpec{}, 320, 240);
  const CaptureRig rig = rig_from_model(model, skeleton, {1.0, 0.0, 2.0}, std::numbers::pi / 2.0, camera, 25.0);
  // arm2's shoulder is 1.4 m above its origin; facing +X, its +X (left) is world -Z.
  EXPECT_NEAR(glm::distance(rig.chain_root, glm::dvec3(1.0, 1.4, 2.0)), 0.0, 1e-6);  // float rest offsets
  EXPECT_NEAR(glm::distance(rig.to_chain_root(rig.chain_root + glm::dvec3(0.0, 0.0, -0.2)), glm::dvec3(0.2, 0.0, 0.0)), 0.0, 1e-6);
  EXPECT_EQ(rig.fps, 25.0);
  EXPECT_FALSE(rig.marker_color);
}

TEST(CaptureRig, RejectsAModelThatDoesNotPlayItsCurveOnItsChainRootPlane) {
  const retarget::Scene patch = retarget::parse_scene(R"({
    "characters": {"kinds": [{"name": "m", "skeleton": "arm2", "marker": {},
                              "target": {"kind": "plane", "center": [0.2, 0, 0.3], "size": [0.4, 0.3]}}],
                   "list": [{"position": [0, 0, 0]}]},
    "motion": {"curve": ")" CROWD_SOURCE_DIR R"(/scenes/curves/figure_eight.json"}})",
                                                        "patch.json");
  EXPECT_THAT([&] { (void)rig_from_scene(patch, 0, "patch.json"); },
              ThrowsMessage<retarget::InputError>(HasSubstr("patch.json: kind \"m\" maps the curve onto a plane patch of its own")));
}

TEST(CaptureRig, RejectsACharacterTheSceneDoesNotHave) {
  EXPECT_THAT([] { (void)rig_from_scene(turned_scene(), 1, "rig.json"); },
              ThrowsMessage<retarget::InputError>(HasSubstr("--character 1: rig.json has 1 character(s)")));
  EXPECT_THAT([] { (void)rig_from_scene(turned_scene(), -1, "rig.json"); }, ThrowsMessage<retarget::InputError>(HasSubstr("--character -1")));
}

}  // namespace
}  // namespace crowd::acquire
