// The "motion" and "overlays" sections of a scene (retarget/scene/scene_motion.cpp): the one stored
// curve, resolved next to the scene file, refitted on request, and what is drawn over the crowd.
#include <algorithm>
#include <string>
#include <utility>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "retarget/scene/crowd.h"
#include "retarget/method/grid_mapping.h"
#include "retarget/scene/input_error.h"
#include "retarget/method/motion_surface.h"
#include "retarget/scene/scene.h"
#include "retarget/method/vector_curve.h"
#include "tests/retarget/scene_test_support.h"

namespace crowd::retarget {
namespace {

namespace fs = std::filesystem;
using test::hand_wave_text;
using test::scene_error;
using test::scene_file_error;
using ::testing::AllOf;
using ::testing::HasSubstr;
using ::testing::StartsWith;

// A scene with 4 humanoids whose motion section is `motion` (the body of the object).
std::string scene_with_motion(const std::string& motion) {
  std::string text = "{\"characters\": {\"count\": 4},\n \"motion\": {";
  text += motion;
  text += "}}";
  return text;
}

std::vector<glm::vec3> vertex_positions(const VectorCurve& curve) {
  std::vector<glm::vec3> points;
  for (const CurveVertex& vertex : curve.vertices) points.push_back(vertex.position);
  return points;
}

void expect_same_surface(const MotionSurface& a, const MotionSurface& b) {
  EXPECT_EQ(a.kind, b.kind);
  EXPECT_EQ(a.origin, b.origin);
  EXPECT_EQ(a.center, b.center);
  EXPECT_EQ(a.radius, b.radius);
  EXPECT_EQ(a.u_axis, b.u_axis);
  EXPECT_EQ(a.v_axis, b.v_axis);
}

void expect_same_grid(const SourceGrid& a, const SourceGrid& b) {
  EXPECT_EQ(a.rows, b.rows);
  EXPECT_EQ(a.columns, b.columns);
  EXPECT_EQ(a.u0, b.u0);
  EXPECT_EQ(a.u1, b.u1);
  EXPECT_EQ(a.v0, b.v0);
  EXPECT_EQ(a.v1, b.v1);
}

class SceneMotion : public test::TempDirTest {};

TEST(SceneMotionDefaults, NoMotionSectionMeansEveryoneStandsAtRest) {
  const Scene scene = parse_scene(R"({"characters": {"count": 2}})", "s.json");
  EXPECT_FALSE(scene.motion.enabled);
  // The default phase and speed: 0 and 1 for every character.
  for (const Character& c : generate_crowd(scene.characters, scene.seed, scene.motion)) {
    EXPECT_EQ(c.phase, 0.0f);
    EXPECT_EQ(c.speed, 1.0f);
  }
}

TEST_F(SceneMotion, TheCurveIsResolvedRelativeToTheSceneFile) {
  const std::string text = hand_wave_text();
  const fs::path curve_path = write("curves/wave.json", text);
  const fs::path scene_path = write("scenes/s.json", scene_with_motion(R"("curve": "../curves/wave.json")"));
  const Scene scene = load_scene(scene_path);
  ASSERT_TRUE(scene.motion.enabled);
  EXPECT_EQ(scene.motion.curve_source, (dir_ / "scenes" / ".." / "curves" / "wave.json").lexically_normal().string());
  EXPECT_EQ(fs::path(scene.motion.curve_source), curve_path.lexically_normal());
  // The curve as stored: no surface or grid given, so nothing is refitted.
  const VectorCurve stored = parse_vector_curve_json(text, curve_path.string());
  ASSERT_EQ(scene.motion.curve.vertices.size(), stored.vertices.size());
  for (std::size_t v = 0; v < stored.vertices.size(); ++v) {
    EXPECT_EQ(scene.motion.curve.vertices[v].position, stored.vertices[v].position);
    EXPECT_EQ(scene.motion.curve.vertices[v].time, stored.vertices[v].time);
  }
  expect_same_surface(scene.motion.curve.surface, stored.surface);
  expect_same_grid(scene.motion.curve.grid, stored.grid);
  EXPECT_EQ(scene.motion.curve.model.bone_lengths, stored.model.bone_lengths);
  // Defaults of everything else.
  const MotionSpec defaults;
  EXPECT_EQ(scene.motion.playback, defaults.playback);
  EXPECT_EQ(scene.motion.ratio, defaults.ratio);
  EXPECT_EQ(scene.motion.solver, defaults.solver);
  EXPECT_EQ(scene.motion.iterations, defaults.iterations);
  EXPECT_EQ(scene.motion.tolerance, defaults.tolerance);
}

TEST_F(SceneMotion, ReadsPlaybackRatioSolverIterationsAndTolerance) {
  write("wave.json", hand_wave_text());
  const Scene scene = load_scene(write(
      "s.json", scene_with_motion(R"("curve": "wave.json", "playback": "ping-pong", "ratio": "mean-bone",
          "solver": "fabrik", "iterations": 12, "tolerance": 0.002)")));
  EXPECT_EQ(scene.motion.playback, PlaybackMode::PingPong);
  EXPECT_EQ(scene.motion.ratio, RatioMethod::MeanBone);
  EXPECT_EQ(scene.motion.solver, ChainSolver::Fabrik);
  EXPECT_EQ(scene.motion.iterations, 12);
  EXPECT_EQ(scene.motion.tolerance, 0.002f);
}

TEST_F(SceneMotion, ACsvCurveIsRefusedWithTheCommandThatMakesAStoredOne) {
  write("wave.csv", "t,x,y\n0,0,0\n1,1,1\n");
  const fs::path scene = write("s.json", "{\"characters\": {\"count\": 4},\n \"motion\": {\"curve\": \"wave.csv\"}}");
  EXPECT_EQ(scene_file_error(scene), scene.string() +
                                         ":2:22: motion.curve: expected a stored VectorCurve (.json); make one from "
                                         "samples with `crowd curve vectorize wave.csv -o CURVE.json`");
}

TEST_F(SceneMotion, AMissingCurveFileIsNamed) {
  const fs::path scene = write("scenes/s.json", "{\"characters\": {\"count\": 4},\n \"motion\": {\"curve\": \"none.json\"}}");
  const std::string curve = (dir_ / "scenes" / "none.json").string();
  EXPECT_EQ(scene_file_error(scene),
            scene.string() + ":2:22: motion.curve: " + curve + ": cannot open curve file: No such file or directory");
}

TEST_F(SceneMotion, AMalformedCurveNamesTheCurveFileAndLine) {
  const fs::path curve = write("bad.json", "{\n  \"version\": 1,\n  \"dimension\": 3\n  \"closed\": true\n}\n");
  const fs::path scene = write("s.json", scene_with_motion(R"("curve": "bad.json")"));
  EXPECT_THAT(scene_file_error(scene), StartsWith(curve.string() + ":4:"));
  EXPECT_THAT(scene_file_error(scene), HasSubstr("malformed JSON"));

  // Well-formed JSON that is no valid curve names the curve file and the field.
  std::string newer = hand_wave_text();
  newer.replace(newer.find("\"version\": 1"), 12, "\"version\": 7");
  const fs::path future = write("future.json", newer);
  EXPECT_THAT(scene_file_error(write("s2.json", scene_with_motion(R"("curve": "future.json")"))),
              AllOf(StartsWith(future.string() + ":2:"), HasSubstr("version: unsupported version 7")));
}

TEST_F(SceneMotion, ACurveWithoutAStandardModelIsRefused) {
  std::string text = hand_wave_text();
  const std::size_t model = text.find("  \"model\"");
  ASSERT_NE(model, std::string::npos);
  text.erase(model, text.find('\n', model) + 1 - model);
  write("plain.json", text);
  const fs::path scene = write("s.json", scene_with_motion(R"("curve": "plain.json")"));
  EXPECT_THAT(scene_file_error(scene),
              AllOf(StartsWith(scene.string() + ":2:"),
                    HasSubstr("motion.curve: the curve has no standard model (model.bone_lengths)")));
}

TEST_F(SceneMotion, SurfacePlaneRefitsTheSurfaceAndTheGrid) {
  const std::string text = hand_wave_text();
  write("wave.json", text);
  const VectorCurve stored = parse_vector_curve_json(text, "wave.json");
  ASSERT_EQ(stored.surface.kind, SurfaceKind::Sphere);  // as shipped
  const Scene scene = load_scene(write("s.json", scene_with_motion(R"("curve": "wave.json", "surface": "plane")")));
  const VectorCurve& curve = scene.motion.curve;
  EXPECT_EQ(curve.surface.kind, SurfaceKind::Plane);
  const std::vector<glm::vec3> points = vertex_positions(stored);
  SurfaceFitOptions plane;
  plane.force = SurfaceKind::Plane;
  const MotionSurface expected = fit_motion_surface(points, stored.dimension, glm::vec3(0.0f), plane);
  expect_same_surface(curve.surface, expected);
  // The grid follows the new chart, with the stored rows and columns.
  expect_same_grid(curve.grid, fit_source_grid(expected, points, stored.grid.rows, stored.grid.columns));
  // "sphere" and "auto" refit too; the vertices never change.
  const Scene sphere = load_scene(write("s2.json", scene_with_motion(R"("curve": "wave.json", "surface": "sphere")")));
  EXPECT_EQ(sphere.motion.curve.surface.kind, SurfaceKind::Sphere);
  ASSERT_EQ(curve.vertices.size(), stored.vertices.size());
  for (std::size_t v = 0; v < stored.vertices.size(); ++v)
    EXPECT_EQ(curve.vertices[v].position, stored.vertices[v].position);
}

TEST_F(SceneMotion, GridRefitsRowsAndColumnsOnTheStoredSurface) {
  const std::string text = hand_wave_text();
  write("wave.json", text);
  const VectorCurve stored = parse_vector_curve_json(text, "wave.json");
  const Scene scene = load_scene(write("s.json", scene_with_motion(R"("curve": "wave.json", "grid": [4, 6])")));
  const VectorCurve& curve = scene.motion.curve;
  EXPECT_EQ(curve.grid.rows, 4);
  EXPECT_EQ(curve.grid.columns, 6);
  expect_same_surface(curve.surface, stored.surface);
  expect_same_grid(curve.grid, fit_source_grid(stored.surface, vertex_positions(stored), 4, 6));
}

TEST_F(SceneMotion, PhaseAndSpeedDistributionsReachTheCrowd) {
  write("wave.json", hand_wave_text());
  const Scene scene = load_scene(write(
      "s.json", R"({"seed": 4, "characters": {"count": 500},
        "motion": {"curve": "wave.json", "phase_s": {"min": 0.5, "max": 1.5},
                   "speed": {"distribution": "normal", "mean": 1.0, "stddev": 0.1, "min": 0.8, "max": 1.2}}})"));
  EXPECT_EQ(scene.motion.phase.min, 0.5f);
  EXPECT_EQ(scene.motion.phase.max, 1.5f);
  EXPECT_EQ(scene.motion.speed.kind, DistributionKind::Normal);
  const auto crowd = generate_crowd(scene.characters, scene.seed, scene.motion);
  float phase_low = 10.0f, phase_high = -10.0f, speed_low = 10.0f, speed_high = -10.0f;
  double speed_sum = 0.0;
  for (const Character& c : crowd) {
    EXPECT_GE(c.phase, 0.5f);
    EXPECT_LE(c.phase, 1.5f);
    EXPECT_GE(c.speed, 0.8f);
    EXPECT_LE(c.speed, 1.2f);
    phase_low = std::min(phase_low, c.phase);
    phase_high = std::max(phase_high, c.phase);
    speed_low = std::min(speed_low, c.speed);
    speed_high = std::max(speed_high, c.speed);
    speed_sum += c.speed;
  }
  EXPECT_LT(phase_low, 0.52f);
  EXPECT_GT(phase_high, 1.48f);
  EXPECT_LT(speed_low, 0.85f);
  EXPECT_GT(speed_high, 1.15f);
  EXPECT_NEAR(speed_sum / 500.0, 1.0, 0.02);
  // A constant phase is a constant.
  const Scene fixed = load_scene(write("s2.json", R"({"characters": {"count": 5},
        "motion": {"curve": "wave.json", "phase_s": -0.25, "speed": 2}})"));
  for (const Character& c : generate_crowd(fixed.characters, fixed.seed, fixed.motion)) {
    EXPECT_EQ(c.phase, -0.25f);
    EXPECT_EQ(c.speed, 2.0f);
  }
}

TEST_F(SceneMotion, AKindWithoutAChainCannotBeDriven) {
  write("stick.json", R"({"name": "stick", "joints": [
    {"name": "root", "parent": null, "offset": [0, 1, 0]}, {"name": "top", "parent": "root", "offset": [0, 0.5, 0]}]})");
  write("wave.json", hand_wave_text());
  // Standing still is fine without chains.
  EXPECT_EQ(scene_file_error(write("still.json", R"({"characters": {"count": 2, "skeleton": "stick.json"}})")),
            "no error");
  const fs::path scene =
      write("s.json", R"({"characters": {"count": 2, "skeleton": "stick.json"}, "motion": {"curve": "wave.json"}})");
  EXPECT_EQ(scene_file_error(scene),
            scene.string() + ":1:16: characters: kind \"stick\": its skeleton has no chain for the motion to drive");
}

TEST_F(SceneMotion, EveryBadMotionValueIsRejected) {
  write("wave.json", hand_wave_text());
  const std::pair<const char*, const char*> cases[] = {
      {R"("playback": "loop")", "motion: missing required field \"curve\""},
      {R"("curve": 3)", "motion.curve: expected a string, got 3"},
      {R"("curve": "wave.json", "speeds": 1)",
       "motion.speeds: unknown field; allowed fields: curve, samples, playback, surface, grid, ratio, solver, "
       "iterations, tolerance, phase_s, speed"},
      {R"("curve": "wave.json", "samples": "wave.json")",
       "motion.samples: expected the raw samples as a curve CSV (.csv), got \"wave.json\""},
      {R"("curve": "wave.json", "samples": "absent.csv")", "motion.samples: "},
      {R"("curve": "wave.json", "samples": "two.csv")", "two.csv:3: "},
      {R"("curve": "wave.json", "solver": "ccd")",
       "motion.solver: expected \"auto\" (two-bone for two bones, else FABRIK) or \"fabrik\", got \"ccd\""},
      {R"("curve": "wave.json", "surface": "cylinder")",
       "motion.surface: expected \"auto\", \"plane\" or \"sphere\", got \"cylinder\""},
      {R"("curve": "wave.json", "grid": [4])", "motion.grid: expected [rows, columns], got [4]"},
      {R"("curve": "wave.json", "grid": [0, 4])", "motion.grid[0]: expected a cell count in [1, 1024], got 0"},
      {R"("curve": "wave.json", "grid": [4, 1025])", "motion.grid[1]: expected at most 1024, got 1025"},
      {R"("curve": "wave.json", "iterations": 2000)", "motion.iterations: expected at most 1024, got 2000"},
      {R"("curve": "wave.json", "iterations": -1)",
       "motion.iterations: expected an iteration count in [0, 1024], got -1"},
      {R"("curve": "wave.json", "tolerance": 0)", "motion.tolerance: expected a number in [1e-07, 1e+06], got 0"},
      {R"("curve": "wave.json", "speed": 0)", "motion.speed: expected a value > 0, got 0"},
      {R"("curve": "wave.json", "speed": {"min": 0.5, "max": 200})",
       "motion.speed.max: expected a number in [0, 100], got 200"},
      {R"("curve": "wave.json", "phase_s": {"min": 2, "max": 1})",
       "motion.phase_s: expected min <= max, got min 2 and max 1"},
  };
  write("two.csv", "x,y\n0,0\n1,oops\n");
  for (const auto& [motion, message] : cases) {
    const fs::path scene = write("s.json", scene_with_motion(motion));
    EXPECT_THAT(scene_file_error(scene), AllOf(StartsWith(scene.string() + ":"), HasSubstr(message))) << motion;
  }
}

// parse_playback_mode and parse_ratio_method word the expectation; the scene adds the file, line
// and column of the field, like every other scene error.
TEST_F(SceneMotion, BadPlaybackAndRatioNameTheFileLineAndColumn) {
  write("wave.json", hand_wave_text());
  const fs::path playback = write("p.json", scene_with_motion(R"("curve": "wave.json", "playback": "bounce")"));
  EXPECT_THAT(scene_file_error(playback),
              AllOf(StartsWith(playback.string() + ":2:47: motion.playback: "),
                    HasSubstr("expected \"auto\", \"loop\", \"ping-pong\" or \"clamp\", got \"bounce\"")));
  const fs::path ratio = write("r.json", scene_with_motion(R"("curve": "wave.json", "ratio": "median")"));
  EXPECT_THAT(scene_file_error(ratio), AllOf(StartsWith(ratio.string() + ":2:44: motion.ratio: "),
                                             HasSubstr("expected \"total\" or \"mean-bone\", got \"median\"")));
}

// motion.samples: the raw samples the curve was made from, read as a curve CSV, closed like the
// curve and carrying its standard model, so that the viewer can vectorize them again.
TEST_F(SceneMotion, SamplesAreReadClosedLikeTheCurveWithItsModel) {
  write("wave.json", hand_wave_text());
  write("raw.csv", "x,y,z,t\n0.1,0,0,0\n0,0.1,0,0.1\n-0.1,0,0,0.2\n0,-0.1,0,0.3\n");
  const Scene scene = load_scene(write("s.json", scene_with_motion(R"("curve": "wave.json", "samples": "raw.csv")")));
  ASSERT_TRUE(scene.motion.samples);
  EXPECT_EQ(scene.motion.samples->points.size(), 4u);
  EXPECT_EQ(scene.motion.samples->dimension, 3);
  EXPECT_EQ(scene.motion.samples->closed, scene.motion.curve.closed);
  EXPECT_EQ(scene.motion.samples->model.bone_lengths, scene.motion.curve.model.bone_lengths);
  EXPECT_EQ(scene.motion.samples_source, (dir_ / "raw.csv").lexically_normal().string());
  EXPECT_FALSE(load_scene(write("n.json", scene_with_motion(R"("curve": "wave.json")"))).motion.samples);
}

TEST(SceneMotionBuiltin, TheDefaultSceneReadsItsShippedCurve) {
  const Scene scene = builtin_scene("default");
  ASSERT_TRUE(scene.motion.enabled);
  EXPECT_EQ(scene.motion.curve_source, "builtin:curves/hand_wave.json");
  ASSERT_TRUE(scene.motion.samples) << "the default scene names the samples its curve was made from";
  EXPECT_EQ(scene.motion.samples_source, "builtin:curves/hand_wave_3d.csv");
  EXPECT_TRUE(scene.motion.samples->closed);
  const VectorCurve stored = parse_vector_curve_json(hand_wave_text(), "hand_wave.json");
  ASSERT_EQ(scene.motion.curve.vertices.size(), stored.vertices.size());
  for (std::size_t v = 0; v < stored.vertices.size(); ++v)
    EXPECT_EQ(scene.motion.curve.vertices[v].position, stored.vertices[v].position);
}

// ---- overlays -------------------------------------------------------------------------------

TEST(SceneOverlays, ReadsEveryField) {
  const Scene scene = parse_scene(R"({"characters": {"count": 5},
      "overlays": {"characters": [4, 0, 2], "stored_curve": true, "mapped_curve": false, "surface_grid": false,
                   "cusps": true, "reach_spheres": true}})",
                                  "s.json");
  EXPECT_EQ(scene.overlays.characters, (std::vector<int>{4, 0, 2}));
  EXPECT_TRUE(scene.overlays.stored_curve);
  EXPECT_FALSE(scene.overlays.mapped_curve);
  EXPECT_FALSE(scene.overlays.surface_grid);
  EXPECT_TRUE(scene.overlays.cusps);
  EXPECT_TRUE(scene.overlays.reach_spheres);
  const OverlaySpec defaults = parse_scene(R"({"characters": {"count": 5}})", "s.json").overlays;
  EXPECT_TRUE(defaults.characters.empty());
  EXPECT_FALSE(defaults.stored_curve);
  EXPECT_TRUE(defaults.mapped_curve);
  EXPECT_TRUE(defaults.surface_grid);
  EXPECT_FALSE(defaults.cusps);
  EXPECT_FALSE(defaults.reach_spheres);
}

