#include "assets/animation_export.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>
#include <gtest/gtest.h>
#include <tiny_gltf.h>
#include <unistd.h>

#include "assets/bvh.h"
#include "assets/bvh_skeleton.h"
#include "assets/gltf_accessors.h"
#include "retarget/scene/crowd.h"
#include "retarget/method/crowd_motion.h"
#include "retarget/scene/scene.h"

namespace crowd::assets {
namespace {

namespace fs = std::filesystem;

constexpr double kRadiansPerDegree = 3.14159265358979323846 / 180.0;

glm::dquat zxy(double z, double x, double y) {
  return glm::angleAxis(z * kRadiansPerDegree, glm::dvec3(0, 0, 1)) *
         glm::angleAxis(x * kRadiansPerDegree, glm::dvec3(1, 0, 0)) *
         glm::angleAxis(y * kRadiansPerDegree, glm::dvec3(0, 1, 0));
}

// The angle (rad) of the rotation between two unit quaternions.
double angle_between(const glm::dquat& a, const glm::dquat& b) {
  const double d = std::min(1.0, std::abs(glm::dot(glm::normalize(a), glm::normalize(b))));
  return 2.0 * std::acos(d);
}

TEST(EulerZxy, RebuildsRandomRotationsToDoublePrecision) {
  std::mt19937_64 random(3);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  double worst = 0.0;
  for (int i = 0; i < 2000; ++i) {
    const glm::dquat q = glm::normalize(glm::dquat(unit(random), unit(random), unit(random), unit(random)));
    const EulerZxy e = euler_zxy_degrees(q);
    EXPECT_LE(std::abs(e.x), 90.0);
    EXPECT_LE(std::abs(e.z), 180.0);
    EXPECT_LE(std::abs(e.y), 180.0);
    worst = std::max(worst, angle_between(zxy(e.z, e.x, e.y), q));
  }
  EXPECT_LT(worst, 1e-7);  // acos near 1 resolves no better than ~1e-8 rad
}

TEST(EulerZxy, GivesBackTheAnglesItWasBuiltFrom) {
  const EulerZxy e = euler_zxy_degrees(zxy(30.0, -40.0, 120.0));
  EXPECT_NEAR(e.z, 30.0, 1e-9);
  EXPECT_NEAR(e.x, -40.0, 1e-9);
  EXPECT_NEAR(e.y, 120.0, 1e-9);
  // Each axis alone, so the order of the three and their signs are pinned down.
  EXPECT_NEAR(euler_zxy_degrees(zxy(0, 0, 25)).y, 25.0, 1e-9);
  EXPECT_NEAR(euler_zxy_degrees(zxy(0, 25, 0)).x, 25.0, 1e-9);
  EXPECT_NEAR(euler_zxy_degrees(zxy(25, 0, 0)).z, 25.0, 1e-9);
}

TEST(EulerZxy, AtGimbalLockPutsTheWholeTurnIntoZ) {
  for (const double x : {90.0, -90.0}) {
    for (const double z : {0.0, 35.0, -150.0}) {
      for (const double y : {0.0, 20.0, 170.0}) {
        const glm::dquat q = zxy(z, x, y);
        const EulerZxy e = euler_zxy_degrees(q);
        EXPECT_NEAR(e.x, x, 1e-6) << z << " " << y;
        EXPECT_EQ(e.y, 0.0) << z << " " << y;
        // Only z ± y is determined: x = +90 gives z + y, x = −90 gives z − y.
        const double turn = std::remainder(z + (x > 0 ? y : -y) - e.z, 360.0);
        EXPECT_NEAR(turn, 0.0, 1e-6) << z << " " << y;
        EXPECT_LT(angle_between(zxy(e.z, e.x, e.y), q), 1e-6) << z << " " << y;
      }
    }
  }
  // A lock as float rotations give it, with rounding in every component, and one just beside it.
  const glm::quat single = glm::quat(zxy(40.0, 90.0, 15.0));
  const EulerZxy e = euler_zxy_degrees(glm::dquat(single));
  EXPECT_EQ(e.y, 0.0);
  EXPECT_LT(angle_between(zxy(e.z, e.x, e.y), glm::dquat(single)), 1e-6);
  const glm::dquat near_lock = zxy(40.0, 89.999, 15.0);
  const EulerZxy n = euler_zxy_degrees(near_lock);
  EXPECT_NEAR(n.y, 15.0, 1e-6);
  EXPECT_LT(angle_between(zxy(n.z, n.x, n.y), near_lock), 1e-7);
}

// Humanoids driving both arms (the mirror chain) and limited tentacles (FABRIK), turned every
// way, with uneven limbs, at several frames.
const char* kSceneJson = R"({"seed": 9, "characters": {"count": 4, "facing_jitter_deg": 180,
    "layout": {"kind": "ring", "radius": 2, "jitter": 0.3},
    "scale": {"min": 0.7, "max": 1.3},
    "kinds": [{"skeleton": "humanoid", "chain": "left_arm", "mirror_chain": "right_arm"},
              {"skeleton": "tentacle", "links": 5}],
    "limbs": [{"chains": ["left_arm", "tentacle"], "scale": {"min": 0.6, "max": 1.4}}]},
  "motion": {"curve": "curves/hand_wave.json", "playback": "loop", "phase_s": {"min": 0, "max": 1.5}},
  "render": {"frames": [3, 9], "fps": 24}})";

