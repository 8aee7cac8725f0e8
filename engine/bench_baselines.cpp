#include "engine/bench_baselines.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <string>

#include <glm/gtc/packing.hpp>

#include "engine/barriers.h"
#include "engine/commands.h"
#include "engine/frame_uniforms.h"
#include "engine/timestamps.h"

namespace crowd::engine {

namespace {
// Readable by copies too: the tests read what the kernels wrote.
constexpr VkBufferUsageFlags kStorage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_SRC_BIT;
constexpr std::uint32_t kMaxKernelJoints = 32;
constexpr std::uint32_t kCapsulesPerDrawInstance = 256;  // as the product's capsule draw

// A 12-bone stick figure at scale 1 (character frame, m): spine, head, arms and legs.
struct Bone {
  glm::vec3 a, b;
  float radius;
};
constexpr std::array<Bone, BenchBaselines::kCapsulesPerCharacter> kStickFigure{{
    {{0.0f, 0.95f, 0.0f}, {0.0f, 1.35f, 0.0f}, 0.12f},    // pelvis to chest
    {{0.0f, 1.35f, 0.0f}, {0.0f, 1.68f, 0.0f}, 0.10f},    // chest to head
    {{0.0f, 1.42f, 0.0f}, {0.2f, 1.42f, 0.0f}, 0.05f},    // shoulders
    {{0.2f, 1.42f, 0.0f}, {0.45f, 1.42f, 0.0f}, 0.045f},  // upper arms
    {{0.45f, 1.42f, 0.0f}, {0.7f, 1.42f, 0.0f}, 0.04f},   // forearms
    {{0.0f, 1.42f, 0.0f}, {-0.2f, 1.42f, 0.0f}, 0.05f},
    {{-0.2f, 1.42f, 0.0f}, {-0.45f, 1.42f, 0.0f}, 0.045f},
    {{-0.45f, 1.42f, 0.0f}, {-0.7f, 1.42f, 0.0f}, 0.04f},
    {{0.1f, 0.95f, 0.0f}, {0.1f, 0.5f, 0.0f}, 0.06f},     // thighs
    {{0.1f, 0.5f, 0.0f}, {0.1f, 0.06f, 0.0f}, 0.05f},     // shins
    {{-0.1f, 0.95f, 0.0f}, {-0.1f, 0.5f, 0.0f}, 0.06f},
    {{-0.1f, 0.5f, 0.0f}, {-0.1f, 0.06f, 0.0f}, 0.05f},
}};

glm::vec3 to_world(const retarget::Character& c, glm::vec3 p) {
  const float cy = std::cos(c.yaw), sy = std::sin(c.yaw);
  p *= c.scale;
  return c.position + glm::vec3(cy * p.x + sy * p.z, p.y, -sy * p.x + cy * p.z);
}

template <typename T>
Buffer filled(const Context& context, const std::vector<T>& values, VkBufferUsageFlags usage, const std::string& name) {
  Buffer buffer(context, std::max<VkDeviceSize>(sizeof(T), values.size() * sizeof(T)), usage, MemoryUse::DeviceLocal, name);
  if (!values.empty()) upload(context, buffer, std::as_bytes(std::span(values)));
  return buffer;
}

double median_of(std::vector<double> values) {
  if (values.empty()) return 0.0;
  std::sort(values.begin(), values.end());
  const std::size_t n = values.size();
  return n % 2 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

// The previous repetition's writes and reads end before this one's begin.
void between_repetitions(VkCommandBuffer cmd) {
  memory_barrier(cmd,
                 {VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT |
                                                            VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT},
                 {VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT |
                                                            VK_ACCESS_2_SHADER_STORAGE_READ_BIT});
}
}  // namespace

struct BenchBaselines::Kernel {
  UniqueHandle<VkDescriptorSetLayout> set_layout;
  UniqueHandle<VkPipelineLayout> layout;
  UniqueHandle<VkPipeline> pipeline;
  OwnedDescriptorSet set;
  std::uint32_t per_element = 1;  // push constant y
};

BenchBaselines::BenchBaselines(const Context& context, const retarget::Scene& scene,
                               std::span<const retarget::Character> characters, std::uint32_t chains, VkExtent2D extent)
    : context_(context), characters_(static_cast<std::uint32_t>(characters.size())), chains_(std::max(chains, 1u)) {
  const retarget::Skeleton& skeleton = scene.characters.kinds.front().skeleton;
  joints_ = skeleton.joints.size() <= kMaxKernelJoints ? static_cast<std::uint32_t>(skeleton.joints.size()) : 0u;
  target_ = std::make_unique<RenderTarget>(context, extent, "baseline.target");
  background_ = glm::vec4(scene.render.background, 1.0f);
  const std::uint32_t n = std::max(characters_, 1u);

  // Kernel inputs.
  std::vector<glm::vec4> roots;
  for (const auto& c : characters) roots.emplace_back(c.position, c.yaw);
  roots_ = filled(context, roots, kStorage, "baseline.roots");
  const std::uint32_t j = std::max(joints_, 1u);
  scales_ = filled(context, std::vector<float>(std::size_t{n} * j, 1.0f), kStorage, "baseline.scales");
  std::vector<glm::vec4> offsets(kMaxKernelJoints, glm::vec4(0.0f));
  std::vector<std::int32_t> parents(kMaxKernelJoints, 0);
  for (std::uint32_t i = 0; i < joints_; ++i) {
    offsets[i] = glm::vec4(skeleton.joints[i].rest_offset, 0.0f);
    parents[i] = std::max(skeleton.joints[i].parent, 0);
  }
  offsets_ = filled(context, offsets, VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT, "baseline.offsets");
  parents_ = filled(context, parents, kStorage, "baseline.parents");
  joints_buffer_ = Buffer(context, VkDeviceSize{n} * j * sizeof(glm::vec4), kStorage, MemoryUse::DeviceLocal, "baseline.joints");
  std::vector<glm::vec4> chain_data;
  chain_data.reserve(std::size_t{chains_} * 4);
  for (std::uint32_t i = 0; i < chains_; ++i) {
    const glm::vec3 root(0.01f * static_cast<float>(i % 1000), 1.4f, 0.01f * static_cast<float>(i / 1000));
    const float side = (i & 1u) ? -1.0f : 1.0f;
    chain_data.emplace_back(root, 1.0f);
    chain_data.emplace_back(root + glm::vec3(side * 0.3f, 0.0f, 0.0f), 1.0f);
    chain_data.emplace_back(root + glm::vec3(side * 0.55f, 0.0f, 0.0f), 1.0f);
    chain_data.emplace_back(root + glm::vec3(side * 0.3f, 0.2f, 0.15f), side);
  }
  chain_buffer_ = filled(context, chain_data, kStorage, "baseline.chains");
  solved_ = Buffer(context, chain_buffer_.size(), kStorage, MemoryUse::DeviceLocal, "baseline.solved");

  capsules_ = Buffer(context, VkDeviceSize{n} * std::max(j - 1, kCapsulesPerCharacter) * sizeof(gpu::CapsuleInstance),
                     kStorage | VK_BUFFER_USAGE_SHADER_DEVICE_ADDRESS_BIT, MemoryUse::DeviceLocal, "baseline.capsules");

  // The kernels.
  // A kernel whose buffers a bound range cannot span (lavapipe: 128 MiB, reached from about
  // 300,000 characters) is not made: its time is reported as not measured.
  const VkDeviceSize bound_range = context.properties().limits.maxStorageBufferRange;
  const auto make_kernel = [&](const char* shader, std::vector<std::pair<VkDescriptorType, const Buffer*>> buffers,
                               const VkSpecializationInfo* specialization) -> std::unique_ptr<Kernel> {
    for (const auto& [type, buffer] : buffers)
      if (type == VK_DESCRIPTOR_TYPE_STORAGE_BUFFER && buffer->size() > bound_range) return nullptr;
    auto kernel = std::make_unique<Kernel>();
    std::vector<VkDescriptorSetLayoutBinding> layout_bindings;
    std::vector<BufferBinding> set_bindings;
    for (std::uint32_t b = 0; b < buffers.size(); ++b) {
      layout_bindings.push_back({b, buffers[b].first, 1, VK_SHADER_STAGE_COMPUTE_BIT, nullptr});
      set_bindings.push_back({b, buffers[b].first, buffers[b].second->get()});
    }
    const std::string name = std::string("baseline.") + shader;
    kernel->set_layout = create_descriptor_set_layout(context, layout_bindings, name + ".set_layout");
    const VkDescriptorSetLayout set_layout = kernel->set_layout.get();
    kernel->layout = create_pipeline_layout(context, std::span(&set_layout, 1), sizeof(glm::uvec4), name + ".layout");
    kernel->pipeline = create_compute_pipeline(context, shader, kernel->layout.get(), name, specialization);
    kernel->set = create_descriptor_set(context, set_layout, set_bindings, name + ".set");
    return kernel;
  };
  constexpr VkDescriptorType kSsbo = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
  std::array<std::int32_t, kMaxKernelJoints> constants{};
  constants[0] = static_cast<std::int32_t>(j);
  for (std::uint32_t i = 1; i < kMaxKernelJoints; ++i) constants[i] = parents[i];
  std::array<VkSpecializationMapEntry, kMaxKernelJoints> entries{};
  for (std::uint32_t i = 0; i < kMaxKernelJoints; ++i) entries[i] = {i, i * 4u, 4u};
  const VkSpecializationInfo rest_constants{kMaxKernelJoints, entries.data(), sizeof(constants), constants.data()};
  const VkSpecializationInfo joint_count{1, entries.data(), 4, constants.data()};
  kernels_.push_back(make_kernel("baseline_rest_pose.comp",
                                 {{kSsbo, &roots_}, {kSsbo, &joints_buffer_}, {kSsbo, &scales_},
                                  {VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, &offsets_}},
                                 &rest_constants));
  kernels_.push_back(make_kernel("baseline_two_bone.comp", {{kSsbo, &chain_buffer_}, {kSsbo, &solved_}}, nullptr));
  kernels_.push_back(make_kernel("baseline_capsule_write.comp",
                                 {{kSsbo, &joints_buffer_}, {kSsbo, &capsules_}, {kSsbo, &parents_}},
                                 &joint_count));

  // The draws: 12 capsules per character, filled once, the scene's camera and light.
  std::vector<gpu::CapsuleInstance>& capsules = stick_figures_;
  capsules.reserve(std::size_t{n} * kCapsulesPerCharacter);
  for (const auto& c : characters) {
    const std::uint32_t tint = glm::packUnorm4x8(glm::vec4(c.tint, 1.0f));
    for (const Bone& bone : kStickFigure) {
      gpu::CapsuleInstance capsule{};
      capsule.a = to_world(c, bone.a);
      capsule.b = to_world(c, bone.b);
      capsule.radius = bone.radius * c.scale;
      capsule.color_rgba8 = tint;
      capsule.joint_color_rgba8 = tint;
      capsules.push_back(capsule);
    }
  }
  gpu::FrameUniforms uniforms{};
  fill_view_and_light(uniforms, scene, scene.camera, extent);
  uniforms.counts = glm::uvec4(characters_, 0u, 0u, kCapsulesPerDrawInstance);
  const VkDeviceAddress address = capsules_.address();
  uniforms.addresses.capsules = glm::uvec2(static_cast<std::uint32_t>(address), static_cast<std::uint32_t>(address >> 32));
  frame_buffer_ = Buffer(context, sizeof(uniforms), VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT, MemoryUse::DeviceLocal,
                         "baseline.frame");
  upload(context, frame_buffer_, std::as_bytes(std::span(&uniforms, 1)));
  gpu::DrawArgs args{};
  args.capsule_count = static_cast<std::uint32_t>(capsules.size());
  draw_args_ = Buffer(context, sizeof(args), kStorage, MemoryUse::DeviceLocal, "baseline.draw_args");
  upload(context, draw_args_, std::as_bytes(std::span(&args, 1)));
  std::vector<std::uint32_t> indices(kCapsulesPerDrawInstance * 6);
  for (std::uint32_t q = 0; q < kCapsulesPerDrawInstance; ++q) {
    const std::uint32_t v = q * 4;
    const std::uint32_t quad[6] = {v, v + 1, v + 2, v + 2, v + 1, v + 3};
    std::copy(quad, quad + 6, indices.begin() + q * 6);
  }
  index_buffer_ = filled(context, indices, VK_BUFFER_USAGE_INDEX_BUFFER_BIT, "baseline.indices");

  constexpr VkShaderStageFlags kDraw = VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT;
  const std::array<VkDescriptorSetLayoutBinding, 2> draw_bindings{{
      {CROWD_BINDING_FRAME, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, 1, kDraw, nullptr},
      {CROWD_BINDING_DRAW_ARGS, kSsbo, 1, VK_SHADER_STAGE_VERTEX_BIT, nullptr},
  }};
  draw_set_layout_ = create_descriptor_set_layout(context, draw_bindings, "baseline.draw_set_layout");
  const VkDescriptorSetLayout draw_layout = draw_set_layout_.get();
  draw_layout_ = create_pipeline_layout(context, std::span(&draw_layout, 1), sizeof(glm::uvec4), "baseline.draw_layout");
  const std::array<BufferBinding, 2> draw_buffers{{
      {CROWD_BINDING_FRAME, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, frame_buffer_.get()},
      {CROWD_BINDING_DRAW_ARGS, kSsbo, draw_args_.get()},
  }};
  draw_set_ = create_descriptor_set(context, draw_layout, draw_buffers, "baseline.draw_set");
  impostor_pipeline_ = create_graphics_pipeline(
      context, RenderTarget::pipeline_desc("capsule.vert", "capsule.frag", draw_layout_.get()), "baseline.impostors");
  mesh_pipeline_ = create_graphics_pipeline(
      context, RenderTarget::pipeline_desc("baseline_mesh.vert", "baseline_mesh.frag", draw_layout_.get()),
      "baseline.mesh");
}

BenchBaselines::~BenchBaselines() = default;

double BenchBaselines::time_dispatch(const Kernel& kernel, std::uint32_t elements, int frames) {
  CommandRecorder recorder(context_, "baseline.kernel");
  Fence fence(context_, false, "baseline.kernel");
  Timestamps stamps(context_, 2, "baseline.kernel");
  std::vector<double> times;
  for (int f = 0; f < frames + 1; ++f) {  // the first dispatch compiles the kernel: not counted
    VkCommandBuffer cmd = recorder.begin();
    stamps.reset(cmd);
    // The begin stamp, then a barrier: llvmpipe resolves a timestamp when it next flushes, and a
    // dispatch runs at once, so a stamp with no flush between it and the dispatch reads the time
    // after the dispatch (measured: 0.1 ms for a kernel taking 4 ms).
    stamps.write(cmd, 0);
    between_repetitions(cmd);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, kernel.pipeline.get());
    const VkDescriptorSet set = kernel.set.get();
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, kernel.layout.get(), 0, 1, &set, 0, nullptr);
    const glm::uvec4 push(elements, 0u, 0u, 0u);
    vkCmdPushConstants(cmd, kernel.layout.get(), VK_SHADER_STAGE_ALL, 0, sizeof(push), &push);
    vkCmdDispatch(cmd, (elements + 63u) / 64u, 1, 1);
    // As the product's pass is timed: the end stamp after a barrier on the dispatch's writes.
    memory_barrier(cmd, {VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT},
                   {VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, VK_ACCESS_2_SHADER_STORAGE_READ_BIT});
    stamps.write(cmd, 1);
    recorder.submit(fence.get());
    fence.wait_and_reset();
    stamps.fetch();
    if (f > 0) times.push_back(stamps.milliseconds(0, 1));
  }
  return median_of(times);
}

