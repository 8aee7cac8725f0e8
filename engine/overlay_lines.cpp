#include "engine/overlay_lines.h"

#include <algorithm>
#include <cmath>

#include "engine/pipeline.h"
#include "engine/render_target.h"
#include "retarget/method/curve_sampling.h"
#include "retarget/method/grid_mapping.h"

namespace crowd::engine {
namespace {

// Samples per curve segment: the mapping bends straight segments, so draw them finely.
constexpr int kSamplesPerSegment = 8;
constexpr int kSamplesPerGridLine = 24;
const glm::vec4 kStoredCurveColor(1.0f, 1.0f, 1.0f, 1.0f);
const glm::vec4 kMappedCurveColor(1.0f, 0.85f, 0.1f, 1.0f);
const glm::vec4 kGridColor(0.1f, 0.9f, 0.9f, 1.0f);
const glm::vec4 kCuspColor(1.0f, 0.2f, 0.8f, 1.0f);
const glm::vec4 kReachColor(0.55f, 0.95f, 0.45f, 1.0f);
constexpr int kCircleSegments = 48;
constexpr float kCuspMarkerSize = 0.04f;  // m, half the arm of a cusp's cross

void add_polyline(std::vector<LineVertex>& out, const std::vector<glm::vec3>& points, glm::vec4 color) {
  for (std::size_t i = 1; i < points.size(); ++i) {
    out.push_back({glm::vec4(points[i - 1], 1.0f), color});
    out.push_back({glm::vec4(points[i], 1.0f), color});
  }
}

// One playback pass of the curve, finely sampled (closed curves include the wrap segment).
std::vector<glm::vec3> curve_samples(const retarget::VectorCurve& curve) {
  const float length = retarget::playback_length(curve);
  const int count = std::max(2, static_cast<int>(curve.vertices.size()) * kSamplesPerSegment);
  std::vector<glm::vec3> points;
  for (int i = 0; i <= count; ++i)
    points.push_back(retarget::sample_vector_curve(curve, length * static_cast<float>(i) / static_cast<float>(count),
                                                   retarget::PlaybackMode::Clamp));
  if (curve.closed) points.push_back(curve.vertices.front().position);
  return points;
}

// A three-armed cross at `center`: visible from any side.
void add_cross(std::vector<LineVertex>& out, glm::vec3 center, float size, glm::vec4 color) {
  for (int axis = 0; axis < 3; ++axis) {
    glm::vec3 arm(0.0f);
    arm[axis] = size;
    out.push_back({glm::vec4(center - arm, 1.0f), color});
    out.push_back({glm::vec4(center + arm, 1.0f), color});
  }
}

}  // namespace

std::vector<LineVertex> overlay_line_vertices(const retarget::Scene& scene, const retarget::CrowdMotion& motion,
                                              std::span<const retarget::Character> characters) {
  std::vector<LineVertex> lines;
  const auto& overlays = scene.overlays;
  if (!scene.motion.enabled) return lines;
  for (std::size_t s = 0; s < overlays.characters.size(); ++s) {
    const auto& character = characters[static_cast<std::size_t>(overlays.characters[s])];
    const auto drives = motion.drives(character.kind);
    for (std::size_t d = 0; d < drives.size(); ++d) {
      const retarget::CharacterRetarget retarget = motion.make_drive(character, d);
      const auto& curve = motion.curve(drives[d].mirrored);
      const auto to_world = [&](glm::vec3 chain_local) {
        return retarget::character_to_world(character, retarget.chain_root + chain_local);
      };
      const std::vector<glm::vec3> samples = curve_samples(curve);
      const bool stored_here = s == 0 && d == 0 && overlays.stored_curve;
      if (stored_here) {
        std::vector<glm::vec3> stored;
        for (const glm::vec3& p : samples) stored.push_back(to_world(p));
        add_polyline(lines, stored, kStoredCurveColor);
      }
      if (overlays.cusps) {
        const float size = kCuspMarkerSize * character.scale;
        for (const auto& vertex : curve.vertices) {
          if (!vertex.cusp) continue;
          if (overlays.mapped_curve) add_cross(lines, to_world(retarget::map_point(retarget.mapping, vertex.position)), size, kCuspColor);
          if (stored_here) add_cross(lines, to_world(vertex.position), size, kCuspColor);
        }
      }
      if (overlays.reach_spheres) {
        // Three great circles of the largest reach about the chain root.
        const float radius = retarget.reach.max_reach;
        for (int plane = 0; plane < 3; ++plane) {
          std::vector<glm::vec3> circle;
          for (int k = 0; k <= kCircleSegments; ++k) {
            const float a = 6.2831853f * static_cast<float>(k) / kCircleSegments;
            glm::vec3 offset(0.0f);
            offset[plane] = radius * std::cos(a);
            offset[(plane + 1) % 3] = radius * std::sin(a);
            circle.push_back(to_world(retarget.reach.root + offset));
          }
          add_polyline(lines, circle, kReachColor);
        }
      }
      if (overlays.mapped_curve) {
        std::vector<glm::vec3> mapped;
        for (const glm::vec3& p : samples) mapped.push_back(to_world(retarget::map_point(retarget.mapping, p)));
        add_polyline(lines, mapped, kMappedCurveColor);
      }
      if (overlays.surface_grid) {
        const auto& surface = retarget.mapping.target();
        const auto& grid = retarget.mapping.target_grid();
        const auto line = [&](glm::vec2 from, glm::vec2 to) {
          std::vector<glm::vec3> points;
          for (int k = 0; k <= kSamplesPerGridLine; ++k) {
            const float f = static_cast<float>(k) / kSamplesPerGridLine;
            points.push_back(to_world(surface.point(from + (to - from) * f)));
          }
          add_polyline(lines, points, kGridColor);
        };
        for (int i = 0; i <= grid.columns; ++i) {
          const glm::vec2 bottom = retarget::grid_node(grid, i, 0), top = retarget::grid_node(grid, i, grid.rows);
          line(bottom, top);
        }
        for (int j = 0; j <= grid.rows; ++j) {
          const glm::vec2 left = retarget::grid_node(grid, 0, j), right = retarget::grid_node(grid, grid.columns, j);
          line(left, right);
        }
      }
    }
  }
  return lines;
}

OverlayLines::OverlayLines(const Context& context, VkDescriptorSetLayout set_layout) : context_(context) {
  layout_ = create_pipeline_layout(context, std::span(&set_layout, 1), sizeof(VkDeviceAddress), "crowd.overlay_layout");
  GraphicsPipelineDesc desc = RenderTarget::pipeline_desc("overlay_line.vert", "overlay_line.frag", layout_.get());
  desc.topology = VK_PRIMITIVE_TOPOLOGY_LINE_LIST;
  desc.depth_write = false;
  pipeline_ = create_graphics_pipeline(context, desc, "crowd.overlay_lines");
}

void OverlayLines::set_lines(const retarget::Scene& scene, const retarget::CrowdMotion& motion,
                             std::span<const retarget::Character> characters) {
  const std::vector<LineVertex> lines = overlay_line_vertices(scene, motion, characters);
  vertex_count_ = static_cast<std::uint32_t>(lines.size());
  vertices_ = Buffer();
  if (lines.empty()) return;
  vertices_ = Buffer(context_, lines.size() * sizeof(LineVertex),
                     VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_SHADER_DEVICE_ADDRESS_BIT,
                     MemoryUse::DeviceLocal, "crowd.overlay_lines");
  upload(context_, vertices_, std::as_bytes(std::span(lines)));
}

void OverlayLines::draw(VkCommandBuffer cmd, VkDescriptorSet set) const {
  if (vertex_count_ == 0) return;
  vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline_.get());
  vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, layout_.get(), 0, 1, &set, 0, nullptr);
  const VkDeviceAddress address = vertices_.address();
  vkCmdPushConstants(cmd, layout_.get(), VK_SHADER_STAGE_ALL, 0, sizeof(address), &address);
  vkCmdDraw(cmd, vertex_count_, 1, 0, 0);
}

}  // namespace crowd::engine
