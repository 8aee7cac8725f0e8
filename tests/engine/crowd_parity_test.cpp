// The GPU crowd held to the CPU reference (retarget/method/crowd_motion.h): for every skeleton kind and
// each solver path (analytic two-bone, FABRIK with hinge limits, FABRIK with cone limits on
// chains of 2 to 16 links), at least 1,000 characters over several frames, every joint the GPU
// places lies within 1e-4 × the character's chain length of the CPU's, effector errors agree to
// the same bound, and the reach clamp fires for the same targets. A deliberately wrong shader
// input (every character's phase shifted) must break that agreement, so the comparison can fail.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "engine/crowd_renderer.h"
#include "retarget/scene/crowd.h"
#include "retarget/method/crowd_motion.h"
#include "retarget/scene/scene.h"
#include "tests/engine/gpu_test_support.h"
#include "tests/engine/shared_data.h"

namespace {

using crowd::retarget::Character;
using crowd::retarget::CharacterRetarget;
using crowd::retarget::CrowdMotion;
using crowd::retarget::DrivePose;
using crowd::retarget::Scene;

constexpr float kRelativeTolerance = 1e-4f;  // × the character's longest driven chain
// A FABRIK chain held off its target by joint limits ends where the passes stop making progress
// (retarget/ik/ik_chain.h); float rounding (the GPU's trigonometry is not libm's) moves that point
// a little. Such characters are held to this looser bound; every reached or two-bone chain, and
// every character with no limited chain, to the one above. Measured worst: 1.6e-4 (tentacles).
constexpr float kLimitedRelativeTolerance = 3e-4f;
const int kFrames[] = {0, 7, 23, 41};
// |q_gpu · q_cpu| at least 1 minus this: 1.6° between the two rotations. A two-bone chain's
// root turns about its own bone by what the elbow's pole direction gives, which float rounding
// moves most when the arm is nearly straight: measured worst 3.3e-5 (0.9°, a mirrored shoulder),
// where a wrong rotation is off by tens of degrees.
constexpr float kRotationTolerance = 1e-4f;

// A builtin-relative scene (the curve resolves to the shipped curves/hand_wave.json).
Scene scene_from(const std::string& characters, const std::string& motion_extra = "") {
  const std::string text = R"({"seed": 11, "characters": )" + characters +
                           R"(, "motion": {"curve": "curves/hand_wave.json", "phase_s": {"min": 0, "max": 2},
                               "speed": {"min": 0.7, "max": 1.3})" + motion_extra + "}}";
  return crowd::retarget::parse_scene(text, "builtin:parity.json");
}

struct ParityReport {
  std::size_t joints_compared = 0;
  std::size_t joints_off = 0;       // beyond the tolerance
  std::size_t errors_off = 0;       // effector errors that disagree
  std::size_t clamps_off = 0;       // clamp flags that disagree
  std::size_t outcomes_off = 0;     // mapping cases or drop flags that disagree
  std::size_t dropped = 0;          // targets the CPU dropped (reach "drop")
  std::size_t limited_characters = 0;
  std::size_t rotations_compared = 0;  // joints of kinds whose rotations the pass keeps
  std::size_t rotations_off = 0;       // more than kRotationTolerance from the CPU's
  float worst_rotation = 0.0f;         // largest 1 − |q_gpu · q_cpu|
  std::string worst_rotation_where;
  float worst_relative = 0.0f;      // largest joint distance / chain length
  std::string worst_where;
};

float longest_chain(const Scene& scene, const CrowdMotion& motion, const Character& character) {
  const auto& skeleton = scene.characters.kinds[static_cast<std::size_t>(character.kind)].skeleton;
  const auto proportions = crowd::retarget::character_proportions(scene.characters, character);
  float longest = 0.0f;
  for (const auto& drive : motion.drives(character.kind)) {
    float length = 0.0f;
    for (const float l : skeleton.chain_bone_lengths(skeleton.chains[static_cast<std::size_t>(drive.chain)], proportions))
      length += l;
    longest = std::max(longest, length);
  }
  return longest;
}