double BenchBaselines::time_draw(bool impostors, int frames) {
  CommandRecorder recorder(context_, "baseline.draw");
  Fence fence(context_, false, "baseline.draw");
  Timestamps stamps(context_, 2, "baseline.draw");
  std::vector<double> times;
  const std::uint32_t capsules = characters_ * kCapsulesPerCharacter;
  for (int f = 0; f < frames + 1; ++f) {
    VkCommandBuffer cmd = recorder.begin();
    stamps.reset(cmd);
    stamps.write(cmd, 0);
    const float clear[3] = {background_.x, background_.y, background_.z};
    target_->begin(cmd, clear);
    const VkDescriptorSet set = draw_set_.get();
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, draw_layout_.get(), 0, 1, &set, 0, nullptr);
    if (impostors) {
      vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, impostor_pipeline_.get());
      vkCmdBindIndexBuffer(cmd, index_buffer_.get(), 0, VK_INDEX_TYPE_UINT32);
      vkCmdDrawIndexed(cmd, kCapsulesPerDrawInstance * 6, (capsules + kCapsulesPerDrawInstance - 1) / kCapsulesPerDrawInstance,
                       0, 0, 0);
    } else {
      vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, mesh_pipeline_.get());
      const glm::uvec4 push(kCapsulesPerCharacter, 0u, 0u, 0u);
      vkCmdPushConstants(cmd, draw_layout_.get(), VK_SHADER_STAGE_ALL, 0, sizeof(push), &push);
      vkCmdDraw(cmd, 36 * kCapsulesPerCharacter, characters_, 0, 0);
    }
    target_->end_and_copy(cmd);
    stamps.write(cmd, 1);
    copies_to_host_barrier(cmd);
    recorder.submit(fence.get());
    fence.wait_and_reset();
    stamps.fetch();
    if (f > 0) times.push_back(stamps.milliseconds(0, 1));
  }
  return median_of(times);
}

