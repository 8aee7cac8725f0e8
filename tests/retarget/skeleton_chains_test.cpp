// Chains, joint limits, proportions and the shipped skeletons (retarget/scene/skeleton.h).
#include <cmath>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <glm/geometric.hpp>

#include "retarget/ik/direction_math.h"
#include "retarget/scene/input_error.h"
#include "retarget/scene/skeleton.h"

namespace crowd::retarget {
namespace {

using ::testing::AllOf;
using ::testing::ElementsAre;
using ::testing::HasSubstr;
using ::testing::IsSupersetOf;
using ::testing::StartsWith;
using ::testing::ThrowsMessage;

constexpr float kDeg = 3.14159265358979f / 180.0f;

// An arm (shoulder, elbow, hand) with a second child on the shoulder (a "strap"), then the
// "chains" on line 7 and the "limits" on line 8, so that messages have predictable lines.
std::string rig(std::string_view chains, std::string_view limits = "[]") {
  return std::string("{\"name\": \"rig\",\n\"joints\": [\n") +
         R"({"name": "shoulder", "parent": null, "offset": [0, 1.4, 0]},)" + "\n" +
         R"({"name": "elbow", "parent": "shoulder", "offset": [0.3, 0, 0]},)" + "\n" +
         R"({"name": "hand", "parent": "elbow", "offset": [0.25, 0, 0]},)" + "\n" +
         R"({"name": "strap", "parent": "shoulder", "offset": [0, 0.1, 0]}],)" + "\n" +
         "\"chains\": " + std::string(chains) + ",\n\"limits\": " + std::string(limits) + "}";
}

auto parse(const std::string& text) {
  return [text] { (void)parse_skeleton(text, "rig.json"); };
}

const std::string kArm = R"([{"name": "arm", "joints": ["shoulder", "elbow", "hand"]}])";

TEST(SkeletonChains, ReadsChainsAsJointIndicesWithAnOptionalPole) {
  const Skeleton skeleton =
      parse_skeleton(rig(R"([{"name": "arm", "joints": ["shoulder", "elbow", "hand"], "pole": [0, -2, 0]},
              {"name": "forearm", "joints": ["elbow", "hand"]}])"),
                     "rig.json");
  ASSERT_EQ(skeleton.chains.size(), 2u);
  const Chain* arm = skeleton.find_chain("arm");
  ASSERT_NE(arm, nullptr);
  EXPECT_THAT(arm->joints, ElementsAre(0, 1, 2));
  EXPECT_EQ(arm->pole, glm::vec3(0, -1, 0));
  EXPECT_FALSE(skeleton.find_chain("forearm")->pole.has_value());
  EXPECT_EQ(skeleton.find_chain("leg"), nullptr);
  EXPECT_THAT(skeleton.chain_bone_lengths(*arm), ElementsAre(0.3f, 0.25f));
}

TEST(SkeletonChains, ChainsAndLimitsAreOptional) {
  const Skeleton skeleton =
      parse_skeleton(R"({"joints": [{"name": "a", "parent": null, "offset": [0, 0, 0]}]})", "a.json");
  EXPECT_TRUE(skeleton.chains.empty());
  EXPECT_EQ(skeleton.joints[0].limit.kind, LimitKind::None);
}

TEST(SkeletonChains, RejectsBadChains) {
  EXPECT_THAT(parse(rig(R"([{"name": "arm", "joints": ["shoulder", "wrist"]}])")),
              ThrowsMessage<InputError>("rig.json:7:51: chains[0].joints[1]: unknown joint \"wrist\""));
  EXPECT_THAT(
      parse(rig(R"([{"name": "arm", "joints": ["shoulder", "hand"]}])")),
      ThrowsMessage<InputError>(AllOf(StartsWith("rig.json:7:51: chains[0].joints[1]: "),
                                      HasSubstr("\"hand\" is not a child of \"shoulder\" (its parent is "
                                                "\"elbow\"); each joint of a chain must be the child of "
                                                "the one before it"))));
  EXPECT_THAT(
      parse(rig(R"([{"name": "arm", "joints": ["elbow", "shoulder"]}])")),
      ThrowsMessage<InputError>(HasSubstr("\"shoulder\" is not a child of \"elbow\" (it is the root)")));
  EXPECT_THAT(
      parse(rig(R"([{"name": "arm", "joints": ["shoulder", "elbow", "hand", "hand"]}])")),
      ThrowsMessage<InputError>(HasSubstr("chains[0].joints[3]: \"hand\" is not a child of \"hand\"")));
  EXPECT_THAT(parse(rig(R"([{"name": "arm", "joints": ["shoulder"]}])")),
              ThrowsMessage<InputError>("rig.json:7:38: chains[0].joints: expected at least 2 joints (a "
                                        "chain has at least one bone), got 1"));
  EXPECT_THAT(parse(rig(R"([{"name": "arm", "joints": []}])")),
              ThrowsMessage<InputError>(HasSubstr("chains[0].joints: expected at least 2 joints")));
  EXPECT_THAT(
      parse(rig(
          R"([{"name": "arm", "joints": ["shoulder", "elbow"]}, {"name": "arm", "joints": ["elbow", "hand"]}])")),
      ThrowsMessage<InputError>(
          HasSubstr("chains[1].name: duplicate chain name \"arm\" (first at chains[0])")));
  EXPECT_THAT(parse(rig(R"([{"name": "", "joints": ["shoulder", "elbow"]}])")),
              ThrowsMessage<InputError>(HasSubstr("chains[0].name: expected a non-empty chain name")));
  EXPECT_THAT(parse(rig(R"([{"joints": ["shoulder", "elbow"]}])")),
              ThrowsMessage<InputError>(HasSubstr("chains[0]: missing required field \"name\"")));
  EXPECT_THAT(parse(rig(R"([{"name": "arm", "joints": ["shoulder", "elbow"], "effector": "hand"}])")),
              ThrowsMessage<InputError>(
                  HasSubstr("chains[0].effector: unknown field; allowed fields: name, joints, pole")));
  EXPECT_THAT(
      parse(rig(R"([{"name": "arm", "joints": ["shoulder", "elbow"], "pole": [0, 0, 0]}])")),
      ThrowsMessage<InputError>(HasSubstr("chains[0].pole: expected a non-zero direction, got [0,0,0]")));
  EXPECT_THAT(parse(rig(R"([{"name": "arm", "joints": ["shoulder", 3]}])")),
              ThrowsMessage<InputError>(HasSubstr("chains[0].joints[1]: expected a string, got 3")));
  EXPECT_THAT(parse(rig(R"({"arm": ["shoulder", "elbow"]})")),
              ThrowsMessage<InputError>(HasSubstr("chains: expected an array")));
}

TEST(SkeletonLimits, ReadsAHingeInRadiansWithItsAxisMadePerpendicular) {
  const Skeleton skeleton = parse_skeleton(
      rig(kArm,
          R"([{"joint": "elbow", "kind": "hinge", "axis": [0, 0.1, 2], "min_deg": -10, "max_deg": 150}])"),
      "rig.json");
  const JointLimit& limit = skeleton.joints[1].limit;
  EXPECT_EQ(limit.kind, LimitKind::Hinge);
  EXPECT_NEAR(limit.min_angle, -10.0f * kDeg, 1e-6f);
  EXPECT_NEAR(limit.max_angle, 150.0f * kDeg, 1e-6f);
  // The bone runs along +X; [0, 0.1, 2] is within 10° of perpendicular and already is.
  EXPECT_NEAR(glm::length(limit.axis), 1.0f, 1e-6f);
  EXPECT_NEAR(glm::dot(limit.axis, glm::vec3(1, 0, 0)), 0.0f, 1e-7f);
  EXPECT_EQ(skeleton.joints[0].limit.kind, LimitKind::None);
  // Slightly oblique: made perpendicular.
  const Skeleton oblique = parse_skeleton(
      rig(kArm, R"([{"joint": "elbow", "kind": "hinge", "axis": [0.1, 0, 1], "min_deg": 0, "max_deg": 90}])"),
      "rig.json");
  EXPECT_NEAR(glm::distance(oblique.joints[1].limit.axis, glm::vec3(0, 0, 1)), 0.0f, 1e-6f);
}

TEST(SkeletonLimits, ReadsAConeWhoseAxisDefaultsToTheRestBone) {
  const Skeleton skeleton =
      parse_skeleton(rig(kArm, R"([{"joint": "elbow", "kind": "cone", "max_deg": 35}])"), "rig.json");
  EXPECT_EQ(skeleton.joints[1].limit.kind, LimitKind::Cone);
  EXPECT_EQ(skeleton.joints[1].limit.axis, glm::vec3(1, 0, 0));  // the bone elbow -> hand
  EXPECT_NEAR(skeleton.joints[1].limit.max_angle, 35.0f * kDeg, 1e-6f);
  const Skeleton given = parse_skeleton(
      rig(kArm, R"([{"joint": "elbow", "kind": "cone", "max_deg": 0, "axis": [0, 3, 0]}])"), "rig.json");
  EXPECT_EQ(given.joints[1].limit.axis, glm::vec3(0, 1, 0));
  EXPECT_EQ(given.joints[1].limit.max_angle, 0.0f);
}

TEST(SkeletonLimits, RejectsBadLimits) {
  const auto limited = [](std::string_view limits) { return parse(rig(kArm, limits)); };
  EXPECT_THAT(limited(R"([{"joint": "elbow", "kind": "ball", "max_deg": 30}])"),
              ThrowsMessage<InputError>(
                  "rig.json:8:39: limits[0].kind: expected \"hinge\" or \"cone\", got \"ball\""));
  EXPECT_THAT(limited(R"([{"joint": "elbow", "max_deg": 30}])"),
              ThrowsMessage<InputError>(HasSubstr("limits[0]: missing required field \"kind\"")));
  EXPECT_THAT(
      limited(R"([{"joint": "elbow", "kind": "hinge", "axis": [0, 0, 1], "min_deg": 90, "max_deg": 10}])"),
      ThrowsMessage<InputError>(HasSubstr("limits[0].max_deg: expected at least min_deg (90), got 10")));
  EXPECT_THAT(
      limited(R"([{"joint": "elbow", "kind": "hinge", "axis": [0, 0, 1], "min_deg": -200, "max_deg": 10}])"),
      ThrowsMessage<InputError>(HasSubstr("limits[0].min_deg: expected a number in [-180, 180], got -200")));
  EXPECT_THAT(limited(R"([{"joint": "elbow", "kind": "hinge", "axis": [0, 0, 1], "max_deg": 10}])"),
              ThrowsMessage<InputError>(HasSubstr("limits[0]: missing required field \"min_deg\"")));
  EXPECT_THAT(limited(R"([{"joint": "elbow", "kind": "hinge", "min_deg": 0, "max_deg": 10}])"),
              ThrowsMessage<InputError>(HasSubstr("limits[0]: missing required field \"axis\"")));
  EXPECT_THAT(
      limited(R"([{"joint": "elbow", "kind": "hinge", "axis": [1, 0, 0.3], "min_deg": 0, "max_deg": 10}])"),
      ThrowsMessage<InputError>(HasSubstr("limits[0].axis: expected an axis perpendicular to the bone to "
                                          "\"hand\" (within 10.0 degrees), got one at 16.7 degrees to it")));
  EXPECT_THAT(
      limited(R"([{"joint": "elbow", "kind": "hinge", "axis": [0, 0, 0], "min_deg": 0, "max_deg": 10}])"),
      ThrowsMessage<InputError>(HasSubstr("limits[0].axis: expected a non-zero direction")));
  EXPECT_THAT(
      limited(R"([{"joint": "elbow", "kind": "cone", "max_deg": 190}])"),
      ThrowsMessage<InputError>(HasSubstr("limits[0].max_deg: expected a number in [0, 180], got 190")));
  EXPECT_THAT(limited(R"([{"joint": "elbow", "kind": "cone", "min_deg": 0, "max_deg": 30}])"),
              ThrowsMessage<InputError>(
                  HasSubstr("limits[0].min_deg: unknown field; allowed fields: joint, kind, axis, max_deg")));
  EXPECT_THAT(limited(R"([{"joint": "wrist", "kind": "cone", "max_deg": 30}])"),
              ThrowsMessage<InputError>(HasSubstr("limits[0].joint: unknown joint \"wrist\"")));
  EXPECT_THAT(limited(R"([{"kind": "cone", "max_deg": 30}])"),
              ThrowsMessage<InputError>(HasSubstr("limits[0]: missing required field \"joint\"")));
  EXPECT_THAT(limited(R"([{"joint": "hand", "kind": "cone", "max_deg": 30}])"),
              ThrowsMessage<InputError>(
                  HasSubstr("limits[0].joint: joint \"hand\" has no child, so no bone to limit")));
  EXPECT_THAT(
      limited(R"([{"joint": "shoulder", "kind": "cone", "max_deg": 30}])"),
      ThrowsMessage<InputError>(HasSubstr("limits[0].joint: joint \"shoulder\" has 2 children (\"elbow\", "
                                          "\"strap\"); a limit bounds the bone to a joint's only child")));
  EXPECT_THAT(limited(R"([{"joint": "elbow", "kind": "cone", "max_deg": 30},
                          {"joint": "elbow", "kind": "cone", "max_deg": 20}])"),
              ThrowsMessage<InputError>(
                  HasSubstr("limits[1].joint: a second limit for joint \"elbow\" (first at limits[0])")));
  EXPECT_THAT(limited(R"(["elbow"])"),
              ThrowsMessage<InputError>(HasSubstr("limits[0]: expected an object, got \"elbow\"")));
  EXPECT_THAT(parse(R"({"joints": [{"name": "a", "parent": null, "offset": [0, 0, 0]},
                                   {"name": "b", "parent": "a", "offset": [0, 0, 0]},
                                   {"name": "c", "parent": "b", "offset": [0, 1, 0]}],
                        "limits": [{"joint": "a", "kind": "cone", "max_deg": 30}]})"),
              ThrowsMessage<InputError>(
                  HasSubstr("the bone from \"a\" to \"b\" has zero length, so no direction to limit")));
}

