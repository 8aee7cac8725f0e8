// The validation gate: a normal crowd frame is clean under validation + synchronization
// validation, and the gate is proven live twice: the same frame without its compute -> draw
// barrier is caught, and so is an object leaked past the device's destruction. If either
// negative test passes without a message, the gate every other GPU test relies on is dead.
#include <memory>

#include <gtest/gtest.h>

#ifdef __SANITIZE_ADDRESS__
#include <sanitizer/lsan_interface.h>
#endif

#include "engine/crowd_renderer.h"
#include "engine/vulkan_error.h"
#include "retarget/scene/crowd.h"
#include "tests/engine/gpu_test_support.h"

namespace {

using crowd::engine::ValidationLog;

TEST(ValidationGate, CrowdFrameIsClean) {
  auto log = std::make_shared<ValidationLog>();
  {
    auto context = crowd::test::validated_context(log);
    ASSERT_TRUE(context->validation_enabled());
    const auto scene = crowd::test::default_scene_with(40);
    const auto characters = crowd::retarget::generate_crowd(scene.characters, scene.seed);
    crowd::engine::CrowdRenderer renderer(*context, scene, characters, {160, 90});
    for (int frame = 0; frame < 3; ++frame) renderer.render_frame(frame);  // also catches cross-frame hazards
  }
  crowd::test::expect_validation_clean(*log);
}

TEST(ValidationGate, MissingComputeToDrawBarrierIsCaught) {
  auto log = std::make_shared<ValidationLog>();
  log->set_echo(false);
  {
    auto context = crowd::test::validated_context(log);
    const auto scene = crowd::test::default_scene_with(40);
    const auto characters = crowd::retarget::generate_crowd(scene.characters, scene.seed);
    crowd::engine::CrowdRendererOptions options;
    options.omit_compute_to_draw_barrier = true;
    crowd::engine::CrowdRenderer renderer(*context, scene, characters, {160, 90}, options);
    renderer.render_frame(0);
  }
  EXPECT_GT(log->errors(), 0u);
  EXPECT_TRUE(log->contains("SYNC-HAZARD-READ-AFTER-WRITE")) << "synchronization validation did not report the missing barrier";
}

TEST(ValidationGate, ObjectLeakedPastTheDeviceIsCaught) {
  auto log = std::make_shared<ValidationLog>();
  log->set_echo(false);
  {
    auto context = crowd::test::validated_context(log);
    VkFenceCreateInfo info{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
    VkFence leaked = VK_NULL_HANDLE;
#ifdef __SANITIZE_ADDRESS__
    __lsan_disable();  // the leak is this test's point; LeakSanitizer should not count it
#endif
    CROWD_VK(vkCreateFence(context->device(), &info, nullptr, &leaked));
#ifdef __SANITIZE_ADDRESS__
    __lsan_enable();
#endif
    EXPECT_EQ(log->count(), 0u);
  }  // the device is destroyed with the fence still alive
  EXPECT_GT(log->errors(), 0u) << "validation did not report a fence leaked past vkDestroyDevice";
}

}  // namespace