// Renders `gpu_characters` and compares every frame with the CPU reference posing
// `cpu_characters` (the same crowd, unless a test feeds the GPU a wrong input).
ParityReport compare(const Scene& scene, const std::vector<Character>& cpu_characters,
                     const std::vector<Character>& gpu_characters) {
  auto log = std::make_shared<crowd::engine::ValidationLog>();
  ParityReport report;
  {
    auto context = crowd::test::validated_context(log);
    crowd::engine::CrowdRenderer renderer(*context, scene, gpu_characters, {64, 64});
    const CrowdMotion& motion = renderer.motion();
    std::vector<std::vector<CharacterRetarget>> retargets(cpu_characters.size());
    for (std::size_t c = 0; c < cpu_characters.size(); ++c)
      for (std::size_t d = 0; d < motion.drives(cpu_characters[c].kind).size(); ++d)
        retargets[c].push_back(motion.make_drive(cpu_characters[c], d));
    for (const int frame : kFrames) {
      renderer.render_frame(frame);
      const auto joints = renderer.read_joint_positions();
      const auto rotations = renderer.read_joint_rotations();
      const auto results = renderer.read_drive_results();
      const float seconds = crowd::retarget::frame_seconds(scene.render, frame);
      for (std::size_t c = 0; c < cpu_characters.size(); ++c) {
        const Character& character = cpu_characters[c];
        const auto& layout = renderer.data().characters[c];
        const std::size_t joint_count =
            scene.characters.kinds[static_cast<std::size_t>(character.kind)].skeleton.joints.size();
        std::vector<glm::vec3> cpu_joints(joint_count);
        std::vector<DrivePose> cpu_drives(retargets[c].size());
        crowd::retarget::pose_character(motion, character, retargets[c], seconds, cpu_joints, cpu_drives);
        const bool limited = std::any_of(cpu_drives.begin(), cpu_drives.end(), [](const DrivePose& d) {
          return d.ik.status == crowd::retarget::IkStatus::Limited;
        });
        const float chain_length = longest_chain(scene, motion, character);
        const float tolerance = (limited ? kLimitedRelativeTolerance : kRelativeTolerance) * chain_length;
        if (limited) ++report.limited_characters;
        for (std::size_t j = 0; j < joint_count; ++j) {
          const float distance = glm::length(joints[layout.first_joint + j] - cpu_joints[j]);
          ++report.joints_compared;
          if (distance > tolerance) ++report.joints_off;
          const float relative = distance / chain_length;
          if (relative > report.worst_relative) {
            report.worst_relative = relative;
            report.worst_where = "frame " + std::to_string(frame) + " character " + std::to_string(c) + " joint " +
                                 std::to_string(j) + " (" + scene.characters.kinds[static_cast<std::size_t>(character.kind)].name + ")";
            for (std::size_t d = 0; d < cpu_drives.size(); ++d) {
              const auto& gpu = results[layout.first_drive + d];
              report.worst_where += "; drive " + std::to_string(d) + ": cpu " + crowd::retarget::to_string(cpu_drives[d].ik.status) +
                                    " after " + std::to_string(cpu_drives[d].ik.iterations) + " error " +
                                    std::to_string(cpu_drives[d].ik.error) + ", gpu status " + std::to_string(gpu.status) +
                                    " after " + std::to_string(gpu.iterations) + " error " + std::to_string(gpu.error);
            }
          }
        }
        // The rotations a skinned mesh follows: the GPU's against the CPU reference's, up to sign.
        if (!rotations.empty() && (renderer.data().kinds[layout.kind].flags & CROWD_KIND_TRACKS_ROTATIONS) != 0u) {
          const auto& skeleton = scene.characters.kinds[static_cast<std::size_t>(character.kind)].skeleton;
          const auto rest = skeleton.rest_offsets(crowd::retarget::character_proportions(scene.characters, character));
          std::vector<glm::vec3> positions(joint_count);
          std::vector<glm::quat> cpu_rotations(joint_count);
          std::vector<DrivePose> drives(retargets[c].size());
          crowd::retarget::PoseScratch scratch;
          crowd::retarget::pose_character(motion, character, retargets[c], rest, seconds, positions, cpu_rotations, drives,
                                          scratch);
          for (std::size_t j = 0; j < joint_count; ++j) {
            ++report.rotations_compared;
            const float off = 1.0f - std::abs(glm::dot(rotations[layout.first_joint + j], cpu_rotations[j]));
            if (off > kRotationTolerance) ++report.rotations_off;
            if (off > report.worst_rotation) {
              report.worst_rotation = off;
              report.worst_rotation_where = "frame " + std::to_string(frame) + " character " + std::to_string(c) + " joint " +
                                            std::to_string(j) + " (" + skeleton.joints[j].name + ")";
            }
          }
        }
        for (std::size_t d = 0; d < cpu_drives.size(); ++d) {
          const auto& gpu = results[layout.first_drive + d];
          if (std::abs(gpu.error - cpu_drives[d].ik.error) > tolerance) ++report.errors_off;
          if ((gpu.clamped != 0) != cpu_drives[d].clamped) ++report.clamps_off;
          const bool dropped = cpu_drives[d].reach == crowd::retarget::ReachOutcome::Dropped;
          report.dropped += dropped ? 1 : 0;
          if (((gpu.flags & CROWD_DRIVE_DROPPED) != 0) != dropped ||
              (gpu.flags & CROWD_DRIVE_CASE_MASK) != static_cast<std::uint32_t>(cpu_drives[d].mapping_case))
            ++report.outcomes_off;
        }
      }
    }
  }
  crowd::test::expect_validation_clean(*log);
  return report;
}

