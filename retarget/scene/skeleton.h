// A skeleton as data (paper IV.B, the T_Bone structure: the father-son hierarchy of bones, each
// with its length, rotation and translation): named joints, each with its parent, rest offset and
// optional joint limit, and the named IK chains the method drives. Proportions (per-bone scale
// factors) make differently proportioned characters from one skeleton (paper II.B step 4).
//
// Contract: joints are ordered so that every parent precedes its children; joint 0 is the only
// root (parent -1). Offsets are in metres in the parent's frame at scale 1, +Y up, the character
// facing +Z; the root's offset is from the character's origin on the ground (e.g. the hips'
// height). Every joint but the root is the far end of the bone from its parent to it. Rest
// rotations are identity: a bone's length and direction are its rest offset's.
//
// Decisions where the paper is vague: T_Bone's rotation is not stored (rest rotations are
// identity; joint rotations are the IK's output, retarget/ik/ik_chain.h); a chain is a path of
// joints, each the parent of the next, from the chain's root to its end effector; a joint's
// limit bounds its outgoing bone (retarget/ik/joint_limits.h), so it is allowed only on a joint with
// exactly one child.
#pragma once
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <glm/vec3.hpp>

#include "retarget/ik/joint_limits.h"

namespace crowd::retarget {

struct Joint {
  std::string name;
  int parent = -1;                 // index into Skeleton::joints, -1 for the root
  glm::vec3 rest_offset{0.0f};     // from the parent, in the parent's frame (m)
  float radius = 0.04f;            // radius of the bone that ends at this joint (m), > 0
  std::optional<glm::vec3> color;  // of that bone and of this joint's sphere, linear RGB;
                                   // none: the character's tint
  // A marker on this joint (a scene kind's "marker" on its driven effectors): the joint's sphere
  // in its own colour (linear RGB) and radius (m at scale 1, > 0), the bone keeping its colour.
  std::optional<glm::vec3> sphere_color;
  std::optional<float> sphere_radius;
  JointLimit limit;                // bounds the bone to this joint's only child; kind None: free
};

// An IK chain: joints[0] is the chain's root, joints.back() its end effector, and each joint is
// the parent of the next, so the chain has joints.size() - 1 >= 1 bones.
struct Chain {
  std::string name;
  std::vector<int> joints;        // indices into Skeleton::joints
  std::optional<glm::vec3> pole;  // unit, character frame: the way the chain's inner joints
                                  // bend (an elbow's or a knee's direction), for two-bone IK
};

// Per-bone scale factors on top of a skeleton: bone_scale[j] scales joint j's rest offset, the
// bone that ends at j; the root's entry scales its offset from the character's origin (its
// height), so uniform proportions scale the whole rest pose about the origin on the ground.
// An empty list means 1 for every joint (the skeleton as written). Otherwise it has one finite
// factor > 0 per joint; anything else is an InputError from the functions that take it.
struct Proportions {
  std::vector<float> bone_scale;
};

struct Skeleton {
  std::string name;
  std::vector<Joint> joints;
  std::vector<Chain> chains;

  // Index of the joint called `name`, or -1.
  int find(std::string_view joint_name) const;
  // The chain called `name`, or nullptr. The pointer lives as long as this skeleton's `chains`.
  const Chain* find_chain(std::string_view chain_name) const;
  // Rest-pose positions at scale 1 with the character's origin (on the ground) at the world
  // origin: the root sits at its rest_offset.
  std::vector<glm::vec3> rest_positions() const;
  // The same with `proportions` applied.
  std::vector<glm::vec3> rest_positions(const Proportions& proportions) const;
  // Each joint's rest offset scaled by its bone's factor.
  std::vector<glm::vec3> rest_offsets(const Proportions& proportions) const;
  // The lengths (m) of `chain`'s bones, root to end effector, with `proportions` applied:
  // chain.joints.size() - 1 of them. `chain` must belong to this skeleton.
  std::vector<float> chain_bone_lengths(const Chain& chain, const Proportions& proportions = {}) const;
  // Throws InputError unless `proportions` suits this skeleton (see Proportions).
  void check_proportions(const Proportions& proportions) const;
  // Radius of the sphere drawn at `joint` (a valid index): its sphere_radius when it has one,
  // else a little wider than the widest bone meeting there (the bone ending at it and those
  // starting from it; for the root, its own radius stands in for the bone it lacks).
  float joint_sphere_radius(int joint) const;
};

// Every bone of `skeleton` scaled by `scale` (finite, > 0; else InputError).
Proportions uniform_proportions(const Skeleton& skeleton, float scale);

// Parses a skeleton JSON document (format in scenes/README.md). `source` names the document in
// error messages (a file path or "builtin:humanoid"). Throws InputError on anything malformed.
Skeleton parse_skeleton(std::string_view json_text, const std::string& source);

class JsonField;

// Reads "chains" and "limits" in the format above from the JSON object `object` and adds them to
// `skeleton`: for skeletons from other formats (a BVH, a glTF skin), whose chains and limits a
// scene's kind gives. Errors name the object's fields.
void read_chains_and_limits(const JsonField& object, Skeleton& skeleton);

// A skeleton shipped inside the binary ("humanoid", ...), or nullopt.
std::optional<Skeleton> builtin_skeleton(std::string_view name);
// Names of the shipped skeletons, for error messages and --help.
std::vector<std::string> builtin_skeleton_names();

// An upright tentacle of `links` bones (2 … 16; else InputError), for crowds with tentacles of
// mixed lengths: joints "base" (the root, on the ground at the origin), "j1" … "j<links-1>" and
// "tip", each 0.2 m above the last along +Y; bone radii taper linearly from 0.074 m at the base
// to 0.025 m at the tip; every joint but the tip has a 35° cone limit about +Y; one chain,
// "tentacle", from base to tip. make_tentacle(8) is the builtin "tentacle".
Skeleton make_tentacle(int links);

}  // namespace crowd::retarget
