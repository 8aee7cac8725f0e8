// Geometry of a skeleton and a character that the crowd's renderers need and the method does
// not: which joints the coarse level of detail keeps, the one capsule of the distant level, and
// the sphere that holds every pose a character can take (for culling). CPU-only, no GPU types.
#pragma once
#include <span>
#include <vector>

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "retarget/scene/crowd.h"
#include "retarget/method/crowd_motion.h"
#include "retarget/scene/scene.h"
#include "retarget/scene/skeleton.h"

namespace crowd::retarget {

// Which joints the coarse level of detail keeps: the root, leaves, branch points, every joint
// of a driven chain, and joints where the skeleton bends at rest (bones meeting at more than
// about 20°). The rest (a spine segment, a knee between collinear bones) are merged into the
// bone through them.
std::vector<bool> coarse_level_joints(const Skeleton& skeleton, std::span<const DriveSpec> drives);

// The distant level of detail's one upright capsule at scale 1, from the lowest to the highest
// point of the rest pose (joint spheres and bone radii included), as wide as the widest bone.
struct Silhouette {
  float bottom = 0.0f;  // of the capsule's extent above the root (m), never below the ground
  float top = 0.0f;
  float radius = 0.0f;
};
Silhouette rest_silhouette(const Skeleton& skeleton);

// Sphere (xyz centre in the character frame, w radius) around every pose `character` can take:
// its rest pose with its proportions, and each driven chain's reach about the chain root, grown
// by the widest bone or joint sphere.
glm::vec4 character_bounds(const Scene& scene, const CrowdMotion& motion, const Character& character);
// The same with the character's proportions (character_proportions) worked out.
glm::vec4 character_bounds(const Scene& scene, const CrowdMotion& motion, const Character& character,
                           const Proportions& proportions);

}  // namespace crowd::retarget
