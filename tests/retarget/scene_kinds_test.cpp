// The mix of character kinds, explicit character lists and per-limb proportions of a scene's
// "characters" section (retarget/scene/scene.h, retarget/scene/crowd.h).
#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <utility>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "retarget/scene/crowd.h"
#include "retarget/scene/input_error.h"
#include "retarget/scene/scene.h"
#include "tests/retarget/scene_test_support.h"

namespace crowd::retarget {
namespace {

using test::scene_error;
using ::testing::AllOf;
using ::testing::HasSubstr;
using ::testing::StartsWith;

constexpr float kPi = std::numbers::pi_v<float>;

std::vector<std::string> kind_names(const Scene& scene) {
  std::vector<std::string> names;
  for (const KindSpec& kind : scene.characters.kinds) names.push_back(kind.name);
  return names;
}

// ---- kinds ----------------------------------------------------------------------------------

TEST(SceneKinds, NoSkeletonMeansOneHumanoidKindDrivingItsFirstChain) {
  const Scene scene = parse_scene(R"({"characters": {"count": 3}})", "s.json");
  ASSERT_EQ(scene.characters.kinds.size(), 1u);
  EXPECT_EQ(scene.characters.kinds[0].name, "humanoid");
  EXPECT_EQ(scene.characters.kinds[0].chain, "left_arm");
  EXPECT_EQ(scene.characters.kinds[0].mirror_chain, "");
  EXPECT_EQ(scene.characters.kinds[0].weight, 1.0f);
}

TEST(SceneKinds, ReadsNamesChainsMirrorChainsAndWeights) {
  const Scene scene = parse_scene(R"({"characters": {"count": 3, "kinds": [
      {"skeleton": "humanoid", "name": "waver", "chain": "right_arm", "mirror_chain": "left_arm", "weight": 2.5},
      {"skeleton": "arm2"},
      {"skeleton": "tentacle", "links": 5}]}})",
                                  "s.json");
  EXPECT_EQ(kind_names(scene), (std::vector<std::string>{"waver", "arm2", "tentacle"}));
  const auto& kinds = scene.characters.kinds;
  EXPECT_EQ(kinds[0].skeleton.name, "humanoid");
  EXPECT_EQ(kinds[0].chain, "right_arm");
  EXPECT_EQ(kinds[0].mirror_chain, "left_arm");
  EXPECT_EQ(kinds[0].weight, 2.5f);
  EXPECT_EQ(kinds[1].chain, "arm");  // arm2's first (only) chain
  EXPECT_EQ(kinds[1].weight, 1.0f);
  // A single link count is one kind, named without a suffix.
  ASSERT_EQ(kinds[2].skeleton.chains.size(), 1u);
  EXPECT_EQ(kinds[2].skeleton.chains[0].joints.size(), 6u);
  EXPECT_EQ(kinds[2].chain, "tentacle");
}

TEST(SceneKinds, AMarkerColoursAndSizesTheSphereOfEveryDrivenEffector) {
  const Scene scene = parse_scene(R"({"characters": {"count": 1, "kinds": [
      {"skeleton": "humanoid", "chain": "left_arm", "mirror_chain": "right_arm",
       "marker": {"color": [0.1, 0.9, 0.2], "radius": 0.06}},
      {"skeleton": "arm2", "marker": {}}]}})",
                                  "s.json");
  const auto& humanoid = scene.characters.kinds[0];
  const Skeleton builtin = *builtin_skeleton("humanoid");
  ASSERT_TRUE(humanoid.marker);
  EXPECT_EQ(humanoid.marker->color, glm::vec3(0.1f, 0.9f, 0.2f));
  for (const char* hand : {"left_hand", "right_hand"}) {
    const Joint& joint = humanoid.skeleton.joints[static_cast<std::size_t>(humanoid.skeleton.find(hand))];
    ASSERT_TRUE(joint.sphere_color) << hand;
    EXPECT_EQ(*joint.sphere_color, glm::vec3(0.1f, 0.9f, 0.2f));
    EXPECT_EQ(humanoid.skeleton.joint_sphere_radius(humanoid.skeleton.find(hand)), 0.06f);
    EXPECT_EQ(joint.color, builtin.joints[static_cast<std::size_t>(builtin.find(hand))].color) << "the bone keeps its colour";
  }
  // Other joints are untouched; the defaults mark arm2's effector.
  EXPECT_FALSE(humanoid.skeleton.joints[static_cast<std::size_t>(humanoid.skeleton.find("head"))].sphere_color);
  const auto& arm = scene.characters.kinds[1];
  const Joint& effector = arm.skeleton.joints.back();
  ASSERT_TRUE(effector.sphere_radius);
  EXPECT_EQ(*effector.sphere_radius, EffectorMarker{}.radius);
}

