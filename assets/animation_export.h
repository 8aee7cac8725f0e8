// Animation out: a scene's crowd, posed by the CPU reference (retarget/method/crowd_motion.h), as other
// tools read motion: one BVH per character, or one binary glTF (.glb) holding the whole crowd.
//
// What is exported, per character per frame: the root's world position and every joint's LOCAL
// rotation q_local = inverse(q_global_parent) · q_global, where q_global is the joint's global
// rotation from pose_character (character frame, relative to the identity rest pose); the root's
// parent is the world, so its local rotation is the character's yaw about +Y times its own global
// rotation. With the character's own scaled rest offsets (Skeleton::rest_offsets of its
// proportions) these reproduce the CPU reference's world joint positions by forward kinematics:
// a child sits at position[parent] + rotation[parent] · rest_offset, rotation[child] =
// rotation[parent] · q_local[child].
//
// Frames: a strictly ascending list of scene frames; frame f is at scene time f / fps (seconds,
// retarget::frame_seconds). Characters: any subset of the crowd, by index; each is named
// character_export_name(index) in file names, animation, skin and node names.
#pragma once
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include <glm/gtc/quaternion.hpp>
#include <glm/vec3.hpp>

#include "assets/bvh.h"
#include "retarget/scene/crowd.h"
#include "retarget/method/crowd_motion.h"
#include "retarget/scene/scene.h"

namespace crowd::assets {

// "character_00042": the index, at least five digits, so that a folder of a crowd's files sorts
// in crowd order up to 100 000 characters.
std::string character_export_name(int index);

// Poses one character with the CPU reference, frame after frame. Builds the character's drives
// once (CrowdMotion::make_drive; InputError for bad proportions); after the first pose() nothing
// is allocated. The motion and the character must outlive the poser.
class CharacterPoser {
 public:
  CharacterPoser(const retarget::CrowdMotion& motion, const retarget::Character& character);

  // Poses the character at `seconds` of scene time; the spans below then hold that pose.
  void pose(float seconds);
  std::span<const glm::vec3> joints_world() const { return joints_world_; }  // m, world
  // Per joint: its local rotation (unit; the root's relative to the world, the yaw included).
  std::span<const glm::quat> local_rotations() const { return local_; }
  // Per joint: its global rotation in the character frame (pose_character's).
  std::span<const glm::quat> global_rotations() const { return global_; }
  std::span<const glm::vec3> rest_offsets() const { return offsets_; }      // m, scaled
  std::span<const retarget::DrivePose> drives() const { return drives_; }

