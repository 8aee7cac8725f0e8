#include "retarget/method/curve_scaling.h"

#include <cstdint>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "retarget/scene/input_error.h"
#include "tests/retarget/random_geometry.h"

namespace crowd::retarget {
namespace {

using test::uniform;
using test::random_vector;
using test::expect_near;

using ::testing::HasSubstr;

template <class Call>
std::string error_of(Call&& call) {
  try {
    call();
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(CurveScalingTest, TotalLengthRatioIsTheRatioOfMaximumReaches) {
  const std::vector<float> standard{0.3f, 0.25f};
  EXPECT_FLOAT_EQ(bone_length_ratio(std::vector<float>{0.6f, 0.5f}, standard), 2.0f);
  EXPECT_FLOAT_EQ(bone_length_ratio(standard, standard), 1.0f);
  // Across topologies: three bones against two.
  EXPECT_FLOAT_EQ(bone_length_ratio(std::vector<float>{0.5f, 0.5f, 0.1f}, standard), 1.1f / 0.55f);
  // A zero-length bone is allowed as long as the chain has length.
  EXPECT_FLOAT_EQ(bone_length_ratio(std::vector<float>{0.55f, 0.0f}, standard), 1.0f);
}

TEST(CurveScalingTest, MeanBoneRatioGivesEveryBoneAnEqualSay) {
  const std::vector<float> standard{0.3f, 0.25f};
  const std::vector<float> long_upper_arm{0.6f, 0.25f};
  EXPECT_FLOAT_EQ(bone_length_ratio(long_upper_arm, standard, RatioMethod::MeanBone), 1.5f);
  EXPECT_FLOAT_EQ(bone_length_ratio(long_upper_arm, standard, RatioMethod::TotalLength), 0.85f / 0.55f);
  // Uniformly scaled chains agree under both definitions.
  const std::vector<float> doubled{0.6f, 0.5f};
  EXPECT_FLOAT_EQ(bone_length_ratio(doubled, standard, RatioMethod::MeanBone),
                  bone_length_ratio(doubled, standard, RatioMethod::TotalLength));
}

TEST(CurveScalingTest, RatioRejectsBadChainsNamingTheBone) {
  const std::vector<float> good{0.3f, 0.25f};
  EXPECT_THAT(error_of([&] { bone_length_ratio(std::vector<float>{}, good); }), HasSubstr("target chain has no bones"));
  EXPECT_THAT(error_of([&] { bone_length_ratio(good, std::vector<float>{0.3f, -0.1f}); }),
              HasSubstr("standard bone_lengths[1]"));
  EXPECT_THAT(error_of([&] { bone_length_ratio(std::vector<float>{std::numeric_limits<float>::quiet_NaN()}, good); }),
              HasSubstr("target bone_lengths[0]"));
  EXPECT_THAT(error_of([&] { bone_length_ratio(std::vector<float>{0.0f, 0.0f}, good); }), HasSubstr("total length 0"));
  EXPECT_THAT(error_of([&] { bone_length_ratio(good, std::vector<float>{0.0f}); }), HasSubstr("total length 0"));
  EXPECT_THAT(error_of([&] { bone_length_ratio(std::vector<float>{0.1f, 0.2f, 0.3f}, good, RatioMethod::MeanBone); }),
              HasSubstr("3 bones"));
  EXPECT_THAT(error_of([&] { bone_length_ratio(good, std::vector<float>{0.5f, 0.0f}, RatioMethod::MeanBone); }),
              HasSubstr("standard bone_lengths[1] is 0"));
}

TEST(CurveScalingTest, MethodNamesRoundTrip) {
  for (RatioMethod method : {RatioMethod::TotalLength, RatioMethod::MeanBone})
    EXPECT_EQ(parse_ratio_method(to_string(method), "ratio"), method);
  EXPECT_THAT(error_of([] { parse_ratio_method("per-axis", "scene.ratio"); }),
              HasSubstr("scene.ratio: expected \"total\" or \"mean-bone\", got \"per-axis\""));
}

TEST(CurveScalingTest, PlacementPutsTheStartOnTheEffector) {
  PlacementInput input;
  input.ratio = 1.5f;
  input.curve_start = {0.4f, 0.3f, 0.0f};
  input.target_effector = {0.1f, -0.7f, 0.2f};
  const Placement placement = make_placement(input);
  expect_near(placement.apply(input.curve_start), input.target_effector, 1e-6f);
  expect_near(placement.target_start(), input.target_effector, 1e-6f);
  expect_near(placement.scale(input.curve_start), {0.6f, 0.45f, 0.0f}, 1e-6f);
  expect_near(placement.offset, input.target_effector - glm::vec3(0.6f, 0.45f, 0.0f), 1e-6f);
}

TEST(CurveScalingTest, UniformlyScaledCopyNeedsNoOffset) {
  // The target is the standard scaled by 1.5 and its effector where the standard's was, scaled.
  PlacementInput input;
  input.ratio = 1.5f;
  input.curve_start = {0.4f, 0.3f, -0.1f};
  input.target_effector = 1.5f * input.curve_start;
  expect_near(make_placement(input).offset, glm::vec3(0.0f), 1e-7f);
}

TEST(CurveScalingTest, PlacementIsASimilarityAboutTheRoots) {
  std::mt19937 rng(3);
  for (int trial = 0; trial < 20; ++trial) {
    PlacementInput input;
    input.ratio = uniform(rng, 0.3f, 3.0f);
    input.standard_root = random_vector(rng, 2.0f);
    input.target_root = random_vector(rng, 2.0f);
    input.curve_start = input.standard_root + random_vector(rng, 0.5f);
    input.target_effector = input.target_root + random_vector(rng, 0.5f);
    const Placement placement = make_placement(input);
    expect_near(placement.scale(input.standard_root), input.target_root, 1e-5f);
    expect_near(placement.target_start(), input.target_effector, 1e-5f);
    const glm::vec3 p = input.standard_root + random_vector(rng, 0.5f);
    const glm::vec3 q = input.standard_root + random_vector(rng, 0.5f);
    EXPECT_NEAR(glm::length(placement.apply(p) - placement.apply(q)), input.ratio * glm::length(p - q), 1e-5f);
    // Moving the standard root and the curve together changes nothing in the target frame.
    PlacementInput moved = input;
    const glm::vec3 shift = random_vector(rng, 1.0f);
    moved.standard_root += shift;
    moved.curve_start += shift;
    const Placement moved_placement = make_placement(moved);
    expect_near(moved_placement.apply(p + shift), placement.apply(p), 1e-5f);
  }
}

TEST(CurveScalingTest, PlacementRejectsBadInput) {
  PlacementInput input;
  input.ratio = 0.0f;
  EXPECT_THAT(error_of([&] { make_placement(input); }), HasSubstr("ratio"));
  input.ratio = std::numeric_limits<float>::infinity();
  EXPECT_THAT(error_of([&] { make_placement(input); }), HasSubstr("ratio"));
  input.ratio = 1.0f;
  input.target_effector.y = std::numeric_limits<float>::quiet_NaN();
  EXPECT_THAT(error_of([&] { make_placement(input); }), HasSubstr("target_effector"));
}

}  // namespace
}  // namespace crowd::retarget
