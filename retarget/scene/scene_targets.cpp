// A kind's "target", "reach" and "placement" (format: scenes/README.md, characters.kinds[i]):
// the surface the curve is mapped onto, what happens to unreachable targets, and step 5.
#include <cmath>
#include <string>

#include <glm/geometric.hpp>

#include "retarget/scene/input_error.h"
#include "retarget/scene/scene_sections.h"

namespace crowd::retarget::scene_detail {
namespace {

// Directions closer than this (the sine of their angle) define no plane.
constexpr double kParallelSine = 1e-3;

glm::vec3 read_direction(const JsonField& field) {
  const glm::vec3 v = field.as_vec3();
  const double length = glm::length(glm::dvec3(v));
  if (!(length > 1e-6)) field.fail("expected a non-zero direction, got " + field.shown());
  return glm::vec3(glm::dvec3(v) / length);
}

// A direction that, with `other`, spans a plane.
void expect_not_along(const JsonField& field, glm::vec3 direction, glm::vec3 other, const char* other_name) {
  if (glm::length(glm::cross(glm::dvec3(direction), glm::dvec3(other))) < kParallelSine)
    field.fail(std::string("expected a direction not along ") + other_name + ", got " + field.shown());
}

// [a, b] in degrees within [low, high] (each end inclusive or not), a < b; returned in radians.
glm::vec2 read_angle_range(const JsonField& field, float low, float high, bool open_ends) {
  const std::string expected = std::string("expected [from, to] in degrees with ") + number_text(low) +
                               (open_ends ? " < " : " <= ") + "from < to" + (open_ends ? " < " : " <= ") +
                               number_text(high);
  if (!field.value().is_array() || field.value().size() != 2) field.fail(expected + ", got " + field.shown());
  const auto ends = field.elements();
  const float from = ends[0].as_float(), to = ends[1].as_float();
  const bool inside = open_ends ? from > low && to < high : from >= low && to <= high;
  if (!(from < to) || !inside) field.fail(expected + ", got " + field.shown());
  return {from * kRadiansPerDegree, to * kRadiansPerDegree};
}

void read_plane(const JsonField& field, PlanePatch& plane) {
  if (const auto center = field.member("center")) plane.center = center->as_vec3();
  if (const auto normal = field.member("normal")) plane.normal = read_direction(*normal);
  if (const auto up = field.member("up")) {
    plane.up = read_direction(*up);
    expect_not_along(*up, plane.up, plane.normal, "the normal");
  } else if (glm::length(glm::cross(glm::dvec3(plane.up), glm::dvec3(plane.normal))) < kParallelSine) {
    field.required("normal").fail("the normal is along the default up [0, 1, 0]: give \"up\" too");
  }
  if (const auto size = field.member("size")) {
    if (!size->value().is_array() || size->value().size() != 2)
      size->fail("expected [width, height] in metres, got " + size->shown());
    const auto sides = size->elements();
    plane.size = {sides[0].as_positive_float(), sides[1].as_positive_float()};
  }
}

void read_sphere(const JsonField& field, SpherePatch& sphere) {
  if (const auto center = field.member("center")) {
    if (center->value().is_string()) {
      if (center->as_string() != "chain_root") center->fail("expected [x, y, z] or \"chain_root\", got " + center->shown());
      sphere.about_chain_root = true;
    } else {
      sphere.center = center->as_vec3();
    }
  }
  const auto radius = field.member("radius");
  const auto of_reach = field.member("radius_of_reach");
  if (radius && of_reach) of_reach->fail("give either \"radius\" (m) or \"radius_of_reach\", not both");
  if (radius) sphere.radius = radius->as_positive_float();
  if (of_reach) {
    if (!sphere.about_chain_root) of_reach->fail("applies to a sphere about the chain root (\"center\": \"chain_root\")");
    sphere.radius_of_reach = of_reach->as_float_in(0.0f, 1.0f);
    if (!(sphere.radius_of_reach > 0.0f)) of_reach->fail("expected a fraction in (0, 1], got " + of_reach->shown());
  }
  if (!radius && !sphere.about_chain_root) field.fail("missing required field \"radius\" (m)");
  if (const auto pole = field.member("pole")) sphere.pole = read_direction(*pole);
  if (const auto zero = field.member("zero")) {
    sphere.zero = read_direction(*zero);
    expect_not_along(*zero, sphere.zero, sphere.pole, "the pole");
  } else if (glm::length(glm::cross(glm::dvec3(sphere.zero), glm::dvec3(sphere.pole))) < kParallelSine) {
    field.required("pole").fail("the pole is along the default zero [0, 0, 1]: give \"zero\" too");
  }
  if (const auto longitude = field.member("longitude_deg")) sphere.longitude = read_angle_range(*longitude, -180, 180, false);
  if (const auto latitude = field.member("latitude_deg")) sphere.latitude = read_angle_range(*latitude, -90, 90, true);
}

// A name for one of the shared parsers' enums, its message under the field's position.
template <typename Parse>
auto read_named(const JsonField& field, Parse parse) {
  try {
    return parse(field.as_string(), "value");
  } catch (const InputError& e) {
    field.fail(std::string(e.what()).substr(std::string_view("value: ").size()));
  }
}

}  // namespace

// The "target" value alone: a name or an object. Sets spec.reach to Fit for "fit-reach".
void read_target_value(const JsonField& target, TargetSpec& spec) {
  if (target.value().is_string()) {
    const std::string name = target.as_string();
    if (name == "fit-reach") spec.reach = ReachMode::Fit;
    else if (name != "scaled")
      target.fail("expected \"scaled\", \"fit-reach\" or an object with \"kind\": \"scaled\", \"plane\" or "
                  "\"sphere\", got " + target.shown());
    return;
  }
  target.expect_object({"kind", "frame", "cells", "center", "normal", "up", "size", "radius", "radius_of_reach", "pole",
                        "zero", "longitude_deg", "latitude_deg", "fit_margin"});
  const JsonField kind = target.required("kind");
  const std::string name = kind.as_string();
  if (name == "scaled") spec.kind = TargetKind::Scaled;
  else if (name == "plane") spec.kind = TargetKind::Plane;
  else if (name == "sphere") spec.kind = TargetKind::Sphere;
  else kind.fail("expected \"scaled\", \"plane\" or \"sphere\", got " + kind.shown());
  const auto only_for = [&](std::string_view key, TargetKind allowed) {
    const auto member = target.member(key);
    if (member && spec.kind != allowed) member->fail("does not apply to a target of kind \"" + name + "\"");
  };
  for (const auto key : {"normal", "up", "size"}) only_for(key, TargetKind::Plane);
  for (const auto key : {"radius", "radius_of_reach", "pole", "zero", "longitude_deg", "latitude_deg"})
    only_for(key, TargetKind::Sphere);
  if (spec.kind == TargetKind::Scaled) {
    if (const auto center = target.member("center")) center->fail("a scaled target is the source surface itself; it has no centre");
    if (const auto frame = target.member("frame")) frame->fail("a scaled target is in the chain's own frame; \"frame\" is for patches");
  }
  if (const auto frame = target.member("frame")) {
    const std::string frame_name = frame->as_string();
    if (frame_name == "character") spec.frame = TargetFrame::Character;
    else if (frame_name == "world") spec.frame = TargetFrame::World;
    else frame->fail("expected \"character\" or \"world\", got " + frame->shown());
  }
  if (spec.kind == TargetKind::Plane) read_plane(target, spec.plane);
  if (spec.kind == TargetKind::Sphere) read_sphere(target, spec.sphere);
  if (spec.sphere.about_chain_root && spec.frame == TargetFrame::World)
    target.required("center").fail("\"chain_root\" is each character's own: not with \"frame\": \"world\"");
  if (const auto cells = target.member("cells")) {
    if (!cells->value().is_array() || cells->value().size() != 2) cells->fail("expected [rows, columns], got " + cells->shown());
    const auto counts = cells->elements();
    const std::string expected = "a cell count in [1, " + std::to_string(kMaxGridCells) + "]";
    spec.rows = static_cast<int>(counts[0].as_integer(1, kMaxGridCells, expected));
    spec.columns = static_cast<int>(counts[1].as_integer(1, kMaxGridCells, expected));
  }
  if (const auto margin = target.member("fit_margin")) spec.fit_margin = margin->as_float_in(0.0f, 0.45f);
}

TargetSpec read_target(const JsonField& kind_field) {
  TargetSpec spec;
  const auto target = kind_field.member("target");
  if (target) read_target_value(*target, spec);
  if (const auto reach = kind_field.member("reach")) {
    const ReachMode mode = read_named(*reach, parse_reach_mode);
    if (target && target->value().is_string() && target->as_string() == "fit-reach" && mode != ReachMode::Fit)
      reach->fail("the target \"fit-reach\" fits the reach; leave \"reach\" out or make it \"fit\"");
    spec.reach = mode;
  }
  if (const auto placement = kind_field.member("placement")) {
    if (spec.kind != TargetKind::Scaled)
      placement->fail("places the start of a scaled target; a plane or sphere patch is placed by its own fields");
    spec.placement = read_named(*placement, parse_start_placement);
  }
  if (target && target->value().is_object() && target->member("fit_margin") && spec.reach != ReachMode::Fit)
    target->required("fit_margin").fail("applies with \"reach\": \"fit\" only");
  return spec;
}

}  // namespace crowd::retarget::scene_detail

namespace crowd::retarget {

TargetSpec parse_target_spec(std::string_view text, const std::string& source) {
  // A name ("scaled", "fit-reach"), or the object a kind's "target" takes, read as a document of
  // its own so that messages point into the text as given.
  TargetSpec spec;
  if (!text.empty() && text.front() != '{') {
    std::string quoted(1, '"');
    quoted.append(text);
    quoted.push_back('"');
    const JsonSource json(quoted, source);
    scene_detail::read_target_value(JsonField(json, json.root(), JsonPath()), spec);
    return spec;
  }
  const JsonSource json(text, source);
  scene_detail::read_target_value(JsonField(json, json.root(), JsonPath()), spec);
  return spec;
}

}  // namespace crowd::retarget
