#include "acquire/marker_candidates.h"

#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>

namespace crowd::acquire {
namespace {

// OpenCV's 8-bit HSV: hue in [0, 180) (2° per step), saturation and value in [0, 255].
constexpr double kHueSteps = 180.0;

}  // namespace

cv::Vec3d lab_of(std::array<unsigned char, 3> bgr) {
  cv::Mat pixel(1, 1, CV_32FC3, cv::Scalar(bgr[0] / 255.0, bgr[1] / 255.0, bgr[2] / 255.0));
  cv::Mat lab;
  cv::cvtColor(pixel, lab, cv::COLOR_BGR2Lab);
  const cv::Vec3f v = lab.at<cv::Vec3f>(0, 0);
  return {v[0], v[1], v[2]};
}

cv::Mat colour_mask(const cv::Mat& frame, const std::optional<ColourKey>& key) {
  if (!key) return cv::Mat(frame.size(), CV_8UC1, cv::Scalar(255));
  cv::Mat hsv;
  cv::cvtColor(frame, hsv, cv::COLOR_BGR2HSV);
  cv::Mat reference_hsv;
  cv::cvtColor(cv::Mat(1, 1, CV_8UC3, cv::Scalar(key->bgr[0], key->bgr[1], key->bgr[2])), reference_hsv, cv::COLOR_BGR2HSV);
  const double hue = reference_hsv.at<cv::Vec3b>(0, 0)[0];
  const double tolerance = std::clamp(key->hue_tolerance_deg / 2.0, 0.0, kHueSteps / 2.0);
  const double s = std::ceil(key->min_saturation * 255.0), v = std::ceil(key->min_value * 255.0);
  const double low = hue - tolerance, high = hue + tolerance;
  cv::Mat mask;
  // The hue circle wraps at 180: a window across it is two ranges.
  cv::inRange(hsv, cv::Scalar(std::max(low, 0.0), s, v), cv::Scalar(std::min(high, kHueSteps - 1.0), 255, 255), mask);
  if (low < 0.0 || high > kHueSteps - 1.0) {
    cv::Mat wrapped;
    const double from = low < 0.0 ? low + kHueSteps : 0.0;
    const double to = low < 0.0 ? kHueSteps - 1.0 : high - kHueSteps;
    cv::inRange(hsv, cv::Scalar(from, s, v), cv::Scalar(to, 255, 255), wrapped);
    mask |= wrapped;
  }
  return mask;
}

std::vector<Candidate> find_candidates(const cv::Mat& frame, const cv::Mat& foreground, const CandidateOptions& options) {
  cv::Mat mask = foreground.clone();
  if (options.key) mask &= colour_mask(frame, options.key);
  cv::Mat labels, stats, centroids;
  const int count = cv::connectedComponentsWithStats(mask, labels, stats, centroids, 8, CV_32S);
  std::vector<Candidate> candidates;
  for (int label = 1; label < count; ++label) {
    const double area = stats.at<int>(label, cv::CC_STAT_AREA);
    if (area < options.min_area) continue;
    Candidate c;
    c.area = area;
    c.box = cv::Rect(stats.at<int>(label, cv::CC_STAT_LEFT), stats.at<int>(label, cv::CC_STAT_TOP),
                     stats.at<int>(label, cv::CC_STAT_WIDTH), stats.at<int>(label, cv::CC_STAT_HEIGHT));
    c.centroid = {centroids.at<double>(label, 0), centroids.at<double>(label, 1)};
    cv::Mat region = labels(c.box) == label;
    std::vector<std::vector<cv::Point>> contours;
    cv::findContours(region, contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE, c.box.tl());
    std::vector<cv::Point> outline;
    for (const auto& contour : contours) outline.insert(outline.end(), contour.begin(), contour.end());
    cv::Point2f centre;
    float radius = 0.0f;
    cv::minEnclosingCircle(outline, centre, radius);
    c.centre = {centre.x, centre.y};
    c.radius = radius;
    const cv::Scalar mean = cv::mean(frame(c.box), region);
    c.lab = lab_of({cv::saturate_cast<uchar>(mean[0]), cv::saturate_cast<uchar>(mean[1]), cv::saturate_cast<uchar>(mean[2])});
    candidates.push_back(c);
  }
  std::sort(candidates.begin(), candidates.end(), [](const Candidate& a, const Candidate& b) { return a.area > b.area; });
  return candidates;
}

}  // namespace crowd::acquire
