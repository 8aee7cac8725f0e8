// `crowd curve from-bvh FILE.bvh --joint J --relative-to R -o RAW.csv`: one joint of a mocap
// clip as the initial motion curve (assets/bvh_curve.h), written as a curve CSV that names its
// standard model, so `crowd curve vectorize RAW.csv` needs nothing else.
#pragma once
#include <CLI/CLI.hpp>

#include "tools/commands.h"

namespace crowd::tools {

// Adds `from-bvh` to `curve` (the `crowd curve` subcommand); run() it when its app was parsed.
Command add_curve_from_bvh_command(CLI::App& curve);

}  // namespace crowd::tools
