// `crowd curve map`: the stored curve on its source grid beside its mapping onto a character's
// target surface, every vertex and grid-line crossing marked by the mapping case it took, and
// the case (c) construction of one point drawn out (the paper's Figs. 4, 5, 7, 8 and 10).
#include <algorithm>
#include <cmath>
#include <sstream>

#include <glm/geometric.hpp>

#include "retarget/method/character_retarget.h"
#include "retarget/method/curve_sampling.h"
#include "retarget/method/grid_mapping.h"
#include "retarget/scene/input_error.h"
#include "retarget/method/reach_drop.h"
#include "retarget/scene/scene.h"
#include "retarget/scene/skeleton.h"
#include "retarget/scene/text_file.h"
#include "tools/cli_values.h"
#include "tools/curve_figures.h"
#include "tools/figure_support.h"

namespace crowd::tools {

using namespace figures;

namespace {

constexpr int kResampled = 400;

retarget::Skeleton load_skeleton(const std::string& reference) {
  if (reference.ends_with(".json"))
    return retarget::parse_skeleton(retarget::read_text_file(reference, "skeleton file"), reference);
  if (auto builtin = retarget::builtin_skeleton(reference)) return *builtin;
  std::string known;
  for (const auto& name : retarget::builtin_skeleton_names()) known += (known.empty() ? "" : ", ") + name;
  throw retarget::InputError("--skeleton " + reference + ": not a builtin skeleton (" + known + ") nor a .json file");
}

retarget::Proportions parse_proportions(const retarget::Skeleton& skeleton, const std::string& text) {
  try {
    std::size_t used = 0;
    const float uniform = std::stof(text, &used);
    if (used == text.size()) {
      if (!(uniform > 0.0f)) throw retarget::InputError("--proportions " + text + ": a scale must be positive");
      return retarget::uniform_proportions(skeleton, uniform);
    }
  } catch (const std::invalid_argument&) {  // not one number: JOINT=SCALE pairs
  } catch (const std::out_of_range&) {
    throw retarget::InputError("--proportions " + text + ": the scale is out of range");
  }
  retarget::Proportions proportions = retarget::uniform_proportions(skeleton, 1.0f);
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    const auto equals = item.find('=');
    const int joint = equals == std::string::npos ? -1 : skeleton.find(item.substr(0, equals));
    float scale = 0.0f;
    try {
      std::size_t used = 0;
      const std::string value = equals == std::string::npos ? "" : item.substr(equals + 1);
      scale = std::stof(value, &used);
      if (used != value.size()) scale = 0.0f;
    } catch (const std::exception&) {
    }
    if (joint < 0 || !(scale > 0.0f))
      throw retarget::InputError("--proportions: '" + item + "' is not JOINT=SCALE with a joint of " + skeleton.name +
                                 " and a positive scale");
    proportions.bone_scale[static_cast<std::size_t>(joint)] = scale;
  }
  return proportions;
}

retarget::TargetSpec target_spec(const MapFigureOptions& options) {
  retarget::TargetSpec spec = retarget::parse_target_spec(options.target, "--target");
  if (!options.reach.empty()) {
    const retarget::ReachMode mode = retarget::parse_reach_mode(options.reach, "--reach");
    if (options.target == "fit-reach" && mode != retarget::ReachMode::Fit)
      throw retarget::InputError("--reach " + options.reach + ": the target fit-reach fits the reach; leave --reach out");
    spec.reach = mode;
  }
  spec.placement = retarget::parse_start_placement(options.placement, "--placement");
  if (!options.cells.empty()) {
    const auto cells = parse_pair(options.cells, "--cells", "ROWSxCOLUMNS, e.g. 6x8");
    if (cells.first < 1 || cells.first > retarget::kMaxGridCells || cells.second < 1 ||
        cells.second > retarget::kMaxGridCells)
      throw retarget::InputError("--cells " + options.cells + ": expected rows and columns in [1, " +
                                 std::to_string(retarget::kMaxGridCells) + "]");
    spec.rows = cells.first;
    spec.columns = cells.second;
  }
  return spec;
}

// A surface drawn flat (x, y) must be a plane facing ±Z.
bool faces_z(const retarget::MotionSurface& s) {
  return s.kind == retarget::SurfaceKind::Plane && std::abs(glm::cross(s.u_axis, s.v_axis).z) > 1.0f - 1e-5f;
}

// Where the curve crosses the source grid's lines, in curve time: between neighbouring dense
// samples whose chart cell index changes, the crossing by linear interpolation in the chart.
std::vector<float> grid_crossings(const retarget::VectorCurve& curve, const retarget::GridMapping& mapping) {
  const auto& grid = mapping.source_grid();
  const glm::vec2 cell = retarget::cell_size(grid);
  const float length = retarget::playback_length(curve);
  std::vector<float> times;
  glm::vec2 previous{0.0f};
  float previous_time = 0.0f;
  for (int i = 0; i <= 4 * kResampled; ++i) {
    const float t = length * static_cast<float>(i) / (4.0f * kResampled);
    const glm::vec2 uv = mapping.source().chart(retarget::curve_at_local_time(curve, t));
    if (i > 0) {
      for (int axis = 0; axis < 2; ++axis) {
        const float origin = axis == 0 ? grid.u0 : grid.v0;
        const float a = (previous[axis] - origin) / cell[axis], b = (uv[axis] - origin) / cell[axis];
        if (std::floor(a) == std::floor(b)) continue;
        const float line = std::max(std::floor(a), std::floor(b));
        const float f = (line - a) / (b - a);
        times.push_back(previous_time + (t - previous_time) * f);
      }
    }
    previous = uv;
    previous_time = t;
  }
  return times;
}

}  // namespace

