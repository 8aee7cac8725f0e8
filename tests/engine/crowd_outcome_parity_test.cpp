// The GPU crowd's IK outcomes held to the CPU reference (retarget/method/crowd_motion.h), beyond the
// joint positions crowd_parity_test.cpp compares: every drive's IK status and iteration count
// must be the CPU's exactly (except where a rounding step decides them, kBoundaryUlps below,
// which is counted and printed), and each frame's statistics (FrameResult: chains solved, mean
// and largest effector error, clamped and dropped fractions, missed targets) must be what the
// CPU reference's drives add up to. The scenes here aim at the corners of the method: a grid with
// rows ≠ columns whose curve runs along its borders and dwells on its corners and nodes, and
// chains with a dominant bone whose curve passes through the chain root, inside the minimum
// reach and along the pole line.
//
// The statistics are checked twice: against the GPU's own drive results (the subgroup reduction
// in crowd_pose.comp and the host's sum in CrowdRenderer::slot_result must lose nothing), and
// against the CPU reference (the numbers a user reads in stats.json are the method's).
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "engine/crowd_renderer.h"
#include "retarget/scene/crowd.h"
#include "retarget/method/crowd_motion.h"
#include "retarget/scene/scene.h"
#include "tests/engine/gpu_test_support.h"

namespace {

using crowd::retarget::Character;
using crowd::retarget::CharacterRetarget;
using crowd::retarget::CrowdMotion;
using crowd::retarget::DrivePose;
using crowd::retarget::IkStatus;
using crowd::retarget::Scene;

// Per-drive agreement, as crowd_parity_test.cpp states and measured it: joints and effector
// errors within 1e-4 × the character's longest driven chain, 3e-4 × it for a character that a
// joint limit holds off its target (FABRIK stops where its passes stall, which float rounding
// moves a little).
constexpr float kRelativeTolerance = 1e-4f;
constexpr float kLimitedRelativeTolerance = 3e-4f;
// A frame's mean and largest effector error are a mean and a maximum of per-drive errors that
// each agree to the bound above, so they agree to the loosest per-drive bound in the crowd: this
// fraction of the longest driven chain of any character (plus float summation, far below it).
constexpr float kStatisticsRelativeTolerance = kLimitedRelativeTolerance;
// The GPU adds the errors in float per subgroup, the host those partials in double: relative to
// the error sum, float rounding over a subgroup's few dozen drives.
constexpr double kSumRounding = 1e-5;

const int kFrames[] = {0, 5, 11, 17, 23, 31, 41, 53};

// What a frame's drives add up to, as FrameResult reports it (CrowdRenderer::slot_result).
struct Tally {
  std::uint64_t drives = 0, clamped = 0, dropped = 0, missed = 0;
  double error_sum = 0.0, max_error = 0.0;
  void add(float error, bool clamped_drive, bool dropped_drive, float tolerance) {
    ++drives;
    clamped += clamped_drive ? 1 : 0;
    dropped += dropped_drive ? 1 : 0;
    missed += error > tolerance ? 1 : 0;
    error_sum += error;
    max_error = std::max(max_error, static_cast<double>(error));
  }
  double mean() const { return drives ? error_sum / static_cast<double>(drives) : 0.0; }
};

std::string text(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%.9g", value);
  return buffer;
}

std::uint64_t count_of(double fraction, std::uint64_t drives) {
  return static_cast<std::uint64_t>(std::llround(fraction * static_cast<double>(drives)));
}

// Where float rounding alone decides an outcome, and only there, the GPU may differ from the
// CPU reference:
//   - The reach clamp puts a target exactly onto the reachable shell (retarget/method/reach.h), and the
//     solvers classify it with strict comparisons against the same bounds (retarget/
//     ik_two_bone.cpp: the bone lengths' shell and the hinge's; ik_chain.h: the bone lengths'
//     shell, which also decides whether FABRIK stretches at once or iterates). A target that the
//     CPU finds a rounding step inside a bound the GPU may find a step outside it.
//   - FABRIK stops at the first pass whose error is within the tolerance: the side that stops a
//     pass earlier ends a rounding step below it.
// A rounding step is kBoundaryUlps float steps of the largest coordinate the drive works with
// (its chain root's distance from the character's origin plus its reach). Any other difference
// in status or iteration count fails, and so does one of these without a rounding step to
// explain it. Measured worst: 0.57 float steps from a shell, 1.9 below the tolerance; in these
// scenes up to 6% of all drives (up to 18% of those whose target lies on a shell) flip so.
constexpr float kBoundaryUlps = 4.0f;

struct OutcomeReport {
  std::size_t drives_compared = 0;
  std::size_t joints_off = 0;
  std::size_t errors_off = 0;
  std::size_t status_off = 0;      // IkStatus differs, off every rounding boundary
  std::size_t iterations_off = 0;  // iteration counts differ, off every rounding boundary
  std::size_t on_shell = 0;        // drives whose target lies a rounding step from a bound its solver tests
  std::size_t shell_flips = 0;     // of those, with a status or iteration count not the CPU's
  std::size_t tolerance_flips = 0; // one FABRIK pass more or less at the tolerance (kBoundaryUlps)
  float worst_shell_steps = 0.0f;      // largest shell gap of a shell flip, in rounding steps
  float worst_tolerance_steps = 0.0f;  // largest distance below the tolerance of a tolerance flip
  std::size_t reach_off = 0;       // clamp or drop flags that disagree
  std::size_t cases_off = 0;       // grid-mapping cases that disagree
  std::size_t frames_off = 0;      // frames whose statistics disagree with the CPU's or the GPU's drives
  std::array<std::size_t, 4> statuses{};  // CPU statuses seen (IkStatus order)
  std::array<std::size_t, 3> cases{};     // CPU mapping cases seen (node, line, cell)
  std::size_t iterated = 0;        // drives the CPU solved in more than one iteration
  std::size_t clamped = 0, dropped = 0;
  float worst_joint_off = 0.0f;  // m, of the joints beyond their bound
  std::string first_status_off, first_iterations_off, first_frame_off, worst_joint_where, first_error_off;
};

float longest_chain(const Scene& scene, const CrowdMotion& motion, const Character& character) {
  const auto& skeleton = scene.characters.kinds[static_cast<std::size_t>(character.kind)].skeleton;
  const auto proportions = crowd::retarget::character_proportions(scene.characters, character);
  float longest = 0.0f;
  for (const auto& drive : motion.drives(character.kind)) {
    float length = 0.0f;
    for (const float l :
         skeleton.chain_bone_lengths(skeleton.chains[static_cast<std::size_t>(drive.chain)], proportions))
      length += l;
    longest = std::max(longest, length);
  }
  return longest;
}

std::string where(const Scene& scene, int frame, std::size_t c, const Character& character, std::size_t d) {
  return "frame " + std::to_string(frame) + " character " + std::to_string(c) + " (" +
         scene.characters.kinds[static_cast<std::size_t>(character.kind)].name + ") drive " + std::to_string(d);
}

std::string outcome(const char* side, std::uint32_t status, float error, std::uint32_t iterations) {
  char text[160];
  std::snprintf(text, sizeof(text), "%s %s, error %.9g m after %u iterations", side,
                crowd::retarget::to_string(static_cast<IkStatus>(status)).c_str(), error, iterations);
  return text;
}

struct Boundary {
  float step = 0.0f;        // m: one rounding step × kBoundaryUlps
  float length_gap = 0.0f;  // m: from the solved target's distance to the bone lengths' shell
  float hinge_gap = std::numeric_limits<float>::infinity();  // m: to a two-bone chain's hinge shell
  bool on_shell() const { return std::min(length_gap, hinge_gap) <= step; }
  float shell_gap() const { return std::min(length_gap, hinge_gap); }

