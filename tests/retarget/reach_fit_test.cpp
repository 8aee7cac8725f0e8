// Fitting a target to the reach (retarget/method/reach_fit.h) and dropping unreachable targets
// (retarget/method/reach_drop.h), on characters whose proportions push the scaled curve out of reach.
#include "retarget/method/reach_fit.h"

#include <cmath>
#include <vector>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "retarget/method/character_retarget.h"
#include "retarget/method/curve_sampling.h"
#include "retarget/method/reach_drop.h"
#include "retarget/scene/scene.h"

namespace crowd::retarget {
namespace {

// The shipped hand wave: a closed 3D curve on arm2's 0.45 m reach sphere.
const VectorCurve& hand_wave() {
  static const VectorCurve curve = builtin_scene("default").motion.curve;
  return curve;
}

// arm2 with its own bone scales: (upper, fore).
Proportions arm_proportions(float upper, float fore) { return {{1.0f, upper, fore}}; }

// Every fit sample mapped and whether each lies inside the reach.
std::vector<glm::vec3> mapped_samples(const CharacterRetarget& c, const VectorCurve& curve) {
  std::vector<glm::vec3> points;
  for (const glm::vec3& p : fit_samples(curve)) points.push_back(map_point(c.mapping, p));
  return points;
}

int outside(const CharacterRetarget& c, const VectorCurve& curve) {
  int count = 0;
  for (const glm::vec3& p : mapped_samples(c, curve))
    if (!within_reach(p, c.reach)) ++count;
  return count;
}

CharacterRetarget arm(const VectorCurve& curve, Proportions proportions, ReachMode mode,
                      TargetSpec target = TargetSpec{}) {
  const Skeleton skeleton = builtin_skeleton("arm2").value();
  CharacterRetargetOptions options;
  options.target = target;
  options.target.reach = mode;
  return make_character_retarget(curve, skeleton, skeleton.chains.front(), proportions, options);
}

// The angle between two points seen from the chain root: a sphere keeps these under its fit.
float seen_angle(glm::vec3 a, glm::vec3 b) { return std::atan2(glm::length(glm::cross(a, b)), glm::dot(a, b)); }

TEST(ReachFit, ProportionsThatPushTheScaledCurveOutOfReachAreFittedIntoIt) {
  // A long upper arm over a short forearm (a hole in the middle of the reach), a child's short
  // arm, a giant's, and arm2 itself: after the fit nothing is outside, and the figure's angles
  // about the root are kept up to its one uniform scale (shape kept on the sphere).
  const VectorCurve& curve = hand_wave();
  const struct {
    const char* name;
    Proportions proportions;
  } arms[] = {{"long upper arm, short forearm", arm_proportions(2.2f, 0.35f)},
              {"short upper arm, long forearm", arm_proportions(0.4f, 1.9f)},
              {"child", arm_proportions(0.45f, 0.45f)},
              {"giant", arm_proportions(2.5f, 2.5f)},
              {"standard", arm_proportions(1.0f, 1.0f)}};
  for (const auto& a : arms) {
    SCOPED_TRACE(a.name);
    const CharacterRetarget scaled = arm(curve, a.proportions, ReachMode::Clamp);
    const CharacterRetarget fitted = arm(curve, a.proportions, ReachMode::Fit);
    EXPECT_EQ(outside(fitted, curve), 0);
    EXPECT_EQ(fitted.fit.outside_after, 0);
    EXPECT_EQ(fitted.fit.outside_before, outside(scaled, curve));
    const auto before = mapped_samples(scaled, curve), after = mapped_samples(fitted, curve);
    // arm2 turns freely at the shoulder (every direction in reach): only the radius changes.
    for (std::size_t i = 1; i < before.size(); i += 7)
      EXPECT_NEAR(seen_angle(after[i], after[0]), seen_angle(before[i], before[0]), 2e-4f) << i;
    // Every frame: no target clamped.
    std::vector<glm::vec3> joints(3);
    std::vector<glm::quat> local(3), global(3);
    for (int frame = 0; frame < 60; ++frame)
      EXPECT_FALSE(retarget_step(curve, fitted, float(frame) / 30.0f, joints, local, global).clamped) << frame;
  }
}

TEST(ReachFit, ACurveAlreadyInsideIsLeftAlone) {
  const VectorCurve& curve = hand_wave();
  const CharacterRetarget scaled = arm(curve, arm_proportions(1.0f, 1.0f), ReachMode::Clamp);
  TargetSpec target;
  target.fit_margin = 0.0f;
  const CharacterRetarget fitted = arm(curve, arm_proportions(1.0f, 1.0f), ReachMode::Fit, target);
  EXPECT_FALSE(fitted.fit.changed);
  EXPECT_EQ(fitted.fit.outside_before, 0);
  for (const glm::vec3& p : fit_samples(curve)) EXPECT_EQ(map_point(fitted.mapping, p), map_point(scaled.mapping, p));
}

// A closed square stroke in arm2's XY plane, 4 s a loop.
VectorCurve square_stroke() {
  VectorCurve curve;
  curve.dimension = 2;
  curve.closed = true;
  curve.period = 4.0f;
  curve.vertices = {{{0.30f, -0.10f, 0}, 0.0f, true, 0}, {{0.40f, -0.10f, 0}, 1.0f, true, 1},
                    {{0.40f, 0.05f, 0}, 2.0f, true, 2}, {{0.30f, 0.05f, 0}, 3.0f, true, 3}};
  curve.end = 3;
  curve.surface.origin = {0.35f, -0.025f, 0};
  curve.grid = {4, 4, -0.1f, 0.1f, -0.1f, 0.1f};
  curve.model = {"arm2", "arm", {0.30f, 0.25f}};
  return curve;
}

TEST(ReachFit, APlanePatchIsMovedAndShrunkOnItselfWithItsShapeKept) {
  // A 2D square stroke onto a wall patch too far and too big for arm2: the fit moves and resizes
  // it within its plane (the mapped points stay on the plane, distances scale by one factor).
  const VectorCurve curve = square_stroke();
  TargetSpec wall;
  wall.kind = TargetKind::Plane;
  wall.plane = {{0.9f, 1.7f, 0.3f}, {0, 0, 1}, {0, 1, 0}, {0.8f, 0.8f}};
  const CharacterRetarget scaled = arm(curve, arm_proportions(1.0f, 1.0f), ReachMode::Clamp, wall);
  const CharacterRetarget fitted = arm(curve, arm_proportions(1.0f, 1.0f), ReachMode::Fit, wall);
  EXPECT_GT(outside(scaled, curve), 0);
  EXPECT_EQ(outside(fitted, curve), 0);
  EXPECT_TRUE(fitted.fit.changed);
  EXPECT_LT(fitted.fit.scale, 1.0f);
  const auto before = mapped_samples(scaled, curve), after = mapped_samples(fitted, curve);
  const glm::vec3 normal(0, 0, 1);
  for (std::size_t i = 0; i < after.size(); ++i) {
    EXPECT_NEAR(glm::dot(after[i] - after[0], normal), 0.0f, 1e-5f);
    EXPECT_NEAR(glm::length(after[i] - after[0]), fitted.fit.scale * glm::length(before[i] - before[0]), 1e-5f);
  }
}

TEST(ReachFit, ATemplateFitScalesToEveryScaledCopyOfTheChain) {
  const VectorCurve& curve = hand_wave();
  const Skeleton skeleton = builtin_skeleton("arm2").value();
  CharacterRetargetOptions options;
  options.target.reach = ReachMode::Fit;
  for (const float upper : {0.3f, 2.4f}) {
    Skeleton shaped = skeleton;
    shaped.joints[1].rest_offset *= upper;  // the kind's own shape: a long or short upper arm
    const DriveTemplate shared = make_drive_template(curve, shaped, shaped.chains.front(), options);
    for (const float scale : {0.6f, 1.0f, 1.7f}) {
      CharacterRetargetOptions with = options;
      with.drive_template = &shared;
      const Proportions proportions = uniform_proportions(shaped, scale);
      const CharacterRetarget reused = make_character_retarget(curve, shaped, shaped.chains.front(), proportions, with);
      const CharacterRetarget own = make_character_retarget(curve, shaped, shaped.chains.front(), proportions, options);
      for (const glm::vec3& p : fit_samples(curve))
        EXPECT_LE(glm::length(map_point(reused.mapping, p) - map_point(own.mapping, p)), 2e-3f * scale)
            << upper << " " << scale;
      EXPECT_EQ(outside(reused, curve), 0);
    }
  }
}

// --- drop -----------------------------------------------------------------------------------

DropResult drop(const VectorCurve& curve, const CharacterRetarget& c, float time, PlaybackMode mode) {
  return drop_unreachable(curve, c.mapping, c.reach, time, mode,
                          map_point(c.mapping, sample_vector_curve(curve, time, mode)));
}

// An open stroke along +X through the middle of arm2's reach and out of it, 0.1 m/s.
VectorCurve outward_stroke() {
  VectorCurve curve;
  curve.dimension = 2;
  curve.vertices = {{{0.1f, 0.0f, 0}, 0.0f, false, 0}, {{0.4f, 0.0f, 0}, 3.0f, false, 1},
                    {{0.9f, 0.0f, 0}, 8.0f, false, 2}};
  curve.end = 2;
  curve.surface.origin = {0.5f, 0.0f, 0};
  curve.grid = {2, 4, -0.5f, 0.5f, -0.2f, 0.2f};
  curve.model = {"arm2", "arm", {0.30f, 0.25f}};
  return curve;
}

TEST(ReachDrop, AnUnreachableTargetHoldsWhereTheCurveLeftTheReach) {
  const VectorCurve curve = outward_stroke();
  const CharacterRetarget c = arm(curve, arm_proportions(1.0f, 1.0f), ReachMode::Drop);
  const float exit_time = 3.0f + 0.15f / 0.1f;  // x = 0.55, the arm's full reach, 1.5 s past the vertex at 0.4
  for (const PlaybackMode mode : {PlaybackMode::Clamp, PlaybackMode::PingPong, PlaybackMode::Loop}) {
    for (const float t : {exit_time + 0.01f, 6.0f, 7.99f}) {
      const DropResult r = drop(curve, c, t, mode);
      EXPECT_TRUE(r.dropped) << t;
      EXPECT_FALSE(r.clamped);
      EXPECT_NEAR(r.target.x, 0.55f, 1e-5f) << t;  // the crossing, to the bisection's precision
      EXPECT_NEAR(r.target.y, 0.0f, 1e-6f);
    }
    // Inside, nothing is dropped.
    const DropResult inside = drop(curve, c, 2.0f, mode);
    EXPECT_FALSE(inside.dropped);
    EXPECT_NEAR(inside.target.x, 0.3f, 1e-6f);
  }
  // A ping-pong's way back (time 8 … 16 plays 0.9 → 0.1): the last reachable point before the
  // turn was the exit on the way out; once back inside (local time 4 at time 12) it is the curve.
  EXPECT_NEAR(drop(curve, c, 9.0f, PlaybackMode::PingPong).target.x, 0.55f, 1e-5f);
  EXPECT_NEAR(drop(curve, c, 12.0f, PlaybackMode::PingPong).target.x, 0.5f, 1e-6f);
  // A loop jumps back to the start: held there until the curve leaves the reach again.
  EXPECT_NEAR(drop(curve, c, 8.0f + 1.0f, PlaybackMode::Loop).target.x, 0.2f, 1e-6f);
}

TEST(ReachDrop, ASegmentThatPassesThroughTheReachBetweenItsEndsIsFound) {
  // From (−1, 0.3) to (1, 0.3) in 1 s: both ends beyond arm2's 0.55 m, the middle within it.
  VectorCurve chord;
  chord.dimension = 2;
  chord.vertices = {{{-1.0f, 0.3f, 0}, 0.0f, false, 0}, {{1.0f, 0.3f, 0}, 1.0f, false, 1}};
  chord.end = 1;
  chord.surface.origin = {0.0f, 0.3f, 0};
  chord.grid = {2, 2, -1.1f, 1.1f, -0.2f, 0.2f};
  chord.model = {"arm2", "arm", {0.30f, 0.25f}};
  const CharacterRetarget c = arm(chord, arm_proportions(1.0f, 1.0f), ReachMode::Drop);
  // It leaves the 0.55 m shell at x = sqrt(0.55² − 0.3²) ≈ 0.461, at t ≈ 0.730.
  const float exit_x = std::sqrt(0.55f * 0.55f - 0.09f);
  for (const PlaybackMode mode : {PlaybackMode::Clamp, PlaybackMode::PingPong}) {
    const DropResult r = drop(chord, c, 0.9f, mode);
    EXPECT_TRUE(r.dropped);
    EXPECT_FALSE(r.clamped);
    EXPECT_NEAR(r.target.x, exit_x, 1e-5f);
    EXPECT_NEAR(r.target.y, 0.3f, 1e-6f);
  }
}

TEST(ReachDrop, ACurveNeverInReachIsClampedAndAClampedStartHasNothingBehindIt) {
  VectorCurve far = outward_stroke();
  for (auto& v : far.vertices) v.position.x += 1.0f;  // 1.1 … 1.9 m: never within 0.55
  far.surface.origin.x += 1.0f;
  const CharacterRetarget c = arm(far, arm_proportions(1.0f, 1.0f), ReachMode::Drop);
  const DropResult r = drop(far, c, 4.0f, PlaybackMode::PingPong);
  EXPECT_FALSE(r.dropped);
  EXPECT_TRUE(r.clamped);
  EXPECT_NEAR(glm::length(r.target), 0.55f, 1e-5f);
  // Through retarget_step the same, counted as clamped.
  std::vector<glm::vec3> joints(3);
  std::vector<glm::quat> local(3), global(3);
  const RetargetStep step = retarget_step(far, c, 4.0f, joints, local, global);
  EXPECT_EQ(step.reach, ReachOutcome::Clamped);
  EXPECT_TRUE(step.clamped);
}

TEST(ReachDrop, EveryTargetTheChainIsGivenIsReachable) {
  // The square's start on arm2's rest effector, at full extension: much of it lies beyond.
  const VectorCurve curve = square_stroke();
  TargetSpec literal;
  literal.placement = StartPlacement::RestEffector;
  for (const Proportions& proportions : {arm_proportions(1.0f, 1.0f), arm_proportions(2.2f, 0.35f)}) {
    const CharacterRetarget c = arm(curve, proportions, ReachMode::Drop, literal);
    std::vector<glm::vec3> joints(3);
    std::vector<glm::quat> local(3), global(3);
    int dropped = 0;
    for (int frame = 0; frame < 120; ++frame) {
      const RetargetStep step = retarget_step(curve, c, float(frame) / 30.0f, joints, local, global);
      EXPECT_TRUE(within_reach(step.target - c.chain_root, c.reach)) << frame;
      EXPECT_LE(step.ik.error, 1e-5f) << frame;
      dropped += step.reach == ReachOutcome::Dropped ? 1 : 0;
    }
    EXPECT_GT(dropped, 0);
  }
}

}  // namespace
}  // namespace crowd::retarget
