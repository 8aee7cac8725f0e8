#include "acquire/match_cost.h"

#include <cmath>

#include <opencv2/core.hpp>

namespace crowd::acquire {

MatchCost match_cost(const Candidate& candidate, cv::Point2d predicted, const cv::Matx22d& innovation,
                     const TrackAppearance& track, const MatchCostOptions& options) {
  MatchCost cost;
  const cv::Vec2d residual(candidate.centre.x - predicted.x, candidate.centre.y - predicted.y);
  cost.distance = residual.dot(innovation.inv(cv::DECOMP_CHOLESKY) * residual);
  const double area_ratio = std::log(candidate.area / track.area) / std::log(options.area_tolerance);
  cost.area = area_ratio * area_ratio;
  const double colour = cv::norm(candidate.lab - track.lab) / options.colour_tolerance;
  cost.colour = colour * colour;
  return cost;
}

}  // namespace crowd::acquire
