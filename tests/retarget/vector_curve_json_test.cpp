#include "retarget/method/vector_curve.h"

#include <bit>
#include <charconv>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <random>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "retarget/scene/float_text.h"
#include "retarget/scene/input_error.h"
#include "retarget/method/vectorize.h"
#include "retarget/scene/physical_limits.h"
#include "tests/retarget/curve_shapes.h"
#include "tests/support/scratch_folder.h"

namespace crowd::retarget {
namespace {

using ::testing::HasSubstr;
using ::testing::StartsWith;
using ::testing::ThrowsMessage;

std::uint32_t bits(float value) { return std::bit_cast<std::uint32_t>(value); }

float random_float(std::mt19937& random) {
  for (;;) {
    // Any bit pattern (denormals too) that an input may hold: finite and within kMaxMagnitude.
    const float value = std::bit_cast<float>(static_cast<std::uint32_t>(random()));
    if (std::isfinite(value) && std::abs(value) <= kMaxMagnitude) return value;
  }
}

glm::vec3 random_unit(std::mt19937& random) {
  std::normal_distribution<float> normal;
  return glm::normalize(glm::vec3(normal(random), normal(random), normal(random)));
}

// A valid VectorCurve whose every float is random (any magnitude where the format allows it).
VectorCurve random_curve(std::mt19937& random, int dimension, bool closed) {
  VectorCurve curve;
  curve.dimension = dimension;
  curve.closed = closed;
  const int count = 2 + static_cast<int>(random() % 40);
  float time = random_float(random) * 1e-30f;
  for (int v = 0; v < count; ++v) {
    CurveVertex vertex;
    vertex.position = {random_float(random), random_float(random), dimension == 3 ? random_float(random) : 0.0f};
    time = std::nextafter(time, INFINITY) + static_cast<float>(random() % 1000) * 1e-3f;
    vertex.time = time;
    vertex.cusp = random() % 2 == 0;
    vertex.source_index = static_cast<int>(random() % 1000) - 1;
    curve.vertices.push_back(vertex);
  }
  curve.vertices.front().position.x = -0.0f;
  curve.start = 0;
  curve.end = count - 1;
  if (closed) curve.period = std::nextafter(curve.vertices.back().time - curve.vertices.front().time, INFINITY) * 1.5f;
  curve.surface.kind = random() % 2 == 0 ? SurfaceKind::Plane : SurfaceKind::Sphere;
  curve.surface.origin = {random_float(random), random_float(random), random_float(random)};
  curve.surface.center = {random_float(random), random_float(random), random_float(random)};
  curve.surface.radius = std::abs(random_float(random)) + 1e-3f;
  curve.surface.u_axis = random_unit(random);
  curve.surface.v_axis = glm::normalize(glm::cross(curve.surface.u_axis, random_unit(random)));
  curve.surface.fit_residual = std::abs(random_float(random));
  curve.grid = {static_cast<int>(1 + random() % 64), static_cast<int>(1 + random() % 64), -std::abs(random_float(random)),
                std::abs(random_float(random)) + 1.0f, -1.0f, std::abs(random_float(random)) + 0.5f};
  curve.model = {"arm\"2\\é", "chain\n", {std::abs(random_float(random)) + 1e-30f, 0.3f}};
  curve.parameters = {"teh-chin", 0, 0.125f, "least-squares", std::abs(random_float(random)), "curve-order",
                      "1-curvature", 3};
  return curve;
}

void expect_bit_identical(const VectorCurve& a, const VectorCurve& b) {
  EXPECT_EQ(a.dimension, b.dimension);
  EXPECT_EQ(a.closed, b.closed);
  EXPECT_EQ(a.start, b.start);
  EXPECT_EQ(a.end, b.end);
  EXPECT_EQ(bits(a.period), bits(b.period));
  ASSERT_EQ(a.vertices.size(), b.vertices.size());
  for (std::size_t v = 0; v < a.vertices.size(); ++v) {
    for (int axis = 0; axis < 3; ++axis) EXPECT_EQ(bits(a.vertices[v].position[axis]), bits(b.vertices[v].position[axis]));
    EXPECT_EQ(bits(a.vertices[v].time), bits(b.vertices[v].time));
    EXPECT_EQ(a.vertices[v].cusp, b.vertices[v].cusp);
    EXPECT_EQ(a.vertices[v].source_index, b.vertices[v].source_index);
  }
  const auto same3 = [](glm::vec3 p, glm::vec3 q) {
    for (int axis = 0; axis < 3; ++axis) EXPECT_EQ(bits(p[axis]), bits(q[axis]));
  };
  EXPECT_EQ(a.surface.kind, b.surface.kind);
  same3(a.surface.origin, b.surface.origin);
  same3(a.surface.center, b.surface.center);
  same3(a.surface.u_axis, b.surface.u_axis);
  same3(a.surface.v_axis, b.surface.v_axis);
  EXPECT_EQ(bits(a.surface.radius), bits(b.surface.radius));
  EXPECT_EQ(bits(a.surface.fit_residual), bits(b.surface.fit_residual));
  EXPECT_EQ(a.grid.rows, b.grid.rows);
  EXPECT_EQ(a.grid.columns, b.grid.columns);
  for (const auto member : {&SourceGrid::u0, &SourceGrid::u1, &SourceGrid::v0, &SourceGrid::v1})
    EXPECT_EQ(bits(a.grid.*member), bits(b.grid.*member));
  EXPECT_EQ(a.model.skeleton, b.model.skeleton);
  EXPECT_EQ(a.model.chain, b.model.chain);
  ASSERT_EQ(a.model.bone_lengths.size(), b.model.bone_lengths.size());
  for (std::size_t i = 0; i < a.model.bone_lengths.size(); ++i)
    EXPECT_EQ(bits(a.model.bone_lengths[i]), bits(b.model.bone_lengths[i]));
  EXPECT_EQ(a.parameters.cusp_method, b.parameters.cusp_method);
  EXPECT_EQ(a.parameters.k, b.parameters.k);
  EXPECT_EQ(bits(a.parameters.threshold), bits(b.parameters.threshold));
  EXPECT_EQ(a.parameters.fit_method, b.parameters.fit_method);
  EXPECT_EQ(bits(a.parameters.distance), bits(b.parameters.distance));
  EXPECT_EQ(a.parameters.start, b.parameters.start);
  EXPECT_EQ(a.parameters.measure, b.parameters.measure);
  EXPECT_EQ(a.parameters.tangent_window, b.parameters.tangent_window);
}

TEST(FloatText, ReadsBackBitIdenticalThroughFloatAndDouble) {
  std::mt19937 random(3);
  std::vector<float> values = {0.0f, -0.0f, 0.1f, 1.0f / 3.0f, 16777217.0f, 3.4028235e38f, -3.4028235e38f,
                               1.17549435e-38f, 1.4e-45f, -1.4e-45f};
  for (int i = 0; i < 200000; ++i) values.push_back(random_float(random));
  for (const float value : values) {
    const std::string text = float_text(value);
    float direct = 0.0f;
    double wide = 0.0;
    ASSERT_EQ(std::from_chars(text.data(), text.data() + text.size(), direct).ec, std::errc()) << text;
    ASSERT_EQ(std::from_chars(text.data(), text.data() + text.size(), wide).ec, std::errc()) << text;
    EXPECT_EQ(bits(direct), bits(value)) << text;
    EXPECT_EQ(bits(static_cast<float>(wide)), bits(value)) << text;
    EXPECT_LE(text.size(), 15u) << text;  // sign, 9 digits, point, exponent
  }
  EXPECT_EQ(float_text(0.1f), "0.1");
  EXPECT_EQ(float_text(-0.0f), "-0.0");
  EXPECT_EQ(float_text(250.0f), "250");
}

TEST(VectorCurveJson, RoundTripsRandomCurvesBitIdentical) {
  std::mt19937 random(42);
  for (int trial = 0; trial < 60; ++trial) {
    const VectorCurve curve = random_curve(random, 2 + trial % 2, trial % 3 == 0);
    const std::string text = write_vector_curve_json(curve);
    const VectorCurve back = parse_vector_curve_json(text, "round.json");
    expect_bit_identical(curve, back);
    EXPECT_EQ(write_vector_curve_json(back), text);
  }
}

TEST(VectorCurveJson, RoundTripsAVectorizedCurveAndItsDuration) {
  const RawCurve raw = test::curve_of(test::square(5, 5.0f), true, 2, 10.0f);
  const VectorizeOptions options{.chord_ratio = {.k = 2, .threshold = 0.25f}, .distance = 0.1f};
  const Vectorization vectorization = vectorize(raw, options);
  VectorCurve curve;
  curve.closed = true;
  curve.vertices = vector_vertices(raw, vectorization);
  curve.end = static_cast<int>(curve.vertices.size()) - 1;
  curve.period = vectorization.playback.period;
  curve.parameters = recorded_parameters(options);
  const VectorCurve back = parse_vector_curve_json(write_vector_curve_json(curve), "square.json");
  expect_bit_identical(curve, back);
  EXPECT_FLOAT_EQ(back.duration(), 2.0f);  // 20 samples at 10 Hz, closing step included
  VectorCurve open = back;
  open.closed = false;
  open.period = 0.0f;
  EXPECT_FLOAT_EQ(open.duration(), 1.5f);  // corners at 0, 0.5, 1.0, 1.5 s
  EXPECT_EQ(VectorCurve{}.duration(), 0.0f);
}

TEST(VectorCurveJson, WriterRefusesACurveThatWouldNotReadBack) {
  std::mt19937 random(9);
  VectorCurve curve = random_curve(random, 2, true);
  curve.period = 0.0f;
  EXPECT_THAT([&] { (void)write_vector_curve_json(curve); },
              ThrowsMessage<InputError>(StartsWith("vector curve to write:7:13: period: expected a positive number, got 0")));
  curve = random_curve(random, 2, false);
  curve.vertices[1].time = curve.vertices[0].time;
  EXPECT_THAT([&] { (void)write_vector_curve_json(curve); },
              ThrowsMessage<InputError>(HasSubstr("vertices[1].time: expected a time later than the previous vertex's")));
  curve = random_curve(random, 3, false);
  curve.vertices[0].position.y = NAN;
  EXPECT_THAT([&] { (void)write_vector_curve_json(curve); }, ThrowsMessage<InputError>(HasSubstr("malformed JSON")));
}

TEST(VectorCurveJson, LoadsFromAFileAndNamesAMissingOne) {
  const auto path = crowd::test::scratch_folder() / "vector_curve_json_test.json";
  std::mt19937 random(5);
  const VectorCurve curve = random_curve(random, 3, true);
  {
    std::FILE* file = std::fopen(path.c_str(), "wb");
    ASSERT_NE(file, nullptr);
    const std::string text = write_vector_curve_json(curve);
    std::fwrite(text.data(), 1, text.size(), file);
    std::fclose(file);
  }
  expect_bit_identical(curve, load_vector_curve(path));
  std::filesystem::remove(path);
  EXPECT_THAT([&] { (void)load_vector_curve(path); },
              ThrowsMessage<InputError>(StartsWith(path.string() + ": cannot open vector curve file: No such file")));
}

// A minimal valid file, one field per line so that messages have predictable lines: line 2
// version, 3 dimension, 4 closed, 5 start, 6 end, 8 the first vertex, 9 the second, 11 `extra`.
constexpr const char* kFirstVertex = R"({"position": [0, 0, 0], "time": 0, "cusp": true, "source_index": 0})";
std::string minimal(const std::string& first_vertex = kFirstVertex, const std::string& extra = "",
                    const std::string& version = "1", const std::string& closed = "false",
                    const std::string& start = "0", const std::string& end = "1") {
  return "{\n\"version\": " + version + ",\n\"dimension\": 2,\n\"closed\": " + closed + ",\n\"start\": " + start +
         ",\n\"end\": " + end + ",\n\"vertices\": [\n" + first_vertex +
         ",\n{\"position\": [1, 2, 0], \"time\": 0.5}\n]" + extra + "\n}\n";
}

auto parse(const std::string& text) {
  return [text] { (void)parse_vector_curve_json(text, "v.json"); };
}

TEST(VectorCurveJson, ReadsAMinimalFileWithDefaults) {
  const VectorCurve curve = parse_vector_curve_json(minimal(), "v.json");
  ASSERT_EQ(curve.vertices.size(), 2u);
  EXPECT_TRUE(curve.vertices[0].cusp);
  EXPECT_FALSE(curve.vertices[1].cusp);
  EXPECT_EQ(curve.vertices[1].source_index, -1);
  EXPECT_EQ(curve.vertices[1].position, glm::vec3(1, 2, 0));
  EXPECT_EQ(curve.surface.kind, SurfaceKind::Plane);
  EXPECT_EQ(curve.grid.rows, 8);
  EXPECT_FLOAT_EQ(curve.duration(), 0.5f);
}

TEST(VectorCurveJson, RejectsStructuralErrorsWithLineAndField) {
  EXPECT_THAT(parse("{\"version\": 1,\n"), ThrowsMessage<InputError>(StartsWith("v.json:2:")));
  EXPECT_THAT(parse("[1]"), ThrowsMessage<InputError>(HasSubstr("expected a VectorCurve object")));
  EXPECT_THAT(parse(minimal(kFirstVertex, "", "2")), ThrowsMessage<InputError>(StartsWith("v.json:2:12: version: unsupported version 2; this build reads version 1")));
  EXPECT_THAT(parse(minimal(kFirstVertex, "", "\"1\"")), ThrowsMessage<InputError>(StartsWith("v.json:2:12: version: expected a positive integer")));
  EXPECT_THAT(parse(minimal(R"({"position": [0, 0, 0], "time": 0})", ",\n\"colour\": 3")),
              ThrowsMessage<InputError>(StartsWith("v.json:11:11: colour: unknown field; allowed fields: version, dimension")));
  EXPECT_THAT(parse(minimal(R"({"position": [0, 0, 0], "time": 0, "speed": 1})")),
              ThrowsMessage<InputError>(StartsWith("v.json:8:45: vertices[0].speed: unknown field; allowed fields: position, time, cusp, source_index")));
  EXPECT_THAT(parse(minimal(R"({"position": [0, 0, 0], "time": 0})", "", "1", "\"no\"")),
              ThrowsMessage<InputError>(StartsWith("v.json:4:11: closed: expected true or false, got \"no\"")));
  EXPECT_THAT(parse(minimal(R"({"position": [0, 0], "time": 0})")),
              ThrowsMessage<InputError>(StartsWith("v.json:8:14: vertices[0].position: expected an array of 3 numbers")));
  EXPECT_THAT(parse(minimal(R"({"time": 0})")),
              ThrowsMessage<InputError>(StartsWith("v.json:8:1: vertices[0]: missing required field \"position\"")));
  EXPECT_THAT(parse(minimal(R"({"position": [0, 0, 1], "time": 0})")),
              ThrowsMessage<InputError>(StartsWith("v.json:8:14: vertices[0].position: expected z = 0 in a 2D curve")));
  EXPECT_THAT(parse(minimal(R"({"position": [0, 0, 0], "time": 0, "cusp": 1})")),
              ThrowsMessage<InputError>(StartsWith("v.json:8:44: vertices[0].cusp: expected true or false, got 1")));
  EXPECT_THAT(parse(minimal(R"({"position": [0, 0, 0], "time": 0, "source_index": -2})")),
              ThrowsMessage<InputError>(HasSubstr("vertices[0].source_index: expected a sample index >= 0, or -1, got -2")));
  EXPECT_THAT(parse("{\"version\": 1, \"dimension\": 4, \"closed\": false, \"start\": 0, \"end\": 0, \"vertices\": []}"),
              ThrowsMessage<InputError>(HasSubstr("dimension: expected at most 3, got 4")));
  EXPECT_THAT(parse("{\"version\": 1, \"dimension\": 2, \"closed\": false, \"start\": 0, \"end\": 0, \"vertices\": [\n]}"),
              ThrowsMessage<InputError>(HasSubstr("vertices: expected at least 2 vertices, got 0")));
}

TEST(VectorCurveJson, RejectsInconsistentTimesStartEndAndPeriod) {
  EXPECT_THAT(parse(minimal(R"({"position": [0, 0, 0], "time": 0.5})")),
              ThrowsMessage<InputError>(StartsWith("v.json:9:33: vertices[1].time: expected a time later than the previous vertex's 0.5 s")));
  EXPECT_THAT(parse(minimal(R"({"position": [0, 0, 0], "time": 0})", "", "1", "false", "1")),
              ThrowsMessage<InputError>(StartsWith("v.json:5:10: start: expected 0: vertices are stored in playback order from the start, got 1")));
  EXPECT_THAT(parse(minimal(R"({"position": [0, 0, 0], "time": 0})", "", "1", "false", "0", "0")),
              ThrowsMessage<InputError>(StartsWith("v.json:6:8: end: expected 1, the last vertex in playback order, got 0")));
  EXPECT_THAT(parse(minimal(R"({"position": [0, 0, 0], "time": 0})", "", "1", "false", "0", "5")),
              ThrowsMessage<InputError>(StartsWith("v.json:6:8: end: expected at most 1, got 5")));
  EXPECT_THAT(parse(minimal(R"({"position": [0, 0, 0], "time": 0})", "", "1", "true")),
              ThrowsMessage<InputError>(HasSubstr("missing required field \"period\"")));
  EXPECT_THAT(parse(minimal(R"({"position": [0, 0, 0], "time": 0})", ",\n\"period\": 0.5", "1", "true")),
              ThrowsMessage<InputError>(StartsWith("v.json:11:11: period: expected a loop time longer than the vertices' span of 0.5 s")));
  EXPECT_NO_THROW(parse(minimal(R"({"position": [0, 0, 0], "time": 0})", ",\n\"period\": 0.75", "1", "true"))());
  EXPECT_THAT(parse(minimal(R"({"position": [0, 0, 0], "time": 0})", ",\n\"period\": 0.75")),
              ThrowsMessage<InputError>(StartsWith("v.json:11:11: period: only a closed curve has a period")));
}

TEST(VectorCurveJson, RejectsBadSurfaceGridModelAndParameters) {
  const auto with = [](const std::string& extra) {
    return parse(minimal(R"({"position": [0, 0, 0], "time": 0})", ",\n" + extra));
  };
  EXPECT_THAT(with(R"("surface": {"kind": "cone"})"),
              ThrowsMessage<InputError>(StartsWith("v.json:11:21: surface.kind: expected one of \"plane\", \"sphere\", got \"cone\"")));
  EXPECT_THAT(with(R"("surface": {"kind": "sphere", "radius": 0})"), ThrowsMessage<InputError>(HasSubstr("radius: expected a sphere's radius > 0")));
  EXPECT_THAT(with(R"("surface": {"kind": "plane", "u_axis": [2, 0, 0]})"),
              ThrowsMessage<InputError>(HasSubstr("surface.u_axis: expected a unit vector, got [2,0,0]")));
  EXPECT_THAT(with(R"("surface": {"kind": "plane", "v_axis": [1, 0, 0]})"),
              ThrowsMessage<InputError>(HasSubstr("surface: expected u_axis perpendicular to v_axis")));
  EXPECT_THAT(with(R"("surface": {"kind": "plane", "fit_residual": -1})"), ThrowsMessage<InputError>(HasSubstr("surface.fit_residual: expected a non-negative number")));
  EXPECT_THAT(with(R"("surface": {"plane": true})"), ThrowsMessage<InputError>(HasSubstr("surface.plane: unknown field")));
  EXPECT_THAT(with(R"("grid": {"rows": 0})"), ThrowsMessage<InputError>(HasSubstr("grid.rows: expected a positive integer, got 0")));
  EXPECT_THAT(with(R"("grid": {"columns": 2.5})"), ThrowsMessage<InputError>(HasSubstr("grid.columns: expected a positive integer, got 2.5")));
  EXPECT_THAT(with(R"("grid": {"u0": 1, "u1": 1})"), ThrowsMessage<InputError>(HasSubstr("grid: expected u0 < u1, got u0 1 and u1 1")));
  EXPECT_THAT(with(R"("grid": {"v0": 2})"), ThrowsMessage<InputError>(HasSubstr("grid: expected v0 < v1")));
  EXPECT_THAT(with(R"("model": {"bone_lengths": [0.3, -1]})"), ThrowsMessage<InputError>(HasSubstr("model.bone_lengths[1]: expected a positive number, got -1")));
  EXPECT_THAT(with(R"("model": {"skeleton": 3})"), ThrowsMessage<InputError>(HasSubstr("model.skeleton: expected a string, got 3")));
  EXPECT_THAT(with(R"("parameters": {"cusp_method": "tc"})"),
              ThrowsMessage<InputError>(HasSubstr("parameters.cusp_method: expected one of \"paper\", \"teh-chin\", got \"tc\"")));
  EXPECT_THAT(with(R"("parameters": {"measure": "cosine"})"), ThrowsMessage<InputError>(HasSubstr("parameters.measure: expected one of")));
  EXPECT_THAT(with(R"("parameters": {"k": -1})"), ThrowsMessage<InputError>(HasSubstr("parameters.k: expected an integer >= 0, got -1")));
  EXPECT_THAT(with(R"("parameters": {"distance": -0.5})"), ThrowsMessage<InputError>(HasSubstr("parameters.distance: expected a non-negative number")));
  EXPECT_THAT(with(R"("parameters": {"tangent_window": 0})"), ThrowsMessage<InputError>(HasSubstr("parameters.tangent_window: expected a positive integer")));
  EXPECT_THAT(with(R"("parameters": {"fit_method": "spline"})"), ThrowsMessage<InputError>(HasSubstr("parameters.fit_method")));
  EXPECT_THAT(with(R"("parameters": {"start": "left"})"), ThrowsMessage<InputError>(HasSubstr("parameters.start")));
  EXPECT_THAT(with(R"("vertices2": 1)"), ThrowsMessage<InputError>(HasSubstr("vertices2: unknown field")));
}

}  // namespace
}  // namespace crowd::retarget
