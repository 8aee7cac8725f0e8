// The "characters" section of a scene: the mix of kinds, proportions, layout or explicit list,
// headings and tints (format: scenes/README.md), plus the helpers every section shares.
#include <algorithm>
#include <cmath>
#include <numbers>
#include <set>
#include <memory>
#include <optional>
#include <sstream>
#include <system_error>

#include "retarget/scene/float_text.h"
#include "retarget/scene/input_error.h"
#include "retarget/scene/physical_limits.h"
#include "retarget/scene/kind_asset.h"
#include "retarget/scene/scene_sections.h"
#include "retarget/scene/text_file.h"
#include "scenes/embedded.h"

namespace crowd::retarget::scene_detail {

namespace fs = std::filesystem;

namespace {

constexpr std::string_view kDefaultSkeleton = "humanoid";
constexpr float kMaxScale = 100.0f;  // overall and limb factors: beyond this a typo, not a giant

// "skeleton": a path ending in .json, relative to the scene's folder, or a builtin name.
// "gltf:PATH" or "bvh:PATH": the scheme, else empty.
std::string_view asset_scheme(std::string_view reference) {
  for (const std::string_view scheme : {"gltf", "bvh"})
    if (reference.size() > scheme.size() + 1 && reference.starts_with(scheme) && reference[scheme.size()] == ':')
      return scheme;
  return {};
}

// A skeleton from another tool's file: PATH relative to the scene's folder, else to the data
// folder (retarget/scene/kind_asset.h).
std::shared_ptr<const KindAsset> resolve_asset(const JsonField& field, std::string_view scheme, const fs::path& scene_path,
                                               const KindAssetOptions& options) {
  const fs::path relative(field.as_string().substr(scheme.size() + 1));
  std::vector<fs::path> tried;
  if (relative.is_absolute()) {
    tried.push_back(relative);
  } else {
    if (!scene_path.string().starts_with(kBuiltinPrefix)) tried.push_back(scene_path.parent_path() / relative);
    if (const auto data = asset_data_folder()) tried.push_back(*data / relative);
  }
  std::error_code error;
  for (const fs::path& path : tried)
    if (fs::exists(path, error)) {  // a FIFO or device is refused by the reader, not skipped
      try {
        return load_kind_asset(std::string(scheme), path, options);
      } catch (const InputError& e) {
        field.fail(e.what());
      }
    }
  std::string where;
  for (const fs::path& path : tried) where += (where.empty() ? "" : " nor ") + path.string();
  field.fail("no such file: " + (where.empty() ? relative.string() : where) +
             " (relative paths are looked for beside the scene, then in the data folder, CROWD_DATA_DIR)");
}

Skeleton resolve_skeleton(const JsonField& field, const fs::path& scene_path) {
  const std::string reference = field.as_string();
  if (reference.ends_with(".json")) {
    std::string source;
    const std::string text = read_scene_file(field, scene_path, "skeleton file", source);
    return parse_skeleton(text, source);
  }
  if (auto skeleton = builtin_skeleton(reference)) return *std::move(skeleton);
  field.fail("unknown builtin skeleton \"" + reference + "\"; builtin skeletons: " +
             joined(builtin_skeleton_names()) + " (or give a path ending in .json, or gltf:FILE.glb or bvh:FILE.bvh)");
}

std::vector<std::string> chain_names(const Skeleton& skeleton) {
  std::vector<std::string> names;
  for (const auto& chain : skeleton.chains) names.push_back(chain.name);
  return names;
}

std::string read_chain(const JsonField& field, const Skeleton& skeleton) {
  const std::string name = field.as_string();
  if (!skeleton.find_chain(name))
    field.fail("skeleton \"" + skeleton.name + "\" has no chain \"" + name + "\"; its chains: " +
               (skeleton.chains.empty() ? std::string("none") : joined(chain_names(skeleton))));
  return name;
}

EffectorMarker read_marker(const JsonField& field) {
  field.expect_object({"color", "radius"});
  EffectorMarker marker;
  if (const auto color = field.member("color")) marker.color = color->as_color();
  if (const auto radius = field.member("radius")) marker.radius = radius->as_positive_float();
  return marker;
}

// One entry of "kinds" (or the "skeleton" shorthand): a tentacle with a range of links becomes
// one kind per link count, sharing the entry's weight evenly.
void read_kind(const JsonField& field, const fs::path& scene_path, std::vector<KindSpec>& kinds) {
  field.expect_object(
      {"skeleton", "name", "weight", "chain", "mirror_chain", "links", "target", "reach", "placement", "marker",
       "units", "facing_deg", "chains", "limits"});
  const JsonField skeleton_field = field.required("skeleton");
  KindSpec kind;
  if (const auto marker = field.member("marker")) kind.marker = read_marker(*marker);
  kind.weight = field.member("weight") ? field.member("weight")->as_positive_float() : 1.0f;
  kind.target = read_target(field);
  std::vector<Skeleton> skeletons;
  if (const auto links = field.member("links")) {
    if (skeleton_field.as_string() != "tentacle")
      links->fail("links apply only to the builtin \"tentacle\" skeleton");
    int low = 0, high = 0;
    if (links->value().is_object()) {
      links->expect_object({"min", "max"});
      low = static_cast<int>(links->required("min").as_integer(2, 16, "a link count in [2, 16]"));
      high = static_cast<int>(links->required("max").as_integer(2, 16, "a link count in [2, 16]"));
      if (low > high) links->fail("expected min <= max, got min " + std::to_string(low) + " and max " + std::to_string(high));
    } else {
      low = high = static_cast<int>(links->as_integer(2, 16, "a link count in [2, 16] or {\"min\", \"max\"}"));
    }
    for (int n = low; n <= high; ++n) skeletons.push_back(make_tentacle(n));
  } else if (const std::string_view scheme = asset_scheme(skeleton_field.as_string()); !scheme.empty()) {
    KindAssetOptions options;
    if (const auto units = field.member("units")) options.units = units->as_positive_float();
    if (const auto facing = field.member("facing_deg"))
      options.facing_deg = facing->as_float_in(-360.0f, 360.0f);
    kind.asset = resolve_asset(skeleton_field, scheme, scene_path, options);
    Skeleton skeleton = kind.asset->skeleton;
    // Other tools' files are read in their own units: in metres, the bones must still lie in the
    // range every input does (a typo in "units" or in the file would make the solve overflow).
    for (const auto& joint : skeleton.joints)
      for (int axis = 0; axis < 3; ++axis)
        if (!(std::abs(joint.rest_offset[axis]) <= kMaxMagnitude))
          skeleton_field.fail("joint \"" + joint.name + "\" is offset " + float_text(joint.rest_offset[axis]) +
                              " m from its parent, beyond the " + float_text(kMaxMagnitude) +
                              " m an input may (check \"units\")");
    read_chains_and_limits(field, skeleton);
    skeletons.push_back(std::move(skeleton));
  } else {
    skeletons.push_back(resolve_skeleton(skeleton_field, scene_path));
  }
  // Chains, limits and units belong to skeletons from other tools' files, which have none.
  if (!kind.asset)
    for (const char* key : {"units", "facing_deg", "chains", "limits"})
      if (const auto member = field.member(key))
        member->fail("applies only to a \"gltf:\" or \"bvh:\" skeleton (a skeleton file gives its own)");
  const auto name = field.member("name");
  for (Skeleton& skeleton : skeletons) {
    KindSpec entry = kind;
    entry.weight = kind.weight / static_cast<float>(skeletons.size());
    entry.name = name ? name->as_string() : skeleton.name;
    if (skeletons.size() > 1) {
      entry.name += '-';
      entry.name += std::to_string(skeleton.chains.front().joints.size() - 1);
    }
    if (const auto chain = field.member("chain"))
      entry.chain = read_chain(*chain, skeleton);
    else if (!skeleton.chains.empty())
      entry.chain = skeleton.chains.front().name;
    if (const auto mirror = field.member("mirror_chain")) {
      entry.mirror_chain = read_chain(*mirror, skeleton);
      if (entry.mirror_chain == entry.chain) mirror->fail("expected a chain other than the driven one");
    }
    if (entry.marker) {
      if (entry.chain.empty()) field.required("marker").fail("the skeleton has no chain whose effector it could mark");
      for (const std::string& chain : {entry.chain, entry.mirror_chain}) {
        if (chain.empty()) continue;
        Joint& effector = skeleton.joints[static_cast<std::size_t>(skeleton.find_chain(chain)->joints.back())];
        // The bone's rounded end has the bone's radius: a smaller marker would vanish inside it.
        if (!(entry.marker->radius > effector.radius))
          field.required("marker").fail("radius: expected more than the radius of the bone it ends (" +
                                        number_text(effector.radius) + " m at \"" + effector.name + "\"), got " +
                                        number_text(entry.marker->radius));
        effector.sphere_color = entry.marker->color;
        effector.sphere_radius = entry.marker->radius;
      }
    }
    entry.skeleton = std::move(skeleton);
    kinds.push_back(std::move(entry));
  }
}

LayoutSpec read_layout(const JsonField& field) {
  field.expect_object({"kind", "spacing", "columns", "center", "jitter", "radius", "face_center", "size",
                       "min_spacing"});
  LayoutSpec layout;
  if (const auto kind = field.member("kind")) {
    const std::string name = kind->as_string();
    if (name == "grid") layout.kind = LayoutKind::Grid;
    else if (name == "ring") layout.kind = LayoutKind::Ring;
    else if (name == "random") layout.kind = LayoutKind::Random;
    else kind->fail("expected \"grid\", \"ring\" or \"random\", got " + kind->shown());
  }
  const auto only_for = [&](std::string_view key, std::initializer_list<LayoutKind> kinds) {
    const auto member = field.member(key);
    if (member && std::find(kinds.begin(), kinds.end(), layout.kind) == kinds.end())
      member->fail("does not apply to this layout kind");
    return member;
  };
  if (const auto spacing = only_for("spacing", {LayoutKind::Grid, LayoutKind::Ring})) layout.spacing = spacing->as_positive_float();
  if (const auto columns = only_for("columns", {LayoutKind::Grid}))
    layout.columns = static_cast<int>(columns->as_integer(0, kMaxCharacters, "a non-negative integer"));
  if (const auto center = field.member("center")) layout.center = center->as_vec3();
  if (const auto jitter = only_for("jitter", {LayoutKind::Grid, LayoutKind::Ring})) layout.position_jitter = jitter->as_float_in(0.0f, 1.0f);
  if (const auto radius = only_for("radius", {LayoutKind::Ring})) layout.radius = radius->as_non_negative_float();
  if (const auto face = only_for("face_center", {LayoutKind::Ring})) layout.face_center = face->as_bool();
  if (const auto size = only_for("size", {LayoutKind::Random})) {
    if (!size->value().is_array() || size->value().size() != 2)
      size->fail("expected [width, depth] in metres, got " + size->shown());
    const auto sides = size->elements();
    layout.width = sides[0].as_positive_float();
    layout.depth = sides[1].as_positive_float();
  }
  if (const auto spacing = only_for("min_spacing", {LayoutKind::Random})) layout.min_spacing = spacing->as_non_negative_float();
  return layout;
}

std::vector<LimbGroup> read_limbs(const JsonField& field, const std::vector<KindSpec>& kinds) {
  std::vector<LimbGroup> groups;
  const auto entries = field.elements();
  if (entries.size() > static_cast<std::size_t>(kMaxLimbGroups))
    field.fail("expected at most " + std::to_string(kMaxLimbGroups) + " limb groups, got " + std::to_string(entries.size()));
  for (const JsonField& entry : entries) {
    entry.expect_object({"chains", "scale"});
    LimbGroup group;
    for (const JsonField& chain : entry.required("chains").elements()) {
      const std::string name = chain.as_string();
      const bool known = std::any_of(kinds.begin(), kinds.end(), [&](const KindSpec& kind) {
        return kind.skeleton.find_chain(name) != nullptr;
      });
      if (!known) chain.fail("no skeleton of the mix has a chain \"" + name + "\"");
      group.chains.push_back(name);
    }
    if (group.chains.empty()) entry.required("chains").fail("expected at least one chain name");
    group.scale = read_distribution(entry.required("scale"), kMinScale, kMaxScale, true);
    groups.push_back(std::move(group));
  }
  return groups;
}

int read_kind_reference(const JsonField& field, const std::vector<KindSpec>& kinds) {
  if (field.value().is_string()) {
    const std::string name = field.as_string();
    for (std::size_t k = 0; k < kinds.size(); ++k)
      if (kinds[k].name == name) return static_cast<int>(k);
    std::vector<std::string> names;
    for (const auto& kind : kinds) names.push_back(kind.name);
    field.fail("no kind is called \"" + name + "\"; kinds: " + joined(names));
  }
  return static_cast<int>(field.as_integer(0, static_cast<std::int64_t>(kinds.size()) - 1,
                                           "a kind name or an index into characters.kinds"));
}

std::vector<CharacterEntry> read_list(const JsonField& field, const std::vector<KindSpec>& kinds,
                                      std::vector<LimbGroup>& limbs) {
  std::vector<CharacterEntry> list;
  for (const JsonField& item : field.elements()) {
    item.expect_object({"kind", "position", "facing_deg", "scale", "tint", "phase_s", "speed", "limbs"});
    CharacterEntry entry;
    if (const auto kind = item.member("kind")) entry.kind = read_kind_reference(*kind, kinds);
    entry.position = item.required("position").as_vec3();
    if (const auto facing = item.member("facing_deg")) entry.yaw = facing->as_float_in(-360.0f, 360.0f) * kRadiansPerDegree;
    if (const auto scale = item.member("scale")) entry.scale = scale->as_float_in(kMinScale, kMaxScale);
    if (!(entry.scale > 0.0f)) item.required("scale").fail("expected a factor > 0");
    if (const auto tint = item.member("tint")) entry.tint = tint->as_color();
    if (const auto phase = item.member("phase_s")) entry.phase = phase->as_float();
    if (const auto speed = item.member("speed")) entry.speed = speed->as_positive_float();
    if (const auto named = item.member("limbs")) {
      if (!named->value().is_object()) named->fail("expected {\"chain name\": factor, ...}, got " + named->shown());
      for (const auto& [chain, value] : named->value().items()) {
        const JsonField factor = named->required(chain);
        const KindSpec& kind = kinds[static_cast<std::size_t>(entry.kind)];
        if (!kind.skeleton.find_chain(chain))
          factor.fail("skeleton \"" + kind.skeleton.name + "\" has no chain \"" + chain + "\"");
        // A chain named here gets a group of its own unless a group already holds it.
        // Captured by name: clang before 16 cannot capture a structured binding (tools/fuzz.sh builds with clang).
        auto group = std::find_if(limbs.begin(), limbs.end(), [&name = chain](const LimbGroup& g) {
          return std::find(g.chains.begin(), g.chains.end(), name) != g.chains.end();
        });
        if (group == limbs.end()) {
          if (limbs.size() >= static_cast<std::size_t>(kMaxLimbGroups))
            factor.fail("more than " + std::to_string(kMaxLimbGroups) + " limbs with their own factors");
          limbs.push_back({{chain}, constant_distribution(1.0f)});
          group = limbs.end() - 1;
        }
        const auto index = static_cast<std::size_t>(group - limbs.begin());
        if (entry.limb_scale.size() <= index) entry.limb_scale.resize(index + 1, 1.0f);
        entry.limb_scale[index] = factor.as_float_in(kMinScale, kMaxScale);
        if (!(entry.limb_scale[index] > 0.0f)) factor.fail("expected a factor > 0");
      }
    }
    list.push_back(std::move(entry));
  }
  if (list.empty()) field.fail("expected at least one character");
  if (list.size() > static_cast<std::size_t>(kMaxCharacters))
    field.fail("expected at most " + std::to_string(kMaxCharacters) + " characters");
  return list;
}

}  // namespace

std::string number_text(float value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

std::string joined(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& name : names) {
    if (!out.empty()) out += ", ";
    out += name;
  }
  return out;
}

std::string read_scene_file(const JsonField& field, const fs::path& scene_path, const std::string& what,
                            std::string& source_name) {
  const std::string reference = field.as_string();
  const std::string scene = scene_path.string();
  if (scene.starts_with(kBuiltinPrefix)) {
    // A shipped scene refers to shipped files by their path under scenes/.
    const std::string key = (fs::path(scene.substr(kBuiltinPrefix.size())).parent_path() / reference)
                                .lexically_normal().generic_string();
    if (const auto text = crowd::scenes::embedded::find_text(key)) {
      source_name = std::string(kBuiltinPrefix) + key;
      return std::string(*text);
    }
    field.fail("no shipped " + what + " \"" + reference + "\"");
  }
  const fs::path path = (scene_path.parent_path() / reference).lexically_normal();
  source_name = path.string();
  try {
    return read_text_file(path, what);
  } catch (const InputError& e) {
    field.fail(e.what());
  }
}

Distribution read_distribution(const JsonField& field, float lowest, float highest, bool positive) {
  const auto in_range = [&](const JsonField& value) {
    const float x = value.as_float_in(lowest, highest);
    if (positive && !(x > 0.0f)) value.fail("expected a value > 0, got " + value.shown());
    return x;
  };
  if (field.value().is_number()) return constant_distribution(in_range(field));
  field.expect_object({"distribution", "min", "max", "mean", "stddev"});
  Distribution d;
  std::string kind = "uniform";
  if (const auto name = field.member("distribution")) {
    kind = name->as_string();
    if (kind != "uniform" && kind != "normal") name->fail("expected \"uniform\" or \"normal\", got " + name->shown());
  }
  if (kind == "uniform") {
    if (field.member("mean") || field.member("stddev")) field.fail("mean and stddev belong to \"distribution\": \"normal\"");
    d.min = in_range(field.required("min"));
    d.max = in_range(field.required("max"));
  } else {
    d.kind = DistributionKind::Normal;
    d.mean = in_range(field.required("mean"));
    d.stddev = field.required("stddev").as_non_negative_float();
    // The clamps default to three standard deviations, kept inside the allowed range.
    d.min = field.member("min") ? in_range(*field.member("min")) : std::max(lowest, d.mean - 3.0f * d.stddev);
    d.max = field.member("max") ? in_range(*field.member("max")) : std::min(highest, d.mean + 3.0f * d.stddev);
    // A positive quantity's clamp defaults to mean - 3 stddev only while that is allowed: below it
    // the tail would pile up at the smallest value, which the user should choose.
    if (positive && !field.member("min") && !(d.mean - 3.0f * d.stddev >= lowest && d.min > 0.0f))
      field.fail("the normal's lower clamp (mean - 3 stddev) is below " + number_text(lowest) + ": give \"min\"");
  }
  if (d.min > d.max) field.fail("expected min <= max, got min " + number_text(d.min) + " and max " + number_text(d.max));
  return d;
}

CharactersSpec read_characters(const JsonField& field, const fs::path& scene_path) {
  field.expect_object({"count", "list", "skeleton", "kinds", "layout", "scale", "limbs", "facing_deg",
                       "facing_jitter_deg", "palette"});
  CharactersSpec characters;
  const auto skeleton = field.member("skeleton");
  const auto kinds = field.member("kinds");
  if (skeleton && kinds) kinds->fail("give either \"skeleton\" (one kind) or \"kinds\" (a mix), not both");
  if (kinds) {
    for (const JsonField& kind : kinds->elements()) read_kind(kind, scene_path, characters.kinds);
    if (characters.kinds.empty()) kinds->fail("expected at least one kind");
    std::set<std::string> names;
    for (const auto& kind : characters.kinds)
      if (!names.insert(kind.name).second) kinds->fail("two kinds are called \"" + kind.name + "\"; give them names");
  } else {
    KindSpec kind;
    kind.skeleton = skeleton ? resolve_skeleton(*skeleton, scene_path) : builtin_skeleton(kDefaultSkeleton).value();
    kind.name = kind.skeleton.name;
    if (!kind.skeleton.chains.empty()) kind.chain = kind.skeleton.chains.front().name;
    characters.kinds.push_back(std::move(kind));
  }
  if (const auto limbs = field.member("limbs")) characters.limbs = read_limbs(*limbs, characters.kinds);

  const auto count = field.member("count");
  const auto list = field.member("list");
  if (count && list) list->fail("give either \"count\" (a layout) or \"list\" (placed characters), not both");
  if (list) {
    if (field.member("layout")) field.required("layout").fail("a list places its characters itself; remove \"layout\"");
    characters.list = read_list(*list, characters.kinds, characters.limbs);
    characters.count = static_cast<int>(characters.list.size());
  } else {
    characters.count = static_cast<int>(field.required("count").as_integer(1, kMaxCharacters, "a positive integer"));
  }
  if (const auto layout = field.member("layout")) characters.layout = read_layout(*layout);
  if (const auto scale = field.member("scale")) characters.scale = read_distribution(*scale, kMinScale, kMaxScale, true);
  if (const auto facing = field.member("facing_deg"))
    characters.facing = facing->as_float_in(-360.0f, 360.0f) * kRadiansPerDegree;
  if (const auto jitter = field.member("facing_jitter_deg"))
    characters.facing_jitter = jitter->as_float_in(0.0f, 180.0f) * kRadiansPerDegree;
  if (const auto palette = field.member("palette"))
    for (const JsonField& tint : palette->elements()) characters.palette.push_back(tint.as_color());
  return characters;
}

}  // namespace crowd::retarget::scene_detail
