// The parts of scene parsing (retarget/scene/scene.h) that live in their own files: one reader per
// section, plus the helpers they share. Internal to retarget/.
#pragma once
#include <filesystem>
#include <numbers>
#include <string>
#include <string_view>
#include <vector>

#include "retarget/scene/json_source.h"
#include "retarget/scene/scene.h"

namespace crowd::retarget::scene_detail {

inline constexpr float kRadiansPerDegree = std::numbers::pi_v<float> / 180.0f;
// The source name of a shipped scene or file starts with this ("builtin:default.json").
inline constexpr std::string_view kBuiltinPrefix = "builtin:";

// A float as people write it: "0.5", "500", not std::to_string's "500.000000".
std::string number_text(float value);
std::string joined(const std::vector<std::string>& names);

// The text of a file a scene refers to: `reference` relative to the scene's folder, or, for a
// scene shipped in the binary ("builtin:default.json"), the shipped file of that name. Errors
// name `field`. `source_name` receives the path used in later messages.
std::string read_scene_file(const JsonField& field, const std::filesystem::path& scene_path, const std::string& what,
                            std::string& source_name);

// A number (a constant), {"min", "max"} (uniform) or {"distribution": "normal", "mean",
// "stddev", "min", "max"}. Every value it can give lies in [lowest, highest]; `positive` also
// requires > 0.
Distribution read_distribution(const JsonField& field, float lowest, float highest, bool positive);

CharactersSpec read_characters(const JsonField& field, const std::filesystem::path& scene_path);
MotionSpec read_motion(const JsonField& field, const std::filesystem::path& scene_path);
// A kind's "target", "reach" and "placement" (the kind's own object is `kind_field`).
TargetSpec read_target(const JsonField& kind_field);
// The "target" value alone (a name or an object); "fit-reach" sets spec.reach to Fit.
void read_target_value(const JsonField& target, TargetSpec& spec);
OverlaySpec read_overlays(const JsonField& field, int character_count);

}  // namespace crowd::retarget::scene_detail
