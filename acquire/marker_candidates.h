// The candidates for the end effector in one frame: the connected regions of the foreground
// (acquire/foreground.h) that have the marker's colour, each with its area, centre and mean
// colour (paper II.B.1: the moving object's terminal effector is found among what moves).
//
// The colour key keeps a moving pixel when its hue is within `hue_tolerance_deg` of the marker's
// and it is saturated and bright enough to have a hue at all, so a shaded sphere keeps its dark
// side and a grey or skin-coloured bone does not join it. Without a key every moving region is a
// candidate (the moving object is the effector itself).
//
// A candidate's `centre` is the centre of the smallest circle enclosing its region: a round
// marker whose rim is partly hidden (by the bone that ends in it, by an occluder) keeps its true
// centre as long as more than half of its outline shows, where the centroid would shift.
#pragma once
#include <array>
#include <optional>
#include <vector>

#include <opencv2/core/mat.hpp>
#include <opencv2/core/matx.hpp>
#include <opencv2/core/types.hpp>

#include "acquire/acquire_options.h"

namespace crowd::acquire {

struct Candidate {
  cv::Point2d centre;    // px, image coordinates (x right, y down; pixel centres at integers)
  double radius = 0.0;   // px, of the enclosing circle
  cv::Point2d centroid;  // px, of the region's pixels
  double area = 0.0;     // px
  cv::Vec3d lab;         // mean colour, CIE L*a*b* (L 0 … 100)
  cv::Rect box;
};

// The pixels of `frame` (CV_8UC3) that pass the key (255), the whole image without one.
cv::Mat colour_mask(const cv::Mat& frame, const std::optional<ColourKey>& key);

// Candidates in `foreground` (CV_8UC1, acquire/foreground.h) of `frame`, largest first.
std::vector<Candidate> find_candidates(const cv::Mat& frame, const cv::Mat& foreground, const CandidateOptions& options);

// The CIE L*a*b* colour of one 8-bit BGR colour.
cv::Vec3d lab_of(std::array<unsigned char, 3> bgr);

}  // namespace crowd::acquire