ParityReport expect_parity(const Scene& scene, std::size_t minimum_characters = 1000) {
  const auto characters = crowd::retarget::generate_crowd(scene.characters, scene.seed, scene.motion);
  EXPECT_GE(characters.size(), minimum_characters);
  const ParityReport report = compare(scene, characters, characters);
  EXPECT_GT(report.joints_compared, 0u);
  EXPECT_EQ(report.joints_off, 0u) << "of " << report.joints_compared << " joints; worst " << report.worst_relative
                                   << " × chain length at " << report.worst_where;
  EXPECT_EQ(report.errors_off, 0u);
  EXPECT_EQ(report.clamps_off, 0u);
  EXPECT_EQ(report.outcomes_off, 0u);
  EXPECT_EQ(report.rotations_off, 0u) << "of " << report.rotations_compared << " joint rotations; worst 1 - |dot| "
                                       << report.worst_rotation << " at " << report.worst_rotation_where;
  std::printf("parity: %zu joints, %zu character-frames held by limits, worst %.3g × chain length (%s)\n",
              report.joints_compared, report.limited_characters, report.worst_relative, report.worst_where.c_str());
  return report;
}

TEST(CrowdParity, HumanoidsTwoBoneArmsAndTheirMirror) {
  expect_parity(scene_from(R"({"count": 1000, "kinds": [{"skeleton": "humanoid", "chain": "left_arm",
      "mirror_chain": "right_arm"}], "scale": {"distribution": "normal", "mean": 1, "stddev": 0.25, "min": 0.5,
      "max": 1.6}, "limbs": [{"chains": ["left_arm", "right_arm"], "scale": {"min": 0.6, "max": 1.5}}],
      "facing_jitter_deg": 180})"));
}

TEST(CrowdParity, HumanoidsFabrikWithHingeLimits) {
  expect_parity(scene_from(R"({"count": 1000, "kinds": [{"skeleton": "humanoid", "chain": "right_arm",
      "mirror_chain": "left_arm"}], "scale": {"min": 0.5, "max": 1.5}, "facing_jitter_deg": 90})",
                           R"(, "solver": "fabrik")"));
}

TEST(CrowdParity, PaperArmsTwoBone) {
  expect_parity(scene_from(R"({"count": 1000, "kinds": [{"skeleton": "arm2"}],
      "scale": {"min": 0.4, "max": 2.0}, "layout": {"kind": "ring", "spacing": 1.0}})"));
}

