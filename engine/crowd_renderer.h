// The crowd frame on the GPU, in one command buffer and one submit:
//
//   update args → [transfer→compute] → crowd_pose.comp (retarget, solve, pose, cull, LOD,
//   capsules, mesh instances, stats) → [compute→indirect/vertex/copy] → ground + contact shadows
//   and skinned meshes of near glTF characters (engine/skinned_meshes.h) + one indexed indirect
//   draw of every visible capsule + overlay lines → copy colour, draw args and stats to the host
//
// Bones are ray-cast capsule impostors: 4 vertices (one camera-facing quad) per bone, because
// lavapipe's vertex stage is single-threaded (LAVAPIPE.md). The per-character arrays live in
// buffers reached by device address, so the crowd is bounded by memory, not by one binding.
#pragma once
#include <array>
#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include <glm/gtc/quaternion.hpp>
#include <vulkan/vulkan.h>

#include "engine/buffer.h"
#include "engine/context.h"
#include "engine/pipeline.h"
#include "engine/crowd_gpu_data.h"
#include "engine/render_target.h"
#include "engine/timestamps.h"
#include "engine/unique_handle.h"
#include "retarget/scene/crowd.h"
#include "retarget/method/crowd_motion.h"
#include "retarget/scene/scene.h"
#include "shaders/shared/gpu_types.h"

namespace crowd::engine {

struct CrowdRendererOptions {
  // Test hook: records the frame without the compute → draw barrier, so that a test can prove
  // synchronization validation catches the hazard. Never set outside tests.
  bool omit_compute_to_draw_barrier = false;
};

// Where time_compute stops the compute pass (FrameUniforms::counts.z).
enum ComputeStage : std::uint32_t {
  kStageRestPose = CROWD_STAGE_REST_POSE,  // load the character, pose its rest skeleton
  kStageMapping = CROWD_STAGE_MAPPING,     // + sample the curve, grid-map it, clamp to reach
  kStageIk = CROWD_STAGE_IK,               // + solve the chains
  kStageFull = CROWD_STAGE_FULL,           // + forward kinematics, culling, level of detail, bone instances
};

struct FrameResult {
  double compute_ms = 0.0;  // GPU time of the compute pass (timestamps)
  double render_ms = 0.0;   // GPU time of the draw pass
  std::uint32_t visible_characters = 0;
  std::uint32_t coarse_characters = 0;  // of those, drawn at the coarse level of detail
  std::uint32_t distant_characters = 0; // of those, drawn as one capsule (the distant level)
  std::uint32_t capsules_drawn = 0;
  std::uint32_t skinned_characters = 0; // of the visible, drawn as their skinned mesh (near level)
  std::uint64_t triangles = 0;          // drawn by the capsules (two per impostor) and the meshes
  std::uint64_t drives = 0;             // chains solved this frame
  double mean_error = 0.0;              // effector to target (m), over every solved chain
  double max_error = 0.0;
  double clamped_fraction = 0.0;        // of targets the reach clamp moved
  double dropped_fraction = 0.0;        // of targets dropped for the last reachable one (reach "drop")
  std::uint64_t missed = 0;             // chains whose effector ended farther than the scene's
                                        // tolerance from its target
  // Characters whose joints, targets or errors came out NaN or infinite, and the first of them
  // (-1: none). Bounded inputs never produce one; a frame that does is not to be trusted.
  std::uint64_t non_finite_characters = 0;
  std::int64_t first_non_finite = -1;
};

class CrowdRenderer {
 public:
  // Packs and uploads the crowd once. Throws retarget::InputError when the crowd is too large
  // for this device's memory or limits, or a kind exceeds the GPU crowd's limits.
  CrowdRenderer(Context& context, const retarget::Scene& scene, std::span<const retarget::Character> characters,
                VkExtent2D extent, CrowdRendererOptions options = {});
  ~CrowdRenderer();

  // Renders frame `frame_index` (scene time frame_index / fps) into the offscreen target, waits
  // for it and returns its timings and statistics.
  FrameResult render_frame(int frame_index);
  const RenderTarget& target() const { return *target_; }

  // For a frame loop with frames in flight (the viewer): records the frame at scene time
  // `seconds` into `cmd` without submitting it, leaving the target's colour in
  // TRANSFER_SRC_OPTIMAL for the caller to blit. Its statistics and timings go to readback slot
  // `slot` (< kFrameSlots), so a slot still in flight is never overwritten; read them with
  // slot_result(slot) once that submission's fence has signalled. Every device buffer the frames
  // share is ordered on the GPU by barriers (uniforms are written in the command stream).
  static constexpr std::uint32_t kFrameSlots = 2;
  void record_frame(VkCommandBuffer cmd, float seconds, std::uint32_t slot);
  FrameResult slot_result(std::uint32_t slot);

  // The camera the next frames use (initially the scene's).
  void set_camera(const retarget::CameraSpec& camera) { camera_ = camera; }
  const retarget::CameraSpec& camera() const { return camera_; }
  // A new offscreen target of `extent`; waits for the device first.
  void resize(VkExtent2D extent);
  // Rebuilds the overlay lines for a new selection (`overlays`) of these characters (the ones
  // this renderer was made with, as the caller holds them); waits for the device first.
  void rebuild_overlays(const retarget::OverlaySpec& overlays, std::span<const retarget::Character> characters);