TEST(SceneKinds, RejectsMarkersThatCouldNotBeSeen) {
  EXPECT_THAT(scene_error(R"({"characters": {"count": 1, "kinds": [{"skeleton": "arm2", "marker": {"radius": 0.03}}]}})"),
              HasSubstr("characters.kinds[0].marker: radius: expected more than the radius of the bone it ends (0.035 m at \"effector\"), got 0.03"));
  EXPECT_THAT(scene_error(R"({"characters": {"count": 1, "kinds": [{"skeleton": "arm2", "marker": {"size": 1}}]}})"),
              HasSubstr("characters.kinds[0].marker.size: unknown field"));
  EXPECT_THAT(scene_error(R"({"characters": {"count": 1, "kinds": [{"skeleton": "arm2", "marker": {"color": [2, 0, 0]}}]}})"),
              HasSubstr("characters.kinds[0].marker.color"));
}

TEST(SceneKinds, WeightsGiveTheKindsFrequencies) {
  const Scene scene = parse_scene(R"({"seed": 3, "characters": {"count": 20000, "kinds": [
      {"skeleton": "humanoid", "weight": 6}, {"skeleton": "arm2", "weight": 3}, {"skeleton": "tentacle", "weight": 1}]}})",
                                  "s.json");
  const auto crowd = generate_crowd(scene.characters, scene.seed);
  int counts[3] = {0, 0, 0};
  for (const Character& c : crowd) {
    ASSERT_GE(c.kind, 0);
    ASSERT_LT(c.kind, 3);
    ++counts[c.kind];
  }
  // Binomial standard deviations are at most sqrt(20000 · 0.25) ≈ 71, i.e. 0.0035 of the crowd.
  EXPECT_NEAR(counts[0] / 20000.0, 0.6, 0.015);
  EXPECT_NEAR(counts[1] / 20000.0, 0.3, 0.015);
  EXPECT_NEAR(counts[2] / 20000.0, 0.1, 0.015);
}

TEST(SceneKinds, ATentacleRangeBecomesOneKindPerLinkCountSharingItsWeight) {
  const Scene scene = parse_scene(R"({"characters": {"count": 30000, "kinds": [
      {"skeleton": "humanoid", "weight": 1},
      {"skeleton": "tentacle", "links": {"min": 2, "max": 16}, "weight": 3}]}})",
                                  "s.json");
  const auto& kinds = scene.characters.kinds;
  ASSERT_EQ(kinds.size(), 16u);
  for (int links = 2; links <= 16; ++links) {
    const KindSpec& kind = kinds[static_cast<std::size_t>(links - 1)];
    SCOPED_TRACE(links);
    EXPECT_EQ(kind.name, "tentacle-" + std::to_string(links));
    ASSERT_EQ(kind.skeleton.chains.size(), 1u);
    EXPECT_EQ(kind.skeleton.chains[0].joints.size(), static_cast<std::size_t>(links + 1));
    EXPECT_EQ(kind.chain, "tentacle");
    EXPECT_FLOAT_EQ(kind.weight, 3.0f / 15.0f);
    EXPECT_EQ(kind.skeleton.joints.size(), make_tentacle(links).joints.size());
  }
  // The humanoid keeps a quarter of the crowd, the tentacles share three quarters evenly.
  std::vector<int> counts(kinds.size(), 0);
  for (const Character& c : generate_crowd(scene.characters, 11)) ++counts[static_cast<std::size_t>(c.kind)];
  EXPECT_NEAR(counts[0] / 30000.0, 0.25, 0.015);
  for (std::size_t k = 1; k < kinds.size(); ++k) EXPECT_NEAR(counts[k] / 30000.0, 0.05, 0.01) << kinds[k].name;
}