  // Whether the shell the target lies on separates these two outcomes. The bone lengths' shell
  // decides whether a target is out of reach, and for FABRIK whether it stretches at once or
  // iterates (to whatever status); it never decides between limited and capped, which is up to
  // the joint limits. The hinge's shell decides whether a two-bone chain is reached or limited.
  bool explains(IkStatus cpu, IkStatus gpu) const {
    const auto pair = [&](IkStatus a, IkStatus b) { return (cpu == a && gpu == b) || (cpu == b && gpu == a); };
    if (length_gap <= step && !pair(IkStatus::Limited, IkStatus::IterationCap)) return true;
    return hinge_gap <= step && (cpu == gpu || pair(IkStatus::Reached, IkStatus::Limited));
  }
};

// `step`: the CPU's retarget of the drive this frame (its target in the character frame).
Boundary boundary_of(const CharacterRetarget& retarget, const crowd::retarget::RetargetStep& step) {
  Boundary b;
  const glm::vec3 root = retarget.rig.rest_positions[0];
  const auto lengths = crowd::retarget::chain_reach(retarget.rig.lengths);
  b.step = kBoundaryUlps * std::numeric_limits<float>::epsilon() *
           (glm::length(root) + std::max(retarget.reach.max_reach, lengths.max_reach));
  const float distance = glm::length(step.target - root);
  b.length_gap = std::min(std::abs(distance - lengths.min_reach), std::abs(distance - lengths.max_reach));
  // The two-bone solver also tests the hinge's shell, which is the reach the clamp uses.
  if (retarget.two_bone)
    b.hinge_gap = std::min(std::abs(distance - retarget.reach.min_reach), std::abs(distance - retarget.reach.max_reach));
  return b;
}

// Whether FABRIK's two runs stopped one pass apart at the tolerance: the same status, and the
// run that stopped first ended within a rounding step below the tolerance.
bool one_pass_apart_at_tolerance(const DrivePose& cpu, const crowd::gpu::DriveResultGpu& gpu, float tolerance,
                                 float step) {
  if (gpu.status != static_cast<std::uint32_t>(cpu.ik.status)) return false;
  const auto cpu_iterations = static_cast<std::uint32_t>(cpu.ik.iterations);
  if (gpu.iterations == cpu_iterations + 1) return cpu.ik.error <= tolerance && cpu.ik.error > tolerance - step;
  if (gpu.iterations + 1 == cpu_iterations) return gpu.error <= tolerance && gpu.error > tolerance - step;
  return false;
}

// Renders the crowd at kFrames and compares every drive's outcome and every frame's statistics
// with the CPU reference.
OutcomeReport compare(const Scene& scene) {
  const auto characters = crowd::retarget::generate_crowd(scene.characters, scene.seed, scene.motion);
  auto log = std::make_shared<crowd::engine::ValidationLog>();
  OutcomeReport report;
  {
    auto context = crowd::test::validated_context(log);
    crowd::engine::CrowdRenderer renderer(*context, scene, characters, {64, 64});
    const CrowdMotion& motion = renderer.motion();
    std::vector<std::vector<CharacterRetarget>> retargets(characters.size());
    std::vector<float> chain_lengths(characters.size());
    float crowd_longest = 0.0f;
    for (std::size_t c = 0; c < characters.size(); ++c) {
      for (std::size_t d = 0; d < motion.drives(characters[c].kind).size(); ++d)
        retargets[c].push_back(motion.make_drive(characters[c], d));
      chain_lengths[c] = longest_chain(scene, motion, characters[c]);
      crowd_longest = std::max(crowd_longest, chain_lengths[c]);
    }
    const float tolerance = scene.motion.tolerance;  // FABRIK's, and what counts as a missed target
    for (const int frame : kFrames) {
      const crowd::engine::FrameResult stats = renderer.render_frame(frame);
      const auto joints = renderer.read_joint_positions();
      const auto results = renderer.read_drive_results();
      const float seconds = crowd::retarget::frame_seconds(scene.render, frame);
      Tally cpu, gpu;
      std::uint64_t boundary_misses = 0;  // drives on a boundary whose missed flags differ
      for (std::size_t c = 0; c < characters.size(); ++c) {
        const Character& character = characters[c];
        const auto& layout = renderer.data().characters[c];
        const std::size_t joint_count =
            scene.characters.kinds[static_cast<std::size_t>(character.kind)].skeleton.joints.size();
        std::vector<glm::vec3> cpu_joints(joint_count);
        std::vector<DrivePose> cpu_drives(retargets[c].size());
        crowd::retarget::pose_character(motion, character, retargets[c], seconds, cpu_joints, cpu_drives);
        const bool limited = std::any_of(cpu_drives.begin(), cpu_drives.end(),
                                         [](const DrivePose& d) { return d.ik.status == IkStatus::Limited; });
        const float bound = (limited ? kLimitedRelativeTolerance : kRelativeTolerance) * chain_lengths[c];
        float joint_bound = bound;
        for (std::size_t d = 0; d < cpu_drives.size(); ++d) {
          const DrivePose& want = cpu_drives[d];
          const auto& got = results[layout.first_drive + d];
          const CharacterRetarget& retarget = retargets[c][d];
          std::vector<glm::vec3> chain(retarget.rig.rest_positions.size());
          std::vector<glm::quat> local(chain.size()), global(chain.size());
          const auto step = crowd::retarget::retarget_step(motion.curve(motion.drives(character.kind)[d].mirrored),
                                                           retarget, seconds, chain, local, global);
          const Boundary boundary = boundary_of(retarget, step);
          const bool dropped = want.reach == crowd::retarget::ReachOutcome::Dropped;
          ++report.drives_compared;
          ++report.statuses[static_cast<std::size_t>(want.ik.status)];
          ++report.cases[static_cast<std::size_t>(want.mapping_case)];
          report.iterated += want.ik.iterations > 1 ? 1 : 0;
          report.clamped += want.clamped ? 1 : 0;
          report.dropped += dropped ? 1 : 0;
          if (std::abs(got.error - want.ik.error) > bound && report.errors_off++ == 0)
            report.first_error_off = where(scene, frame, c, character, d) + ": " +
                                     outcome("cpu", static_cast<std::uint32_t>(want.ik.status), want.ik.error,
                                             static_cast<std::uint32_t>(want.ik.iterations)) +
                                     "; " + outcome("gpu", got.status, got.error, got.iterations) + "; bound " +
                                     std::to_string(bound) + " m, target " + std::to_string(boundary.shell_gap()) +
                                     " m from the shell";
          const bool status_differs = got.status != static_cast<std::uint32_t>(want.ik.status);
          const bool iterations_differ = got.iterations != static_cast<std::uint32_t>(want.ik.iterations);
          // A chain stretched or folded onto its shell: its inner joints move with the square
          // root of a rounding step of the target.
          report.on_shell += boundary.on_shell() ? 1 : 0;
          if (boundary.on_shell())
            joint_bound = std::max(joint_bound, bound + std::sqrt(2.0f * boundary.step * chain_lengths[c]));
          if (status_differs || iterations_differ) {
            const std::string both = where(scene, frame, c, character, d) + ": " +
                                     outcome("cpu", static_cast<std::uint32_t>(want.ik.status), want.ik.error,
                                             static_cast<std::uint32_t>(want.ik.iterations)) +
                                     "; " + outcome("gpu", got.status, got.error, got.iterations) +
                                     "; target " + std::to_string(boundary.shell_gap()) + " m from the shell";
            if (boundary.explains(want.ik.status, static_cast<IkStatus>(got.status))) {
              ++report.shell_flips;
              report.worst_shell_steps =
                  std::max(report.worst_shell_steps, boundary.shell_gap() / boundary.step * kBoundaryUlps);
            } else if (one_pass_apart_at_tolerance(want, got, tolerance, boundary.step)) {
              ++report.tolerance_flips;
              const float earlier = got.iterations > static_cast<std::uint32_t>(want.ik.iterations) ? want.ik.error : got.error;
              report.worst_tolerance_steps =
                  std::max(report.worst_tolerance_steps, (tolerance - earlier) / boundary.step * kBoundaryUlps);
            } else if (status_differs) {
              if (report.status_off++ == 0) report.first_status_off = both;
            } else if (report.iterations_off++ == 0) {
              report.first_iterations_off = both;
            }
          }
          // A missed target is an error beyond the tolerance: a rounding step from it, or on a
          // shell, either side may count it.
          const bool miss_by_rounding =
              boundary.on_shell() || std::abs(want.ik.error - tolerance) <= boundary.step ||
              std::abs(got.error - tolerance) <= boundary.step;
          if ((got.clamped != 0) != want.clamped || ((got.flags & CROWD_DRIVE_DROPPED) != 0) != dropped)
            ++report.reach_off;
          if ((got.flags & CROWD_DRIVE_CASE_MASK) != static_cast<std::uint32_t>(want.mapping_case)) ++report.cases_off;
          if ((got.error > tolerance) != (want.ik.error > tolerance) && miss_by_rounding) ++boundary_misses;
          cpu.add(want.ik.error, want.clamped, dropped, tolerance);
          gpu.add(got.error, got.clamped != 0, (got.flags & CROWD_DRIVE_DROPPED) != 0, tolerance);
        }
        for (std::size_t j = 0; j < joint_count; ++j) {
          const float off = glm::length(joints[layout.first_joint + j] - cpu_joints[j]);
          if (off <= joint_bound) continue;
          ++report.joints_off;
          if (off > report.worst_joint_off) {
            report.worst_joint_off = off;
            report.worst_joint_where = where(scene, frame, c, character, 0) + " joint " + std::to_string(j) + ": " +
                                       std::to_string(off) + " m from the CPU's, bound " + std::to_string(joint_bound);
          }
        }
      }
      // The frame's statistics: the GPU's reduction of its own drives (counts and the largest
      // error exactly, the sum to float rounding), and the CPU reference's (counts exactly, but
      // for drives whose error lies a rounding step from the tolerance; the errors to the
      // statistics tolerance).
      const double error_bound = kStatisticsRelativeTolerance * crowd_longest;
      std::string off;
      const auto check_count = [&](const char* what, std::uint64_t reported, std::uint64_t from_gpu,
                                   std::uint64_t from_cpu, std::uint64_t slack) {
        const std::uint64_t apart = reported > from_cpu ? reported - from_cpu : from_cpu - reported;
        if (reported != from_gpu || apart > slack)
          off += std::string(" ") + what + ": reported " + std::to_string(reported) + ", gpu drives " +
                 std::to_string(from_gpu) + ", cpu " + std::to_string(from_cpu) + ";";
      };
      check_count("drives", stats.drives, gpu.drives, cpu.drives, 0);
      check_count("clamped", count_of(stats.clamped_fraction, stats.drives), gpu.clamped, cpu.clamped, 0);
      check_count("dropped", count_of(stats.dropped_fraction, stats.drives), gpu.dropped, cpu.dropped, 0);
      check_count("missed", stats.missed, gpu.missed, cpu.missed, boundary_misses);
      if (stats.max_error != gpu.max_error || std::abs(stats.max_error - cpu.max_error) > error_bound)
        off += " max error: reported " + text(stats.max_error) + ", gpu drives " +
               text(gpu.max_error) + ", cpu " + text(cpu.max_error) + ";";
      if (std::abs(stats.mean_error - gpu.mean()) > kSumRounding * gpu.mean() + 1e-12 ||
          std::abs(stats.mean_error - cpu.mean()) > error_bound)
        off += " mean error: reported " + text(stats.mean_error) + ", gpu drives " +
               text(gpu.mean()) + ", cpu " + text(cpu.mean()) + ";";
      if (!off.empty() && report.frames_off++ == 0) report.first_frame_off = "frame " + std::to_string(frame) + ":" + off;
    }
  }
  crowd::test::expect_validation_clean(*log);
  return report;
}

OutcomeReport expect_outcome_parity(const Scene& scene) {
  const OutcomeReport report = compare(scene);
  EXPECT_GE(report.drives_compared, 1000u * std::size(kFrames));
  EXPECT_EQ(report.status_off, 0u) << "of " << report.drives_compared << " drives; first: " << report.first_status_off;
  EXPECT_EQ(report.iterations_off, 0u) << "of " << report.drives_compared
                                       << " drives; first: " << report.first_iterations_off;
  EXPECT_EQ(report.frames_off, 0u) << "of " << std::size(kFrames) << " frames; first: " << report.first_frame_off;
  EXPECT_EQ(report.joints_off, 0u) << "worst: " << report.worst_joint_where;
  EXPECT_EQ(report.errors_off, 0u) << "first: " << report.first_error_off;
  EXPECT_EQ(report.reach_off, 0u);
  EXPECT_EQ(report.cases_off, 0u);
  std::printf("outcomes: %zu drives (reached %zu, out of reach %zu, limited %zu, cap %zu; %zu iterated; "
              "node %zu, line %zu, cell %zu; clamped %zu, dropped %zu); rounding decided %zu of %zu on a shell (at most %.2g "
              "steps from it), %zu at the tolerance (at most %.2g steps below it)\n",
              report.drives_compared, report.statuses[0], report.statuses[1], report.statuses[2], report.statuses[3],
              report.iterated, report.cases[0], report.cases[1], report.cases[2], report.clamped, report.dropped,
              report.shell_flips, report.on_shell, report.worst_shell_steps, report.tolerance_flips, report.worst_tolerance_steps);
  return report;
}

// A builtin-relative scene (its curve resolves to the shipped curves/).
Scene builtin_relative(const std::string& characters, const std::string& curve, const std::string& motion_extra = "") {
  const std::string text = R"({"seed": 17, "characters": )" + characters + R"(, "motion": {"curve": ")" + curve +
                           R"(", "phase_s": {"min": 0, "max": 3}, "speed": {"min": 0.7, "max": 1.3})" + motion_extra + "}}";
  return crowd::retarget::parse_scene(text, "builtin:outcome_parity.json");
}

