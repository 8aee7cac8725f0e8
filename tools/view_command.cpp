// `crowd view [SCENE]`: the real-time viewer (engine/viewer/). Options are validated before a
// window opens; with --frame-count N it stops by itself after N presented frames, and --screenshot
// saves the last one as presented (read back from the swapchain), so it runs under xvfb-run in
// tests. --script replays input events (engine/viewer/input_script.h) through the same code
// path as a real mouse and keyboard.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <string>

#include "engine/viewer/input_script.h"
#include "engine/viewer/swapchain.h"
#include "engine/viewer/viewer_app.h"
#include "engine/viewer/window.h"
#include "retarget/scene/input_error.h"
#include "retarget/scene/scene.h"
#include "tools/commands.h"
#include "tools/cli_values.h"
#include "tools/gpu_session.h"
#include "tools/interruption.h"
#include "tools/output_paths.h"

namespace crowd::tools {
namespace {

// The largest window (in pixels) opened by default on a software device: 960 x 540.
constexpr int kSoftwareWindowPixels = 960 * 540;

struct ViewCli {
  std::string scene;
  std::string present_mode = "fifo";
  std::string size;
  std::optional<int> frames;
  std::string screenshot;
  std::string script;
  std::string record_to = "recorded_curve.json";
  std::optional<int> characters;
  bool no_hud = false;
  bool verbose = false;
  GpuOptions gpu;
};

int run_view(const ViewCli& cli) {
  // Everything that can be wrong with the input, before a window opens.
  retarget::Scene scene = cli.scene.empty() ? retarget::builtin_scene("default") : retarget::load_scene(cli.scene);
  engine::viewer::ViewerOptions options;
  options.present_mode = engine::viewer::parse_present_mode(cli.present_mode);
  int width = scene.render.width, height = scene.render.height;
  if (!cli.size.empty()) {
    const auto size = parse_image_size(cli.size, "--size");
    width = size.width;
    height = size.height;
  }
  if (cli.frames) {
    if (*cli.frames < 1) throw retarget::InputError("--frame-count " + std::to_string(*cli.frames) + ": expected at least 1");
    options.frames = *cli.frames;
  }
  if (!cli.screenshot.empty()) {
    if (!cli.frames) throw retarget::InputError("--screenshot needs --frame-count N: the screenshot is of the last frame");
    if (!cli.screenshot.ends_with(".png")) throw retarget::InputError("--screenshot " + cli.screenshot + ": expected a .png file");
    const auto folder = std::filesystem::absolute(cli.screenshot).parent_path();
    if (!std::filesystem::is_directory(folder))
      throw retarget::InputError("--screenshot " + cli.screenshot + ": folder " + folder.string() + " does not exist");
    options.screenshot = cli.screenshot;
  }
  if (!cli.script.empty()) options.script = engine::viewer::load_input_script(cli.script);
  if (!cli.record_to.ends_with(".json"))
    throw retarget::InputError("--record-to " + cli.record_to + ": expected a .json file (a VectorCurve)");
  // Checked before a window opens: a recording saved at the end of a session must not find its
  // path refused, nor replace an input.
  check_output_file(cli.record_to, "--record-to");
  check_not_an_input(cli.record_to, "--record-to");
  if (!cli.screenshot.empty()) {
    check_output_file(cli.screenshot, "--screenshot");
    check_not_an_input(cli.screenshot, "--screenshot");
  }
  options.record_path = cli.record_to;
  if (cli.characters) {
    if (*cli.characters < 1 || *cli.characters > retarget::kMaxCharacters)
      throw retarget::InputError("--characters " + std::to_string(*cli.characters) + ": expected 1 … " +
                                 std::to_string(retarget::kMaxCharacters));
    if (!scene.characters.list.empty())
      throw retarget::InputError("--characters: this scene places its characters in characters.list; edit the list instead");
    scene.characters.count = *cli.characters;
    std::erase_if(scene.overlays.characters, [&](int c) { return c >= *cli.characters; });
  }
  options.hud = !cli.no_hud;
  // With --frame-count a run is a fixed sequence (tests, captures); otherwise playback follows the clock.
  options.fixed_step = cli.frames.has_value();
  options.verbose = cli.verbose;
  options.stop_requested = interruption_requested;

  auto log = std::make_shared<engine::ValidationLog>();
  engine::viewer::ViewerReport report;
  {
    engine::viewer::Window window("VectorCrowd — " + scene.name, width, height);
    engine::ContextOptions presentable;
    presentable.instance_extensions = engine::viewer::Window::required_instance_extensions();
    presentable.swapchain = true;
    const auto context_owner = open_context(cli.gpu, log, std::move(presentable));
    engine::Context& context = *context_owner;
    if (cli.size.empty() && context.facts().is_software() && width * height > kSoftwareWindowPixels) {
      // A software device presents by copying every pixel through the X server (about 20 ms a
      // 1280x720 frame on lavapipe): a smaller window is what makes it feel live.
      const double shrink = std::sqrt(static_cast<double>(kSoftwareWindowPixels) / (static_cast<double>(width) * height));
      width = static_cast<int>(width * shrink);
      height = static_cast<int>(height * shrink);
      std::printf("viewer: %s draws in software: a %dx%d window for a smoother frame rate (--size WxH to choose)\n",
                  context.facts().name.c_str(), width, height);
      window.set_size(width, height);
      window.wait_for_framebuffer(width, height);
    }
    engine::viewer::ViewerApp app(context, window, std::move(scene), options);
    report = app.run();
  }
  throw_if_interrupted();  // Ctrl-C closed the window: say so and exit 130, not 0
  std::printf("viewer: %d frames, %u characters, %.1f ms per frame (%.1f fps), GPU compute %.2f ms, draw %.2f ms\n",
              report.frames_presented, report.characters, report.mean_frame_ms,
              report.mean_frame_ms > 0.0 ? 1000.0 / report.mean_frame_ms : 0.0, report.mean_compute_ms,
              report.mean_render_ms);
  std::printf("viewer: %d swapchain rebuild(s), %d crowd rebuild(s), %d recording(s) saved%s\n",
              report.swapchain_rebuilds, report.crowd_rebuilds, report.recordings_saved,
              report.picked ? (", picked character " + std::to_string(*report.picked)).c_str() : "");
  if (options.screenshot) std::printf("viewer: screenshot %s\n", options.screenshot->string().c_str());
  return validation_verdict(*log);
}

}  // namespace

Command add_view_command(CLI::App& app) {
  auto cli = std::make_shared<ViewCli>();
  CLI::App* command = app.add_subcommand("view", "Open the real-time viewer: orbit the crowd, edit it live, record a curve with the mouse (R)");
  command->add_option("scene", cli->scene, "Scene file (default: the built-in default scene)");
  command->add_option("--present-mode", cli->present_mode, "fifo (vsync) | mailbox | immediate | fifo-relaxed")->capture_default_str();
  command->add_option("--size", cli->size, "Window size WxH (default: the scene's render size, at most 960x540 pixels on a software device such as lavapipe)");
  command->add_option("--frame-count", cli->frames, "Close after N presented frames (playback then steps 1/fps per frame)");
  command->add_option("--screenshot", cli->screenshot, "Save the last presented frame (needs --frame-count) as this PNG");
  command->add_option("--script", cli->script, "Replay input events from this file (format: engine/viewer/input_script.h, README)");
  command->add_option("--record-to", cli->record_to, "Where a recorded (or saved) curve is written")->capture_default_str();
  command->add_option("--characters", cli->characters, "Override the scene's character count");
  command->add_flag("--no-hud", cli->no_hud, "Hide the HUD (and Model-1's drawing)");
  command->add_flag("--verbose", cli->verbose, "Report crowd rebuilds on stderr");
  add_gpu_options(*command, cli->gpu);
  command->footer("Controls: left drag orbit, right/middle or shift+left drag pan, wheel zoom, F frame the crowd, "
                  "click pick, G go to the pick, C clear it, Space pause, . and , step, [ and ] speed, R record mode, H hide the HUD, Esc quit.");
  return {command, [cli] { return run_view(*cli); }};
}

}  // namespace crowd::tools
