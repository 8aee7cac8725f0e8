// The reference programs `crowd bench --baselines` measures the product against, on the same
// device, crowd and camera, so each product figure reads as a ratio that survives a noisy,
// shared machine:
//   - bare compute kernels, each doing one stage's memory traffic and nothing else: rest-pose
//     forward kinematics (skeleton specialised into the kernel, positions in registers), the
//     analytic two-bone solve (3 joints and a target in, 3 joints and an error out per chain) and
//     the capsule write (a character's joints in, its bones' capsules out);
//   - a bare one-draw impostor renderer: the product's capsule shaders drawing 12 capsules per
//     character from a buffer filled once, in one draw: no compute, no ground, no shadows;
//   - a naive instanced mesh renderer: each character one instance of 12 hexagonal prisms
//     (144 triangles), shaded with the product's matte light.
// Every time is a median of GPU timestamps over `frames` repetitions.
#pragma once
#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include <glm/glm.hpp>

#include "engine/buffer.h"
#include "engine/context.h"
#include "engine/pipeline.h"
#include "engine/render_target.h"
#include "engine/unique_handle.h"
#include "retarget/scene/crowd.h"
#include "retarget/scene/scene.h"
#include "shaders/shared/gpu_types.h"

namespace crowd::engine {

struct BaselineTimes {
  double rest_pose_ms = 0.0;      // bare kernel over every character
  double two_bone_ms = 0.0;       // over every driven chain (the product's drive count)
  double capsule_write_ms = 0.0;  // joints - 1 capsules per character
  double impostor_draw_ms = 0.0;  // render pass + copy to the host, as the product's render time
  double mesh_draw_ms = 0.0;
};

class BenchBaselines {
 public:
  static constexpr std::uint32_t kCapsulesPerCharacter = 12;

  // The crowd's characters (positions and headings) and its first kind's skeleton; `chains`
  // two-bone chains for the solve (the product's drive count).
  BenchBaselines(const Context& context, const retarget::Scene& scene, std::span<const retarget::Character> characters,
                 std::uint32_t chains, VkExtent2D extent);
  ~BenchBaselines();
  BenchBaselines(const BenchBaselines&) = delete;
  BenchBaselines& operator=(const BenchBaselines&) = delete;

  // Every reference, kernels then draws. A time stays 0 where the reference was not run (a kernel
  // whose buffers exceed the device's bound storage range, or a kind of more than 32 joints).
  BaselineTimes measure(int frames);
  // The two halves: after measure_kernels the kernels' output can be read (read_kernel_*);
  // measure_draws then overwrites the capsule kernel's output with the draws' stick figures.
  void measure_kernels(BaselineTimes& times, int frames);
  void measure_draws(BaselineTimes& times, int frames);
  // The image of the last draw measured (the naive mesh): for tests.
  const RenderTarget& target() const { return *target_; }
  // What the rest-pose kernel wrote (world joint positions, w = 1) and the capsule kernel wrote,
  // after measure_kernels(): for the tests that check the bare kernels do the work they are
  // timed for.
  std::vector<glm::vec4> read_kernel_joints() const;
  std::vector<gpu::CapsuleInstance> read_kernel_capsules() const;
  // Joints per character of the rest-pose and capsule kernels; 0 when the kind has more than the
  // kernel's 32 (those two kernels are then not run).
  std::uint32_t kernel_joints() const { return joints_; }

 private:
  struct Kernel;
  double time_dispatch(const Kernel& kernel, std::uint32_t elements, int frames);
  double time_draw(bool impostors, int frames);
  template <typename T>
  std::vector<T> read(const Buffer& buffer, std::size_t count) const;

  const Context& context_;
  std::uint32_t characters_;
  std::uint32_t chains_;
  std::uint32_t joints_;
  std::unique_ptr<RenderTarget> target_;
  glm::vec4 background_{0.0f};
  Buffer roots_, scales_, offsets_, joints_buffer_, parents_, chain_buffer_, solved_;
  // The capsule kernel's output, and the draws' input (the stick figures, uploaded after the
  // kernels ran): one buffer, so a million characters fit beside nothing else.
  Buffer capsules_;
  std::vector<gpu::CapsuleInstance> stick_figures_;
  Buffer frame_buffer_, draw_args_, index_buffer_;
  std::vector<std::unique_ptr<Kernel>> kernels_;  // rest pose, two-bone, capsule write; null: not run
  UniqueHandle<VkDescriptorSetLayout> draw_set_layout_;
  UniqueHandle<VkPipelineLayout> draw_layout_;
  OwnedDescriptorSet draw_set_;
  UniqueHandle<VkPipeline> impostor_pipeline_, mesh_pipeline_;
};

}  // namespace crowd::engine
