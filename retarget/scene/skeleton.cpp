#include "retarget/scene/skeleton.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <sstream>
#include <unordered_map>

#include <glm/geometric.hpp>

#include "retarget/ik/direction_math.h"
#include "retarget/scene/input_error.h"
#include "retarget/scene/json_source.h"
#include "scenes/embedded.h"

namespace crowd::retarget {
namespace {

constexpr std::string_view kBuiltinPrefix = "skeletons/";
constexpr std::string_view kBuiltinSuffix = ".json";

// Joint spheres are drawn 25% wider than the widest bone meeting there so that a joint reads as
// a knuckle, but a wide bone (torso, head) would then grow a knot that swallows its neighbours;
// past 6 cm of bone radius the extra width stops growing.
constexpr float kSphereGrowth = 1.25f;
constexpr float kMaxSphereExtra = 0.015f;

constexpr float kRadiansPerDegree = 3.14159265358979f / 180.0f;

// A hinge axis may be this far (degrees) from perpendicular to its bone, so that axes written
// with rounded numbers are accepted; it is then made exactly perpendicular. Further off, the
// file is more likely wrong than rounded.
constexpr float kHingeAxisSlackDeg = 10.0f;

// make_tentacle: link length, the linear taper of the bone radii, the swing limit.
constexpr float kTentacleLink = 0.2f;
constexpr float kTentacleBaseRadius = 0.074f;
constexpr float kTentacleTipRadius = 0.025f;
constexpr float kTentacleConeDeg = 35.0f;
constexpr int kTentacleMinLinks = 2;
constexpr int kTentacleMaxLinks = 16;

std::string in_quotes(const std::string& name) { return "\"" + name + "\""; }

std::string degrees_text(float degrees) {
  std::ostringstream out;
  out << std::fixed << std::setprecision(1) << degrees;
  return out.str();
}

// The parent of joint `index`, whose "parent" field is `field`; `earlier` holds the joints
// before it and `index_of` their indices by name.
int resolve_parent(const JsonField& field, std::size_t index, const std::string& joint_name,
                   const std::vector<Joint>& earlier, const std::unordered_map<std::string, int>& index_of,
                   const std::vector<JsonField>& elements) {
  if (field.value().is_null()) {
    if (index == 0) return -1;
    field.fail("a second root (null parent); joint \"" + earlier.front().name +
               "\" is already the root, and a skeleton has exactly one");
  }
  const std::string parent = field.as_string();
  if (const auto it = index_of.find(parent); it != index_of.end()) return it->second;
  if (parent == joint_name) field.fail("joint \"" + joint_name + "\" cannot be its own parent");
  for (std::size_t later = index + 1; later < elements.size(); ++later) {
    const auto name = elements[later].value().find("name");
    if (name != elements[later].value().end() && *name == parent)
      field.fail("parent \"" + parent + "\" is defined after its child \"" + joint_name + "\" (at joints[" +
                 std::to_string(later) + "]); every parent must precede its children");
  }
  field.fail("unknown joint \"" + parent + "\"");
}

// A direction given in a file: any non-zero length, normalised.
glm::vec3 read_direction(const JsonField& field) {
  const glm::vec3 v = field.as_vec3();
  if (!(glm::length(v) > 1e-6f)) field.fail("expected a non-zero direction, got " + field.shown());
  return glm::normalize(v);
}

// The joint named by `field` (a string); an unknown name is an error.
int read_joint_reference(const JsonField& field, const Skeleton& skeleton) {
  const std::string name = field.as_string();
  const int index = skeleton.find(name);
  if (index < 0) field.fail("unknown joint " + in_quotes(name));
  return index;
}

Chain read_chain(const JsonField& field, const Skeleton& skeleton) {
  field.expect_object({"name", "joints", "pole"});
  Chain chain;
  const JsonField name = field.required("name");
  chain.name = name.as_string();
  if (chain.name.empty()) name.fail("expected a non-empty chain name");
  for (std::size_t i = 0; i < skeleton.chains.size(); ++i)
    if (skeleton.chains[i].name == chain.name)
      name.fail("duplicate chain name " + in_quotes(chain.name) + " (first at chains[" + std::to_string(i) +
                "])");

  const JsonField joints_field = field.required("joints");
  for (const JsonField& element : joints_field.elements()) {
    const int joint = read_joint_reference(element, skeleton);
    if (!chain.joints.empty() && skeleton.joints[joint].parent != chain.joints.back()) {
      const int parent = skeleton.joints[joint].parent;
      element.fail(in_quotes(skeleton.joints[joint].name) + " is not a child of " +
                   in_quotes(skeleton.joints[chain.joints.back()].name) + " (" +
                   (parent < 0 ? std::string("it is the root")
                               : "its parent is " + in_quotes(skeleton.joints[parent].name)) +
                   "); each joint of a chain must be the child of the one before it");
    }
    chain.joints.push_back(joint);
  }
  if (chain.joints.size() < 2)
    joints_field.fail("expected at least 2 joints (a chain has at least one bone), got " +
                      std::to_string(chain.joints.size()));
  if (const auto pole = field.member("pole")) chain.pole = read_direction(*pole);
  return chain;
}

// The only child of `joint`, the far end of the bone its limit bounds; `field` names the joint
// in the limit entry.
int limited_child(const JsonField& field, const Skeleton& skeleton, int joint) {
  std::string children;
  int count = 0;
  int child = -1;
  for (std::size_t i = 0; i < skeleton.joints.size(); ++i) {
    if (skeleton.joints[i].parent != joint) continue;
    children += (count++ == 0 ? "" : ", ") + in_quotes(skeleton.joints[i].name);
    child = static_cast<int>(i);
  }
  const std::string& name = skeleton.joints[joint].name;
  if (count == 0)
    field.fail("joint " + in_quotes(name) +
               " has no child, so no bone to limit (a limit bounds the bone from its "
               "joint to the joint's only child)");
  if (count > 1)
    field.fail("joint " + in_quotes(name) + " has " + std::to_string(count) + " children (" + children +
               "); a limit bounds the bone to a joint's only child");
  if (!(glm::length(skeleton.joints[child].rest_offset) > kMinDirectionLength))
    field.fail("the bone from " + in_quotes(name) + " to " + in_quotes(skeleton.joints[child].name) +
               " has zero length, so no direction to limit");
  return child;
}

// One entry of "limits" (entry number `entry`); `entry_of[j]` is the entry that limited joint j
// already, or -1.
void read_limit(const JsonField& field, std::size_t entry, std::vector<int>& entry_of, Skeleton& skeleton) {
  // The kind decides which fields belong, so it is read before the others are checked.
  if (!field.value().is_object()) field.fail("expected an object, got " + field.shown());
  const JsonField kind = field.required("kind");
  const std::string kind_name = kind.as_string();
  JointLimit limit;
  if (kind_name == "hinge") {
    field.expect_object({"joint", "kind", "axis", "min_deg", "max_deg"});
    limit.kind = LimitKind::Hinge;
  } else if (kind_name == "cone") {
    field.expect_object({"joint", "kind", "axis", "max_deg"});
    limit.kind = LimitKind::Cone;
  } else {
    kind.fail("expected \"hinge\" or \"cone\", got " + kind.shown());
  }

  const JsonField joint_field = field.required("joint");
  const int joint = read_joint_reference(joint_field, skeleton);
  if (entry_of[joint] >= 0)
    joint_field.fail("a second limit for joint " + in_quotes(skeleton.joints[joint].name) +
                     " (first at limits[" + std::to_string(entry_of[joint]) + "])");
  entry_of[joint] = static_cast<int>(entry);
  const int child = limited_child(joint_field, skeleton, joint);
  const glm::vec3 bone = glm::normalize(skeleton.joints[child].rest_offset);

  if (limit.kind == LimitKind::Hinge) {
    const JsonField axis_field = field.required("axis");
    const glm::vec3 axis = read_direction(axis_field);
    const float to_bone_deg = angle_between(axis, bone) / kRadiansPerDegree;
    if (std::fabs(to_bone_deg - 90.0f) > kHingeAxisSlackDeg)
      axis_field.fail("expected an axis perpendicular to the bone to " +
                      in_quotes(skeleton.joints[child].name) + " (within " +
                      degrees_text(kHingeAxisSlackDeg) + " degrees), got one at " +
                      degrees_text(to_bone_deg) + " degrees to it");
    limit.axis = glm::normalize(axis - bone * glm::dot(axis, bone));
    const JsonField min_field = field.required("min_deg");
    const JsonField max_field = field.required("max_deg");
    const float min_deg = min_field.as_float_in(-180.0f, 180.0f);
    const float max_deg = max_field.as_float_in(-180.0f, 180.0f);
    if (max_deg < min_deg)
      max_field.fail("expected at least min_deg (" + min_field.shown() + "), got " + max_field.shown());
    limit.min_angle = min_deg * kRadiansPerDegree;
    limit.max_angle = max_deg * kRadiansPerDegree;
  } else {
    const auto axis_field = field.member("axis");
    limit.axis = axis_field ? read_direction(*axis_field) : bone;
    limit.max_angle = field.required("max_deg").as_float_in(0.0f, 180.0f) * kRadiansPerDegree;
  }
  skeleton.joints[joint].limit = limit;
}

}  // namespace

int Skeleton::find(std::string_view joint_name) const {
  for (std::size_t i = 0; i < joints.size(); ++i)
    if (joints[i].name == joint_name) return static_cast<int>(i);
  return -1;
}

const Chain* Skeleton::find_chain(std::string_view chain_name) const {
  for (const Chain& chain : chains)
    if (chain.name == chain_name) return &chain;
  return nullptr;
}

std::vector<glm::vec3> Skeleton::rest_positions() const { return rest_positions(Proportions{}); }

std::vector<glm::vec3> Skeleton::rest_positions(const Proportions& proportions) const {
  std::vector<glm::vec3> positions = rest_offsets(proportions);
  for (std::size_t i = 0; i < joints.size(); ++i)
    if (joints[i].parent >= 0) positions[i] += positions[joints[i].parent];
  return positions;
}

std::vector<glm::vec3> Skeleton::rest_offsets(const Proportions& proportions) const {
  check_proportions(proportions);
  std::vector<glm::vec3> offsets(joints.size());
  for (std::size_t i = 0; i < joints.size(); ++i)
    offsets[i] = proportions.bone_scale.empty() ? joints[i].rest_offset
                                                : joints[i].rest_offset * proportions.bone_scale[i];
  return offsets;
}

std::vector<float> Skeleton::chain_bone_lengths(const Chain& chain, const Proportions& proportions) const {
  check_proportions(proportions);
  std::vector<float> lengths;
  lengths.reserve(chain.joints.size() > 0 ? chain.joints.size() - 1 : 0);
  for (std::size_t i = 1; i < chain.joints.size(); ++i) {
    const auto joint = static_cast<std::size_t>(chain.joints.at(i));
    const float scale = proportions.bone_scale.empty() ? 1.0f : proportions.bone_scale[joint];
    lengths.push_back(glm::length(joints.at(joint).rest_offset) * scale);
  }
  return lengths;
}

void Skeleton::check_proportions(const Proportions& proportions) const {
  const std::vector<float>& scale = proportions.bone_scale;
  if (!scale.empty() && scale.size() != joints.size())
    throw InputError("proportions of skeleton " + in_quotes(name) + ": expected " +
                     std::to_string(joints.size()) + " bone scales (one per joint), got " +
                     std::to_string(scale.size()));
  for (std::size_t i = 0; i < scale.size(); ++i)
    if (!(std::isfinite(scale[i]) && scale[i] > 0.0f))
      throw InputError("proportions of skeleton " + in_quotes(name) + ": bone_scale[" + std::to_string(i) +
                       "] (" + in_quotes(joints[i].name) + "): expected a positive finite number, got " +
                       std::to_string(scale[i]));
}

float Skeleton::joint_sphere_radius(int joint) const {
  if (const auto radius = joints.at(joint).sphere_radius) return *radius;
  float widest = joints.at(joint).radius;
  for (const Joint& child : joints)
    if (child.parent == joint) widest = std::max(widest, child.radius);
  return std::min(widest * kSphereGrowth, widest + kMaxSphereExtra);
}

Proportions uniform_proportions(const Skeleton& skeleton, float scale) {
  Proportions proportions{std::vector<float>(skeleton.joints.size(), scale)};
  skeleton.check_proportions(proportions);
  return proportions;
}

Skeleton parse_skeleton(std::string_view json_text, const std::string& source) {
  const JsonSource document(json_text, source);
  const JsonField root(document, document.root(), JsonPath());
  root.expect_object({"name", "joints", "chains", "limits"});

  Skeleton skeleton;
  const auto name = root.member("name");
  skeleton.name = name ? name->as_string() : std::filesystem::path(source).stem().string();

  const JsonField joints_field = root.required("joints");
  const std::vector<JsonField> joints = joints_field.elements();
  if (joints.empty()) joints_field.fail("expected at least one joint, got an empty list");

  // Checks run in document order so the first error reported is the first one in the file
  // (joints come before the chains and limits that refer to them).
  std::unordered_map<std::string, int> index_of;
  for (std::size_t i = 0; i < joints.size(); ++i) {
    const JsonField& element = joints[i];
    element.expect_object({"name", "parent", "offset", "radius", "color"});
    Joint joint;
    const JsonField joint_name = element.required("name");
    joint.name = joint_name.as_string();
    if (joint.name.empty()) joint_name.fail("expected a non-empty joint name");
    if (const auto it = index_of.find(joint.name); it != index_of.end())
      joint_name.fail("duplicate joint name \"" + joint.name + "\" (first at joints[" +
                      std::to_string(it->second) + "])");
    joint.parent =
        resolve_parent(element.required("parent"), i, joint.name, skeleton.joints, index_of, joints);
    joint.rest_offset = element.required("offset").as_vec3();
    if (const auto radius = element.member("radius")) joint.radius = radius->as_positive_float();
    if (const auto color = element.member("color")) joint.color = color->as_color();
    index_of.emplace(joint.name, static_cast<int>(i));
    skeleton.joints.push_back(std::move(joint));
  }

  read_chains_and_limits(root, skeleton);
  return skeleton;
}

void read_chains_and_limits(const JsonField& object, Skeleton& skeleton) {
  if (const auto chains = object.member("chains"))
    for (const JsonField& element : chains->elements())
      skeleton.chains.push_back(read_chain(element, skeleton));

  if (const auto limits = object.member("limits")) {
    std::vector<int> entry_of(skeleton.joints.size(), -1);
    const std::vector<JsonField> entries = limits->elements();
    for (std::size_t i = 0; i < entries.size(); ++i) read_limit(entries[i], i, entry_of, skeleton);
  }
}

std::optional<Skeleton> builtin_skeleton(std::string_view name) {
  const std::string key = std::string(kBuiltinPrefix) + std::string(name) + std::string(kBuiltinSuffix);
  const auto text = crowd::scenes::embedded::find_text(key);
  if (!text) return std::nullopt;
  return parse_skeleton(*text, "builtin:" + key);
}

std::vector<std::string> builtin_skeleton_names() {
  std::vector<std::string> names;
  for (const std::string_view key : crowd::scenes::embedded::names()) {
    if (key.size() > kBuiltinPrefix.size() + kBuiltinSuffix.size() && key.starts_with(kBuiltinPrefix) &&
        key.ends_with(kBuiltinSuffix))
      names.emplace_back(
          key.substr(kBuiltinPrefix.size(), key.size() - kBuiltinPrefix.size() - kBuiltinSuffix.size()));
  }
  std::sort(names.begin(), names.end());
  return names;
}

Skeleton make_tentacle(int links) {
  if (links < kTentacleMinLinks || links > kTentacleMaxLinks)
    throw InputError("tentacle links: expected an integer in [" + std::to_string(kTentacleMinLinks) + ", " +
                     std::to_string(kTentacleMaxLinks) + "], got " + std::to_string(links));
  Skeleton skeleton;
  skeleton.name = "tentacle";
  Chain chain;
  chain.name = "tentacle";
  for (int i = 0; i <= links; ++i) {
    Joint joint;
    joint.name = i == 0 ? "base" : i == links ? "tip" : "j";
    if (i > 0 && i < links) joint.name += std::to_string(i);
    joint.parent = i - 1;
    joint.rest_offset = i == 0 ? glm::vec3(0.0f) : glm::vec3(0.0f, kTentacleLink, 0.0f);
    // Bone i (ending at joint i) tapers from the base radius (bone 1) to the tip radius (bone
    // `links`); the root's sphere takes the base radius.
    const float along = i <= 1 ? 0.0f : static_cast<float>(i - 1) / static_cast<float>(links - 1);
    joint.radius = kTentacleBaseRadius + (kTentacleTipRadius - kTentacleBaseRadius) * along;
    if (i < links)
      joint.limit = JointLimit{LimitKind::Cone, glm::vec3(0.0f, 1.0f, 0.0f), 0.0f,
                               kTentacleConeDeg * kRadiansPerDegree};
    skeleton.joints.push_back(std::move(joint));
    chain.joints.push_back(i);
  }
  skeleton.chains.push_back(std::move(chain));
  return skeleton;
}

}  // namespace crowd::retarget
