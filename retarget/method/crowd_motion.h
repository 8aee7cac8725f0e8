// The CPU reference of a whole crowd frame: every character of a scene driven by the ONE stored
// curve (paper II.B steps 4–7 and II.B.3 per driven chain, retarget/method/character_retarget.h), then
// posed by forward kinematics into world space. This is the judge the GPU crowd
// (shaders/crowd_pose.comp) is tested against, and what `crowd render --dump-poses` can be
// checked with.
//
// Posing (the paper's T_Bone hierarchy; rest rotations are identity): each joint's global
// rotation is its parent's, except along a solved chain, where the chain's joints take the
// solved positions and rotations G_i (retarget/ik/ik_chain.h); any other joint hangs off its parent
// by its scaled rest offset turned by the parent's global rotation. So a hand's fingers follow a
// solved forearm, and a character whose kind has no motion stands at rest. The character frame
// goes to the world by the character's yaw about +Y, then its position.
#pragma once
#include <span>
#include <vector>

#include <glm/gtc/quaternion.hpp>
#include <glm/vec3.hpp>

#include "retarget/method/character_retarget.h"
#include "retarget/scene/crowd.h"
#include "retarget/scene/scene.h"

namespace crowd::retarget {

// One chain of a kind that the curve drives.
struct DriveSpec {
  int chain = 0;          // index into the kind's skeleton.chains
  bool mirrored = false;  // follows the mirrored curve (retarget/method/curve_mirror.h)
};

// What every character of the crowd shares: the curve and its mirror image, and per kind the
// driven chains. Holds no per-character state, so it is small at any crowd size.
class CrowdMotion {
 public:
  CrowdMotion(const Scene& scene);  // the scene must outlive this

  const Scene& scene() const { return *scene_; }
  const VectorCurve& curve(bool mirrored) const { return mirrored ? mirrored_ : scene_->motion.curve; }
  std::span<const DriveSpec> drives(int kind) const { return drives_.at(static_cast<std::size_t>(kind)); }
  // Drive `d` of `kind` at the skeleton's own proportions: its reach and fit (worked out once here).
  const DriveTemplate& drive_template(int kind, std::size_t d) const {
    return drive_templates_.at(static_cast<std::size_t>(kind)).at(d);
  }
  bool enabled() const { return scene_->motion.enabled; }

  // The per-character retarget of drive `d` of `character`, built on demand (keeping memory
  // O(curve) here): cheap when the character's chain is a scaled copy of its kind's, which every
  // scene's proportions give (the kind's template of reach and fit is scaled); otherwise its
  // reach (tens of milliseconds for a limited FABRIK chain) and fit are worked out anew.
  // Throws InputError for bad proportions.
  CharacterRetarget make_drive(const Character& character, std::size_t d) const;
  // The same with the character's proportions (character_proportions) already worked out.
  CharacterRetarget make_drive(const Character& character, std::size_t d, const Proportions& proportions) const;

 private:
  const Scene* scene_;
  VectorCurve mirrored_;
  std::vector<std::vector<DriveSpec>> drives_;  // per kind
  std::vector<std::vector<DriveTemplate>> drive_templates_;  // per kind, per drive
  CharacterRetargetOptions drive_options(int kind, std::size_t d, const Character* character) const;
};

struct DrivePose {
  glm::vec3 target_world{0.0f};  // after the reach is applied: what the chain was solved for
  bool clamped = false;          // reach == Clamped
  ReachOutcome reach = ReachOutcome::Inside;
  MappingCase mapping_case = MappingCase::Cell;
  IkResult ik;
};

// The character's pose at `seconds` of scene time: world positions of its kind's joints (size
// = joint count) and one DrivePose per drive (size = drives(kind).size()). `retargets` holds the
// character's make_drive results in drive order. Works out the character's rest offsets and
// allocates scratch on every call; the overload below takes both from the caller.
void pose_character(const CrowdMotion& motion, const Character& character, std::span<const CharacterRetarget> retargets,
                    float seconds, std::span<glm::vec3> joints_world, std::span<DrivePose> drives);

// Space pose_character works in, kept by a caller that poses many characters (one per thread):
// once it has grown, posing allocates nothing.
struct PoseScratch {
  std::vector<glm::vec3> local, positions;
  std::vector<glm::quat> global, local_rotations, global_rotations;
  std::vector<char> placed, turned;
};

// The same, for a caller that keeps what does not change between frames: the character's rest
// offsets (`Skeleton::rest_offsets(character_proportions(...))`, one per joint) and the scratch.
void pose_character(const CrowdMotion& motion, const Character& character, std::span<const CharacterRetarget> retargets,
                    std::span<const glm::vec3> rest_offsets, float seconds, std::span<glm::vec3> joints_world,
                    std::span<DrivePose> drives, PoseScratch& scratch);

// The same, also giving every joint's global rotation (size = joint count; empty: not wanted):
// the rotation from the rest pose to the posed joint frame, in the character frame (the
// character's yaw not applied), the frame the joint's children hang in. In the character frame,
// joint j's child k sits at joint j plus rotation[j] · rest_offsets[k] (to float rounding), so the
// local rotation inverse(rotation[parent]) · rotation[j] and the rest offsets reproduce the pose
// by forward kinematics. A joint no chain turns has its parent's rotation (the root: identity);
// a chain's end effector has the rotation of the chain's last bone. Positions and drives are the
// overload's above, bit for bit; nothing is allocated once the scratch has grown.
void pose_character(const CrowdMotion& motion, const Character& character, std::span<const CharacterRetarget> retargets,
                    std::span<const glm::vec3> rest_offsets, float seconds, std::span<glm::vec3> joints_world,
                    std::span<glm::quat> joint_rotations, std::span<DrivePose> drives, PoseScratch& scratch);

// Scene time of a frame (s): frame / fps, in float, as the GPU gets it.
inline float frame_seconds(const RenderSpec& render, int frame) { return static_cast<float>(frame) / render.fps; }

// A character's frame to the world: rotate by yaw about +Y, then translate.
glm::vec3 character_to_world(const Character& character, glm::vec3 p);

}  // namespace crowd::retarget
