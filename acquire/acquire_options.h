// The settings of an acquisition, as plain values (no OpenCV types), so the command line and
// scene code can fill them without seeing OpenCV. Each setting is explained where it is used:
// acquire/foreground.h, acquire/marker_candidates.h, acquire/match_cost.h,
// acquire/effector_tracker.h.
#pragma once
#include <array>
#include <optional>

namespace crowd::acquire {

enum class Subtractor { Mog2, Knn };

struct ForegroundOptions {
  Subtractor subtractor = Subtractor::Mog2;
  int learning_passes = 2;  // over the sequence; ignored with a background frame
  // MOG2: a pixel's modes that together hold this share of its history are background; a value
  // the pixel shows less often than 1 − this share is foreground. 0.7: whatever covers a pixel in
  // under 30% of the frames (a moving effector, a passing object) is found.
  double background_ratio = 0.7;
  double variance_threshold = 16.0;  // MOG2: squared Mahalanobis distance to a background mode
  double knn_distance = 400.0;       // KNN: squared distance to count as a background sample
  bool remove_shadows = true;        // pixels the model calls shadow are not foreground
  int open_radius = 1;               // px of the model: opening removes specks up to this radius
  int close_radius = 2;              // px of the model: closing fills pinholes and seams
  // The model runs on frames scaled down to at most this width (0: full size), a quarter of the
  // work at 1280×720; the mask is scaled back up a little generously, and the candidates'
  // outlines come from the full-resolution colour key.
  int model_width = 640;
};

struct ColourKey {
  std::array<unsigned char, 3> bgr{0, 0, 0};  // the marker's colour as the frames show it (sRGB)
  double hue_tolerance_deg = 20.0;
  double min_saturation = 0.35;  // 0 … 1
  double min_value = 0.12;       // 0 … 1
};

struct CandidateOptions {
  std::optional<ColourKey> key;
  double min_area = 12.0;  // px: smaller regions are noise
};

struct MatchCostOptions {
  // A marker's area changes as its bone covers more or less of it, its mean colour hardly at all
  // under one light: these tolerances let those changes through and little else.
  double area_tolerance = 1.3;     // factor, > 1
  double colour_tolerance = 8.0;   // ΔE, > 0
  double gate = 18.5;
  // A candidate more than this many times the track's area is never matched: the marker merged
  // with another thing of its colour (two markers side by side make twice the area, which the
  // soft area term alone would let through), and the frame is bridged.
  double max_area_growth = 1.6;
};

enum class MotionModel { Velocity, Acceleration };

struct TrackerOptions {
  MotionModel model = MotionModel::Velocity;
  // Both in marker radii, so that their ratio (the filter's tracking index, here 10) and with it
  // the filter's damping is the same for near and far cameras: lower, and the velocity lags a
  // turn; higher, and it overshoots after one, which throws a bridge off.
  double process_noise = 0.5;        // radii per frame² (velocity) or per frame³ (acceleration)
  double measurement_noise = 0.05;   // radii: standard deviation of a candidate's centre
  double start_speed = 2.0;        // marker radii per frame: the first velocity's uncertainty
  int max_missed = 8;              // frames a gap may last and still be bridged
  MatchCostOptions cost;
};

struct AcquireOptions {
  ForegroundOptions foreground;
  CandidateOptions candidates;
  TrackerOptions tracker;
};

}  // namespace crowd::acquire
