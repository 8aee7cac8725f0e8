// A thinned stroke (a one-pixel skeleton, as cv::ximgproc::thinning leaves it) ordered into one
// path of pixels, for curves drawn on paper (acquire/drawing_curve.h).
//
// The skeleton is cleaned first: the corners of the two-pixel staircases thinning leaves on
// diagonals are removed (each pixel whose neighbours stay connected without it), so that a line's
// pixels have two neighbours, ends one and only junctions three or more; then branches shorter
// than `spur_length` from an end to a junction (the whiskers thinning grows at corners) are
// pruned. What remains is read as a graph: junctions (groups of junction pixels, with groups
// joined by a run of at most `merge_length` pixels counted as one: an X crossing of thick strokes
// thins into two Ts joined by a run about as long as the strokes are wide) and the runs of pixels
// between them.
//
// The path: an open stroke starts at its end with the smallest x (the paper's smallest-x rule),
// a closed one at its smallest-x pixel heading down the image (counter-clockwise with y up);
// at every junction it goes on along the run that continues its direction most nearly, so a
// figure eight is walked through its crossing, each lobe once. It ends at a stroke end, or back
// at its start.
#pragma once
#include <vector>

#include <opencv2/core/mat.hpp>
#include <opencv2/core/types.hpp>

namespace crowd::acquire {

struct SkeletonPath {
  std::vector<cv::Point> pixels;  // in walking order; a closed path does not repeat its start
  bool closed = false;
  int skeleton_pixels = 0;        // after cleaning: those the path left out were side branches
};

// `skeleton`: CV_8UC1, non-zero on the skeleton's pixels. An empty skeleton gives an empty path.
SkeletonPath order_skeleton(const cv::Mat& skeleton, int spur_length, int merge_length);

}  // namespace crowd::acquire
