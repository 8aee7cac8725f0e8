// The "motion" and "overlays" sections of a scene (format: scenes/README.md): the ONE stored
// curve, how it is played and mapped, and what is drawn over the crowd.
#include <string>
#include <string_view>
#include <vector>

#include "retarget/scene/curve_csv.h"
#include "retarget/method/grid_mapping.h"
#include "retarget/scene/input_error.h"
#include "retarget/scene/physical_limits.h"
#include "retarget/scene/scene_sections.h"

namespace crowd::retarget::scene_detail {

namespace fs = std::filesystem;

namespace {

ChainSolver read_solver(const JsonField& field) {
  const std::string name = field.as_string();
  if (name == "auto") return ChainSolver::Auto;
  if (name == "fabrik") return ChainSolver::Fabrik;
  // CCD stays a CPU reference solver (retarget/ik/ik_ccd.h): the GPU crowd solves with these two.
  field.fail("expected \"auto\" (two-bone for two bones, else FABRIK) or \"fabrik\", got " + field.shown());
}

// "surface" and "grid" refit the stored curve's motion surface and source grid to its vertices,
// as `crowd curve vectorize --surface --grid` would have.
void refit(VectorCurve& curve, const std::optional<JsonField>& surface_field, const std::optional<JsonField>& grid_field) {
  std::vector<glm::vec3> points;
  for (const auto& vertex : curve.vertices) points.push_back(vertex.position);
  if (surface_field) {
    const std::string kind = surface_field->as_string();
    SurfaceFitOptions options;
    if (kind == "plane") options.force = SurfaceKind::Plane;
    else if (kind == "sphere") options.force = SurfaceKind::Sphere;
    else if (kind != "auto") surface_field->fail("expected \"auto\", \"plane\" or \"sphere\", got " + surface_field->shown());
    try {
      curve.surface = fit_motion_surface(points, curve.dimension, glm::vec3(0.0f), options);
    } catch (const InputError& e) {
      surface_field->fail(e.what());
    }
  }
  int rows = curve.grid.rows, columns = curve.grid.columns;
  if (grid_field) {
    if (!grid_field->value().is_array() || grid_field->value().size() != 2)
      grid_field->fail("expected [rows, columns], got " + grid_field->shown());
    const auto cells = grid_field->elements();
    const std::string expected = "a cell count in [1, " + std::to_string(kMaxGridCells) + "]";
    rows = static_cast<int>(cells[0].as_integer(1, kMaxGridCells, expected));
    columns = static_cast<int>(cells[1].as_integer(1, kMaxGridCells, expected));
  }
  try {
    curve.grid = fit_source_grid(curve.surface, points, rows, columns);
  } catch (const InputError& e) {
    (grid_field ? *grid_field : *surface_field).fail(e.what());
  }
}

}  // namespace

MotionSpec read_motion(const JsonField& field, const fs::path& scene_path) {
  field.expect_object({"curve", "samples", "playback", "surface", "grid", "ratio", "solver", "iterations",
                       "tolerance", "phase_s", "speed"});
  MotionSpec motion;
  motion.enabled = true;
  const JsonField curve = field.required("curve");
  const std::string reference = curve.as_string();
  if (!reference.ends_with(".json"))
    curve.fail("expected a stored VectorCurve (.json); make one from samples with `crowd curve vectorize " +
               reference + " -o CURVE.json`");
  const std::string text = read_scene_file(curve, scene_path, "curve file", motion.curve_source);
  motion.curve = parse_vector_curve_json(text, motion.curve_source);
  if (motion.curve.model.bone_lengths.empty())
    curve.fail("the curve has no standard model (model.bone_lengths) to scale characters by");
  if (const auto samples = field.member("samples")) {
    const std::string path = samples->as_string();
    if (!path.ends_with(".csv")) samples->fail("expected the raw samples as a curve CSV (.csv), got \"" + path + "\"");
    const std::string csv = read_scene_file(*samples, scene_path, "samples file", motion.samples_source);
    CurveCsvOptions options;
    options.closed = motion.curve.closed;
    try {
      motion.samples = parse_curve_csv(csv, motion.samples_source, options);
    } catch (const InputError& e) {
      samples->fail(e.what());  // the scene's field, then the CSV's own file and line
    }
    motion.samples->model = motion.curve.model;
  }
  const auto surface = field.member("surface");
  const auto grid = field.member("grid");
  if (surface || grid) refit(motion.curve, surface, grid);
  // The shared parsers word the expectation; the field adds file:line:column.
  if (const auto playback = field.member("playback")) {
    try {
      motion.playback = parse_playback_mode(playback->as_string(), "value");
    } catch (const InputError& e) {
      playback->fail(std::string(e.what()).substr(std::string_view("value: ").size()));
    }
  }
  if (const auto ratio = field.member("ratio")) {
    try {
      motion.ratio = parse_ratio_method(ratio->as_string(), "value");
    } catch (const InputError& e) {
      ratio->fail(std::string(e.what()).substr(std::string_view("value: ").size()));
    }
  }
  if (const auto solver = field.member("solver")) motion.solver = read_solver(*solver);
  if (const auto iterations = field.member("iterations"))
    motion.iterations = static_cast<int>(iterations->as_integer(0, 1024, "an iteration count in [0, 1024]"));
  if (const auto tolerance = field.member("tolerance")) motion.tolerance = tolerance->as_float_in(kMinTolerance, kMaxMagnitude);
  if (const auto phase = field.member("phase_s")) motion.phase = read_distribution(*phase, -1e6f, 1e6f, false);
  if (const auto speed = field.member("speed")) motion.speed = read_distribution(*speed, 0.0f, 100.0f, true);
  return motion;
}

OverlaySpec read_overlays(const JsonField& field, int character_count) {
  field.expect_object({"characters", "stored_curve", "mapped_curve", "surface_grid", "cusps", "reach_spheres"});
  OverlaySpec overlays;
  if (const auto characters = field.member("characters"))
    for (const JsonField& index : characters->elements())
      overlays.characters.push_back(static_cast<int>(index.as_integer(
          0, character_count - 1, "a character index in [0, " + std::to_string(character_count - 1) + "]")));
  if (const auto stored = field.member("stored_curve")) overlays.stored_curve = stored->as_bool();
  if (const auto mapped = field.member("mapped_curve")) overlays.mapped_curve = mapped->as_bool();
  if (const auto grid = field.member("surface_grid")) overlays.surface_grid = grid->as_bool();
  if (const auto cusps = field.member("cusps")) overlays.cusps = cusps->as_bool();
  if (const auto reach = field.member("reach_spheres")) overlays.reach_spheres = reach->as_bool();
  if (overlays.stored_curve && overlays.characters.empty())
    field.fail("stored_curve is drawn at the first selected character: list one in \"characters\"");
  return overlays;
}

}  // namespace crowd::retarget::scene_detail
