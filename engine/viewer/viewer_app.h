// `crowd view`: the real-time viewer. One object owns the scene being edited, its crowd, the
// GPU renderer, the window's presenter and HUD, the orbit camera, the playback clock, the picked
// character and the Fig. 9 recorder, and runs the frame loop:
//
//   events (window or script) → camera / playback / pick / record → acquire → crowd frame into the
//   offscreen target → blit to the swapchain image → HUD pass → (screenshot) → present
//
// Edits that change the crowd or its curve (count, distributions, vectorization parameters, a
// new recording) rebuild the renderer between frames; overlay toggles rebuild only the lines.
#pragma once
#include <array>
#include <chrono>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <vulkan/vulkan.h>

#include "engine/context.h"
#include "engine/crowd_renderer.h"
#include "engine/viewer/hud_backend.h"
#include "engine/viewer/input_script.h"
#include "engine/viewer/orbit_camera.h"
#include "engine/viewer/presenter.h"
#include "engine/viewer/window.h"
#include "retarget/scene/crowd.h"
#include "retarget/method/curve_recorder.h"
#include "retarget/scene/scene.h"
#include "retarget/method/vector_curve_builder.h"

namespace crowd::engine::viewer {

struct ViewerOptions {
  VkPresentModeKHR present_mode = VK_PRESENT_MODE_FIFO_KHR;
  std::optional<int> frames;                   // stop after this many presented frames
  std::optional<std::filesystem::path> screenshot;  // the last presented frame, as PNG
  std::vector<ScriptedEvent> script;           // replayed input; real input is then ignored
  std::filesystem::path record_path = "recorded_curve.json";  // where a recording is saved
  bool hud = true;
  // Frame-locked clock: every frame advances playback (and a recording's sample times) by
  // 1 / fps of the scene, so a run is the same every time. On with --frame-count or --script.
  bool fixed_step = false;
  bool verbose = false;  // one line per rebuild and recording on stderr
  // Asked once a frame; true ends the loop as closing the window does (Ctrl-C in the terminal).
  std::function<bool()> stop_requested;
};

// Summary of a finished run, for `crowd view`'s last lines and for tests.
struct ViewerReport {
  int frames_presented = 0;
  double mean_frame_ms = 0.0;   // wall time per presented frame, after the first few
  double mean_compute_ms = 0.0; // GPU crowd compute
  double mean_render_ms = 0.0;  // GPU crowd draw
  int swapchain_rebuilds = 0;
  int recordings_saved = 0;
  int crowd_rebuilds = 0;
  std::optional<int> picked;
  std::uint32_t characters = 0;
  std::string curve_source;  // the curve driving the crowd at the end (a recording's file)
};

class ViewerApp {
 public:
  // `scene` is copied: the viewer edits its own. Opens the window's presenter and HUD on `context`
  // (made with the window's instance extensions and a swapchain).
  ViewerApp(Context& context, Window& window, retarget::Scene scene, ViewerOptions options);
  ~ViewerApp();

  // Runs until the window closes, Escape, or options.frames frames were presented.
  ViewerReport run();

  // For tests, after run(): the scene as edited, its crowd, the renderer and the scene time of
  // the last frame drawn.
  const retarget::Scene& scene() const { return scene_; }
  std::span<const retarget::Character> characters() const { return characters_; }
  const CrowdRenderer& renderer() const { return *renderer_; }
  float last_frame_seconds() const { return last_frame_seconds_; }

 private:
  struct Mouse {
    glm::vec2 position{0.0f};
    std::uint32_t buttons = 0;  // bit per button held
    std::uint32_t pressed = 0;  // bit per button pressed since the HUD's last frame
    glm::vec2 press_position{0.0f};
    bool dragged = false;       // moved more than a few pixels since the press
    float wheel = 0.0f;         // this frame's scroll, for the HUD
    bool shift = false;
  };

