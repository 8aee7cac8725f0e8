#include "acquire/effector_tracker.h"

#include <cmath>

#include <gtest/gtest.h>

namespace crowd::acquire {
namespace {

constexpr double kRadius = 10.0;
const cv::Vec3d kGreen{70.0, -60.0, 50.0};

Candidate marker_at(cv::Point2d centre, double radius = kRadius, cv::Vec3d lab = kGreen) {
  Candidate c;
  c.centre = c.centroid = centre;
  c.radius = radius;
  c.area = CV_PI * radius * radius;
  c.lab = lab;
  return c;
}

// A marker going round a circle of 120 px in 48 frames (about 16 px a frame).
std::vector<cv::Point2d> circle(int count = 48) {
  std::vector<cv::Point2d> path;
  for (int i = 0; i < count; ++i) {
    const double a = 2.0 * CV_PI * i / count;
    path.push_back({320.0 + 120.0 * std::cos(a), 240.0 - 120.0 * std::sin(a)});
  }
  return path;
}

std::vector<int> numbers(int count) {
  std::vector<int> n;
  for (int i = 0; i < count; ++i) n.push_back(i);
  return n;
}

std::vector<std::vector<Candidate>> seen(const std::vector<cv::Point2d>& path) {
  std::vector<std::vector<Candidate>> frames;
  for (const auto& p : path) frames.push_back({marker_at(p)});
  return frames;
}

TEST(EffectorTracker, FollowsAMarkerAndWritesTheMeasurementsThemselves) {
  const auto path = circle();
  const TrackResult track = track_effector(seen(path), numbers(48), std::nullopt, TrackerOptions{});
  ASSERT_EQ(track.frames.size(), 48u);
  EXPECT_EQ(track.matched, 48);
  EXPECT_EQ(track.bridged, 0);
  EXPECT_FALSE(track.lost_at);
  for (std::size_t i = 0; i < path.size(); ++i) {
    EXPECT_EQ(track.frames[i].state, TrackState::Matched);
    EXPECT_EQ(track.frames[i].position, path[i]);  // not the filtered state, which lags
  }
  // The prediction is close: the filter has learned the motion.
  EXPECT_LT(cv::norm(*track.frames[40].predicted - path[40]), 3.0);
}

TEST(EffectorTracker, BridgesAShortGapWithBothSidesOfIt) {
  const auto path = circle();
  auto frames = seen(path);
  for (int i = 20; i < 25; ++i) frames[static_cast<std::size_t>(i)].clear();  // hidden for 5 frames
  const TrackResult track = track_effector(frames, numbers(48), std::nullopt, TrackerOptions{});
  EXPECT_EQ(track.matched, 43);
  EXPECT_EQ(track.bridged, 5);
  double worst = 0.0, coasting = 0.0;
  for (int i = 20; i < 25; ++i) {
    const auto& f = track.frames[static_cast<std::size_t>(i)];
    EXPECT_EQ(f.state, TrackState::Bridged);
    worst = std::max(worst, cv::norm(f.position - path[static_cast<std::size_t>(i)]));
    coasting = std::max(coasting, cv::norm(*f.predicted - path[static_cast<std::size_t>(i)]));
  }
  // Coasting on the forward prediction drifts off the bend; the bridge from both sides stays
  // within a little more than the arc's bulge over the tangents that meet in the middle.
  EXPECT_LT(worst, 0.5 * coasting);
  EXPECT_LT(worst, 11.0);
}

TEST(EffectorTracker, ABridgeKeepsACuspHiddenInTheGap) {
  // Straight in, a sharp turn (135°) at frame 22, straight out: the turn is hidden for frames
  // 20–24. The bridge goes on along each side's line and keeps the turning point.
  std::vector<cv::Point2d> path;
  for (int i = 0; i <= 22; ++i) path.push_back({100.0 + 15.0 * i, 200.0});
  for (int i = 1; i < 20; ++i) path.push_back(path[22] + i * cv::Point2d(-10.6, -10.6));
  auto frames = seen(path);
  for (int i = 20; i < 25; ++i) frames[static_cast<std::size_t>(i)].clear();
  const TrackResult track = track_effector(frames, numbers(static_cast<int>(path.size())), std::nullopt, TrackerOptions{});
  EXPECT_EQ(track.bridged, 5);
  EXPECT_LT(cv::norm(track.frames[22].position - path[22]), 3.0) << "the corner";
  for (int i = 20; i < 25; ++i)
    EXPECT_LT(cv::norm(track.frames[static_cast<std::size_t>(i)].position - path[static_cast<std::size_t>(i)]), 6.0) << i;
}

TEST(EffectorTracker, AGapLongerThanTheBoundLosesTheTrack) {
  auto frames = seen(circle());
  TrackerOptions options;
  options.max_missed = 4;
  for (int i = 10; i < 14; ++i) frames[static_cast<std::size_t>(i)].clear();
  EXPECT_FALSE(track_effector(frames, numbers(48), std::nullopt, options).lost_at) << "4 missed frames are bridged";
  frames[14].clear();
  const TrackResult lost = track_effector(frames, numbers(48), std::nullopt, options);
  ASSERT_TRUE(lost.lost_at);
  EXPECT_EQ(*lost.lost_at, 10);
  EXPECT_EQ(lost.frames[10].state, TrackState::Lost);
  EXPECT_EQ(lost.last_match, 9);
}

TEST(EffectorTracker, FramesBeforeTheFirstAndAfterTheLastMatchAreNotTracked) {
  auto frames = seen(circle());
  for (int i : {0, 1, 45, 46, 47}) frames[static_cast<std::size_t>(i)].clear();
  const TrackResult track = track_effector(frames, numbers(48), std::nullopt, TrackerOptions{});
  EXPECT_EQ(track.first_match, 2);
  EXPECT_EQ(track.last_match, 44);
  for (int i : {0, 1, 45, 46, 47}) EXPECT_EQ(track.frames[static_cast<std::size_t>(i)].state, TrackState::Untracked) << i;
  EXPECT_FALSE(track.lost_at);
  EXPECT_EQ(track.bridged, 0);
}

TEST(EffectorTracker, RejectsADistractorWhileTheMarkerIsHidden) {
  // While the marker is hidden, a larger object of another green passes through the very spot
  // the filter predicts: the appearance terms keep it out and the frames are bridged.
  const auto path = circle();
  auto frames = seen(path);
  for (int i = 30; i < 33; ++i) {
    frames[static_cast<std::size_t>(i)].clear();
    frames[static_cast<std::size_t>(i)].push_back(marker_at(path[static_cast<std::size_t>(i)], 1.6 * kRadius, {78.0, -40.0, 72.0}));
  }
  const TrackResult track = track_effector(frames, numbers(48), std::nullopt, TrackerOptions{});
  for (int i = 30; i < 33; ++i) EXPECT_EQ(track.frames[static_cast<std::size_t>(i)].state, TrackState::Bridged) << i;
  EXPECT_EQ(track.matched, 45);
}

TEST(EffectorTracker, TheStartIsTheCandidateWhoseTrackLasts) {
  // Frame 0 also shows a larger ball of the key's very colour that is gone the next frame: the
  // track that starts on it is lost, the marker's lasts.
  auto frames = seen(circle());
  frames[0].insert(frames[0].begin(), marker_at({50.0, 50.0}, 30.0, kGreen));
  ColourKey key;
  key.bgr = {40, 200, 60};
  for (const auto& with : {std::optional<ColourKey>(key), std::optional<ColourKey>()}) {
    const TrackResult track = track_effector(frames, numbers(48), with, TrackerOptions{});
    EXPECT_EQ(track.frames[0].chosen, 1);
    EXPECT_EQ(track.matched, 48);
  }
}

TEST(EffectorTracker, TwoEquallyGoodStartsAreDecidedByTheKey) {
  // Two markers on the same path, one reddish: every track is as long and as cheap.
  auto frames = seen(circle());
  for (auto& frame : frames) frame.push_back(marker_at(frame.front().centre, kRadius, {60.0, 40.0, 30.0}));
  ColourKey red;
  red.bgr = {60, 60, 200};
  EXPECT_EQ(track_effector(frames, numbers(48), red, TrackerOptions{}).frames[0].chosen, 1);
  ColourKey green;
  green.bgr = {40, 200, 60};
  EXPECT_EQ(track_effector(frames, numbers(48), green, TrackerOptions{}).frames[0].chosen, 0);
}

TEST(EffectorTracker, ACostExactlyAtTheGateIsAccepted) {
  const auto path = circle();
  auto frames = seen(path);
  frames[20] = {marker_at(path[20] + cv::Point2d(6.0, 0.0), 1.2 * kRadius)};
  TrackerOptions options;
  const TrackResult reference = track_effector(frames, numbers(48), std::nullopt, options);
  ASSERT_TRUE(reference.frames[20].cost);
  options.cost.gate = reference.frames[20].cost->total();
  EXPECT_EQ(track_effector(frames, numbers(48), std::nullopt, options).frames[20].state, TrackState::Matched);
  options.cost.gate = std::nextafter(options.cost.gate, 0.0);
  EXPECT_EQ(track_effector(frames, numbers(48), std::nullopt, options).frames[20].state, TrackState::Bridged);
}

TEST(EffectorTracker, TheAccelerationModelAndSkippedFrameNumbersTrackToo) {
  auto path = circle(24);
  std::vector<int> skipping;
  for (int i = 0; i < 24; ++i) skipping.push_back(2 * i);  // every other frame of a sequence
  TrackerOptions options;
  options.model = MotionModel::Acceleration;
  const TrackResult track = track_effector(seen(path), skipping, std::nullopt, options);
  EXPECT_EQ(track.matched, 24);
  EXPECT_EQ(track.frames[5].number, 10);
}

}  // namespace
}  // namespace crowd::acquire