  const CrowdGpuData& data() const { return data_; }
  const retarget::CrowdMotion& motion() const { return motion_; }
  std::uint32_t max_capsules_per_character() const { return max_bones_; }
  // Bytes of every buffer this renderer allocated on the device (the crowd's GPU memory).
  std::uint64_t device_bytes() const;

  // The compute pass alone, stopped after `stage` (ComputeStage), for `crowd bench`'s per-pass
  // times: submits it, waits, and returns its GPU time (ms). Draws nothing; a later
  // render_frame is unaffected.
  double time_compute(int frame_index, std::uint32_t stage);

  // World positions of every character's joints after the last frame: character c's joints
  // start at data().characters[c].first_joint. Copies through a readback buffer and waits.
  std::vector<glm::vec3> read_joint_positions() const;
  // Every joint's rotation from rest (character frame) after the last frame, where the compute
  // pass turns joints: kinds with a skinned mesh or with joints hanging off a chain (KindGpu::
  // flags); empty when no kind needs rotations. Indexed like read_joint_positions.
  std::vector<glm::quat> read_joint_rotations() const;
  // Every drive's target, error and status after the last frame (data().characters[c].first_drive).
  std::vector<gpu::DriveResultGpu> read_drive_results() const;
  // Drives first … first + count − 1 only (one character's, for the viewer's picked character).
  std::vector<gpu::DriveResultGpu> read_drive_results(std::uint64_t first, std::uint64_t count) const;

 private:
  // Whether any kind has joints the compute pass turns (a skinned mesh, joints off a chain).
  bool tracks_rotations() const;
  void create_buffers();
  void create_pipelines();
  void create_descriptors();
  void write_frame_uniforms(float seconds, std::uint32_t stage = kStageFull);
  void record(VkCommandBuffer cmd, std::uint32_t slot, bool copy_to_host);
  void record_compute(VkCommandBuffer cmd);
  template <typename T>
  std::vector<T> read_back(const Buffer& buffer, Buffer& readback, std::uint64_t first, std::uint64_t count,
                           const char* name) const;

  Context& context_;
  retarget::Scene scene_;  // a copy: the caller may change or drop its own (motion_ points into it)
  CrowdRendererOptions options_;
  retarget::CrowdMotion motion_;
  CrowdGpuData data_;
  std::uint32_t character_count_ = 0;
  std::uint32_t group_count_ = 0;
  std::uint32_t partial_count_ = 0;  // statistics partials: one per subgroup
  std::uint32_t max_bones_ = 0;
  gpu::FrameUniforms uniforms_{};

  std::unique_ptr<RenderTarget> target_;
  // Every device buffer of the crowd frame, created and named in create_buffers(), bound in
  // create_descriptors() and write_frame_uniforms() (addresses), counted by device_bytes().
  struct Buffers {
    Buffer frame;            // FrameUniforms, written in the command stream
    Buffer motion;           // MotionUniforms
    Buffer skeleton;         // SkeletonJoint per kind joint
    Buffer kinds;            // KindGpu
    Buffer chain_joints;     // the driven chains' joint indices
    Buffer curve;            // the ONE stored curve's vertices
    Buffer characters;       // CharacterGpu
    Buffer bone_scales;      // float per character joint
    Buffer drives;           // DriveGpu per driven chain
    Buffer joints_world;     // vec4 per character joint
    Buffer joint_rotations;  // scratch of the compute pass, for kinds that need rotations
    Buffer drive_results;    // DriveResultGpu per driven chain
    Buffer capsules;         // CapsuleInstance per bone drawn
    Buffer indices;          // one chunk of capsule quads
    Buffer draw_args;        // DrawArgs and the pass's counters
    Buffer stats;            // StatsPartial per subgroup
    std::array<const Buffer*, 16> all() const {
      return {&frame, &motion, &skeleton, &kinds, &chain_joints, &curve, &characters, &bone_scales, &drives,
              &joints_world, &joint_rotations, &drive_results, &capsules, &indices, &draw_args, &stats};
    }
  } buffers_;
  struct Slot {
    Buffer draw_args_readback;
    Buffer stats_readback;
    std::unique_ptr<Timestamps> timestamps;
  };
  std::array<Slot, kFrameSlots> slots_;
  retarget::CameraSpec camera_;
  // Host copies for read_joint_positions and read_drive_results, made at the first call and kept:
  // `crowd render --dump-poses` reads both every frame.
  mutable Buffer joints_readback_;
  mutable Buffer drive_results_readback_;
  mutable Buffer rotations_readback_;
  std::unique_ptr<class OverlayLines> overlays_;
  std::unique_ptr<class SkinnedMeshes> meshes_;

  UniqueHandle<VkDescriptorSetLayout> set_layout_;
  UniqueHandle<VkPipelineLayout> pipeline_layout_;
  OwnedDescriptorSet descriptors_;
  VkDescriptorSet descriptor_set_ = VK_NULL_HANDLE;  // descriptors_.get()
  UniqueHandle<VkPipeline> pose_pipeline_;
  UniqueHandle<VkPipeline> ground_pipeline_;
  UniqueHandle<VkPipeline> capsule_pipeline_;

  std::unique_ptr<class CommandRecorder> recorder_;
  std::unique_ptr<class Fence> fence_;
};

}  // namespace crowd::engine
