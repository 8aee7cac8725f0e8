// The whole per-frame step for one character, held to its parts: sampling, scaling and placing,
// grid mapping, the reach clamp and the solve.
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "retarget/method/character_retarget.h"
#include "retarget/scene/input_error.h"

namespace {

using namespace crowd::retarget;

Skeleton arm2() { return builtin_skeleton("arm2").value(); }

// A square stroke in the arm's XY plane, well inside its 0.05–0.55 m reach, 1 s a side.
VectorCurve square_curve() {
  VectorCurve curve;
  curve.dimension = 2;
  curve.vertices = {{{0.30f, -0.10f, 0}, 0.0f, true, 0}, {{0.40f, -0.10f, 0}, 1.0f, true, 1},
                    {{0.40f, 0.05f, 0}, 2.0f, true, 2}, {{0.30f, 0.05f, 0}, 3.0f, true, 3}};
  curve.end = 3;
  curve.surface.kind = SurfaceKind::Plane;
  curve.surface.origin = {0.35f, -0.025f, 0};
  curve.grid = {4, 4, -0.1f, 0.1f, -0.1f, 0.1f};
  curve.model = {"arm2", "arm", {0.30f, 0.25f}};
  return curve;
}

struct Pose {
  std::vector<glm::vec3> joints;
  std::vector<glm::quat> local, global;
  explicit Pose(std::size_t n) : joints(n), local(n), global(n) {}
};

float chain_length(const CharacterRetarget& c) { return c.rig.lengths[0] + c.rig.lengths[1]; }

TEST(CharacterRetarget, StandardModelFollowsTheCurveExactly) {
  const auto curve = square_curve();
  const auto skeleton = arm2();
  const auto character = make_character_retarget(curve, skeleton, *skeleton.find_chain("arm"), {});
  EXPECT_FLOAT_EQ(character.ratio, 1.0f);
  Pose pose(3);
  for (float t = 0.0f; t < 3.0f; t += 0.25f) {
    const auto step = retarget_step(curve, character, t, pose.joints, pose.local, pose.global);
    const glm::vec3 expected = character.chain_root + sample_vector_curve(curve, t);
    EXPECT_LT(glm::distance(step.target, expected), 1e-5f) << t;
    EXPECT_FALSE(step.clamped);
    EXPECT_EQ(step.ik.status, IkStatus::Reached) << t;
    EXPECT_LT(glm::distance(pose.joints.back(), step.target), 1e-5f * chain_length(character)) << t;
    EXPECT_NEAR(glm::distance(pose.joints[0], pose.joints[1]), 0.30f, 1e-5f);
    EXPECT_NEAR(glm::distance(pose.joints[1], pose.joints[2]), 0.25f, 1e-5f);
  }
}

TEST(CharacterRetarget, SmallerModelFollowsTheScaledCurve) {
  const auto curve = square_curve();
  const auto skeleton = arm2();
  const auto character =
      make_character_retarget(curve, skeleton, *skeleton.find_chain("arm"), uniform_proportions(skeleton, 0.6f));
  EXPECT_NEAR(character.ratio, 0.6f, 1e-6f);
  Pose pose(3);
  for (float t = 0.0f; t < 3.0f; t += 0.25f) {
    const auto step = retarget_step(curve, character, t, pose.joints, pose.local, pose.global);
    // Scaled about the (proportioned) shoulder: Model-2 of the paper's Fig. 10.
    const glm::vec3 expected = character.chain_root + 0.6f * sample_vector_curve(curve, t);
    EXPECT_LT(glm::distance(step.target, expected), 1e-5f) << t;
    EXPECT_LT(glm::distance(pose.joints.back(), step.target), 1e-5f * chain_length(character)) << t;
  }
}

TEST(CharacterRetarget, OutOfReachTargetsAreClampedAndApproached) {
  auto curve = square_curve();
  curve.vertices[2].position = {0.9f, 0.3f, 0};  // far beyond 0.55 m
  const auto skeleton = arm2();
  const auto character = make_character_retarget(curve, skeleton, *skeleton.find_chain("arm"), {});
  Pose pose(3);
  const auto step = retarget_step(curve, character, 2.0f, pose.joints, pose.local, pose.global);
  EXPECT_TRUE(step.clamped);
  EXPECT_NEAR(glm::distance(step.target, character.chain_root), 0.55f, 1e-5f) << "on the reach sphere";
  EXPECT_LT(glm::distance(pose.joints.back(), step.target), 1e-4f);
  EXPECT_GT(glm::distance(step.mapped_target, step.target), 0.1f);
}

TEST(CharacterRetarget, LongChainsUseFabrikAndStayFinite) {
  auto curve = square_curve();
  curve.model = {"tentacle", "tentacle", std::vector<float>(8, 0.55f / 8.0f)};
  const Skeleton tentacle = make_tentacle(8);
  const auto character = make_character_retarget(curve, tentacle, tentacle.chains.front(), {});
  Pose pose(character.rig.rest_positions.size());
  for (float t = 0.0f; t < 3.0f; t += 0.5f) {
    const auto step = retarget_step(curve, character, t, pose.joints, pose.local, pose.global);
    for (std::size_t j = 0; j + 1 < pose.joints.size(); ++j)
      EXPECT_NEAR(glm::distance(pose.joints[j], pose.joints[j + 1]), character.rig.lengths[j], 1e-4f);
    for (const auto& p : pose.joints) EXPECT_TRUE(std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z));
    if (step.ik.status == IkStatus::Reached) {
      EXPECT_LE(step.ik.error, character.options.ik.tolerance);
    }
  }
}

TEST(CharacterRetarget, RejectsACurveWithoutAStandardModel) {
  auto curve = square_curve();
  curve.model.bone_lengths.clear();
  const auto skeleton = arm2();
  EXPECT_THROW(make_character_retarget(curve, skeleton, *skeleton.find_chain("arm"), {}), InputError);
}

}  // namespace

namespace {

using namespace crowd::retarget;

TEST(CharacterRetarget, PlacingOnTheRestEffectorStartsTheCurveThere) {
  VectorCurve curve;
  curve.dimension = 2;
  curve.vertices = {{{0.30f, -0.10f, 0}, 0.0f, true, 0}, {{0.40f, -0.10f, 0}, 1.0f, true, 1}};
  curve.end = 1;
  curve.surface.origin = {0.35f, -0.1f, 0};
  curve.grid = {4, 4, -0.1f, 0.1f, -0.1f, 0.1f};
  curve.model = {"arm2", "arm", {0.30f, 0.25f}};
  const Skeleton skeleton = builtin_skeleton("arm2").value();
  CharacterRetargetOptions options;
  options.target.placement = StartPlacement::RestEffector;
  const auto character =
      make_character_retarget(curve, skeleton, *skeleton.find_chain("arm"), uniform_proportions(skeleton, 0.5f), options);
  EXPECT_GT(glm::length(character.placement.offset), 0.1f) << "a real offset, exercised end to end";
  std::vector<glm::vec3> joints(3);
  std::vector<glm::quat> local(3), global(3);
  const auto start = retarget_step(curve, character, 0.0f, joints, local, global);
  EXPECT_LT(glm::distance(start.mapped_target, character.rig.rest_positions.back()), 1e-5f);
  // Half a second in, the scaled curve has moved half of its first leg (0.1 m × 0.5) along +X.
  const auto later = retarget_step(curve, character, 0.5f, joints, local, global);
  EXPECT_LT(glm::distance(later.mapped_target - start.mapped_target, glm::vec3(0.025f, 0, 0)), 1e-5f);
}

}  // namespace