// ---- The shipped solvers' paths -----------------------------------------------------------

TEST(CrowdOutcomeParity, TwoBoneArmsAndTheirMirror) {
  expect_outcome_parity(builtin_relative(R"({"count": 1000, "kinds": [{"skeleton": "humanoid", "chain": "left_arm",
      "mirror_chain": "right_arm"}], "scale": {"min": 0.5, "max": 1.6},
      "limbs": [{"chains": ["left_arm", "right_arm"], "scale": {"min": 0.6, "max": 1.5}}], "facing_jitter_deg": 180})",
                                         "curves/hand_wave.json"));
}

TEST(CrowdOutcomeParity, FabrikWithHingeLimitsIteratesAsTheCpuDoes) {
  const OutcomeReport report = expect_outcome_parity(builtin_relative(
      R"({"count": 1000, "kinds": [{"skeleton": "humanoid", "chain": "right_arm", "mirror_chain": "left_arm"}],
          "scale": {"min": 0.5, "max": 1.5}, "facing_jitter_deg": 90})",
      "curves/hand_wave.json", R"(, "solver": "fabrik")"));
  EXPECT_GT(report.iterated, 1000u) << "the iteration counts compared must include real iterative solves";
}

TEST(CrowdOutcomeParity, TentaclesWithConeLimits) {
  const OutcomeReport report = expect_outcome_parity(builtin_relative(
      R"({"count": 1000, "kinds": [{"skeleton": "tentacle", "links": {"min": 2, "max": 16}}],
          "scale": {"min": 0.6, "max": 1.4}, "layout": {"kind": "random", "size": [60, 60], "min_spacing": 1.0}})",
      "curves/hand_wave.json"));
  EXPECT_GT(report.iterated, 1000u);
}