TEST(Proportions, ScaleEachBoneAndTheRootHeight) {
  const Skeleton skeleton = parse_skeleton(rig(kArm), "rig.json");
  Proportions proportions{{1.0f, 2.0f, 0.5f, 1.0f}};
  const auto positions = skeleton.rest_positions(proportions);
  EXPECT_EQ(positions[1], glm::vec3(0.6f, 1.4f, 0));
  EXPECT_EQ(positions[2], glm::vec3(0.725f, 1.4f, 0));
  EXPECT_THAT(skeleton.chain_bone_lengths(*skeleton.find_chain("arm"), proportions),
              ElementsAre(0.6f, 0.125f));
  EXPECT_EQ(skeleton.rest_offsets(proportions)[2], glm::vec3(0.125f, 0, 0));
  // Uniform proportions scale the whole rest pose about the origin on the ground.
  const auto giant = skeleton.rest_positions(uniform_proportions(skeleton, 1.5f));
  const auto rest = skeleton.rest_positions();
  for (std::size_t i = 0; i < rest.size(); ++i)
    EXPECT_NEAR(glm::distance(giant[i], 1.5f * rest[i]), 0.0f, 1e-6f);
  // Empty means the skeleton as written.
  EXPECT_EQ(skeleton.rest_positions(Proportions{}), rest);
}