 private:
  const retarget::CrowdMotion* motion_;
  const retarget::Character* character_;
  std::vector<retarget::CharacterRetarget> retargets_;
  std::vector<glm::vec3> offsets_, joints_world_;
  std::vector<glm::quat> global_, local_;
  std::vector<retarget::DrivePose> drives_;
  retarget::PoseScratch scratch_;
};

// One character's motion over the exported frames.
struct CharacterTrack {
  int character = 0;                       // index in the crowd
  int kind = 0;                            // index into the scene's kinds
  std::string name;                        // character_export_name(character)
  std::vector<float> bone_scales;          // per joint, retarget::character_proportions
  std::vector<glm::vec3> rest_offsets;     // per joint, scaled (m); the root's from the origin
  std::vector<glm::vec3> root_positions;   // per frame, world (m)
  std::vector<glm::quat> local_rotations;  // frame after frame, per joint (unit)
  glm::vec3 placement{0.0f};               // the character's position (world, m)
  float yaw = 0.0f;                        // its heading about +Y (rad)
};

struct CrowdClip {
  std::vector<int> frames;  // strictly ascending
  float fps = 30.0f;        // frames per second (the scene's render.fps)
  std::vector<CharacterTrack> tracks;
};

// Samples `characters` (indices into `crowd`, the scene's generate_crowd result) at `frames`.
// std::invalid_argument for an index outside the crowd or frames that are empty or not strictly
// ascending; InputError for bad proportions.
CrowdClip sample_crowd_clip(const retarget::CrowdMotion& motion, std::span<const retarget::Character> crowd,
                            std::span<const int> characters, std::span<const int> frames);

// Euler angles of a rotation for BVH's "Zrotation Xrotation Yrotation": R = Rz(z) · Rx(x) · Ry(y),
// each a right-handed rotation about that axis, in degrees; x in [-90, 90], z and y in
// [-180, 180]. At gimbal lock (x = ±90°, where only z ± y is determined) y is 0 and z carries the
// whole turn; "at" means cos x < 1e-7, which costs at most 4e-7 rad there. Elsewhere rebuilding R
// from the angles gives the rotation to double precision (z is worked out last, from what x and y
// leave, so no ill-conditioned arcsine or near-zero atan2 decides it).
struct EulerZxy {
  double z = 0.0, x = 0.0, y = 0.0;  // degrees
};
EulerZxy euler_zxy_degrees(const glm::dquat& rotation);

// One character's track as BVH motion in METRES (a file unit is 1 m, the project's own unit, so
// nothing is rescaled on the way out or back: default_bvh_units reads a metre file as metres
// for any character under 10 m tall, whereas a centimetre file of a small skeleton, a tentacle
// standing on its root, would be misread as metres). Joints in the kind's order with its names;
// OFFSETs are the character's scaled rest offsets, the root's included (its height above the
// character's origin, so the file's rest pose stands where the character does at rest; read back
// with bvh_skeleton, every offset but the root's height is the character's again). Every leaf
// joint is closed by an End Site, a stub along its bone as long as the bone's radius (scaled),
// for tools that draw a bone from a joint to its child. Channels: the root "Xposition Yposition Zposition Zrotation Xrotation
// Yrotation", the others "Zrotation Xrotation Yrotation"; the root's positions are its world
// position minus its OFFSET (BVH adds the two); rotations euler_zxy_degrees of the local ones.
// Frame Time 1 / fps; the file's frame k is clip.frames[k], so the frames must be consecutive
// (std::invalid_argument otherwise). InputError ("BVH: ...", from write_bvh's checks) for joint
// names BVH cannot hold: blanks around a name, a line break, a name used twice or that of a
// leaf's End Site ("<leaf>_end").
BvhMotion character_bvh(const retarget::Skeleton& skeleton, const CharacterTrack& track, const CrowdClip& clip);

// The crowd of `clip` as one binary glTF 2.0 file's bytes (.glb), one scene:
//   - per character, its joints as a node hierarchy named "<character>/<joint>" (rest
//     translations, the scaled rest offsets; the root's default transform puts the character at
//     rest where it stands), a skin over them (joints in the kind's order, the root as its
//     skeleton, inverse bind matrices below), and a node "<character>" drawing its kind's mesh
//     with that skin;
//   - per kind with exported characters, one mesh shared by its characters, in the kind's rest
//     pose at scale 1 (character frame): a glTF character's own mesh (assets/gltf_character.h;
//     positions, normals, texture coordinates, its base colours as COLOR_0, weights, no texture)
//     when the kind's skeleton came from one, else a box around each bone of the bone's radius,
//     rigidly bound to the joint the bone leaves (the joint whose rotation turns it);
//   - per character one animation named after it: a rotation channel per joint and a
//     translation channel for the root (world), LINEAR, keyframes at frame / fps seconds.
// A vertex bound to joint j lands at p_j + R_j · s_j (v − rest_j) (rest_j: j's rest position at
// scale 1; s_j: the scale of the bone leaving j, its first child's, a leaf's own), as the GPU
// skins it: the inverse bind matrix of joint j is scale(s_j) · translate(−rest_j). Quaternion
// keyframes are sign-aligned with the previous one, so LINEAR (slerp) takes the short way.
// std::invalid_argument when a track's kind is not the scene's.
std::vector<unsigned char> crowd_glb(const retarget::Scene& scene, const CrowdClip& clip);

}  // namespace crowd::assets
