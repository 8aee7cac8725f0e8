// The VectorCurve file (format in docs/vector_curve.md): written by hand so that every float is
// printed exactly (retarget/scene/float_text.h) and one vertex sits on each line, read strictly through
// JsonSource so that every complaint names the file, line, column and field.
#include <cmath>
#include <cstdint>
#include <initializer_list>
#include <limits>
#include <span>
#include <string>
#include <vector>

#include <glm/geometric.hpp>
#include <nlohmann/json.hpp>

#include "retarget/scene/float_text.h"
#include "retarget/scene/input_error.h"
#include "retarget/scene/json_source.h"
#include "retarget/scene/text_file.h"
#include "retarget/method/vector_curve.h"

namespace crowd::retarget {
namespace {

constexpr std::int64_t kMaxGridCells = 4096;  // per side; far beyond any useful mesh of one curve
// Axes are stored as floats; a unit vector rounded to float is within ~1e-7 of unit length.
constexpr float kAxisTolerance = 1e-4f;

// --- writing ------------------------------------------------------------------------------------

std::string text(float value) { return float_text(value); }
std::string text(int value) { return std::to_string(value); }
std::string text(bool value) { return value ? "true" : "false"; }
std::string text(const std::string& value) { return nlohmann::json(value).dump(); }
// (Strings are built by appending: g++ 12 misreads `"literal" + std::string` under -Wrestrict.)
std::string text(std::span<const float> values) {
  std::string out = "[";
  for (const float value : values) {
    if (out.size() > 1) out += ", ";
    out += text(value);
  }
  out += ']';
  return out;
}
std::string text(glm::vec3 v) {
  const float values[] = {v.x, v.y, v.z};
  return text(std::span<const float>(values));
}
std::string text(const std::vector<float>& values) { return text(std::span<const float>(values)); }

std::string object(std::initializer_list<std::pair<const char*, std::string>> members) {
  std::string out = "{";
  for (const auto& [name, value] : members) {
    if (out.size() > 1) out += ", ";
    out += '"';
    out += name;
    out += "\": ";
    out += value;
  }
  out += '}';
  return out;
}

// --- reading ------------------------------------------------------------------------------------

std::string read_name(const JsonField& field, std::initializer_list<std::string_view> allowed) {
  const std::string name = field.as_string();
  std::string listed;
  for (const std::string_view option : allowed) {
    if (name == option) return name;
    if (!listed.empty()) listed += ", ";
    listed += '"';
    listed += option;
    listed += '"';
  }
  field.fail("expected one of " + listed + ", got " + field.shown());
}

glm::vec3 read_unit_vector(const JsonField& field) {
  const glm::vec3 v = field.as_vec3();
  if (std::abs(glm::length(v) - 1.0f) > kAxisTolerance) field.fail("expected a unit vector, got " + field.shown());
  return v;
}

MotionSurface read_surface(const JsonField& field) {
  field.expect_object({"kind", "origin", "center", "radius", "u_axis", "v_axis", "fit_residual"});
  MotionSurface surface;
  const JsonField kind = field.required("kind");
  surface.kind = read_name(kind, {to_string(SurfaceKind::Plane), to_string(SurfaceKind::Sphere)}) ==
                         to_string(SurfaceKind::Plane)
                     ? SurfaceKind::Plane
                     : SurfaceKind::Sphere;
  if (const auto origin = field.member("origin")) surface.origin = origin->as_vec3();
  if (const auto center = field.member("center")) surface.center = center->as_vec3();
  if (const auto radius = field.member("radius")) surface.radius = radius->as_non_negative_float();
  if (surface.kind == SurfaceKind::Sphere && !(surface.radius > 0.0f))
    field.fail("radius: expected a sphere's radius > 0, got " + text(surface.radius));
  if (const auto u = field.member("u_axis")) surface.u_axis = read_unit_vector(*u);
  if (const auto v = field.member("v_axis")) surface.v_axis = read_unit_vector(*v);
  if (std::abs(glm::dot(surface.u_axis, surface.v_axis)) > kAxisTolerance)
    field.fail("expected u_axis perpendicular to v_axis, got u·v = " + text(glm::dot(surface.u_axis, surface.v_axis)));
  if (const auto residual = field.member("fit_residual")) surface.fit_residual = residual->as_non_negative_float();
  return surface;
}

SourceGrid read_grid(const JsonField& field) {
  field.expect_object({"rows", "columns", "u0", "u1", "v0", "v1"});
  SourceGrid grid;
  if (const auto rows = field.member("rows"))
    grid.rows = static_cast<int>(rows->as_integer(1, kMaxGridCells, "a positive integer"));
  if (const auto columns = field.member("columns"))
    grid.columns = static_cast<int>(columns->as_integer(1, kMaxGridCells, "a positive integer"));
  if (const auto u0 = field.member("u0")) grid.u0 = u0->as_float();
  if (const auto u1 = field.member("u1")) grid.u1 = u1->as_float();
  if (const auto v0 = field.member("v0")) grid.v0 = v0->as_float();
  if (const auto v1 = field.member("v1")) grid.v1 = v1->as_float();
  if (!(grid.u0 < grid.u1)) field.fail("expected u0 < u1, got u0 " + text(grid.u0) + " and u1 " + text(grid.u1));
  if (!(grid.v0 < grid.v1)) field.fail("expected v0 < v1, got v0 " + text(grid.v0) + " and v1 " + text(grid.v1));
  return grid;
}

StandardModel read_model(const JsonField& field) {
  field.expect_object({"skeleton", "chain", "bone_lengths"});
  StandardModel model;
  if (const auto skeleton = field.member("skeleton")) model.skeleton = skeleton->as_string();
  if (const auto chain = field.member("chain")) model.chain = chain->as_string();
  if (const auto lengths = field.member("bone_lengths"))
    for (const JsonField& length : lengths->elements()) model.bone_lengths.push_back(length.as_positive_float());
  return model;
}

VectorizeParameters read_parameters(const JsonField& field) {
  field.expect_object(
      {"cusp_method", "k", "threshold", "fit_method", "distance", "start", "measure", "tangent_window"});
  VectorizeParameters parameters;
  constexpr std::int64_t kMaxInt = std::numeric_limits<int>::max();
  if (const auto f = field.member("cusp_method")) parameters.cusp_method = read_name(*f, {"paper", "teh-chin"});
  if (const auto f = field.member("k")) parameters.k = static_cast<int>(f->as_integer(0, kMaxInt, "an integer >= 0"));
  if (const auto f = field.member("threshold")) parameters.threshold = f->as_non_negative_float();
  if (const auto f = field.member("fit_method")) parameters.fit_method = read_name(*f, {"tangent", "least-squares"});
  if (const auto f = field.member("distance")) parameters.distance = f->as_non_negative_float();
  if (const auto f = field.member("start")) parameters.start = read_name(*f, {"smallest-x", "curve-order"});
  if (const auto f = field.member("measure"))
    parameters.measure = read_name(*f, {"k-cosine", "k-curvature", "1-curvature"});
  if (const auto f = field.member("tangent_window"))
    parameters.tangent_window = static_cast<int>(f->as_integer(1, kMaxInt, "a positive integer"));
  return parameters;
}

std::vector<CurveVertex> read_vertices(const JsonField& field, int dimension) {
  const std::vector<JsonField> elements = field.elements();
  if (elements.size() < 2)
    field.fail("expected at least 2 vertices, got " + std::to_string(elements.size()));
  std::vector<CurveVertex> vertices;
  vertices.reserve(elements.size());
  for (const JsonField& element : elements) {
    element.expect_object({"position", "time", "cusp", "source_index"});
    CurveVertex vertex;
    const JsonField position = element.required("position");
    vertex.position = position.as_vec3();
    if (dimension == 2 && vertex.position.z != 0.0f)
      position.fail("expected z = 0 in a 2D curve, got " + position.shown());
    const JsonField time = element.required("time");
    vertex.time = time.as_float();
    if (!vertices.empty() && !(vertex.time > vertices.back().time))
      time.fail("expected a time later than the previous vertex's " + text(vertices.back().time) +
                " s (times strictly increase), got " + time.shown());
    if (const auto cusp = element.member("cusp")) vertex.cusp = cusp->as_bool();
    if (const auto source = element.member("source_index"))
      vertex.source_index =
          static_cast<int>(source->as_integer(-1, std::numeric_limits<int>::max(), "a sample index >= 0, or -1"));
    vertices.push_back(vertex);
  }
  return vertices;
}

}  // namespace

float VectorCurve::duration() const {
  if (vertices.empty()) return 0.0f;
  return closed ? period : vertices.back().time - vertices.front().time;
}

std::string write_vector_curve_json(const VectorCurve& curve) {
  std::string out = "{\n";
  const auto line = [&](const char* name, const std::string& value) {
    out += "  \"";
    out += name;
    out += "\": ";
    out += value;
    out += ",\n";
  };
  line("version", text(VectorCurve::kVersion));
  line("dimension", text(curve.dimension));
  line("closed", text(curve.closed));
  line("start", text(curve.start));
  line("end", text(curve.end));
  if (curve.closed) line("period", text(curve.period));
  line("model", object({{"skeleton", text(curve.model.skeleton)},
                        {"chain", text(curve.model.chain)},
                        {"bone_lengths", text(curve.model.bone_lengths)}}));
  const VectorizeParameters& p = curve.parameters;
  line("parameters", object({{"cusp_method", text(p.cusp_method)},
                             {"k", text(p.k)},
                             {"threshold", text(p.threshold)},
                             {"fit_method", text(p.fit_method)},
                             {"distance", text(p.distance)},
                             {"start", text(p.start)},
                             {"measure", text(p.measure)},
                             {"tangent_window", text(p.tangent_window)}}));
  const MotionSurface& s = curve.surface;
  line("surface", object({{"kind", text(to_string(s.kind))},
                          {"origin", text(s.origin)},
                          {"center", text(s.center)},
                          {"radius", text(s.radius)},
                          {"u_axis", text(s.u_axis)},
                          {"v_axis", text(s.v_axis)},
                          {"fit_residual", text(s.fit_residual)}}));
  const SourceGrid& g = curve.grid;
  line("grid", object({{"rows", text(g.rows)},
                       {"columns", text(g.columns)},
                       {"u0", text(g.u0)},
                       {"u1", text(g.u1)},
                       {"v0", text(g.v0)},
                       {"v1", text(g.v1)}}));
  out += "  \"vertices\": [";
  for (std::size_t v = 0; v < curve.vertices.size(); ++v) {
    const CurveVertex& vertex = curve.vertices[v];
    out += v == 0 ? "\n    " : ",\n    ";
    out += object({{"position", text(vertex.position)},
                                                      {"time", text(vertex.time)},
                                                      {"cusp", text(vertex.cusp)},
                                                      {"source_index", text(vertex.source_index)}});
  }
  out += "\n  ]\n}\n";
  // A file that would not read back is refused here, before anyone writes it: reading it is the
  // one complete statement of what is valid.
  (void)parse_vector_curve_json(out, "vector curve to write");
  return out;
}

VectorCurve parse_vector_curve_json(std::string_view json_text, const std::string& source) {
  const JsonSource document(json_text, source);
  const JsonField root(document, document.root(), JsonPath());
  if (!root.value().is_object()) root.fail("expected a VectorCurve object, got " + root.shown());
  // The version first: a newer file should say so rather than trip over a field it added.
  const JsonField version = root.required("version");
  if (version.as_integer(1, std::numeric_limits<std::int64_t>::max(), "a positive integer") != VectorCurve::kVersion)
    version.fail("unsupported version " + version.shown() + "; this build reads version " +
                 std::to_string(VectorCurve::kVersion));
  root.expect_object({"version", "dimension", "closed", "start", "end", "period", "model", "parameters", "surface",
                      "grid", "vertices"});

  VectorCurve curve;
  curve.dimension = static_cast<int>(root.required("dimension").as_integer(2, 3, "2 or 3"));
  curve.closed = root.required("closed").as_bool();
  if (const auto model = root.member("model")) curve.model = read_model(*model);
  if (const auto parameters = root.member("parameters")) curve.parameters = read_parameters(*parameters);
  if (const auto surface = root.member("surface")) curve.surface = read_surface(*surface);
  if (const auto grid = root.member("grid")) curve.grid = read_grid(*grid);
  curve.vertices = read_vertices(root.required("vertices"), curve.dimension);

  const int last = static_cast<int>(curve.vertices.size()) - 1;
  const JsonField start = root.required("start");
  curve.start = static_cast<int>(start.as_integer(0, last, "a vertex index >= 0"));
  if (curve.start != 0)
    start.fail("expected 0: vertices are stored in playback order from the start, got " + start.shown());
  const JsonField end = root.required("end");
  curve.end = static_cast<int>(end.as_integer(0, last, "a vertex index >= 0"));
  if (curve.end != last)
    end.fail("expected " + std::to_string(last) + ", the last vertex in playback order, got " + end.shown());

  const auto period = root.member("period");
  if (curve.closed) {
    if (!period) root.fail("missing required field \"period\" (a closed curve's loop time in seconds)");
    curve.period = period->as_positive_float();
    const float span = curve.vertices.back().time - curve.vertices.front().time;
    if (!(curve.period > span))
      period->fail("expected a loop time longer than the vertices' span of " + text(span) +
                   " s (the wrap segment back to the start takes the rest), got " + period->shown());
  } else if (period) {
    period->fail("only a closed curve has a period; this curve is open");
  }
  return curve;
}

VectorCurve load_vector_curve(const std::filesystem::path& path) {
  return parse_vector_curve_json(read_text_file(path, "vector curve file"), path.string());
}

}  // namespace crowd::retarget
