// The cost of matching a candidate to the tracked effector (paper II.B.1 step (2): "cost
// function-based matching"). Three squared, normalised deviations, each about 1 for a typical
// honest difference, summed:
//
//   cost = d²  +  (ln(A / A_track) / ln(area_tolerance))²  +  (ΔE / colour_tolerance)²
//
// - d²: the squared Mahalanobis distance of the candidate's centre from the Kalman prediction
//   under the innovation covariance S (how far off the prediction is, in its own uncertainty);
// - the area term: the candidate's area A against the track's, on a log scale (a candidate
//   area_tolerance times larger or smaller costs 1; default 1.3);
// - the colour term: the CIE76 colour difference ΔE between the candidate's mean L*a*b* colour
//   and the track's (colour_tolerance ΔE costs 1; default 8).
// A candidate is accepted when its cost is at most `gate`; the default, 18.5, is the 99.9% point
// of χ² with four degrees of freedom (two of position, one each of area and colour), so an honest
// match fails the gate about once in a thousand frames. The lowest-cost accepted candidate wins.
// Apart from the cost, a candidate more than max_area_growth times the track's area is refused
// (acquire/effector_tracker.h).
#pragma once
#include <opencv2/core/matx.hpp>
#include <opencv2/core/types.hpp>

#include "acquire/marker_candidates.h"

namespace crowd::acquire {

// What the track looks like (running averages over its matches).
struct TrackAppearance {
  double area = 0.0;  // px, > 0
  cv::Vec3d lab;
};

struct MatchCost {
  double distance = 0.0;  // d²
  double area = 0.0;      // the area term
  double colour = 0.0;    // the colour term
  double total() const { return distance + area + colour; }
};

MatchCost match_cost(const Candidate& candidate, cv::Point2d predicted, const cv::Matx22d& innovation,
                     const TrackAppearance& track, const MatchCostOptions& options);

}  // namespace crowd::acquire
