// Two crowd frames in flight, as the viewer runs them (CrowdRenderer::record_frame into one of
// two command buffers, each with its fence and readback slot): frame n + 1 is recorded and
// submitted before frame n's fence is waited for, so nothing but the barriers in the command
// stream orders frame n + 1's writes (uniforms, draw arguments, the compute pass's buffers, the
// target, its readback slot) after frame n's reads of them. Each slot's statistics must be its
// own frame's: the same numbers render_frame gives for that frame alone.
//
// Synchronization validation must find no hazard. The validation layers here (1.3.239) do not
// report hazards between two submissions (without the barrier against the previous frame's
// reads, the two-submission test still passes), so the second test records both frames into one
// command buffer, where the layer checks every access against every earlier one: the GPU may
// overlap them as freely as two frames in flight, and the missing barrier shows as
// SYNC-HAZARD-WRITE-AFTER-READ on the frame uniforms and the draw arguments.
#include <array>
#include <memory>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "engine/commands.h"
#include "engine/crowd_renderer.h"
#include "retarget/scene/crowd.h"
#include "retarget/method/crowd_motion.h"
#include "retarget/scene/scene.h"
#include "tests/engine/gpu_test_support.h"

namespace {

using crowd::engine::FrameResult;

constexpr int kFrames = 8;

// The frame statistics that depend on the frame's time alone (timings do not).
void expect_same_frame(const FrameResult& in_flight, const FrameResult& alone, int frame) {
  EXPECT_EQ(in_flight.drives, alone.drives) << "frame " << frame;
  EXPECT_EQ(in_flight.visible_characters, alone.visible_characters) << "frame " << frame;
  EXPECT_EQ(in_flight.capsules_drawn, alone.capsules_drawn) << "frame " << frame;
  EXPECT_EQ(in_flight.mean_error, alone.mean_error) << "frame " << frame;
  EXPECT_EQ(in_flight.max_error, alone.max_error) << "frame " << frame;
  EXPECT_EQ(in_flight.clamped_fraction, alone.clamped_fraction) << "frame " << frame;
  EXPECT_EQ(in_flight.missed, alone.missed) << "frame " << frame;
}

// A wall a little too far for the smaller characters: effector errors and clamped fractions
// change from frame to frame, so a slot holding another frame's numbers would show.
crowd::retarget::Scene wall_scene() {
  return crowd::retarget::parse_scene(R"({"seed": 3, "characters": {"count": 60, "kinds": [
      {"skeleton": "humanoid", "chain": "left_arm", "mirror_chain": "right_arm",
       "target": {"kind": "plane", "center": [0.2, 1.45, 0.42], "size": [0.5, 0.4]}}],
      "scale": {"min": 0.6, "max": 1.4}, "layout": {"kind": "grid", "spacing": 1.3}},
    "motion": {"curve": "curves/house_stroke.json", "phase_s": {"min": 0, "max": 3}},
    "camera": {"position": [0, 6, 14], "target": [0, 1, 0]}})",
                                      "builtin:frames_in_flight.json");
}

TEST(FramesInFlight, TwoFramesInFlightHaveNoSynchronizationHazard) {
  auto log = std::make_shared<crowd::engine::ValidationLog>();
  {
    auto context = crowd::test::validated_context(log);
    ASSERT_TRUE(context->validation_enabled());
    const auto scene = wall_scene();
    const auto characters = crowd::retarget::generate_crowd(scene.characters, scene.seed, scene.motion);
    crowd::engine::CrowdRenderer renderer(*context, scene, characters, {160, 90});
    constexpr auto kSlots = crowd::engine::CrowdRenderer::kFrameSlots;
    static_assert(kSlots == 2, "the test keeps two frames in flight");
    std::vector<std::unique_ptr<crowd::engine::CommandRecorder>> recorders;
    std::vector<std::unique_ptr<crowd::engine::Fence>> fences;
    for (std::uint32_t s = 0; s < kSlots; ++s) {
      recorders.push_back(std::make_unique<crowd::engine::CommandRecorder>(*context, "test.in_flight." + std::to_string(s)));
      fences.push_back(std::make_unique<crowd::engine::Fence>(*context, true, "test.in_flight.fence." + std::to_string(s)));
    }
    std::array<int, kSlots> frame_in_slot{-1, -1};
    std::vector<FrameResult> in_flight(kFrames);
    for (int frame = 0; frame < kFrames + static_cast<int>(kSlots); ++frame) {
      // Frame `frame` reuses the slot of frame − 2: only that frame's fence is waited for, while
      // frame − 1 is still submitted and unwaited.
      const std::uint32_t slot = static_cast<std::uint32_t>(frame) % kSlots;
      fences[slot]->wait();
      if (frame_in_slot[slot] >= 0) in_flight[static_cast<std::size_t>(frame_in_slot[slot])] = renderer.slot_result(slot);
      frame_in_slot[slot] = -1;
      if (frame >= kFrames) continue;
      fences[slot]->reset();
      VkCommandBuffer cmd = recorders[slot]->begin();
      renderer.record_frame(cmd, crowd::retarget::frame_seconds(scene.render, frame * 5), slot);
      recorders[slot]->submit(fences[slot]->get());
      frame_in_slot[slot] = frame;
    }
    context->wait_idle();
    ASSERT_EQ(log->count(), 0u) << "hazards with two frames in flight (messages above)";
    int changes = 0;  // a mixed-up slot shows only if frames differ
    for (int frame = 1; frame < kFrames; ++frame)
      changes += in_flight[static_cast<std::size_t>(frame)].mean_error != in_flight[static_cast<std::size_t>(frame - 1)].mean_error;
    EXPECT_GE(changes, kFrames / 2);
    for (int frame = 0; frame < kFrames; ++frame) {
      const FrameResult alone = renderer.render_frame(frame * 5);
      EXPECT_GT(alone.drives, 0u);
      EXPECT_GT(alone.visible_characters, 0u);
      expect_same_frame(in_flight[static_cast<std::size_t>(frame)], alone, frame);
    }
  }
  crowd::test::expect_validation_clean(*log);
}

TEST(FramesInFlight, TwoFramesInOneCommandBufferHaveNoSynchronizationHazard) {
  auto log = std::make_shared<crowd::engine::ValidationLog>();
  {
    auto context = crowd::test::validated_context(log);
    const auto scene = wall_scene();
    const auto characters = crowd::retarget::generate_crowd(scene.characters, scene.seed, scene.motion);
    crowd::engine::CrowdRenderer renderer(*context, scene, characters, {160, 90});
    crowd::engine::CommandRecorder recorder(*context, "test.two_frames");
    crowd::engine::Fence fence(*context, false, "test.two_frames.fence");
    VkCommandBuffer cmd = recorder.begin();
    renderer.record_frame(cmd, crowd::retarget::frame_seconds(scene.render, 0), 0);
    renderer.record_frame(cmd, crowd::retarget::frame_seconds(scene.render, 5), 1);
    recorder.submit(fence.get());
    fence.wait_and_reset();
    const FrameResult first = renderer.slot_result(0), second = renderer.slot_result(1);
    EXPECT_EQ(log->count(), 0u) << "hazards between two frames in one command buffer (messages above)";
    expect_same_frame(first, renderer.render_frame(0), 0);
    expect_same_frame(second, renderer.render_frame(5), 5);
  }
  crowd::test::expect_validation_clean(*log);
}

}  // namespace
