// A property of the GPU crowd's compute pass (shaders/crowd_pose.comp): whatever target a scene
// the loader accepts can give a chain, every joint, target and effector error the pass writes is
// finite, every status is one of IkStatus's and no solve runs past the iteration cap. The pass
// is fed about a million hostile targets: a curve that dwells on the chain root, runs down the
// pole line inside, onto and past full extension, through the rest direction at full extension,
// and out to the largest coordinates a scene may hold; chains with zero-length bones (first,
// middle and last), with one bone far longer than the other, hinged and coned, solved two-bone
// and by FABRIK, clamped and dropped, at the smallest and largest character scales, speeds and
// phases. Nothing is compared with the CPU here (crowd_parity_test.cpp and
// crowd_outcome_parity_test.cpp do that); this only asks that nothing comes out NaN or infinite.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "engine/crowd_renderer.h"
#include "retarget/scene/crowd.h"
#include "retarget/ik/ik_chain.h"
#include "retarget/scene/scene.h"
#include "retarget/method/finite.h"
#include "tests/engine/gpu_test_support.h"

namespace {

using crowd::retarget::Scene;

// The largest coordinate a stored curve may hold (the loader's bound on every number it reads).
constexpr float kLargest = 1e6f;

// Frames per scene. FABRIK costs about 20 µs a hostile target on lavapipe (two cores), the
// two-bone solve about 3 µs: the mix is weighted toward two-bone chains to keep the million
// targets near 15 s.
constexpr int kFrameCount = 25;

// A skeleton of one chain through every joint, j0 (the root) … jn, with these offsets (JSON
// arrays). Appended piece by piece: GCC 12's -Wrestrict misfires on `"x" + string`.
std::string skeleton(const std::string& name, const std::vector<std::string>& offsets, const std::string& extra = "") {
  std::string text = "{\"name\": \"";
  text += name;
  text += "\", \"joints\": [";
  std::string chain;
  for (std::size_t i = 0; i < offsets.size(); ++i) {
    if (i) {
      text += ", ";
      chain += ", ";
    }
    text += "{\"name\": \"j";
    text += std::to_string(i);
    text += "\", \"parent\": ";
    if (i) {
      text += "\"j";
      text += std::to_string(i - 1);
      text += "\"";
    } else {
      text += "null";
    }
    text += ", \"offset\": ";
    text += offsets[i];
    text += ", \"radius\": 0.03}";
    chain += "\"j";
    chain += std::to_string(i);
    chain += "\"";
  }
  text += "], \"chains\": [{\"name\": \"arm\", \"joints\": [";
  text += chain;
  text += "], \"pole\": [0, -1, 0]}]";
  text += extra;
  text += "}";
  return text;
}

// A 3D curve in the standard model's chain-root frame (arm2: bones 0.3 and 0.25 m, reach 0.55 m),
// on a plane surface through the root, open (so it plays ping-pong).
std::string hostile_curve() {
  const float h = kLargest;
  struct Point {
    float x, y, z, t;
  };
  const Point points[] = {
      {0, 0, 0, 0.0f},         {0, 0, 0, 0.2f},          // the chain root itself
      {0, -0.3f, 0, 0.4f},     {0, -0.55f, 0, 0.6f},     // down the pole line, onto full extension
      {0, -3.0f, 0, 0.8f},     {0, 0, -0.4f, 1.0f},      // past it; the humanoid arms' pole line
      {0.55f, 0, 0, 1.2f},     {0.55f, 0, 0, 1.3f},      // the rest direction at full extension
      {1e-7f, 0, 0, 1.4f},     {0, 0, 0, 1.45f},         // a hair off the root, back onto it
      {h, h, -h, 1.7f},        {-h, h, h, 1.9f},         // the largest coordinates
      {h, -h, h, 2.0f},        {0, -h, 0, 2.1f},         // ... one of them on the pole line
      {0, 1e-3f, 0, 2.3f},     {0.3f, 0.2f, 0.1f, 2.6f}};
  std::string text = R"({"version": 1, "dimension": 3, "closed": false, "start": 0, "end": )" +
                     std::to_string(std::size(points) - 1) +
                     R"(, "model": {"skeleton": "arm2", "chain": "arm", "bone_lengths": [0.3, 0.25]},
    "surface": {"kind": "plane", "origin": [0, 0, 0], "center": [0, 0, 0], "radius": 0, "u_axis": [1, 0, 0], "v_axis": [0, 1, 0], "fit_residual": 0},
    "grid": {"rows": 3, "columns": 5, "u0": -1, "u1": 1, "v0": -1, "v1": 1}, "vertices": [)";
  for (std::size_t i = 0; i < std::size(points); ++i) {
    char vertex[200];
    std::snprintf(vertex, sizeof(vertex), "%s{\"position\": [%.9g, %.9g, %.9g], \"time\": %.9g, \"cusp\": false, \"source_index\": %zu}",
                  i ? ", " : "", points[i].x, points[i].y, points[i].z, points[i].t, i);
    text += vertex;
  }
  return text + "]}";
}

// The chains, written beside the scene: two-bone chains with bones alike (no minimum reach, so a
// target on the root reaches the solver as it is), one bone ten times the other, a zero-length
// upper arm or forearm; three-bone chains with a zero-length middle bone under a cone, and a
// dominant upper arm under a hinge.
void write_skeletons(const std::filesystem::path& folder) {
  const std::string root = "[0, 1.4, 0]";
  std::ofstream(folder / "equal.json") << skeleton("equal", {root, "[0.3, 0, 0]", "[0.3, 0, 0]"});
  std::ofstream(folder / "dominant.json") << skeleton("dominant", {root, "[0.5, 0, 0]", "[0.05, 0, 0]"});
  std::ofstream(folder / "zero_upper.json") << skeleton("zero_upper", {root, "[0, 0, 0]", "[0.4, 0, 0]"});
  std::ofstream(folder / "zero_fore.json") << skeleton("zero_fore", {root, "[0.4, 0, 0]", "[0, 0, 0]"});
  std::ofstream(folder / "zero_middle.json")
      << skeleton("zero_middle", {root, "[0.3, 0, 0]", "[0, 0, 0]", "[0.25, 0, 0]"},
                  R"(, "limits": [{"joint": "j0", "kind": "cone", "max_deg": 60}])");
  std::ofstream(folder / "hinged_dominant.json")
      << skeleton("hinged_dominant", {root, "[0.45, 0, 0]", "[0.1, 0, 0]", "[0.02, 0, 0]"},
                  R"(, "limits": [{"joint": "j1", "kind": "hinge", "axis": [0, 0, 1], "min_deg": 0, "max_deg": 170}])");
}

// `kinds`: the scene's characters.kinds entries. Characters range from a thousandth of the
// skeletons' size to a hundred times it (arms up to 100 × that again), at speeds from 0.001 to
// 100 and phases of ±10^6 s: the extremes a scene may give.
Scene hostile_scene(const std::string& name, const std::string& solver, int count, const std::string& kinds) {
  const auto folder = crowd::test::test_output(name);
  std::filesystem::create_directories(folder);
  std::ofstream(folder / "curve.json") << hostile_curve();
  write_skeletons(folder);
  // Drawn by nobody: the camera stands far off, looking away from the crowd (whose giants' arms
  // reach kilometres), so a frame's cost is the compute pass, not lavapipe's vertex stage.
  std::ofstream(folder / "scene.json") << R"({"seed": 31, "characters": {"count": )" + std::to_string(count) +
                                              R"(, "kinds": [)" + kinds + R"(],
      "layout": {"kind": "grid", "spacing": 0.5}, "scale": {"min": 0.001, "max": 100}, "facing_jitter_deg": 180,
      "limbs": [{"chains": ["left_arm", "right_arm"], "scale": {"min": 0.001, "max": 100}}]},
    "motion": {"curve": "curve.json", "solver": ")" + solver + R"(", "phase_s": {"min": -1000000, "max": 1000000},
      "speed": {"min": 0.001, "max": 100}},
    "camera": {"position": [0, 10, 100000], "target": [0, 10, 100100]},
    "render": {"fps": 7}})";
  return crowd::retarget::load_scene(folder / "scene.json");
}

