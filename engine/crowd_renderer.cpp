#include "engine/crowd_renderer.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstring>
#include <initializer_list>
#include <stdexcept>
#include <string>

#include "engine/barriers.h"
#include "engine/camera.h"
#include "engine/commands.h"
#include "engine/frame_uniforms.h"
#include "engine/overlay_lines.h"
#include "engine/pipeline.h"
#include "engine/skinned_meshes.h"
#include "engine/vulkan_error.h"
#include "retarget/scene/input_error.h"

namespace crowd::engine {

namespace {

// Capsules per instance of the indexed draw: the index buffer holds one chunk of quads and each
// instance draws a chunk, so the index buffer stays tiny at any crowd size while there are still
// few instances (one instance per bone is slow on lavapipe, LAVAPIPE.md).
constexpr std::uint32_t kCapsulesPerInstance = 256;

enum TimestampIndex : std::uint32_t { kFrameBegin, kComputeEnd, kRenderEnd, kTimestampCount };


// The crowd is the user's choice, so a crowd this device cannot hold is an InputError (exit 2)
// with the numbers, checked before anything is allocated: each buffer against the device's
// largest buffer (they are read by device address, so no binding range applies), the total
// against the largest device-local heap, and the dispatch size.
void check_crowd_fits(const Context& context, std::uint32_t characters, std::initializer_list<VkDeviceSize> buffers) {
  const auto& limits = context.properties().limits;
  const auto too_many = [&](const std::string& why) {
    return retarget::InputError(std::to_string(characters) + " characters are too many for " +
                                context.facts().name + ": " + why);
  };
  VkPhysicalDeviceMaintenance4Properties maintenance4{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_MAINTENANCE_4_PROPERTIES};
  VkPhysicalDeviceProperties2 properties{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROPERTIES_2, &maintenance4};
  vkGetPhysicalDeviceProperties2(context.physical_device(), &properties);
  VkDeviceSize total = 0;
  for (VkDeviceSize bytes : buffers) {
    total += bytes;
    if (bytes > maintenance4.maxBufferSize)
      throw too_many("one of their buffers needs " + std::to_string(bytes >> 20) + " MiB, more than the " +
                     std::to_string(maintenance4.maxBufferSize >> 20) + " MiB a buffer may hold");
  }
  VkDeviceSize largest_heap = 0;
  const auto& memory = context.memory_properties();
  for (std::uint32_t h = 0; h < memory.memoryHeapCount; ++h)
    if (memory.memoryHeaps[h].flags & VK_MEMORY_HEAP_DEVICE_LOCAL_BIT)
      largest_heap = std::max(largest_heap, memory.memoryHeaps[h].size);
  // Up to 90% of the heap: the rest is left for the image, the driver and other programs.
  if (total > largest_heap / 10 * 9)
    throw too_many("they need " + std::to_string(total >> 20) + " MiB of GPU memory, more than 90% of its " +
                   std::to_string(largest_heap >> 20) + " MiB");
  const std::uint64_t groups = (std::uint64_t{characters} + CROWD_POSE_GROUP_SIZE - 1) / CROWD_POSE_GROUP_SIZE;
  if (groups > limits.maxComputeWorkGroupCount[0])
    throw too_many("posing them needs " + std::to_string(groups) + " work groups, more than the device's " +
                   std::to_string(limits.maxComputeWorkGroupCount[0]));
}

// "name.slot". Appended rather than concatenated: GCC 12 -Wrestrict misfires on `"x" + string`.
std::string slot_name(const char* name, std::uint32_t slot) {
  std::string text(name);
  text += '.';
  text += std::to_string(slot);
  return text;
}

template <typename T>
VkDeviceSize bytes_of(const std::vector<T>& v) {
  return std::max<VkDeviceSize>(16, v.size() * sizeof(T));
}

}  // namespace

CrowdRenderer::CrowdRenderer(Context& context, const retarget::Scene& scene,
                             std::span<const retarget::Character> characters, VkExtent2D extent,
                             CrowdRendererOptions options)
    : context_(context), scene_(scene), options_(options), motion_(scene_), camera_(scene.camera) {
  character_count_ = static_cast<std::uint32_t>(characters.size());
  // Blocks of CROWD_POSE_GROUP_SIZE characters, a whole number of them per work group (each
  // invocation poses CROWD_POSE_CHARACTERS_PER_INVOCATION characters, one per block).
  constexpr std::uint32_t kBlocksPerGroup = CROWD_POSE_CHARACTERS_PER_INVOCATION;
  const std::uint32_t blocks = std::max<std::uint32_t>(1, (character_count_ + CROWD_POSE_GROUP_SIZE - 1) / CROWD_POSE_GROUP_SIZE);
  group_count_ = (blocks + kBlocksPerGroup - 1) / kBlocksPerGroup * kBlocksPerGroup;
  // The statistics are reduced per subgroup (one partial per subgroup of every work group), and
  // each subgroup reserves its capsules with one atomic.
  VkPhysicalDeviceSubgroupProperties subgroup{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_SUBGROUP_PROPERTIES};
  VkPhysicalDeviceProperties2 properties{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROPERTIES_2, &subgroup};
  vkGetPhysicalDeviceProperties2(context.physical_device(), &properties);
  constexpr VkSubgroupFeatureFlags kNeeded =
      VK_SUBGROUP_FEATURE_BASIC_BIT | VK_SUBGROUP_FEATURE_ARITHMETIC_BIT | VK_SUBGROUP_FEATURE_BALLOT_BIT;
  if (!(subgroup.supportedStages & VK_SHADER_STAGE_COMPUTE_BIT) || (subgroup.supportedOperations & kNeeded) != kNeeded)
    throw retarget::InputError(context.facts().name + " lacks subgroup arithmetic and ballot in compute shaders");
  partial_count_ = group_count_ * std::max<std::uint32_t>(1, (CROWD_POSE_GROUP_SIZE + subgroup.subgroupSize - 1) /
                                                                 std::max<std::uint32_t>(1, subgroup.subgroupSize));
  for (const auto& kind : scene.characters.kinds)
    max_bones_ = std::max(max_bones_, static_cast<std::uint32_t>(kind.skeleton.joints.size() - 1));
  // Sizes first, from the counts alone: a crowd too large for the device must fail before
  // minutes of packing.
  std::uint64_t joints = 0, drives = 0;
  for (const auto& c : characters) {
    joints += scene.characters.kinds[static_cast<std::size_t>(c.kind)].skeleton.joints.size();
    drives += motion_.drives(c.kind).size();
  }
  if (joints > 0xffffffffull)
    throw retarget::InputError(std::to_string(character_count_) + " characters have more than 2^32 joints in all");
  check_crowd_fits(context_, character_count_,
                   {VkDeviceSize{character_count_} * sizeof(gpu::CharacterGpu), joints * sizeof(float),
                    joints * sizeof(gpu::vec4), (joints - character_count_) * sizeof(gpu::CapsuleInstance),
                    drives * sizeof(gpu::DriveGpu), drives * sizeof(gpu::DriveResultGpu)});
  data_ = pack_crowd(scene, motion_, characters);

  target_ = std::make_unique<RenderTarget>(context, extent, "crowd.target");
  create_buffers();
  create_pipelines();
  create_descriptors();
  meshes_ = std::make_unique<SkinnedMeshes>(context, scene, characters, data_.skeleton, set_layout_.get());
  overlays_ = std::make_unique<OverlayLines>(context, set_layout_.get());
  overlays_->set_lines(scene, motion_, characters);
  recorder_ = std::make_unique<CommandRecorder>(context, "crowd.frame");
  fence_ = std::make_unique<Fence>(context, false, "crowd.frame.fence");
  for (std::uint32_t s = 0; s < kFrameSlots; ++s)
    slots_[s].timestamps = std::make_unique<Timestamps>(context, kTimestampCount, slot_name("crowd.timestamps", s));
}

CrowdRenderer::~CrowdRenderer() {
  // If a frame threw between submit and fence, the GPU may still use what is about to be freed.
  vkDeviceWaitIdle(context_.device());
}

void CrowdRenderer::create_buffers() {
  // Index pattern of one chunk of quads: corners 0-1-2 and 2-1-3 of each quad.
  std::vector<std::uint32_t> indices(kCapsulesPerInstance * 6);
  for (std::uint32_t q = 0; q < kCapsulesPerInstance; ++q) {
    const std::uint32_t pattern[6] = {0, 1, 2, 2, 1, 3};
    for (int k = 0; k < 6; ++k) indices[q * 6 + k] = q * 4 + pattern[k];
  }
  constexpr VkBufferUsageFlags kStorage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT;
  constexpr VkBufferUsageFlags kAddressed = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_SHADER_DEVICE_ADDRESS_BIT;
  const auto device_buffer = [&](VkDeviceSize bytes, VkBufferUsageFlags usage, const char* name) {
    return Buffer(context_, std::max<VkDeviceSize>(16, bytes), usage, MemoryUse::DeviceLocal, name);
  };
  // Written in the command stream (vkCmdUpdateBuffer), so that frames in flight never see
  // each other's uniforms.
  buffers_.frame = device_buffer(sizeof(gpu::FrameUniforms),
                                VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                                "crowd.frame_uniforms");
  buffers_.motion = device_buffer(sizeof(gpu::MotionUniforms), VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT, "crowd.motion");
  buffers_.skeleton = device_buffer(bytes_of(data_.skeleton), kStorage, "crowd.skeleton");
  buffers_.kinds = device_buffer(bytes_of(data_.kinds), kStorage, "crowd.kinds");
  buffers_.chain_joints = device_buffer(bytes_of(data_.chain_joints), kStorage, "crowd.chain_joints");
  buffers_.curve = device_buffer(bytes_of(data_.curve), kStorage, "crowd.curve");
  buffers_.characters = device_buffer(bytes_of(data_.characters), kAddressed, "crowd.characters");
  buffers_.bone_scales = device_buffer(bytes_of(data_.bone_scales), kAddressed, "crowd.bone_scales");
  buffers_.drives = device_buffer(bytes_of(data_.drives), kAddressed, "crowd.drives");
  buffers_.joints_world = device_buffer(data_.joint_count * sizeof(gpu::vec4), kAddressed | VK_BUFFER_USAGE_TRANSFER_SRC_BIT,
                                       "crowd.joints_world");
  // Scratch rotations only for kinds whose joints the pass turns (KindGpu::flags).
  buffers_.joint_rotations = device_buffer(tracks_rotations() ? data_.joint_count * sizeof(gpu::vec4) : 16,
                                         kAddressed | VK_BUFFER_USAGE_TRANSFER_SRC_BIT, "crowd.joint_rotations");
  buffers_.drive_results = device_buffer(data_.drive_count * sizeof(gpu::DriveResultGpu),
                                       kAddressed | VK_BUFFER_USAGE_TRANSFER_SRC_BIT, "crowd.drive_results");
  buffers_.capsules = device_buffer(data_.bone_count * sizeof(gpu::CapsuleInstance), kAddressed, "crowd.capsules");
  buffers_.indices = device_buffer(indices.size() * sizeof(std::uint32_t), VK_BUFFER_USAGE_INDEX_BUFFER_BIT,
                                "crowd.capsule_indices");
  buffers_.draw_args = device_buffer(sizeof(gpu::DrawArgs),
                                    kStorage | VK_BUFFER_USAGE_INDIRECT_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_SRC_BIT,
                                    "crowd.draw_args");
  buffers_.stats = device_buffer(VkDeviceSize{partial_count_} * sizeof(gpu::StatsPartial),
                                kStorage | VK_BUFFER_USAGE_TRANSFER_SRC_BIT, "crowd.stats");
  for (std::uint32_t s = 0; s < kFrameSlots; ++s) {
    slots_[s].draw_args_readback = Buffer(context_, sizeof(gpu::DrawArgs), VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                                          MemoryUse::Readback, slot_name("crowd.draw_args.readback", s));
    slots_[s].stats_readback = Buffer(context_, buffers_.stats.size(), VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                                      MemoryUse::Readback, slot_name("crowd.stats.readback", s));
  }
  upload(context_, buffers_.motion, std::as_bytes(std::span(&data_.motion, 1)));
  const auto upload_vector = [&](Buffer& buffer, const auto& values) {
    if (!values.empty()) upload(context_, buffer, std::as_bytes(std::span(values)));
  };
  upload_vector(buffers_.skeleton, data_.skeleton);
  upload_vector(buffers_.kinds, data_.kinds);
  upload_vector(buffers_.chain_joints, data_.chain_joints);
  upload_vector(buffers_.curve, data_.curve);
  upload_vector(buffers_.characters, data_.characters);
  upload_vector(buffers_.bone_scales, data_.bone_scales);
  upload_vector(buffers_.drives, data_.drives);
  upload_vector(buffers_.indices, indices);
}

void CrowdRenderer::create_pipelines() {
  constexpr VkShaderStageFlags kAll = VK_SHADER_STAGE_COMPUTE_BIT | VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT;
  constexpr VkShaderStageFlags kCompute = VK_SHADER_STAGE_COMPUTE_BIT;
  const std::array<VkDescriptorSetLayoutBinding, 8> bindings{{
      {CROWD_BINDING_FRAME, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, 1, kAll, nullptr},
      {CROWD_BINDING_MOTION, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, 1, kCompute, nullptr},
      {CROWD_BINDING_SKELETON, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1, kCompute, nullptr},
      {CROWD_BINDING_KINDS, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1, kCompute, nullptr},
      {CROWD_BINDING_CHAIN_JOINTS, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1, kCompute, nullptr},
      {CROWD_BINDING_CURVE, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1, kCompute, nullptr},
      {CROWD_BINDING_DRAW_ARGS, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1, kCompute | VK_SHADER_STAGE_VERTEX_BIT, nullptr},
      {CROWD_BINDING_STATS, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1, kCompute, nullptr},
  }};
  set_layout_ = create_descriptor_set_layout(context_, bindings, "crowd.set_layout");
  const VkDescriptorSetLayout set_layout = set_layout_.get();
  pipeline_layout_ = create_pipeline_layout(context_, std::span(&set_layout, 1), 0, "crowd.pipeline_layout");

  // The pass is specialised for what the crowd's kinds use (crowd_pose.comp, ik.glsl).
  struct {
    std::uint32_t chain_bones = 1;
    VkBool32 fabrik = VK_FALSE, drop = VK_FALSE, rotations = VK_FALSE, meshes = VK_FALSE;
  } uses;
  for (const auto& kind : data_.kinds) {
    for (std::uint32_t d = 0; d < kind.joints.z; ++d) {
      uses.chain_bones = std::max(uses.chain_bones, kind.drives[d].chain_bones);
      if (kind.drives[d].solver == CROWD_SOLVER_FABRIK) uses.fabrik = VK_TRUE;
      if (kind.drives[d].reach_mode == CROWD_REACH_DROP) uses.drop = VK_TRUE;
    }
    if ((kind.flags & CROWD_KIND_TRACKS_ROTATIONS) != 0u) uses.rotations = VK_TRUE;
    if (kind.mesh != 0u) uses.meshes = VK_TRUE;
  }
  const std::array<VkSpecializationMapEntry, 5> entries{{
      {CROWD_SPEC_CHAIN_BONES, offsetof(decltype(uses), chain_bones), sizeof(std::uint32_t)},
      {CROWD_SPEC_FABRIK, offsetof(decltype(uses), fabrik), sizeof(VkBool32)},
      {CROWD_SPEC_DROP, offsetof(decltype(uses), drop), sizeof(VkBool32)},
      {CROWD_SPEC_ROTATIONS, offsetof(decltype(uses), rotations), sizeof(VkBool32)},
      {CROWD_SPEC_MESHES, offsetof(decltype(uses), meshes), sizeof(VkBool32)},
  }};
  const VkSpecializationInfo specialization{static_cast<std::uint32_t>(entries.size()), entries.data(), sizeof(uses),
                                            &uses};
  pose_pipeline_ =
      create_compute_pipeline(context_, "crowd_pose.comp", pipeline_layout_.get(), "crowd.pose", &specialization);
  ground_pipeline_ = create_graphics_pipeline(
      context_, RenderTarget::pipeline_desc("ground.vert", "ground.frag", pipeline_layout_.get()), "crowd.ground");
  capsule_pipeline_ = create_graphics_pipeline(
      context_, RenderTarget::pipeline_desc("capsule.vert", "capsule.frag", pipeline_layout_.get()), "crowd.capsules");
}

void CrowdRenderer::create_descriptors() {
  constexpr VkDescriptorType kUniform = VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER;
  constexpr VkDescriptorType kStorage = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
  const std::array<BufferBinding, 8> bindings{{
      {CROWD_BINDING_FRAME, kUniform, buffers_.frame.get()},
      {CROWD_BINDING_MOTION, kUniform, buffers_.motion.get()},
      {CROWD_BINDING_SKELETON, kStorage, buffers_.skeleton.get()},
      {CROWD_BINDING_KINDS, kStorage, buffers_.kinds.get()},
      {CROWD_BINDING_CHAIN_JOINTS, kStorage, buffers_.chain_joints.get()},
      {CROWD_BINDING_CURVE, kStorage, buffers_.curve.get()},
      {CROWD_BINDING_DRAW_ARGS, kStorage, buffers_.draw_args.get()},
      {CROWD_BINDING_STATS, kStorage, buffers_.stats.get()},
  }};
  descriptors_ = create_descriptor_set(context_, set_layout_.get(), bindings, "crowd.descriptor_set");
  descriptor_set_ = descriptors_.get();
}

void CrowdRenderer::write_frame_uniforms(float seconds, std::uint32_t stage) {
  gpu::FrameUniforms& u = uniforms_;
  fill_view_and_light(u, scene_, camera_, target_->extent());
  u.time.x = seconds;
  u.counts = glm::uvec4(character_count_, scene_.motion.enabled ? 1u : 0u, stage, kCapsulesPerInstance);
  const auto split = [](VkDeviceAddress a) {
    return glm::uvec2(static_cast<std::uint32_t>(a), static_cast<std::uint32_t>(a >> 32));
  };
  gpu::BufferAddresses& a = u.addresses;
  a.characters = split(buffers_.characters.address());
  a.bone_scales = split(buffers_.bone_scales.address());
  a.drives = split(buffers_.drives.address());
  a.joints_world = split(buffers_.joints_world.address());
  a.drive_results = split(buffers_.drive_results.address());
  a.capsules = split(buffers_.capsules.address());
  a.joint_rotations = split(buffers_.joint_rotations.address());
  a.mesh_draw_args = split(meshes_->draw_args_address());
  a.mesh_instances = split(meshes_->instances_address());
  a.mesh_vertices = split(meshes_->vertices_address());
  a.mesh_joints = split(meshes_->joints_address());
}

void CrowdRenderer::record_compute(VkCommandBuffer cmd) {

  // The previous frame (possibly still in flight) read these buffers (uniforms in every shader,
  // indirect, vertex, copy); this frame rewrites them.
  memory_barrier(cmd, {VK_PIPELINE_STAGE_2_DRAW_INDIRECT_BIT | VK_PIPELINE_STAGE_2_VERTEX_SHADER_BIT |
                           VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT | VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT |
                           VK_PIPELINE_STAGE_2_COPY_BIT, 0},
                 {VK_PIPELINE_STAGE_2_TRANSFER_BIT | VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, 0});
  static_assert(sizeof(gpu::FrameUniforms) % 4 == 0 && sizeof(gpu::FrameUniforms) <= 65536,
                "vkCmdUpdateBuffer's limits");
  vkCmdUpdateBuffer(cmd, buffers_.frame.get(), 0, sizeof(uniforms_), &uniforms_);
  gpu::DrawArgs initial{};
  initial.index_count = kCapsulesPerInstance * 6;
  vkCmdUpdateBuffer(cmd, buffers_.draw_args.get(), 0, sizeof(initial), &initial);
  meshes_->record_reset(cmd);
  // TRANSFER rather than CLEAR/COPY as the source stage: validation layers 1.3.239 track
  // vkCmdUpdateBuffer as a copy (LAVAPIPE.md).
  memory_barrier(cmd, {VK_PIPELINE_STAGE_2_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT},
                 {VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT | VK_PIPELINE_STAGE_2_VERTEX_SHADER_BIT |
                      VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT,
                  VK_ACCESS_2_SHADER_STORAGE_READ_BIT | VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT |
                      VK_ACCESS_2_UNIFORM_READ_BIT});

  vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline_layout_.get(), 0, 1, &descriptor_set_, 0,
                          nullptr);
  vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pose_pipeline_.get());
  vkCmdDispatch(cmd, group_count_ / CROWD_POSE_CHARACTERS_PER_INVOCATION, 1, 1);
}