TEST(SceneKinds, ANamedTentacleRangeUsesItsNameAsPrefix) {
  const Scene scene = parse_scene(
      R"({"characters": {"count": 1, "kinds": [{"skeleton": "tentacle", "name": "worm", "links": {"min": 3, "max": 5}}]}})",
      "s.json");
  EXPECT_EQ(kind_names(scene), (std::vector<std::string>{"worm-3", "worm-4", "worm-5"}));
}

TEST(SceneKindsErrors, UnknownChainIsNamedWithFileLineAndColumn) {
  EXPECT_EQ(scene_error("{\"characters\": {\"count\": 2,\n"
                        "  \"kinds\": [{\"skeleton\": \"humanoid\", \"chain\": \"tail\"}]}}"),
            "s.json:2:47: characters.kinds[0].chain: skeleton \"humanoid\" has no chain \"tail\"; its chains: "
            "left_arm, right_arm, left_leg, right_leg");
  EXPECT_THAT(scene_error(R"({"characters": {"count": 1, "kinds": [{"skeleton": "arm2", "mirror_chain": "arm_2"}]}})"),
              AllOf(StartsWith("s.json:1:"),
                    HasSubstr("characters.kinds[0].mirror_chain: skeleton \"arm2\" has no chain \"arm_2\"")));
}

TEST(SceneKindsErrors, MirrorChainMustDifferFromTheDrivenChain) {
  EXPECT_EQ(scene_error("{\"characters\": {\"count\": 2,\n"
                        "  \"kinds\": [{\"skeleton\": \"humanoid\", \"chain\": \"left_arm\", \"mirror_chain\": "
                        "\"left_arm\"}]}}"),
            "s.json:2:75: characters.kinds[0].mirror_chain: expected a chain other than the driven one");
  // Without "chain", the driven chain is the first one: mirroring it onto itself is refused too.
  EXPECT_THAT(scene_error(R"({"characters": {"count": 1, "kinds": [{"skeleton": "humanoid", "mirror_chain": "left_arm"}]}})"),
              HasSubstr("characters.kinds[0].mirror_chain: expected a chain other than the driven one"));
}

TEST(SceneKindsErrors, UnknownSkeletonIsNamedWithFileLineAndColumn) {
  EXPECT_EQ(scene_error("{\"characters\": {\"count\": 2,\n"
                        "  \"kinds\": [{\"skeleton\": \"arm2\"}, {\"skeleton\": \"robot\"}]}}"),
            "s.json:2:48: characters.kinds[1].skeleton: unknown builtin skeleton \"robot\"; builtin skeletons: arm2, "
            "humanoid, tentacle (or give a path ending in .json, or gltf:FILE.glb or bvh:FILE.bvh)");
}

TEST(SceneKindsErrors, SkeletonAndKindsTogetherAreRejected) {
  EXPECT_EQ(scene_error("{\"characters\": {\"count\": 2,\n"
                        "  \"skeleton\": \"humanoid\", \"kinds\": [{\"skeleton\": \"arm2\"}]}}"),
            "s.json:2:36: characters.kinds: give either \"skeleton\" (one kind) or \"kinds\" (a mix), not both");
}

TEST(SceneKindsErrors, CountAndListTogetherAreRejected) {
  EXPECT_EQ(scene_error("{\"characters\": {\n"
                        "  \"count\": 2, \"list\": [{\"position\": [0, 0, 0]}]}}"),
            "s.json:2:23: characters.list: give either \"count\" (a layout) or \"list\" (placed characters), not "
            "both");
}