TEST(Proportions, RejectsTheWrongCountAndNonPositiveScales) {
  const Skeleton skeleton = parse_skeleton(rig(kArm), "rig.json");
  EXPECT_THAT(
      [&] {
        (void)skeleton.rest_positions(Proportions{{1.0f, 1.0f}});
      },
      ThrowsMessage<InputError>(
          "proportions of skeleton \"rig\": expected 4 bone scales (one per joint), got 2"));
  EXPECT_THAT(
      [&] {
        (void)skeleton.chain_bone_lengths(skeleton.chains[0], Proportions{{1.0f, -1.0f, 1.0f, 1.0f}});
      },
      ThrowsMessage<InputError>(HasSubstr("bone_scale[1] (\"elbow\"): expected a positive finite number")));
  EXPECT_THROW((void)uniform_proportions(skeleton, 0.0f), InputError);
  EXPECT_THROW((void)uniform_proportions(skeleton, std::nanf("")), InputError);
  EXPECT_THROW((void)uniform_proportions(skeleton, INFINITY), InputError);
}

TEST(BuiltinSkeletons, AreTheArmTheHumanoidAndTheTentacle) {
  EXPECT_THAT(builtin_skeleton_names(), IsSupersetOf({"arm2", "humanoid", "tentacle"}));
  for (const std::string& name : builtin_skeleton_names()) {
    const auto skeleton = builtin_skeleton(name);
    ASSERT_TRUE(skeleton.has_value()) << name;
    EXPECT_FALSE(skeleton->chains.empty()) << name;
  }
}

