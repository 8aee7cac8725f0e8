#include "acquire/effector_tracker.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <opencv2/video/tracking.hpp>

namespace crowd::acquire {
namespace {

// The tracks tried from each of the first frames' candidates (largest first): enough for a
// marker among a few other moving things of its colour, and for a marker that shows only from
// the second or third frame on.
constexpr int kMaxStarts = 8;
constexpr int kStartFrames = 3;

// How quickly the track's appearance follows its matches: a marker's area changes as it turns
// and is partly hidden; a running mean over a few frames follows that without jumping.
constexpr double kAppearanceRate = 0.3;

int state_size(MotionModel model) { return model == MotionModel::Velocity ? 4 : 6; }

// x' = F x over dt frames, and the discrete white-noise process covariance Q = σ² G Gᵀ, per axis
// G = (dt²/2, dt) for the velocity model, (dt³/6, dt²/2, dt) for the acceleration model.
void set_dynamics(cv::KalmanFilter& kf, MotionModel model, double dt, double sigma) {
  const int n = state_size(model);
  const int order = n / 2;  // 2: position, velocity; 3: + acceleration
  cv::Mat F = cv::Mat::eye(n, n, CV_64F);
  std::vector<double> g(static_cast<std::size_t>(order));
  for (int k = 0; k < order; ++k) {
    // g[k]: dt^(order-k) / (order-k)!, the effect of one unit of the noise on derivative k.
    const int power = order - k;
    g[static_cast<std::size_t>(k)] = std::pow(dt, power) / std::tgamma(power + 1.0);
  }
  for (int axis = 0; axis < 2; ++axis)
    for (int row = 0; row < order; ++row)
      for (int col = row + 1; col < order; ++col)
        F.at<double>(row * 2 + axis, col * 2 + axis) = std::pow(dt, col - row) / std::tgamma(col - row + 1.0);
  cv::Mat Q = cv::Mat::zeros(n, n, CV_64F);
  for (int axis = 0; axis < 2; ++axis)
    for (int row = 0; row < order; ++row)
      for (int col = 0; col < order; ++col)
        Q.at<double>(row * 2 + axis, col * 2 + axis) = sigma * sigma * g[static_cast<std::size_t>(row)] * g[static_cast<std::size_t>(col)];
  F.copyTo(kf.transitionMatrix);
  Q.copyTo(kf.processNoiseCov);
}

cv::KalmanFilter make_filter(const TrackerOptions& options, cv::Point2d at, double radius) {
  const int n = state_size(options.model);
  cv::KalmanFilter kf(n, 2, 0, CV_64F);
  kf.measurementMatrix = cv::Mat::zeros(2, n, CV_64F);
  kf.measurementMatrix.at<double>(0, 0) = 1.0;
  kf.measurementMatrix.at<double>(1, 1) = 1.0;
  const double noise = options.measurement_noise * radius;
  kf.measurementNoiseCov = cv::Mat::eye(2, 2, CV_64F) * (noise * noise);
  kf.statePost = cv::Mat::zeros(n, 1, CV_64F);
  kf.statePost.at<double>(0) = at.x;
  kf.statePost.at<double>(1) = at.y;
  kf.errorCovPost = cv::Mat::zeros(n, n, CV_64F);
  kf.errorCovPost.at<double>(0, 0) = kf.errorCovPost.at<double>(1, 1) = noise * noise;
  const double speed = options.start_speed * radius;
  for (int k = 2; k < n; ++k) kf.errorCovPost.at<double>(k, k) = speed * speed;
  return kf;
}

cv::Matx22d innovation_of(const cv::KalmanFilter& kf) {
  const cv::Mat S = kf.measurementMatrix * kf.errorCovPre * kf.measurementMatrix.t() + kf.measurementNoiseCov;
  return cv::Matx22d(S.at<double>(0, 0), S.at<double>(0, 1), S.at<double>(1, 0), S.at<double>(1, 1));
}

void correct(cv::KalmanFilter& kf, cv::Point2d z) {
  cv::Mat measurement = (cv::Mat_<double>(2, 1) << z.x, z.y);
  kf.correct(measurement);
}

struct Prior {
  cv::Mat state, covariance;
};

void set_measurement_noise(cv::KalmanFilter& kf, const TrackerOptions& options, double radius) {
  const double noise = options.measurement_noise * radius;
  kf.measurementNoiseCov = cv::Mat::eye(2, 2, CV_64F) * (noise * noise);
}

// The track that starts on candidate `start` of frame `start_frame`.
TrackResult follow(const std::vector<std::vector<Candidate>>& candidates, const std::vector<int>& numbers,
                   int start_frame, int start, const TrackerOptions& options) {
  const int n = static_cast<int>(candidates.size());
  TrackResult result;
  result.frames.resize(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) result.frames[static_cast<std::size_t>(i)].number = numbers[static_cast<std::size_t>(i)];

  std::vector<Prior> forward(static_cast<std::size_t>(n));
  double total_cost = 0.0;
  std::optional<cv::KalmanFilter> kf;
  TrackAppearance appearance;
  double radius = 0.0;
  int misses = 0, previous = -1;
  for (int i = 0; i < n; ++i) {
    auto& frame = result.frames[static_cast<std::size_t>(i)];
    const auto& here = candidates[static_cast<std::size_t>(i)];
    if (!kf) {
      if (i < start_frame || here.empty()) continue;
      frame.chosen = start;
      const Candidate& c = here[static_cast<std::size_t>(frame.chosen)];
      radius = std::max(c.radius, 1.0);
      appearance = {c.area, c.lab};
      kf = make_filter(options, c.centre, radius);
      frame.state = TrackState::Matched;
      frame.position = c.centre;
      result.first_match = result.last_match = previous = i;
      ++result.matched;
      continue;
    }
    const double dt = numbers[static_cast<std::size_t>(i)] - numbers[static_cast<std::size_t>(previous)];
    previous = i;
    set_dynamics(*kf, options.model, dt, options.process_noise * radius);
    set_measurement_noise(*kf, options, radius);
    kf->predict();
    frame.predicted = cv::Point2d(kf->statePre.at<double>(0), kf->statePre.at<double>(1));
    frame.innovation = innovation_of(*kf);
    double best = std::numeric_limits<double>::infinity();
    for (int c = 0; c < static_cast<int>(here.size()); ++c) {
      const Candidate& candidate = here[static_cast<std::size_t>(c)];
      // Much larger than the track: the marker merged with something of its colour; its centre
      // would be neither's, so the frame is bridged instead.
      if (candidate.area > options.cost.max_area_growth * appearance.area) continue;
      const MatchCost cost = match_cost(candidate, *frame.predicted, frame.innovation, appearance, options.cost);
      if (cost.total() <= options.cost.gate && cost.total() < best) {
        best = cost.total();
        frame.chosen = c;
        frame.cost = cost;
      }
    }
    if (frame.chosen >= 0) {
      const Candidate& c = here[static_cast<std::size_t>(frame.chosen)];
      correct(*kf, c.centre);
      total_cost += best;
      frame.state = TrackState::Matched;
      frame.position = c.centre;
      appearance.area += kAppearanceRate * (c.area - appearance.area);
      appearance.lab += kAppearanceRate * (c.lab - appearance.lab);
      radius += kAppearanceRate * (std::max(c.radius, 1.0) - radius);
      result.last_match = i;
      ++result.matched;
      misses = 0;
      continue;
    }
    forward[static_cast<std::size_t>(i)] = {kf->statePre.clone(), kf->errorCovPre.clone()};
    // No correction: predict() has already made its prediction the filter's state.
    frame.state = TrackState::Bridged;
    if (++misses > options.max_missed) {
      result.lost_at = i - misses + 1;
      for (int k = *result.lost_at; k <= i; ++k) result.frames[static_cast<std::size_t>(k)].state = TrackState::Lost;
      break;
    }
  }
  result.mean_cost = result.matched > 1 ? total_cost / (result.matched - 1) : 0.0;
  // Misses after the last match have no far side to bridge to.
  for (int i = result.last_match + 1; i < n; ++i)
    if (result.frames[static_cast<std::size_t>(i)].state == TrackState::Bridged)
      result.frames[static_cast<std::size_t>(i)].state = TrackState::Untracked;
  if (result.last_match < 0) return result;

  // Backward filter over the matches, from the last one, for the two-filter bridge.
  const Candidate& last = candidates[static_cast<std::size_t>(result.last_match)]
                                    [static_cast<std::size_t>(result.frames[static_cast<std::size_t>(result.last_match)].chosen)];
  cv::KalmanFilter backward = make_filter(options, last.centre, radius);
  for (int i = result.last_match - 1; i >= result.first_match; --i) {
    auto& frame = result.frames[static_cast<std::size_t>(i)];
    const double dt = numbers[static_cast<std::size_t>(i + 1)] - numbers[static_cast<std::size_t>(i)];
    set_dynamics(backward, options.model, -dt, options.process_noise * radius);
    set_measurement_noise(backward, options, radius);
    backward.predict();
    if (frame.state == TrackState::Matched) {
      correct(backward, frame.position);
      continue;
    }
    // Bridged: fuse the two predictions of the position by their information (inverse
    // covariances). Only the position: across a cusp the two velocities disagree by design, and
    // fusing them would drag the position off both predictions.
    const Prior& f = forward[static_cast<std::size_t>(i)];
    const cv::Mat info_f = f.covariance(cv::Rect(0, 0, 2, 2)).inv(cv::DECOMP_SVD);
    const cv::Mat info_b = backward.errorCovPre(cv::Rect(0, 0, 2, 2)).inv(cv::DECOMP_SVD);
    const cv::Mat covariance = (info_f + info_b).inv(cv::DECOMP_SVD);
    const cv::Mat position = covariance * (info_f * f.state.rowRange(0, 2) + info_b * backward.statePre.rowRange(0, 2));
    frame.position = {position.at<double>(0), position.at<double>(1)};
    ++result.bridged;
  }
  return result;
}

}  // namespace

TrackResult track_effector(const std::vector<std::vector<Candidate>>& candidates, const std::vector<int>& numbers,
                           const std::optional<ColourKey>& key, const TrackerOptions& options) {
  // Every candidate of the first frames that have any starts a track; the one matched in the
  // most frames is the effector's (something that merely passes through leaves, or is lost),
  // then the cheaper, then the one whose start is nearest the key's colour.
  std::optional<TrackResult> best;
  double best_colour = 0.0;
  int start_frames = 0;
  for (int frame = 0; frame < static_cast<int>(candidates.size()) && start_frames < kStartFrames; ++frame) {
    const auto& here = candidates[static_cast<std::size_t>(frame)];
    if (here.empty()) continue;
    ++start_frames;
    for (int start = 0; start < std::min<int>(static_cast<int>(here.size()), kMaxStarts); ++start) {
      TrackResult track = follow(candidates, numbers, frame, start, options);
      const double colour = key ? cv::norm(here[static_cast<std::size_t>(start)].lab - lab_of(key->bgr)) : 0.0;
      const auto tied = [&] { return std::abs(track.mean_cost - best->mean_cost) <= 1e-9 * (1.0 + best->mean_cost); };
      const bool better = !best || track.matched > best->matched ||
                          (track.matched == best->matched &&
                           (tied() ? colour < best_colour : track.mean_cost < best->mean_cost));
      if (better) {
        best = std::move(track);
        best_colour = colour;
      }
    }
  }
  return best ? *best : follow(candidates, numbers, 0, -1, options);
}

}  // namespace crowd::acquire
