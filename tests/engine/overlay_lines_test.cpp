// The overlay line list: cusp markers sit on the mapped cusps, reach circles at the reach.
#include <algorithm>

#include <gtest/gtest.h>
#include <glm/glm.hpp>

#include "engine/overlay_lines.h"
#include "retarget/scene/crowd.h"
#include "retarget/method/grid_mapping.h"

namespace {

using namespace crowd;

// Vertices of `lines` with exactly this colour.
std::vector<glm::vec3> of_color(const std::vector<engine::LineVertex>& lines, glm::vec4 color) {
  std::vector<glm::vec3> points;
  for (const auto& v : lines)
    if (v.color == color) points.emplace_back(v.position);
  return points;
}

TEST(OverlayLines, CuspMarkersAndReachCirclesAreWhereTheMethodSays) {
  retarget::Scene scene = retarget::builtin_scene("default");
  scene.characters.count = 3;
  scene.overlays.characters = {1};
  scene.overlays.cusps = false;
  scene.overlays.reach_spheres = false;
  const auto characters = retarget::generate_crowd(scene.characters, scene.seed, scene.motion);
  const retarget::CrowdMotion motion(scene);
  const auto plain = engine::overlay_line_vertices(scene, motion, characters);
  scene.overlays.cusps = true;
  scene.overlays.reach_spheres = true;
  const auto lines = engine::overlay_line_vertices(scene, motion, characters);
  ASSERT_GT(lines.size(), plain.size());

  const auto& character = characters[1];
  const std::size_t drives = motion.drives(character.kind).size();
  const auto cusp_count = std::count_if(scene.motion.curve.vertices.begin(), scene.motion.curve.vertices.end(),
                                        [](const auto& v) { return v.cusp; });
  ASSERT_GT(cusp_count, 0) << "the shipped curve has cusps";
  // Magenta crosses: three arms (6 vertices) per mapped cusp per drive, centred on the cusp.
  const auto crosses = of_color(lines, {1.0f, 0.2f, 0.8f, 1.0f});
  EXPECT_EQ(crosses.size(), 6u * static_cast<std::size_t>(cusp_count) * drives);
  const auto retarget = motion.make_drive(character, 0);
  const auto& cusp = *std::find_if(scene.motion.curve.vertices.begin(), scene.motion.curve.vertices.end(),
                                   [](const auto& v) { return v.cusp; });
  const glm::vec3 centre = retarget::character_to_world(character, retarget.chain_root + retarget::map_point(retarget.mapping, cusp.position));
  EXPECT_LT(glm::length(0.5f * (crosses[0] + crosses[1]) - centre), 1e-5f);
  // Green circles: every point at the chain's largest reach from its root.
  const auto circle = of_color(lines, {0.55f, 0.95f, 0.45f, 1.0f});
  ASSERT_FALSE(circle.empty());
  const glm::vec3 root = retarget::character_to_world(character, retarget.chain_root);
  for (std::size_t i = 0; i < circle.size() / drives; ++i)
    EXPECT_NEAR(glm::length(circle[i] - root), retarget.reach.max_reach, 1e-4f);
}

}  // namespace
