// A kind's "target", "reach" and "placement" (scenes/README.md): every field read with its
// units and defaults, every mistake refused with its file, line, column and field.
#include <cmath>
#include <numbers>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "retarget/scene/input_error.h"
#include "retarget/scene/scene.h"
#include "tests/retarget/scene_test_support.h"

namespace crowd::retarget {
namespace {

using test::scene_error;
using ::testing::AllOf;
using ::testing::HasSubstr;
using ::testing::StartsWith;

constexpr float kDegree = std::numbers::pi_v<float> / 180.0f;

// A one-kind humanoid scene whose kind has the given extra fields.
std::string with_kind(const std::string& fields) {
  return R"({"characters": {"count": 2, "kinds": [{"skeleton": "humanoid", )" + fields + "}]}}";
}

TargetSpec target_of(const std::string& fields) {
  return parse_scene(with_kind(fields), "s.json").characters.kinds.front().target;
}

TEST(SceneTargets, TheDefaultIsTheScaledSurfaceClampedWithTheCurveStartPlaced) {
  const TargetSpec spec = target_of(R"("name": "h")");
  EXPECT_EQ(spec.kind, TargetKind::Scaled);
  EXPECT_EQ(spec.reach, ReachMode::Clamp);
  EXPECT_EQ(spec.placement, StartPlacement::CurveStart);
  EXPECT_EQ(spec.rows, 0);
  EXPECT_EQ(spec.columns, 0);
}

TEST(SceneTargets, NamesAndReachModes) {
  EXPECT_EQ(target_of(R"("target": "fit-reach")").reach, ReachMode::Fit);
  EXPECT_EQ(target_of(R"("target": "fit-reach")").kind, TargetKind::Scaled);
  EXPECT_EQ(target_of(R"("target": "fit-reach", "reach": "fit")").reach, ReachMode::Fit);
  EXPECT_EQ(target_of(R"("reach": "drop")").reach, ReachMode::Drop);
  EXPECT_EQ(target_of(R"("reach": "fit")").reach, ReachMode::Fit);
  EXPECT_EQ(target_of(R"("placement": "rest-effector")").placement, StartPlacement::RestEffector);
  EXPECT_EQ(target_of(R"("target": {"kind": "scaled", "cells": [3, 5]})").columns, 5);
}

TEST(SceneTargets, APlanePatchWithEveryField) {
  const TargetSpec spec = target_of(R"("target": {"kind": "plane", "frame": "world", "center": [1, 1.5, 2],
      "normal": [0, 0, -2], "up": [0, 1, 0.5], "size": [0.6, 0.4], "cells": [4, 6], "fit_margin": 0.1}, "reach": "fit")");
  EXPECT_EQ(spec.kind, TargetKind::Plane);
  EXPECT_EQ(spec.frame, TargetFrame::World);
  EXPECT_EQ(spec.plane.center, glm::vec3(1, 1.5f, 2));
  EXPECT_NEAR(spec.plane.normal.z, -1.0f, 1e-7f);  // normalised on reading
  EXPECT_EQ(spec.plane.size, glm::vec2(0.6f, 0.4f));
  EXPECT_EQ(spec.rows, 4);
  EXPECT_EQ(spec.columns, 6);
  EXPECT_FLOAT_EQ(spec.fit_margin, 0.1f);
}

TEST(SceneTargets, ASpherePatchInDegreesAboutTheChainRoot) {
  const TargetSpec spec = target_of(R"("target": {"kind": "sphere", "center": "chain_root", "radius_of_reach": 0.7,
      "pole": [0, 1, 0], "zero": [1, 0, 1], "longitude_deg": [-30, 45], "latitude_deg": [-10, 20]}, "reach": "fit")");
  EXPECT_EQ(spec.kind, TargetKind::Sphere);
  EXPECT_TRUE(spec.sphere.about_chain_root);
  EXPECT_FLOAT_EQ(spec.sphere.radius_of_reach, 0.7f);
  EXPECT_NEAR(spec.sphere.longitude.x, -30 * kDegree, 1e-6f);
  EXPECT_NEAR(spec.sphere.latitude.y, 20 * kDegree, 1e-6f);
  EXPECT_EQ(spec.reach, ReachMode::Fit);
  const TargetSpec metres = target_of(R"("target": {"kind": "sphere", "center": [0, 1.2, 0.8], "radius": 0.35})");
  EXPECT_FALSE(metres.sphere.about_chain_root);
  EXPECT_FLOAT_EQ(metres.sphere.radius, 0.35f);
}

