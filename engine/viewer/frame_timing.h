// What the viewer measures of its frames: the smoothed frame time and the last 120 for the HUD's
// plot, the latest GPU result, and the means `crowd view` reports, which leave out the first few
// frames (shader compilation, swapchain start-up).
#pragma once
#include <array>
#include <cstddef>

#include "engine/crowd_renderer.h"

namespace crowd::engine::viewer {

class FrameTiming {
 public:
  static constexpr int kUntimedFrames = 3;

  // One frame: its wall time, and the GPU result of the frame its readback slot held (nullptr:
  // none yet). `presented` counts the frames before this one.
  void add(double wall_ms, const FrameResult* gpu, int presented);

  double smoothed_ms() const { return smoothed_ms_; }
  const std::array<float, 120>& history() const { return history_; }
  std::size_t history_next() const { return history_next_; }  // the oldest entry
  const FrameResult& last() const { return last_; }
  int timed_frames() const { return timed_; }
  double mean_wall_ms() const { return timed_ ? wall_sum_ / timed_ : 0.0; }
  double mean_compute_ms() const { return timed_ ? compute_sum_ / timed_ : 0.0; }
  double mean_render_ms() const { return timed_ ? render_sum_ / timed_ : 0.0; }

 private:
  double smoothed_ms_ = 0.0;
  std::array<float, 120> history_{};  // a ring
  std::size_t history_next_ = 0;
  FrameResult last_;
  double compute_sum_ = 0.0, render_sum_ = 0.0, wall_sum_ = 0.0;
  int timed_ = 0;
};

}  // namespace crowd::engine::viewer