void CrowdRenderer::record(VkCommandBuffer cmd, std::uint32_t slot, bool copy_to_host) {
  Slot& out = slots_[slot];
  out.timestamps->reset(cmd);
  out.timestamps->write(cmd, kFrameBegin);
  record_compute(cmd);

  if (!options_.omit_compute_to_draw_barrier)
    memory_barrier(cmd, {VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT},
                   {VK_PIPELINE_STAGE_2_DRAW_INDIRECT_BIT | VK_PIPELINE_STAGE_2_VERTEX_SHADER_BIT |
                        VK_PIPELINE_STAGE_2_COPY_BIT,
                    VK_ACCESS_2_INDIRECT_COMMAND_READ_BIT | VK_ACCESS_2_SHADER_STORAGE_READ_BIT |
                        VK_ACCESS_2_TRANSFER_READ_BIT});
  out.timestamps->write(cmd, kComputeEnd);

  const float clear[3] = {scene_.render.background.x, scene_.render.background.y, scene_.render.background.z};
  target_->begin(cmd, clear);
  vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline_layout_.get(), 0, 1, &descriptor_set_, 0,
                          nullptr);
  vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, ground_pipeline_.get());
  vkCmdDraw(cmd, 6, 1, 0, 0);
  meshes_->record_draws(cmd, descriptor_set_);
  vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline_layout_.get(), 0, 1, &descriptor_set_, 0,
                          nullptr);
  vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, capsule_pipeline_.get());
  vkCmdBindIndexBuffer(cmd, buffers_.indices.get(), 0, VK_INDEX_TYPE_UINT32);
  vkCmdDrawIndexedIndirect(cmd, buffers_.draw_args.get(), 0, 1, sizeof(gpu::DrawArgs));
  overlays_->draw(cmd, descriptor_set_);
  if (copy_to_host)
    target_->end_and_copy(cmd);
  else
    target_->end(cmd);
  out.timestamps->write(cmd, kRenderEnd);

  const VkBufferCopy args_copy{0, 0, sizeof(gpu::DrawArgs)};
  vkCmdCopyBuffer(cmd, buffers_.draw_args.get(), out.draw_args_readback.get(), 1, &args_copy);
  const VkBufferCopy stats_copy{0, 0, buffers_.stats.size()};
  vkCmdCopyBuffer(cmd, buffers_.stats.get(), out.stats_readback.get(), 1, &stats_copy);
  meshes_->record_readback(cmd, slot);
  copies_to_host_barrier(cmd);
}

