// Tracking the end effector through a sequence (paper II.B.1 step (2)): a Kalman filter predicts
// where the effector will be, the cost function (acquire/match_cost.h) matches one candidate per
// frame to that prediction, and a frame without an acceptable candidate is bridged.
//
// - Motion model: constant velocity (state x, y, vx, vy; white-noise acceleration) or constant
//   acceleration (adds ax, ay; white-noise jerk), in pixels and frames. The noise is scaled by
//   the marker's size in the image, so one setting suits near and far cameras alike:
//   `process_noise` is the standard deviation of the acceleration (jerk) per frame and
//   `measurement_noise` that of a candidate's centre, both in marker radii.
// - Start: every candidate (up to 8, largest first) of each of the first 3 frames that have
//   candidates starts a track, at rest with a velocity uncertainty of `start_speed` marker radii
//   per frame; the track matched in the most frames wins (another moving thing leaves the
//   picture or the chain's reach, or is lost), then the one of lower mean cost, then, between
//   equally good ones, the one that started on the candidate nearest the key's colour.
// - Matching: the candidate of least cost within the gate (acquire/match_cost.h), never one
//   more than max_area_growth times the track's area (a merge with another thing of the marker's
//   colour).
// - Misses: the filter coasts on its prediction. A gap of at most `max_missed` frames between two
//   matches is bridged, afterwards, by fusing the forward prediction of the position with a
//   backward one from the matches after the gap, each weighted by its certainty: the bridge
//   follows the line the effector came in on and, nearer the far side, the line it left on, so a
//   cusp hidden in the gap is kept (fusing the velocities too would round it off). On a steady
//   bend the bridge runs a little outside it, by about the bend's bulge over its tangents.
//   A longer gap means the track was lost: that is reported (FrameTrack::state Lost and
//   TrackResult::lost_at), never filled in. Frames before the first match and after the last are
//   not tracked and not extrapolated.
// - Positions written out: a matched frame's candidate centre (the measurement itself; the
//   filtered state would lag at a cusp), a bridged frame's smoothed prediction.
#pragma once
#include <optional>
#include <vector>

#include <opencv2/core/matx.hpp>
#include <opencv2/core/types.hpp>

#include "acquire/marker_candidates.h"
#include "acquire/match_cost.h"

namespace crowd::acquire {

enum class TrackState {
  Untracked,  // before the first match or after the last
  Matched,    // a candidate was matched
  Bridged,    // a miss inside a gap of at most max_missed frames
  Lost,       // a miss in a longer gap
};

struct FrameTrack {
  int number = 0;  // the frame's number
  TrackState state = TrackState::Untracked;
  cv::Point2d position;           // px: the measurement (Matched) or the bridge (Bridged)
  std::optional<cv::Point2d> predicted;  // px: the filter's prediction for this frame
  cv::Matx22d innovation = cv::Matx22d::zeros();  // px²: its covariance (S) where predicted
  int chosen = -1;                // index into the frame's candidates, -1: none
  std::optional<MatchCost> cost;  // of the chosen candidate
};

struct TrackResult {
  std::vector<FrameTrack> frames;  // one per frame of the sequence
  std::optional<int> lost_at;      // index of the first frame of the first gap too long to bridge
  int first_match = -1, last_match = -1;  // frame indices; -1: nothing matched
  int matched = 0, bridged = 0;
  double mean_cost = 0.0;  // of the matches after the first
};

// `candidates[i]` are frame i's (acquire/marker_candidates.h); `numbers[i]` its frame number
// (increasing; the gaps between numbers are the time steps). `key` breaks ties between starts.
TrackResult track_effector(const std::vector<std::vector<Candidate>>& candidates, const std::vector<int>& numbers,
                           const std::optional<ColourKey>& key, const TrackerOptions& options);

}  // namespace crowd::acquire
