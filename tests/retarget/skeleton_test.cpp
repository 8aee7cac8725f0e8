#include "retarget/scene/skeleton.h"

#include <algorithm>
#include <cmath>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <glm/geometric.hpp>

#include "retarget/scene/input_error.h"

namespace crowd::retarget {
namespace {

using ::testing::AllOf;
using ::testing::Contains;
using ::testing::HasSubstr;
using ::testing::StartsWith;
using ::testing::ThrowsMessage;

// A three-joint chain, one joint per line so that line numbers in messages are predictable:
// line 3 is joint 0, line 4 joint 1, line 5 joint 2.
std::string chain(
    std::string_view joint1 = R"({"name": "b", "parent": "a", "offset": [0, 2, 0], "radius": 0.1})",
    std::string_view joint2 = R"({"name": "c", "parent": "b", "offset": [3, 0, 0]})") {
  return std::string("{\"name\": \"chain\",\n\"joints\": [\n") +
         R"({"name": "a", "parent": null, "offset": [0, 1, 0], "radius": 0.05},)" + "\n" +
         std::string(joint1) + ",\n" + std::string(joint2) + "\n]}";
}

auto parse(const std::string& text) {
  return [text] { (void)parse_skeleton(text, "sk.json"); };
}

TEST(ParseSkeleton, ReadsJointsInOrder) {
  const Skeleton skeleton = parse_skeleton(chain(), "sk.json");
  EXPECT_EQ(skeleton.name, "chain");
  ASSERT_EQ(skeleton.joints.size(), 3u);
  EXPECT_EQ(skeleton.joints[0].name, "a");
  EXPECT_EQ(skeleton.joints[0].parent, -1);
  EXPECT_EQ(skeleton.joints[1].parent, 0);
  EXPECT_EQ(skeleton.joints[2].parent, 1);
  EXPECT_EQ(skeleton.joints[1].rest_offset, glm::vec3(0, 2, 0));
  EXPECT_FLOAT_EQ(skeleton.joints[1].radius, 0.1f);
  EXPECT_FLOAT_EQ(skeleton.joints[2].radius, 0.04f);  // the default
  EXPECT_FALSE(skeleton.joints[2].color.has_value());
  EXPECT_EQ(skeleton.find("c"), 2);
  EXPECT_EQ(skeleton.find("nope"), -1);
}

TEST(ParseSkeleton, ReadsOptionalColorAndDefaultsNameToFileStem) {
  const Skeleton skeleton = parse_skeleton(
      R"({"joints": [{"name": "a", "parent": null, "offset": [0, 0, 0], "color": [0.25, 0.5, 1]}]})",
      "dir/my_rig.json");
  EXPECT_EQ(skeleton.name, "my_rig");
  EXPECT_EQ(skeleton.joints[0].color, glm::vec3(0.25f, 0.5f, 1.0f));
}

TEST(Skeleton, RestPositionsAccumulateOffsetsFromTheGround) {
  const Skeleton skeleton = parse_skeleton(chain(R"({"name": "b", "parent": "a", "offset": [0, 2, 0]})",
                                                 R"({"name": "c", "parent": "a", "offset": [3, 0, -1]})"),
                                           "sk.json");
  const auto positions = skeleton.rest_positions();
  ASSERT_EQ(positions.size(), 3u);
  EXPECT_EQ(positions[0], glm::vec3(0, 1, 0));
  EXPECT_EQ(positions[1], glm::vec3(0, 3, 0));
  EXPECT_EQ(positions[2], glm::vec3(3, 1, -1));
  EXPECT_EQ(parse_skeleton(chain(), "sk.json").rest_positions()[2], glm::vec3(3, 3, 0));
}

TEST(Skeleton, JointSphereIsWiderThanEveryBoneMeetingThere) {
  const Skeleton skeleton = parse_skeleton(chain(), "sk.json");
  // a: root (own radius 0.05) and the bone a->b (0.1); b: ends a->b (0.1), starts b->c (0.04).
  EXPECT_FLOAT_EQ(skeleton.joint_sphere_radius(0), 0.115f);  // 0.1 * 1.25 capped at 0.1 + 0.015
  EXPECT_FLOAT_EQ(skeleton.joint_sphere_radius(1), 0.115f);
  EXPECT_FLOAT_EQ(skeleton.joint_sphere_radius(2), 0.05f);  // 0.04 * 1.25
  const Skeleton thin =
      parse_skeleton(chain(R"({"name": "b", "parent": "a", "offset": [0, 2, 0], "radius": 0.02})",
                           R"({"name": "c", "parent": "b", "offset": [3, 0, 0], "radius": 0.03})"),
                     "sk.json");
  EXPECT_FLOAT_EQ(thin.joint_sphere_radius(1), 0.0375f);  // the bone starting there is the widest
}

TEST(BuiltinSkeleton, HumanoidIsAnAdultInARelaxedAPose) {
  const auto humanoid = builtin_skeleton("humanoid");
  ASSERT_TRUE(humanoid.has_value());
  EXPECT_EQ(humanoid->name, "humanoid");
  EXPECT_GE(humanoid->joints.size(), 18u);
  EXPECT_LE(humanoid->joints.size(), 24u);
  for (const char* name : {"hips", "spine", "chest", "neck", "head", "left_shoulder", "right_shoulder",
                           "left_upper_arm", "left_forearm", "left_hand", "right_hand", "left_upper_leg",
                           "left_lower_leg", "left_foot", "left_toe", "right_toe"})
    EXPECT_GE(humanoid->find(name), 0) << name;
  EXPECT_EQ(humanoid->joints[0].name, "hips");

  const auto positions = humanoid->rest_positions();
  const auto at = [&](const char* name) { return positions[humanoid->find(name)]; };
  EXPECT_NEAR(at("hips").y, 0.95f, 0.05f);
  const int head = humanoid->find("head");
  EXPECT_NEAR(humanoid->joints[head].radius, 0.11f, 0.02f);
  EXPECT_NEAR(at("head").y + humanoid->joints[head].radius, 1.75f, 0.05f);
  float lowest = 1.0f;
  for (std::size_t i = 0; i < positions.size(); ++i)
    lowest = std::min(lowest, positions[i].y - humanoid->joint_sphere_radius(static_cast<int>(i)));
  EXPECT_GE(lowest, 0.0f);             // nothing sinks into the ground
  EXPECT_LT(lowest, 0.02f);            // and the feet touch it
  EXPECT_GT(at("left_hand").x, 0.0f);  // facing +Z, the character's left is +X
  EXPECT_LT(at("right_hand").x, 0.0f);
  EXPECT_GT(at("left_toe").z, at("left_foot").z);  // toes point forward

  const glm::vec3 arm = at("left_hand") - at("left_upper_arm");
  const float from_vertical = std::acos(-arm.y / glm::length(arm)) * 180.0f / 3.14159265f;
  EXPECT_GT(from_vertical, 28.0f);
  EXPECT_LT(from_vertical, 42.0f);
}

TEST(BuiltinSkeleton, NamesListTheShippedSkeletons) {
  EXPECT_THAT(builtin_skeleton_names(), Contains("humanoid"));
  EXPECT_FALSE(builtin_skeleton("robot").has_value());
  EXPECT_FALSE(builtin_skeleton("").has_value());
}

TEST(ParseSkeletonErrors, MalformedJsonGivesLine) {
  EXPECT_THAT(parse(chain(R"({"name": "b" "parent": "a", "offset": [0, 2, 0]})")),
              ThrowsMessage<InputError>(StartsWith("sk.json:4:21: malformed JSON: ")));
}

TEST(ParseSkeletonErrors, UnknownFieldIsNamedWithTheAllowedOnes) {
  EXPECT_THAT(parse(chain(R"({"name": "b", "parent": "a", "offset": [0, 2, 0], "radiuss": 0.1})")),
              ThrowsMessage<InputError>(
                  "sk.json:4:62: joints[1].radiuss: unknown field; allowed fields: name, parent, "
                  "offset, radius, color"));
  EXPECT_THAT(parse(R"({"joints": [], "bones": 1})"),
              ThrowsMessage<InputError>(HasSubstr("bones: unknown field; allowed fields: name, joints")));
}

TEST(ParseSkeletonErrors, UnknownParent) {
  EXPECT_THAT(parse(chain(R"({"name": "b", "parent": "x", "offset": [0, 2, 0]})")),
              ThrowsMessage<InputError>("sk.json:4:25: joints[1].parent: unknown joint \"x\""));
}

TEST(ParseSkeletonErrors, ParentAfterChild) {
  EXPECT_THAT(parse(chain(R"({"name": "b", "parent": "c", "offset": [0, 2, 0]})",
                          R"({"name": "c", "parent": "a", "offset": [3, 0, 0]})")),
              ThrowsMessage<InputError>(AllOf(StartsWith("sk.json:4:25: joints[1].parent: "),
                                              HasSubstr("\"c\" is defined after its child \"b\""),
                                              HasSubstr("must precede"))));
}

TEST(ParseSkeletonErrors, OwnParent) {
  EXPECT_THAT(parse(chain(R"({"name": "b", "parent": "b", "offset": [0, 2, 0]})")),
              ThrowsMessage<InputError>(HasSubstr("joints[1].parent: joint \"b\" cannot be its own parent")));
}

TEST(ParseSkeletonErrors, DuplicateName) {
  EXPECT_THAT(parse(chain(R"({"name": "b", "parent": "a", "offset": [0, 2, 0]})",
                          R"({"name": "b", "parent": "a", "offset": [3, 0, 0]})")),
              ThrowsMessage<InputError>(
                  "sk.json:5:10: joints[2].name: duplicate joint name \"b\" (first at joints[1])"));
}

TEST(ParseSkeletonErrors, SecondRoot) {
  EXPECT_THAT(parse(chain(R"({"name": "b", "parent": null, "offset": [0, 2, 0]})")),
              ThrowsMessage<InputError>(AllOf(StartsWith("sk.json:4:25: joints[1].parent: a second root"),
                                              HasSubstr("\"a\" is already the root"))));
}

TEST(ParseSkeletonErrors, FirstJointMustBeTheRoot) {
  EXPECT_THAT(parse(R"({"joints": [{"name": "a", "parent": "z", "offset": [0, 0, 0]}]})"),
              ThrowsMessage<InputError>(HasSubstr("joints[0].parent: unknown joint \"z\"")));
}

TEST(ParseSkeletonErrors, RadiusMustBePositive) {
  EXPECT_THAT(parse(chain(R"({"name": "b", "parent": "a", "offset": [0, 2, 0], "radius": 0})")),
              ThrowsMessage<InputError>("sk.json:4:61: joints[1].radius: expected a positive number, got 0"));
  EXPECT_THAT(parse(chain(R"({"name": "b", "parent": "a", "offset": [0, 2, 0], "radius": -0.1})")),
              ThrowsMessage<InputError>(HasSubstr("joints[1].radius: expected a positive number, got -0.1")));
}

TEST(ParseSkeletonErrors, WrongTypes) {
  EXPECT_THAT(parse(chain(R"({"name": 7, "parent": "a", "offset": [0, 2, 0]})")),
              ThrowsMessage<InputError>("sk.json:4:10: joints[1].name: expected a string, got 7"));
  EXPECT_THAT(parse(chain(R"({"name": "b", "parent": 0, "offset": [0, 2, 0]})")),
              ThrowsMessage<InputError>(HasSubstr("joints[1].parent: expected a string, got 0")));
  EXPECT_THAT(parse(chain(R"({"name": "b", "parent": "a", "offset": [0, 2]})")),
              ThrowsMessage<InputError>(HasSubstr("joints[1].offset: expected an array of 3 numbers")));
  EXPECT_THAT(parse(chain(R"({"name": "b", "parent": "a", "offset": [0, "2", 0]})")),
              ThrowsMessage<InputError>(HasSubstr("joints[1].offset[1]: expected a number, got \"2\"")));
  EXPECT_THAT(parse(chain(R"({"name": "b", "parent": "a", "offset": [0, 2, 0], "color": [1, 2, 0]})")),
              ThrowsMessage<InputError>(HasSubstr("joints[1].color[1]: expected a number in [0, 1], got 2")));
  EXPECT_THAT(parse(chain(R"(["b", "a"])")),
              ThrowsMessage<InputError>(HasSubstr("joints[1]: expected an object, got [\"b\",\"a\"]")));
  EXPECT_THAT(parse(R"({"joints": {}})"), ThrowsMessage<InputError>(HasSubstr("joints: expected an array")));
  EXPECT_THAT(parse(R"([])"), ThrowsMessage<InputError>("sk.json:1:1: expected an object, got []"));
}

TEST(ParseSkeletonErrors, MissingFields) {
  EXPECT_THAT(parse(chain(R"({"name": "b", "offset": [0, 2, 0]})")),
              ThrowsMessage<InputError>("sk.json:4:1: joints[1]: missing required field \"parent\""));
  EXPECT_THAT(parse(chain(R"({"name": "b", "parent": "a"})")),
              ThrowsMessage<InputError>(HasSubstr("joints[1]: missing required field \"offset\"")));
  EXPECT_THAT(parse(chain(R"({"parent": "a", "offset": [0, 2, 0]})")),
              ThrowsMessage<InputError>(HasSubstr("joints[1]: missing required field \"name\"")));
  EXPECT_THAT(parse(R"({"name": "x"})"),
              ThrowsMessage<InputError>("sk.json:1:1: missing required field \"joints\""));
}

TEST(ParseSkeletonErrors, EmptyJointListAndEmptyName) {
  EXPECT_THAT(
      parse("{\"joints\": [ ]}"),
      ThrowsMessage<InputError>("sk.json:1:12: joints: expected at least one joint, got an empty list"));
  EXPECT_THAT(parse(chain(R"({"name": "", "parent": "a", "offset": [0, 2, 0]})")),
              ThrowsMessage<InputError>(HasSubstr("joints[1].name: expected a non-empty joint name")));
}

}  // namespace
}  // namespace crowd::retarget
