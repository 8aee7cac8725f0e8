#include "acquire/drawing_curve.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include <opencv2/core/utils/logger.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/ximgproc.hpp>

#include "acquire/frame_sequence.h"
#include "acquire/skeleton_path.h"
#include "retarget/scene/input_error.h"

namespace crowd::acquire {
namespace {

using retarget::InputError;

// Below this grey-level range an image has no strokes to speak of.
constexpr double kMinContrast = 32.0;
// A drawing is strokes on paper: more ink than this share of the image is not one.
constexpr double kMaxInkShare = 0.5;
// A second piece of ink this large next to the largest makes the drawing ambiguous (two curves),
// as does a path that leaves out this much of the thinned stroke (a branching drawing).
constexpr double kMaxSecondPiece = 0.25;
constexpr double kMinPathShare = 0.6;
// Bounds that keep a typo from writing gigabytes or numbers beyond float range.
constexpr double kMinPixelSize = 1e-6, kMaxPixelSize = 1.0;
constexpr int kMaxSamples = 100000;
constexpr double kMinRate = 1e-3, kMaxRate = 1e4;

double step_length(cv::Point a, cv::Point b) { return (a.x != b.x && a.y != b.y) ? std::sqrt(2.0) : 1.0; }

std::vector<cv::Point2d> resample(const std::vector<cv::Point>& path, int samples, bool closed) {
  std::vector<double> along{0.0};
  for (std::size_t i = 1; i < path.size(); ++i) along.push_back(along.back() + step_length(path[i - 1], path[i]));
  const double total = along.back() + (closed ? step_length(path.back(), path.front()) : 0.0);
  std::vector<cv::Point2d> out;
  std::size_t segment = 0;
  for (int s = 0; s < samples; ++s) {
    const double at = total * s / (closed ? samples : samples - 1);
    while (segment + 1 < along.size() && along[segment + 1] < at) ++segment;
    const cv::Point2d a(path[segment]);
    const cv::Point2d b(segment + 1 < path.size() ? path[segment + 1] : path.front());
    const double length = (segment + 1 < along.size() ? along[segment + 1] : total) - along[segment];
    const double t = length > 0.0 ? std::clamp((at - along[segment]) / length, 0.0, 1.0) : 0.0;
    out.push_back(a + t * (b - a));
  }
  return out;
}

}  // namespace

DrawingCurve curve_from_drawing(const std::filesystem::path& image_path, const DrawingOptions& options) {
  cv::utils::logging::setLogLevel(cv::utils::logging::LOG_LEVEL_SILENT);
  const std::string name = image_path.string();
  if (!(options.pixel_size >= kMinPixelSize && options.pixel_size <= kMaxPixelSize))
    throw InputError("--pixel-size: expected metres per pixel in [1e-6, 1]");
  if (options.samples < static_cast<int>(retarget::kMinCurvePoints) || options.samples > kMaxSamples)
    throw InputError("--samples: expected 3 to " + std::to_string(kMaxSamples) + " samples");
  if (!(options.fps >= kMinRate && options.fps <= kMaxRate)) throw InputError("--fps: expected a rate in [0.001, 10000] Hz");
  cv::Mat grey;
  cv::cvtColor(read_image(image_path, "a drawing"), grey, cv::COLOR_BGR2GRAY);
  double darkest = 0.0, lightest = 0.0;
  cv::minMaxLoc(grey, &darkest, &lightest);
  if (lightest - darkest < kMinContrast)
    throw InputError(name + ": no curve: the image is one flat shade (grey levels " + std::to_string(static_cast<int>(darkest)) +
                     " to " + std::to_string(static_cast<int>(lightest)) + "); expected dark strokes on a light background");
  cv::Mat ink;
  cv::threshold(grey, ink, 0.0, 255.0, cv::THRESH_BINARY_INV | cv::THRESH_OTSU);
  const double share = static_cast<double>(cv::countNonZero(ink)) / static_cast<double>(ink.total());
  if (share > kMaxInkShare)
    throw InputError(name + ": no curve: " + std::to_string(static_cast<int>(share * 100.0)) +
                     "% of the image is dark; expected dark strokes on a light background");
  cv::morphologyEx(ink, ink, cv::MORPH_CLOSE, cv::getStructuringElement(cv::MORPH_ELLIPSE, {3, 3}));

  cv::Mat labels, stats, centroids;
  const int pieces = cv::connectedComponentsWithStats(ink, labels, stats, centroids, 8, CV_32S) - 1;
  if (pieces < 1) throw InputError(name + ": no curve: no dark strokes found");
  int largest = 1;
  for (int label = 2; label <= pieces; ++label)
    if (stats.at<int>(label, cv::CC_STAT_AREA) > stats.at<int>(largest, cv::CC_STAT_AREA)) largest = label;
  int second_area = 0;
  for (int label = 1; label <= pieces; ++label)
    if (label != largest) second_area = std::max(second_area, stats.at<int>(label, cv::CC_STAT_AREA));
  const int largest_area = stats.at<int>(largest, cv::CC_STAT_AREA);
  if (second_area > kMaxSecondPiece * largest_area)
    throw InputError(name + ": " + std::to_string(pieces) + " separate strokes, the second " +
                     std::to_string(static_cast<int>(100.0 * second_area / largest_area)) +
                     "% the size of the first: which is the curve? Draw one stroke per image");
  cv::Mat stroke = labels == largest;
  cv::Mat thin;
  cv::ximgproc::thinning(stroke, thin, cv::ximgproc::THINNING_ZHANGSUEN);
  // The stroke's width (ink over skeleton length) sets how near two junctions are one crossing,
  // and how long a whisker thinning grows at a corner can be.
  const double width = static_cast<double>(cv::countNonZero(stroke)) / std::max(cv::countNonZero(thin), 1);
  const int spur = std::max(options.spur_length, static_cast<int>(std::ceil(2.0 * width)));
  const SkeletonPath ordered = order_skeleton(thin, spur, static_cast<int>(std::ceil(2.0 * width)) + 2);
  const std::vector<cv::Point>& path = ordered.pixels;
  if (path.size() < retarget::kMinCurvePoints)
    throw InputError(name + ": no curve: the strokes thin to a path of " + std::to_string(path.size()) + " pixel(s)");
  if (static_cast<double>(path.size()) < kMinPathShare * ordered.skeleton_pixels)
    throw InputError(name + ": the stroke branches: one path through it covers " + std::to_string(path.size()) + " of its " +
                     std::to_string(ordered.skeleton_pixels) + " pixels; draw the curve as one line (crossings are fine)");
  DrawingCurve result;
  result.ink_pieces = pieces;
  result.closed = ordered.closed;
  result.path_pixels = static_cast<int>(path.size());
  result.skeleton_pixels = ordered.skeleton_pixels;

  const glm::dvec2 origin = options.origin.value_or(glm::dvec2(0.5 * grey.cols - 0.5, 0.5 * grey.rows - 0.5));
  retarget::RawCurve& curve = result.curve;
  curve.dimension = 2;
  curve.closed = result.closed;
  curve.model = options.model;
  const auto samples = resample(path, options.samples, result.closed);
  for (std::size_t i = 0; i < samples.size(); ++i) {
    curve.points.emplace_back(static_cast<float>((samples[i].x - origin.x) * options.pixel_size),
                              static_cast<float>((origin.y - samples[i].y) * options.pixel_size), 0.0f);
    curve.times.push_back(static_cast<float>(static_cast<double>(i) / options.fps));
  }
  return result;
}

}  // namespace crowd::acquire
