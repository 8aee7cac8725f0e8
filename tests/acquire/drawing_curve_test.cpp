#include "acquire/drawing_curve.h"

#include <cmath>
#include <fstream>
#include <limits>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <glm/glm.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "retarget/scene/input_error.h"
#include "tests/acquire/synthetic_frames.h"

namespace crowd::acquire {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;
namespace fs = std::filesystem;

const cv::Size kPaper(400, 300);

std::filesystem::path draw(const std::string& name, const std::vector<cv::Point>& stroke, bool closed, int thickness = 5) {
  cv::Mat paper(kPaper, CV_8UC3, cv::Scalar(235, 240, 245));
  cv::polylines(paper, std::vector<std::vector<cv::Point>>{stroke}, closed, cv::Scalar(30, 30, 40), thickness, cv::LINE_AA);
  cv::circle(paper, {380, 20}, 2, cv::Scalar(30, 30, 40), cv::FILLED);  // a speck to leave out
  const auto path = test::scratch_folder("drawing-" + name) / (name + ".png");
  cv::imwrite(path.string(), paper);
  return path;
}

// Pixel coordinates of a curve sample (the options' inverse).
cv::Point2d pixel_of(glm::vec3 p, const DrawingOptions& options) {
  const glm::dvec2 origin = options.origin.value_or(glm::dvec2(0.5 * kPaper.width - 0.5, 0.5 * kPaper.height - 0.5));
  return {origin.x + p.x / options.pixel_size, origin.y - p.y / options.pixel_size};
}

double distance_to(const std::vector<cv::Point>& stroke, bool closed, cv::Point2d q) {
  double best = std::numeric_limits<double>::infinity();
  const std::size_t n = closed ? stroke.size() : stroke.size() - 1;
  for (std::size_t i = 0; i < n; ++i) {
    const cv::Point2d a(stroke[i]), b(stroke[(i + 1) % stroke.size()]);
    const double t = std::clamp((q - a).dot(b - a) / (b - a).dot(b - a), 0.0, 1.0);
    best = std::min(best, cv::norm(q - (a + t * (b - a))));
  }
  return best;
}

// Every sample lies on the drawn stroke, and every corner of the stroke has a sample near it.
void expect_traces(const DrawingCurve& got, const std::vector<cv::Point>& stroke, bool closed, const DrawingOptions& options) {
  for (const glm::vec3& p : got.curve.points) EXPECT_LT(distance_to(stroke, closed, pixel_of(p, options)), 1.5);
  const double spacing = 1.5 * got.path_pixels / static_cast<double>(got.curve.points.size());
  for (const cv::Point corner : stroke) {
    double nearest = std::numeric_limits<double>::infinity();
    for (const glm::vec3& p : got.curve.points) nearest = std::min(nearest, cv::norm(pixel_of(p, options) - cv::Point2d(corner)));
    EXPECT_LT(nearest, spacing + 3.0) << "corner " << corner;
  }
}

TEST(DrawingCurve, AnOpenStrokeRunsFromItsLeftEndToItsRightEnd) {
  const std::vector<cv::Point> house = {{60, 250}, {60, 140}, {200, 40}, {340, 140}, {340, 250}, {120, 250}};
  DrawingOptions options;
  options.samples = 80;
  const DrawingCurve got = curve_from_drawing(draw("house", house, false), options);
  EXPECT_FALSE(got.closed);
  EXPECT_FALSE(got.curve.closed);
  EXPECT_EQ(got.ink_pieces, 2);
  ASSERT_EQ(got.curve.points.size(), 80u);
  EXPECT_EQ(got.curve.dimension, 2);
  // It starts at the end with the smaller x (60, 250) and ends at (120, 250).
  EXPECT_LT(cv::norm(pixel_of(got.curve.points.front(), options) - cv::Point2d(60, 250)), 3.0);
  EXPECT_LT(cv::norm(pixel_of(got.curve.points.back(), options) - cv::Point2d(120, 250)), 3.0);
  expect_traces(got, house, false, options);
  EXPECT_NEAR(got.curve.times[1], 1.0f / 30.0f, 1e-7f);
}

TEST(DrawingCurve, AClosedStrokeGoesRoundCounterClockwiseFromItsLeftmostPoint) {
  std::vector<cv::Point> ring;
  for (int i = 0; i < 36; ++i)
    ring.push_back({static_cast<int>(200 + 110 * std::cos(i * CV_PI / 18)), static_cast<int>(150 + 90 * std::sin(i * CV_PI / 18))});
  DrawingOptions options;
  options.pixel_size = 0.002;
  options.origin = glm::dvec2(0.0, 300.0);
  const DrawingCurve got = curve_from_drawing(draw("ring", ring, true), options);
  EXPECT_TRUE(got.closed);
  EXPECT_TRUE(got.curve.closed);
  expect_traces(got, ring, true, options);
  EXPECT_NEAR(got.curve.points.front().x, 90 * 0.002, 3 * 0.002);  // the leftmost pixel, x = 90
  double area = 0.0;  // shoelace, y up: positive counter-clockwise
  const auto& p = got.curve.points;
  for (std::size_t i = 0; i < p.size(); ++i) area += p[i].x * p[(i + 1) % p.size()].y - p[(i + 1) % p.size()].x * p[i].y;
  EXPECT_GT(area, 0.0);
}

TEST(DrawingCurve, AFigureEightIsWalkedStraightThroughItsCrossing) {
  std::vector<cv::Point> eight;
  for (int i = 0; i < 72; ++i) {
    const double t = i * CV_PI / 36;
    eight.push_back({static_cast<int>(200 + 150 * std::cos(t)), static_cast<int>(150 + 100 * std::sin(t) * std::cos(t))});
  }
  DrawingOptions options;
  options.samples = 120;
  const DrawingCurve got = curve_from_drawing(draw("eight", eight, true), options);
  EXPECT_TRUE(got.closed);
  expect_traces(got, eight, true, options);
  // Both lobes, and each only once: the path is as long as the stroke.
  double drawn = 0.0;
  for (std::size_t i = 0; i < eight.size(); ++i) drawn += cv::norm(eight[(i + 1) % eight.size()] - eight[i]);
  double walked = 0.0;
  for (std::size_t i = 0; i < got.curve.points.size(); ++i)
    walked += glm::distance(got.curve.points[(i + 1) % got.curve.points.size()], got.curve.points[i]) / options.pixel_size;
  EXPECT_NEAR(walked, drawn, 0.05 * drawn);
}

TEST(DrawingCurve, RejectsAHatchThatNoOnePathCovers) {
  cv::Mat paper(kPaper, CV_8UC3, cv::Scalar(235, 240, 245));
  const cv::Scalar ink(30, 30, 40);
  for (const int x : {160, 240}) cv::line(paper, {x, 40}, {x, 260}, ink, 5);
  for (const int y : {110, 190}) cv::line(paper, {80, y}, {320, y}, ink, 5);
  const auto path = test::scratch_folder("drawing-hatch") / "hatch.png";
  cv::imwrite(path.string(), paper);
  EXPECT_THAT([&] { (void)curve_from_drawing(path, {}); }, ThrowsMessage<retarget::InputError>(HasSubstr("hatch.png: the stroke branches")));
}

TEST(DrawingCurve, RejectsImagesWithoutACurve) {
  const fs::path folder = test::scratch_folder("drawing-bad");
  cv::imwrite((folder / "blank.png").string(), cv::Mat(kPaper, CV_8UC3, cv::Scalar(240, 240, 240)));
  cv::imwrite((folder / "dark.png").string(), cv::Mat(kPaper, CV_8UC3, cv::Scalar(20, 20, 20)) + [] {
    cv::Mat spot = cv::Mat::zeros(kPaper, CV_8UC3);
    cv::circle(spot, {30, 30}, 20, cv::Scalar(200, 200, 200), cv::FILLED);
    return spot;
  }());
  std::ofstream(folder / "text.png") << "not an image";
  EXPECT_THAT([&] { (void)curve_from_drawing(folder / "blank.png", {}); },
              ThrowsMessage<retarget::InputError>(HasSubstr("blank.png: no curve: the image is one flat shade")));
  EXPECT_THAT([&] { (void)curve_from_drawing(folder / "dark.png", {}); },
              ThrowsMessage<retarget::InputError>(HasSubstr("dark.png: no curve: ")));
  EXPECT_THAT([&] { (void)curve_from_drawing(folder / "text.png", {}); },
              ThrowsMessage<retarget::InputError>(HasSubstr("text.png: not an image that decodes")));
  DrawingOptions few;
  few.samples = 2;
  EXPECT_THROW((void)curve_from_drawing(folder / "blank.png", few), retarget::InputError);
}

}  // namespace
}  // namespace crowd::acquire
