// Frames made here, for the acquisition's unit tests: a textured background (so a background
// model has something to learn) and shaded discs standing in for markers.
#pragma once
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "acquire/frame_sequence.h"
#include "tests/support/scratch_folder.h"

namespace crowd::test {

// Grey paper with soft blotches: every pixel a little different, the same for one seed.
inline cv::Mat textured_background(cv::Size size, unsigned seed = 3) {
  cv::Mat noise(size, CV_8UC3);
  cv::RNG rng(seed);
  rng.fill(noise, cv::RNG::UNIFORM, cv::Scalar(90, 95, 100), cv::Scalar(150, 150, 150));
  cv::Mat smooth;
  cv::GaussianBlur(noise, smooth, cv::Size(0, 0), 3.0);
  return smooth;
}

// A filled disc, brighter at the top-left like a lit sphere.
inline void draw_marker(cv::Mat& image, cv::Point2d centre, double radius, cv::Scalar bgr) {
  const int shift = 4;  // sub-pixel centres
  const double scale = 1 << shift;
  cv::circle(image, cv::Point(static_cast<int>(std::lround(centre.x * scale)), static_cast<int>(std::lround(centre.y * scale))),
             static_cast<int>(std::lround(radius * scale)), bgr, cv::FILLED, cv::LINE_AA, shift);
  cv::circle(image,
             cv::Point(static_cast<int>(std::lround((centre.x - 0.3 * radius) * scale)),
                       static_cast<int>(std::lround((centre.y - 0.3 * radius) * scale))),
             static_cast<int>(std::lround(0.35 * radius * scale)), bgr * 1.15, cv::FILLED, cv::LINE_AA, shift);
}

// A marker on a background at each of `path`'s positions.
inline acquire::FrameSequence moving_marker(const std::vector<cv::Point2d>& path, cv::Size size, double radius,
                                            cv::Scalar bgr) {
  acquire::FrameSequence sequence;
  sequence.source = "synthetic";
  const cv::Mat background = textured_background(size);
  for (std::size_t i = 0; i < path.size(); ++i) {
    cv::Mat frame = background.clone();
    draw_marker(frame, path[i], radius, bgr);
    sequence.frames.push_back(frame);
    sequence.numbers.push_back(static_cast<int>(i));
    sequence.names.push_back("synthetic frame " + std::to_string(i));
  }
  return sequence;
}

// `count` positions around a circle, starting at angle 0 (rightmost), counter-clockwise on screen.
inline std::vector<cv::Point2d> circle_path(cv::Point2d centre, double radius, int count, double turns = 1.0) {
  std::vector<cv::Point2d> path;
  for (int i = 0; i < count; ++i) {
    const double a = 2.0 * CV_PI * turns * i / count;
    path.push_back(centre + radius * cv::Point2d(std::cos(a), -std::sin(a)));
  }
  return path;
}


}  // namespace crowd::test
