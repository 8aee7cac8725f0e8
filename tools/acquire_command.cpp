// `crowd acquire INPUT -o RAW.csv [--scene SCENE] ...`: the paper's acquisition of the initial
// motion curve (II.B.1, Fig. 6) from a rendered sequence or a video, and `crowd acquire --image
// DRAWING.png -o RAW.csv`: a curve drawn on paper. The curve CSV names its standard model, so
// `crowd curve vectorize RAW.csv` needs nothing else.
//
// Order of work, so that bad input costs nothing and leaves nothing behind: every option, the
// scene and the rig are checked first; the preview folder is staged and committed only when the
// curve is written; the CSV is written atomically.
#include <cmath>
#include <cstdio>
#include <initializer_list>
#include <utility>
#include <filesystem>
#include <memory>
#include <numbers>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include <glm/geometric.hpp>
#include <nlohmann/json.hpp>

#include "acquire/acquisition.h"
#include "acquire/capture_rig.h"
#include "acquire/drawing_curve.h"
#include "engine/atomic_file.h"
#include "retarget/scene/curve_csv.h"
#include "retarget/scene/float_text.h"
#include "retarget/scene/input_error.h"
#include "retarget/scene/scene.h"
#include "retarget/scene/skeleton.h"
#include "tools/commands.h"
#include "tools/exit_codes.h"
#include "tools/cli_values.h"
#include "tools/output_paths.h"
#include "tools/output_folder.h"
#include "tools/progress.h"
#include "tools/standard_model.h"