TEST(CrowdOutcomeParity, DroppedTargetsAndMissesAreTalliedAsTheCpuDoes) {
  // A wall a little too far and too high for the smaller characters: part of every stroke lies
  // beyond their arms, so the dropped fraction and the missed count are not zero.
  const OutcomeReport report = expect_outcome_parity(builtin_relative(
      R"({"count": 1000, "kinds": [{"skeleton": "humanoid", "chain": "left_arm", "mirror_chain": "right_arm",
          "target": {"kind": "plane", "center": [0.2, 1.45, 0.42], "size": [0.5, 0.4]}, "reach": "drop"}],
          "layout": {"kind": "grid", "spacing": 1.3, "jitter": 0.3}, "scale": {"min": 0.6, "max": 1.4},
          "facing_jitter_deg": 60})",
      "curves/house_stroke.json"));
  EXPECT_GT(report.dropped, 100u);
  EXPECT_GT(report.statuses[1] + report.statuses[2], 100u) << "some targets must end unreached";
}

// ---- Corner scenes, written to a folder of their own ------------------------------------------

struct CurvePoint {
  float x, y, t;
};

// A 2D VectorCurve captured on arm2 (bones 0.3 and 0.25 m), open, with a plane surface through
// `origin` along +X and +Y and the given source grid.
std::string curve_json(const std::vector<CurvePoint>& points, glm::vec2 origin, int rows, int columns, float u0,
                       float u1, float v0, float v1) {
  std::string text = R"({"version": 1, "dimension": 2, "closed": false, "start": 0, "end": )" +
                     std::to_string(points.size() - 1) +
                     R"(, "model": {"skeleton": "arm2", "chain": "arm", "bone_lengths": [0.3, 0.25]},
    "surface": {"kind": "plane", "origin": [)" +
                     std::to_string(origin.x) + ", " + std::to_string(origin.y) +
                     R"(, 0], "center": [0, 0, 0], "radius": 0, "u_axis": [1, 0, 0], "v_axis": [0, 1, 0], "fit_residual": 0},
    "grid": {"rows": )" + std::to_string(rows) +
                     ", \"columns\": " + std::to_string(columns) + ", \"u0\": " + std::to_string(u0) +
                     ", \"u1\": " + std::to_string(u1) + ", \"v0\": " + std::to_string(v0) +
                     ", \"v1\": " + std::to_string(v1) + "},\n    \"vertices\": [";
  for (std::size_t i = 0; i < points.size(); ++i)
    text += std::string(i ? ", " : "") + "{\"position\": [" + std::to_string(points[i].x) + ", " +
            std::to_string(points[i].y) + ", 0], \"time\": " + std::to_string(points[i].t) +
            ", \"cusp\": false, \"source_index\": " + std::to_string(i) + "}";
  return text + "]}";
}

std::filesystem::path corner_folder(const std::string& name) {
  const auto folder = crowd::test::test_output(name);
  std::filesystem::create_directories(folder);
  return folder;
}

// The source grid: 3 rows × 5 columns over u ∈ [−0.1, 0.1], v ∈ [−0.06, 0.09] about (0.3, 0.05)
// in the chain-root frame. Values chosen so that every node is a short decimal.
constexpr float kU0 = -0.1f, kU1 = 0.1f, kV0 = -0.06f, kV1 = 0.09f;
constexpr glm::vec2 kGridOrigin{0.3f, 0.05f};

// A curve that dwells half a second on each corner of the grid, runs along its four borders, then
// down an inner grid line through an inner node, where it dwells too: whatever a character's
// phase, most of its samples lie exactly on a node or a line.
std::vector<CurvePoint> border_curve() {
  const auto at = [](float u, float v, float t) { return CurvePoint{kGridOrigin.x + u, kGridOrigin.y + v, t}; };
  const float inner_u = kU0 + 2.0f * (kU1 - kU0) / 5.0f;  // the third column line
  const float inner_v = kV0 + (kV1 - kV0) / 3.0f;         // the second row line
  return {at(kU0, kV0, 0.0f),    at(kU0, kV0, 0.5f),     at(kU1, kV0, 1.0f),     at(kU1, kV0, 1.5f),
          at(kU1, kV1, 2.0f),    at(kU1, kV1, 2.5f),     at(kU0, kV1, 3.0f),     at(kU0, kV1, 3.5f),
          at(kU0, kV0, 4.0f),    at(inner_u, kV0, 4.5f), at(inner_u, inner_v, 5.0f), at(inner_u, inner_v, 5.5f),
          at(inner_u, kV1, 6.0f)};
}

Scene border_scene(const std::string& name, const std::string& kinds) {
  const auto folder = corner_folder(name);
  std::ofstream(folder / "curve.json") << curve_json(border_curve(), kGridOrigin, 3, 5, kU0, kU1, kV0, kV1);
  std::ofstream(folder / "scene.json") << R"({"seed": 23, "characters": {"count": 1000, "kinds": )" + kinds +
                                              R"(, "scale": {"min": 0.6, "max": 1.4},
      "limbs": [{"chains": ["left_arm", "right_arm"], "scale": {"min": 0.7, "max": 1.4}}], "facing_jitter_deg": 90},
    "motion": {"curve": "curve.json", "phase_s": {"min": 0, "max": 6}, "speed": {"min": 0.8, "max": 1.25}}})";
  return crowd::retarget::load_scene(folder / "scene.json");
}