class AnimationExport : public ::testing::Test {
 protected:
  AnimationExport()
      : scene_(retarget::parse_scene(kSceneJson, fs::path(CROWD_SOURCE_DIR) / "scenes/export_test.json")),
        crowd_(retarget::generate_crowd(scene_.characters, scene_.seed, scene_.motion)),
        motion_(scene_) {}

  std::vector<int> all_characters() const {
    std::vector<int> all;
    for (std::size_t c = 0; c < crowd_.size(); ++c) all.push_back(static_cast<int>(c));
    return all;
  }
  std::vector<int> frames() const {
    std::vector<int> frames;
    for (int f = scene_.render.first_frame; f <= scene_.render.last_frame; ++f) frames.push_back(f);
    return frames;
  }
  // The CPU reference's world joint positions of `character` at `frame`.
  std::vector<glm::vec3> reference(int character, int frame) const {
    CharacterPoser poser(motion_, crowd_[static_cast<std::size_t>(character)]);
    poser.pose(retarget::frame_seconds(scene_.render, frame));
    return {poser.joints_world().begin(), poser.joints_world().end()};
  }
  const retarget::Skeleton& skeleton(int character) const {
    return scene_.characters.kinds[static_cast<std::size_t>(crowd_[static_cast<std::size_t>(character)].kind)].skeleton;
  }

  retarget::Scene scene_;
  std::vector<retarget::Character> crowd_;
  retarget::CrowdMotion motion_;
};

TEST_F(AnimationExport, TheSceneHasBothKindsAndTheyMove) {
  std::vector<int> kinds;
  for (const auto& c : crowd_) kinds.push_back(c.kind);
  EXPECT_NE(std::count(kinds.begin(), kinds.end(), 0), 0);
  EXPECT_NE(std::count(kinds.begin(), kinds.end(), 1), 0);
  for (int c = 0; c < static_cast<int>(crowd_.size()); ++c) {
    const auto a = reference(c, 3), b = reference(c, 9);
    float moved = 0.0f;
    for (std::size_t j = 0; j < a.size(); ++j) moved = std::max(moved, glm::distance(a[j], b[j]));
    EXPECT_GT(moved, 0.01f) << "character " << c;
  }
}

TEST_F(AnimationExport, GlobalRotationsLeavePositionsAsTheyWereAndRebuildThem) {
  for (std::size_t c = 0; c < crowd_.size(); ++c) {
    const retarget::Character& character = crowd_[c];
    const auto& joints = skeleton(static_cast<int>(c)).joints;
    const auto proportions = retarget::character_proportions(scene_.characters, character);
    const auto offsets = skeleton(static_cast<int>(c)).rest_offsets(proportions);
    std::vector<retarget::CharacterRetarget> retargets;
    for (std::size_t d = 0; d < motion_.drives(character.kind).size(); ++d)
      retargets.push_back(motion_.make_drive(character, d));
    std::vector<glm::vec3> plain(joints.size()), with(joints.size());
    std::vector<glm::quat> rotations(joints.size());
    std::vector<retarget::DrivePose> drives_a(retargets.size()), drives_b(retargets.size());
    retarget::PoseScratch scratch;
    retarget::pose_character(motion_, character, retargets, offsets, 0.4f, plain, drives_a, scratch);
    retarget::pose_character(motion_, character, retargets, offsets, 0.4f, with, rotations, drives_b, scratch);
    for (std::size_t j = 0; j < joints.size(); ++j) {
      EXPECT_EQ(plain[j], with[j]);
      EXPECT_NEAR(glm::length(rotations[j]), 1.0f, 1e-5f);
      if (joints[j].parent < 0) continue;
      // A child hangs off its parent by its offset turned by the parent's rotation, then the yaw.
      const auto p = static_cast<std::size_t>(joints[j].parent);
      const glm::vec3 expected = plain[p] + glm::angleAxis(character.yaw, glm::vec3(0, 1, 0)) * (rotations[p] * offsets[j]);
      EXPECT_LE(glm::distance(plain[j], expected), 2e-6f) << "character " << c << " joint " << j;
    }
    for (std::size_t d = 0; d < retargets.size(); ++d) EXPECT_EQ(drives_a[d].target_world, drives_b[d].target_world);
    std::vector<glm::quat> wrong(joints.size() + 1);
    EXPECT_THROW(retarget::pose_character(motion_, character, retargets, offsets, 0.4f, with, wrong, drives_b, scratch),
                 std::invalid_argument);
  }
}

