// Playback of the stored curve: captured speed kept, loop / ping-pong / clamp, closed wrap.
#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "retarget/method/curve_sampling.h"
#include "retarget/scene/input_error.h"

namespace {

using namespace crowd::retarget;

// An L: (0,0) at t=1, (2,0) at t=2, (2,1) at t=4 (the second leg is slower).
VectorCurve l_curve(bool closed) {
  VectorCurve curve;
  curve.closed = closed;
  curve.vertices = {{{0, 0, 0}, 1.0f, true, 0}, {{2, 0, 0}, 2.0f, true, 1}, {{2, 1, 0}, 4.0f, true, 2}};
  curve.period = closed ? 5.0f : 0.0f;  // closed: the way back takes 2 s
  return curve;
}

void expect_at(const VectorCurve& curve, float time, PlaybackMode mode, glm::vec3 expected) {
  const glm::vec3 p = sample_vector_curve(curve, time, mode);
  EXPECT_NEAR(p.x, expected.x, 1e-5f) << "t=" << time;
  EXPECT_NEAR(p.y, expected.y, 1e-5f) << "t=" << time;
  EXPECT_NEAR(p.z, expected.z, 1e-5f) << "t=" << time;
}

TEST(CurveSampling, KeepsTheCapturedSpeed) {
  const auto curve = l_curve(false);
  EXPECT_FLOAT_EQ(playback_length(curve), 3.0f);
  expect_at(curve, 0.0f, PlaybackMode::Loop, {0, 0, 0});
  expect_at(curve, 0.5f, PlaybackMode::Loop, {1, 0, 0});   // first leg: 2 m in 1 s
  expect_at(curve, 1.0f, PlaybackMode::Loop, {2, 0, 0});
  expect_at(curve, 2.0f, PlaybackMode::Loop, {2, 0.5f, 0}); // second leg: 1 m in 2 s
}

TEST(CurveSampling, LoopPingPongAndClampOfAnOpenCurve) {
  const auto curve = l_curve(false);
  expect_at(curve, 3.5f, PlaybackMode::Loop, {1, 0, 0});
  expect_at(curve, -2.5f, PlaybackMode::Loop, {1, 0, 0});
  expect_at(curve, 4.0f, PlaybackMode::PingPong, {2, 0.5f, 0});  // 1 s back from the end
  expect_at(curve, 5.5f, PlaybackMode::PingPong, {1, 0, 0});
  expect_at(curve, 6.5f, PlaybackMode::PingPong, {1, 0, 0});      // forward again
  expect_at(curve, 10.0f, PlaybackMode::Clamp, {2, 1, 0});
  expect_at(curve, -1.0f, PlaybackMode::Clamp, {0, 0, 0});
}

TEST(CurveSampling, ClosedCurveWrapsThroughItsLastSegment) {
  const auto curve = l_curve(true);
  EXPECT_FLOAT_EQ(playback_length(curve), 5.0f);
  expect_at(curve, 4.0f, PlaybackMode::Loop, {1, 0.5f, 0});  // halfway back from (2,1) to (0,0)
  expect_at(curve, 5.0f, PlaybackMode::Loop, {0, 0, 0});
  expect_at(curve, 5.5f, PlaybackMode::Loop, {1, 0, 0});
}

TEST(CurveSampling, DegenerateCurvesAndTimesNeverGiveNaN) {
  VectorCurve one;
  one.vertices = {{{1, 2, 3}, 0.0f, false, 0}};
  expect_at(one, 7.0f, PlaybackMode::Loop, {1, 2, 3});
  const auto curve = l_curve(false);
  const float inf = std::numeric_limits<float>::infinity();
  for (float t : {inf, -inf, std::numeric_limits<float>::quiet_NaN(), 1e30f, -1e30f}) {
    const glm::vec3 p = sample_vector_curve(curve, t, PlaybackMode::PingPong);
    EXPECT_TRUE(std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z)) << t;
  }
  EXPECT_EQ(sample_vector_curve(VectorCurve{}, 1.0f), glm::vec3(0.0f));
}

TEST(CurveSampling, ParsesModesByName) {
  EXPECT_EQ(parse_playback_mode("ping-pong", "motion.loop"), PlaybackMode::PingPong);
  EXPECT_EQ(to_string(PlaybackMode::Clamp), "clamp");
  EXPECT_THROW(parse_playback_mode("bounce", "motion.loop"), InputError);
}

}  // namespace
