// Holds shaders/shared/gpu_types.h to one layout on both sides: every member's C++ offsetof
// equals its GLSL Offset decoration in the compiled SPIR-V, and every struct's C++ size equals
// its array stride on the GPU. A member added on one side only, or a missing alignas, fails here.
#include <cstddef>
#include <cstring>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <vulkan/vulkan.h>

#include "shaders/shader_library.h"
#include "shaders/shared/gpu_types.h"
#include "tests/shaders/spirv_reflection.h"

namespace {

using crowd::test::ReflectedStruct;

struct CppMember {
  std::string name;
  std::size_t offset;
};

#define CROWD_MEMBER(Struct, field) CppMember{#field, offsetof(crowd::gpu::Struct, field)}

// The probe's SPIR-V, compiled by the build beside the shipped shaders but not embedded in them.
std::vector<std::uint32_t> probe_spirv() {
  std::ifstream in(CROWD_LAYOUT_PROBE_SPV, std::ios::binary);
  std::vector<char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::vector<std::uint32_t> words(bytes.size() / sizeof(std::uint32_t));
  std::memcpy(words.data(), bytes.data(), words.size() * sizeof(std::uint32_t));
  return words;
}

const std::map<std::string, ReflectedStruct>& probe() {
  static const std::vector<std::uint32_t> words = probe_spirv();
  static const auto structs = crowd::test::reflect_structs(words);
  return structs;
}

TEST(SharedLayout, TheProbeIsBuiltButNotShipped) {
  EXPECT_GT(probe_spirv().size(), 5u) << CROWD_LAYOUT_PROBE_SPV;
  EXPECT_THROW((void)crowd::shaders::spirv("layout_probe.comp"), std::out_of_range);
}

void expect_layout(const std::string& name, std::size_t cpp_size, const std::vector<CppMember>& cpp) {
  const auto found = probe().find(name);
  ASSERT_NE(found, probe().end()) << name << " is not declared in layout_probe.comp";
  const ReflectedStruct& glsl = found->second;
  ASSERT_EQ(glsl.members.size(), cpp.size()) << name << ": member count differs between GLSL and C++";
  for (std::size_t i = 0; i < cpp.size(); ++i) {
    EXPECT_EQ(glsl.members[i].name, cpp[i].name) << name << " member " << i;
    EXPECT_EQ(glsl.members[i].offset, cpp[i].offset) << name << "." << cpp[i].name << " offset";
  }
  if (glsl.array_stride) {
    EXPECT_EQ(*glsl.array_stride, cpp_size) << name << ": C++ sizeof vs GLSL array stride";
  }
  EXPECT_EQ(cpp_size % 16, 0u) << name << ": keep GPU structs a multiple of 16 bytes";
}

TEST(SharedLayout, FrameUniforms) {
  expect_layout("FrameUniforms", sizeof(crowd::gpu::FrameUniforms),
                {CROWD_MEMBER(FrameUniforms, view), CROWD_MEMBER(FrameUniforms, projection), CROWD_MEMBER(FrameUniforms, view_projection), CROWD_MEMBER(FrameUniforms, frustum), CROWD_MEMBER(FrameUniforms, camera_position), CROWD_MEMBER(FrameUniforms, light_direction), CROWD_MEMBER(FrameUniforms, light_color), CROWD_MEMBER(FrameUniforms, sky_color), CROWD_MEMBER(FrameUniforms, ground_color), CROWD_MEMBER(FrameUniforms, grid_color), CROWD_MEMBER(FrameUniforms, background), CROWD_MEMBER(FrameUniforms, time), CROWD_MEMBER(FrameUniforms, lod), CROWD_MEMBER(FrameUniforms, counts), CROWD_MEMBER(FrameUniforms, addresses)});
}

TEST(SharedLayout, BufferAddresses) {
  expect_layout("BufferAddresses", sizeof(crowd::gpu::BufferAddresses),
                {CROWD_MEMBER(BufferAddresses, characters), CROWD_MEMBER(BufferAddresses, bone_scales),
                 CROWD_MEMBER(BufferAddresses, drives), CROWD_MEMBER(BufferAddresses, joints_world),
                 CROWD_MEMBER(BufferAddresses, drive_results), CROWD_MEMBER(BufferAddresses, capsules),
                 CROWD_MEMBER(BufferAddresses, joint_rotations), CROWD_MEMBER(BufferAddresses, mesh_draw_args),
                 CROWD_MEMBER(BufferAddresses, mesh_instances), CROWD_MEMBER(BufferAddresses, mesh_vertices),
                 CROWD_MEMBER(BufferAddresses, mesh_joints), CROWD_MEMBER(BufferAddresses, unused)});
}

TEST(SharedLayout, SurfaceGpu) {
  expect_layout("SurfaceGpu", sizeof(crowd::gpu::SurfaceGpu),
                {CROWD_MEMBER(SurfaceGpu, origin), CROWD_MEMBER(SurfaceGpu, center), CROWD_MEMBER(SurfaceGpu, u_axis), CROWD_MEMBER(SurfaceGpu, v_axis)});
}

TEST(SharedLayout, MotionUniforms) {
  expect_layout("MotionUniforms", sizeof(crowd::gpu::MotionUniforms),
                {CROWD_MEMBER(MotionUniforms, source), CROWD_MEMBER(MotionUniforms, curve_info), CROWD_MEMBER(MotionUniforms, timing), CROWD_MEMBER(MotionUniforms, ik)});
}

TEST(SharedLayout, SkeletonJoint) {
  expect_layout("SkeletonJoint", sizeof(crowd::gpu::SkeletonJoint),
                {CROWD_MEMBER(SkeletonJoint, rest_offset), CROWD_MEMBER(SkeletonJoint, radius), CROWD_MEMBER(SkeletonJoint, parent), CROWD_MEMBER(SkeletonJoint, color_rgba8), CROWD_MEMBER(SkeletonJoint, sphere_radius), CROWD_MEMBER(SkeletonJoint, draws_parent_sphere), CROWD_MEMBER(SkeletonJoint, limit_axis), CROWD_MEMBER(SkeletonJoint, limit_kind), CROWD_MEMBER(SkeletonJoint, limit_min), CROWD_MEMBER(SkeletonJoint, limit_max), CROWD_MEMBER(SkeletonJoint, lod_bone), CROWD_MEMBER(SkeletonJoint, coarse_parent), CROWD_MEMBER(SkeletonJoint, sphere_color_rgba8), CROWD_MEMBER(SkeletonJoint, pad0), CROWD_MEMBER(SkeletonJoint, pad1), CROWD_MEMBER(SkeletonJoint, pad2)});
}

TEST(SharedLayout, KindGpu) {
  expect_layout("KindGpu", sizeof(crowd::gpu::KindGpu),
                {CROWD_MEMBER(KindGpu, joints), CROWD_MEMBER(KindGpu, silhouette), CROWD_MEMBER(KindGpu, flags),
                 CROWD_MEMBER(KindGpu, mesh), CROWD_MEMBER(KindGpu, pad0), CROWD_MEMBER(KindGpu, pad1),
                 CROWD_MEMBER(KindGpu, drives)});
}

TEST(SharedLayout, KindDriveGpu) {
  expect_layout("KindDriveGpu", sizeof(crowd::gpu::KindDriveGpu),
                {CROWD_MEMBER(KindDriveGpu, pole), CROWD_MEMBER(KindDriveGpu, source_grid),
                 CROWD_MEMBER(KindDriveGpu, chain_first), CROWD_MEMBER(KindDriveGpu, chain_bones),
                 CROWD_MEMBER(KindDriveGpu, solver), CROWD_MEMBER(KindDriveGpu, mirrored),
                 CROWD_MEMBER(KindDriveGpu, grid_columns), CROWD_MEMBER(KindDriveGpu, grid_rows),
                 CROWD_MEMBER(KindDriveGpu, reach_mode), CROWD_MEMBER(KindDriveGpu, pad0)});
}

TEST(SharedLayout, CharacterGpu) {
  expect_layout("CharacterGpu", sizeof(crowd::gpu::CharacterGpu),
                {CROWD_MEMBER(CharacterGpu, position), CROWD_MEMBER(CharacterGpu, yaw), CROWD_MEMBER(CharacterGpu, tint), CROWD_MEMBER(CharacterGpu, phase), CROWD_MEMBER(CharacterGpu, bounds_center), CROWD_MEMBER(CharacterGpu, bounds_radius), CROWD_MEMBER(CharacterGpu, kind), CROWD_MEMBER(CharacterGpu, first_joint), CROWD_MEMBER(CharacterGpu, first_drive), CROWD_MEMBER(CharacterGpu, speed)});
}

TEST(SharedLayout, DriveGpu) {
  expect_layout("DriveGpu", sizeof(crowd::gpu::DriveGpu),
                {CROWD_MEMBER(DriveGpu, chain_root), CROWD_MEMBER(DriveGpu, height_scale), CROWD_MEMBER(DriveGpu, target), CROWD_MEMBER(DriveGpu, target_grid), CROWD_MEMBER(DriveGpu, reach),
                 CROWD_MEMBER(DriveGpu, reach_axis)});
}

TEST(SharedLayout, DriveResultGpu) {
  expect_layout("DriveResultGpu", sizeof(crowd::gpu::DriveResultGpu),
                {CROWD_MEMBER(DriveResultGpu, target_world), CROWD_MEMBER(DriveResultGpu, error), CROWD_MEMBER(DriveResultGpu, clamped), CROWD_MEMBER(DriveResultGpu, status), CROWD_MEMBER(DriveResultGpu, iterations), CROWD_MEMBER(DriveResultGpu, flags)});
}

TEST(SharedLayout, StatsPartial) {
  expect_layout("StatsPartial", sizeof(crowd::gpu::StatsPartial),
                {CROWD_MEMBER(StatsPartial, values), CROWD_MEMBER(StatsPartial, counts)});
}

TEST(SharedLayout, CapsuleInstance) {
  expect_layout("CapsuleInstance", sizeof(crowd::gpu::CapsuleInstance),
                {CROWD_MEMBER(CapsuleInstance, a), CROWD_MEMBER(CapsuleInstance, radius),
                 CROWD_MEMBER(CapsuleInstance, b), CROWD_MEMBER(CapsuleInstance, color_rgba8),
                 CROWD_MEMBER(CapsuleInstance, sphere_a), CROWD_MEMBER(CapsuleInstance, sphere_b),
                 CROWD_MEMBER(CapsuleInstance, joint_color_rgba8), CROWD_MEMBER(CapsuleInstance, pad0)});
}

TEST(SharedLayout, DrawArgs) {
  expect_layout("DrawArgs", sizeof(crowd::gpu::DrawArgs),
                {CROWD_MEMBER(DrawArgs, index_count), CROWD_MEMBER(DrawArgs, instance_count),
                 CROWD_MEMBER(DrawArgs, first_index), CROWD_MEMBER(DrawArgs, vertex_offset),
                 CROWD_MEMBER(DrawArgs, first_instance), CROWD_MEMBER(DrawArgs, visible_characters),
                 CROWD_MEMBER(DrawArgs, capsule_count), CROWD_MEMBER(DrawArgs, coarse_characters),
                 CROWD_MEMBER(DrawArgs, distant_characters), CROWD_MEMBER(DrawArgs, skinned_characters), CROWD_MEMBER(DrawArgs, pad1),
                 CROWD_MEMBER(DrawArgs, pad2)});
  // The indirect command must be a prefix that Vulkan reads as VkDrawIndexedIndirectCommand.
  EXPECT_EQ(offsetof(crowd::gpu::DrawArgs, first_instance), offsetof(VkDrawIndexedIndirectCommand, firstInstance));
}

TEST(SharedLayout, MeshVertex) {
  expect_layout("MeshVertex", sizeof(crowd::gpu::MeshVertex),
                {CROWD_MEMBER(MeshVertex, position), CROWD_MEMBER(MeshVertex, u), CROWD_MEMBER(MeshVertex, normal),
                 CROWD_MEMBER(MeshVertex, v), CROWD_MEMBER(MeshVertex, color), CROWD_MEMBER(MeshVertex, weights),
                 CROWD_MEMBER(MeshVertex, joints), CROWD_MEMBER(MeshVertex, pad0), CROWD_MEMBER(MeshVertex, pad1),
                 CROWD_MEMBER(MeshVertex, pad2)});
}

TEST(SharedLayout, MeshJoint) {
  expect_layout("MeshJoint", sizeof(crowd::gpu::MeshJoint),
                {CROWD_MEMBER(MeshJoint, rest_position), CROWD_MEMBER(MeshJoint, scale_joint)});
}

TEST(SharedLayout, MeshDrawArgs) {
  expect_layout("MeshDrawArgs", sizeof(crowd::gpu::MeshDrawArgs),
                {CROWD_MEMBER(MeshDrawArgs, index_count), CROWD_MEMBER(MeshDrawArgs, instance_count),
                 CROWD_MEMBER(MeshDrawArgs, first_index), CROWD_MEMBER(MeshDrawArgs, vertex_offset),
                 CROWD_MEMBER(MeshDrawArgs, first_instance), CROWD_MEMBER(MeshDrawArgs, shadow_vertex_count),
                 CROWD_MEMBER(MeshDrawArgs, shadow_instance_count), CROWD_MEMBER(MeshDrawArgs, shadow_first_vertex),
                 CROWD_MEMBER(MeshDrawArgs, shadow_first_instance), CROWD_MEMBER(MeshDrawArgs, instance_base),
                 CROWD_MEMBER(MeshDrawArgs, pad1), CROWD_MEMBER(MeshDrawArgs, pad2)});
  // Both indirect commands must be where Vulkan reads them: the mesh's at 0, the shadows' at 20.
  EXPECT_EQ(offsetof(crowd::gpu::MeshDrawArgs, first_instance), offsetof(VkDrawIndexedIndirectCommand, firstInstance));
  EXPECT_EQ(offsetof(crowd::gpu::MeshDrawArgs, shadow_vertex_count), std::size_t{CROWD_MESH_DRAW_ARGS_SHADOW_OFFSET});
  EXPECT_EQ(offsetof(crowd::gpu::MeshDrawArgs, shadow_first_instance) - CROWD_MESH_DRAW_ARGS_SHADOW_OFFSET,
            offsetof(VkDrawIndirectCommand, firstInstance));
}

TEST(SharedLayout, EveryEmbeddedShaderIsValidSpirv) {
  for (auto name : crowd::shaders::names()) {
    const auto words = crowd::shaders::spirv(name);
    ASSERT_GT(words.size(), 5u) << name;
    EXPECT_EQ(words[0], 0x07230203u) << name << " does not start with the SPIR-V magic number";
  }
}

}  // namespace
