// The skinned meshes of a scene's glTF kinds on the GPU (assets/gltf_character.h), and their two
// draws per kind: the characters' contact shadows on the ground, then the meshes themselves.
//
// The compute pass (shaders/crowd_pose.comp) lists every visible character at the near level of
// detail of a kind that has a mesh in that kind's range of the instance array and counts it in
// the kind's MeshDrawArgs; such a character draws no capsules. Coarse and distant characters of
// the same kind stay capsule impostors (the level of detail), so a crowd of thousands skins only
// the few that are near. The vertex shader (shaders/mesh.vert) skins each vertex from the
// joints the compute pass posed: positions and rotations from rest, the rotations tracked for
// every joint of a mesh kind.
#pragma once
#include <array>
#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include <vulkan/vulkan.h>

#include "engine/buffer.h"
#include "engine/context.h"
#include "engine/image.h"
#include "engine/unique_handle.h"
#include "retarget/scene/crowd.h"
#include "retarget/scene/scene.h"
#include "shaders/shared/gpu_types.h"

namespace crowd::engine {

// Whether a kind draws a skinned mesh at the near level of detail: its skeleton came from a glTF
// character with a mesh.
bool has_skinned_mesh(const retarget::KindSpec& kind);

class SkinnedMeshes {
 public:
  static constexpr std::uint32_t kFrameSlots = 2;  // as CrowdRenderer's

  // Uploads every mesh kind's vertices, triangles, texture and joint table. `crowd_set_layout`
  // is set 0 of the crowd frame; the meshes add a set 1 (their texture). Mesh kinds are numbered
  // in kind order, as pack_crowd numbers KindGpu::mesh.
  SkinnedMeshes(const Context& context, const retarget::Scene& scene, std::span<const retarget::Character> characters,
                std::span<const gpu::SkeletonJoint> skeleton_table, VkDescriptorSetLayout crowd_set_layout);
  ~SkinnedMeshes();
  SkinnedMeshes(const SkinnedMeshes&) = delete;
  SkinnedMeshes& operator=(const SkinnedMeshes&) = delete;

  bool empty() const { return kinds_.empty(); }
  // Device addresses for FrameUniforms::addresses (valid, if tiny, when there is no mesh).
  VkDeviceAddress draw_args_address() const { return draw_args_.address(); }
  VkDeviceAddress instances_address() const { return instances_.address(); }
  VkDeviceAddress vertices_address() const { return vertices_.address(); }
  VkDeviceAddress joints_address() const { return joints_.address(); }

  // Resets the instance counts (a transfer the caller orders before the compute pass).
  void record_reset(VkCommandBuffer cmd) const;
  // The shadows and the meshes, inside the frame's rendering, after the ground.
  void record_draws(VkCommandBuffer cmd, VkDescriptorSet crowd_set) const;
  // Copies this frame's instance counts for triangles(slot) (after rendering, before the
  // caller's copies-to-host barrier).
  void record_readback(VkCommandBuffer cmd, std::uint32_t slot) const;
  // Triangles the meshes drew in the frame of readback slot `slot`, once its fence signalled.
  std::uint64_t triangles(std::uint32_t slot) const;

  std::uint64_t device_bytes() const;

 private:
  struct Kind {
    std::uint32_t joint_base = 0;  // first joint in the skeleton table
    std::uint32_t instance_base = 0;  // first slot in the mesh-instance array
    float shadow_radius = 0.0f;    // m at scale 1
    std::uint32_t triangles = 0;
    std::unique_ptr<Image> texture;
    VkDescriptorSet set = VK_NULL_HANDLE;
  };

  const Context& context_;
  std::vector<Kind> kinds_;
  std::vector<gpu::MeshDrawArgs> initial_args_;
  Buffer vertices_, indices_, joints_, instances_, draw_args_;
  std::array<Buffer, kFrameSlots> readback_;
  UniqueHandle<VkSampler> sampler_;
  UniqueHandle<VkDescriptorSetLayout> set_layout_;
  UniqueHandle<VkDescriptorPool> pool_;
  UniqueHandle<VkPipelineLayout> pipeline_layout_;
  UniqueHandle<VkPipeline> mesh_pipeline_;
  UniqueHandle<VkPipeline> shadow_pipeline_;
};

}  // namespace crowd::engine
