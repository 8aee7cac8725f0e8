// Throughput of the CPU reference kernels (items per second), on one thread: the numbers the GPU
// crowd's per-pass times can be read against (docs/benchmarks.md).
#include <cmath>
#include <random>
#include <vector>

#include <benchmark/benchmark.h>
#include <glm/geometric.hpp>

#include "retarget/method/cusps.h"
#include "retarget/method/grid_mapping.h"
#include "retarget/ik/ik_chain.h"
#include "retarget/ik/ik_fabrik.h"
#include "retarget/ik/ik_two_bone.h"
#include "retarget/scene/skeleton.h"
#include "retarget/method/vector_curve_builder.h"
#include "retarget/method/vectorize.h"

namespace {

using namespace crowd::retarget;

constexpr int kTargets = 1024;

// Reachable targets around a chain root at the origin, the same every run.
std::vector<glm::vec3> targets_within(float reach, unsigned seed) {
  std::mt19937 random(seed);
  std::uniform_real_distribution<float> unit(-1.0f, 1.0f);
  std::vector<glm::vec3> targets;
  while (targets.size() < kTargets) {
    const glm::vec3 p(unit(random), unit(random), unit(random));
    if (glm::length(p) <= 1.0f && glm::length(p) > 0.2f) targets.push_back(p * reach * 0.95f);
  }
  return targets;
}

// The paper's arm with its elbow hinge, as the crowd solves it every frame.
void BM_TwoBoneIk(benchmark::State& state) {
  const Skeleton arm = builtin_skeleton("arm2").value();
  const ChainRig rig = make_chain_rig(arm, arm.chains.front());
  const IkChain chain = rig.view();
  const auto targets = targets_within(0.55f, 1);
  TwoBoneOptions options;
  options.pole = arm.chains.front().pole.value_or(glm::vec3(0.0f, -1.0f, 0.0f));
  std::size_t i = 0;
  for (auto _ : state) {
    glm::vec3 positions[3] = {{0, 0, 0}, {0.30f, 0, 0}, {0.55f, 0, 0}};
    benchmark::DoNotOptimize(solve_two_bone(chain, positions, targets[i++ % kTargets], options));
    benchmark::DoNotOptimize(positions);
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
  state.SetLabel("solves");
}
BENCHMARK(BM_TwoBoneIk);

// FABRIK with the tentacle's cone limits, from the rest pose, as the crowd solves every frame.
void BM_FabrikTentacle(benchmark::State& state) {
  const int links = static_cast<int>(state.range(0));
  const Skeleton tentacle = make_tentacle(links);
  const ChainRig rig = make_chain_rig(tentacle, tentacle.chains.front());
  const IkChain chain = rig.view();
  const float reach = chain_reach(rig.lengths).max_reach;
  auto targets = targets_within(reach, 2);
  for (auto& t : targets) t += rig.rest_positions.front() + glm::vec3(0.0f, 0.3f * reach, 0.0f);
  const IkOptions options{1e-5f, 64};
  std::vector<glm::vec3> positions(rig.rest_positions.size());
  std::int64_t bone_iterations = 0;
  std::size_t i = 0;
  for (auto _ : state) {
    positions = rig.rest_positions;
    const IkResult result = solve_fabrik(chain, targets[i++ % kTargets], options, positions);
    bone_iterations += static_cast<std::int64_t>(result.iterations) * links;
    benchmark::DoNotOptimize(positions.data());
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
  state.counters["bone_iterations_per_second"] =
      benchmark::Counter(static_cast<double>(bone_iterations), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_FabrikTentacle)->Arg(2)->Arg(4)->Arg(8)->Arg(16);

// A closed, wobbly 2D curve of n samples with corners: a stand-in for a captured stroke.
RawCurve wobbly_curve(int n) {
  RawCurve curve;
  curve.dimension = 2;
  curve.closed = true;
  for (int i = 0; i < n; ++i) {
    const float t = 6.2831853f * static_cast<float>(i) / static_cast<float>(n);
    const float r = 0.3f + 0.05f * std::cos(5.0f * t) + 0.02f * std::sin(13.0f * t);
    curve.points.emplace_back(r * std::cos(t), r * std::sin(t), 0.0f);
    curve.times.push_back(static_cast<float>(i) / 30.0f);
  }
  curve.model = {"arm2", "arm", {0.30f, 0.25f}};
  return curve;
}

void BM_CuspsChordRatio(benchmark::State& state) {
  const RawCurve curve = wobbly_curve(static_cast<int>(state.range(0)));
  const ChordRatioParameters parameters{3, 0.25f};
  for (auto _ : state) benchmark::DoNotOptimize(detect_cusps_chord_ratio(curve.points, true, parameters));
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) * state.range(0));
  state.SetLabel("samples");
}
BENCHMARK(BM_CuspsChordRatio)->Arg(60)->Arg(600);

void BM_CuspsTehChin(benchmark::State& state) {
  const RawCurve curve = wobbly_curve(static_cast<int>(state.range(0)));
  for (auto _ : state) benchmark::DoNotOptimize(detect_dominant_points_teh_chin(curve.points, true));
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) * state.range(0));
  state.SetLabel("samples");
}
BENCHMARK(BM_CuspsTehChin)->Arg(60)->Arg(600);

void BM_Vectorize(benchmark::State& state) {
  const RawCurve curve = wobbly_curve(static_cast<int>(state.range(0)));
  VectorizeOptions options;
  options.distance = 0.01f;
  for (auto _ : state) benchmark::DoNotOptimize(vectorize(curve, options));
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) * state.range(0));
  state.SetLabel("samples");
}
BENCHMARK(BM_Vectorize)->Arg(60)->Arg(600);

// Grid mapping of curve points onto a scaled character's sphere patch (paper III.C), per point.
void BM_GridMappingSphere(benchmark::State& state) {
  VectorCurveOptions options;
  options.vectorize.distance = 0.01f;
  RawCurve curve = wobbly_curve(120);
  curve.dimension = 3;
  for (auto& p : curve.points) p = glm::normalize(glm::vec3(p.x, p.y, 0.35f)) * 0.45f;
  const VectorCurve stored = build_vector_curve(curve, options).curve;
  PlacementInput input;
  input.ratio = 1.3f;
  input.curve_start = stored.vertices.front().position;
  input.target_effector = 1.3f * input.curve_start;
  const GridMapping mapping = make_character_mapping(stored.surface, stored.grid, make_placement(input));
  std::size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(map_point(mapping, curve.points[i++ % curve.points.size()]));
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
  state.SetLabel("points");
}
BENCHMARK(BM_GridMappingSphere);

}  // namespace

BENCHMARK_MAIN();
