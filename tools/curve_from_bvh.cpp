// `crowd curve from-bvh`: mocap as the paper's captured curve (II.B.1). Order of work, so that bad
// input costs nothing and leaves nothing behind: the options are checked, then the file is read
// and the curve built (every joint and frame checked), and only then is the CSV written,
// atomically.
#include "tools/curve_from_bvh.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "assets/bvh.h"
#include "assets/bvh_curve.h"
#include "engine/atomic_file.h"
#include "retarget/scene/curve_csv.h"
#include "retarget/scene/float_text.h"
#include "retarget/scene/input_error.h"
#include "retarget/scene/physical_limits.h"
#include "tools/exit_codes.h"
#include "tools/cli_values.h"
#include "tools/output_paths.h"
#include "tools/standard_model.h"

namespace crowd::tools {
namespace {

using retarget::float_text;
using retarget::InputError;

struct FromBvhCli {
  std::string input;
  std::string joint;
  std::string relative_to;
  std::string frames;  // empty: all
  std::string units;   // empty: assets::default_bvh_units
  std::string axes = "root";
  std::string output;
};

assets::BvhCurveAxes parse_axes(const std::string& text) {
  if (text == "root") return assets::BvhCurveAxes::RootHeading;
  if (text == "world") return assets::BvhCurveAxes::World;
  throw InputError("--axes " + text + ": expected root (the character frame of the root's heading) or world");
}


int run_from_bvh(const FromBvhCli& cli) {
  assets::BvhCurveOptions options;
  options.source = cli.input;
  options.joint = cli.joint;
  options.relative_to = cli.relative_to;
  options.axes = parse_axes(cli.axes);
  std::optional<FrameRange> range;
  if (!cli.frames.empty()) range = parse_frame_range(cli.frames, "--frames");
  std::optional<float> units;
  if (!cli.units.empty()) units = assets::parse_bvh_units(cli.units, "--units");

  check_output_file(cli.output, "-o");
  check_not_input(cli.output, "-o", cli.input, "the BVH file");
  const assets::BvhMotion motion = assets::load_bvh(cli.input);
  options.metres_per_unit = units ? *units : assets::default_bvh_units(motion);
  if (range) {
    options.first_frame = range->first;
    options.last_frame = range->last;
  }
  const retarget::RawCurve curve = assets::bvh_joint_curve(motion, options);
  // The curve is read back by every command: in metres it must lie in the range inputs may.
  float farthest = 0.0f;
  for (const auto& p : curve.points) farthest = std::max({farthest, std::abs(p.x), std::abs(p.y), std::abs(p.z)});
  for (const float length : curve.model.bone_lengths) farthest = std::max(farthest, std::abs(length));
  if (!(farthest <= retarget::kMaxMagnitude))
    throw retarget::InputError((units ? "--units " + cli.units : cli.input) + ": the curve reaches " +
                               float_text(farthest) + " m at " + float_text(options.metres_per_unit) +
                               " m per unit, beyond the " + float_text(retarget::kMaxMagnitude) + " m an input may");
  const int first = options.first_frame;
  const int last = first + static_cast<int>(curve.points.size()) - 1;
  const std::string units_text = float_text(options.metres_per_unit) + " m per unit (" +
                                 (units ? "--units " + cli.units : std::string("guessed from the skeleton")) + ")";
  const std::string axes_text =
      options.axes == assets::BvhCurveAxes::World ? "world axes" : "the character frame of the root's heading";
  const std::vector<std::string> comments = {
      "from crowd curve from-bvh: " + cli.input + ", joint " + cli.joint + " relative to " + cli.relative_to,
      "frames " + std::to_string(first) + "-" + std::to_string(last) + " of " + std::to_string(motion.frame_count) +
          " at " + float_text(motion.frame_time) + " s, units " + units_text + ", " + axes_text};
  engine::write_file_atomically(cli.output, retarget::write_curve_csv(curve, comments));

  std::printf("bvh:        %s (%zu joints, %d frames at %s s)\n", cli.input.c_str(), motion.joints.size(),
              motion.frame_count, float_text(motion.frame_time).c_str());
  std::printf("units:      %s\n", units_text.c_str());
  std::printf("curve:      frames %d-%d, %zu samples over %s s, 3D in %s\n", first, last, curve.points.size(),
              float_text(curve.times.back()).c_str(), axes_text.c_str());
  std::printf("chain:      %s:%s, bone lengths %s m (reach %s m)\n", curve.model.skeleton.c_str(),
              curve.model.chain.c_str(), bone_lengths_text(curve.model.bone_lengths).c_str(),
              float_text(curve.model.total_length()).c_str());
  std::printf("wrote:      %s\nnext:       crowd curve vectorize %s -o CURVE.json\n", cli.output.c_str(),
              cli.output.c_str());
  return kExitSuccess;
}

}  // namespace

Command add_curve_from_bvh_command(CLI::App& curve) {
  auto cli = std::make_shared<FromBvhCli>();
  CLI::App* command = curve.add_subcommand(
      "from-bvh", "One joint of a BVH mocap clip, relative to an ancestor, as a curve CSV naming its standard model");
  command->footer(
      "Example (CMU 13_26, a wave):\n"
      "  crowd curve from-bvh wave.bvh --joint RightHand --relative-to RightArm -o raw.csv\n"
      "  crowd curve vectorize raw.csv -o wave.json");
  command->add_option("input", cli->input, "The BVH file")->required();
  command->add_option("--joint", cli->joint, "The joint to track, the curve's end effector (e.g. RightHand)")->required();
  command->add_option("--relative-to", cli->relative_to,
                      "An ancestor of --joint, the chain's root: the curve is the joint's position relative to it "
                      "(e.g. RightArm)")
      ->required();
  command->add_option("--frames", cli->frames, "Frames A-B, inclusive, numbered from 0 (default: all)");
  command->add_option("--units", cli->units,
                      "Metres per file unit: cm | m | in | a number (default: CMU units for CMU's skeleton, else cm "
                      "or m by the root's height)");
  command->add_option("--axes", cli->axes,
                      "root: the character frame of the root's heading (+Z its forward on the ground), so a turn "
                      "of the body leaves the curve alone | world: the file's axes")
      ->capture_default_str();
  command->add_option("-o,--output", cli->output, "The curve CSV to write")->required();
  return {command, [cli] { return run_from_bvh(*cli); }};
}

}  // namespace crowd::tools
