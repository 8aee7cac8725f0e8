#include "retarget/scene/curve_csv.h"

#include <bit>
#include <cstdint>
#include <random>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "retarget/scene/input_error.h"
#include "retarget/scene/physical_limits.h"
#include "tests/retarget/curve_shapes.h"

namespace crowd::retarget {
namespace {

using ::testing::HasSubstr;
using ::testing::StartsWith;
using ::testing::ThrowsMessage;

auto parse(std::string text, CurveCsvOptions options = {}) {
  return [text = std::move(text), options] { (void)parse_curve_csv(text, "c.csv", options); };
}

TEST(CurveCsv, Reads2DWithTimes) {
  const RawCurve curve = parse_curve_csv("x,y,t\n0,0,0\n1,0.5,0.25\n2,-1,1\n", "c.csv");
  EXPECT_EQ(curve.dimension, 2);
  EXPECT_FALSE(curve.closed);
  ASSERT_EQ(curve.points.size(), 3u);
  EXPECT_EQ(curve.points[1], glm::vec3(1.0f, 0.5f, 0.0f));
  EXPECT_EQ(curve.points[2], glm::vec3(2.0f, -1.0f, 0.0f));
  EXPECT_EQ(curve.times, (std::vector<float>{0.0f, 0.25f, 1.0f}));
  EXPECT_TRUE(curve.model.bone_lengths.empty());
}

TEST(CurveCsv, Reads3DAtTheDefaultOrGivenRate) {
  const std::string text = "x,y,z\n0,0,1\n1,0,2\n2,0,3\n3,1,4\n";
  const RawCurve curve = parse_curve_csv(text, "c.csv");
  EXPECT_EQ(curve.dimension, 3);
  EXPECT_EQ(curve.points[3], glm::vec3(3.0f, 1.0f, 4.0f));
  EXPECT_EQ(curve.times, (std::vector<float>{0.0f, 1.0f / 30.0f, 2.0f / 30.0f, 0.1f}));
  const RawCurve slow = parse_curve_csv(text, "c.csv", {.closed = true, .sample_rate = 4.0f});
  EXPECT_TRUE(slow.closed);
  EXPECT_EQ(slow.times, (std::vector<float>{0.0f, 0.25f, 0.5f, 0.75f}));
}

TEST(CurveCsv, AcceptsAnyColumnOrderCrlfBomSpacesSignsAndBlankLines) {
  const RawCurve curve =
      parse_curve_csv("\xEF\xBB\xBF t , y ,x\r\n0, 2,+1\r\n\r\n 0.5 ,-3e-1, 4 \r\n1,1e1,5\r\n\n", "c.csv");
  ASSERT_EQ(curve.points.size(), 3u);
  EXPECT_EQ(curve.points[0], glm::vec3(1.0f, 2.0f, 0.0f));
  EXPECT_EQ(curve.points[1], glm::vec3(4.0f, -0.3f, 0.0f));
  EXPECT_EQ(curve.points[2], glm::vec3(5.0f, 10.0f, 0.0f));
  EXPECT_EQ(curve.times, (std::vector<float>{0.0f, 0.5f, 1.0f}));
}

TEST(CurveCsv, RejectsBadHeaders) {
  EXPECT_THAT(parse(""), ThrowsMessage<InputError>(StartsWith("c.csv:1: expected a header line")));
  EXPECT_THAT(parse("\n\n"), ThrowsMessage<InputError>(StartsWith("c.csv:1: expected a header line")));
  EXPECT_THAT(parse("x,y,w\n"), ThrowsMessage<InputError>(StartsWith("c.csv:1: header: unknown column \"w\"")));
  EXPECT_THAT(parse("x,y,x\n"), ThrowsMessage<InputError>(StartsWith("c.csv:1: header: column \"x\" appears twice")));
  EXPECT_THAT(parse("x,t\n"), ThrowsMessage<InputError>(StartsWith("c.csv:1: header: missing column \"y\"")));
  EXPECT_THAT(parse("X,Y\n"), ThrowsMessage<InputError>(HasSubstr("unknown column \"X\"")));
  EXPECT_THAT(parse("0,0\n1,1\n2,2\n"), ThrowsMessage<InputError>(HasSubstr("c.csv:1: header: unknown column \"0\"")));
}

TEST(CurveCsv, RejectsBadRowsNamingTheLine) {
  EXPECT_THAT(parse("x,y,t\n0,0,0\n1,1\n"),
              ThrowsMessage<InputError>(StartsWith("c.csv:3: expected 3 values (x,y,t), got 2")));
  EXPECT_THAT(parse("x,y\n0,0\n1,1,1\n"),
              ThrowsMessage<InputError>(StartsWith("c.csv:3: expected 2 values (x,y), got 3")));
  EXPECT_THAT(parse("x,y\n0,0\n\n1,abc\n"),
              ThrowsMessage<InputError>(StartsWith("c.csv:4: y: expected a finite number, got \"abc\"")));
  EXPECT_THAT(parse("x,y\n0,0\n,1\n"), ThrowsMessage<InputError>(StartsWith("c.csv:3: x: expected a finite number, got an empty cell")));
  EXPECT_THAT(parse("x,y\r\n0,0\r\nnan,1\r\n"), ThrowsMessage<InputError>(StartsWith("c.csv:3: x: expected a finite number, got \"nan\"")));
  EXPECT_THAT(parse("x,y\n0,inf\n"), ThrowsMessage<InputError>(StartsWith("c.csv:2: y: expected a finite number, got \"inf\"")));
  EXPECT_THAT(parse("x,y\n0,-infinity\n"), ThrowsMessage<InputError>(StartsWith("c.csv:2: y: expected a finite number")));
  EXPECT_THAT(parse("x,y\n0,1e39\n"), ThrowsMessage<InputError>(HasSubstr("(outside float range)")));
  EXPECT_THAT(parse("x,y\n0,1.5.2\n"), ThrowsMessage<InputError>(StartsWith("c.csv:2: y: expected a finite number, got \"1.5.2\"")));
  EXPECT_THAT(parse("x,y\n0,+-1\n"), ThrowsMessage<InputError>(StartsWith("c.csv:2: y: expected a finite number")));
  EXPECT_THAT(parse("x,y\n0,0x10\n"), ThrowsMessage<InputError>(StartsWith("c.csv:2: y: expected a finite number")));
}

TEST(CurveCsv, RejectsTimesThatDoNotIncrease) {
  EXPECT_THAT(parse("x,y,t\n0,0,0\n1,0,0.5\n2,0,0.5\n"),
              ThrowsMessage<InputError>(StartsWith("c.csv:4: t: expected a time later than the previous sample's 0.5 s")));
  EXPECT_THAT(parse("x,y,t\n0,0,1\n1,0,0\n2,0,2\n"),
              ThrowsMessage<InputError>(StartsWith("c.csv:3: t: expected a time later than the previous sample's 1 s")));
}

TEST(CurveCsv, RejectsFewerThanThreeSamplesAndBadRates) {
  EXPECT_THAT(parse("x,y\n0,0\n1,1\n"), ThrowsMessage<InputError>(StartsWith("c.csv:3: expected at least 3 samples, got 2")));
  EXPECT_THAT(parse("x,y\n"), ThrowsMessage<InputError>(HasSubstr("expected at least 3 samples, got 0")));
  const std::string ok = "x,y\n0,0\n1,1\n2,0\n";
  EXPECT_THAT(parse(ok, {.sample_rate = 0.0f}), ThrowsMessage<InputError>(StartsWith("c.csv: sample rate: expected")));
  EXPECT_THAT(parse(ok, {.sample_rate = -30.0f}), ThrowsMessage<InputError>(HasSubstr("got -30")));
  EXPECT_THAT(parse(ok, {.sample_rate = NAN}), ThrowsMessage<InputError>(HasSubstr("got nan")));
}

TEST(CurveCsv, RejectsRatesWhoseTimesLeaveFloatRange) {
  std::string text = "x,y\n";
  for (int i = 0; i < 6; ++i) text += std::to_string(i) + ",0\n";
  EXPECT_THAT(parse(text, {.sample_rate = 1e-38f}),
              ThrowsMessage<InputError>(StartsWith("c.csv:6: t: sample 4 at 1e-38 Hz lies beyond float range")));
}

TEST(CurveCsv, LoadNamesTheMissingFile) {
  EXPECT_THAT([] { (void)load_curve_csv("/nonexistent/c.csv"); },
              ThrowsMessage<InputError>(StartsWith("/nonexistent/c.csv: cannot open curve file: No such file")));
}

// Random floats of every magnitude (bit patterns), finite ones only.
float random_float(std::mt19937& random) {
  for (;;) {
    // Any bit pattern (denormals too) that an input may hold: finite and within kMaxMagnitude.
    const float value = std::bit_cast<float>(static_cast<std::uint32_t>(random()));
    if (std::isfinite(value) && std::abs(value) <= kMaxMagnitude) return value;
  }
}

TEST(CurveCsv, WriterRoundTripsBitIdentical) {
  std::mt19937 random(7);
  for (const int dimension : {2, 3}) {
    RawCurve curve;
    curve.dimension = dimension;
    float time = -1.0f;
    for (int i = 0; i < 200; ++i) {
      curve.points.emplace_back(random_float(random), random_float(random), dimension == 3 ? random_float(random) : 0.0f);
      time = std::nextafter(time, INFINITY) + static_cast<float>(random() % 1000) * 1e-4f;
      curve.times.push_back(time);
    }
    curve.points[0] = glm::vec3(-0.0f, 0.1f, dimension == 3 ? -0.0f : 0.0f);
    const std::string text = write_curve_csv(curve);
    EXPECT_THAT(text, StartsWith(dimension == 3 ? "x,y,z,t\n" : "x,y,t\n"));
    const RawCurve back = parse_curve_csv(text, "round.csv");
    ASSERT_EQ(back.dimension, dimension);
    ASSERT_EQ(back.points.size(), curve.points.size());
    for (std::size_t i = 0; i < curve.points.size(); ++i) {
      for (int axis = 0; axis < 3; ++axis)
        EXPECT_EQ(std::bit_cast<std::uint32_t>(back.points[i][axis]), std::bit_cast<std::uint32_t>(curve.points[i][axis]))
            << "point " << i << " axis " << axis;
      EXPECT_EQ(std::bit_cast<std::uint32_t>(back.times[i]), std::bit_cast<std::uint32_t>(curve.times[i]));
    }
    EXPECT_EQ(write_curve_csv(back), text);
  }
}

TEST(CurveCsv, WriterRejectsInvalidCurves) {
  RawCurve curve = test::curve_of(test::square(2, 1.0f), true);
  curve.dimension = 4;
  EXPECT_THAT([&] { (void)write_curve_csv(curve); }, ThrowsMessage<InputError>(HasSubstr("dimension: expected 2 or 3, got 4")));
  curve.dimension = 2;
  curve.times.pop_back();
  EXPECT_THAT([&] { (void)write_curve_csv(curve); }, ThrowsMessage<InputError>(HasSubstr("expected one time per point")));
  curve.times.push_back(10.0f);
  curve.points[2].x = NAN;
  EXPECT_THAT([&] { (void)write_curve_csv(curve); }, ThrowsMessage<InputError>(HasSubstr("sample 2: expected finite")));
}

TEST(CurveCsv, CommentLinesBeforeTheHeaderCarryTheStandardModel) {
  const RawCurve curve = parse_curve_csv(
      "# acquired from capture/: 48 frames\r\n#model:  arm2:arm \n# bone_lengths: 0.3, 0.25\n\n# free: text: here\n"
      "x,y,t\n0,0,0\n1,0,1\n2,1,2\n",
      "c.csv");
  EXPECT_EQ(curve.model.skeleton, "arm2");
  EXPECT_EQ(curve.model.chain, "arm");
  EXPECT_EQ(curve.model.bone_lengths, (std::vector<float>{0.3f, 0.25f}));
  EXPECT_EQ(curve.points.size(), 3u);
  // A model line alone names the model; the lengths are then the caller's to find.
  const RawCurve named = parse_curve_csv("# model: humanoid:left_arm\nx,y\n0,0\n1,0\n2,1\n", "c.csv");
  EXPECT_EQ(named.model.chain, "left_arm");
  EXPECT_TRUE(named.model.bone_lengths.empty());
  // A '#' after the header is a cell like any other, not a comment.
  EXPECT_THAT(parse("x,y\n0,0\n# not here\n1,0\n2,0\n"), ThrowsMessage<InputError>(StartsWith("c.csv:3: expected 2 values")));
}

TEST(CurveCsv, RejectsMalformedModelLinesNamingTheLine) {
  EXPECT_THAT(parse("# model: arm2\nx,y\n0,0\n1,0\n2,0\n"),
              ThrowsMessage<InputError>(StartsWith("c.csv:1: model: expected SKELETON:CHAIN")));
  EXPECT_THAT(parse("# model: :arm\nx,y\n0,0\n1,0\n2,0\n"), ThrowsMessage<InputError>(StartsWith("c.csv:1: model:")));
  EXPECT_THAT(parse("# model: a:b\n# model: a:b\nx,y\n0,0\n1,0\n2,0\n"),
              ThrowsMessage<InputError>(StartsWith("c.csv:2: model: given twice (first on line 1)")));
  EXPECT_THAT(parse("# bone_lengths: 0.3\nx,y\n0,0\n1,0\n2,0\n"),
              ThrowsMessage<InputError>(StartsWith("c.csv:1: bone_lengths: expected a \"# model: SKELETON:CHAIN\" line")));
  EXPECT_THAT(parse("# model: a:b\n# bone_lengths: 0.3, 0\nx,y\n0,0\n1,0\n2,0\n"),
              ThrowsMessage<InputError>(StartsWith("c.csv:2: bone_lengths: expected lengths > 0, got 0")));
  EXPECT_THAT(parse("# model: a:b\n# bone_lengths: 0.3, x\nx,y\n0,0\n1,0\n2,0\n"),
              ThrowsMessage<InputError>(StartsWith("c.csv:2: bone_lengths: expected a finite number, got \"x\"")));
  EXPECT_THAT(parse("# only a comment\n\n"), ThrowsMessage<InputError>(StartsWith("c.csv:2: expected a header line")));
}

TEST(CurveCsv, WriterRoundTripsTheModelAndComments) {
  RawCurve curve = test::curve_of(test::square(3, 0.5f), false);
  curve.model = {"arm2", "arm", {0.3f, 0.25f}};
  const std::vector<std::string> comments = {"acquired by a test", "second line: with a colon"};
  const std::string text = write_curve_csv(curve, comments);
  EXPECT_THAT(text, StartsWith("# acquired by a test\n# second line: with a colon\n# model: arm2:arm\n# bone_lengths: 0.3,0.25\nx,y,t\n"));
  const RawCurve back = parse_curve_csv(text, "round.csv");
  EXPECT_EQ(back.model.skeleton, "arm2");
  EXPECT_EQ(back.model.chain, "arm");
  EXPECT_EQ(back.model.bone_lengths, curve.model.bone_lengths);
  EXPECT_EQ(back.points, curve.points);
  EXPECT_EQ(write_curve_csv(back, comments), text);

  const std::vector<std::string> two_lines = {"one\ntwo"};
  EXPECT_THAT([&] { (void)write_curve_csv(curve, two_lines); }, ThrowsMessage<InputError>(HasSubstr("a comment must be one line")));
  curve.model.skeleton = "a:b";
  EXPECT_THAT([&] { (void)write_curve_csv(curve); }, ThrowsMessage<InputError>(HasSubstr("model: expected a skeleton name without ':'")));
  curve.model = {"", "", {0.3f}};
  EXPECT_THAT([&] { (void)write_curve_csv(curve); }, ThrowsMessage<InputError>(HasSubstr("bone lengths need a skeleton")));
}

TEST(CurveCsv, ReadsTheChromosomeBenchmark) {
  const auto curve = test::chromosome();
  if (!curve) GTEST_SKIP() << "shared data absent: " << test::chromosome_path();
  EXPECT_EQ(curve->dimension, 2);
  EXPECT_TRUE(curve->closed);
  ASSERT_EQ(curve->points.size(), 60u);
  EXPECT_EQ(curve->points.front(), glm::vec3(0, 0, 0));
  EXPECT_EQ(curve->points.back(), glm::vec3(-1, 1, 0));
  EXPECT_FLOAT_EQ(curve->times.back(), 59.0f / 30.0f);
}

TEST(StandardModel, TotalLengthSumsTheBones) {
  StandardModel model;
  EXPECT_EQ(model.total_length(), 0.0f);
  model.bone_lengths = {0.3f, 0.25f, 0.125f};
  EXPECT_FLOAT_EQ(model.total_length(), 0.675f);
}

}  // namespace
}  // namespace crowd::retarget
