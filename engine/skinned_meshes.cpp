#include "engine/skinned_meshes.h"

#include <algorithm>
#include <cmath>
#include <string>

#include <glm/geometric.hpp>

#include "assets/kind_assets.h"
#include "engine/barriers.h"
#include "engine/commands.h"
#include "engine/pipeline.h"
#include "engine/render_target.h"
#include "engine/vulkan_error.h"

namespace crowd::engine {
namespace {

struct MeshPush {
  std::uint32_t joint_base;
  float shadow_radius;
  std::uint32_t instance_base, pad1;
};
static_assert(sizeof(MeshPush) == 16, "shaders/include/mesh_push.glsl");

const assets::GltfCharacter* mesh_of(const retarget::KindSpec& kind) {
  const auto* asset = dynamic_cast<const assets::GltfKindAsset*>(kind.asset.get());
  return asset && !asset->character.indices.empty() ? &asset->character : nullptr;
}

// "name.index", appended (GCC 12 -Wrestrict misfires on `"x" + string`).
std::string indexed(const char* name, std::size_t index) {
  std::string text(name);
  text += '.';
  text += std::to_string(index);
  return text;
}

gpu::MeshVertex pack_vertex(const assets::SkinnedVertex& v) {
  gpu::MeshVertex g{};
  g.position = v.position;
  g.normal = v.normal;
  g.u = v.uv.x;
  g.v = v.uv.y;
  g.color = v.color;
  g.weights = v.weights;
  g.joints = std::uint32_t{v.joints[0]} | std::uint32_t{v.joints[1]} << 8 | std::uint32_t{v.joints[2]} << 16 |
             std::uint32_t{v.joints[3]} << 24;
  return g;
}

// The contact shadow's radius: about the body's footprint, from how far the rest mesh spreads
// around the root on the ground (RMS, so outstretched arms widen it only a little), kept
// between 15% and 45% of the character's height.
float shadow_radius(const assets::GltfCharacter& mesh) {
  float top = 0.0f, squares = 0.0f;
  for (const auto& v : mesh.vertices) {
    top = std::max(top, v.position.y);
    squares += v.position.x * v.position.x + v.position.z * v.position.z;
  }
  const float rms = std::sqrt(squares / static_cast<float>(std::max<std::size_t>(1, mesh.vertices.size())));
  return std::clamp(1.6f * rms, 0.15f * top, 0.45f * top);
}

}  // namespace

bool has_skinned_mesh(const retarget::KindSpec& kind) { return mesh_of(kind) != nullptr; }

SkinnedMeshes::SkinnedMeshes(const Context& context, const retarget::Scene& scene,
                             std::span<const retarget::Character> characters,
                             std::span<const gpu::SkeletonJoint> skeleton_table, VkDescriptorSetLayout crowd_set_layout)
    : context_(context) {
  const auto& kinds = scene.characters.kinds;
  std::vector<std::uint32_t> per_kind_characters(kinds.size(), 0);
  for (const auto& c : characters) ++per_kind_characters[static_cast<std::size_t>(c.kind)];

  std::vector<gpu::MeshVertex> vertices;
  std::vector<std::uint32_t> indices;
  std::vector<gpu::MeshJoint> joints(std::max<std::size_t>(1, skeleton_table.size()));
  std::uint32_t joint_base = 0, instances = 0;
  std::vector<const assets::GltfCharacter*> meshes;
  for (std::size_t k = 0; k < kinds.size(); ++k) {
    const auto& skeleton = kinds[k].skeleton;
    const std::uint32_t base = joint_base;
    joint_base += static_cast<std::uint32_t>(skeleton.joints.size());
    const assets::GltfCharacter* mesh = mesh_of(kinds[k]);
    if (!mesh) continue;
    // Each joint's skin scales with the bone leaving it (its first child's), a leaf's with its own.
    const std::vector<glm::vec3> rest = skeleton.rest_positions();
    for (std::size_t j = 0; j < skeleton.joints.size(); ++j) {
      std::uint32_t scale_joint = static_cast<std::uint32_t>(j);
      for (std::size_t child = j + 1; child < skeleton.joints.size(); ++child)
        if (skeleton.joints[child].parent == static_cast<int>(j)) {
          scale_joint = static_cast<std::uint32_t>(child);
          break;
        }
      joints[base + j] = {rest[j], scale_joint};
    }
    gpu::MeshDrawArgs args{};
    args.index_count = static_cast<std::uint32_t>(mesh->indices.size());
    args.first_index = static_cast<std::uint32_t>(indices.size());
    args.vertex_offset = static_cast<std::int32_t>(vertices.size());
    args.instance_base = instances;
    args.shadow_vertex_count = 6;
    initial_args_.push_back(args);
    instances += per_kind_characters[k];
    for (const auto& v : mesh->vertices) vertices.push_back(pack_vertex(v));
    indices.insert(indices.end(), mesh->indices.begin(), mesh->indices.end());
    Kind kind;
    kind.joint_base = base;
    kind.instance_base = args.instance_base;
    kind.shadow_radius = shadow_radius(*mesh);
    kind.triangles = static_cast<std::uint32_t>(mesh->indices.size() / 3);
    kinds_.push_back(std::move(kind));
    meshes.push_back(mesh);
  }

  constexpr VkBufferUsageFlags kAddressed = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_SHADER_DEVICE_ADDRESS_BIT;
  const auto device_buffer = [&](VkDeviceSize bytes, VkBufferUsageFlags usage, const char* name) {
    return Buffer(context, std::max<VkDeviceSize>(16, bytes), usage, MemoryUse::DeviceLocal, name);
  };
  vertices_ = device_buffer(vertices.size() * sizeof(gpu::MeshVertex), kAddressed, "crowd.mesh_vertices");
  indices_ = device_buffer(indices.size() * sizeof(std::uint32_t), VK_BUFFER_USAGE_INDEX_BUFFER_BIT, "crowd.mesh_indices");
  joints_ = device_buffer(joints.size() * sizeof(gpu::MeshJoint), kAddressed, "crowd.mesh_joints");
  instances_ = device_buffer(std::size_t{instances} * sizeof(std::uint32_t), kAddressed, "crowd.mesh_instances");
  draw_args_ = device_buffer(std::max<std::size_t>(1, initial_args_.size()) * sizeof(gpu::MeshDrawArgs),
                             kAddressed | VK_BUFFER_USAGE_INDIRECT_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT |
                                 VK_BUFFER_USAGE_TRANSFER_SRC_BIT,
                             "crowd.mesh_draw_args");
  for (std::uint32_t s = 0; s < kFrameSlots; ++s)
    readback_[s] = Buffer(context, draw_args_.size(), VK_BUFFER_USAGE_TRANSFER_DST_BIT, MemoryUse::Readback,
                          indexed("crowd.mesh_draw_args.readback", s));
  if (!vertices.empty()) upload(context, vertices_, std::as_bytes(std::span(vertices)));
  if (!indices.empty()) upload(context, indices_, std::as_bytes(std::span(indices)));
  upload(context, joints_, std::as_bytes(std::span(joints)));
  if (kinds_.empty()) return;

  // Textures: the base colour of each mesh kind, or one white texel.
  for (std::size_t m = 0; m < kinds_.size(); ++m) {
    const assets::TextureRgba8& source = meshes[m]->base_color_texture;
    const bool textured = source.width > 0 && source.height > 0;
    const VkExtent2D extent{textured ? static_cast<std::uint32_t>(source.width) : 1u,
                            textured ? static_cast<std::uint32_t>(source.height) : 1u};
    const std::vector<std::uint8_t> white(4, 255);
    const std::span<const std::uint8_t> pixels = textured ? std::span(source.pixels) : std::span(white);
    kinds_[m].texture = std::make_unique<Image>(context, extent, VK_FORMAT_R8G8B8A8_SRGB,
                                                VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT,
                                                VK_IMAGE_ASPECT_COLOR_BIT, indexed("crowd.mesh_texture", m));
    Buffer staging(context, pixels.size(), VK_BUFFER_USAGE_TRANSFER_SRC_BIT, MemoryUse::Staging, "crowd.mesh_texture.staging");
    staging.write(std::as_bytes(pixels));
    OneTimeCommands commands(context, "crowd.mesh_texture.upload");
    const VkImage image = kinds_[m].texture->get();
    image_barrier(commands.get(), image, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
                  VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, {VK_PIPELINE_STAGE_2_NONE, 0},
                  {VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT});
    VkBufferImageCopy region{};
    region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
    region.imageExtent = {extent.width, extent.height, 1};
    vkCmdCopyBufferToImage(commands.get(), staging.get(), image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &region);
    image_barrier(commands.get(), image, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                  VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, {VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT},
                  {VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT, VK_ACCESS_2_SHADER_SAMPLED_READ_BIT});
    commands.submit_and_wait();
  }

  VkSamplerCreateInfo sampler_info{VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO};
  sampler_info.magFilter = VK_FILTER_LINEAR;
  sampler_info.minFilter = VK_FILTER_LINEAR;
  sampler_info.mipmapMode = VK_SAMPLER_MIPMAP_MODE_NEAREST;
  sampler_info.addressModeU = sampler_info.addressModeV = sampler_info.addressModeW = VK_SAMPLER_ADDRESS_MODE_REPEAT;
  sampler_info.maxLod = 0.0f;
  VkSampler sampler = VK_NULL_HANDLE;
  CROWD_VK(vkCreateSampler(context.device(), &sampler_info, nullptr, &sampler));
  sampler_ = {context.device(), sampler, vkDestroySampler};
  context.name(sampler, "crowd.mesh_sampler");

  const VkDescriptorSetLayoutBinding texture_binding{0, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1,
                                                     VK_SHADER_STAGE_FRAGMENT_BIT, nullptr};
  set_layout_ = create_descriptor_set_layout(context, std::span(&texture_binding, 1), "crowd.mesh_set_layout");
  const VkDescriptorPoolSize size{VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, static_cast<std::uint32_t>(kinds_.size())};
  // Sets freed before the pool: see ~SkinnedMeshes.
  pool_ = create_descriptor_pool(context, std::span(&size, 1), static_cast<std::uint32_t>(kinds_.size()),
                                 "crowd.mesh_descriptor_pool");
  const VkDescriptorPool pool = pool_.get();
  for (std::size_t m = 0; m < kinds_.size(); ++m) {
    const VkDescriptorSetLayout layout = set_layout_.get();
    VkDescriptorSetAllocateInfo info{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
    info.descriptorPool = pool;
    info.descriptorSetCount = 1;
    info.pSetLayouts = &layout;
    CROWD_VK(vkAllocateDescriptorSets(context.device(), &info, &kinds_[m].set));
    context.name(kinds_[m].set, indexed("crowd.mesh_set", m));
    const VkDescriptorImageInfo image{sampler, kinds_[m].texture->view(), VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
    VkWriteDescriptorSet write{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
    write.dstSet = kinds_[m].set;
    write.dstBinding = 0;
    write.descriptorCount = 1;
    write.descriptorType = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
    write.pImageInfo = &image;
    vkUpdateDescriptorSets(context.device(), 1, &write, 0, nullptr);
  }

  const std::array<VkDescriptorSetLayout, 2> layouts{crowd_set_layout, set_layout_.get()};
  pipeline_layout_ = create_pipeline_layout(context, layouts, sizeof(MeshPush), "crowd.mesh_pipeline_layout");
  GraphicsPipelineDesc mesh = RenderTarget::pipeline_desc("mesh.vert", "mesh.frag", pipeline_layout_.get());
  mesh_pipeline_ = create_graphics_pipeline(context, mesh, "crowd.meshes");
  GraphicsPipelineDesc shadow = RenderTarget::pipeline_desc("shadow.vert", "shadow.frag", pipeline_layout_.get());
  shadow.depth_write = false;
  shadow.alpha_blend = true;
  shadow_pipeline_ = create_graphics_pipeline(context, shadow, "crowd.mesh_shadows");
}

SkinnedMeshes::~SkinnedMeshes() {
  // Freed explicitly rather than with the pool: Mesa 22.3's lavapipe leaks the debug name of a
  // descriptor set released by destroying its pool (as in ~CrowdRenderer).
  for (const Kind& kind : kinds_)
    if (kind.set) vkFreeDescriptorSets(context_.device(), pool_.get(), 1, &kind.set);
}

void SkinnedMeshes::record_reset(VkCommandBuffer cmd) const {
  if (initial_args_.empty()) return;
  vkCmdUpdateBuffer(cmd, draw_args_.get(), 0, initial_args_.size() * sizeof(gpu::MeshDrawArgs), initial_args_.data());
}

void SkinnedMeshes::record_draws(VkCommandBuffer cmd, VkDescriptorSet crowd_set) const {
  if (kinds_.empty()) return;
  const auto bind = [&](VkPipeline pipeline) {
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline);
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline_layout_.get(), 0, 1, &crowd_set, 0, nullptr);
  };
  const auto push = [&](const Kind& kind) {
    const MeshPush values{kind.joint_base, kind.shadow_radius, kind.instance_base, 0u};
    vkCmdPushConstants(cmd, pipeline_layout_.get(), VK_SHADER_STAGE_ALL, 0, sizeof(values), &values);
  };
  constexpr VkDeviceSize kStride = sizeof(gpu::MeshDrawArgs);
  // Shadows first: they lie on the ground, under everything drawn after them.
  bind(shadow_pipeline_.get());
  for (std::size_t m = 0; m < kinds_.size(); ++m) {
    push(kinds_[m]);
    vkCmdDrawIndirect(cmd, draw_args_.get(), m * kStride + CROWD_MESH_DRAW_ARGS_SHADOW_OFFSET, 1, kStride);
  }
  bind(mesh_pipeline_.get());
  vkCmdBindIndexBuffer(cmd, indices_.get(), 0, VK_INDEX_TYPE_UINT32);
  for (std::size_t m = 0; m < kinds_.size(); ++m) {
    push(kinds_[m]);
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline_layout_.get(), 1, 1, &kinds_[m].set, 0, nullptr);
    vkCmdDrawIndexedIndirect(cmd, draw_args_.get(), m * kStride, 1, kStride);
  }
}

void SkinnedMeshes::record_readback(VkCommandBuffer cmd, std::uint32_t slot) const {
  if (initial_args_.empty()) return;
  const VkBufferCopy copy{0, 0, initial_args_.size() * sizeof(gpu::MeshDrawArgs)};
  vkCmdCopyBuffer(cmd, draw_args_.get(), readback_[slot].get(), 1, &copy);
}

std::uint64_t SkinnedMeshes::triangles(std::uint32_t slot) const {
  std::uint64_t total = 0;
  const auto* args = reinterpret_cast<const gpu::MeshDrawArgs*>(readback_[slot].mapped());
  for (std::size_t m = 0; m < kinds_.size() && args; ++m) total += std::uint64_t{args[m].instance_count} * kinds_[m].triangles;
  return total;
}

std::uint64_t SkinnedMeshes::device_bytes() const {
  std::uint64_t bytes = vertices_.size() + indices_.size() + joints_.size() + instances_.size() + draw_args_.size();
  for (const Kind& kind : kinds_) bytes += std::uint64_t{kind.texture->extent().width} * kind.texture->extent().height * 4;
  return bytes;
}

}  // namespace crowd::engine