TEST(SceneOverlays, IndicesOutOfRangeAreRejected) {
  EXPECT_EQ(scene_error("{\"characters\": {\"count\": 3},\n \"overlays\": {\"characters\": [0, 3]}}"),
            "s.json:2:33: overlays.characters[1]: expected at most 2, got 3");
  EXPECT_EQ(scene_error("{\"characters\": {\"count\": 3},\n \"overlays\": {\"characters\": [-1]}}"),
            "s.json:2:30: overlays.characters[0]: expected a character index in [0, 2], got -1");
  // A list's length is the count.
  EXPECT_THAT(scene_error(R"({"characters": {"list": [{"position": [0, 0, 0]}, {"position": [1, 0, 0]}]},
      "overlays": {"characters": [2]}})"),
              HasSubstr("overlays.characters[0]: expected at most 1, got 2"));
  EXPECT_EQ(scene_error(R"({"characters": {"list": [{"position": [0, 0, 0]}, {"position": [1, 0, 0]}]},
      "overlays": {"characters": [1]}})"),
            "no error");
}

TEST(SceneOverlays, StoredCurveWithoutCharactersIsRejected) {
  EXPECT_EQ(scene_error("{\"characters\": {\"count\": 3},\n \"overlays\": {\"stored_curve\": true}}"),
            "s.json:2:14: overlays: stored_curve is drawn at the first selected character: list one in "
            "\"characters\"");
  EXPECT_EQ(scene_error(R"({"characters": {"count": 3}, "overlays": {"stored_curve": false}})"), "no error");
  EXPECT_THAT(scene_error(R"({"characters": {"count": 3}, "overlays": {"stored": true}})"),
              HasSubstr("overlays.stored: unknown field; allowed fields: characters, stored_curve, mapped_curve, "
                        "surface_grid"));
  EXPECT_THAT(scene_error(R"({"characters": {"count": 3}, "overlays": {"mapped_curve": "yes"}})"),
              HasSubstr("overlays.mapped_curve: expected true or false, got \"yes\""));
}

}  // namespace
}  // namespace crowd::retarget
