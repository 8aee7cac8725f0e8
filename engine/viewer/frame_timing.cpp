#include "engine/viewer/frame_timing.h"

namespace crowd::engine::viewer {

void FrameTiming::add(double wall_ms, const FrameResult* gpu, int presented) {
  if (gpu) {
    last_ = *gpu;
    if (presented >= kUntimedFrames) {
      compute_sum_ += gpu->compute_ms;
      render_sum_ += gpu->render_ms;
      wall_sum_ += wall_ms;
      ++timed_;
    }
  }
  smoothed_ms_ = smoothed_ms_ == 0.0 ? wall_ms : 0.9 * smoothed_ms_ + 0.1 * wall_ms;
  history_[history_next_] = static_cast<float>(wall_ms);
  history_next_ = (history_next_ + 1) % history_.size();
}

}  // namespace crowd::engine::viewer
