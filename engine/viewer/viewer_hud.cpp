// The viewer's HUD panels and the record mode's drawing of Model-1, both with Dear ImGui. Edits
// only set the scene and a pending flag: ViewerApp::run applies them between frames.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include <imgui.h>

#include "engine/camera.h"
#include "engine/viewer/viewer_app.h"
#include "retarget/method/curve_sampling.h"

namespace crowd::engine::viewer {
namespace {

// Edits a distribution in place; true when an edit was finished (slider released).
bool edit_distribution(const char* label, retarget::Distribution& d, float lowest, float highest) {
  bool done = false;
  ImGui::PushID(label);
  ImGui::TextUnformatted(label);
  if (d.kind == retarget::DistributionKind::Normal) {
    ImGui::SliderFloat("mean", &d.mean, lowest, highest, "%.2f");
    done |= ImGui::IsItemDeactivatedAfterEdit();
    ImGui::SliderFloat("stddev", &d.stddev, 0.0f, 0.5f * (highest - lowest), "%.2f");
    done |= ImGui::IsItemDeactivatedAfterEdit();
  }
  float range[2] = {d.min, d.max};
  ImGui::SliderFloat2("min, max", range, lowest, highest, "%.2f");
  if (ImGui::IsItemDeactivatedAfterEdit()) {
    d.min = std::min(range[0], range[1]);
    d.max = std::max(range[0], range[1]);
    d.mean = std::clamp(d.mean, d.min, d.max);
    done = true;
  } else if (ImGui::IsItemActive()) {
    d.min = range[0];
    d.max = range[1];
  }
  ImGui::PopID();
  return done;
}

}  // namespace

void ViewerApp::draw_model_overlay() {
  const glm::vec2 size = viewport();  // window coordinates, which ImGui draws in
  const auto matrices = camera_matrices(camera_.spec(), aspect_of(size));
  ImDrawList* draw = ImGui::GetBackgroundDrawList();
  const glm::vec3 root = recording_.recorder->chain_root();
  const auto to_screen = [&](glm::vec3 p, ImVec2& out) {
    const auto pixel = project_to_pixel(matrices.view_projection, p, size);
    if (pixel) out = ImVec2(pixel->x, pixel->y);
    return pixel.has_value();
  };
  // Pixels per metre at Model-1, for line widths that shrink with distance.
  ImVec2 a, b;
  float pixels_per_metre = 100.0f;
  if (to_screen(root, a) && to_screen(root + glm::vec3(0.0f, 1.0f, 0.0f), b)) pixels_per_metre = std::abs(a.y - b.y);

  // The motion plane: the reachable disc (and the unreachable core, if any).
  const auto circle = [&](float radius, ImU32 color, float thickness) {
    ImVec2 previous;
    bool have = false;
    for (int k = 0; k <= 64; ++k) {
      const float t = 6.2831853f * static_cast<float>(k) / 64.0f;
      ImVec2 p;
      const bool ok = to_screen(root + radius * glm::vec3(std::cos(t), std::sin(t), 0.0f), p);
      if (ok && have) draw->AddLine(previous, p, color, thickness);
      previous = p;
      have = ok;
    }
  };
  circle(recording_.recorder->max_reach(), IM_COL32(120, 240, 120, 200), 2.0f);
  if (recording_.recorder->min_reach() > 0.0f) circle(recording_.recorder->min_reach(), IM_COL32(240, 120, 120, 200), 1.5f);

  // The last recording: samples (grey), vectorized polyline (yellow), cusps (magenta).
  for (const glm::vec3& p : recording_.last_samples)
    if (ImVec2 s; to_screen(root + p, s)) draw->AddCircleFilled(s, 2.0f, IM_COL32(200, 200, 200, 180));
  for (std::size_t i = 1; i < recording_.last_polyline.size(); ++i)
    if (ImVec2 s0, s1; to_screen(root + recording_.last_polyline[i - 1], s0) && to_screen(root + recording_.last_polyline[i], s1))
      draw->AddLine(s0, s1, IM_COL32(255, 220, 30, 255), 2.0f);
  for (std::size_t i = 0; i < recording_.last_polyline.size(); ++i)
    if (ImVec2 s; to_screen(root + recording_.last_polyline[i], s))
      draw->AddRectFilled(ImVec2(s.x - 4, s.y - 4), ImVec2(s.x + 4, s.y + 4),
                          recording_.last_cusps[i] ? IM_COL32(255, 50, 200, 255) : IM_COL32(255, 220, 30, 255));
  // The recording in progress (white).
  for (const glm::vec3& p : recording_.recorder->samples())
    if (ImVec2 s; to_screen(root + p, s)) draw->AddCircleFilled(s, 2.5f, IM_COL32(255, 255, 255, 255));

  // Model-1: its bones and joints.
  const auto& joints = recording_.recorder->joints();
  const float bone = std::max(3.0f, 0.08f * pixels_per_metre);
  for (std::size_t i = 1; i < joints.size(); ++i)
    if (ImVec2 s0, s1; to_screen(joints[i - 1], s0) && to_screen(joints[i], s1))
      draw->AddLine(s0, s1, IM_COL32(235, 235, 245, 255), bone);
  for (const glm::vec3& j : joints)
    if (ImVec2 s; to_screen(j, s)) draw->AddCircleFilled(s, 0.6f * bone, IM_COL32(60, 120, 230, 255));
  if (ImVec2 s; to_screen(root + glm::vec3(-0.12f, recording_.recorder->max_reach() + 0.12f, 0.0f), s))
    draw->AddText(s, IM_COL32(255, 255, 255, 255), "Model-1");
}

void ViewerApp::draw_hud() {
  const FrameResult& last = timing_.last();
  ImGui::SetNextWindowPos(ImVec2(8, 8), ImGuiCond_Once);
  ImGui::SetNextWindowSizeConstraints(ImVec2(330, 0), ImVec2(330, 100000));
  ImGui::SetNextWindowBgAlpha(0.82f);
  ImGui::Begin("VectorCrowd", nullptr, ImGuiWindowFlags_AlwaysAutoResize);

  const double fps = timing_.smoothed_ms() > 0.0 ? 1000.0 / timing_.smoothed_ms() : 0.0;
  const VkExtent2D extent = presenter_->extent();
  ImGui::Text("%.1f fps  %.1f ms   %ux%u %s", fps, timing_.smoothed_ms(), extent.width, extent.height,
              present_mode_name(presenter_->present_mode()).c_str());
  ImGui::Text("GPU: compute %.2f ms, draw %.2f ms", last.compute_ms, last.render_ms);

  // The last frames' wall times, oldest on the left, scaled to 1.5 × the slowest (at least 40 ms).
  const auto& history = timing_.history();
  const float slowest = *std::max_element(history.begin(), history.end());
  ImGui::PlotLines("##frame_ms", history.data(), static_cast<int>(history.size()),
                   static_cast<int>(timing_.history_next()), "frame ms", 0.0f, std::max(40.0f, 1.5f * slowest),
                   ImVec2(ImGui::GetContentRegionAvail().x, 36.0f));
  ImGui::Text("%u of %zu drawn (%u skinned, %u coarse, %u distant)", last.visible_characters, characters_.size(),
              last.skinned_characters, last.coarse_characters, last.distant_characters);
  ImGui::Text("%u capsules, %llu triangles", last.capsules_drawn, static_cast<unsigned long long>(last.triangles));
  if (scene_.motion.enabled)
    ImGui::Text("effector error %.2g m mean, %.2g max; %.1f%% clamped", last.mean_error, last.max_error,
                100.0 * last.clamped_fraction);

  if (ImGui::CollapsingHeader("Playback", ImGuiTreeNodeFlags_DefaultOpen)) {
    float time = static_cast<float>(clock_.scene_time());
    const float span = scene_.motion.enabled ? std::max(1.0f, 2.0f * scene_.motion.curve.duration()) : 10.0f;
    if (ImGui::SliderFloat("time (s)", &time, 0.0f, std::max(span, time), "%.2f")) {
      clock_.seek(time);
    }
    ImGui::Checkbox("paused (Space)", &clock_.paused());
    ImGui::SameLine();
    if (ImGui::Button("<")) clock_.step(-1.0f);
    ImGui::SameLine();
    if (ImGui::Button(">")) clock_.step(1.0f);
    ImGui::SliderFloat("speed", &clock_.speed(), 0.05f, 8.0f, "%.2fx", ImGuiSliderFlags_Logarithmic);
  }

  if (ImGui::CollapsingHeader("Crowd")) {
    if (scene_.characters.list.empty()) {
      ImGui::SliderInt("characters", &hud_params_.requested_count, 1, 100000, "%d", ImGuiSliderFlags_Logarithmic);
      if (ImGui::IsItemDeactivatedAfterEdit() && hud_params_.requested_count != scene_.characters.count) {
        scene_backup_ = scene_;
        scene_.characters.count = hud_params_.requested_count;
        if (scene_.characters.layout.kind == retarget::LayoutKind::Grid) scene_.characters.layout.columns = 0;
        pending_.rebuild = true;
      }
    } else {
      ImGui::Text("%zu characters (placed by the scene's list)", characters_.size());
    }
    // Edited on a copy: the scene (and the undo backup) change only when a slider is released.
    if (!hud_params_.distributions) hud_params_.distributions = HudParameters::DistributionEdit{scene_.characters.scale, scene_.characters.limbs};
    bool done = edit_distribution("scale", hud_params_.distributions->scale, 0.1f, 3.0f);
    for (std::size_t g = 0; g < hud_params_.distributions->limbs.size(); ++g) {
      std::string label = "limb group " + std::to_string(g + 1) + ":";
      for (const auto& chain : hud_params_.distributions->limbs[g].chains) label += " " + chain;
      done |= edit_distribution(label.c_str(), hud_params_.distributions->limbs[g].scale, 0.1f, 3.0f);
    }
    if (done) {
      scene_backup_ = scene_;
      scene_.characters.scale = hud_params_.distributions->scale;
      scene_.characters.limbs = hud_params_.distributions->limbs;
      pending_.rebuild = true;
    }
    if (done || !ImGui::IsAnyItemActive()) hud_params_.distributions.reset();
  }

  if (scene_.motion.enabled && ImGui::CollapsingHeader("Curve and vectorization")) {
    const auto& curve = scene_.motion.curve;
    const auto cusps = std::count_if(curve.vertices.begin(), curve.vertices.end(), [](const auto& v) { return v.cusp; });
    ImGui::TextWrapped("%s", scene_.motion.curve_source.c_str());
    ImGui::Text("%zu vertices, %d cusps, %.2f s, %s surface", curve.vertices.size(), static_cast<int>(cusps),
                curve.duration(), curve.surface.kind == retarget::SurfaceKind::Sphere ? "sphere" : "plane");
    bool edited = false;
    ImGui::SliderInt("k", &hud_params_.k, 1, 20);
    edited |= ImGui::IsItemDeactivatedAfterEdit();
    ImGui::SliderFloat("threshold", &hud_params_.threshold, 0.0f, 1.0f, "%.3f");
    edited |= ImGui::IsItemDeactivatedAfterEdit();
    ImGui::SliderFloat("D (m)", &hud_params_.distance, 0.001f, 0.2f, "%.4f", ImGuiSliderFlags_Logarithmic);
    edited |= ImGui::IsItemDeactivatedAfterEdit();
    if (edited) pending_.revectorize = true;
    if (!scene_.motion.samples) ImGui::TextDisabled("(no raw samples: set motion.samples or record one)");
    if (ImGui::Button("Save curve")) save_curve();
    ImGui::SameLine();
    ImGui::TextDisabled("%s", options_.record_path.string().c_str());
  }

  if (ImGui::CollapsingHeader("Overlays")) {
    bool changed = false;
    changed |= ImGui::Checkbox("stored curve", &hud_params_.show_stored);
    ImGui::SameLine();
    changed |= ImGui::Checkbox("cusps", &hud_params_.show_cusps);
    ImGui::SameLine();
    changed |= ImGui::Checkbox("mapped", &hud_params_.show_mapped);
    changed |= ImGui::Checkbox("target grids", &hud_params_.show_grids);
    ImGui::SameLine();
    changed |= ImGui::Checkbox("reach spheres", &hud_params_.show_reach);
    if (changed) pending_.overlays = true;
    ImGui::TextDisabled(picked_.index() ? "drawn for the picked character" : "drawn for the scene's overlay characters; click one");
  }

  if (ImGui::CollapsingHeader("Compute passes")) {
    // Measured on demand, as `crowd bench` does: timing each pass stalls the frame loop briefly.
    if (ImGui::Button("Time them")) pending_.pass_timing = true;
    if (pass_ms_) {
      ImGui::Text("rest pose   %.3f ms", (*pass_ms_)[0]);
      ImGui::Text("mapping     %.3f ms", (*pass_ms_)[1]);
      ImGui::Text("IK          %.3f ms", (*pass_ms_)[2]);
      ImGui::Text("pose, bones %.3f ms", (*pass_ms_)[3]);
    }
  }

  if (picked_.index() && ImGui::CollapsingHeader("Picked character", ImGuiTreeNodeFlags_DefaultOpen)) {
    const auto& c = characters_[static_cast<std::size_t>(*picked_.index())];
    const auto& kind = scene_.characters.kinds[static_cast<std::size_t>(c.kind)];
    ImGui::Text("#%d  %s  scale %.3f", *picked_.index(), kind.name.c_str(), c.scale);
    for (std::size_t g = 0; g < scene_.characters.limbs.size(); ++g)
      ImGui::Text("limb group %zu: x%.3f", g + 1, c.limb_scale[g]);
    const auto drives = renderer_->motion().drives(c.kind);
    const auto ratios = picked_.ratios();
    for (std::size_t d = 0; d < drives.size() && d < ratios.size(); ++d)
      ImGui::Text("%s%s: bone-length ratio %.3f", kind.skeleton.chains[static_cast<std::size_t>(drives[d].chain)].name.c_str(),
                  drives[d].mirrored ? " (mirrored)" : "", ratios[d]);
    if (picked_.samples() > 0)
      ImGui::Text("effector error mean %.2g m, max %.2g m; clamped %.1f%%", picked_.mean_error(), picked_.max_error(),
                  100.0 * picked_.clamped_fraction());
    if (ImGui::Button("Clear pick (C)")) {
      picked_.pick(std::nullopt);
      pending_.overlays = true;
    }
  }

  if (ImGui::CollapsingHeader("Record (Fig. 9)", ImGuiTreeNodeFlags_DefaultOpen)) {
    bool on = recording_.active;
    if (ImGui::Checkbox("record mode (R)", &on)) enter_record_mode(on);
    if (recording_.active)
      ImGui::TextWrapped("Hold the left button on Model-1's plane (inside the green circle) and move; "
                         "release to vectorize, save and retarget. %zu samples.", recording_.recorder->samples().size());
  }
  if (ImGui::CollapsingHeader("Controls")) {
    ImGui::TextUnformatted(
        "left drag: orbit     right/middle or shift+left drag: pan\n"
        "wheel, = -: zoom     arrows: orbit     W A S D: pan\n"
        "F: frame the crowd   click: pick      G: go to the pick\n"
        "C: clear the pick\n"
        "Space: pause   . ,: step (shift: 10)   [ ]: speed\n"
        "R: record mode       H: hide the HUD   Esc: quit");
  }
  if (!status_.empty()) ImGui::TextWrapped("%s", status_.c_str());
  const ImVec2 position = ImGui::GetWindowPos(), size = ImGui::GetWindowSize();
  hud_rect_ = glm::vec4(position.x, position.y, size.x, size.y);
  ImGui::End();
}

}  // namespace crowd::engine::viewer