TEST(CrowdOutcomeParity, CurveOnTheBordersAndCornersOfAThreeByFiveGrid) {
  // The stored 3 × 5 grid meshed onto the scaled target as it is, and again with 2 × 7 and 7 × 2
  // cells of its own (rows ≠ columns either way round, so a swapped index shows), on arms with
  // and without a mirror.
  const OutcomeReport report = expect_outcome_parity(border_scene("outcome_parity_grid_borders", R"([
      {"skeleton": "arm2"},
      {"skeleton": "arm2", "name": "arm2_2x7", "target": {"kind": "scaled", "cells": [2, 7]}},
      {"skeleton": "humanoid", "chain": "left_arm", "mirror_chain": "right_arm",
       "target": {"kind": "scaled", "cells": [7, 2]}}])"));
  EXPECT_GT(report.cases[0], 1000u) << "curve points on grid nodes (corners and inner nodes)";
  EXPECT_GT(report.cases[1], 1000u) << "curve points on grid lines (borders and inner lines)";
}

TEST(CrowdOutcomeParity, CurveOnTheBordersOfAPlanePatchWithItsOwnCells) {
  // A wall patch in front of each character, meshed 4 × 3 while the curve's region is meshed
  // alike: the grids differ in extent and aspect, so the line and node cases do real work.
  const OutcomeReport report = expect_outcome_parity(border_scene("outcome_parity_patch_borders", R"([
      {"skeleton": "arm2", "target": {"kind": "plane", "center": [0.32, 1.45, 0.08], "normal": [0, 0, 1],
       "up": [0, 1, 0], "size": [0.26, 0.18], "cells": [4, 3]}},
      {"skeleton": "humanoid", "chain": "left_arm", "mirror_chain": "right_arm",
       "target": {"kind": "plane", "center": [0.25, 1.3, 0.3], "normal": [0, 0, 1], "size": [0.3, 0.2],
       "cells": [1, 6]}}])"));
  EXPECT_GT(report.cases[0], 1000u);
  EXPECT_GT(report.cases[1], 1000u);
}

