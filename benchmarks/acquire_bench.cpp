// The acquisition (acquire/, paper II.B.1) on 50 frames of 1280×720, the paper's "generally under
// 50 frames": the whole pipeline on frames in memory, its stages one by one, and reading the
// frames from PNG files, as `crowd acquire` does. Frames: a two-bone arm swinging a marker round
// a figure eight over a textured background, drawn here.
#include <cmath>
#include <filesystem>
#include <string>

#include <benchmark/benchmark.h>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "acquire/acquisition.h"
#include "acquire/effector_tracker.h"
#include "acquire/foreground.h"
#include "acquire/frame_sequence.h"
#include "acquire/marker_candidates.h"
#include "retarget/scene/skeleton.h"

namespace {

using namespace crowd::acquire;

constexpr int kFrames = 50;
const cv::Size kSize(1280, 720);
const cv::Scalar kMarker(60, 220, 50);

// The camera 1.4 m in front of arm2's shoulder, as scenes/capture_arm.json places it.
CaptureRig rig() {
  crowd::retarget::CameraSpec camera;
  camera.position = {0.28f, 1.33f, 1.4f};
  camera.target = {0.28f, 1.33f, 0.0f};
  camera.fov_y = 32.0f * 3.14159265f / 180.0f;
  const auto arm = *crowd::retarget::builtin_skeleton("arm2");
  return rig_from_model({"arm2", "arm", {0.3f, 0.25f}}, arm, glm::dvec3(0.0), 0.0, from_scene_camera(camera, kSize.width, kSize.height),
                        30.0);
}

const FrameSequence& frames() {
  static const FrameSequence sequence = [] {
    const CaptureRig r = rig();
    FrameSequence s;
    s.source = "synthetic";
    cv::Mat background(kSize, CV_8UC3);
    cv::RNG rng(1);
    rng.fill(background, cv::RNG::UNIFORM, cv::Scalar(120, 125, 130), cv::Scalar(160, 160, 165));
    cv::GaussianBlur(background, background, cv::Size(0, 0), 4.0);
    const auto shoulder = *r.camera.project(r.chain_root);
    for (int i = 0; i < kFrames; ++i) {
      const double t = 2.0 * CV_PI * i / kFrames;
      const glm::dvec3 effector(0.32 + 0.15 * std::cos(t), -0.05 + 0.16 * std::sin(t) * std::cos(t), 0.0);
      const auto hand = *r.camera.project(r.chain_root + effector);
      const glm::dvec2 elbow = 0.5 * (shoulder + hand) + glm::dvec2(0.0, 120.0);
      cv::Mat frame = background.clone();
      const auto p = [](glm::dvec2 q) { return cv::Point(static_cast<int>(q.x), static_cast<int>(q.y)); };
      cv::line(frame, p(shoulder), p(elbow), cv::Scalar(110, 150, 200), 55, cv::LINE_AA);
      cv::line(frame, p(elbow), p(hand), cv::Scalar(110, 150, 200), 45, cv::LINE_AA);
      cv::circle(frame, p(hand), 40, kMarker, cv::FILLED, cv::LINE_AA);
      s.frames.push_back(frame);
      s.numbers.push_back(i);
      s.names.push_back("synthetic frame " + std::to_string(i));
    }
    return s;
  }();
  return sequence;
}

AcquireOptions options() {
  AcquireOptions o;
  o.candidates.key = ColourKey{};
  o.candidates.key->bgr = {60, 220, 50};
  return o;
}

void label(benchmark::State& state) {
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) * kFrames);
  state.SetLabel("frames of 1280x720, " + std::to_string(kFrames) + " a run, " + std::to_string(cv::getNumThreads()) + " OpenCV threads");
}

void BM_AcquireFromMemory(benchmark::State& state) {
  const CaptureRig r = rig();
  (void)frames();  // drawn once, outside the timing
  for (auto _ : state) benchmark::DoNotOptimize(acquire_from_sequence(frames(), nullptr, r, options()));
  label(state);
}
BENCHMARK(BM_AcquireFromMemory)->Unit(benchmark::kMillisecond);

void BM_BackgroundModel(benchmark::State& state) {
  (void)frames();
  for (auto _ : state) benchmark::DoNotOptimize(foreground_masks(frames(), std::nullopt, ForegroundOptions{}));
  label(state);
}
BENCHMARK(BM_BackgroundModel)->Unit(benchmark::kMillisecond);

void BM_Candidates(benchmark::State& state) {
  const auto masks = foreground_masks(frames(), std::nullopt, ForegroundOptions{});
  const CandidateOptions o = options().candidates;
  for (auto _ : state)
    for (int i = 0; i < kFrames; ++i) benchmark::DoNotOptimize(find_candidates(frames().frames[static_cast<std::size_t>(i)], masks[static_cast<std::size_t>(i)], o));
  label(state);
}
BENCHMARK(BM_Candidates)->Unit(benchmark::kMillisecond);

void BM_Tracking(benchmark::State& state) {
  const auto masks = foreground_masks(frames(), std::nullopt, ForegroundOptions{});
  std::vector<std::vector<Candidate>> candidates;
  for (int i = 0; i < kFrames; ++i)
    candidates.push_back(find_candidates(frames().frames[static_cast<std::size_t>(i)], masks[static_cast<std::size_t>(i)], options().candidates));
  for (auto _ : state) benchmark::DoNotOptimize(track_effector(candidates, frames().numbers, options().candidates.key, TrackerOptions{}));
  label(state);
}
BENCHMARK(BM_Tracking)->Unit(benchmark::kMillisecond);

// As `crowd acquire FOLDER` runs: the PNGs read from disk, then the pipeline.
void BM_AcquireFromPngFolder(benchmark::State& state) {
  const auto folder = std::filesystem::temp_directory_path() / "crowd-acquire-bench";
  std::filesystem::create_directories(folder);
  for (int i = 0; i < kFrames; ++i)
    cv::imwrite((folder / ("frame_" + std::to_string(10000 + i) + ".png")).string(), frames().frames[static_cast<std::size_t>(i)]);
  const CaptureRig r = rig();
  for (auto _ : state) benchmark::DoNotOptimize(acquire_curve(folder, std::nullopt, r, options()));
  std::filesystem::remove_all(folder);
  label(state);
}
BENCHMARK(BM_AcquireFromPngFolder)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