// Two-bone chains of every shape, clamped and dropped, on the scaled surface, on a sphere about
// the chain root and on a tiny world patch; the three-bone chains and tentacles by FABRIK.
constexpr const char* kAutoKinds = R"(
    {"skeleton": "equal.json", "weight": 2}, {"skeleton": "dominant.json", "weight": 2},
    {"skeleton": "zero_upper.json"}, {"skeleton": "zero_fore.json"},
    {"skeleton": "dominant.json", "name": "dominant_drop", "reach": "drop"},
    {"skeleton": "equal.json", "name": "equal_sphere", "target": {"kind": "sphere", "center": "chain_root",
     "radius_of_reach": 1, "longitude_deg": [-180, 180], "latitude_deg": [-89, 89], "cells": [1, 9]}},
    {"skeleton": "humanoid", "chain": "left_arm", "mirror_chain": "right_arm", "weight": 2},
    {"skeleton": "humanoid", "name": "humanoid_wall", "chain": "right_arm", "mirror_chain": "left_arm",
     "target": {"kind": "plane", "frame": "world", "center": [0, 1.3, 0], "size": [0.01, 0.01]}, "reach": "drop",
     "weight": 0.5},
    {"skeleton": "zero_middle.json", "weight": 0.5}, {"skeleton": "hinged_dominant.json", "weight": 0.5},
    {"skeleton": "zero_middle.json", "name": "zero_middle_drop", "reach": "drop", "weight": 0.25},
    {"skeleton": "tentacle", "links": {"min": 2, "max": 5}, "weight": 0.5})";

// The same two-bone chains, every one solved by FABRIK instead.
constexpr const char* kFabrikKinds = R"(
    {"skeleton": "equal.json"}, {"skeleton": "dominant.json"}, {"skeleton": "zero_upper.json"},
    {"skeleton": "zero_fore.json"}, {"skeleton": "dominant.json", "name": "dominant_drop", "reach": "drop"},
    {"skeleton": "humanoid", "chain": "left_arm", "mirror_chain": "right_arm"})";

