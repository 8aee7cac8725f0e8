// `crowd`: the VectorCrowd command line. Exit status: 0 success, 2 bad input (a file, an
// argument, an output path, no usable Vulkan device), 1 the run failed for another reason (a full
// disk, ffmpeg failing, a driver error, validation messages, our bug), 130/143 interrupted.
// Every failure prints one line: "crowd: WHERE: what was expected, got what".
#include <malloc.h>

#include <cstdio>
#include <exception>
#include <vector>

#include <CLI/CLI.hpp>

#include "assets/kind_assets.h"
#include "engine/atomic_file.h"
#include "engine/vulkan_error.h"
#include "retarget/scene/input_error.h"
#include "tools/commands.h"
#include "tools/error_text.h"
#include "tools/exit_codes.h"
#include "tools/interruption.h"
#include "tools/version.h"

int main(int argc, char** argv) {
  // Keep freed memory in the process: llvmpipe frees and re-faults its per-frame buffers otherwise,
  // which more than doubled frame times of small crowds (LAVAPIPE.md).
  mallopt(M_TRIM_THRESHOLD, 512 << 20);
  mallopt(M_TOP_PAD, 64 << 20);

  // Scenes may name skeletons in other tools' files ("bvh:", "gltf:"); retarget/ reads them
  // through the readers assets/ registers.
  crowd::assets::register_kind_assets();
  crowd::tools::install_interruption_handlers();

  using namespace crowd::tools;
  CLI::App app("VectorCrowd: one stored end-effector motion curve, retargeted onto a crowd of differently "
               "proportioned characters, solved and rendered with Vulkan.",
               "crowd");
  app.set_version_flag("--version", std::string("crowd ") + CROWD_VERSION);
  app.require_subcommand(1);
  app.footer("Run `crowd COMMAND --help` for a command's options. Scene format: scenes/README.md.");
  const std::vector<Command> commands = {add_render_command(app), add_view_command(app), add_bench_command(app),
                                         add_curve_command(app), add_acquire_command(app),
                                         add_merge_command(app), add_info_command(app)};

  try {
    app.parse(argc, argv);
  } catch (const CLI::Success& done) {
    return app.exit(done);  // --help, --version
  } catch (const CLI::ParseError& error) {
    std::fprintf(stderr, "%s\n", parse_error_line(app, error).c_str());
    return kExitBadInput;
  }

  const auto fail = [](const char* kind, const std::exception& error, int status) {
    std::fprintf(stderr, "crowd: %s%s\n", kind, printable(error.what()).c_str());
    return status;
  };
  try {
    for (const auto& command : commands)
      if (command.app->parsed()) return command.run();
    return kExitInternal;
  } catch (const crowd::tools::Interrupted& error) {
    // The destructors on the way here removed what this run staged: nothing is left behind.
    std::fprintf(stderr, "crowd: %s; stopped, and nothing this run began writing was left behind\n", error.what());
    return 128 + error.signal();
  } catch (const crowd::retarget::InputError& error) {
    return fail("", error, kExitBadInput);
  } catch (const crowd::engine::OutputError& error) {
    return fail("", error, kExitBadInput);
  } catch (const crowd::engine::NoDeviceError& error) {
    return fail("", error, kExitBadInput);
  } catch (const crowd::engine::EnvironmentError& error) {
    return fail("", error, kExitEnvironment);
  } catch (const std::bad_alloc& error) {
    return fail("out of memory: ", error, kExitEnvironment);
  } catch (const std::exception& error) {
    return fail("internal error: ", error, kExitInternal);
  }
}
