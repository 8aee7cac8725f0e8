// The crowd as the GPU reads it (shaders/shared/gpu_types.h), packed once from a scene, its
// characters and the CPU side of the motion (retarget/method/crowd_motion.h): the skeleton table of
// every kind, the chains, the stored curve, and per character its parameters, bone scales and
// driven chains. Memory is O(curve + characters × joints): the curve is stored once.
//
// Every per-character number that make_character_retarget fixes (the target surface and grid,
// the chain root, the reach) is computed here by the CPU reference itself and uploaded, so the
// GPU repeats only the per-frame step, and CPU and GPU cannot disagree on set-up.
#pragma once
#include <cstdint>
#include <span>
#include <vector>

#include "retarget/scene/crowd.h"
#include "retarget/method/crowd_motion.h"
#include "retarget/scene/scene.h"
#include "shaders/shared/gpu_types.h"

namespace crowd::engine {

struct CrowdGpuData {
  std::vector<gpu::SkeletonJoint> skeleton;  // every kind's joints, kind after kind
  std::vector<gpu::KindGpu> kinds;
  std::vector<std::uint32_t> chain_joints;   // joint indices within their kind, per drive
  std::vector<gpu::vec4> curve;              // vertices: xyz position, w time (at least one)
  gpu::MotionUniforms motion{};
  std::vector<gpu::CharacterGpu> characters;
  std::vector<float> bone_scales;            // per character, per joint of its kind
  std::vector<gpu::DriveGpu> drives;         // per character, per drive of its kind
  std::vector<retarget::FitReport> fits;     // per drive, what fitting its target did; empty
                                             // when no kind fits its target to its reach
  std::uint64_t joint_count = 0;             // Σ joints over characters
  std::uint64_t drive_count = 0;             // Σ drives
  std::uint64_t bone_count = 0;              // Σ bones: the most capsules a frame can draw
};

// Throws retarget::InputError when a kind exceeds the GPU crowd's limits (CROWD_MAX_JOINTS
// joints, CROWD_MAX_CHAIN_BONES bones per driven chain) or a character's proportions are bad.
CrowdGpuData pack_crowd(const retarget::Scene& scene, const retarget::CrowdMotion& motion,
                        std::span<const retarget::Character> characters);

}  // namespace crowd::engine