TEST(SceneKindsErrors, EveryBadKindIsRejected) {
  const std::pair<const char*, const char*> cases[] = {
      {R"({"characters": {"count": 1, "kinds": []}})", "characters.kinds: expected at least one kind"},
      {R"({"characters": {"count": 1, "kinds": [{"chain": "arm"}]}})",
       "characters.kinds[0]: missing required field \"skeleton\""},
      {R"({"characters": {"count": 1, "kinds": [{"skeleton": "arm2", "colour": 1}]}})",
       "characters.kinds[0].colour: unknown field; allowed fields: skeleton, name, weight, chain, mirror_chain, links"},
      {R"({"characters": {"count": 1, "kinds": [{"skeleton": "arm2", "weight": 0}]}})",
       "characters.kinds[0].weight: expected a positive number, got 0"},
      {R"({"characters": {"count": 1, "kinds": [{"skeleton": "arm2"}, {"skeleton": "arm2"}]}})",
       "characters.kinds: two kinds are called \"arm2\"; give them names"},
      {R"({"characters": {"count": 1, "kinds": [{"skeleton": "humanoid", "links": 4}]}})",
       "characters.kinds[0].links: links apply only to the builtin \"tentacle\" skeleton"},
      {R"({"characters": {"count": 1, "kinds": [{"skeleton": "tentacle", "links": 1}]}})",
       "characters.kinds[0].links: expected a link count in [2, 16] or {\"min\", \"max\"}, got 1"},
      {R"({"characters": {"count": 1, "kinds": [{"skeleton": "tentacle", "links": {"min": 2, "max": 17}}]}})",
       "characters.kinds[0].links.max: expected at most 16, got 17"},
      {R"({"characters": {"count": 1, "kinds": [{"skeleton": "tentacle", "links": {"min": 9, "max": 4}}]}})",
       "characters.kinds[0].links: expected min <= max, got min 9 and max 4"},
      {R"({"characters": {"count": 1, "kinds": [{"skeleton": "tentacle", "links": {"min": 3}}]}})",
       "characters.kinds[0].links: missing required field \"max\""},
      {R"({"characters": {"count": 1, "kinds": [{"skeleton": "tentacle", "links": {"min": 2, "max": 3, "step": 1}}]}})",
       "characters.kinds[0].links.step: unknown field; allowed fields: min, max"},
  };
  for (const auto& [json, message] : cases) EXPECT_THAT(scene_error(json), AllOf(StartsWith("s.json:"), HasSubstr(message))) << json;
}

// ---- explicit lists -------------------------------------------------------------------------

constexpr const char* kListedScene = R"({"characters": {
    "kinds": [{"skeleton": "humanoid"}, {"skeleton": "tentacle", "name": "tent", "links": 4}],
    "palette": [[0, 0, 1]],
    "list": [
      {"kind": "tent", "position": [1, 0, 2], "facing_deg": 90, "scale": 1.5, "tint": [1, 0, 0],
       "phase_s": 0.3, "speed": 2, "limbs": {"tentacle": 1.2}},
      {"kind": 0, "position": [-1, 0.5, 0]},
      {"position": [0, 0, 5], "limbs": {"left_arm": 0.8, "right_arm": 1.25}}
    ]}})";