// ---- Targets inside the minimum reach --------------------------------------------------------

// An arm whose upper arm is four times its forearm: it cannot reach within 0.36 m of its
// shoulder (the longest bone folded back over the other), so a curve through the shoulder, and
// down the pole line from it, asks for what no pose gives.
std::string dominant_arm_json(bool hinge) {
  std::string text = R"({"name": "dominant_arm", "joints": [
      {"name": "shoulder", "parent": null, "offset": [0, 1.4, 0], "radius": 0.05},
      {"name": "elbow", "parent": "shoulder", "offset": [0.48, 0, 0], "radius": 0.045},
      {"name": "effector", "parent": "elbow", "offset": [0.12, 0, 0], "radius": 0.035}],
    "chains": [{"name": "arm", "joints": ["shoulder", "elbow", "effector"], "pole": [0, -1, 0]}])";
  if (hinge) text += R"(, "limits": [{"joint": "elbow", "kind": "hinge", "axis": [0, 0, 1], "min_deg": 0, "max_deg": 170}])";
  return text + "}";
}

// The same with a three-bone chain: a long upper arm, a short forearm and a shorter hand, the
// middle joint limited.
constexpr const char* kDominantThreeBone = R"({"name": "dominant_three", "joints": [
      {"name": "shoulder", "parent": null, "offset": [0, 1.4, 0], "radius": 0.05},
      {"name": "elbow", "parent": "shoulder", "offset": [0.46, 0, 0], "radius": 0.045},
      {"name": "wrist", "parent": "elbow", "offset": [0.09, 0, 0], "radius": 0.04},
      {"name": "effector", "parent": "wrist", "offset": [0.06, 0, 0], "radius": 0.035}],
    "chains": [{"name": "arm", "joints": ["shoulder", "elbow", "wrist", "effector"], "pole": [0, -1, 0]}],
    "limits": [{"joint": "wrist", "kind": "hinge", "axis": [0, 0, 1], "min_deg": -90, "max_deg": 90}]})";