TEST(BuiltinSkeletons, Arm2IsThePapersTwoLinkArm) {
  const Skeleton arm = builtin_skeleton("arm2").value();
  ASSERT_EQ(arm.joints.size(), 3u);
  EXPECT_EQ(arm.joints[0].name, "shoulder");
  EXPECT_EQ(arm.rest_positions()[0], glm::vec3(0, 1.4f, 0));
  const Chain* chain = arm.find_chain("arm");
  ASSERT_NE(chain, nullptr);
  EXPECT_THAT(chain->joints, ElementsAre(0, 1, 2));
  EXPECT_THAT(arm.chain_bone_lengths(*chain), ElementsAre(0.3f, 0.25f));
  const JointLimit& elbow = arm.joints[static_cast<std::size_t>(arm.find("elbow"))].limit;
  EXPECT_EQ(elbow.kind, LimitKind::Hinge);
  EXPECT_EQ(elbow.axis, glm::vec3(0, 0, 1));
  // Its pole agrees with its hinge: bending the elbow by +θ about +Z from the rest direction (+X)
  // puts the elbow on the pole's side of the shoulder-effector line.
  const glm::vec3 forearm = rotate_about(glm::vec3(1, 0, 0), elbow.axis, 0.5f * elbow.max_angle);
  const glm::vec3 effector = glm::vec3(0.3f, 0, 0) + 0.25f * forearm;
  const glm::vec3 line = glm::normalize(effector);
  const glm::vec3 elbow_side = glm::vec3(0.3f, 0, 0) - line * glm::dot(line, glm::vec3(0.3f, 0, 0));
  EXPECT_GT(glm::dot(elbow_side, chain->pole.value()), 0.0f);
}

