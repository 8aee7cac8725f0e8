// Scaling and placement (paper II.B steps 4 and 5, III.C): the stored curve, captured on the
// standard model, is scaled by the bone-length ratio between a target chain and the standard
// model's chain, about the standard model's chain root, and then moved so that its start lies on
// the target's end effector, in the target's chain-root frame.
//
// Decisions where the paper is vague ("calculate the ratio of backbone", "unified the coordinate
// system of the starting point of motion curves and the terminal effector"):
// - The ratio is one number, because a chain's reach is isotropic about its root: its bones give
//   no reason to stretch one surface axis more than another. Two definitions:
//     TotalLength (default): Σ target / Σ standard, the ratio of maximum reaches, so a point at a
//       given fraction of the standard's reach lands at the same fraction of the target's. It
//       works across topologies (the chains may have different bone counts). The bone-length
//       weighted mean of per-bone ratios is the same number, so it is not offered separately.
//     MeanBone: the unweighted mean of per-bone ratios target_i / standard_i (same bone count,
//       every standard bone > 0): every bone has an equal say, so a character with only a long
//       upper arm scales less than one whose every bone grew.
// - The placement offset is fixed once per character: offset = target_effector − scaled start,
//   where the scaled start is the curve's start scaled about the standard root and carried onto
//   the target root. Placement::apply is steps 4 and 5 for one point.
// - Order: scale, place, then map (step 7). GridMapping (retarget/method/grid_mapping.h) folds the
//   scaling and the placement into its target grid and takes points of the stored curve
//   directly: do not apply Placement before map_point. On a plane the mapping of a point equals
//   Placement::apply; on a sphere about the chain root a translation would lift the curve off
//   its reach shell, so there the placement is the rotation about the target root that turns
//   the scaled start's direction onto the effector's (build_target_surface in grid_mapping.h).
#pragma once
#include <span>
#include <string>
#include <string_view>

#include <glm/vec3.hpp>

namespace crowd::retarget {

enum class RatioMethod { TotalLength, MeanBone };

std::string to_string(RatioMethod method);  // "total", "mean-bone"
// Parses "total" or "mean-bone"; anything else is an InputError naming `where` (a field or
// option) and the accepted names.
RatioMethod parse_ratio_method(std::string_view name, const std::string& where);

// The bone-length ratio (dimensionless, > 0) of the target chain to the standard chain, bone
// lengths in metres, root to effector. Throws InputError when a chain is empty, a length is
// negative or not finite, a total is 0, or (MeanBone) the counts differ or a standard bone is 0.
float bone_length_ratio(std::span<const float> target_lengths, std::span<const float> standard_lengths,
                        RatioMethod method = RatioMethod::TotalLength);

// Steps 4 and 5 for one character: curve frame (the standard model's chain-root frame) to the
// target's chain-root frame.
struct Placement {
  float ratio = 1.0f;               // bone-length ratio, > 0
  glm::vec3 standard_root{0.0f};    // curve frame: the scaling centre (standard chain root)
  glm::vec3 target_root{0.0f};      // target frame: where the scaling centre goes (target chain root)
  glm::vec3 curve_start{0.0f};      // curve frame: the curve's start (e_start)
  glm::vec3 offset{0.0f};           // target frame (m): target effector − scale(curve_start)

  // Step 4: target_root + ratio · (p − standard_root).
  glm::vec3 scale(glm::vec3 p) const { return target_root + ratio * (p - standard_root); }
  // Steps 4 and 5: scale(p) + offset; apply(curve_start) is the target's effector.
  glm::vec3 apply(glm::vec3 p) const { return scale(p) + offset; }
  glm::vec3 target_start() const { return apply(curve_start); }
};

struct PlacementInput {
  float ratio = 1.0f;                 // from bone_length_ratio
  glm::vec3 curve_start{0.0f};        // curve frame
  glm::vec3 standard_root{0.0f};      // curve frame; the origin by the curve convention (curve.h)
  glm::vec3 target_root{0.0f};        // target frame
  // Target frame: the target's end effector in the pose the curve starts from (its rest pose
  // when the standard model started from rest).
  glm::vec3 target_effector{0.0f};
};

// Throws InputError when the ratio is not finite and > 0 or a position is not finite.
Placement make_placement(const PlacementInput& input);

}  // namespace crowd::retarget