template <typename T>
std::vector<T> CrowdRenderer::read_back(const Buffer& buffer, Buffer& readback, std::uint64_t first,
                                        std::uint64_t count, const char* name) const {
  std::vector<T> values(count);
  download(context_, buffer, first * sizeof(T), std::as_writable_bytes(std::span(values)), readback, name);
  return values;
}

std::uint64_t CrowdRenderer::device_bytes() const {
  std::uint64_t total = 0;
  for (const Buffer* b : buffers_.all()) total += b->size();
  for (const Slot& slot : slots_) total += slot.draw_args_readback.size() + slot.stats_readback.size();
  total += meshes_->device_bytes();
  const VkExtent2D extent = target_->extent();
  total += std::uint64_t{extent.width} * extent.height * 4 * 3;  // colour, depth, host copy
  return total;
}

bool CrowdRenderer::tracks_rotations() const {
  return std::any_of(data_.kinds.begin(), data_.kinds.end(), [](const gpu::KindGpu& k) { return (k.flags & CROWD_KIND_TRACKS_ROTATIONS) != 0u; });
}

std::vector<glm::quat> CrowdRenderer::read_joint_rotations() const {
  if (!tracks_rotations()) return {};
  const auto values = read_back<gpu::vec4>(buffers_.joint_rotations, rotations_readback_, 0, data_.joint_count,
                                           "crowd.joint_rotations.readback");
  std::vector<glm::quat> out;
  out.reserve(values.size());
  for (const auto& v : values) out.emplace_back(v.w, v.x, v.y, v.z);  // GLSL's vec4 is xyzw, glm::quat's constructor wxyz
  return out;
}

