#include "engine/viewer/viewer_app.h"

#include <GLFW/glfw3.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "engine/atomic_file.h"
#include "engine/camera.h"
#include "engine/png_file.h"
#include "engine/vulkan_error.h"
#include "engine/viewer/picking.h"
#include "engine/viewer/record_layout.h"
#include "retarget/method/curve_sampling.h"
#include "retarget/scene/input_error.h"
#include "retarget/method/vector_curve.h"

namespace crowd::engine::viewer {
namespace {

constexpr float kOrbitRadiansPerPixel = 0.006f;
constexpr float kKeyOrbitStep = 0.08f;   // rad per arrow key press
constexpr float kKeyPanPixels = 40.0f;   // per W/A/S/D press
constexpr float kDragThreshold = 4.0f;   // pixels: below this a press and release is a click
constexpr int kPickedSampleEvery = 10;   // frames between reads of the picked character's drives

// The crowd's bounding sphere, from the character roots and a standing height.
void crowd_sphere(std::span<const retarget::Character> characters, glm::vec3& center, float& radius) {
  glm::vec3 low(1e30f), high(-1e30f);
  for (const auto& c : characters) {
    low = glm::min(low, c.position);
    high = glm::max(high, c.position + glm::vec3(0.0f, 2.0f * c.scale, 0.0f));
  }
  if (characters.empty()) low = high = glm::vec3(0.0f);
  center = 0.5f * (low + high);
  radius = std::max(1.0f, 0.5f * glm::length(high - low));
}

}  // namespace

ViewerApp::ViewerApp(Context& context, Window& window, retarget::Scene scene, ViewerOptions options)
    : context_(context), window_(window), scene_(std::move(scene)), options_(std::move(options)),
      camera_(scene_.camera), clock_(scene_.render.fps, options_.fixed_step) {
  hud_params_ = HudParameters::from_scene(scene_);
  scene_overlay_characters_ = scene_.overlays.characters;
  static_assert(Presenter::kFramesInFlight == CrowdRenderer::kFrameSlots, "one readback slot per frame in flight");
  presenter_ = std::make_unique<Presenter>(context_, window_, options_.present_mode);
  if (options_.screenshot && !presenter_->can_capture())
    throw NoDeviceError("--screenshot: this window's swapchain images cannot be copied from (no TRANSFER_SRC usage)");
  characters_ = retarget::generate_crowd(scene_.characters, scene_.seed, scene_.motion);
  hud_params_.requested_count = static_cast<int>(characters_.size());
  update_overlays();
  renderer_ = std::make_unique<CrowdRenderer>(context_, scene_, characters_, presenter_->extent());
  if (options_.hud)
    hud_ = std::make_unique<HudBackend>(context_, window_, presenter_->overlay_render_pass(), presenter_->image_count());
  clock_.restart();
}

ViewerApp::~ViewerApp() { context_.wait_idle(); }

glm::vec2 ViewerApp::viewport() const { return view_size_; }

// --- crowd and curve edits ---------------------------------------------------------------------

void ViewerApp::rebuild_crowd() {
  const retarget::Scene before = scene_backup_ ? *scene_backup_ : scene_;
  scene_backup_.reset();
  context_.wait_idle();
  renderer_.reset();
  slot_valid_.fill(false);
  retarget::Character picked_before;  // (a plain value: GCC 12 misreads an optional here)
  if (picked_.index()) picked_before = characters_[static_cast<std::size_t>(*picked_.index())];
  const auto build = [&] {
    characters_ = retarget::generate_crowd(scene_.characters, scene_.seed, scene_.motion);
    // The pick survives only if its index still names the same character (a curve change keeps
    // the crowd; a count or distribution change may not).
    if (picked_.index() && (*picked_.index() >= static_cast<int>(characters_.size()) ||
                    characters_[static_cast<std::size_t>(*picked_.index())].position != picked_before.position ||
                    characters_[static_cast<std::size_t>(*picked_.index())].scale != picked_before.scale))
      picked_.pick(std::nullopt);
    update_overlays();
    renderer_ = std::make_unique<CrowdRenderer>(context_, scene_, characters_, presenter_->extent());
  };
  try {
    build();
  } catch (const retarget::InputError& error) {
    status_ = error.what();
    std::fprintf(stderr, "crowd view: %s (the edit is undone)\n", error.what());
    scene_ = before;
    hud_params_.requested_count = scene_.characters.count;
    build();
  }
  reset_picked_facts();
  ++report_.crowd_rebuilds;
  if (options_.verbose)
    std::fprintf(stderr, "crowd view: crowd rebuilt: %zu characters, curve %s (%zu vertices)\n", characters_.size(),
                 scene_.motion.curve_source.c_str(), scene_.motion.curve.vertices.size());
}

void ViewerApp::update_overlays() {
  auto& overlays = scene_.overlays;
  overlays.characters.clear();
  if (picked_.index()) {
    overlays.characters.push_back(*picked_.index());
  } else {
    for (int c : scene_overlay_characters_)
      if (c < static_cast<int>(characters_.size())) overlays.characters.push_back(c);
  }
  overlays.stored_curve = hud_params_.show_stored && !overlays.characters.empty();
  overlays.mapped_curve = hud_params_.show_mapped;
  overlays.surface_grid = hud_params_.show_grids;
  overlays.cusps = hud_params_.show_cusps;
  overlays.reach_spheres = hud_params_.show_reach;
}

void ViewerApp::install_curve(retarget::BuiltVectorCurve built, const std::optional<retarget::RawCurve>& samples,
                              const std::string& source) {
  scene_backup_ = scene_;
  scene_.motion.enabled = true;
  scene_.motion.curve = std::move(built.curve);
  scene_.motion.curve_source = source;
  if (samples) scene_.motion.samples = samples;
  pending_.rebuild = true;
}

void ViewerApp::revectorize() {
  if (!scene_.motion.samples) {
    status_ = "no raw samples to re-vectorize: name them in the scene (motion.samples) or record a curve (R)";
    return;
  }
  try {
    retarget::VectorCurveOptions options = hud_params_.vectorize_options();
    // The stored curve's surface kind and grid cells stay: only the vectorization changes.
    options.surface.force = scene_.motion.curve.surface.kind;
    options.grid_rows = scene_.motion.curve.grid.rows;
    options.grid_columns = scene_.motion.curve.grid.columns;
    auto built = retarget::build_vector_curve(*scene_.motion.samples, options);
    status_ = "re-vectorized: " + std::to_string(built.curve.vertices.size()) + " vertices";
    install_curve(std::move(built), std::nullopt, scene_.motion.samples_source + " (re-vectorized in the viewer)");
  } catch (const retarget::InputError& error) {
    status_ = error.what();
  }
}

void ViewerApp::save_curve() {
  try {
    write_file_atomically(options_.record_path, retarget::write_vector_curve_json(scene_.motion.curve));
    status_ = "saved " + options_.record_path.string();
    std::fprintf(stderr, "crowd view: saved the curve to %s\n", options_.record_path.string().c_str());
  } catch (const std::exception& error) {
    status_ = error.what();
  }
}

// --- recording (Fig. 9) ------------------------------------------------------------------------

void ViewerApp::enter_record_mode(bool on) {
  if (on == recording_.active) return;
  recording_.active = on;
  if (!on) {
    if (recording_.recorder && recording_.recorder->recording()) finish_recording();
    if (recording_.camera_before) camera_ = *recording_.camera_before;
    recording_.camera_before.reset();
    return;
  }
  const RecordLayout layout = record_layout(characters_, camera_.spec());
  try {
    // Model-1 is the standard model the scene's curve names; a scene without motion gets the
    // paper's two-link arm, and its crowd starts moving with the first recording.
    const retarget::StandardModel model = scene_.motion.enabled ? scene_.motion.curve.model
                                                                : retarget::StandardModel{"arm2", "arm", {0.3f, 0.25f}};
    recording_.recorder = std::make_unique<retarget::CurveRecorder>(model, layout.model_root);
  } catch (const retarget::InputError& error) {
    status_ = error.what();
    recording_.active = false;
    return;
  }
  recording_.camera_before = camera_;
  camera_ = OrbitCamera(layout.camera);
  status_ = "record mode: hold the left button on Model-1's plane and move; release to store the curve";
}

void ViewerApp::record_sample() {
  glm::vec3 hit;
  const Ray ray = pixel_ray(camera_.spec(), mouse_.position, viewport());
  if (intersect_plane(ray, recording_.recorder->chain_root(), recording_.recorder->plane_normal(), hit))
    recording_.recorder->sample(hit, clock_.wall_seconds(presented_));
}

void ViewerApp::finish_recording() {
  try {
    retarget::RawCurve raw = recording_.recorder->end();
    retarget::VectorCurveOptions options = hud_params_.vectorize_options();
    auto built = retarget::build_vector_curve(raw, options);
    recording_.last_samples = raw.points;
    recording_.last_polyline.clear();
    recording_.last_cusps.clear();
    for (const auto& v : built.curve.vertices) {
      recording_.last_polyline.push_back(v.position);
      recording_.last_cusps.push_back(v.cusp);
    }
    write_file_atomically(options_.record_path, retarget::write_vector_curve_json(built.curve));
    ++report_.recordings_saved;
    std::fprintf(stderr, "crowd view: recorded %zu samples -> %zu vertices (%zu cusps), saved to %s\n",
                 raw.points.size(), built.curve.vertices.size(),
                 static_cast<std::size_t>(std::count(recording_.last_cusps.begin(), recording_.last_cusps.end(), true)),
                 options_.record_path.string().c_str());
    status_ = "recorded " + std::to_string(raw.points.size()) + " samples, " +
              std::to_string(built.curve.vertices.size()) + " vertices; saved " + options_.record_path.string();
    install_curve(std::move(built), raw, options_.record_path.string());
  } catch (const std::exception& error) {
    status_ = error.what();
    std::fprintf(stderr, "crowd view: %s\n", error.what());
  }
}

// --- input -------------------------------------------------------------------------------------

void ViewerApp::apply(const InputEvent& event) {
  switch (event.kind) {
    case InputKind::Move: on_move(event.position); break;
    case InputKind::PlaneMove:
      if (recording_.active && recording_.recorder) {
        // The same path as a real mouse: to the pixel where the plane point appears.
        const auto m = camera_matrices(camera_.spec(), aspect_of(viewport()));
        if (const auto pixel = project_to_pixel(
                m.view_projection, recording_.recorder->chain_root() + glm::vec3(event.position, 0.0f), viewport()))
          on_move(*pixel);
      }
      break;
    case InputKind::Press: on_press(event); break;
    case InputKind::Release: on_release(event); break;
    case InputKind::Scroll:
      mouse_.wheel += event.scroll;
      if (!over_hud(mouse_.position)) camera_.zoom(event.scroll);
      break;
    case InputKind::Key: on_key(event.key, event.shift); break;
    case InputKind::Resize: window_.set_size(event.width, event.height); break;
  }
}

bool ViewerApp::over_hud(glm::vec2 position) const {
  if (!hud_ || !hud_visible_) return false;
  // The panel's rectangle as last drawn, for presses that arrive before ImGui has seen the
  // cursor there (a jump and a press within one frame); else what ImGui says.
  const bool inside = position.x >= hud_rect_.x && position.y >= hud_rect_.y &&
                      position.x < hud_rect_.x + hud_rect_.z && position.y < hud_rect_.y + hud_rect_.w;
  return inside || hud_->wants_mouse();
}

void ViewerApp::on_press(const InputEvent& event) {
  mouse_.buttons |= 1u << event.button;
  mouse_.pressed |= 1u << event.button;
  mouse_.press_position = mouse_.position;
  mouse_.dragged = false;
  mouse_.shift = event.shift;
  press_on_hud_ = over_hud(mouse_.position);
  if (press_on_hud_) return;
  if (recording_.active && event.button == kMouseLeft && !event.shift) {
    recording_.recorder->begin();
    record_sample();
  }
}

void ViewerApp::on_release(const InputEvent& event) {
  mouse_.buttons &= ~(1u << event.button);
  if (press_on_hud_) return;
  if (event.button != kMouseLeft) return;
  if (recording_.active && recording_.recorder && recording_.recorder->recording()) {
    finish_recording();
    return;
  }
  if (!mouse_.dragged && !recording_.active) {
    try {
      pick(mouse_.position);
    } catch (const retarget::InputError& error) {
      status_ = error.what();
    }
  }
}

void ViewerApp::on_move(glm::vec2 position) {
  const glm::vec2 delta = position - mouse_.position;
  mouse_.position = position;
  if (mouse_.buttons == 0 || press_on_hud_) return;
  if (glm::length(position - mouse_.press_position) > kDragThreshold) mouse_.dragged = true;
  const bool left = mouse_.buttons & (1u << kMouseLeft);
  const bool pan = (mouse_.buttons & ((1u << kMouseRight) | (1u << kMouseMiddle))) || (left && mouse_.shift);
  if (recording_.active && left && !mouse_.shift) return;  // recording: sampled once per frame
  if (pan)
    camera_.pan(delta, viewport().y);
  else if (left)
    camera_.orbit(-delta.x * kOrbitRadiansPerPixel, delta.y * kOrbitRadiansPerPixel);
}

void ViewerApp::on_key(int key, bool shift) {
  if (hud_ && hud_visible_ && hud_->wants_keyboard()) return;
  switch (key) {
    case GLFW_KEY_ESCAPE: window_.request_close(); break;
    case GLFW_KEY_F: frame_crowd(); break;
    case GLFW_KEY_G: frame_picked(); break;
    case GLFW_KEY_SPACE: clock_.toggle_pause(); break;
    case GLFW_KEY_PERIOD: clock_.step(shift ? 10.0f : 1.0f); break;
    case GLFW_KEY_COMMA: clock_.step(shift ? -10.0f : -1.0f); break;
    case GLFW_KEY_RIGHT_BRACKET: clock_.faster(); break;
    case GLFW_KEY_LEFT_BRACKET: clock_.slower(); break;
    case GLFW_KEY_LEFT: camera_.orbit(kKeyOrbitStep, 0.0f); break;
    case GLFW_KEY_RIGHT: camera_.orbit(-kKeyOrbitStep, 0.0f); break;
    case GLFW_KEY_UP: camera_.orbit(0.0f, kKeyOrbitStep); break;
    case GLFW_KEY_DOWN: camera_.orbit(0.0f, -kKeyOrbitStep); break;
    case GLFW_KEY_EQUAL: camera_.zoom(1.0f); break;
    case GLFW_KEY_MINUS: camera_.zoom(-1.0f); break;
    case GLFW_KEY_W: camera_.pan({0.0f, kKeyPanPixels}, viewport().y); break;
    case GLFW_KEY_S: camera_.pan({0.0f, -kKeyPanPixels}, viewport().y); break;
    case GLFW_KEY_A: camera_.pan({kKeyPanPixels, 0.0f}, viewport().y); break;
    case GLFW_KEY_D: camera_.pan({-kKeyPanPixels, 0.0f}, viewport().y); break;
    case GLFW_KEY_R: enter_record_mode(!recording_.active); break;
    case GLFW_KEY_H: hud_visible_ = !hud_visible_; break;
    case GLFW_KEY_C:
      picked_.pick(std::nullopt);
      pending_.overlays = true;
      break;
    default: break;
  }
}

void ViewerApp::frame_crowd() {
  glm::vec3 center;
  float radius;
  crowd_sphere(characters_, center, radius);
  camera_.frame(center, radius, aspect_of(viewport()));
}

void ViewerApp::frame_picked() {
  if (!picked_.index()) return;
  const auto& c = characters_[static_cast<std::size_t>(*picked_.index())];
  // A standing character is about 1.8 m × its scale; its arms reach about as far sideways.
  camera_.frame(c.position + glm::vec3(0.0f, 1.0f * c.scale, 0.0f), 1.3f * c.scale, aspect_of(viewport()));
}

void ViewerApp::pick(glm::vec2 position) {
  const Ray ray = pixel_ray(camera_.spec(), position, viewport());
  const std::vector<glm::vec3> joints = renderer_->read_joint_positions();
  picked_.pick(pick_character(ray, scene_, characters_, renderer_->data().characters, renderer_->data().bone_scales, joints));
  reset_picked_facts();
  report_.picked = picked_.index();
  pending_.overlays = true;
}

void ViewerApp::reset_picked_facts() {
  const std::optional<int> index = picked_.index();
  std::vector<float> ratios;
  if (index && scene_.motion.enabled) {
    const auto& character = characters_[static_cast<std::size_t>(*index)];
    const auto drives = renderer_->motion().drives(character.kind);
    for (std::size_t d = 0; d < drives.size(); ++d) ratios.push_back(renderer_->motion().make_drive(character, d).ratio);
  }
  picked_.pick(index, std::move(ratios));
}

void ViewerApp::time_passes() {
  // As `crowd bench` does: the compute pass stopped after each pass in turn, median of 9 runs
  // after 2 left out, each pass the difference of successive medians (clamped at 0: at small
  // crowds the noise is larger than a pass). Between frames: the GPU is idle first, and
  // readback slot 0 (whose timestamps time_compute uses) is read again only after a new frame.
  context_.wait_idle();
  slot_valid_[0] = false;
  const int frame = clock_.frame_index();
  const std::uint32_t stages[] = {kStageRestPose, kStageMapping, kStageIk, kStageFull};
  std::array<double, 4> medians{};
  for (std::size_t s = 0; s < 4; ++s) {
    for (int warm = 0; warm < 2; ++warm) renderer_->time_compute(frame, stages[s]);
    std::array<double, 9> runs{};
    for (double& r : runs) r = renderer_->time_compute(frame, stages[s]);
    std::sort(runs.begin(), runs.end());
    medians[s] = runs[4];
  }
  pass_ms_ = std::array<double, 4>{medians[0], std::max(0.0, medians[1] - medians[0]),
                                   std::max(0.0, medians[2] - medians[1]), std::max(0.0, medians[3] - medians[2])};
}

void ViewerApp::sample_picked() {
  if (!picked_.index() || !scene_.motion.enabled) return;
  const auto& packed = renderer_->data().characters[static_cast<std::size_t>(*picked_.index())];
  const std::size_t count = renderer_->motion().drives(characters_[static_cast<std::size_t>(*picked_.index())].kind).size();
  picked_.sample(renderer_->read_drive_results(packed.first_drive, count));
}

// --- the frame loop ----------------------------------------------------------------------------

void ViewerApp::apply_pending_edits() {
  if (pending_.revectorize) {
    pending_.revectorize = false;
    revectorize();
  }
  if (pending_.rebuild) {
    pending_.rebuild = false;
    pending_.overlays = false;
    rebuild_crowd();
  }
  if (pending_.overlays) {
    pending_.overlays = false;
    update_overlays();
    renderer_->rebuild_overlays(scene_.overlays, characters_);
  }
  if (pending_.pass_timing) {
    pending_.pass_timing = false;
    time_passes();
  }
}

void ViewerApp::handle_events(std::size_t& next_event) {
  // Events left over from the last frame come first: handling stops at an edit that rebuilds the
  // crowd, so that no later event sees the new curve with the old renderer.
  std::vector<InputEvent> events = std::move(carried_events_);
  carried_events_.clear();
  window_.poll(events, options_.script.empty());
  view_size_ = window_.size();  // once a frame: every pointer position is in these units
  while (next_event < options_.script.size() && options_.script[next_event].frame <= presented_)
    events.push_back(options_.script[next_event++].event);
  mouse_.wheel = 0.0f;
  for (std::size_t i = 0; i < events.size(); ++i) {
    apply(events[i]);
    if (pending_.rebuild) {
      carried_events_.assign(events.begin() + static_cast<std::ptrdiff_t>(i) + 1, events.end());
      break;
    }
  }
}

void ViewerApp::follow_or_record() {
  if (recording_.recording()) {
    record_sample();
  } else if (recording_.active && recording_.recorder && scene_.motion.enabled &&
             scene_.motion.curve.model.skeleton == recording_.recorder->model().skeleton) {
    // Between recordings Model-1 plays the curve the crowd follows, at the crowd's clock.
    recording_.recorder->follow(retarget::sample_vector_curve(scene_.motion.curve, static_cast<float>(clock_.scene_time()),
                                                    scene_.motion.playback));
  }
}

bool ViewerApp::draw_frame() {
  const double wall_ms = clock_.tick();
  const auto frame = presenter_->begin_frame();
  if (!frame) {
    const VkExtent2D size = window_.framebuffer_extent();
    if (size.width == 0 || size.height == 0) window_.wait();  // minimised: sleep, do not spin
    return false;
  }
  if (slot_valid_[frame->slot]) {
    const FrameResult result = renderer_->slot_result(frame->slot);
    timing_.add(wall_ms, &result, presented_);
  } else {
    timing_.add(wall_ms, nullptr, presented_);
  }
  const VkExtent2D extent = presenter_->extent();
  const VkExtent2D target = renderer_->target().extent();
  if (extent.width != target.width || extent.height != target.height) renderer_->resize(extent);
  renderer_->set_camera(camera_.spec());
  last_frame_seconds_ = static_cast<float>(clock_.scene_time());
  renderer_->record_frame(frame->cmd, last_frame_seconds_, frame->slot);
  slot_valid_[frame->slot] = true;
  presenter_->blit(*frame, renderer_->target().color_image());
  presenter_->begin_overlay_pass(*frame);
  if (hud_) {
    hud_->new_frame(mouse_.position, mouse_.buttons | mouse_.pressed, mouse_.wheel);
    mouse_.pressed = 0;
    if (recording_.active) draw_model_overlay();
    if (hud_visible_) draw_hud();
    hud_->render(frame->cmd);
  }
  presenter_->end_overlay_pass(*frame);
  const bool capture = options_.screenshot && options_.frames && presented_ + 1 == *options_.frames;
  presenter_->end_frame(*frame, capture);
  ++presented_;
  // The first frame shows time 0, frame i time i / fps under a fixed step: like `crowd render`.
  clock_.advance();
  if (capture) {
    const RgbaImage image = presenter_->captured();
    write_png(*options_.screenshot, image.width, image.height, image.pixels);
  }
  return true;
}

ViewerReport ViewerApp::run() {
  std::size_t next_event = 0;
  while (!window_.should_close()) {
    if (options_.frames && presented_ >= *options_.frames) break;
    if (options_.stop_requested && options_.stop_requested()) break;
    apply_pending_edits();  // edits made in the HUD last frame, while no command buffer records
    handle_events(next_event);
    follow_or_record();
    if (pending_.rebuild) continue;  // a recording just ended: take it up before drawing
    if (!draw_frame()) continue;
    if (picked_.index() && presented_ % kPickedSampleEvery == 0) sample_picked();
  }
  context_.wait_idle();
  report_.frames_presented = presented_;
  report_.swapchain_rebuilds = presenter_->rebuilds();
  report_.characters = static_cast<std::uint32_t>(characters_.size());
  report_.curve_source = scene_.motion.curve_source;
  report_.mean_frame_ms = timing_.mean_wall_ms();
  report_.mean_compute_ms = timing_.mean_compute_ms();
  report_.mean_render_ms = timing_.mean_render_ms();
  return report_;
}

}  // namespace crowd::engine::viewer
