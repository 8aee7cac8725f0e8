// A scene: what `crowd render` draws. Parsed from JSON (every field, unit and default is
// documented in scenes/README.md), validated completely before anything is rendered or written.
#pragma once
#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <glm/vec3.hpp>

#include "retarget/method/character_retarget.h"
#include "retarget/method/curve_sampling.h"
#include "retarget/scene/distribution.h"
#include "retarget/scene/kind_asset.h"
#include "retarget/scene/skeleton.h"
#include "retarget/method/vector_curve.h"

namespace crowd::retarget {

// Where characters stand (crowd.h gives the exact rules).
enum class LayoutKind { Grid, Ring, Random };

struct LayoutSpec {
  LayoutKind kind = LayoutKind::Grid;
  float spacing = 1.2f;         // grid: distance between neighbouring roots; ring: arc between
                                // neighbours when radius is 0 (m)
  int columns = 0;              // grid: 0 = as square as possible
  glm::vec3 center{0.0f};
  float position_jitter = 0.0f; // grid and ring: random offset within ±jitter × spacing / 2
  float radius = 0.0f;          // ring (m); 0: count × spacing / 2π
  bool face_center = true;      // ring: heading toward the centre, then facing is added
  float width = 20.0f;          // random: the rectangle's extent along X (m)
  float depth = 20.0f;          // random: along Z (m)
  float min_spacing = 1.0f;     // random: no two roots closer than this (m)
};

// One kind of character in the mix: a skeleton, how often it is drawn, and which chains the
// motion drives.
// A sphere drawn on each driven chain's end effector, so a camera can follow it (the
// acquisition's capture model, acquire/): linear RGB, and a radius in metres at scale 1.
struct EffectorMarker {
  glm::vec3 color{0.1f, 0.85f, 0.2f};
  float radius = 0.05f;  // larger than the bone it ends (checked), or the bone's end hides it
};

struct KindSpec {
  std::string name;          // "humanoid", "tentacle-5", ...: in stats and messages
  Skeleton skeleton;         // resolved: a builtin by name, or a file relative to the scene
  float weight = 1.0f;       // relative frequency, > 0
  std::string chain;         // the chain the curve drives
  std::string mirror_chain;  // optionally, the chain it drives mirrored across the character's
                             // YZ plane (x → −x): the other arm; empty: none
  TargetSpec target;         // the target surface the curve is mapped onto, its cells, the
                             // reach mode, step 5 (retarget/method/target_surface.h)
  std::optional<EffectorMarker> marker;  // applied to `skeleton`'s driven effector joints
  // The file a "bvh:" or "gltf:" skeleton came from (retarget/scene/kind_asset.h), with whatever its
  // reader kept (a glTF character's mesh); null for skeleton JSON and builtins.
  std::shared_ptr<const KindAsset> asset;
};

// A per-limb proportion: every bone of the named chains (not the chain root's own offset) is
// scaled by one factor drawn per character, on top of the overall scale. Chains a kind lacks
// are skipped for it.
struct LimbGroup {
  std::vector<std::string> chains;
  Distribution scale;
};

inline constexpr int kMaxLimbGroups = 4;

// One explicitly placed character (characters.list).
struct CharacterEntry {
  int kind = 0;
  glm::vec3 position{0.0f};
  float yaw = 0.0f;
  float scale = 1.0f;
  std::optional<glm::vec3> tint;
  float phase = 0.0f;
  float speed = 1.0f;
  std::vector<float> limb_scale;  // per LimbGroup (1 where not given)
};

struct CharactersSpec {
  int count = 0;
  std::vector<KindSpec> kinds;            // at least one
  std::vector<CharacterEntry> list;       // non-empty: these characters instead of a layout
  LayoutSpec layout;
  Distribution scale{0.6f, 1.4f};         // overall size factor of a character's skeleton
  std::vector<LimbGroup> limbs;           // at most kMaxLimbGroups
  float facing = 0.0f;        // heading of every character about +Y (rad); 0 faces +Z
  float facing_jitter = 0.0f; // ± random heading added per character (rad)
  std::vector<glm::vec3> palette; // linear RGB tints, picked per character at random; empty:
                                  // the default palette (retarget/scene/crowd.h)
  std::string source;  // the scene file, named by what generate_crowd refuses; empty: built in
};

// The motion: ONE stored curve driving every character (scenes/README.md, "motion").
struct MotionSpec {
  bool enabled = false;           // no "motion" section: everyone stands at rest
  std::string curve_source;       // where the curve came from, for messages and stats
  VectorCurve curve;              // loaded, with the scene's surface and grid applied
  PlaybackMode playback = PlaybackMode::Auto;
  RatioMethod ratio = RatioMethod::TotalLength;
  ChainSolver solver = ChainSolver::Auto;
  int iterations = 64;            // FABRIK / CCD iteration cap
  float tolerance = 1e-5f;        // m: FABRIK's reached distance
  Distribution phase{0.0f, 0.0f}; // s of curve time added per character
  Distribution speed{1.0f, 1.0f}; // curve seconds per second, per character
  // The raw samples the curve was vectorized from ("samples", optional): the viewer re-vectorizes
  // them live when the vectorization parameters change. Closed like the curve, with its model.
  std::optional<RawCurve> samples;
  std::string samples_source;
};

// What is drawn over the crowd for some characters: the stored curve (in the first selected
// character's chain-root frame, unscaled), each selected character's mapped curve and its target
// surface grid.
struct OverlaySpec {
  std::vector<int> characters;
  bool stored_curve = false;
  bool mapped_curve = true;
  bool surface_grid = true;
  bool cusps = false;          // markers on the stored and mapped curves' cusp vertices
  bool reach_spheres = false;  // each selected chain's reach about its chain root
};

// How the scene is seen: camera, light, ground, image size, frames and level-of-detail pixels.
// These live here, beside the method's sections, although only engine/ draws with them: a scene
// is one file the user edits, and it is read and validated completely, with file:line:column
// messages, before a device is opened or anything is written, by every command that takes one
// (the camera also places acquire/'s virtual capture rig, and crowd bench rescales the frames).
// They are plain numbers, nothing of Vulkan; engine/frame_uniforms turns them into GPU data.
struct CameraSpec {
  glm::vec3 position{0.0f, 6.0f, 18.0f};
  glm::vec3 target{0.0f, 0.8f, 0.0f};
  float fov_y = 0.7f; // vertical field of view (rad)
  float near_plane = 0.1f;
  float far_plane = 500.0f;
};

struct LightSpec {
  glm::vec3 direction{-0.4f, -1.0f, -0.3f}; // the light travels along this (normalised on load)
  glm::vec3 color{1.0f, 0.96f, 0.9f};
  float intensity = 2.6f;
  float ambient = 0.35f;
  glm::vec3 sky_color{0.55f, 0.65f, 0.8f};
};

struct GroundSpec {
  float size = 40.0f;        // half-extent of the square ground (m)
  float grid_spacing = 1.0f; // m
  glm::vec3 color{0.32f, 0.34f, 0.36f};
  glm::vec3 grid_color{0.16f, 0.17f, 0.19f};
};

// A scene holds 1 … kMaxCharacters characters.
inline constexpr int kMaxCharacters = 10'000'000;

// Frames are numbered 0 … kMaxFrame: frame files are named with five digits (frame_00042.png).
inline constexpr int kMaxFrame = 99'999;

struct RenderSpec {
  int width = 1280;
  int height = 720;
  int first_frame = 0;
  int last_frame = 0; // inclusive
  float fps = 30.0f;
  float lod_pixels = 12.0f; // characters whose culling sphere projects to a radius below this
                            // (pixels) draw the coarse level of detail; 0: always full detail
  float lod_distant_pixels = 4.0f; // below this, one capsule per character; 0: never
  // A character of a kind with a skinned mesh draws the mesh when its culling sphere projects to
  // a radius of at least this (pixels), its capsules below: skinning is the costly level, kept
  // for the characters large enough to show it. 0: the mesh whenever it is not coarse.
  float lod_mesh_pixels = 40.0f;
  glm::vec3 background{0.62f, 0.72f, 0.85f}; // linear RGB
};

struct Scene {
  std::string name; // for summaries; defaults to the file's stem
  std::uint64_t seed = 1;
  CharactersSpec characters;
  MotionSpec motion;
  OverlaySpec overlays;
  CameraSpec camera;
  LightSpec light;
  GroundSpec ground;
  RenderSpec render;
};

// Parses a scene. `source` is the path used in messages and the folder that relative skeleton
// paths are resolved against. Throws InputError (file:line:column: field: what was expected).
Scene parse_scene(std::string_view json_text, const std::filesystem::path& source);
// Reads and parses a scene file; a missing or unreadable file is an InputError naming it.
Scene load_scene(const std::filesystem::path& path);
// The scene shipped in the binary under `name` ("default"), or throws InputError.
Scene builtin_scene(std::string_view name);

// Plays another stored VectorCurve (`crowd render --curve`): it replaces the scene's curve as the
// file stores it (the scene's "surface" and "grid" refits and its "samples" are dropped with the
// old curve). InputError for a scene without a motion section, an unreadable or malformed curve,
// or one without bone lengths.
void replace_motion_curve(Scene& scene, const std::filesystem::path& curve_path);

// A kind's "target" as `crowd curve map --target` takes it: a name ("scaled", "fit-reach") or the
// JSON object (scenes/README.md). Errors name `source` and the field.
TargetSpec parse_target_spec(std::string_view text, const std::string& source);

}  // namespace crowd::retarget