void add_map_figure_options(CLI::App& command, MapFigureOptions& options) {
  command.add_option("--skeleton", options.skeleton, "Target skeleton: builtin name or .json file")->capture_default_str();
  command.add_option("--chain", options.chain, "Target chain driven by the curve")->capture_default_str();
  command.add_option("--proportions", options.proportions,
                     "Target bone scales: one number for all, or JOINT=SCALE,... (others 1)")
      ->capture_default_str();
  command.add_option("--ratio", options.ratio, "Bone-length ratio: total | mean-bone")->capture_default_str();
  command.add_option("--target", options.target,
                     "Target surface, as a scene kind's \"target\": scaled | fit-reach | a JSON object such as "
                     "'{\"kind\": \"plane\", \"center\": [0.3, 0, 0.2], \"size\": [0.4, 0.3]}' (scenes/README.md)")
      ->capture_default_str();
  command.add_option("--reach", options.reach, "What unreachable targets do: clamp | drop | fit (default: the target's)");
  command.add_option("--placement", options.placement, "Where the curve's start goes: curve-start | rest-effector")
      ->capture_default_str();
  command.add_option("--cells", options.cells, "Target grid cells ROWSxCOLUMNS (default: the target's or the curve's)");
}

MapFigure map_figure(const retarget::VectorCurve& curve, const MapFigureOptions& options, const std::string& title) {
  const auto skeleton = load_skeleton(options.skeleton);
  const auto* chain = skeleton.find_chain(options.chain);
  if (!chain) throw retarget::InputError("--chain " + options.chain + ": skeleton " + skeleton.name + " has no such chain");
  const auto proportions = parse_proportions(skeleton, options.proportions);
  if (curve.model.bone_lengths.empty())
    throw retarget::InputError(title + ": the curve has no standard model bone lengths to scale by");

  retarget::CharacterRetargetOptions retarget_options;
  retarget_options.ratio = retarget::parse_ratio_method(options.ratio, "--ratio");
  retarget_options.target = target_spec(options);
  const auto character = retarget::make_character_retarget(curve, skeleton, *chain, proportions, retarget_options);
  const auto& mapping = character.mapping;
  const auto& reach = character.reach;

  MapFigure figure;
  figure.ratio = character.ratio;
  for (float l : character.rig.lengths) figure.target_length += l;
  for (float l : curve.model.bone_lengths) figure.standard_length += l;
  figure.target_kind = retarget::to_string(retarget_options.target.kind);
  figure.reach_mode = retarget::to_string(retarget_options.target.reach);
  figure.fit = character.fit;

  // The curve densely in time, mapped, the reach applied as the crowd applies it.
  const float length = retarget::playback_length(curve);
  for (int i = 0; i <= kResampled; ++i) {
    MapPoint p;
    p.time = length * static_cast<float>(i) / static_cast<float>(kResampled);
    p.source = retarget::curve_at_local_time(curve, p.time);
    const retarget::MappedPoint mapped = retarget::map_point_traced(mapping, p.source);
    p.mapped = p.target = mapped.position;
    p.mapping_case = mapped.mapping_case;
    if (retarget_options.target.reach == retarget::ReachMode::Drop) {
      // As a crowd plays it: a closed curve loops (its wrap is behind its start), an open one
      // ping-pongs.
      const auto held = retarget::drop_unreachable(curve, mapping, reach, p.time, retarget::PlaybackMode::Auto, p.mapped);
      p.target = held.target;
      p.reach = held.dropped   ? retarget::ReachOutcome::Dropped
                : held.clamped ? retarget::ReachOutcome::Clamped
                               : retarget::ReachOutcome::Inside;
    } else if (retarget::clamp_to_reach(p.target, reach)) {
      p.reach = retarget::ReachOutcome::Clamped;
    }
    figure.clamped += p.reach == retarget::ReachOutcome::Clamped ? 1 : 0;
    figure.dropped += p.reach == retarget::ReachOutcome::Dropped ? 1 : 0;
    figure.points.push_back(p);
  }

  const Projector project(curve.dimension == 2 && faces_z(mapping.source()) && faces_z(mapping.target()));
  // The points marked by case: every vertex and every crossing of a source grid line.
  struct Marked {
    glm::vec3 source, mapped;
    retarget::MappingCase mapping_case;
  };
  std::vector<Marked> marked;
  for (const auto& v : curve.vertices) {
    const auto m = retarget::map_point_traced(mapping, v.position);
    marked.push_back({v.position, m.position, m.mapping_case});
  }
  for (const float t : grid_crossings(curve, mapping)) {
    const glm::vec3 on_line = retarget::curve_at_local_time(curve, t);
    const auto m = retarget::map_point_traced(mapping, on_line);
    marked.push_back({on_line, m.position, m.mapping_case});
  }
  // Case (a) shown on the source grid's node nearest the curve's start, which is on a node.
  {
    const auto& g = mapping.source_grid();
    const glm::vec2 start = mapping.source().chart(curve.vertices.front().position);
    const glm::vec2 cell = retarget::cell_size(g);
    const glm::vec2 node = glm::clamp(glm::round((start - glm::vec2(g.u0, g.v0)) / cell), glm::vec2(0.0f),
                                      glm::vec2(static_cast<float>(g.columns), static_cast<float>(g.rows)));
    const glm::vec3 on_node = mapping.source().point(retarget::grid_node(g, static_cast<int>(node.x), static_cast<int>(node.y)));
    const auto m = retarget::map_point_traced(mapping, on_node);
    marked.push_back({on_node, m.position, m.mapping_case});
  }
  for (const Marked& m : marked) ++figure.cases[static_cast<std::size_t>(m.mapping_case)];
  figure.marked = static_cast<int>(marked.size());

  // Two panels: the source around the standard root, the target around the target root.
  const glm::vec3 target_root(0.0f);
  Bounds source_bounds, target_bounds;
  for (const auto& p : figure.points) {
    source_bounds.add(project(p.source));
    target_bounds.add(project(p.target));
    target_bounds.add(project(p.mapped));
  }
  const auto grid_corners = [&](const retarget::MotionSurface& s, const retarget::SourceGrid& g, Bounds& b) {
    for (const glm::vec2 uv : {glm::vec2(g.u0, g.v0), glm::vec2(g.u1, g.v0), glm::vec2(g.u0, g.v1), glm::vec2(g.u1, g.v1),
                               0.5f * glm::vec2(g.u0 + g.u1, g.v0 + g.v1)})
      b.add(project(s.point(uv)));
  };
  grid_corners(mapping.source(), mapping.source_grid(), source_bounds);
  grid_corners(mapping.target(), mapping.target_grid(), target_bounds);
  source_bounds.add(project(glm::vec3(0.0f)));
  target_bounds.add(project(target_root));
  const auto& rest = character.rig.rest_positions;
  for (const auto& joint : rest) target_bounds.add(project(joint - character.chain_root));

  const SvgAxes axes = project.flat() ? SvgAxes{true, "x (m)", "y (m)"} : SvgAxes{false, "", ""};
  const std::string view = project.flat() ? "" : " (oblique view)";
  SvgCanvas svg(1280, 680,
                {SvgPanel{source_bounds.lo, source_bounds.hi, axes,
                          "source: " + curve.model.skeleton + "." + curve.model.chain + ", " +
                              retarget::to_string(curve.surface.kind) + view},
                 SvgPanel{target_bounds.lo, target_bounds.hi, axes,
                          "target: " + skeleton.name + "." + chain->name + ", " +
                              (retarget_options.target.kind == retarget::TargetKind::Scaled
                                   ? "scaled " + retarget::to_string(mapping.target().kind)
                                   : figure.target_kind + " patch") +
                              ", reach " + figure.reach_mode + view}});
  svg.title(title + " mapped onto " + skeleton.name + "." + chain->name + ": ratio " + format("%.3f", figure.ratio) + ", " +
            std::to_string(mapping.source_grid().rows) + "x" + std::to_string(mapping.source_grid().columns) + " cells");
  draw_grid(svg, mapping.source(), mapping.source_grid(), project, 0);
  draw_grid(svg, mapping.target(), mapping.target_grid(), project, 1);

  std::vector<glm::dvec2> source_line, mapped_line, target_line;
  for (const auto& p : figure.points) {
    source_line.push_back(project(p.source));
    mapped_line.push_back(project(p.mapped));
    target_line.push_back(project(p.target));
  }
  svg.polyline(source_line, kPolyline, false, 0);
  if (figure.clamped + figure.dropped > 0) svg.polyline(mapped_line, {"#b39ddb", "none", 1.2, 1.0, "4,3"}, false, 1);
  svg.polyline(target_line, kMapped, false, 1);
  for (std::size_t i = 0; i < figure.points.size(); ++i) {
    if (figure.points[i].reach == retarget::ReachOutcome::Clamped) svg.dot(target_line[i], 2.2, kClamped, 1);
    if (figure.points[i].reach == retarget::ReachOutcome::Dropped) svg.dot(target_line[i], 2.2, kDropped, 1);
  }

  // Case (c) drawn out (Fig. 5c) for the vertex inside a cell that sits most in its middle, so
  // that its construction reads.
  const auto& sg_all = mapping.source_grid();
  const glm::vec2 sc_all = retarget::cell_size(sg_all);
  const retarget::CurveVertex* shown = nullptr;
  float best_margin = -1.0f;
  for (const auto& v : curve.vertices) {
    const glm::vec2 f = (mapping.source().chart(v.position) - glm::vec2(sg_all.u0, sg_all.v0)) / sc_all;
    const glm::vec2 inside = f - glm::floor(f);
    const float margin = std::min({inside.x, 1.0f - inside.x, inside.y, 1.0f - inside.y});
    if (retarget::map_point_traced(mapping, v.position).mapping_case == retarget::MappingCase::Cell && margin > best_margin) {
      best_margin = margin;
      shown = &v;
    }
  }
  if (shown) {
    const auto& v = *shown;
    const auto& sg = mapping.source_grid();
    const auto& tg = mapping.target_grid();
    const glm::vec2 sc = retarget::cell_size(sg), tc = retarget::cell_size(tg);
    const glm::vec2 o = mapping.source().chart(v.position);
    const glm::vec2 ij = glm::clamp(glm::floor((o - glm::vec2(sg.u0, sg.v0)) / sc), glm::vec2(0.0f),
                                    glm::vec2(static_cast<float>(sg.columns - 1), static_cast<float>(sg.rows - 1)));
    const glm::vec2 a = glm::vec2(sg.u0, sg.v0) + ij * sc, f = a + sc;
    const glm::vec2 a1 = glm::vec2(tg.u0, tg.v0) + ij * tc, f1 = a1 + tc;
    const glm::vec2 ratio = (o - a) / sc;
    const glm::vec2 b{a.x, o.y}, e{f.x, o.y}, b1{a1.x, a1.y + ratio.y * tc.y}, e1{f1.x, a1.y + ratio.y * tc.y};
    const auto cell = [&](const retarget::MotionSurface& s, glm::vec2 lo, glm::vec2 hi, int panel) {
      svg.polyline(chart_line(s, lo, {hi.x, lo.y}, project), kCell, false, panel);
      svg.polyline(chart_line(s, {hi.x, lo.y}, hi, project), kCell, false, panel);
      svg.polyline(chart_line(s, hi, {lo.x, hi.y}, project), kCell, false, panel);
      svg.polyline(chart_line(s, {lo.x, hi.y}, lo, project), kCell, false, panel);
    };
    cell(mapping.source(), a, f, 0);
    cell(mapping.target(), a1, f1, 1);
    svg.polyline(chart_line(mapping.source(), b, e, project), kConstruction, false, 0);
    svg.polyline(chart_line(mapping.target(), b1, e1, project), kConstruction, false, 1);
    const auto& src = mapping.source();
    const auto& dst = mapping.target();
    for (const auto& [uv, name] : {std::pair{a, "A"}, std::pair{glm::vec2(a.x, f.y), "C"}, std::pair{glm::vec2(f.x, a.y), "D"},
                                   std::pair{f, "F"}, std::pair{b, "B"}, std::pair{e, "E"}, std::pair{o, "O"}})
      svg.label(project(src.point(uv)), name, 11.0, "#c62828", 0);
    const glm::vec2 o1{a1.x + ratio.x * tc.x, b1.y};
    for (const auto& [uv, name] : {std::pair{b1, "B1"}, std::pair{e1, "E1"}, std::pair{o1, "O1"}})
      svg.label(project(dst.point(uv)), name, 11.0, "#c62828", 1);
  }
  // Every marked point by its case, on both sides.
  for (const Marked& m : marked) {
    const MarkerShape shape = m.mapping_case == retarget::MappingCase::Node       ? MarkerShape::Square
                              : m.mapping_case == retarget::MappingCase::GridLine ? MarkerShape::Diamond
                                                                                   : MarkerShape::Dot;
    const SvgStyle& style = m.mapping_case == retarget::MappingCase::Node       ? kNode
                            : m.mapping_case == retarget::MappingCase::GridLine ? kLine
                                                                                 : kInside;
    svg.marker(project(m.source), shape, 3.5, style, 0);
    svg.marker(project(m.mapped), shape, 3.5, style, 1);
  }
  // The target chain at rest, from its root, and each model's root.
  std::vector<glm::dvec2> chain_line;
  for (const auto& joint : rest) chain_line.push_back(project(joint - character.chain_root));
  svg.polyline(chain_line, kChain, false, 1);
  svg.dot(project(glm::vec3(0.0f)), 4.0, kStart, 0);
  svg.label(project(glm::vec3(0.0f)), "standard root", 11.0, "#333", 0);
  svg.dot(project(target_root), 4.0, kStart, 1);
  svg.label(project(target_root), "target root", 11.0, "#333", 1);

  svg.legend("stored curve, source grid", kPolyline);
  svg.legend("mapped curve, target grid", kMapped);
  if (figure.clamped + figure.dropped > 0) svg.legend("mapped, before the reach", {"#b39ddb", "none", 1.2, 1.0, "4,3"});
  svg.legend("target chain at rest", kChain);
  svg.legend("(a) on a node: to its node", kNode, MarkerShape::Square);
  svg.legend("(b) on a grid line: a/b = a1/b1", kLine, MarkerShape::Diamond);
  svg.legend("(c) inside a cell", kInside, MarkerShape::Dot);
  svg.legend("(c): B, E, O to B1, E1, O1", kConstruction);
  if (figure.clamped > 0) svg.legend("clamped into reach", kClamped, true);
  if (figure.dropped > 0) svg.legend("held: last reachable (drop)", kDropped, true);
  figure.svg = svg.finish();
  return figure;
}

}  // namespace crowd::tools