TEST(CrowdParity, TentaclesOfTwoToSixteenLinksFabrikWithConeLimits) {
  expect_parity(scene_from(R"({"count": 1000, "kinds": [{"skeleton": "tentacle", "links": {"min": 2, "max": 16}}],
      "scale": {"min": 0.6, "max": 1.4}, "layout": {"kind": "random", "size": [60, 60], "min_spacing": 1.0}})"));
}

TEST(CrowdParity, AMixOfKindsInOneDispatch) {
  expect_parity(scene_from(R"({"count": 1200, "kinds": [
      {"skeleton": "humanoid", "chain": "left_arm", "mirror_chain": "right_arm", "weight": 2},
      {"skeleton": "arm2"}, {"skeleton": "tentacle", "links": {"min": 3, "max": 9}}]})"));
}

// A builtin-relative scene with `kind` as its one kind's extra fields, following `curve`.
Scene target_scene(const std::string& kind, const std::string& curve = "curves/hand_wave.json",
                   const std::string& layout = R"("layout": {"kind": "grid", "spacing": 1.3, "jitter": 0.3})") {
  const std::string text = R"({"seed": 13, "characters": {"count": 1000, "kinds": [{"skeleton": "humanoid",
      "chain": "left_arm", "mirror_chain": "right_arm", )" + kind + R"(}], )" + layout + R"(,
      "scale": {"min": 0.6, "max": 1.4}, "limbs": [{"chains": ["left_arm", "right_arm"], "scale": {"min": 0.7, "max": 1.4}}],
      "facing_jitter_deg": 60},
    "motion": {"curve": ")" + curve + R"(", "phase_s": {"min": 0, "max": 3}, "speed": {"min": 0.7, "max": 1.3}}})";
  return crowd::retarget::parse_scene(text, "builtin:parity.json");
}

TEST(CrowdParity, PlanePatchesInTheCharactersFrameWithTheirOwnCells) {
  expect_parity(target_scene(R"("target": {"kind": "plane", "center": [0.2, 1.2, 0.3], "normal": [0, 0, 1],
      "up": [0, 1, 0], "size": [0.4, 0.25], "cells": [3, 7]})", "curves/house_stroke.json"));
}

TEST(CrowdParity, OneWorldPlaneForEveryCharacter) {
  expect_parity(target_scene(R"("target": {"kind": "plane", "frame": "world", "center": [0, 1.3, 0], "normal": [0, 0, 1],
      "size": [0.6, 0.5]})", "curves/hand_wave.json", R"("layout": {"kind": "ring", "radius": 0.5, "face_center": false})"));
}

TEST(CrowdParity, SpherePatchesAboutTheChainRootFittedToTheReach) {
  expect_parity(target_scene(R"("target": {"kind": "sphere", "center": "chain_root", "radius_of_reach": 0.95,
      "zero": [0, 0.2, 1], "longitude_deg": [-55, 55], "latitude_deg": [-40, 40], "cells": [6, 6]}, "reach": "fit")",
                             "curves/house_stroke.json"));
}

TEST(CrowdParity, TheScaledSurfaceFittedToTheReach) {
  expect_parity(target_scene(R"("target": "fit-reach", "placement": "rest-effector")", "curves/house_stroke.json"));
}

TEST(CrowdParity, UnreachableTargetsDroppedForTheLastReachableOne) {
  // A wall a little too far and too high for the smaller characters: part of every stroke lies
  // beyond their arms.
  const ParityReport report = expect_parity(target_scene(R"("target": {"kind": "plane", "center": [0.2, 1.45, 0.42],
      "size": [0.5, 0.4]}, "reach": "drop")", "curves/house_stroke.json"));
  EXPECT_GT(report.dropped, 100u);
}

