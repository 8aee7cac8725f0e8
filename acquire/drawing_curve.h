// Fig. 6's other source: a curve drawn as dark strokes on a light background (a scan, a sketch
// exported from a paint program) becomes a RawCurve.
//
// Steps: the image in grey; Otsu's threshold separates ink from paper; a small closing joins
// breaks in the stroke; the largest connected piece of ink is the curve (specks and other
// marks are counted and left out); Zhang–Suen thinning reduces it to a one-pixel skeleton; the
// skeleton is cleaned, pruned of spurs shorter than `spur_length` (or twice the stroke's width)
// and ordered into one path (acquire/skeleton_path.h: an open stroke from its smallest-x end, a
// closed one counter-clockwise from its smallest-x pixel, straight on through crossings); and the
// path is resampled evenly by arc length.
//
// Coordinates: pixel (u, v) goes to x = (u − origin.u)·pixel_size, y = (origin.v − v)·pixel_size
// (y up), z = 0: a 2D curve in the standard model's chain-root frame; sample i is at i / fps.
// Errors (InputError naming the image): not an image; no ink (or nothing but ink: no paper);
// a second piece of ink more than a quarter the size of the largest (two curves); a path that
// covers less than 60% of the thinned stroke (a branching drawing); ink that thins to fewer than
// 3 pixels; --pixel-size outside [1e-6, 1] m, --samples outside [3, 100000], --fps outside
// [0.001, 10000].
#pragma once
#include <filesystem>
#include <optional>

#include <glm/vec2.hpp>

#include "retarget/method/curve.h"

namespace crowd::acquire {

struct DrawingOptions {
  double pixel_size = 0.001;            // m per pixel, > 0
  std::optional<glm::dvec2> origin;     // px: where the chain root is; none: the image centre
  int samples = 60;                     // along the path, >= 3
  double fps = 30.0;                    // samples per second, > 0
  int spur_length = 12;                 // px (at least twice the stroke's width is used)
  retarget::StandardModel model;        // recorded with the curve
};

struct DrawingCurve {
  retarget::RawCurve curve;
  int ink_pieces = 0;     // connected pieces of ink found; all but the largest were left out
  int path_pixels = 0;    // skeleton pixels on the ordered path
  int skeleton_pixels = 0;  // of the thinned stroke: the rest were side branches, left out
  bool closed = false;
};

DrawingCurve curve_from_drawing(const std::filesystem::path& image, const DrawingOptions& options);

}  // namespace crowd::acquire