TEST(SceneList, EachListedCharacterIsPlacedAsWritten) {
  const Scene scene = parse_scene(kListedScene, "s.json");
  ASSERT_EQ(scene.characters.count, 3);
  ASSERT_EQ(scene.characters.list.size(), 3u);
  MotionSpec motion;  // a list's own phase and speed win over the motion's distributions
  motion.phase = {5.0f, 6.0f};
  motion.speed = {3.0f, 4.0f};
  const auto crowd = generate_crowd(scene.characters, scene.seed, motion);
  ASSERT_EQ(crowd.size(), 3u);

  EXPECT_EQ(crowd[0].kind, 1);  // by name
  EXPECT_EQ(crowd[0].position, glm::vec3(1, 0, 2));
  EXPECT_FLOAT_EQ(crowd[0].yaw, kPi / 2);
  EXPECT_EQ(crowd[0].scale, 1.5f);
  EXPECT_EQ(crowd[0].tint, glm::vec3(1, 0, 0));
  EXPECT_FLOAT_EQ(crowd[0].phase, 0.3f);
  EXPECT_EQ(crowd[0].speed, 2.0f);

  EXPECT_EQ(crowd[1].kind, 0);  // by index
  EXPECT_EQ(crowd[1].position, glm::vec3(-1, 0.5f, 0));
  EXPECT_EQ(crowd[1].yaw, 0.0f);
  EXPECT_EQ(crowd[1].scale, 1.0f);             // not drawn from characters.scale
  EXPECT_EQ(crowd[1].tint, glm::vec3(0, 0, 1));  // no tint: from the palette
  EXPECT_EQ(crowd[1].phase, 0.0f);
  EXPECT_EQ(crowd[1].speed, 1.0f);

  EXPECT_EQ(crowd[2].kind, 0);  // no kind: the first
  EXPECT_EQ(crowd[2].position, glm::vec3(0, 0, 5));
}

TEST(SceneList, LimbsPerChainBecomeGroupsAndReachTheProportions) {
  const Scene scene = parse_scene(kListedScene, "s.json");
  const auto& limbs = scene.characters.limbs;
  // Each chain named in a list gets a group of its own (factor 1 unless an entry gives one).
  ASSERT_EQ(limbs.size(), 3u);
  EXPECT_EQ(limbs[0].chains, std::vector<std::string>{"tentacle"});
  EXPECT_EQ(limbs[1].chains, std::vector<std::string>{"left_arm"});
  EXPECT_EQ(limbs[2].chains, std::vector<std::string>{"right_arm"});
  const auto crowd = generate_crowd(scene.characters, scene.seed);
  EXPECT_EQ(crowd[0].limb_scale[0], 1.2f);
  EXPECT_EQ(crowd[0].limb_scale[1], 1.0f);
  EXPECT_EQ(crowd[1].limb_scale[1], 1.0f);
  EXPECT_EQ(crowd[2].limb_scale[0], 1.0f);
  EXPECT_EQ(crowd[2].limb_scale[1], 0.8f);
  EXPECT_EQ(crowd[2].limb_scale[2], 1.25f);

  const Skeleton& humanoid = scene.characters.kinds[0].skeleton;
  const Proportions p = character_proportions(scene.characters, crowd[2]);
  EXPECT_EQ(p.bone_scale[static_cast<std::size_t>(humanoid.find("left_forearm"))], 0.8f);
  EXPECT_EQ(p.bone_scale[static_cast<std::size_t>(humanoid.find("left_hand"))], 0.8f);
  EXPECT_EQ(p.bone_scale[static_cast<std::size_t>(humanoid.find("right_hand"))], 1.25f);
  EXPECT_EQ(p.bone_scale[static_cast<std::size_t>(humanoid.find("left_upper_arm"))], 1.0f);
  const Skeleton& tentacle = scene.characters.kinds[1].skeleton;
  const Proportions t = character_proportions(scene.characters, crowd[0]);
  EXPECT_EQ(t.bone_scale[0], 1.5f);  // the base: overall scale only
  for (std::size_t j = 1; j < tentacle.joints.size(); ++j) EXPECT_FLOAT_EQ(t.bone_scale[j], 1.5f * 1.2f) << j;
}

TEST(SceneList, ListedLimbsShareAGroupThatHoldsTheirChain) {
  const Scene scene = parse_scene(R"({"characters": {
      "limbs": [{"chains": ["left_arm", "right_arm"], "scale": {"min": 0.5, "max": 2}}],
      "list": [{"position": [0, 0, 0], "limbs": {"right_arm": 1.75}}, {"position": [2, 0, 0]}]}})",
                                  "s.json");
  ASSERT_EQ(scene.characters.limbs.size(), 1u);
  const auto crowd = generate_crowd(scene.characters, scene.seed);
  EXPECT_EQ(crowd[0].limb_scale[0], 1.75f);
  EXPECT_EQ(crowd[1].limb_scale[0], 1.0f);  // listed characters are as written: no draw
}

