// The viewer's parts that hold state between frames, without a window: the playback clock under
// a fixed step, frame timing's left-out first frames and ring, the picked character's statistics,
// and the HUD's parameters taken from a scene.
#include <gtest/gtest.h>

#include "engine/viewer/frame_timing.h"
#include "engine/viewer/hud_parameters.h"
#include "engine/viewer/picked_character.h"
#include "engine/viewer/playback_clock.h"
#include "retarget/scene/scene.h"

namespace crowd::engine::viewer {
namespace {

TEST(PlaybackClock, AFixedStepAdvancesOneFrameAFrameAtTheSpeedUnlessPaused) {
  PlaybackClock clock(30.0f, true);
  EXPECT_EQ(clock.scene_time(), 0.0);
  clock.tick();
  clock.advance();
  EXPECT_DOUBLE_EQ(clock.scene_time(), 1.0 / 30.0);
  EXPECT_EQ(clock.frame_index(), 1);
  clock.faster();  // 1.25×
  clock.tick();
  clock.advance();
  EXPECT_DOUBLE_EQ(clock.scene_time(), 1.0 / 30.0 + 1.25 / 30.0);
  clock.toggle_pause();
  clock.tick();
  clock.advance();
  EXPECT_DOUBLE_EQ(clock.scene_time(), 2.25 / 30.0);
  EXPECT_FLOAT_EQ(clock.wall_seconds(60), 2.0f);  // a recording's times follow presented frames
}

TEST(PlaybackClock, StepsAndSeeksPauseAndNeverGoBeforeZero) {
  PlaybackClock clock(30.0f, true);
  clock.step(10.0f);
  EXPECT_TRUE(clock.paused());
  EXPECT_EQ(clock.frame_index(), 10);
  clock.step(-25.0f);
  EXPECT_EQ(clock.scene_time(), 0.0);
  clock.paused() = false;
  clock.seek(-3.0);
  EXPECT_EQ(clock.scene_time(), 0.0);
  EXPECT_TRUE(clock.paused());
  for (int i = 0; i < 40; ++i) clock.faster();
  EXPECT_FLOAT_EQ(clock.speed(), 8.0f);
  for (int i = 0; i < 80; ++i) clock.slower();
  EXPECT_FLOAT_EQ(clock.speed(), 0.05f);
}

TEST(FrameTiming, LeavesOutTheFirstFramesAndKeepsTheLastOnesInARing) {
  FrameTiming timing;
  FrameResult gpu;
  gpu.compute_ms = 2.0;
  gpu.render_ms = 3.0;
  for (int presented = 0; presented < FrameTiming::kUntimedFrames; ++presented) timing.add(100.0, &gpu, presented);
  EXPECT_EQ(timing.timed_frames(), 0);
  EXPECT_EQ(timing.mean_wall_ms(), 0.0);
  timing.add(10.0, &gpu, FrameTiming::kUntimedFrames);
  timing.add(20.0, nullptr, FrameTiming::kUntimedFrames + 1);  // no readback yet: wall time only
  EXPECT_EQ(timing.timed_frames(), 1);
  EXPECT_DOUBLE_EQ(timing.mean_wall_ms(), 10.0);
  EXPECT_DOUBLE_EQ(timing.mean_compute_ms(), 2.0);
  EXPECT_DOUBLE_EQ(timing.last().render_ms, 3.0);
  EXPECT_EQ(timing.history_next(), static_cast<std::size_t>(FrameTiming::kUntimedFrames + 2));
  EXPECT_FLOAT_EQ(timing.history()[FrameTiming::kUntimedFrames + 1], 20.0f);
  for (int i = 0; i < 120; ++i) timing.add(5.0, nullptr, 100 + i);
  EXPECT_EQ(timing.history_next(), static_cast<std::size_t>(FrameTiming::kUntimedFrames + 2));
}

TEST(PickedCharacter, StatisticsStartFromZeroAtEveryPick) {
  PickedCharacter picked;
  EXPECT_FALSE(picked.index().has_value());
  picked.pick(7, {0.5f, 0.75f});
  gpu::DriveResultGpu a{}, b{};
  a.error = 0.01f;
  b.error = 0.03f;
  b.clamped = 1;
  const gpu::DriveResultGpu results[] = {a, b};
  picked.sample(results);
  EXPECT_EQ(picked.samples(), 2);
  EXPECT_NEAR(picked.mean_error(), 0.02, 1e-9);
  EXPECT_NEAR(picked.max_error(), 0.03, 1e-9);
  EXPECT_DOUBLE_EQ(picked.clamped_fraction(), 0.5);
  ASSERT_EQ(picked.ratios().size(), 2u);
  picked.pick(3);
  EXPECT_EQ(*picked.index(), 3);
  EXPECT_EQ(picked.samples(), 0);
  EXPECT_EQ(picked.max_error(), 0.0);
  EXPECT_TRUE(picked.ratios().empty());
}

TEST(HudParameters, TakeTheScenesVectorizationAndOverlays) {
  const retarget::Scene scene = retarget::builtin_scene("default");
  const HudParameters p = HudParameters::from_scene(scene);
  EXPECT_EQ(p.k, scene.motion.curve.parameters.k > 0 ? scene.motion.curve.parameters.k : 3);
  const auto options = p.vectorize_options();
  EXPECT_EQ(options.vectorize.chord_ratio.k, p.k);
  EXPECT_EQ(options.vectorize.chord_ratio.threshold, p.threshold);
  EXPECT_EQ(options.vectorize.distance, p.distance);
  retarget::Scene with_overlays = scene;
  with_overlays.overlays.characters = {0};
  with_overlays.overlays.reach_spheres = true;
  with_overlays.overlays.stored_curve = false;
  const HudParameters q = HudParameters::from_scene(with_overlays);
  EXPECT_TRUE(q.show_reach);
  EXPECT_FALSE(q.show_stored);
}

}  // namespace
}  // namespace crowd::engine::viewer
