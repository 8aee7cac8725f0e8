// The viewer in a real window under Xvfb, driven by scripts through the same path as a mouse:
// it starts validation-clean, presents what the offscreen renderer draws, survives a resize,
// picks the character under the cursor, and turns a scripted mouse recording (Fig. 9) into a
// stored curve on the mouse's path that the whole crowd then follows.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <functional>
#include <memory>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "engine/camera.h"
#include "engine/crowd_renderer.h"
#include "engine/png_file.h"
#include "engine/viewer/orbit_camera.h"
#include "engine/viewer/record_layout.h"
#include "engine/viewer/viewer_app.h"
#include "engine/viewer/window.h"
#include "retarget/scene/crowd.h"
#include "retarget/method/crowd_motion.h"
#include "retarget/method/vector_curve.h"
#include "tests/engine/gpu_test_support.h"
#include "tests/engine/image_compare.h"

namespace {

using namespace crowd;
using engine::viewer::ViewerApp;
using engine::viewer::ViewerOptions;
using engine::viewer::ViewerReport;

// Opens a window and a validated context, runs the viewer, calls `after` with it (renderer still
// alive) and checks that validation, sync validation included, said nothing.
ViewerReport run_viewer(retarget::Scene scene, ViewerOptions options, int width, int height,
                        const std::function<void(ViewerApp&, engine::Context&)>& after = {}) {
  auto log = std::make_shared<engine::ValidationLog>();
  ViewerReport report;
  {
    engine::viewer::Window window("viewer test", width, height);
    engine::ContextOptions context_options;
    context_options.validation = true;
    context_options.validation_log = log;
    context_options.instance_extensions = engine::viewer::Window::required_instance_extensions();
    context_options.swapchain = true;
    engine::Context context(context_options);
    options.fixed_step = true;
    ViewerApp app(context, window, std::move(scene), options);
    report = app.run();
    if (after) after(app, context);
  }
  test::expect_validation_clean(*log);
  return report;
}

retarget::Scene small_scene(int count, int width, int height) {
  retarget::Scene scene = test::default_scene_with(count);
  scene.render.width = width;
  scene.render.height = height;
  return scene;
}

std::string script_text(const std::vector<std::string>& lines) {
  std::string text;
  for (const auto& l : lines) text += l + "\n";
  return text;
}

// Window pixel of a world point in a view of `size`.
glm::vec2 project(const retarget::CameraSpec& camera, glm::vec2 size, glm::vec3 p) {
  const auto m = engine::camera_matrices(camera, engine::viewer::aspect_of(size));
  return engine::viewer::project_to_pixel(m.view_projection, p, size).value();
}

std::string move_to(int frame, glm::vec2 pixel) {
  std::ostringstream line;
  line << frame << " move " << pixel.x << " " << pixel.y;
  return line.str();
}

TEST(ViewerWindow, StartsWithTheHudAndPresentsValidationClean) {
  ViewerOptions options;
  options.frames = 6;
  const auto report = run_viewer(small_scene(60, 400, 240), options, 400, 240);
  EXPECT_EQ(report.frames_presented, 6);
  EXPECT_EQ(report.characters, 60u);
  EXPECT_EQ(report.swapchain_rebuilds, 0);
}

TEST(ViewerWindow, PresentsWhatTheOffscreenRendererDraws) {
  const int frames = 13;
  const auto shot = test::test_output("viewer_frame12.png");
  std::filesystem::remove(shot);
  ViewerOptions options;
  options.frames = frames;
  options.screenshot = shot;
  options.hud = false;
  const retarget::Scene scene = small_scene(100, 480, 270);
  run_viewer(scene, options, 480, 270);
  const engine::RgbaImage presented = engine::read_png(shot);
  ASSERT_EQ(presented.width, 480u);
  ASSERT_EQ(presented.height, 270u);

  // The same frames offscreen, as `crowd render` draws them.
  auto log = std::make_shared<engine::ValidationLog>();
  auto context = test::validated_context(log);
  const auto characters = retarget::generate_crowd(scene.characters, scene.seed, scene.motion);
  auto renderer_owner = std::make_unique<engine::CrowdRenderer>(*context, scene, characters, VkExtent2D{480, 270});
  engine::CrowdRenderer& renderer = *renderer_owner;
  const auto offscreen = [&](int frame) {
    renderer.render_frame(frame);
    const auto pixels = renderer.target().pixels();
    return engine::RgbaImage{480, 270, {pixels.begin(), pixels.end()}};
  };
  const test::ImageTolerance tolerance;  // channel ≤ 2 of 255, ≤ 0.5% of the pixels
  engine::RgbaImage diff;
  const auto same_frame = test::compare_images(offscreen(frames - 1), presented, tolerance, &diff);
  EXPECT_TRUE(same_frame.passes(tolerance, 480u * 270u))
      << same_frame.differing_pixels << " pixels differ, by up to " << same_frame.max_channel_difference;
  if (!same_frame.passes(tolerance, 480u * 270u)) engine::write_png(test::test_output("viewer_frame12.diff.png"), 480, 270, diff.pixels);
  // The comparison can tell frames apart: frame 6 is not what was presented.
  const auto other_frame = test::compare_images(offscreen(6), presented, tolerance, nullptr);
  EXPECT_FALSE(other_frame.passes(tolerance, 480u * 270u)) << "the comparison cannot tell frame 6 from frame 12";
  renderer_owner.reset();
  context.reset();
  test::expect_validation_clean(*log);
}

TEST(ViewerWindow, AResizeRebuildsTheSwapchainAndTheTarget) {
  const auto shot = test::test_output("viewer_resized.png");
  std::filesystem::remove(shot);
  ViewerOptions options;
  options.frames = 8;
  options.screenshot = shot;
  options.script = engine::viewer::parse_input_script("2 resize 400 224\n", "resize.txt");
  const auto report = run_viewer(small_scene(60, 320, 180), options, 320, 180);
  EXPECT_GE(report.swapchain_rebuilds, 1);
  const engine::RgbaImage image = engine::read_png(shot);
  EXPECT_EQ(image.width, 400u);
  EXPECT_EQ(image.height, 224u);
}

TEST(ViewerWindow, AClickPicksTheCharacterUnderTheCursor) {
  const retarget::Scene scene = small_scene(40, 640, 360);
  const auto characters = retarget::generate_crowd(scene.characters, scene.seed, scene.motion);
  // The front row's middle character, aimed at its chest (which the wave does not move).
  std::size_t target = 0;
  for (std::size_t c = 0; c < characters.size(); ++c)
    if (characters[c].position.z > characters[target].position.z + 0.1f ||
        (std::abs(characters[c].position.z - characters[target].position.z) <= 0.1f &&
         std::abs(characters[c].position.x) < std::abs(characters[target].position.x)))
      target = c;
  const retarget::CrowdMotion motion(scene);
  const auto& character = characters[target];
  const auto& skeleton = scene.characters.kinds[0].skeleton;
  std::vector<retarget::CharacterRetarget> retargets;
  for (std::size_t d = 0; d < motion.drives(character.kind).size(); ++d) retargets.push_back(motion.make_drive(character, d));
  std::vector<glm::vec3> joints(skeleton.joints.size());
  std::vector<retarget::DrivePose> drives(retargets.size());
  retarget::pose_character(motion, character, retargets, retarget::frame_seconds(scene.render, 4), joints, drives);
  const auto chest = std::find_if(skeleton.joints.begin(), skeleton.joints.end(), [](const auto& j) { return j.name == "chest"; });
  ASSERT_NE(chest, skeleton.joints.end());
  const glm::vec2 pixel = project(engine::viewer::OrbitCamera(scene.camera).spec(), {640, 360},
                                  joints[static_cast<std::size_t>(chest - skeleton.joints.begin())]);

  ViewerOptions options;
  options.frames = 8;
  options.hud = false;
  options.script = engine::viewer::parse_input_script(
      script_text({move_to(5, pixel), "5 press left", "5 release left"}), "pick.txt");
  const auto report = run_viewer(scene, options, 640, 360);
  ASSERT_TRUE(report.picked) << "nothing picked at (" << pixel.x << ", " << pixel.y << ")";
  EXPECT_EQ(*report.picked, static_cast<int>(target));
}

// The HUD's widgets through the real pointer path: D re-vectorizes the scene's raw samples and
// the count slider regenerates the crowd. Pixel positions are Dear ImGui 1.86's layout of the
// HUD (window at (8, 8), default style and font); a layout change shows up here first.
TEST(ViewerWindow, HudEditsRevectorizeTheCurveAndRegenerateTheCrowd) {
  const retarget::Scene scene = small_scene(60, 800, 450);
  const std::size_t stored_vertices = scene.motion.curve.vertices.size();
  ViewerOptions options;
  options.frames = 24;
  options.script = engine::viewer::parse_input_script(script_text({
      "2 move 80 284", "2 press left", "2 release left",  // open "Curve and vectorization" (a quick click)
      "5 move 120 387", "5 press left", "6 move 180 387", "7 move 205 387", "8 release left",  // drag D up
      "10 move 80 284", "10 press left", "11 release left",  // close it
      "12 move 60 261", "12 press left", "13 release left",  // open "Crowd"
      "15 move 30 284", "15 press left", "16 move 60 284", "17 release left",  // the count slider
  }), "hud.txt");
  retarget::Scene final_scene;
  const auto report = run_viewer(scene, options, 800, 450, [&](ViewerApp& app, engine::Context&) {
    final_scene = app.scene();
  });
  EXPECT_EQ(report.crowd_rebuilds, 2) << "one for the new curve, one for the new count";
  EXPECT_NE(report.characters, 60u) << "the count slider did not change the crowd";
  EXPECT_EQ(static_cast<int>(report.characters), final_scene.characters.count);
  EXPECT_NE(report.curve_source.find("re-vectorized"), std::string::npos) << report.curve_source;
  EXPECT_LT(final_scene.motion.curve.vertices.size(), stored_vertices) << "a larger D keeps fewer vertices";
  EXPECT_GT(final_scene.motion.curve.parameters.distance, scene.motion.curve.parameters.distance);
}

// A square traced with the mouse on Model-1's plane, corner to corner.
struct SquarePath {
  glm::vec3 center;  // chain-root frame
  float half_side;
  glm::vec3 at(float s) const {  // s in [0, 4): one side per unit, counter-clockwise
    static const glm::vec2 corners[5] = {{1, -1}, {1, 1}, {-1, 1}, {-1, -1}, {1, -1}};
    const int side = std::min(3, static_cast<int>(s));
    const float f = s - static_cast<float>(side);
    const glm::vec2 p = corners[side] + f * (corners[side + 1] - corners[side]);
    return center + half_side * glm::vec3(p, 0.0f);
  }
  float distance_to(glm::vec3 p) const {  // to the square's outline, in its plane
    const glm::vec2 q = glm::abs(glm::vec2(p - center)) - glm::vec2(half_side);
    const float outside = glm::length(glm::max(q, glm::vec2(0.0f)));
    const float inside = std::min(std::max(q.x, q.y), 0.0f);
    return std::max(outside + std::abs(inside), std::abs(p.z - center.z));
  }
};

TEST(ViewerWindow, AScriptedRecordingStoresTheMousePathAndTheCrowdFollowsIt) {
  const retarget::Scene scene = small_scene(40, 640, 360);
  const auto characters = retarget::generate_crowd(scene.characters, scene.seed, scene.motion);
  const auto layout = engine::viewer::record_layout(characters, engine::viewer::OrbitCamera(scene.camera).spec());
  const SquarePath square{{0.12f, -0.05f, 0.0f}, 0.2f};  // corners at most 0.4 m from the root: reachable
  std::vector<std::string> lines = {"1 key r"};
  const int steps_per_side = 15, press = 4;
  lines.push_back(move_to(press - 1, project(layout.camera, {640, 360}, layout.model_root + square.at(0.0f))));
  lines.push_back(std::to_string(press) + " press left");
  for (int i = 1; i <= 4 * steps_per_side; ++i)
    lines.push_back(move_to(press + i, project(layout.camera, {640, 360},
                                               layout.model_root + square.at(static_cast<float>(i) / steps_per_side))));
  const int release = press + 4 * steps_per_side + 1;
  lines.push_back(std::to_string(release) + " release left");

  const auto saved = test::test_output("viewer_recording.json");
  std::filesystem::remove(saved);
  ViewerOptions options;
  options.frames = release + 6;
  options.record_path = saved;
  options.script = engine::viewer::parse_input_script(script_text(lines), "record.txt");

  std::vector<gpu::DriveResultGpu> gpu_drives;
  retarget::Scene final_scene;
  float seconds = 0.0f;
  std::vector<retarget::Character> final_characters;
  const auto report = run_viewer(scene, options, 640, 360, [&](ViewerApp& app, engine::Context&) {
    gpu_drives = app.renderer().read_drive_results();
    final_scene = app.scene();
    final_characters.assign(app.characters().begin(), app.characters().end());
    seconds = app.last_frame_seconds();
  });
  EXPECT_EQ(report.recordings_saved, 1);
  ASSERT_TRUE(std::filesystem::exists(saved)) << "the recording was not saved";

  // The stored curve: a valid VectorCurve of Model-1 (arm2) whose vertices lie on the square.
  const retarget::VectorCurve curve = retarget::load_vector_curve(saved);
  EXPECT_EQ(curve.model.skeleton, "arm2");
  EXPECT_FALSE(curve.closed);
  ASSERT_GE(curve.vertices.size(), 4u);
  for (const auto& v : curve.vertices)
    EXPECT_LT(square.distance_to(v.position), 0.004f) << "vertex (" << v.position.x << ", " << v.position.y << ", "
                                                       << v.position.z << ") is off the mouse's path";
  for (int corner = 0; corner < 4; ++corner) {
    const glm::vec3 c = square.at(static_cast<float>(corner));
    const bool kept = std::any_of(curve.vertices.begin(), curve.vertices.end(),
                                  [&](const auto& v) { return glm::length(v.position - c) < 0.03f; });
    EXPECT_TRUE(kept) << "corner " << corner << " of the path is not a vertex";
  }
  // The mouse moved a step a frame, so the samples span the press-to-release frames.
  EXPECT_NEAR(curve.vertices.back().time - curve.vertices.front().time, (release - press - 1) / scene.render.fps, 0.1);

  // The crowd took it up at once: its curve is the stored one, and every chain's target on the
  // GPU is the CPU reference's for that curve.
  EXPECT_EQ(report.curve_source, saved.string());
  ASSERT_EQ(final_scene.motion.curve.vertices.size(), curve.vertices.size());
  const retarget::CrowdMotion motion(final_scene);
  std::size_t drive_index = 0;
  double worst = 0.0;
  for (const auto& character : final_characters) {
    std::vector<retarget::CharacterRetarget> retargets;
    for (std::size_t d = 0; d < motion.drives(character.kind).size(); ++d) retargets.push_back(motion.make_drive(character, d));
    std::vector<glm::vec3> joints(final_scene.characters.kinds[static_cast<std::size_t>(character.kind)].skeleton.joints.size());
    std::vector<retarget::DrivePose> drives(retargets.size());
    retarget::pose_character(motion, character, retargets, seconds, joints, drives);
    for (const auto& d : drives) {
      ASSERT_LT(drive_index, gpu_drives.size());
      const glm::vec3 gpu(gpu_drives[drive_index].target_world);
      worst = std::max(worst, static_cast<double>(glm::length(gpu - d.target_world)));
      ++drive_index;
    }
  }
  EXPECT_EQ(drive_index, gpu_drives.size());
  EXPECT_LT(worst, 2e-4) << "GPU targets are not the recorded curve's";
}

}  // namespace
