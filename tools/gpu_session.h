// Opening the Vulkan context for a subcommand, and the validation verdict at its end.
#pragma once
#include <cstdio>
#include <memory>
#include <utility>

#include <CLI/CLI.hpp>

#include "engine/context.h"
#include "tools/commands.h"
#include "tools/exit_codes.h"

namespace crowd::tools {

inline void add_gpu_options(CLI::App& command, GpuOptions& options) {
  command.add_flag("--validate", options.validate,
                   "Run with the Khronos validation layer and synchronization validation; any warning or error fails "
                   "the command (also: CROWD_VALIDATE=1)");
  command.add_option("--device", options.device, "Use the Vulkan device whose name contains this (also: CROWD_DEVICE)");
}

// Opens the device. `log` outlives the context, so that the verdict can include what validation
// reports while the device and instance are destroyed (leaked objects, wrong destruction order).
// `base` carries what a subcommand needs beyond that (the viewer: presentation).
inline std::unique_ptr<engine::Context> open_context(const GpuOptions& options,
                                                     std::shared_ptr<engine::ValidationLog> log,
                                                     engine::ContextOptions base = {}) {
  engine::ContextOptions context_options = std::move(base);
  context_options.validation = options.validate;
  context_options.device_filter = options.device;
  context_options.validation_log = std::move(log);
  return std::make_unique<engine::Context>(engine::options_from_environment(context_options));
}

// kExitInternal with a message when validation reported anything, else kExitSuccess. Call it
// after every Vulkan object and the context are gone.
inline int validation_verdict(const engine::ValidationLog& log) {
  if (log.count() == 0) return kExitSuccess;
  std::fprintf(stderr, "crowd: validation reported %zu error(s) and %zu warning(s)\n", log.errors(), log.warnings());
  return kExitInternal;
}

}  // namespace crowd::tools