TEST_F(AnimationExport, BvhReadBackAndPosedMatchesTheCpuReference) {
  const CrowdClip clip = sample_crowd_clip(motion_, crowd_, all_characters(), frames());
  ASSERT_EQ(clip.tracks.size(), crowd_.size());
  float worst = 0.0f;
  for (const CharacterTrack& track : clip.tracks) {
    const retarget::Skeleton& kind = skeleton(track.character);
    const BvhMotion read = parse_bvh(write_bvh(character_bvh(kind, track, clip)), track.name + ".bvh");
    ASSERT_EQ(read.frame_count, static_cast<int>(clip.frames.size()));
    EXPECT_FLOAT_EQ(read.frame_time, 1.0f / 24.0f);
    std::size_t leaves = 0, end_sites = 0;
    for (std::size_t j = 0; j < kind.joints.size(); ++j)
      leaves += std::none_of(kind.joints.begin(), kind.joints.end(),
                             [&](const retarget::Joint& other) { return other.parent == static_cast<int>(j); });
    for (const BvhJoint& joint : read.joints) end_sites += joint.end_site;
    EXPECT_EQ(end_sites, leaves);
    ASSERT_EQ(read.joints.size(), kind.joints.size() + leaves);
    EXPECT_EQ(read.joints[0].channels.size(), 6u);
    // Read back as a skeleton in metres, its offsets are the character's own (bvh_skeleton sets
    // the root's height itself, from the lowest joint).
    const retarget::Skeleton back = bvh_skeleton(read, default_bvh_units(read), "back");
    for (std::size_t j = 0; j < kind.joints.size(); ++j) {
      const int b = back.find(kind.joints[j].name);
      ASSERT_GE(b, 0) << kind.joints[j].name;
      glm::vec3 offset = back.joints[static_cast<std::size_t>(b)].rest_offset;
      if (j == 0) offset.y = track.rest_offsets[0].y;
      EXPECT_EQ(offset, track.rest_offsets[j]) << track.name << " " << kind.joints[j].name;
    }
    for (std::size_t f = 0; f < clip.frames.size(); ++f) {
      const BvhPose pose = bvh_pose(read, static_cast<int>(f));
      const std::vector<glm::vec3> expected = reference(track.character, clip.frames[f]);
      for (std::size_t j = 0; j < kind.joints.size(); ++j) {
        const float error =
            glm::distance(pose.positions[static_cast<std::size_t>(read.find(kind.joints[j].name))], expected[j]);
        worst = std::max(worst, error);
        EXPECT_LE(error, 1e-5f) << track.name << " frame " << clip.frames[f] << " " << kind.joints[j].name;
      }
    }
  }
  RecordProperty("bvh_worst_error_m", std::to_string(worst));
  std::printf("BVH round trip: worst joint error %.3g m\n", static_cast<double>(worst));
}

TEST_F(AnimationExport, BvhNeedsConsecutiveFramesAndTheClipAscendingOnes) {
  const std::vector<int> gappy = {3, 5};
  const CrowdClip clip = sample_crowd_clip(motion_, crowd_, std::vector<int>{0}, gappy);
  EXPECT_THROW(character_bvh(skeleton(0), clip.tracks[0], clip), std::invalid_argument);
  EXPECT_THROW(sample_crowd_clip(motion_, crowd_, std::vector<int>{0}, std::vector<int>{4, 4}), std::invalid_argument);
  EXPECT_THROW(sample_crowd_clip(motion_, crowd_, std::vector<int>{99}, frames()), std::invalid_argument);
}

// A glTF node's local transform, translation then rotation (no scale is written).
struct NodeTransform {
  glm::dvec3 translation{0.0};
  glm::dquat rotation{1.0, 0.0, 0.0, 0.0};
};