TEST(BuiltinSkeletons, HumanoidHasLimbChainsAndBendingLimits) {
  const Skeleton humanoid = builtin_skeleton("humanoid").value();
  const auto names = [&](const char* chain_name) {
    std::vector<std::string> out;
    for (const int j : humanoid.find_chain(chain_name)->joints)
      out.push_back(humanoid.joints[static_cast<std::size_t>(j)].name);
    return out;
  };
  // The arms are the paper's two-link arm (shoulder, elbow, effector): the clavicle stays still.
  EXPECT_THAT(names("left_arm"), ElementsAre("left_upper_arm", "left_forearm", "left_hand"));
  EXPECT_THAT(names("right_arm"), ElementsAre("right_upper_arm", "right_forearm", "right_hand"));
  EXPECT_THAT(names("left_leg"), ElementsAre("left_upper_leg", "left_lower_leg", "left_foot"));
  EXPECT_THAT(names("right_leg"), ElementsAre("right_upper_leg", "right_lower_leg", "right_foot"));
  const auto positions = humanoid.rest_positions();
  for (const char* joint : {"left_forearm", "right_forearm", "left_lower_leg", "right_lower_leg"}) {
    const auto j = static_cast<std::size_t>(humanoid.find(joint));
    const JointLimit& limit = humanoid.joints[j].limit;
    ASSERT_EQ(limit.kind, LimitKind::Hinge) << joint;
    EXPECT_EQ(limit.min_angle, 0.0f);
    // Flexing by a positive angle moves the hand forward (+Z) and the foot backward (-Z).
    std::size_t child = 0;
    for (std::size_t c = 0; c < humanoid.joints.size(); ++c)
      if (humanoid.joints[c].parent == static_cast<int>(j)) child = c;
    const glm::vec3 bone = glm::normalize(humanoid.joints[child].rest_offset);
    const glm::vec3 flexed = rotate_about(bone, limit.axis, 90.0f * kDeg);
    const bool is_leg = std::string(joint).find("leg") != std::string::npos;
    EXPECT_GT(is_leg ? -flexed.z : flexed.z, 0.9f) << joint;
  }
  EXPECT_GT(positions[static_cast<std::size_t>(humanoid.find("left_hand"))].x, 0.0f);
}