namespace crowd::tools {
namespace {

using retarget::InputError;

struct AcquireCli {
  std::string input;
  std::string image;
  std::string output;
  std::string scene;
  int character = 0;
  std::string model;  // empty: the scene's capture model, else arm2:arm
  std::optional<double> fps;
  std::string preview;
  std::string background;
  std::string subtractor = "mog2";
  std::string marker_color;  // empty: the scene's marker; "none": no colour key
  double hue_tolerance = 20.0;
  std::string motion_model = "velocity";
  int max_missed = 8;
  double gate = 18.5;
  std::string camera_position, camera_target, intrinsics;
  std::optional<double> fov_deg;
  std::string model_position = "0,0,0";
  double model_facing_deg = 0.0;
  double plane_z = 0.0;
  double pixel_size = 0.001;
  std::string origin;
  int samples = 60;
  bool json = false;
};

glm::dvec3 vec3_option(const std::string& text, const std::string& option) {
  const auto v = parse_numbers(text, 3, option, "X,Y,Z in metres, e.g. 0.3,1.4,1.5");
  return {v[0], v[1], v[2]};
}

// The camera, model and frame rate, from the scene or piece by piece; options given override
// the scene's.
acquire::CaptureRig make_rig(const AcquireCli& cli) {
  acquire::CaptureRig rig;
  retarget::CameraSpec camera;
  glm::ivec2 size(0);
  const bool camera_options = !cli.camera_position.empty() || !cli.camera_target.empty() || cli.fov_deg;
  if (!cli.scene.empty()) {
    if (!cli.model.empty())
      throw InputError("--model: with --scene, the scene's character " + std::to_string(cli.character) +
                       " is the capture model; give --model without --scene");
    const retarget::Scene scene = retarget::load_scene(cli.scene);
    rig = acquire::rig_from_scene(scene, cli.character, cli.scene);
    camera = scene.camera;
    size = {scene.render.width, scene.render.height};
  } else {
    if (cli.camera_position.empty() || cli.camera_target.empty() || !cli.fov_deg)
      throw InputError("the camera: without --scene, give --camera-position, --camera-target and --fov-deg (and "
                       "--intrinsics for a camera that is not the renderer's)");
    retarget::Skeleton skeleton;
    const auto model = standard_model_option(cli.model.empty() ? "arm2:arm" : cli.model, &skeleton);
    size = acquire::first_frame_size(cli.input);
    if (!std::isfinite(cli.model_facing_deg)) throw InputError("--model-facing-deg: expected a finite heading in degrees");
    rig = acquire::rig_from_model(model, skeleton, vec3_option(cli.model_position, "--model-position"),
                                  cli.model_facing_deg * std::numbers::pi / 180.0, rig.camera, 30.0);
  }
  if (!cli.camera_position.empty()) camera.position = glm::vec3(vec3_option(cli.camera_position, "--camera-position"));
  if (!cli.camera_target.empty()) camera.target = glm::vec3(vec3_option(cli.camera_target, "--camera-target"));
  if (cli.fov_deg) {
    if (!(*cli.fov_deg > 0.0 && *cli.fov_deg < 180.0))
      throw InputError("--fov-deg: expected a vertical field of view in (0, 180) degrees");
    camera.fov_y = static_cast<float>(*cli.fov_deg * std::numbers::pi / 180.0);
  }
  if (!(glm::distance(camera.position, camera.target) > 1e-6f))
    throw InputError("--camera-target: expected a point away from the camera position, got the position itself");
  if (camera_options || cli.scene.empty()) rig.camera = acquire::from_scene_camera(camera, size.x, size.y);
  if (!cli.intrinsics.empty()) {
    const auto k = parse_numbers(cli.intrinsics, 4, "--intrinsics", "FX,FY,CX,CY in pixels, e.g. 1000,1000,639.5,359.5");
    rig.camera = acquire::with_intrinsics(rig.camera, k[0], k[1], k[2], k[3]);
    const glm::ivec2 frame = acquire::first_frame_size(cli.input);
    if (!(k[2] >= 0.0 && k[2] <= frame.x && k[3] >= 0.0 && k[3] <= frame.y))
      throw InputError("--intrinsics " + cli.intrinsics + ": expected the principal point CX,CY inside the " +
                       std::to_string(frame.x) + "x" + std::to_string(frame.y) + " frames");
  }
  if (cli.fps) {
    if (!(*cli.fps > 0.0 && *cli.fps <= 1000.0)) throw InputError("--fps: expected frames per second in (0, 1000]");
    rig.fps = *cli.fps;
  }
  if (!std::isfinite(cli.plane_z)) throw InputError("--plane-z: expected a finite offset in metres");
  rig.plane_z = cli.plane_z;
  return rig;
}

acquire::AcquireOptions make_options(const AcquireCli& cli, const acquire::CaptureRig& rig) {
  acquire::AcquireOptions options;
  if (cli.subtractor == "mog2") options.foreground.subtractor = acquire::Subtractor::Mog2;
  else if (cli.subtractor == "knn") options.foreground.subtractor = acquire::Subtractor::Knn;
  else throw InputError("--subtractor " + cli.subtractor + ": expected mog2 or knn");
  if (cli.motion_model == "velocity") options.tracker.model = acquire::MotionModel::Velocity;
  else if (cli.motion_model == "acceleration") options.tracker.model = acquire::MotionModel::Acceleration;
  else throw InputError("--motion-model " + cli.motion_model + ": expected velocity or acceleration");
  if (cli.max_missed < 0) throw InputError("--max-missed: expected a number of frames >= 0");
  options.tracker.max_missed = cli.max_missed;
  if (!(cli.gate > 0.0)) throw InputError("--gate: expected a cost > 0");
  options.tracker.cost.gate = cli.gate;
  if (!(cli.hue_tolerance > 0.0 && cli.hue_tolerance <= 180.0)) throw InputError("--hue-tolerance: expected degrees in (0, 180]");
  if (cli.marker_color == "none") {
    options.candidates.key.reset();
  } else if (!cli.marker_color.empty()) {
    const auto c = parse_numbers(cli.marker_color, 3, "--marker-color", "R,G,B of the marker as the frames show it, 0-255 each, e.g. 60,230,90, or none");
    acquire::ColourKey key;
    for (int i = 0; i < 3; ++i) {
      if (c[static_cast<std::size_t>(i)] < 0.0 || c[static_cast<std::size_t>(i)] > 255.0)
        throw InputError("--marker-color " + cli.marker_color + ": expected each of R,G,B in 0-255");
      key.bgr[static_cast<std::size_t>(2 - i)] = static_cast<unsigned char>(std::lround(c[static_cast<std::size_t>(i)]));
    }
    options.candidates.key = key;
  } else if (rig.marker_color) {
    acquire::ColourKey key;
    key.bgr = acquire::srgb_bgr(*rig.marker_color);
    options.candidates.key = key;
  }
  if (options.candidates.key) options.candidates.key->hue_tolerance_deg = cli.hue_tolerance;
  return options;
}

std::string outcome_name(acquire::FrameOutcome outcome) {
  switch (outcome) {
    case acquire::FrameOutcome::Matched: return "matched";
    case acquire::FrameOutcome::Bridged: return "bridged";
    case acquire::FrameOutcome::Untracked: break;
  }
  return "untracked";
}

void write_curve(const retarget::RawCurve& curve, const std::vector<std::string>& comments, const std::string& output) {
  engine::write_file_atomically(output, retarget::write_curve_csv(curve, comments));
}


int run_drawing(const AcquireCli& cli) {
  acquire::DrawingOptions options;
  options.pixel_size = cli.pixel_size;
  options.samples = cli.samples;
  options.fps = cli.fps.value_or(30.0);
  if (!cli.origin.empty()) {
    const auto o = parse_numbers(cli.origin, 2, "--origin", "U,V in pixels, e.g. 320,240");
    options.origin = glm::dvec2(o[0], o[1]);
  }
  options.model = standard_model_option(cli.model.empty() ? "arm2:arm" : cli.model);
  const auto drawing = acquire::curve_from_drawing(cli.image, options);
  const std::vector<std::string> comments = {
      "extracted by crowd acquire from the drawing " + cli.image + ": " + std::to_string(drawing.path_pixels) +
      " path pixels, " + retarget::float_text(static_cast<float>(cli.pixel_size)) + " m per pixel, " +
      (drawing.closed ? "closed" : "open")};
  write_curve(drawing.curve, comments, cli.output);
  std::printf("drawing:    %s (%s stroke, %d pixels along it%s)\n", cli.image.c_str(), drawing.closed ? "closed" : "open",
              drawing.path_pixels,
              drawing.ink_pieces > 1 ? (", " + std::to_string(drawing.ink_pieces - 1) + " smaller mark(s) left out").c_str() : "");
  if (drawing.skeleton_pixels > drawing.path_pixels)
    std::printf("left out:   %d pixels of the thinned stroke off the path (spurs, a crossing's short cut)\n",
                drawing.skeleton_pixels - drawing.path_pixels);
  std::printf("curve:      %zu samples at %s Hz, 2D in %s:%s's chain-root frame\n", drawing.curve.points.size(),
              retarget::float_text(static_cast<float>(options.fps)).c_str(), options.model.skeleton.c_str(), options.model.chain.c_str());
  std::printf("wrote:      %s\nnext:       crowd curve vectorize %s -o CURVE.json%s\n", cli.output.c_str(), cli.output.c_str(),
              drawing.closed ? " --closed closed" : "");
  return kExitSuccess;
}

// Annotated frames of an earlier, longer run into the same folder would read as part of this
// one: after the commit, the folder holds this run's track_*.png and nothing else of that name.
void commit_preview(OutputFolder& preview, const std::set<std::string>& written) {
  preview.commit();
  std::error_code error;
  for (const auto& entry : std::filesystem::directory_iterator(preview.path(), error)) {
    const std::string name = entry.path().filename().string();
    if (name.starts_with("track_") && name.ends_with(".png") && !written.contains(name) && entry.is_regular_file(error))
      std::filesystem::remove(entry.path(), error);
  }
}

int run_acquire(const AcquireCli& cli) {
  if (cli.image.empty() == cli.input.empty())
    throw InputError(cli.image.empty() ? "expected INPUT (a folder of frames or a video), or --image DRAWING.png"
                                       : "INPUT and --image: give one of them");
  check_output_file(cli.output, "-o");
  if (!cli.image.empty()) {
    // Options of tracking mean nothing for a drawing: refusing them says so, instead of a
    // curve the user believes used them.
    for (const auto& [given, option] : std::initializer_list<std::pair<bool, const char*>>{
             {!cli.scene.empty(), "--scene"}, {!cli.preview.empty(), "--preview"}, {!cli.background.empty(), "--background"},
             {cli.character != 0, "--character"}, {cli.model_position != "0,0,0", "--model-position"},
             {!cli.camera_position.empty(), "--camera-position"}, {!cli.camera_target.empty(), "--camera-target"},
             {cli.fov_deg.has_value(), "--fov-deg"}, {!cli.intrinsics.empty(), "--intrinsics"},
             {!cli.marker_color.empty(), "--marker-color"}})
      if (given) throw InputError(std::string(option) + ": applies to tracking frames, not to --image");
    check_not_input(cli.output, "-o", cli.image, "the drawing");
    return run_drawing(cli);
  }
  check_not_input(cli.output, "-o", cli.input, "the input");
  if (!cli.preview.empty() && same_file(cli.preview, cli.input))
    throw InputError("--preview " + cli.preview + ": is the input folder; annotated frames go into a folder of their own");
  if (!cli.background.empty()) check_not_input(cli.output, "-o", cli.background, "the --background image");

  const acquire::CaptureRig rig = make_rig(cli);
  const acquire::AcquireOptions options = make_options(cli, rig);

  std::unique_ptr<OutputFolder> preview;
  std::set<std::string> preview_names;
  if (!cli.preview.empty()) preview = std::make_unique<OutputFolder>(cli.preview);
  const acquire::PreviewSink sink = preview ? acquire::PreviewSink([&](int number, std::span<const unsigned char> png) {
    char name[32];
    std::snprintf(name, sizeof(name), "track_%05d.png", number);
    preview->write_staged([&] { engine::write_file_atomically(preview->staged(name), png); });
    preview_names.insert(name);
  })
                                            : acquire::PreviewSink();
  std::unique_ptr<Progress> bar;
  std::string stage;
  const acquire::ProgressSink progress = [&](const std::string& name, int done, int total) {
    if (name != stage) {
      if (bar) bar->finish();
      bar = std::make_unique<Progress>(name, total);
      stage = name;
    }
    bar->advance(done);
  };
  const std::optional<std::filesystem::path> background =
      cli.background.empty() ? std::nullopt : std::optional<std::filesystem::path>(cli.background);
  std::optional<acquire::Acquisition> acquired;
  try {
    acquired = acquire::acquire_curve(cli.input, background, rig, options, sink, progress);
  } catch (const acquire::LostTrackError&) {
    // No curve, but the annotated frames show the user where and why the track was lost.
    if (bar) bar->finish();
    if (preview) commit_preview(*preview, preview_names);
    throw;
  }
  acquire::Acquisition& result = *acquired;
  if (bar) bar->finish();
  write_curve(result.curve, result.comments, cli.output);
  if (preview) commit_preview(*preview, preview_names);

  if (cli.json) {
    nlohmann::ordered_json out;
    out["source"] = result.source;
    out["output"] = cli.output;
    out["width"] = result.width;
    out["height"] = result.height;
    out["matched"] = result.matched;
    out["bridged"] = result.bridged;
    out["untracked"] = result.untracked;
    out["model"] = {{"skeleton", result.curve.model.skeleton}, {"chain", result.curve.model.chain}, {"bone_lengths", result.curve.model.bone_lengths}};
    nlohmann::ordered_json frames = nlohmann::ordered_json::array();
    for (const auto& f : result.frames) {
      nlohmann::ordered_json frame;
      frame["number"] = f.number;
      frame["outcome"] = outcome_name(f.outcome);
      frame["candidates"] = f.candidates;
      frame["pixel"] = f.pixel ? nlohmann::ordered_json::array({f.pixel->x, f.pixel->y}) : nlohmann::ordered_json();
      frame["point"] = f.point ? nlohmann::ordered_json::array({f.point->x, f.point->y, f.point->z}) : nlohmann::ordered_json();
      frame["cost"] = f.cost ? nlohmann::ordered_json(*f.cost) : nlohmann::ordered_json();
      frames.push_back(frame);
    }
    out["frames"] = frames;
    std::printf("%s\n", out.dump(2).c_str());
    return kExitSuccess;
  }
  const auto& curve = result.curve;
  std::printf("input:      %s (%zu frames, %dx%d)\n", result.source.c_str(), result.frames.size(), result.width, result.height);
  std::printf("rig:        %s\n", rig.description.c_str());
  std::printf("tracked:    %d matched, %d bridged, %d not tracked\n", result.matched, result.bridged, result.untracked);
  for (const auto& f : result.frames)
    if (f.outcome == acquire::FrameOutcome::Untracked)
      std::printf("  left out: %s (before the first match or after the last)\n", f.name.c_str());
  std::printf("curve:      %zu samples over %s s, %dD in %s:%s's chain-root frame (bone lengths %s m)\n", curve.points.size(),
              retarget::float_text(curve.times.back()).c_str(), curve.dimension, curve.model.skeleton.c_str(),
              curve.model.chain.c_str(), bone_lengths_text(curve.model.bone_lengths).c_str());
  std::printf("wrote:      %s%s%s\n", cli.output.c_str(), preview ? ", annotated frames in " : "", cli.preview.c_str());
  std::printf("next:       crowd curve vectorize %s -o CURVE.json\n", cli.output.c_str());
  return kExitSuccess;
}

}  // namespace

Command add_acquire_command(CLI::App& app) {
  auto cli = std::make_shared<AcquireCli>();
  CLI::App* command = app.add_subcommand(
      "acquire", "Track the end effector through rendered frames or a video into a curve CSV (or extract a drawn curve)");
  command->footer(
      "Examples:\n"
      "  crowd render scenes/capture_arm.json -o capture\n"
      "  crowd acquire capture -o raw.csv --scene scenes/capture_arm.json --preview capture_track\n"
      "  crowd curve vectorize raw.csv -o figure_eight.json\n"
      "  crowd acquire --image drawing.png -o raw.csv --pixel-size 0.0005");
  command->add_option("input", cli->input, "A folder of frames (PNG, JPEG, BMP; e.g. crowd render's output) or a video file");
  command->add_option("-o,--output", cli->output, "The curve CSV to write (names its standard model)")->required();
  command->add_option("--scene", cli->scene, "The scene that rendered the frames: its camera, frame rate, capture model and marker");
  command->add_option("--character", cli->character, "With --scene: the character that is the capture model")->capture_default_str();
  command->add_option("--model", cli->model, "Without --scene: SKELETON:CHAIN of the builtin capture model (default arm2:arm)");
  command->add_option("--fps", cli->fps, "Frames per second (default: the scene's, else 30)");
  command->add_option("--preview", cli->preview, "Write annotated frames here: mask, candidates, prediction, match, trail");
  command->add_option("--background", cli->background, "An image of the scene without the capture model (default: learn the background from the frames)");
  command->add_option("--subtractor", cli->subtractor, "Background model: mog2 | knn")->capture_default_str();
  command->add_option("--marker-color", cli->marker_color,
                      "The marker's colour as the frames show it, R,G,B 0-255 (default: the scene's marker), or none: every moving region is a candidate");
  command->add_option("--hue-tolerance", cli->hue_tolerance, "Degrees of hue around the marker's colour that count as the marker")->capture_default_str();
  command->add_option("--motion-model", cli->motion_model, "Kalman model: velocity | acceleration")->capture_default_str();
  command->add_option("--max-missed", cli->max_missed, "Frames without a match that are bridged; a longer gap loses the track")->capture_default_str();
  command->add_option("--gate", cli->gate, "Highest matching cost accepted (distance² + area + colour terms)")->capture_default_str();
  command->add_option("--camera-position", cli->camera_position, "Camera position X,Y,Z in metres (replaces the scene's)");
  command->add_option("--camera-target", cli->camera_target, "The point the camera looks at, X,Y,Z (up is +Y)");
  command->add_option("--fov-deg", cli->fov_deg, "Vertical field of view in degrees");
  command->add_option("--intrinsics", cli->intrinsics, "FX,FY,CX,CY in pixels, for a camera that is not the renderer's (no lens distortion)");
  command->add_option("--model-position", cli->model_position, "Without --scene: where the capture model's origin stands, X,Y,Z")->capture_default_str();
  command->add_option("--model-facing-deg", cli->model_facing_deg, "Without --scene: its heading about +Y (0 faces +Z)")->capture_default_str();
  command->add_option("--plane-z", cli->plane_z, "The motion plane's offset in metres along the model's facing (0: through the chain root)")->capture_default_str();
  command->add_option("--image", cli->image, "Extract a curve drawn as dark strokes on a light background, instead of tracking");
  command->add_option("--pixel-size", cli->pixel_size, "With --image: metres per pixel")->capture_default_str();
  command->add_option("--origin", cli->origin, "With --image: the pixel U,V where the chain root is (default: the image centre)");
  command->add_option("--samples", cli->samples, "With --image: samples along the curve")->capture_default_str();
  command->add_flag("--json", cli->json, "Print the outcome of every frame as JSON");
  return {command, [cli] { return run_acquire(*cli); }};
}

}  // namespace crowd::tools