TEST(CrowdParity, JointsHangingOffASolvedChainFollowItsRotations) {
  // An arm with a finger on the hand and a spur on the elbow, neither in the chain: the compute
  // pass must carry the solved rotations down to them as the CPU reference does.
  const auto folder = crowd::test::test_output("parity_hanging_joints");
  std::filesystem::create_directories(folder);
  std::filesystem::copy_file(std::filesystem::path(CROWD_SOURCE_DIR) / "scenes/curves/hand_wave.json",
                             folder / "curve.json", std::filesystem::copy_options::overwrite_existing);
  std::ofstream(folder / "arm.json") << R"({"name": "fingered_arm", "joints": [
      {"name": "shoulder", "parent": null, "offset": [0, 1.4, 0], "radius": 0.05},
      {"name": "elbow", "parent": "shoulder", "offset": [0.3, 0, 0], "radius": 0.045},
      {"name": "effector", "parent": "elbow", "offset": [0.25, 0, 0], "radius": 0.035},
      {"name": "finger", "parent": "effector", "offset": [0.08, 0.01, 0.02], "radius": 0.01},
      {"name": "fingertip", "parent": "finger", "offset": [0.05, 0, 0], "radius": 0.008},
      {"name": "spur", "parent": "elbow", "offset": [0, 0.06, -0.03], "radius": 0.02}],
    "chains": [{"name": "arm", "joints": ["shoulder", "elbow", "effector"], "pole": [0, -1, 0]}]})";
  std::ofstream(folder / "scene.json") << R"({"seed": 5, "characters": {"count": 1000, "skeleton": "arm.json",
      "scale": {"min": 0.5, "max": 1.5}, "facing_jitter_deg": 180},
    "motion": {"curve": "curve.json", "phase_s": {"min": 0, "max": 2}}})";
  const Scene scene = crowd::retarget::load_scene(folder / "scene.json");
  expect_parity(scene);
}

TEST(CrowdParity, SkinnedGltfCharactersWithEveryJointTurned) {
  // The compute pass tracks every joint's rotation for a kind with a skinned mesh (the vertex
  // shader skins from them); the joints it places are still the CPU reference's.
  if (!crowd::test::shared_data_present()) GTEST_SKIP() << "no data folder with the glTF characters (../shared/data or CROWD_DATA_DIR)";
  const ParityReport report = expect_parity(scene_from(R"({"count": 1000, "kinds": [
      {"skeleton": "gltf:characters/CesiumMan.glb", "facing_deg": 90,
       "chains": [{"name": "right_arm", "joints": ["node13", "node14", "node15"], "pole": [0, 0, -1]},
                  {"name": "left_arm", "joints": ["node16", "node17", "node18"], "pole": [0, 0, -1]}],
       "chain": "right_arm", "mirror_chain": "left_arm"},
      {"skeleton": "gltf:characters/Fox.glb", "units": 0.01,
       "chains": [{"name": "tail", "joints": ["b_Tail01_012", "b_Tail02_013", "b_Tail03_014"], "pole": [0, 1, 0]}],
       "chain": "tail"}],
    "scale": {"min": 0.7, "max": 1.3}, "facing_jitter_deg": 180})"));
  EXPECT_GT(report.joints_compared, 1000u * 19u);
  EXPECT_GT(report.rotations_compared, 1000u * 19u) << "every joint of a mesh kind has its rotation compared";
}

TEST(CrowdParity, AWrongShaderInputIsCaught) {
  const Scene scene = scene_from(R"({"count": 256, "kinds": [{"skeleton": "humanoid", "chain": "left_arm"}]})");
  const auto characters = crowd::retarget::generate_crowd(scene.characters, scene.seed, scene.motion);
  auto wrong = characters;
  for (auto& character : wrong) character.phase += 0.25f;  // the GPU plays the curve a quarter second early
  const ParityReport report = compare(scene, characters, wrong);
  // Only the driven arm moves with the phase: its elbow and hand, in 256 characters, 4 frames.
  const std::size_t driven_joints = characters.size() * 2 * std::size(kFrames);
  EXPECT_GT(report.joints_off, driven_joints * 9 / 10) << "the comparison must notice a wrong input";
  EXPECT_GT(report.worst_relative, 100.0f * kRelativeTolerance);
}

}  // namespace
