// The track of one BVH joint as a RawCurve (retarget/method/curve.h): mocap as the paper's initial motion
// curve (II.B.1), captured on the file's own skeleton as the standard model.
//
// Points: for each frame in [first_frame, last_frame], the joint's world position by forward
// kinematics (assets/bvh.h) minus the `relative_to` joint's, in metres (file units ×
// `metres_per_unit`), with the axes chosen by `axes`:
//   - RootHeading (the default): the character frame of that frame: +Y up, +Z the character's
//     heading, the root's forward (its +Z) projected on the ground, so only the root's rotation
//     about +Y is taken out. A wave stays a wave while the body turns; a bow or a lean still moves
//     the hand, as it does on the character. When the root's forward is within about 0.01° of
//     vertical (a dive, a cartwheel) the heading is taken from its up axis instead, the way the
//     back faces.
//   - World: the file's world axes, as they are.
// Times: (frame − first_frame) × frame_time, s. Dimension 3, open.
// Standard model: skeleton = `source`'s stem ("bvh" when it has none), chain =
// "<relative_to>-<joint>", bone_lengths = the lengths (m) of the bones on the path from
// relative_to down to joint (their OFFSETs' lengths × metres_per_unit), root to effector. A bone of
// zero length (CMU's LowerBack, Neck and shoulder joints sit on their parents) adds no reach and
// is left out.
// Errors (InputError "SOURCE: ..." naming the option and the joint): `joint` or `relative_to`
// unknown (the message lists some known names), relative_to not a proper ancestor of joint (it
// lists joint's ancestors), no bone of positive length between them, a frame outside
// [0, frame_count) or first_frame > last_frame, fewer than kMinCurvePoints frames,
// `metres_per_unit` not finite and > 0.
#pragma once
#include <string>

#include "assets/bvh.h"
#include "retarget/method/curve.h"

namespace crowd::assets {

enum class BvhCurveAxes { RootHeading, World };

struct BvhCurveOptions {
  std::string source;        // the BVH's path or name: messages name it, its stem names the model
  std::string joint;         // the effector, e.g. "RightHand"
  std::string relative_to;   // an ancestor of joint, the chain's root, e.g. "RightArm"
  int first_frame = 0;
  int last_frame = -1;       // inclusive; -1: the last frame
  float metres_per_unit = 1.0f;
  BvhCurveAxes axes = BvhCurveAxes::RootHeading;
};

retarget::RawCurve bvh_joint_curve(const BvhMotion& motion, const BvhCurveOptions& options);

// The root's heading at `rotation` (its world rotation): a rotation about +Y only, as above.
glm::quat bvh_root_heading(const glm::quat& rotation);

}  // namespace crowd::assets
