#include "retarget/scene/scene.h"

#include <fstream>
#include <numbers>
#include <string>
#include <unistd.h>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/mat4x4.hpp>

#include "retarget/scene/crowd.h"
#include "retarget/method/crowd_motion.h"
#include "retarget/scene/input_error.h"

namespace crowd::retarget {
namespace {

namespace fs = std::filesystem;
using ::testing::AllOf;
using ::testing::HasSubstr;
using ::testing::StartsWith;

constexpr float kPi = std::numbers::pi_v<float>;

// The message parse_scene throws for `json`, or "no error".
std::string error_of(std::string_view json) {
  try {
    (void)parse_scene(json, "s.json");
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

std::string error_of_file(const fs::path& path) {
  try {
    (void)load_scene(path);
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

// A fresh folder per test: ctest runs tests in parallel processes.
class SceneFileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::path(::testing::TempDir()) /
           ("crowd_scene_" + std::string(info->name()) + "_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  fs::path write(const fs::path& relative, std::string_view text) const {
    const fs::path path = dir_ / relative;
    fs::create_directories(path.parent_path());
    std::ofstream(path, std::ios::binary) << text;
    return path;
  }

  fs::path dir_;
};

TEST(BuiltinScene, DefaultHasThreeHundredHumanoids) {
  // scenes/default.json now waves: one humanoid kind whose left arm follows the stored hand wave
  // and whose right arm follows its mirror image; sizes are a clamped normal rather than a
  // uniform range, arms get their own length factor, and it renders 60 frames instead of one.
  const Scene scene = builtin_scene("default");
  EXPECT_EQ(scene.name, "default");
  EXPECT_EQ(scene.seed, 7u);
  EXPECT_EQ(scene.characters.count, 300);
  EXPECT_TRUE(scene.characters.list.empty());
  ASSERT_EQ(scene.characters.kinds.size(), 1u);
  const KindSpec& kind = scene.characters.kinds[0];
  EXPECT_EQ(kind.name, "humanoid");
  EXPECT_EQ(kind.skeleton.name, "humanoid");
  EXPECT_EQ(kind.chain, "left_arm");
  EXPECT_EQ(kind.mirror_chain, "right_arm");
  EXPECT_EQ(scene.characters.layout.kind, LayoutKind::Grid);
  EXPECT_EQ(scene.characters.layout.columns, 17);
  EXPECT_FLOAT_EQ(scene.characters.layout.spacing, 1.35f);
  EXPECT_FLOAT_EQ(scene.characters.layout.position_jitter, 0.2f);
  const Distribution& scale = scene.characters.scale;
  EXPECT_EQ(scale.kind, DistributionKind::Normal);
  EXPECT_FLOAT_EQ(scale.mean, 1.0f);
  EXPECT_FLOAT_EQ(scale.stddev, 0.22f);
  EXPECT_FLOAT_EQ(scale.min, 0.5f);
  EXPECT_FLOAT_EQ(scale.max, 1.5f);
  ASSERT_EQ(scene.characters.limbs.size(), 1u);
  EXPECT_EQ(scene.characters.limbs[0].chains, (std::vector<std::string>{"left_arm", "right_arm"}));
  EXPECT_EQ(scene.characters.limbs[0].scale.kind, DistributionKind::Uniform);
  EXPECT_FLOAT_EQ(scene.characters.limbs[0].scale.min, 0.7f);
  EXPECT_FLOAT_EQ(scene.characters.limbs[0].scale.max, 1.35f);
  EXPECT_GE(scene.characters.palette.size(), 6u);
  EXPECT_FLOAT_EQ(scene.characters.facing_jitter, 10.0f * kPi / 180.0f);
  ASSERT_TRUE(scene.motion.enabled);
  EXPECT_EQ(scene.motion.curve_source, "builtin:curves/hand_wave.json");
  EXPECT_EQ(scene.motion.playback, PlaybackMode::Loop);
  EXPECT_TRUE(scene.motion.curve.closed);
  EXPECT_FLOAT_EQ(scene.motion.phase.min, 0.0f);
  EXPECT_FLOAT_EQ(scene.motion.phase.max, 1.9f);
  EXPECT_FLOAT_EQ(scene.motion.speed.min, 0.85f);
  EXPECT_FLOAT_EQ(scene.motion.speed.max, 1.2f);
  EXPECT_FLOAT_EQ(scene.camera.fov_y, 40.0f * kPi / 180.0f);
  EXPECT_EQ(scene.render.width, 1280);
  EXPECT_EQ(scene.render.height, 720);
  EXPECT_EQ(scene.render.first_frame, 0);
  EXPECT_EQ(scene.render.last_frame, 59);
}

// Every joint sphere of every character, at rest and in the waving pose of several frames of
// the render, lies inside the view (heads, hands and feet included), and the smallest adult in
// the back row is still dozens of pixels tall.
TEST(BuiltinScene, DefaultCameraFramesTheWholeCrowdAndPeopleReadAsPeople) {
  const Scene scene = builtin_scene("default");
  const auto& camera = scene.camera;
  const float aspect = float(scene.render.width) / float(scene.render.height);
  const glm::mat4 view_projection =
      glm::perspective(camera.fov_y, aspect, camera.near_plane, camera.far_plane) *
      glm::lookAt(camera.position, camera.target, glm::vec3(0, 1, 0));
  const Skeleton& skeleton = scene.characters.kinds.at(0).skeleton;
  const auto head = static_cast<std::size_t>(skeleton.find("head"));
  const float head_radius = skeleton.joint_sphere_radius(int(head));
  const auto crowd = generate_crowd(scene.characters, scene.seed, scene.motion);
  ASSERT_EQ(crowd.size(), 300u);
  const CrowdMotion motion(scene);
  std::vector<glm::vec3> joints(skeleton.joints.size());
  std::vector<DrivePose> drives(motion.drives(0).size());
  const auto check_inside = [&](const Character& c, const std::vector<glm::vec3>& world, const char* pose) {
    for (std::size_t j = 0; j < world.size(); ++j) {
      // Joint spheres grow with the character's overall scale.
      const float r = skeleton.joint_sphere_radius(int(j)) * c.scale;
      for (const glm::vec3 pad : {glm::vec3(r, r, 0), glm::vec3(-r, -r, 0), glm::vec3(0, 0, r), glm::vec3(0, 0, -r)}) {
        const glm::vec4 clip = view_projection * glm::vec4(world[j] + pad, 1.0f);
        ASSERT_GT(clip.w, 0.0f);
        EXPECT_LE(std::abs(clip.x / clip.w), 0.98f)
            << pose << ": character at x " << c.position.x << " z " << c.position.z << ", joint " << j;
        EXPECT_LE(std::abs(clip.y / clip.w), 0.98f)
            << pose << ": character at x " << c.position.x << " z " << c.position.z << ", joint " << j;
      }
    }
  };
  float lowest_pixel_height = 1e9f;
  for (const Character& c : crowd) {
    // Rest positions with the character's proportions: its overall scale and its arms' factor.
    const auto rest = skeleton.rest_positions(character_proportions(scene.characters, c));
    std::vector<glm::vec3> world(rest.size());
    for (std::size_t j = 0; j < rest.size(); ++j) world[j] = character_to_world(c, rest[j]);
    check_inside(c, world, "rest");
    std::vector<CharacterRetarget> retargets;
    for (std::size_t d = 0; d < drives.size(); ++d) retargets.push_back(motion.make_drive(c, d));
    for (const int frame : {scene.render.first_frame, 15, 30, 45, scene.render.last_frame}) {
      pose_character(motion, c, retargets, frame_seconds(scene.render, frame), joints, drives);
      check_inside(c, joints, "posed");
    }
    // Feet on the ground to the top of the head, per unit of scale.
    const glm::vec4 feet = view_projection * glm::vec4(c.position, 1.0f);
    const glm::vec4 top =
        view_projection * glm::vec4(world[head] + glm::vec3(0, head_radius * c.scale, 0), 1.0f);
    const float pixels = (top.y / top.w - feet.y / feet.w) * 0.5f * float(scene.render.height);
    lowest_pixel_height = std::min(lowest_pixel_height, pixels / c.scale);
  }
  EXPECT_GT(lowest_pixel_height, 30.0f);  // an adult in the back row is still dozens of pixels tall
}

TEST(BuiltinScene, UnknownNameListsTheBuiltinOnes) {
  try {
    (void)builtin_scene("nope");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), AllOf(HasSubstr("unknown builtin scene \"nope\""), HasSubstr("default")));
  }
  EXPECT_THROW((void)builtin_scene("skeletons/humanoid"), InputError);
}

TEST(ParseScene, MinimalSceneGetsEveryDefault) {
  const Scene scene = parse_scene(R"({"characters": {"count": 5}})", "dir/crowd_a.json");
  const Scene defaults;
  EXPECT_EQ(scene.name, "crowd_a");
  EXPECT_EQ(scene.seed, defaults.seed);
  EXPECT_EQ(scene.characters.count, 5);
  EXPECT_EQ(scene.characters.kinds.at(0).skeleton.name, "humanoid");
  EXPECT_EQ(scene.characters.layout.kind, LayoutKind::Grid);
  EXPECT_EQ(scene.characters.layout.spacing, LayoutSpec{}.spacing);
  EXPECT_EQ(scene.characters.layout.columns, 0);
  EXPECT_EQ(scene.characters.layout.position_jitter, 0.0f);
  EXPECT_EQ(scene.characters.scale.min, CharactersSpec{}.scale.min);
  EXPECT_EQ(scene.characters.scale.max, CharactersSpec{}.scale.max);
  EXPECT_EQ(scene.characters.facing, 0.0f);
  EXPECT_TRUE(scene.characters.palette.empty());
  EXPECT_EQ(scene.camera.position, defaults.camera.position);
  EXPECT_EQ(scene.camera.fov_y, defaults.camera.fov_y);
  EXPECT_EQ(scene.ground.size, defaults.ground.size);
  EXPECT_EQ(scene.render.width, defaults.render.width);
  EXPECT_EQ(scene.render.fps, defaults.render.fps);
  EXPECT_NEAR(glm::length(scene.light.direction), 1.0f, 1e-6f);  // normalised even when defaulted
  EXPECT_GT(glm::dot(scene.light.direction, glm::normalize(defaults.light.direction)), 0.9999f);
}

TEST(ParseScene, ReadsEveryFieldAndConvertsDegrees) {
  const Scene scene = parse_scene(R"({
    "version": 1, "name": "full", "seed": 18446744073709551615,
    "characters": {"count": 12, "skeleton": "humanoid",
      "layout": {"kind": "grid", "spacing": 2.5, "columns": 4, "center": [1, 0, -2], "jitter": 0.5},
      "scale": {"min": 0.8, "max": 0.8}, "facing_deg": 90, "facing_jitter_deg": 45,
      "palette": [[1, 0, 0], [0, 0.5, 1]]},
    "camera": {"position": [1, 2, 3], "target": [0, 1, 0], "fov_deg": 60, "near": 0.5, "far": 80},
    "light": {"direction": [0, -2, 0], "color": [1, 1, 0], "intensity": 0, "ambient": 1, "sky_color": [0, 0, 0]},
    "ground": {"size": 10, "grid_spacing": 0.5, "color": [0.1, 0.2, 0.3], "grid_color": [0.3, 0.2, 0.1]},
    "render": {"width": 16, "height": 16384, "frames": [3, 9], "fps": 24.5, "background": [1, 1, 1]}
  })",
                                  "s.json");
  EXPECT_EQ(scene.name, "full");
  EXPECT_EQ(scene.seed, 18446744073709551615u);
  const auto& c = scene.characters;
  EXPECT_EQ(c.count, 12);
  EXPECT_EQ(c.layout.spacing, 2.5f);
  EXPECT_EQ(c.layout.columns, 4);
  EXPECT_EQ(c.layout.center, glm::vec3(1, 0, -2));
  EXPECT_EQ(c.layout.position_jitter, 0.5f);
  EXPECT_EQ(c.scale.min, 0.8f);
  EXPECT_EQ(c.scale.max, 0.8f);
  EXPECT_FLOAT_EQ(c.facing, kPi / 2);
  EXPECT_FLOAT_EQ(c.facing_jitter, kPi / 4);
  ASSERT_EQ(c.palette.size(), 2u);
  EXPECT_EQ(c.palette[1], glm::vec3(0, 0.5f, 1));
  EXPECT_EQ(scene.camera.position, glm::vec3(1, 2, 3));
  EXPECT_EQ(scene.camera.target, glm::vec3(0, 1, 0));
  EXPECT_FLOAT_EQ(scene.camera.fov_y, kPi / 3);
  EXPECT_EQ(scene.camera.near_plane, 0.5f);
  EXPECT_EQ(scene.camera.far_plane, 80.0f);
  EXPECT_EQ(scene.light.direction, glm::vec3(0, -1, 0));
  EXPECT_EQ(scene.light.color, glm::vec3(1, 1, 0));
  EXPECT_EQ(scene.light.intensity, 0.0f);
  EXPECT_EQ(scene.light.ambient, 1.0f);
  EXPECT_EQ(scene.ground.size, 10.0f);
  EXPECT_EQ(scene.ground.grid_spacing, 0.5f);
  EXPECT_EQ(scene.ground.grid_color, glm::vec3(0.3f, 0.2f, 0.1f));
  EXPECT_EQ(scene.render.width, 16);
  EXPECT_EQ(scene.render.height, 16384);
  EXPECT_EQ(scene.render.first_frame, 3);
  EXPECT_EQ(scene.render.last_frame, 9);
  EXPECT_EQ(scene.render.fps, 24.5f);
  EXPECT_EQ(scene.render.background, glm::vec3(1, 1, 1));
}

TEST(ParseScene, EmptyPaletteIsAllowed) {
  EXPECT_TRUE(
      parse_scene(R"({"characters": {"count": 1, "palette": []}})", "s.json").characters.palette.empty());
}

TEST(ParseSceneErrors, FieldErrorsNameFileLineColumnFieldAndValue) {
  EXPECT_EQ(error_of(R"({"characters": {"count": -3}})"),
            "s.json:1:26: characters.count: expected a positive integer, got -3");
  EXPECT_EQ(error_of("{\n"
                     "  \"characters\": {\n"
                     "    \"count\": 3,\n"
                     "    \"palette\": [[1, 0, 0], [0, 1, 0], [0, 1.5, 0]]\n"
                     "  }\n"
                     "}"),
            "s.json:4:43: characters.palette[2][1]: expected a number in [0, 1], got 1.5");
}

TEST(ParseSceneErrors, MalformedJsonGivesTheLine) {
  EXPECT_THAT(error_of("{\n  \"characters\": {\n    \"count\": 3\n    \"skeleton\": \"humanoid\"\n  }\n}"),
              StartsWith("s.json:4:"));
  EXPECT_THAT(error_of("{\n  \"characters\": {\"count\": 3}\n"), StartsWith("s.json:3:1: malformed JSON: "));
  EXPECT_THAT(error_of("{\"characters\": {\"count\": 3}} trailing"),
              StartsWith("s.json:1:32: malformed JSON: "));
}

struct BadScene {
  const char* json;
  const char* message;  // the part after "s.json:LINE:COL: "
};

TEST(ParseSceneErrors, EveryBadValueIsRejected) {
  const BadScene cases[] = {
      // structure and types
      {R"([1])", "expected an object, got [1]"},
      {R"({"name": "x"})", "missing required field \"characters\""},
      {R"({"characters": {}})", "characters: missing required field \"count\""},
      {R"({"characters": {"count": 1}, "colour": 1})",
       "colour: unknown field; allowed fields: version, name, seed, characters, motion, overlays, camera, light, "
       "ground, render"},
      {R"({"characters": {"count": 1, "scales": {}}})",
       "characters.scales: unknown field; allowed fields: count, list, skeleton, kinds, layout, scale, limbs, "
       "facing_deg, facing_jitter_deg, palette"},
      {R"({"characters": {"count": 1, "layout": {"rows": 2}}})",
       "characters.layout.rows: unknown field; allowed fields: kind, spacing, columns, center, jitter, radius, "
       "face_center, size, min_spacing"},
      {R"({"characters": {"count": 1}, "camera": {"fov": 40}})",
       "camera.fov: unknown field; allowed fields: position, target, fov_deg, near, far"},
      {R"({"characters": {"count": 1}, "light": {"colour": [1, 1, 1]}})", "light.colour: unknown field"},
      {R"({"characters": {"count": 1}, "ground": {"extent": 3}})", "ground.extent: unknown field"},
      {R"({"characters": {"count": 1}, "render": {"frame": 3}})", "render.frame: unknown field"},
      {R"({"characters": {"count": 1, "scale": {"min": 1, "mid": 2}}})",
       "characters.scale.mid: unknown field; allowed fields: distribution, min, max, mean, stddev"},
      {R"({"characters": 3})", "characters: expected an object, got 3"},
      {R"({"characters": {"count": "300"}})", "characters.count: expected a positive integer, got \"300\""},
      {R"({"characters": {"count": 2.5}})", "characters.count: expected a positive integer, got 2.5"},
      {R"({"characters": {"count": 1}, "name": 3})", "name: expected a string, got 3"},
      {R"({"characters": {"count": 1}, "camera": {"position": [0, 1]}})",
       "camera.position: expected an array of 3 numbers [x, y, z], got [0,1]"},
      {R"({"characters": {"count": 1}, "light": {"color": "white"}})",
       "light.color: expected an array of 3 numbers [r, g, b] in [0, 1], got \"white\""},
      // counts and versions
      {R"({"characters": {"count": 0}})", "characters.count: expected a positive integer, got 0"},
      {R"({"characters": {"count": 10000001}})", "characters.count: expected at most 10000000, got 10000001"},
      {R"({"version": 2, "characters": {"count": 1}})",
       "version: expected 1, the only scene format version, got 2"},
      {R"({"seed": -1, "characters": {"count": 1}})", "seed: expected a non-negative integer, got -1"},
      {R"({"characters": {"count": 1, "layout": {"columns": -1}}})",
       "characters.layout.columns: expected a non-negative integer, got -1"},
      // ranges
      {R"({"characters": {"count": 1, "scale": {"min": 1.5, "max": 0.5}}})",
       "characters.scale: expected min <= max, got min 1.5 and max 0.5"},
      // A uniform distribution now needs both ends: a lone "min" no longer borrows the default
      // "max" (scale became a Distribution, read by one reader for every random quantity).
      {R"({"characters": {"count": 1, "scale": {"min": 2}}})",
       "characters.scale: missing required field \"max\""},
      {R"({"characters": {"count": 1, "scale": {"min": 0, "max": 1}}})",
       "characters.scale.min: expected a number in [0.001, 100], got 0"},
      {R"({"characters": {"count": 1, "scale": 0}})", "characters.scale: expected a number in [0.001, 100], got 0"},
      {R"({"characters": {"count": 1, "scale": {"min": 0.5, "max": 101}}})",
       "characters.scale.max: expected a number in [0.001, 100], got 101"},
      {R"({"characters": {"count": 1, "scale": {"distribution": "normal", "mean": 1}}})",
       "characters.scale: missing required field \"stddev\""},
      {R"({"characters": {"count": 1, "scale": {"distribution": "normal", "mean": 1, "stddev": -0.1}}})",
       "characters.scale.stddev: expected a non-negative number, got -0.1"},
      {R"({"characters": {"count": 1, "scale": {"distribution": "normal", "mean": 0.5, "stddev": 0.5}}})",
       "characters.scale: the normal's lower clamp (mean - 3 stddev) is below 0.001: give \"min\""},
      {R"({"characters": {"count": 1, "scale": {"min": 1, "max": 2, "mean": 1.5}}})",
       "characters.scale: mean and stddev belong to \"distribution\": \"normal\""},
      {R"({"characters": {"count": 1, "scale": {"distribution": "lognormal", "mean": 1, "stddev": 1}}})",
       "characters.scale.distribution: expected \"uniform\" or \"normal\", got \"lognormal\""},
      {R"({"characters": {"count": 1, "scale": {"distribution": "normal", "mean": 1, "stddev": 0.1, "min": 1.2, "max": 1.1}}})",
       "characters.scale: expected min <= max, got min 1.2 and max 1.1"},
      {R"({"characters": {"count": 1, "layout": {"spacing": 0}}})",
       "characters.layout.spacing: expected a positive number, got 0"},
      {R"({"characters": {"count": 1, "layout": {"jitter": 1.5}}})",
       "characters.layout.jitter: expected a number in [0, 1], got 1.5"},
      // Ring and random layouts exist now; an unknown kind lists the three.
      {R"({"characters": {"count": 1, "layout": {"kind": "hexagon"}}})",
       "characters.layout.kind: expected \"grid\", \"ring\" or \"random\", got \"hexagon\""},
      {R"({"characters": {"count": 1, "layout": {"kind": "ring", "columns": 3}}})",
       "characters.layout.columns: does not apply to this layout kind"},
      {R"({"characters": {"count": 1, "layout": {"kind": "grid", "radius": 3}}})",
       "characters.layout.radius: does not apply to this layout kind"},
      {R"({"characters": {"count": 1, "layout": {"kind": "random", "spacing": 3}}})",
       "characters.layout.spacing: does not apply to this layout kind"},
      {R"({"characters": {"count": 1, "layout": {"kind": "random", "size": [3]}}})",
       "characters.layout.size: expected [width, depth] in metres, got [3]"},
      {R"({"characters": {"count": 1, "layout": {"kind": "random", "size": [3, 0]}}})",
       "characters.layout.size[1]: expected a positive number, got 0"},
      {R"({"characters": {"count": 1, "layout": {"kind": "ring", "face_center": 1}}})",
       "characters.layout.face_center: expected true or false, got 1"},
      {R"({"characters": {"count": 1, "facing_jitter_deg": -5}})",
       "characters.facing_jitter_deg: expected a number in [0, 180], got -5"},
      {R"({"characters": {"count": 1, "facing_deg": 720}})",
       "characters.facing_deg: expected a number in [-360, 360], got 720"},
      {R"({"characters": {"count": 1}, "render": {"width": 8}})",
       "render.width: expected an integer in [16, 16384], got 8"},
      {R"({"characters": {"count": 1}, "render": {"height": 16385}})",
       "render.height: expected at most 16384, got 16385"},
      {R"({"characters": {"count": 1}, "render": {"fps": 0}})",
       "render.fps: expected a positive number, got 0"},
      {R"({"characters": {"count": 1}, "render": {"fps": -30}})",
       "render.fps: expected a positive number, got -30"},
      {R"({"characters": {"count": 1}, "render": {"frames": [5, 2]}})",
       "render.frames: expected [first, last] with last >= first, got [5,2]"},
      {R"({"characters": {"count": 1}, "render": {"frames": [-1, 2]}})",
       "render.frames[0]: expected a frame number in [0, 99999], got -1"},
      {R"({"characters": {"count": 1}, "render": {"frames": [0, 100000]}})",
       "render.frames[1]: expected at most 99999, got 100000"},
      {R"({"characters": {"count": 1}, "render": {"frames": [1]}})",
       "render.frames: expected [first, last] (two frame numbers), got [1]"},
      {R"({"characters": {"count": 1}, "render": {"background": [0, 0, -0.1]}})",
       "render.background[2]: expected a number in [0, 1], got -0.1"},
      {R"({"characters": {"count": 1}, "ground": {"size": -1}})",
       "ground.size: expected a positive number, got -1"},
      {R"({"characters": {"count": 1}, "ground": {"grid_spacing": 0}})",
       "ground.grid_spacing: expected a positive number, got 0"},
      {R"({"characters": {"count": 1}, "ground": {"grid_color": [2, 0, 0]}})",
       "ground.grid_color[0]: expected a number in [0, 1], got 2"},
      {R"({"characters": {"count": 1}, "light": {"direction": [0, 0, 0]}})",
       "light.direction: expected a non-zero direction, got [0,0,0]"},
      {R"({"characters": {"count": 1}, "light": {"intensity": -1}})",
       "light.intensity: expected a non-negative number, got -1"},
      {R"({"characters": {"count": 1}, "light": {"ambient": 1.5}})",
       "light.ambient: expected a number in [0, 1], got 1.5"},
      {R"({"characters": {"count": 1}, "light": {"sky_color": [0, 2, 0]}})",
       "light.sky_color[1]: expected a number in [0, 1], got 2"},
      {R"({"characters": {"count": 1}, "camera": {"position": [1, 2, 3], "target": [1, 2, 3]}})",
       "camera: position and target must differ"},
      {R"({"characters": {"count": 1}, "camera": {"position": [0, 9, 0], "target": [0, 0, 0]}})",
       "camera: the camera looks straight up or down"},
      {R"({"characters": {"count": 1}, "camera": {"fov_deg": 0}})",
       "camera.fov_deg: expected an angle in (0, 180) degrees, got 0"},
      {R"({"characters": {"count": 1}, "camera": {"fov_deg": 180}})",
       "camera.fov_deg: expected an angle in (0, 180) degrees, got 180"},
      {R"({"characters": {"count": 1}, "camera": {"near": 0}})",
       "camera.near: expected a positive number, got 0"},
      {R"({"characters": {"count": 1}, "camera": {"near": 1, "far": 1}})",
       "camera.far: expected more than near (1), got 1"},
      {R"({"characters": {"count": 1}, "camera": {"near": 600}})",
       "camera.near: expected less than far (500), got 600"},
      // non-finite numbers
      {R"({"characters": {"count": 1}, "camera": {"far": 1e300}})",
       "camera.far: expected a finite number of magnitude at most 1e+06, got 1e+300"},
      {R"({"characters": {"count": 1}, "camera": {"far": 1e999}})", "number out of range"},
      // skeleton references
      {R"({"characters": {"count": 1, "skeleton": "robot"}})",
       "characters.skeleton: unknown builtin skeleton \"robot\"; builtin skeletons: arm2, humanoid, tentacle (or give "
       "a path ending in .json, or gltf:FILE.glb or bvh:FILE.bvh)"},
      {R"({"characters": {"count": 1, "skeleton": 3}})", "characters.skeleton: expected a string, got 3"},
  };
  for (const auto& [json, message] : cases) {
    const std::string error = error_of(json);
    EXPECT_THAT(error, AllOf(StartsWith("s.json:"), HasSubstr(message))) << json;
  }
}

TEST_F(SceneFileTest, LoadsAFileAndNamesTheSceneAfterIt) {
  const fs::path path = write("my_scene.json", R"({"characters": {"count": 4}})");
  const Scene scene = load_scene(path);
  EXPECT_EQ(scene.name, "my_scene");
  EXPECT_EQ(scene.characters.count, 4);
}

TEST_F(SceneFileTest, MissingFileIsNamed) {
  const fs::path path = dir_ / "scenes" / "x.json";
  EXPECT_EQ(error_of_file(path), path.string() + ": cannot open scene file: No such file or directory");
}

TEST_F(SceneFileTest, DirectoryIsNotAScene) {
  EXPECT_EQ(error_of_file(dir_), dir_.string() + ": cannot read scene file: expected a regular file, got a folder");
}

TEST_F(SceneFileTest, ErrorsInAFileNameItWithTheLine) {
  const fs::path path = write("bad.json", "{\n  \"characters\": {\n    \"count\": -3\n  }\n}\n");
  EXPECT_EQ(error_of_file(path),
            path.string() + ":3:14: characters.count: expected a positive integer, got -3");
}

TEST_F(SceneFileTest, SkeletonFileIsResolvedAgainstTheSceneFolder) {
  write("rigs/stick.json", R"({"name": "stick", "joints": [
    {"name": "root", "parent": null, "offset": [0, 1, 0]},
    {"name": "top", "parent": "root", "offset": [0, 0.5, 0]}]})");
  const fs::path scene =
      write("scenes/s.json", R"({"characters": {"count": 2, "skeleton": "../rigs/stick.json"}})");
  const Scene loaded = load_scene(scene);  // kept: at() returns into it
  const Skeleton& skeleton = loaded.characters.kinds.at(0).skeleton;
  EXPECT_EQ(skeleton.name, "stick");
  ASSERT_EQ(skeleton.joints.size(), 2u);
  EXPECT_EQ(skeleton.rest_positions()[1], glm::vec3(0, 1.5f, 0));
}

TEST_F(SceneFileTest, MissingSkeletonFileIsNamed) {
  const fs::path scene =
      write("scenes/s.json", "{\"characters\": {\"count\": 2,\n  \"skeleton\": \"rigs/none.json\"}}");
  const std::string expected_path = (dir_ / "scenes" / "rigs" / "none.json").string();
  EXPECT_EQ(error_of_file(scene), scene.string() + ":2:15: characters.skeleton: " + expected_path +
                                      ": cannot open skeleton file: No such file or directory");
}

TEST_F(SceneFileTest, ErrorsInsideASkeletonFileNameThatFile) {
  const fs::path rig =
      write("scenes/rig.json",
            "{\"joints\": [\n  {\"name\": \"a\", \"parent\": null, \"offset\": [0, 0, 0], \"radius\": -1}]}");
  const fs::path scene = write("scenes/s.json", R"({"characters": {"count": 2, "skeleton": "rig.json"}})");
  EXPECT_EQ(error_of_file(scene),
            rig.string() + ":2:64: joints[0].radius: expected a positive number, got -1");
}

}  // namespace
}  // namespace crowd::retarget