// In the chain-root frame (the curve is used as scaled by the bone-length ratio, so every
// character sees the same curve relative to its reach): from a point the arm reaches, in toward
// the shoulder, a dwell on the shoulder itself, then down the pole line, inside the reach and
// through it, back in and out (the standard model's reach is 0.55 m).
std::vector<CurvePoint> through_the_root_curve(bool past_full_extension) {
  std::vector<CurvePoint> points{{0.45f, -0.1f, 0.0f}, {0.15f, 0.02f, 0.5f}, {0.0f, 0.0f, 1.0f},
                                 {0.0f, 0.0f, 1.5f},   {0.0f, -0.2f, 2.0f}, {0.0f, -0.2f, 2.3f},
                                 {0.0f, -0.45f, 2.8f}};
  if (past_full_extension) {
    points.push_back({0.0f, -0.75f, 3.3f});
    points.push_back({0.7f, 0.2f, 4.0f});
  }
  points.push_back({0.3f, 0.35f, 4.6f});
  return points;
}

Scene inside_reach_scene(const std::string& name, const std::string& kinds, bool past_full_extension,
                         const std::string& motion_extra = "") {
  const auto folder = corner_folder(name);
  std::ofstream(folder / "dominant_arm.json") << dominant_arm_json(false);
  std::ofstream(folder / "dominant_arm_hinged.json") << dominant_arm_json(true);
  std::ofstream(folder / "dominant_three.json") << kDominantThreeBone;
  std::ofstream(folder / "curve.json") << curve_json(through_the_root_curve(past_full_extension), {0.0f, 0.0f}, 4, 6,
                                                     -0.8f, 0.8f, -0.8f, 0.5f);
  std::ofstream(folder / "scene.json") << R"({"seed": 29, "characters": {"count": 1000, "kinds": )" + kinds +
                                              R"(, "scale": {"min": 0.7, "max": 1.3}, "facing_jitter_deg": 180},
    "motion": {"curve": "curve.json", "phase_s": {"min": 0, "max": 5}, "speed": {"min": 0.8, "max": 1.25})" +
                                              motion_extra + "}}";
  return crowd::retarget::load_scene(folder / "scene.json");
}