TEST(SceneTargets, MistakesAreRefusedWithTheirPlaceAndField) {
  const auto error = [](const std::string& fields) { return scene_error(with_kind(fields)); };
  EXPECT_THAT(error(R"("target": "wall")"), AllOf(StartsWith("s.json:1:"), HasSubstr("characters.kinds[0].target: expected \"scaled\", \"fit-reach\"")));
  EXPECT_THAT(error(R"("target": {"kind": "cube"})"), HasSubstr("characters.kinds[0].target.kind: expected \"scaled\", \"plane\" or \"sphere\""));
  EXPECT_THAT(error(R"("target": {"kind": "plane", "radius": 1})"), HasSubstr("target.radius: does not apply to a target of kind \"plane\""));
  EXPECT_THAT(error(R"("target": {"kind": "sphere", "size": [1, 1], "radius": 1})"), HasSubstr("target.size: does not apply"));
  EXPECT_THAT(error(R"("target": {"kind": "plane", "size": [0, 1]})"), HasSubstr("target.size[0]: expected a positive number, got 0"));
  EXPECT_THAT(error(R"("target": {"kind": "plane", "normal": [0, 1, 0]})"), HasSubstr("target.normal: the normal is along the default up"));
  EXPECT_THAT(error(R"("target": {"kind": "plane", "up": [0, 0, 3]})"), HasSubstr("target.up: expected a direction not along the normal"));
  EXPECT_THAT(error(R"("target": {"kind": "plane", "normal": [0, 0, 0]})"), HasSubstr("target.normal: expected a non-zero direction"));
  EXPECT_THAT(error(R"("target": {"kind": "sphere"})"), HasSubstr("target: missing required field \"radius\""));
  EXPECT_THAT(error(R"("target": {"kind": "sphere", "radius": 1, "latitude_deg": [-90, 10]})"), HasSubstr("target.latitude_deg: expected [from, to] in degrees with -90 < from < to < 90"));
  EXPECT_THAT(error(R"("target": {"kind": "sphere", "radius": 1, "longitude_deg": [40, 30]})"), HasSubstr("target.longitude_deg: expected"));
  EXPECT_THAT(error(R"("target": {"kind": "sphere", "radius": 1, "radius_of_reach": 0.5})"), HasSubstr("give either \"radius\""));
  EXPECT_THAT(error(R"("target": {"kind": "sphere", "center": [0, 1, 0], "radius_of_reach": 0.5})"), HasSubstr("target.radius_of_reach: applies to a sphere about the chain root"));
  EXPECT_THAT(error(R"("target": {"kind": "sphere", "center": "chain_root", "radius_of_reach": 1.5})"), HasSubstr("target.radius_of_reach: expected a number in [0, 1]"));
  EXPECT_THAT(error(R"("target": {"kind": "sphere", "center": "chain_root", "frame": "world"})"), HasSubstr("\"chain_root\" is each character's own"));
  EXPECT_THAT(error(R"("target": {"kind": "scaled", "frame": "world"})"), HasSubstr("target.frame: a scaled target is in the chain's own frame"));
  EXPECT_THAT(error(R"("target": {"kind": "plane", "cells": [0, 4]})"), HasSubstr("target.cells[0]: expected a cell count in [1, 1024]"));
  EXPECT_THAT(error(R"("target": {"kind": "plane", "fit_margin": 0.5}, "reach": "fit")"), HasSubstr("target.fit_margin"));
  EXPECT_THAT(error(R"("target": {"kind": "plane", "fit_margin": 0.1})"), HasSubstr("target.fit_margin: applies with \"reach\": \"fit\" only"));
  EXPECT_THAT(error(R"("target": {"kind": "plane"}, "placement": "rest-effector")"), HasSubstr("characters.kinds[0].placement: places the start of a scaled target"));
  EXPECT_THAT(error(R"("target": "fit-reach", "reach": "clamp")"), HasSubstr("characters.kinds[0].reach: the target \"fit-reach\" fits the reach"));
  EXPECT_THAT(error(R"("reach": "hold")"), HasSubstr("characters.kinds[0].reach: expected \"clamp\", \"drop\" or \"fit\", got \"hold\""));
  EXPECT_THAT(error(R"("placement": "effector")"), HasSubstr("characters.kinds[0].placement: expected \"curve-start\" or \"rest-effector\""));
}

TEST(SceneTargets, TheCommandLineTakesTheSameTargetAsText) {
  EXPECT_EQ(parse_target_spec("scaled", "--target").kind, TargetKind::Scaled);
  EXPECT_EQ(parse_target_spec("fit-reach", "--target").reach, ReachMode::Fit);
  const TargetSpec plane = parse_target_spec(R"({"kind": "plane", "center": [0, 0.1, 0.4], "size": [0.5, 0.3]})", "--target");
  EXPECT_EQ(plane.kind, TargetKind::Plane);
  EXPECT_EQ(plane.plane.size, glm::vec2(0.5f, 0.3f));
  try {
    (void)parse_target_spec(R"({"kind": "plane", "size": [0.5]})", "--target");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), StartsWith("--target:1:"));
    EXPECT_THAT(e.what(), HasSubstr("size: expected [width, height] in metres"));
  }
  EXPECT_THROW((void)parse_target_spec("wall", "--target"), InputError);
}

}  // namespace
}  // namespace crowd::retarget
