// The paper's acquisition, end to end, on the capture scenes as `crowd render` rendered them (a
// ctest fixture, tests/acquire/CMakeLists.txt): the tracked curve against the true effector path
// from the pose dump, clean and with noise, a distractor and an occluded stretch.
//
// Acceptance: RMSE ≤ 1% of the arm's reach over every frame, no frame lost, and the cusps of the
// tracked curve where the true path's are (to a sample). Each test prints the RMSE it reached.
#include <cmath>
#include <fstream>
#include <iostream>
#include <limits>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <glm/glm.hpp>
#include <nlohmann/json.hpp>
#include <opencv2/imgproc.hpp>

#include "acquire/acquisition.h"
#include "acquire/frame_sequence.h"
#include "retarget/method/vector_curve_builder.h"
#include "retarget/scene/scene.h"

namespace crowd::acquire {
namespace {

struct Capture {
  std::string name;
  FrameSequence frames;
  CaptureRig rig;
  std::vector<glm::dvec3> truth;         // chain-root frame, m
  std::vector<cv::Point2d> truth_pixels; // where the effector's centre is in each frame
  double reach = 0.0;                    // m, the arm's
  double marker_pixels = 0.0;            // px, the marker's radius in the image (about)
  bool closed = false;
};

Capture load_capture(const std::string& name) {
  Capture c;
  c.name = name;
  const retarget::Scene scene = retarget::load_scene(std::string(CROWD_SOURCE_DIR) + "/scenes/" + name + ".json");
  c.rig = rig_from_scene(scene, 0, name);
  c.frames = read_frame_sequence(std::string(CROWD_CAPTURE_DIR) + "/" + name);
  std::ifstream poses(std::string(CROWD_CAPTURE_DIR) + "/" + name + ".poses.jsonl");
  for (std::string line; std::getline(poses, line);) {
    const auto pose = nlohmann::json::parse(line);
    const auto& effector = pose["joints"].back();
    const glm::dvec3 world(effector[0].get<double>(), effector[1].get<double>(), effector[2].get<double>());
    c.truth.push_back(c.rig.to_chain_root(world));
    const auto pixel = c.rig.camera.project(world);
    c.truth_pixels.push_back({pixel->x, pixel->y});
  }
  for (const float l : c.rig.model.bone_lengths) c.reach += l;
  const auto& kind = scene.characters.kinds[0];
  const auto edge = c.rig.camera.project(glm::dvec3(c.rig.chain_root) + glm::dvec3(0.0, kind.marker->radius, 0.0));
  c.marker_pixels = std::abs(edge->y - c.rig.camera.project(c.rig.chain_root)->y);
  c.closed = scene.motion.curve.closed;
  return c;
}

AcquireOptions options_for(const CaptureRig& rig) {
  AcquireOptions options;
  options.candidates.key = ColourKey{};
  options.candidates.key->bgr = srgb_bgr(*rig.marker_color);
  return options;
}

double rmse(const Acquisition& got, const Capture& c) {
  double squares = 0.0;
  for (std::size_t i = 0; i < c.truth.size(); ++i) {
    const glm::dvec3 p(got.curve.points[i]);
    squares += glm::dot(p - c.truth[i], p - c.truth[i]);
  }
  return std::sqrt(squares / static_cast<double>(c.truth.size()));
}

std::vector<glm::vec3> as_floats(const std::vector<glm::dvec3>& points) {
  return {points.begin(), points.end()};
}

// The RawCurve sample index of every cusp vertex of the stored curve `crowd curve vectorize`
// builds from `curve` with its defaults (k 3, threshold 0.25, D 2% of the bounding-box diagonal).
std::vector<int> cusp_samples(const retarget::RawCurve& curve) {
  glm::vec3 low(std::numeric_limits<float>::infinity()), high(-std::numeric_limits<float>::infinity());
  for (const glm::vec3& p : curve.points) {
    low = glm::min(low, p);
    high = glm::max(high, p);
  }
  retarget::VectorCurveOptions options;
  options.vectorize.chord_ratio.k = 3;
  options.vectorize.chord_ratio.threshold = 0.25f;
  options.vectorize.distance = 0.02f * glm::distance(low, high);
  const auto built = retarget::build_vector_curve(curve, options);
  std::vector<int> cusps;
  for (const auto& vertex : built.curve.vertices)
    if (vertex.cusp) cusps.push_back(vertex.source_index);
  return cusps;
}

// Every frame tracked, the RMSE within 1% of the reach, and the cusp vertices (paper III.A) of the
// vectorized result where those of the vectorized true path are, to one sample.
void expect_faithful(const Acquisition& got, const Capture& c, const std::string& what, int bridged = 0) {
  ASSERT_EQ(got.curve.points.size(), c.truth.size()) << what << ": a frame was lost";
  EXPECT_EQ(got.untracked, 0) << what;
  EXPECT_EQ(got.bridged, bridged) << what;
  const double error = rmse(got, c);
  std::cout << "[ RMSE     ] " << c.name << ", " << what << ": " << error * 1000.0 << " mm = " << 100.0 * error / c.reach
            << "% of the " << c.reach << " m reach (" << got.matched << " matched, " << got.bridged << " bridged)\n";
  ::testing::Test::RecordProperty("rmse_mm", std::to_string(error * 1000.0));
  EXPECT_LE(error, 0.01 * c.reach) << what;
  if (error > 0.01 * c.reach)  // where it went wrong
    for (std::size_t i = 0; i < c.truth.size(); ++i)
      std::cout << "  frame " << i << ": " << 1000.0 * glm::distance(glm::dvec3(got.curve.points[i]), c.truth[i]) << " mm, px "
                << got.frames[i].pixel->x << "," << got.frames[i].pixel->y << " truth " << c.truth_pixels[i] << "\n";

  // The cusps that matter are those the stored curve keeps: vectorize the true path and the
  // tracked samples alike and compare the cusp vertices' sample indices.
  retarget::RawCurve true_curve = got.curve;
  true_curve.points = as_floats(c.truth);
  const auto truth = cusp_samples(true_curve);
  const auto tracked = cusp_samples(got.curve);
  ASSERT_FALSE(truth.empty()) << "the true path has cusps to compare";
  EXPECT_EQ(tracked.size(), truth.size()) << what;
  const int n = static_cast<int>(c.truth.size());
  for (const int cusp : truth) {
    int nearest = n;
    for (const int t : tracked) {
      const int d = std::abs(t - cusp);
      nearest = std::min(nearest, c.closed ? std::min(d, n - d) : d);
    }
    EXPECT_LE(nearest, 1) << what << ": the true curve's cusp vertex at sample " << cusp
                          << " has no cusp vertex of the vectorized result within a sample";
  }
}

class CaptureScenes : public ::testing::TestWithParam<std::string> {
 protected:
  void SetUp() override { capture_ = load_capture(GetParam()); }
  Capture capture_;
};

TEST_P(CaptureScenes, TracksTheRenderedEffector) {
  const Acquisition got = acquire_from_sequence(capture_.frames, nullptr, capture_.rig, options_for(capture_.rig));
  expect_faithful(got, capture_, "clean frames");
  EXPECT_EQ(got.curve.model.skeleton, "arm2");
}

TEST_P(CaptureScenes, TracksThroughGaussianNoise) {
  FrameSequence noisy = capture_.frames;
  cv::RNG rng(17);
  for (cv::Mat& frame : noisy.frames) {
    cv::Mat noise(frame.size(), CV_16SC3), wide;
    rng.fill(noise, cv::RNG::NORMAL, 0.0, 8.0);  // σ 8 of 255 in every channel
    frame.convertTo(wide, CV_16SC3);
    wide += noise;
    wide.convertTo(frame, CV_8UC3);
  }
  expect_faithful(acquire_from_sequence(noisy, nullptr, capture_.rig, options_for(capture_.rig)), capture_, "Gaussian noise σ 8");
}

// A ball of the marker's colour, larger, rolling across the whole picture on a straight line
// that comes as close to the marker as it can without touching it in any frame (12 px apart at
// the closest), and does so mid-sequence, by the marker.
FrameSequence with_distractor(const Capture& c, int& frames_with_two) {
  FrameSequence out = c.frames;
  const int n = static_cast<int>(c.frames.frames.size());
  const int meet = n / 2;
  const double radius = 1.5 * c.marker_pixels, clear = c.marker_pixels + radius + 12.0;
  const cv::Point2d velocity(static_cast<double>(c.frames.width()) / n, 0.0);
  const auto centre_at = [&](double offset, int i) {
    return c.truth_pixels[static_cast<std::size_t>(meet)] + cv::Point2d(0.0, offset) + (i - meet) * velocity;
  };
  const auto closest = [&](double offset) {
    double d = std::numeric_limits<double>::infinity();
    for (int i = 0; i < n; ++i) d = std::min(d, cv::norm(centre_at(offset, i) - c.truth_pixels[static_cast<std::size_t>(i)]));
    return d;
  };
  double offset = clear;
  while (closest(offset) < clear) offset += 1.0;  // below the marker, stepping down until clear
  const auto key = srgb_bgr(*c.rig.marker_color);
  frames_with_two = 0;
  for (int i = 0; i < n; ++i) {
    const cv::Point2d centre = centre_at(offset, i);
    cv::circle(out.frames[static_cast<std::size_t>(i)], cv::Point(static_cast<int>(centre.x), static_cast<int>(centre.y)),
               static_cast<int>(radius), cv::Scalar(key[0], key[1], key[2]), cv::FILLED, cv::LINE_AA);
    if (centre.x > -radius && centre.x < c.frames.width() + radius) ++frames_with_two;
  }
  return out;
}

TEST_P(CaptureScenes, RejectsADistractorCrossingTheScene) {
  int frames_with_two = 0;
  const FrameSequence frames = with_distractor(capture_, frames_with_two);
  const Acquisition got = acquire_from_sequence(frames, nullptr, capture_.rig, options_for(capture_.rig));
  int two = 0;
  for (const auto& f : got.frames) two += f.candidates >= 2 ? 1 : 0;
  // Out of the arm's reach it is no candidate at all; within it, the cost function keeps it out.
  EXPECT_GE(two, 5) << "the distractor was a candidate while it passed within reach (of " << frames_with_two << " frames it was in)";
  expect_faithful(got, capture_, "a distractor crossing");
}

// A twin of the marker (same colour, same size) rolling straight across the whole picture and
// over the effector's own path: at frame `meet` it is on the path, at a point the marker passes
// at another time. Of every such crossing (any path point, any frame, six headings) that keeps
// the blobs a marker diameter and 6 px apart in every frame, the one that comes closest to the
// marker is used: where the marker should be is all that tells them apart.
FrameSequence with_twin_crossing_the_path(const Capture& c, double& closest_pixels) {
  const double clear = 4.0 * c.marker_pixels + 6.0;  // centre to centre
  const int n = static_cast<int>(c.frames.frames.size());
  const double speed = static_cast<double>(c.frames.width()) / n;
  struct Crossing {
    int point = 0, meet = 0;
    cv::Point2d velocity;
    double closest = std::numeric_limits<double>::infinity();
  } best;
  for (int point = 0; point < n; ++point)
    for (int meet = 0; meet < n; ++meet)
      for (int heading = 0; heading < 6; ++heading) {
        const double angle = heading * CV_PI / 6.0;
        const cv::Point2d velocity(speed * std::cos(angle), speed * std::sin(angle));
        double closest = std::numeric_limits<double>::infinity();
        for (int i = 0; i < n; ++i)
          closest = std::min(closest, cv::norm(c.truth_pixels[static_cast<std::size_t>(point)] + (i - meet) * velocity -
                                               c.truth_pixels[static_cast<std::size_t>(i)]));
        if (closest >= clear && closest < best.closest) best = {point, meet, velocity, closest};
      }
  closest_pixels = best.closest;
  FrameSequence out = c.frames;
  const auto key = srgb_bgr(*c.rig.marker_color);
  for (int i = 0; i < n; ++i) {
    const cv::Point2d centre = c.truth_pixels[static_cast<std::size_t>(best.point)] + (i - best.meet) * best.velocity;
    cv::circle(out.frames[static_cast<std::size_t>(i)], cv::Point(static_cast<int>(std::lround(centre.x)), static_cast<int>(std::lround(centre.y))),
               static_cast<int>(std::lround(c.marker_pixels)), cv::Scalar(key[0], key[1], key[2]), cv::FILLED, cv::LINE_AA);
  }
  return out;
}

TEST_P(CaptureScenes, RejectsATwinOfTheMarkerCrossingItsPath) {
  double closest = 0.0;
  const FrameSequence frames = with_twin_crossing_the_path(capture_, closest);
  ASSERT_TRUE(std::isfinite(closest)) << "no crossing keeps the twin clear of the marker";
  const Acquisition got = acquire_from_sequence(frames, nullptr, capture_.rig, options_for(capture_.rig));
  int two = 0;
  for (const auto& f : got.frames) two += f.candidates >= 2 ? 1 : 0;
  EXPECT_GE(two, 5) << "the twin was a candidate while it crossed the arm's reach";
  expect_faithful(got, capture_, "a twin crossing the path " + std::to_string(static_cast<int>(closest)) + " px away at the closest");
}

// A grey card in front of the marker for 5 frames where the path bends most.
FrameSequence with_occluder(const Capture& c, int first) {
  FrameSequence out = c.frames;
  for (int i = first; i < first + 5; ++i) {
    const cv::Point2d p = c.truth_pixels[static_cast<std::size_t>(i)];
    const double r = 1.6 * c.marker_pixels;
    cv::rectangle(out.frames[static_cast<std::size_t>(i)], cv::Point(static_cast<int>(p.x - r), static_cast<int>(p.y - r)),
                  cv::Point(static_cast<int>(p.x + r), static_cast<int>(p.y + r)), cv::Scalar(128, 128, 128), cv::FILLED);
  }
  return out;
}

int most_bending_stretch(const Capture& c) {
  const int n = static_cast<int>(c.truth_pixels.size());
  int best = 2;
  double bend = -1.0;
  for (int first = 2; first + 5 < n - 2; ++first) {
    // How far the middle of the stretch is from the chord between its neighbours.
    const cv::Point2d a = c.truth_pixels[static_cast<std::size_t>(first - 1)], b = c.truth_pixels[static_cast<std::size_t>(first + 5)];
    const cv::Point2d m = c.truth_pixels[static_cast<std::size_t>(first + 2)];
    const double d = std::abs((b - a).cross(m - a)) / std::max(cv::norm(b - a), 1e-9);
    if (d > bend) {
      bend = d;
      best = first;
    }
  }
  return best;
}

TEST_P(CaptureScenes, BridgesTheEffectorHiddenForFiveFrames) {
  const int first = most_bending_stretch(capture_);
  const Acquisition got = acquire_from_sequence(with_occluder(capture_, first), nullptr, capture_.rig, options_for(capture_.rig));
  for (int i = first; i < first + 5; ++i)
    EXPECT_EQ(got.frames[static_cast<std::size_t>(i)].outcome, FrameOutcome::Bridged) << "frame " << i;
  expect_faithful(got, capture_, "hidden for 5 frames from frame " + std::to_string(first), 5);
}

TEST_P(CaptureScenes, RejectsADistractorThatComesWhileTheEffectorIsHidden) {
  // The hardest case for a nearest-neighbour match: the only candidate near the prediction,
  // for the 5 frames the marker is hidden, is another, larger, yellower ball.
  const int first = most_bending_stretch(capture_);
  FrameSequence frames = with_occluder(capture_, first);
  for (int i = first; i < first + 5; ++i) {
    const cv::Point2d p = capture_.truth_pixels[static_cast<std::size_t>(i)] + cv::Point2d(0.0, 2.2 * capture_.marker_pixels);
    cv::circle(frames.frames[static_cast<std::size_t>(i)], cv::Point(static_cast<int>(p.x), static_cast<int>(p.y)),
               static_cast<int>(1.5 * capture_.marker_pixels), cv::Scalar(30, 230, 60), cv::FILLED, cv::LINE_AA);
  }
  const Acquisition got = acquire_from_sequence(frames, nullptr, capture_.rig, options_for(capture_.rig));
  for (int i = first; i < first + 5; ++i) {
    EXPECT_EQ(got.frames[static_cast<std::size_t>(i)].outcome, FrameOutcome::Bridged) << "frame " << i;
    EXPECT_GE(got.frames[static_cast<std::size_t>(i)].candidates, 1) << "the distractor was seen in frame " << i;
  }
  expect_faithful(got, capture_, "a distractor while hidden", 5);
}

INSTANTIATE_TEST_SUITE_P(Scenes, CaptureScenes, ::testing::Values("capture_arm", "capture_arm_house"),
                         [](const auto& param_info) { return param_info.param == "capture_arm" ? "FigureEight" : "HouseStroke"; });

}  // namespace
}  // namespace crowd::acquire
