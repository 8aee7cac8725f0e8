// The viewer's playback clock: scene time, speed and pause, and the wall clock between frames.
// Under a fixed step every frame advances scene time by 1 / fps whatever the wall clock says, so
// a scripted run is the same every time; otherwise by the wall time since the last frame (at
// most 0.1 s, so a stall does not jump the crowd).
#pragma once
#include <chrono>

namespace crowd::engine::viewer {

class PlaybackClock {
 public:
  PlaybackClock(float fps, bool fixed_step);
  // Starts the wall clock now (after the viewer's set-up, so the first frame does not count it).
  void restart();

  // Once a frame, before drawing: the wall time since the last tick (ms), and the scene time the
  // frame after this one will advance by.
  double tick();
  // After a frame is presented: scene time moves on by the last tick's step, unless paused.
  void advance();

  double scene_time() const { return scene_time_; }
  void seek(double seconds);                      // pauses, as scrubbing does
  void step(float frames);                        // ± frames at the scene's fps; pauses
  void toggle_pause() { paused_ = !paused_; }
  void faster();                                  // ×1.25, at most 8×
  void slower();                                  // ÷1.25, at least 0.05×
  // The frame nearest the scene time, at the scene's fps.
  int frame_index() const;
  // Seconds since the viewer started (wall), or presented / fps under a fixed step: the sample
  // times of a recording.
  float wall_seconds(int presented) const;

  // For the HUD's widgets, which edit them in place.
  bool& paused() { return paused_; }
  float& speed() { return speed_; }

 private:
  float fps_;
  bool fixed_step_;
  double scene_time_ = 0.0;
  double dt_ = 0.0;
  float speed_ = 1.0f;
  bool paused_ = false;
  std::chrono::steady_clock::time_point start_;
  std::chrono::steady_clock::time_point last_tick_;
};

}  // namespace crowd::engine::viewer