template <typename T>
std::vector<T> BenchBaselines::read(const Buffer& buffer, std::size_t count) const {
  std::vector<T> values(count);
  Buffer readback;
  download(context_, buffer, 0, std::as_writable_bytes(std::span(values)), readback, "baseline.readback");
  return values;
}

std::vector<glm::vec4> BenchBaselines::read_kernel_joints() const {
  return read<glm::vec4>(joints_buffer_, std::size_t{characters_} * joints_);
}

std::vector<gpu::CapsuleInstance> BenchBaselines::read_kernel_capsules() const {
  return read<gpu::CapsuleInstance>(capsules_, std::size_t{characters_} * (joints_ > 0 ? joints_ - 1 : 0));
}

void BenchBaselines::measure_kernels(BaselineTimes& t, int frames) {
  if (joints_ > 0 && kernels_[0]) t.rest_pose_ms = time_dispatch(*kernels_[0], characters_, frames);
  if (kernels_[1]) t.two_bone_ms = time_dispatch(*kernels_[1], chains_, frames);
  if (joints_ > 0 && kernels_[2]) t.capsule_write_ms = time_dispatch(*kernels_[2], characters_, frames);
}

void BenchBaselines::measure_draws(BaselineTimes& t, int frames) {
  // The stick figures replace what the capsule kernel wrote (one buffer serves both).
  upload(context_, capsules_, std::as_bytes(std::span(stick_figures_)));
  t.impostor_draw_ms = time_draw(true, frames);
  t.mesh_draw_ms = time_draw(false, frames);
}

BaselineTimes BenchBaselines::measure(int frames) {
  BaselineTimes t;
  measure_kernels(t, frames);
  measure_draws(t, frames);
  return t;
}

}  // namespace crowd::engine
