// A BVH hierarchy as a retarget::Skeleton, so a mocap file's character can stand in a scene or
// serve as the standard model of a curve taken from it (assets/bvh_curve.h).
//
// Contract: one skeleton joint per BVH joint, End Sites included, in the file's order and with
// its names (an End Site is "<parent name>_end", assets/bvh.h). Rest offsets are the BVH OFFSETs
// times `metres_per_unit`, except the root's height: its y is the depth of the rest pose's lowest
// joint below the root, so the rest pose stands with that joint (a toe's End Site) on y = 0. A
// file's root OFFSET is usually zero (its height is in the position channels), while a skeleton's
// root offset is where it stands above its character's origin on the ground
// (scenes/skeletons/humanoid.json's hips are 0.95 m up). The BVH rest pose is the offsets with
// every rotation zero, which is the skeleton's own rest pose (identity rest rotations,
// retarget/scene/skeleton.h); the file's +Y up and +Z forward are the skeleton's. Each joint's radius is
// a tenth of the longest bone meeting there (the bone ending at it and those starting from it),
// at least 1 cm and at most 6 cm. No chains, no limits, no colours.
// Errors (InputError "BVH skeleton NAME: ..."): `metres_per_unit` not finite and > 0, no joints,
// a parent that does not come before its child or a second root, an empty or repeated joint name.
// parse_bvh already rejects a repeated name naming its line; the check here is for motions built
// in code.
#pragma once
#include <string>

#include "assets/bvh.h"
#include "retarget/scene/skeleton.h"

namespace crowd::assets {

retarget::Skeleton bvh_skeleton(const BvhMotion& motion, float metres_per_unit, std::string name);

}  // namespace crowd::assets