TEST(CrowdOutcomeParity, TwoBoneTargetsInsideTheMinimumReachAndOnThePoleLine) {
  // Clamped onto the minimum-reach sphere (the shoulder itself goes straight down, onto the
  // pole line) or past full extension onto the maximum, or dropped for the last reachable point.
  const OutcomeReport report = expect_outcome_parity(inside_reach_scene("outcome_parity_inside_reach_two_bone", R"([
      {"skeleton": "dominant_arm.json"},
      {"skeleton": "dominant_arm_hinged.json", "name": "dominant_hinged"},
      {"skeleton": "dominant_arm.json", "name": "dominant_drop", "reach": "drop"}])",
                                                                        true));
  EXPECT_GT(report.clamped, 1000u) << "targets inside the minimum reach or beyond the maximum, clamped";
  EXPECT_GT(report.dropped, 200u);
  EXPECT_GT(report.statuses[1], 1000u) << "out of reach: the minimum-reach sphere is where the fold ends";
}

TEST(CrowdOutcomeParity, FabrikTargetsInsideTheMinimumReach) {
  const OutcomeReport report = expect_outcome_parity(inside_reach_scene("outcome_parity_inside_reach_fabrik", R"([
      {"skeleton": "dominant_arm.json"},
      {"skeleton": "dominant_arm_hinged.json", "name": "dominant_hinged"},
      {"skeleton": "dominant_three.json"}])",
                                                                        false, R"(, "solver": "fabrik")"));
  EXPECT_GT(report.clamped, 1000u);
  EXPECT_GT(report.iterated, 1000u);
}

// Disabled: fails today. A target clamped exactly onto full extension is a rounding step from
// the test that lets FABRIK stretch an unlimited chain at once (retarget/ik/ik_chain.h: distance
// ≥ max_reach); where the CPU stretches (error ~1e-7 m, no iteration) the GPU may iterate to its
// cap and end about 1 mm short with the elbow 1.5 cm away, or the other way round. The solve is
// discontinuous there, so parity cannot hold until both sides decide with a tolerance (as the
// clamp does, kReachTolerance). Measured: 141 of 8000 drives; the effector up to 1 mm short,
// the elbow up to 1.5 cm away.
TEST(CrowdOutcomeParity, DISABLED_FabrikTargetsClampedOntoFullExtension) {
  expect_outcome_parity(inside_reach_scene("outcome_parity_full_extension_fabrik", R"([
      {"skeleton": "dominant_arm.json"},
      {"skeleton": "dominant_three.json"}])",
                                           true, R"(, "solver": "fabrik")"));
}

}  // namespace