class GltfExport : public AnimationExport {
 protected:
  void SetUp() override {
    clip_ = sample_crowd_clip(motion_, crowd_, all_characters(), frames());
    const std::vector<unsigned char> bytes = crowd_glb(scene_, clip_);
    path_ = fs::temp_directory_path() / ("crowd_export_test_" + std::to_string(::getpid()) + ".glb");
    std::ofstream(path_, std::ios::binary).write(reinterpret_cast<const char*>(bytes.data()),
                                                  static_cast<std::streamsize>(bytes.size()));
    tinygltf::TinyGLTF loader;
    std::string error, warning;
    ASSERT_TRUE(loader.LoadBinaryFromFile(&model_, &error, &warning, path_.string())) << error;
    EXPECT_TRUE(warning.empty()) << warning;
  }
  void TearDown() override { fs::remove(path_); }

  // World positions of nodes `first` … `first + count − 1` with `animation` applied at keyframe
  // `key` (animation −1: the default transforms).
  std::vector<glm::vec3> posed(int animation, std::size_t key, int first, std::size_t count) const {
    std::vector<NodeTransform> local(model_.nodes.size());
    std::vector<int> parent(model_.nodes.size(), -1);
    for (std::size_t n = 0; n < model_.nodes.size(); ++n) {
      const tinygltf::Node& node = model_.nodes[n];
      if (node.translation.size() == 3)
        local[n].translation = {node.translation[0], node.translation[1], node.translation[2]};
      if (node.rotation.size() == 4)
        local[n].rotation = glm::dquat(node.rotation[3], node.rotation[0], node.rotation[1], node.rotation[2]);
      for (const int child : node.children) parent[static_cast<std::size_t>(child)] = static_cast<int>(n);
    }
    const std::vector<tinygltf::AnimationChannel> none;
    const auto& channels = animation < 0 ? none : model_.animations[static_cast<std::size_t>(animation)].channels;
    for (const tinygltf::AnimationChannel& channel : channels) {
      const tinygltf::Animation& a = model_.animations[static_cast<std::size_t>(animation)];
      const tinygltf::AnimationSampler& sampler = a.samplers[static_cast<std::size_t>(channel.sampler)];
      const bool rotation = channel.target_path == "rotation";
      const auto values = read_float_accessor(model_, sampler.output,
                                              {"test", "output", rotation ? TINYGLTF_TYPE_VEC4 : TINYGLTF_TYPE_VEC3},
                                              false);
      NodeTransform& t = local[static_cast<std::size_t>(channel.target_node)];
      if (rotation)
        t.rotation = glm::dquat(values[4 * key + 3], values[4 * key], values[4 * key + 1], values[4 * key + 2]);
      else
        t.translation = {values[3 * key], values[3 * key + 1], values[3 * key + 2]};
    }
    std::vector<glm::vec3> world;
    for (std::size_t j = 0; j < count; ++j) {
      glm::dvec3 p(0.0);
      for (int n = first + static_cast<int>(j); n >= 0; n = parent[static_cast<std::size_t>(n)])
        p = local[static_cast<std::size_t>(n)].translation + local[static_cast<std::size_t>(n)].rotation * p;
      world.emplace_back(p);
    }
    return world;
  }

  CrowdClip clip_;
  fs::path path_;
  tinygltf::Model model_;
};