TEST(SceneListErrors, EveryBadEntryIsRejected) {
  const std::pair<const char*, const char*> cases[] = {
      {R"({"characters": {"list": []}})", "characters.list: expected at least one character"},
      {R"({"characters": {"list": [{"kind": 0}]}})", "characters.list[0]: missing required field \"position\""},
      {R"({"characters": {"list": [{"position": [0, 0, 0], "kind": 1}]}})",
       "characters.list[0].kind: expected at most 0, got 1"},
      {R"({"characters": {"list": [{"position": [0, 0, 0], "kind": -1}]}})",
       "characters.list[0].kind: expected a kind name or an index into characters.kinds, got -1"},
      {R"({"characters": {"list": [{"position": [0, 0, 0], "kind": "robot"}]}})",
       "characters.list[0].kind: no kind is called \"robot\"; kinds: humanoid"},
      {R"({"characters": {"list": [{"position": [0, 0, 0], "scale": 0}]}})",
       "characters.list[0].scale: expected a number in [0.001, 100], got 0"},
      {R"({"characters": {"list": [{"position": [0, 0, 0], "speed": 0}]}})",
       "characters.list[0].speed: expected a positive number, got 0"},
      {R"({"characters": {"list": [{"position": [0, 0, 0], "limbs": {"tail": 2}}]}})",
       "characters.list[0].limbs.tail: skeleton \"humanoid\" has no chain \"tail\""},
      {R"({"characters": {"list": [{"position": [0, 0, 0], "limbs": {"left_arm": 0}}]}})",
       "characters.list[0].limbs.left_arm: expected a number in [0.001, 100], got 0"},
      {R"({"characters": {"list": [{"position": [0, 0, 0], "limbs": [1]}]}})",
       "characters.list[0].limbs: expected {\"chain name\": factor, ...}, got [1]"},
      {R"({"characters": {"list": [{"position": [0, 0, 0], "height": 2}]}})",
       "characters.list[0].height: unknown field; allowed fields: kind, position, facing_deg, scale, tint, phase_s, "
       "speed, limbs"},
      {R"({"characters": {"list": [{"position": [0, 0, 0]}], "layout": {"kind": "ring"}}})",
       "characters.layout: a list places its characters itself; remove \"layout\""},
  };
  for (const auto& [json, message] : cases) EXPECT_THAT(scene_error(json), AllOf(StartsWith("s.json:"), HasSubstr(message))) << json;
}

// ---- limb groups ----------------------------------------------------------------------------

TEST(SceneLimbs, ScaleExactlyTheBonesOfTheirChainsNotTheChainRoots) {
  const Scene scene = parse_scene(R"({"characters": {"count": 40, "scale": {"min": 0.6, "max": 1.4},
      "limbs": [{"chains": ["left_arm"], "scale": {"min": 0.5, "max": 2}}, {"chains": ["right_leg"], "scale": 1.5}]}})",
                                  "s.json");
  const Skeleton& skeleton = scene.characters.kinds[0].skeleton;
  const Chain& arm = *skeleton.find_chain("left_arm");
  const Chain& leg = *skeleton.find_chain("right_leg");
  const auto in_chain_bones = [&](const Chain& chain, std::size_t j) {
    return std::find(chain.joints.begin() + 1, chain.joints.end(), static_cast<int>(j)) != chain.joints.end();
  };
  bool varied = false;
  for (const Character& c : generate_crowd(scene.characters, 5)) {
    EXPECT_GE(c.limb_scale[0], 0.5f);
    EXPECT_LE(c.limb_scale[0], 2.0f);
    EXPECT_EQ(c.limb_scale[1], 1.5f);
    varied = varied || c.limb_scale[0] != 1.0f;
    const Proportions p = character_proportions(scene.characters, c);
    ASSERT_EQ(p.bone_scale.size(), skeleton.joints.size());
    for (std::size_t j = 0; j < skeleton.joints.size(); ++j) {
      float expected = c.scale;
      if (in_chain_bones(arm, j)) expected *= c.limb_scale[0];
      if (in_chain_bones(leg, j)) expected *= c.limb_scale[1];
      EXPECT_EQ(p.bone_scale[j], expected) << skeleton.joints[j].name;
    }
    // The chain roots keep the overall scale: the arm hangs from where the shoulder puts it.
    EXPECT_EQ(p.bone_scale[static_cast<std::size_t>(arm.joints[0])], c.scale);
    const auto rest = skeleton.rest_positions(p);
    const auto uniform = skeleton.rest_positions(uniform_proportions(skeleton, c.scale));
    EXPECT_EQ(rest[static_cast<std::size_t>(arm.joints[0])], uniform[static_cast<std::size_t>(arm.joints[0])]);
    const std::vector<float> lengths = skeleton.chain_bone_lengths(arm, p);
    const std::vector<float> plain = skeleton.chain_bone_lengths(arm, uniform_proportions(skeleton, c.scale));
    for (std::size_t b = 0; b < lengths.size(); ++b) EXPECT_NEAR(lengths[b], plain[b] * c.limb_scale[0], 1e-6f);
  }
  EXPECT_TRUE(varied);
}