std::vector<glm::vec3> CrowdRenderer::read_joint_positions() const {
  const auto joints = read_back<gpu::vec4>(buffers_.joints_world, joints_readback_, 0, data_.joint_count,
                                           "crowd.joints_world.readback");
  std::vector<glm::vec3> positions;
  positions.reserve(joints.size());
  for (const auto& p : joints) positions.emplace_back(p);
  return positions;
}

std::vector<gpu::DriveResultGpu> CrowdRenderer::read_drive_results() const {
  return read_drive_results(0, data_.drive_count);
}

std::vector<gpu::DriveResultGpu> CrowdRenderer::read_drive_results(std::uint64_t first, std::uint64_t count) const {
  if (first > data_.drive_count || count > data_.drive_count - first)
    throw std::out_of_range("read_drive_results: drives " + std::to_string(first) + " + " + std::to_string(count) +
                            " of " + std::to_string(data_.drive_count));
  return read_back<gpu::DriveResultGpu>(buffers_.drive_results, drive_results_readback_, first, count,
                                        "crowd.drive_results.readback");
}

double CrowdRenderer::time_compute(int frame_index, std::uint32_t stage) {
  write_frame_uniforms(retarget::frame_seconds(scene_.render, frame_index), stage);
  VkCommandBuffer cmd = recorder_->begin();
  Timestamps& timestamps = *slots_[0].timestamps;
  timestamps.reset(cmd);
  timestamps.write(cmd, kFrameBegin);
  record_compute(cmd);
  // The next frame's transfer and compute writes must wait for this pass.
  memory_barrier(cmd, {VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT},
                 {VK_PIPELINE_STAGE_2_TRANSFER_BIT | VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                  VK_ACCESS_2_TRANSFER_WRITE_BIT | VK_ACCESS_2_SHADER_STORAGE_READ_BIT | VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT});
  timestamps.write(cmd, kComputeEnd);
  timestamps.write(cmd, kRenderEnd);  // every query is fetched: none may stay unwritten
  recorder_->submit(fence_->get());
  fence_->wait_and_reset();
  timestamps.fetch();
  return timestamps.milliseconds(kFrameBegin, kComputeEnd);
}

