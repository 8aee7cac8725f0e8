#include "retarget/scene/scene.h"

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <limits>
#include <memory>
#include <numbers>

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include "retarget/scene/input_error.h"
#include "retarget/scene/json_source.h"
#include "retarget/scene/scene_sections.h"
#include "retarget/scene/text_file.h"
#include "scenes/embedded.h"

namespace crowd::retarget {
namespace {

namespace fs = std::filesystem;
using scene_detail::kBuiltinPrefix;
using scene_detail::kRadiansPerDegree;
using scene_detail::number_text;

constexpr std::int64_t kMinImageSide = 16;
constexpr std::int64_t kMaxImageSide = 16384;  // maxImageDimension2D of lavapipe and most desktop GPUs

// Builtin scenes are the embedded .json files at the top of scenes/, named without ".json".
std::vector<std::string> builtin_scene_names() {
  std::vector<std::string> names;
  for (const std::string_view key : crowd::scenes::embedded::names())
    if (key.find('/') == std::string_view::npos && key.ends_with(".json"))
      names.emplace_back(key.substr(0, key.size() - std::string_view(".json").size()));
  return names;
}

CameraSpec read_camera(const JsonField& field) {
  field.expect_object({"position", "target", "fov_deg", "near", "far"});
  CameraSpec camera;
  if (const auto position = field.member("position")) camera.position = position->as_vec3();
  if (const auto target = field.member("target")) camera.target = target->as_vec3();
  if (const auto fov = field.member("fov_deg")) {
    const float degrees = fov->as_float();
    if (degrees <= 0.0f || degrees >= 180.0f)
      fov->fail("expected an angle in (0, 180) degrees, got " + fov->shown());
    camera.fov_y = degrees * kRadiansPerDegree;
  }
  const auto near_plane = field.member("near");
  if (near_plane) camera.near_plane = near_plane->as_positive_float();
  if (const auto far_plane = field.member("far")) {
    camera.far_plane = far_plane->as_float();
    if (camera.far_plane <= camera.near_plane)
      far_plane->fail("expected more than near (" + number_text(camera.near_plane) + "), got " +
                      far_plane->shown());
  } else if (near_plane && camera.near_plane >= camera.far_plane) {
    near_plane->fail("expected less than far (" + number_text(camera.far_plane) + "), got " +
                     near_plane->shown());
  }
  // The renderer builds its view with +Y up: it needs a view direction, and one not along Y.
  // Double precision: a difference of two large floats must not overflow into inf or NaN.
  const glm::dvec3 view = glm::dvec3(camera.target) - glm::dvec3(camera.position);
  if (glm::length(view) < 1e-6) field.fail("position and target must differ");
  if (glm::length(glm::cross(glm::normalize(view), glm::dvec3(0.0, 1.0, 0.0))) < 1e-4)
    field.fail("the camera looks straight up or down; move target or position sideways a little");
  return camera;
}

LightSpec read_light(const JsonField& field) {
  field.expect_object({"direction", "color", "intensity", "ambient", "sky_color"});
  LightSpec light;
  if (const auto direction = field.member("direction")) {
    light.direction = direction->as_vec3();
    if (glm::length(glm::dvec3(light.direction)) < 1e-6)
      direction->fail("expected a non-zero direction, got " + direction->shown());
  }
  if (const auto color = field.member("color")) light.color = color->as_color();
  if (const auto intensity = field.member("intensity")) light.intensity = intensity->as_non_negative_float();
  if (const auto ambient = field.member("ambient")) light.ambient = ambient->as_float_in(0.0f, 1.0f);
  if (const auto sky = field.member("sky_color")) light.sky_color = sky->as_color();
  return light;
}

GroundSpec read_ground(const JsonField& field) {
  field.expect_object({"size", "grid_spacing", "color", "grid_color"});
  GroundSpec ground;
  if (const auto size = field.member("size")) ground.size = size->as_positive_float();
  if (const auto spacing = field.member("grid_spacing")) ground.grid_spacing = spacing->as_positive_float();
  if (const auto color = field.member("color")) ground.color = color->as_color();
  if (const auto grid_color = field.member("grid_color")) ground.grid_color = grid_color->as_color();
  return ground;
}

RenderSpec read_render(const JsonField& field) {
  field.expect_object({"width", "height", "frames", "fps", "background", "lod_pixels", "lod_distant_pixels",
                       "lod_mesh_pixels"});
  RenderSpec render;
  const std::string side =
      "an integer in [" + std::to_string(kMinImageSide) + ", " + std::to_string(kMaxImageSide) + "]";
  if (const auto width = field.member("width"))
    render.width = static_cast<int>(width->as_integer(kMinImageSide, kMaxImageSide, side));
  if (const auto height = field.member("height"))
    render.height = static_cast<int>(height->as_integer(kMinImageSide, kMaxImageSide, side));
  if (const auto frames = field.member("frames")) {
    if (!frames->value().is_array() || frames->value().size() != 2)
      frames->fail("expected [first, last] (two frame numbers), got " + frames->shown());
    const auto pair = frames->elements();
    const std::string frame_number = "a frame number in [0, " + std::to_string(kMaxFrame) + "]";
    render.first_frame = static_cast<int>(pair[0].as_integer(0, kMaxFrame, frame_number));
    render.last_frame = static_cast<int>(pair[1].as_integer(0, kMaxFrame, frame_number));
    if (render.last_frame < render.first_frame)
      frames->fail("expected [first, last] with last >= first, got " + frames->shown());
  }
  if (const auto fps = field.member("fps")) render.fps = fps->as_positive_float();
  if (const auto lod = field.member("lod_pixels")) render.lod_pixels = lod->as_float_in(0.0f, 10000.0f);
  if (const auto lod = field.member("lod_distant_pixels")) render.lod_distant_pixels = lod->as_float_in(0.0f, 10000.0f);
  if (const auto lod = field.member("lod_mesh_pixels")) render.lod_mesh_pixels = lod->as_float_in(0.0f, 10000.0f);
  if (const auto background = field.member("background")) render.background = background->as_color();
  return render;
}

}  // namespace

Scene parse_scene(std::string_view json_text, const fs::path& source) {
  const JsonSource document(json_text, source.string());
  const JsonField root(document, document.root(), JsonPath());
  root.expect_object(
      {"version", "name", "seed", "characters", "motion", "overlays", "camera", "light", "ground", "render"});

  if (const auto version = root.member("version")) {
    const auto number = version->as_integer(std::numeric_limits<std::int64_t>::min(),
                                            std::numeric_limits<std::int64_t>::max(), "an integer");
    if (number != 1) version->fail("expected 1, the only scene format version, got " + version->shown());
  }
  Scene scene;
  const auto name = root.member("name");
  scene.name = name ? name->as_string() : source.stem().string();
  // The name is printed in summaries and stats: a control character would reach the terminal.
  if (name && std::any_of(scene.name.begin(), scene.name.end(),
                          [](char c) { return static_cast<unsigned char>(c) < 0x20 || c == 0x7f; }))
    name->fail("expected a name without control characters, got " + name->shown());
  if (const auto seed = root.member("seed")) scene.seed = seed->as_unsigned();
  const JsonField characters = root.required("characters");
  scene.characters = scene_detail::read_characters(characters, source);
  scene.characters.source = source.string();
  if (const auto motion = root.member("motion")) {
    scene.motion = scene_detail::read_motion(*motion, source);
    // Every kind needs a chain for the curve to drive.
    for (std::size_t k = 0; k < scene.characters.kinds.size(); ++k)
      if (scene.characters.kinds[k].chain.empty())
        characters.fail("kind \"" + scene.characters.kinds[k].name + "\": its skeleton has no chain for the motion to drive");
  }
  if (const auto overlays = root.member("overlays"))
    scene.overlays = scene_detail::read_overlays(*overlays, scene.characters.count);
  if (const auto camera = root.member("camera")) scene.camera = read_camera(*camera);
  if (const auto light = root.member("light")) scene.light = read_light(*light);
  scene.light.direction = glm::vec3(glm::normalize(glm::dvec3(scene.light.direction)));
  if (const auto ground = root.member("ground")) scene.ground = read_ground(*ground);
  if (const auto render = root.member("render")) scene.render = read_render(*render);
  return scene;
}

Scene load_scene(const fs::path& path) { return parse_scene(read_text_file(path, "scene file"), path); }

Scene builtin_scene(std::string_view name) {
  const std::string key = std::string(name) + ".json";
  if (name.find('/') == std::string_view::npos)  // "skeletons/humanoid" is no scene
    if (const auto text = crowd::scenes::embedded::find_text(key))
      return parse_scene(*text, std::string(kBuiltinPrefix) + key);
  throw InputError("unknown builtin scene \"" + std::string(name) +
                   "\"; builtin scenes: " + scene_detail::joined(builtin_scene_names()));
}

void replace_motion_curve(Scene& scene, const std::filesystem::path& curve_path) {
  const std::string source = curve_path.string();
  if (!scene.motion.enabled)
    throw InputError("--curve " + source + ": the scene has no motion section to play a curve with");
  if (curve_path.extension() != ".json")
    throw InputError("--curve " + source + ": expected a stored VectorCurve (.json); make one from samples with "
                     "`crowd curve vectorize SAMPLES.csv -o CURVE.json`");
  VectorCurve curve = parse_vector_curve_json(read_text_file(curve_path, "curve file"), source);
  if (curve.model.bone_lengths.empty())
    throw InputError(source + ": the curve has no standard model (model.bone_lengths) to scale characters by");
  scene.motion.curve = std::move(curve);
  scene.motion.curve_source = source;
  scene.motion.samples.reset();
  scene.motion.samples_source.clear();
}

}  // namespace crowd::retarget
