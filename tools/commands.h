// The `crowd` subcommands. Each registers itself and its options on the app; main runs the one
// the user named. run() returns an exit status (tools/exit_codes.h) or throws.
#pragma once
#include <functional>

#include <CLI/CLI.hpp>

namespace crowd::tools {

struct Command {
  CLI::App* app = nullptr;
  std::function<int()> run;
};

// Options every GPU subcommand shares.
struct GpuOptions {
  bool validate = false;  // Khronos validation + synchronization validation; any message fails
  std::string device;     // substring of the device name
};

Command add_render_command(CLI::App& app);
Command add_bench_command(CLI::App& app);
Command add_info_command(CLI::App& app);
Command add_curve_command(CLI::App& app);
Command add_view_command(CLI::App& app);
Command add_acquire_command(CLI::App& app);
Command add_merge_command(CLI::App& app);

}  // namespace crowd::tools