TEST(Tentacle, TheBuiltinIsMakeTentacleOfEight) {
  const Skeleton file = builtin_skeleton("tentacle").value();
  const Skeleton made = make_tentacle(8);
  EXPECT_EQ(file.name, made.name);
  ASSERT_EQ(file.joints.size(), made.joints.size());
  for (std::size_t i = 0; i < made.joints.size(); ++i) {
    SCOPED_TRACE(made.joints[i].name);
    EXPECT_EQ(file.joints[i].name, made.joints[i].name);
    EXPECT_EQ(file.joints[i].parent, made.joints[i].parent);
    EXPECT_EQ(file.joints[i].rest_offset, made.joints[i].rest_offset);
    EXPECT_NEAR(file.joints[i].radius, made.joints[i].radius, 1e-6f);
    EXPECT_EQ(file.joints[i].limit.kind, made.joints[i].limit.kind);
    EXPECT_NEAR(glm::distance(file.joints[i].limit.axis, made.joints[i].limit.axis), 0.0f, 1e-7f);
    EXPECT_NEAR(file.joints[i].limit.max_angle, made.joints[i].limit.max_angle, 1e-6f);
  }
  ASSERT_EQ(file.chains.size(), 1u);
  EXPECT_EQ(file.chains[0].name, made.chains[0].name);
  EXPECT_EQ(file.chains[0].joints, made.chains[0].joints);
}

TEST(Tentacle, AnyLengthFromTwoToSixteenLinks) {
  for (int links = 2; links <= 16; ++links) {
    const Skeleton t = make_tentacle(links);
    ASSERT_EQ(t.joints.size(), static_cast<std::size_t>(links + 1));
    EXPECT_EQ(t.joints.front().name, "base");
    EXPECT_EQ(t.joints.back().name, "tip");
    EXPECT_EQ(t.joints.back().limit.kind, LimitKind::None);
    EXPECT_NEAR(t.joints[1].radius, 0.074f, 1e-6f);
    EXPECT_NEAR(t.joints.back().radius, 0.025f, 1e-6f);
    for (std::size_t i = 1; i < t.joints.size(); ++i) EXPECT_LE(t.joints[i].radius, t.joints[i - 1].radius);
    const auto lengths = t.chain_bone_lengths(*t.find_chain("tentacle"));
    EXPECT_EQ(lengths.size(), static_cast<std::size_t>(links));
    EXPECT_NEAR(t.rest_positions().back().y, 0.2f * static_cast<float>(links), 1e-5f);
  }
  EXPECT_THAT([] { (void)make_tentacle(1); },
              ThrowsMessage<InputError>("tentacle links: expected an integer in [2, 16], got 1"));
  EXPECT_THROW((void)make_tentacle(17), InputError);
}

}  // namespace
}  // namespace crowd::retarget
