// `crowd view`: the real-time viewer. The app is the loop that wires its parts: the scene being
// edited, its crowd and the GPU renderer, the window's presenter and HUD backend, the orbit
// camera, the playback clock (playback_clock.h), the frame timing (frame_timing.h), the picked
// character (picked_character.h), the HUD's parameters (hud_parameters.h) and the Fig. 9
// recording session (recording_session.h). Once a frame:
//
//   events (window or script) → camera / playback / pick / record → acquire → crowd frame into the
//   offscreen target → blit to the swapchain image → HUD pass → (screenshot) → present
//
// Edits that change the crowd or its curve (count, distributions, vectorization parameters, a
// new recording) rebuild the renderer between frames; overlay toggles rebuild only the lines.
#pragma once
#include <array>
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
#include "engine/viewer/frame_timing.h"
#include "engine/viewer/hud_backend.h"
#include "engine/viewer/hud_parameters.h"
#include "engine/viewer/input_script.h"
#include "engine/viewer/orbit_camera.h"
#include "engine/viewer/picked_character.h"
#include "engine/viewer/playback_clock.h"
#include "engine/viewer/presenter.h"
#include "engine/viewer/recording_session.h"
#include "engine/viewer/window.h"
#include "retarget/scene/crowd.h"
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
  // 1 / fps of the scene, so a run is the same every time. On with --frame-count.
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
  void save_curve();
  void sample_picked();
  void time_passes();
  void reset_picked_facts();  // ratios from the current renderer, statistics from zero
  // The loop's parts, in the order run() calls them once a frame.
  void apply_pending_edits();           // what the HUD asked for last frame, between frames
  void handle_events(std::size_t& next_event);  // window or script; stops at a rebuilding edit
  void follow_or_record();              // record mode: sample the pointer, or play the curve
  bool draw_frame();                    // false: no swapchain image (resized or minimised)
  bool over_hud(glm::vec2 position) const;
  void draw_hud();
  void draw_model_overlay();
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
  std::vector<int> scene_overlay_characters_;    // the scene's own overlay selection
  bool press_on_hud_ = false;
  glm::vec4 hud_rect_{0.0f};  // x, y, width, height of the HUD panel as last drawn (window pixels)
  std::vector<InputEvent> carried_events_;  // not yet handled when an edit asked for a rebuild
  bool hud_visible_ = true;
  // Edits asked for while a frame is recorded, applied before the next one.
  struct PendingEdits {
    bool rebuild = false;      // the crowd or its curve changed
    bool revectorize = false;  // the HUD's k, threshold or D changed
    bool overlays = false;     // an overlay toggle or the pick changed
    bool pass_timing = false;  // the HUD asked for the compute passes' times
  };
  PendingEdits pending_;
  std::optional<std::array<double, 4>> pass_ms_;  // rest pose, mapping, IK, pose + instances

  PlaybackClock clock_;
  FrameTiming timing_;
  PickedCharacter picked_;
  float last_frame_seconds_ = 0.0f;
  glm::vec2 view_size_{1.0f, 1.0f};
  int presented_ = 0;
  std::array<bool, Presenter::kFramesInFlight> slot_valid_{};

  HudParameters hud_params_;
  RecordingSession recording_;

  ViewerReport report_;
};

}  // namespace crowd::engine::viewer