using crowd::retarget::finite;

struct PropertyReport {
  std::uint64_t targets = 0;
  std::uint64_t non_finite_joints = 0, non_finite_results = 0, bad_statuses = 0, past_cap = 0;
  std::uint64_t non_finite_frames = 0;  // frames whose statistics are not finite
  std::uint64_t statuses[4] = {};
  std::uint64_t clamped = 0, dropped = 0;
  std::string first_bad;
};

void run(const Scene& scene, PropertyReport& report) {
  auto characters = crowd::retarget::generate_crowd(scene.characters, scene.seed, scene.motion);
  // Kind after kind: llvmpipe runs a subgroup's lanes in lockstep, so a subgroup that mixes a
  // two-bone chain, a FABRIK chain and a dropped target pays for all three solves.
  std::stable_sort(characters.begin(), characters.end(),
                   [](const auto& a, const auto& b) { return a.kind < b.kind; });
  auto log = std::make_shared<crowd::engine::ValidationLog>();
  {
    auto context = crowd::test::validated_context(log);
    crowd::engine::CrowdRenderer renderer(*context, scene, characters, {32, 32});
    const auto& data = renderer.data();
    // Which character each joint and drive belongs to, to name the first failure.
    const auto character_of = [&](std::uint64_t index, bool drive) {
      std::size_t low = 0, high = data.characters.size();
      while (high - low > 1) {
        const std::size_t middle = (low + high) / 2;
        (drive ? data.characters[middle].first_drive : data.characters[middle].first_joint) <= index ? low = middle
                                                                                                   : high = middle;
      }
      return scene.characters.kinds[static_cast<std::size_t>(characters[low].kind)].name + " character " +
             std::to_string(low);
    };
    for (int frame = 0; frame < kFrameCount; ++frame) {
      const auto stats = renderer.render_frame(frame * 37 + 1);  // spread over the curve's times
      if (!std::isfinite(stats.mean_error) || !std::isfinite(stats.max_error)) ++report.non_finite_frames;
      const auto joints = renderer.read_joint_positions();
      for (std::size_t j = 0; j < joints.size(); ++j)
        if (!finite(joints[j]) && report.non_finite_joints++ == 0 && report.first_bad.empty())
          report.first_bad = "frame " + std::to_string(frame) + ": joint of " + character_of(j, false);
      const auto results = renderer.read_drive_results();
      report.targets += results.size();
      for (std::size_t d = 0; d < results.size(); ++d) {
        const auto& r = results[d];
        const bool bad_status = r.status > static_cast<std::uint32_t>(crowd::retarget::IkStatus::IterationCap);
        if (bad_status) ++report.bad_statuses; else ++report.statuses[r.status];
        if (r.iterations > static_cast<std::uint32_t>(scene.motion.iterations)) ++report.past_cap;
        report.clamped += r.clamped ? 1 : 0;
        report.dropped += (r.flags & CROWD_DRIVE_DROPPED) ? 1 : 0;
        if ((!finite(r.target_world) || !std::isfinite(r.error)) && report.non_finite_results++ == 0 &&
            report.first_bad.empty()) {
          char text[200];
          std::snprintf(text, sizeof(text), ": target (%g, %g, %g), error %g, status %u after %u iterations",
                        r.target_world.x, r.target_world.y, r.target_world.z, r.error, r.status, r.iterations);
          report.first_bad = "frame " + std::to_string(frame) + ": drive of " + character_of(d, true) + text;
        }
      }
    }
  }
  crowd::test::expect_validation_clean(*log);
}

TEST(GpuIkProperty, AMillionHostileTargetsComeOutFinite) {
  PropertyReport report;
  run(hostile_scene("ik_property_auto", "auto", 26000, kAutoKinds), report);
  run(hostile_scene("ik_property_fabrik", "fabrik", 8000, kFabrikKinds), report);
  EXPECT_GE(report.targets, 1'000'000u);
  EXPECT_EQ(report.non_finite_joints, 0u) << report.first_bad;
  EXPECT_EQ(report.non_finite_results, 0u) << report.first_bad;
  EXPECT_EQ(report.non_finite_frames, 0u);
  EXPECT_EQ(report.bad_statuses, 0u);
  EXPECT_EQ(report.past_cap, 0u);
  // The targets must be hostile: every status, and both reach outcomes, many times over.
  for (const auto count : report.statuses) EXPECT_GT(count, 1000u);
  EXPECT_GT(report.clamped, 10'000u);
  EXPECT_GT(report.dropped, 10'000u);
  std::printf("%llu targets: reached %llu, out of reach %llu, limited %llu, capped %llu; clamped %llu, dropped %llu\n",
              static_cast<unsigned long long>(report.targets), static_cast<unsigned long long>(report.statuses[0]),
              static_cast<unsigned long long>(report.statuses[1]), static_cast<unsigned long long>(report.statuses[2]),
              static_cast<unsigned long long>(report.statuses[3]), static_cast<unsigned long long>(report.clamped),
              static_cast<unsigned long long>(report.dropped));
}

}  // namespace
