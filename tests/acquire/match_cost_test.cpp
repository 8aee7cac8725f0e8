#include "acquire/match_cost.h"

#include <cmath>

#include <gtest/gtest.h>

namespace crowd::acquire {
namespace {

Candidate candidate_at(cv::Point2d centre, double area, cv::Vec3d lab) {
  Candidate c;
  c.centre = centre;
  c.area = area;
  c.lab = lab;
  return c;
}

TEST(MatchCost, EachTermIsItsSquaredNormalisedDeviation) {
  MatchCostOptions options;
  options.area_tolerance = 1.5;
  options.colour_tolerance = 12.0;
  const TrackAppearance track{100.0, {50.0, 10.0, -20.0}};
  // Residual (3, 4) under S = diag(1, 4): 9 + 16 / 4 = 13.
  const cv::Matx22d innovation(1.0, 0.0, 0.0, 4.0);
  const MatchCost cost = match_cost(candidate_at({13.0, 24.0}, 150.0, {50.0, 10.0 + 12.0, -20.0}), {10.0, 20.0}, innovation,
                                    track, options);
  EXPECT_NEAR(cost.distance, 13.0, 1e-12);
  EXPECT_NEAR(cost.area, 1.0, 1e-12);    // 1.5 times the area
  EXPECT_NEAR(cost.colour, 1.0, 1e-12);  // 12 ΔE off
  EXPECT_NEAR(cost.total(), 15.0, 1e-12);
  // Smaller by the same factor costs the same: the area term is symmetric on a log scale.
  EXPECT_NEAR(match_cost(candidate_at({10.0, 20.0}, 100.0 / 1.5, track.lab), {10.0, 20.0}, innovation, track, options).area, 1.0, 1e-12);
  // A correlated covariance: the distance is Mahalanobis, not Euclidean.
  const cv::Matx22d correlated(4.0, 3.0, 3.0, 4.0);
  const double along = match_cost(candidate_at({12.0, 22.0}, 100.0, track.lab), {10.0, 20.0}, correlated, track, options).distance;
  const double across = match_cost(candidate_at({12.0, 18.0}, 100.0, track.lab), {10.0, 20.0}, correlated, track, options).distance;
  EXPECT_NEAR(along, 8.0 / 7.0, 1e-12);  // (2,2) S⁻¹ (2,2) with S⁻¹ = [4 -3; -3 4] / 7
  EXPECT_NEAR(across, 8.0, 1e-12);       // (2,-2): 56 / 7
}

TEST(MatchCost, AppearanceOutweighsASmallLeadInDistance) {
  // A distractor nearer the prediction, twice the marker's size and a yellower green (ΔE 37),
  // loses to the marker a little farther off, and on its own fails the gate: what a
  // nearest-neighbour match would get wrong. Default tolerances.
  const TrackAppearance track{400.0, {70.0, -60.0, 50.0}};
  const cv::Matx22d innovation(25.0, 0.0, 0.0, 25.0);
  const MatchCostOptions options;
  const MatchCost marker = match_cost(candidate_at({110.0, 100.0}, 420.0, {69.0, -58.0, 49.0}), {100.0, 100.0}, innovation, track, options);
  const MatchCost distractor =
      match_cost(candidate_at({102.0, 100.0}, 800.0, {80.0, -35.0, 75.0}), {100.0, 100.0}, innovation, track, options);
  EXPECT_LT(distractor.distance, marker.distance);
  EXPECT_LT(marker.total(), distractor.total());
  EXPECT_LE(marker.total(), options.gate);
  EXPECT_GT(distractor.total(), options.gate);
}

}  // namespace
}  // namespace crowd::acquire