FrameResult CrowdRenderer::render_frame(int frame_index) {
  write_frame_uniforms(retarget::frame_seconds(scene_.render, frame_index));
  record(recorder_->begin(), 0, true);
  recorder_->submit(fence_->get());
  fence_->wait_and_reset();
  return slot_result(0);
}

void CrowdRenderer::record_frame(VkCommandBuffer cmd, float seconds, std::uint32_t slot) {
  write_frame_uniforms(seconds);
  record(cmd, slot, false);
}

void CrowdRenderer::resize(VkExtent2D extent) {
  context_.wait_idle();
  target_ = std::make_unique<RenderTarget>(context_, extent, "crowd.target");
}

void CrowdRenderer::rebuild_overlays(const retarget::OverlaySpec& overlays,
                                     std::span<const retarget::Character> characters) {
  context_.wait_idle();
  scene_.overlays = overlays;
  overlays_->set_lines(scene_, motion_, characters);
}

FrameResult CrowdRenderer::slot_result(std::uint32_t slot) {
  Slot& in = slots_[slot];
  in.timestamps->fetch();
  gpu::DrawArgs args;
  std::memcpy(&args, in.draw_args_readback.mapped(), sizeof(args));
  FrameResult result;
  result.compute_ms = in.timestamps->milliseconds(kFrameBegin, kComputeEnd);
  result.render_ms = in.timestamps->milliseconds(kComputeEnd, kRenderEnd);
  result.visible_characters = args.visible_characters;
  result.coarse_characters = args.coarse_characters;
  result.distant_characters = args.distant_characters;
  result.capsules_drawn = args.capsule_count;
  result.skinned_characters = args.skinned_characters;
  // A capsule impostor is one quad: two triangles.
  result.triangles = 2ull * args.capsule_count + meshes_->triangles(slot);
  // The subgroups' partial sums, added in index order: the same numbers every run.
  const auto* partials = reinterpret_cast<const gpu::StatsPartial*>(in.stats_readback.mapped());
  double error_sum = 0.0, clamped = 0.0, drives = 0.0, dropped = 0.0, missed = 0.0;
  for (std::uint32_t g = 0; g < partial_count_; ++g) {
    error_sum += partials[g].values.x;
    result.max_error = std::max(result.max_error, static_cast<double>(partials[g].values.y));
    clamped += partials[g].values.z;
    drives += partials[g].values.w;
    dropped += partials[g].counts.x;
    missed += partials[g].counts.y;
    result.non_finite_characters += static_cast<std::uint64_t>(partials[g].counts.z);
    const auto first = static_cast<std::int64_t>(partials[g].counts.w);
    if (first >= 0 && (result.first_non_finite < 0 || first < result.first_non_finite)) result.first_non_finite = first;
  }
  result.drives = static_cast<std::uint64_t>(drives);
  result.missed = static_cast<std::uint64_t>(missed);
  if (drives > 0.0) {
    result.mean_error = error_sum / drives;
    result.clamped_fraction = clamped / drives;
    result.dropped_fraction = dropped / drives;
  }
  return result;
}

}  // namespace crowd::engine