  void rebuild_crowd();
  void apply(const InputEvent& event);
  void on_press(const InputEvent& event);
  void on_release(const InputEvent& event);
  void on_move(glm::vec2 position);
  void on_key(int key, bool shift);
  void frame_crowd();
  void frame_picked();
  void pick(glm::vec2 pixel);
  void update_overlays();
  void enter_record_mode(bool on);
  void record_sample();
  void finish_recording();
  void revectorize();
  void install_curve(retarget::BuiltVectorCurve built, const std::optional<retarget::RawCurve>& samples,
                     const std::string& source);
  retarget::VectorCurveOptions vectorize_options() const;  // the HUD's k, threshold and D
  void save_curve();
  void step(float frames);
  void sample_picked();
  void time_passes();
  void reset_picked_facts();  // ratios from the current renderer, statistics from zero
  bool over_hud(glm::vec2 position) const;
  void draw_hud();
  void draw_model_overlay();
  float clock_seconds() const;
  // The window's size in window coordinates, the units of every pointer position (GLFW's and
  // ImGui's), read once a frame; framebuffer pixels may differ on a scaled display.
  glm::vec2 viewport() const;

  Context& context_;
  Window& window_;
  retarget::Scene scene_;
  ViewerOptions options_;
  std::vector<retarget::Character> characters_;
  std::unique_ptr<CrowdRenderer> renderer_;
  std::unique_ptr<Presenter> presenter_;
  std::unique_ptr<HudBackend> hud_;
  OrbitCamera camera_;
  Mouse mouse_;
  std::string status_;  // last message shown in the HUD (errors of edits, saved files)
  std::optional<retarget::Scene> scene_backup_;  // before an edit, to undo one the crowd refuses
  // The distributions while a HUD slider edits them (the scene changes on release).
  struct DistributionEdit {
    retarget::Distribution scale;
    std::vector<retarget::LimbGroup> limbs;
  };
  std::optional<DistributionEdit> hud_distributions_;
  std::vector<int> scene_overlay_characters_;    // the scene's own overlay selection
  bool press_on_hud_ = false;
  glm::vec4 hud_rect_{0.0f};  // x, y, width, height of the HUD panel as last drawn (window pixels)
  std::vector<InputEvent> carried_events_;  // not yet handled when an edit asked for a rebuild
  bool hud_visible_ = true;
  bool pending_rebuild_ = false, pending_revectorize_ = false, pending_overlays_ = false;
  bool pending_pass_timing_ = false;
  std::optional<std::array<double, 4>> pass_ms_;  // rest pose, mapping, IK, pose + instances
  std::optional<OrbitCamera> camera_before_record_;
  std::chrono::steady_clock::time_point start_time_;

  // Playback.
  double scene_time_ = 0.0;
  float last_frame_seconds_ = 0.0f;
  glm::vec2 view_size_{1.0f, 1.0f};
  float speed_ = 1.0f;
  bool paused_ = false;
  int presented_ = 0;
  std::chrono::steady_clock::time_point last_frame_time_;
  std::array<bool, Presenter::kFramesInFlight> slot_valid_{};
  FrameResult last_result_;
  double frame_ms_smoothed_ = 0.0;
  std::array<float, 120> frame_history_{};  // wall ms of the last frames, a ring
  std::size_t frame_history_next_ = 0;

  // Picking.
  std::optional<int> picked_;
  double picked_error_sum_ = 0.0, picked_error_max_ = 0.0;
  int picked_samples_ = 0, picked_clamped_ = 0;
  std::vector<float> picked_ratios_;  // bone-length ratio of each drive

  // Overlays and vectorization parameters (HUD).
  bool show_stored_ = true, show_cusps_ = true, show_mapped_ = true, show_grids_ = true, show_reach_ = false;
  int k_ = 3;
  float threshold_ = 0.25f;
  float distance_ = 0.02f;

  // Recording (Fig. 9).
  bool record_mode_ = false;
  std::unique_ptr<retarget::CurveRecorder> recorder_;
  std::vector<glm::vec3> last_samples_;         // chain-root frame, the last recording
  std::vector<glm::vec3> last_polyline_;        // its vectorized vertices
  std::vector<bool> last_cusps_;
  int requested_count_ = 0;

  ViewerReport report_;
  double compute_sum_ = 0.0, render_sum_ = 0.0, wall_sum_ = 0.0;
  int timed_frames_ = 0;
};

}  // namespace crowd::engine::viewer