TEST_F(GltfExport, HasASkinMeshAndAnimationPerCharacter) {
  ASSERT_EQ(model_.skins.size(), crowd_.size());
  ASSERT_EQ(model_.animations.size(), crowd_.size());
  EXPECT_EQ(model_.meshes.size(), 2u);  // one per kind, shared by its characters
  std::map<int, int> mesh_of_kind;
  for (std::size_t c = 0; c < crowd_.size(); ++c) {
    const retarget::Skeleton& kind = skeleton(static_cast<int>(c));
    const tinygltf::Skin& skin = model_.skins[c];
    EXPECT_EQ(skin.name, character_export_name(static_cast<int>(c)));
    ASSERT_EQ(skin.joints.size(), kind.joints.size());
    EXPECT_EQ(skin.skeleton, skin.joints[0]);
    EXPECT_EQ(accessor_count(model_, skin.inverseBindMatrices, {"test", "ibm", TINYGLTF_TYPE_MAT4}), kind.joints.size());
    for (std::size_t j = 0; j < kind.joints.size(); ++j)
      EXPECT_EQ(model_.nodes[static_cast<std::size_t>(skin.joints[j])].name, skin.name + "/" + kind.joints[j].name);
    // The node that draws the character: its kind's mesh, its skin.
    const auto body = std::find_if(model_.nodes.begin(), model_.nodes.end(),
                                   [&](const tinygltf::Node& n) { return n.skin == static_cast<int>(c); });
    ASSERT_NE(body, model_.nodes.end());
    EXPECT_EQ(body->name, skin.name);
    const auto [known, added] = mesh_of_kind.emplace(crowd_[c].kind, body->mesh);
    EXPECT_EQ(known->second, body->mesh);
    const tinygltf::Animation& animation = model_.animations[c];
    EXPECT_EQ(animation.name, skin.name);
    ASSERT_EQ(animation.channels.size(), kind.joints.size() + 1);
    EXPECT_EQ(animation.channels[0].target_path, "translation");
    EXPECT_EQ(animation.channels[0].target_node, skin.joints[0]);
    for (std::size_t j = 0; j < kind.joints.size(); ++j) {
      EXPECT_EQ(animation.channels[j + 1].target_path, "rotation");
      EXPECT_EQ(animation.channels[j + 1].target_node, skin.joints[j]);
    }
    for (const tinygltf::AnimationSampler& sampler : animation.samplers) {
      EXPECT_EQ(sampler.interpolation, "LINEAR");
      const auto times = read_float_accessor(model_, sampler.input, {"test", "input", TINYGLTF_TYPE_SCALAR}, false);
      ASSERT_EQ(times.size(), clip_.frames.size());
      for (std::size_t f = 0; f < times.size(); ++f) EXPECT_EQ(times[f], static_cast<float>(clip_.frames[f]) / 24.0f);
    }
  }
  // Each mesh is skinned: joints and weights beside the positions.
  for (const tinygltf::Mesh& mesh : model_.meshes)
    for (const char* attribute : {"POSITION", "NORMAL", "JOINTS_0", "WEIGHTS_0"})
      EXPECT_EQ(mesh.primitives.at(0).attributes.count(attribute), 1u) << attribute;
}

TEST_F(GltfExport, InverseBindMatricesTakeEachJointsRestToTheOrigin) {
  for (std::size_t c = 0; c < crowd_.size(); ++c) {
    const auto rest = skeleton(static_cast<int>(c)).rest_positions();
    const auto m = read_float_accessor(model_, model_.skins[c].inverseBindMatrices, {"test", "ibm", TINYGLTF_TYPE_MAT4},
                                       false);
    for (std::size_t j = 0; j < rest.size(); ++j) {
      const float* a = &m[16 * j];
      const glm::vec3 moved = glm::vec3(a[0], a[1], a[2]) * rest[j].x + glm::vec3(a[4], a[5], a[6]) * rest[j].y +
                              glm::vec3(a[8], a[9], a[10]) * rest[j].z + glm::vec3(a[12], a[13], a[14]);
      EXPECT_LE(glm::length(moved), 1e-6f) << c << " " << j;
    }
  }
}

TEST_F(GltfExport, NodeAnimationPosedMatchesTheCpuReference) {
  float worst = 0.0f;
  for (std::size_t c = 0; c < crowd_.size(); ++c) {
    const std::size_t joints = skeleton(static_cast<int>(c)).joints.size();
    for (std::size_t f = 0; f < clip_.frames.size(); ++f) {
      const auto got = posed(static_cast<int>(c), f, model_.skins[c].joints[0], joints);
      const auto expected = reference(static_cast<int>(c), clip_.frames[f]);
      for (std::size_t j = 0; j < joints; ++j) {
        worst = std::max(worst, glm::distance(got[j], expected[j]));
        EXPECT_LE(glm::distance(got[j], expected[j]), 1e-5f) << "character " << c << " frame " << f << " joint " << j;
      }
    }
  }
  std::printf("glTF node animation: worst joint error %.3g m\n", static_cast<double>(worst));
}

TEST_F(GltfExport, DefaultTransformsStandEachCharacterAtRestWhereItStands) {
  for (std::size_t c = 0; c < crowd_.size(); ++c) {
    const retarget::Character& character = crowd_[c];
    const auto rest = skeleton(static_cast<int>(c)).rest_positions(
        retarget::character_proportions(scene_.characters, character));
    const auto got = posed(-1, 0, model_.skins[c].joints[0], rest.size());
    for (std::size_t j = 0; j < rest.size(); ++j)
      EXPECT_LE(glm::distance(got[j], retarget::character_to_world(character, rest[j])), 1e-5f) << c << " " << j;
  }
}

}  // namespace
}  // namespace crowd::assets
