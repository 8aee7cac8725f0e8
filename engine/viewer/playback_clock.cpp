#include "engine/viewer/playback_clock.h"

#include <algorithm>
#include <cmath>

namespace crowd::engine::viewer {

PlaybackClock::PlaybackClock(float fps, bool fixed_step)
    : fps_(fps), fixed_step_(fixed_step), start_(std::chrono::steady_clock::now()), last_tick_(start_) {}

void PlaybackClock::restart() { start_ = last_tick_ = std::chrono::steady_clock::now(); }

double PlaybackClock::tick() {
  const auto now = std::chrono::steady_clock::now();
  const double wall_ms = std::chrono::duration<double, std::milli>(now - last_tick_).count();
  last_tick_ = now;
  dt_ = fixed_step_ ? 1.0 / fps_ : std::min(0.1, wall_ms / 1000.0);
  return wall_ms;
}

void PlaybackClock::advance() {
  if (!paused_) scene_time_ += dt_ * speed_;
}

void PlaybackClock::seek(double seconds) {
  scene_time_ = std::max(0.0, seconds);
  paused_ = true;
}

void PlaybackClock::step(float frames) {
  paused_ = true;
  scene_time_ = std::max(0.0, scene_time_ + frames / fps_);
}

void PlaybackClock::faster() { speed_ = std::min(8.0f, speed_ * 1.25f); }
void PlaybackClock::slower() { speed_ = std::max(0.05f, speed_ / 1.25f); }

int PlaybackClock::frame_index() const { return static_cast<int>(std::lround(scene_time_ * fps_)); }

float PlaybackClock::wall_seconds(int presented) const {
  if (fixed_step_) return static_cast<float>(presented) / fps_;
  return std::chrono::duration<float>(std::chrono::steady_clock::now() - start_).count();
}

}  // namespace crowd::engine::viewer
