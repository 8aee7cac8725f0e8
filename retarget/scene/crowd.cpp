#include "retarget/scene/crowd.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <span>
#include <string>
#include <unordered_map>

#include "retarget/scene/float_text.h"
#include "retarget/scene/input_error.h"
#include "retarget/scene/random.h"

namespace crowd::retarget {
namespace {

// Tints for scenes that give no palette: eight well-separated mid-saturation hues, none so dark
// or so pale that the shading disappears (linear RGB).
constexpr glm::vec3 kDefaultPalette[] = {
    {0.80f, 0.20f, 0.15f}, {0.90f, 0.48f, 0.10f}, {0.85f, 0.72f, 0.18f}, {0.28f, 0.60f, 0.22f},
    {0.10f, 0.52f, 0.52f}, {0.18f, 0.34f, 0.80f}, {0.48f, 0.24f, 0.70f}, {0.86f, 0.40f, 0.60f},
};

// The random layout draws from its own stream, so its variable number of draws cannot shift
// any other property of the crowd.
constexpr std::uint64_t kLayoutStream = 0x9e3779b97f4a7c15ull;
constexpr int kDartsPerCharacter = 100;

std::size_t ceil_sqrt(std::size_t n) {
  auto root = static_cast<std::size_t>(std::sqrt(static_cast<double>(n)));
  while (root * root < n) ++root;
  while (root > 0 && (root - 1) * (root - 1) >= n) --root;
  return root;
}

glm::vec3 grid_position(const LayoutSpec& layout, std::size_t i, std::size_t count) {
  const std::size_t columns = layout.columns > 0 ? static_cast<std::size_t>(layout.columns) : ceil_sqrt(count);
  const std::size_t rows = (count + columns - 1) / columns;
  const std::size_t row = i / columns;
  const std::size_t column = i % columns;
  const std::size_t in_row = std::min(columns, count - row * columns);
  const float x = (static_cast<float>(column) - 0.5f * static_cast<float>(in_row - 1)) * layout.spacing;
  const float z = (0.5f * static_cast<float>(rows - 1) - static_cast<float>(row)) * layout.spacing;
  return layout.center + glm::vec3(x, 0.0f, z);
}

float ring_radius(const LayoutSpec& layout, std::size_t count) {
  return layout.radius > 0.0f ? layout.radius
                              : static_cast<float>(count) * layout.spacing / (2.0f * std::numbers::pi_v<float>);
}

// Dart throwing with a hash grid of cells min_spacing wide: only the 3 × 3 cells around a dart
// can hold a root that is too close.
std::vector<glm::vec3> random_positions(const LayoutSpec& layout, std::size_t count, std::uint64_t seed) {
  Random random(seed ^ kLayoutStream);
  const float cell = std::max(layout.min_spacing, 1e-3f);
  std::unordered_map<std::int64_t, std::vector<std::size_t>> cells;
  const auto key = [](std::int64_t x, std::int64_t z) { return (x << 32) ^ (z & 0xffffffff); };
  std::vector<glm::vec3> positions;
  positions.reserve(count);
  const std::size_t darts = count * kDartsPerCharacter;
  for (std::size_t dart = 0; dart < darts && positions.size() < count; ++dart) {
    const glm::vec3 p = layout.center + glm::vec3(random.symmetric() * 0.5f * layout.width, 0.0f,
                                                  random.symmetric() * 0.5f * layout.depth);
    const auto cx = static_cast<std::int64_t>(std::floor(p.x / cell));
    const auto cz = static_cast<std::int64_t>(std::floor(p.z / cell));
    bool free = true;
    for (std::int64_t dx = -1; dx <= 1 && free; ++dx)
      for (std::int64_t dz = -1; dz <= 1 && free; ++dz)
        if (const auto found = cells.find(key(cx + dx, cz + dz)); found != cells.end())
          for (const std::size_t other : found->second)
            if (glm::length(positions[other] - p) < layout.min_spacing) free = false;
    if (!free) continue;
    cells[key(cx, cz)].push_back(positions.size());
    positions.push_back(p);
  }
  if (positions.size() < count)
    throw InputError("characters.layout: only " + std::to_string(positions.size()) + " of " + std::to_string(count) +
                     " characters fit in the " + float_text(layout.width) + " × " + float_text(layout.depth) +
                     " m rectangle with min_spacing " + float_text(layout.min_spacing) +
                     " m; enlarge \"size\" or lower \"min_spacing\"");
  return positions;
}

std::size_t pick_kind(const std::vector<KindSpec>& kinds, float u) {
  double total = 0.0;
  for (const auto& kind : kinds) total += kind.weight;
  double running = 0.0;
  for (std::size_t k = 0; k < kinds.size(); ++k) {
    running += kinds[k].weight;
    if (static_cast<double>(u) * total < running) return k;
  }
  return kinds.size() - 1;
}

}  // namespace

std::vector<Character> generate_crowd_in(const CharactersSpec& spec, std::uint64_t seed, const MotionSpec& motion) {
  if (spec.count <= 0) return {};
  const auto count = static_cast<std::size_t>(spec.count);
  const LayoutSpec& layout = spec.layout;
  const std::span<const glm::vec3> palette = spec.palette.empty()
                                                 ? std::span<const glm::vec3>(kDefaultPalette)
                                                 : std::span<const glm::vec3>(spec.palette);
  const float jitter_reach = layout.position_jitter * layout.spacing * 0.5f;
  const bool listed = !spec.list.empty();
  std::vector<glm::vec3> scattered;
  if (!listed && layout.kind == LayoutKind::Random) scattered = random_positions(layout, count, seed);
  const float radius = ring_radius(layout, count);

  Random random(seed);
  std::vector<Character> crowd(count);
  for (std::size_t i = 0; i < count; ++i) {
    // A fixed number of draws per character whatever the options, in a fixed order, so that
    // changing one option (say, turning jitter off) leaves every other property of every
    // character as it was. The first five are those of the first scene format.
    const float jitter_x = random.symmetric();
    const float jitter_z = random.symmetric();
    const float heading = random.symmetric();
    const float size = random.unit();
    const std::size_t tint = random.below(palette.size());
    const float size_2 = random.unit();
    const float kind = random.unit();
    const float phase[2] = {random.unit(), random.unit()};
    const float speed[2] = {random.unit(), random.unit()};
    float limb[kMaxLimbGroups][2];
    for (auto& draws : limb) draws[0] = random.unit(), draws[1] = random.unit();

    Character& character = crowd[i];
    character.tint = palette[tint];
    character.phase = motion.phase.sample(phase[0], phase[1]);
    character.speed = motion.speed.sample(speed[0], speed[1]);
    if (listed) {
      const CharacterEntry& entry = spec.list[i];
      character.position = entry.position;
      character.yaw = entry.yaw;
      character.scale = entry.scale;
      character.kind = entry.kind;
      if (entry.tint) character.tint = *entry.tint;
      character.phase = entry.phase;
      character.speed = entry.speed;
      for (std::size_t g = 0; g < entry.limb_scale.size(); ++g) character.limb_scale[g] = entry.limb_scale[g];
      continue;
    }
    const glm::vec3 jitter(jitter_x * jitter_reach, 0.0f, jitter_z * jitter_reach);
    float base_heading = 0.0f;
    switch (layout.kind) {
      case LayoutKind::Grid:
        character.position = grid_position(layout, i, count) + jitter;
        break;
      case LayoutKind::Ring: {
        const float angle = 2.0f * std::numbers::pi_v<float> * static_cast<float>(i) / static_cast<float>(count);
        character.position = layout.center + glm::vec3(radius * std::sin(angle), 0.0f, radius * std::cos(angle)) + jitter;
        if (layout.face_center) base_heading = angle + std::numbers::pi_v<float>;
        break;
      }
      case LayoutKind::Random:
        character.position = scattered[i];
        break;
    }
    character.yaw = base_heading + spec.facing + heading * spec.facing_jitter;
    character.scale = spec.scale.sample(size, size_2);
    character.kind = static_cast<int>(pick_kind(spec.kinds, kind));
    for (std::size_t g = 0; g < spec.limbs.size(); ++g) character.limb_scale[g] = spec.limbs[g].scale.sample(limb[g][0], limb[g][1]);
  }
  return crowd;
}

Proportions character_proportions(const CharactersSpec& spec, const Character& character) {
  const Skeleton& skeleton = spec.kinds.at(static_cast<std::size_t>(character.kind)).skeleton;
  Proportions proportions;
  proportions.bone_scale.assign(skeleton.joints.size(), character.scale);
  for (std::size_t g = 0; g < spec.limbs.size(); ++g)
    for (const std::string& name : spec.limbs[g].chains)
      if (const Chain* chain = skeleton.find_chain(name))
        for (std::size_t i = 1; i < chain->joints.size(); ++i)
          proportions.bone_scale[static_cast<std::size_t>(chain->joints[i])] *= character.limb_scale[g];
  return proportions;
}

std::vector<Character> generate_crowd(const CharactersSpec& spec, std::uint64_t seed, const MotionSpec& motion) {
  try {
    return generate_crowd_in(spec, seed, motion);
  } catch (const InputError& error) {
    // What the layout or a character's proportions refuse is the scene's to fix: name it.
    if (spec.source.empty()) throw;
    throw InputError(spec.source + ": " + error.what());
  }
}

}  // namespace crowd::retarget
