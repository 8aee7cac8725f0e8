// Crowd generation: turns a scene's character description into concrete characters.
// Deterministic: the same CharactersSpec and seed give the same characters on every platform
// (our own float conversion from std::mt19937_64 bits; no std:: distributions, whose output
// differs between standard libraries).
#pragma once
#include <array>
#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>

#include "retarget/scene/scene.h"

namespace crowd::retarget {

struct Character {
  glm::vec3 position{0.0f}; // root on the ground (world, m); y is 0 for ground layouts
  float yaw = 0.0f;         // heading about +Y (rad)
  float scale = 1.0f;       // overall scale of the skeleton
  glm::vec3 tint{0.8f};     // linear RGB
  int kind = 0;             // index into CharactersSpec::kinds
  float phase = 0.0f;       // s of curve time added (MotionSpec::phase)
  float speed = 1.0f;       // curve seconds per second (MotionSpec::speed)
  std::array<float, kMaxLimbGroups> limb_scale{1.0f, 1.0f, 1.0f, 1.0f};  // per LimbGroup
};

// One character per spec.count (none for a count <= 0), for a spec as validated by parse_scene;
// `motion` gives phase and speed (a default MotionSpec: 0 and 1).
//
// Grid layout: character i stands in row i / columns, column i % columns (columns 0: the
// smallest n with n * n >= count). Columns run along +X, spacing apart; rows run along -Z, so
// row 0 is the front row on the +Z side the characters face by default. Every row, the shorter
// last one too, is centred on center.x, the rows are centred on center.z, and y is center.y.
// Each root then moves by a random offset in ±position_jitter × spacing / 2 along X and Z.
// Ring layout: character i at angle 2π·i / count on the circle of `radius` (0: count × spacing
// / 2π) about center, starting on +Z; jittered like the grid; with face_center its heading
// turns it toward the centre before facing is added. Random layout: roots drawn uniformly in the
// width × depth rectangle about center, each kept only when no earlier root is closer than
// min_spacing (dart throwing on a spatial hash); when 100 × count draws do not place everyone,
// an InputError says how many fit. An explicit list places each character as written.
// Heading: facing ± facing_jitter. Scale and limb factors: drawn from their distributions.
// Kind: drawn by weight. Tint: a palette entry picked uniformly; an empty palette means the
// default palette listed in scenes/README.md.
std::vector<Character> generate_crowd(const CharactersSpec& spec, std::uint64_t seed, const MotionSpec& motion = {});

// The bone scale factors of `character` for its kind's skeleton (retarget/scene/skeleton.h's
// Proportions): the overall scale times the factor of each limb group holding the bone's chain.
Proportions character_proportions(const CharactersSpec& spec, const Character& character);

}  // namespace crowd::retarget