TEST(SceneLimbs, ChainsAKindLacksAreSkippedForIt) {
  const Scene scene = parse_scene(R"({"characters": {"count": 60,
      "kinds": [{"skeleton": "humanoid"}, {"skeleton": "tentacle"}],
      "limbs": [{"chains": ["left_arm", "tentacle"], "scale": 2}]}})",
                                  "s.json");
  bool saw[2] = {false, false};
  for (const Character& c : generate_crowd(scene.characters, 8)) {
    const Skeleton& skeleton = scene.characters.kinds[static_cast<std::size_t>(c.kind)].skeleton;
    const Proportions p = character_proportions(scene.characters, c);
    ASSERT_EQ(p.bone_scale.size(), skeleton.joints.size());
    saw[c.kind] = true;
    if (c.kind == 1) {
      for (std::size_t j = 1; j < skeleton.joints.size(); ++j) EXPECT_EQ(p.bone_scale[j], c.scale * 2.0f);
    } else {
      EXPECT_EQ(p.bone_scale[static_cast<std::size_t>(skeleton.find("right_hand"))], c.scale);
      EXPECT_EQ(p.bone_scale[static_cast<std::size_t>(skeleton.find("left_hand"))], c.scale * 2.0f);
    }
  }
  EXPECT_TRUE(saw[0] && saw[1]);
}

TEST(SceneLimbsErrors, EveryBadGroupIsRejected) {
  const std::pair<const char*, const char*> cases[] = {
      {R"({"characters": {"count": 1, "limbs": [{"chains": ["tail"], "scale": 2}]}})",
       "characters.limbs[0].chains[0]: no skeleton of the mix has a chain \"tail\""},
      {R"({"characters": {"count": 1, "limbs": [{"chains": [], "scale": 2}]}})",
       "characters.limbs[0].chains: expected at least one chain name"},
      {R"({"characters": {"count": 1, "limbs": [{"chains": ["left_arm"]}]}})",
       "characters.limbs[0]: missing required field \"scale\""},
      {R"({"characters": {"count": 1, "limbs": [{"chains": ["left_arm"], "scale": 0}]}})",
       "characters.limbs[0].scale: expected a number in [0.001, 100], got 0"},
      {R"({"characters": {"count": 1, "limbs": [{"chains": ["left_arm"], "scale": 1}, {"chains": ["right_arm"], "scale": 1},
          {"chains": ["left_leg"], "scale": 1}, {"chains": ["right_leg"], "scale": 1}, {"chains": ["left_arm"], "scale": 1}]}})",
       "characters.limbs: expected at most 4 limb groups, got 5"},
  };
  for (const auto& [json, message] : cases) EXPECT_THAT(scene_error(json), AllOf(StartsWith("s.json:"), HasSubstr(message))) << json;
}

}  // namespace
}  // namespace crowd::retarget
