#include "acquire/acquisition.h"

#include <algorithm>
#include <cmath>

#include <opencv2/core/utils/logger.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/imgcodecs.hpp>

#include "acquire/effector_tracker.h"
#include "acquire/foreground.h"
#include "acquire/frame_sequence.h"
#include "acquire/marker_candidates.h"
#include "acquire/tracking_preview.h"
#include "retarget/scene/float_text.h"
#include "retarget/scene/input_error.h"

namespace crowd::acquire {
namespace {

using retarget::InputError;

// The camera the rig describes, at the frames' size: the same aspect at another resolution
// scales the intrinsics (pixel centres stay at the integers).
PinholeCamera camera_for(const CaptureRig& rig, int width, int height, const std::string& source) {
  PinholeCamera camera = rig.camera;
  if (camera.width == width && camera.height == height) return camera;
  const double sx = static_cast<double>(width) / camera.width, sy = static_cast<double>(height) / camera.height;
  if (std::abs(sx - sy) > 1e-3 * std::max(sx, sy))
    throw InputError(source + ": the frames are " + std::to_string(width) + "x" + std::to_string(height) +
                     ", but the camera (" + rig.description + ") films " + std::to_string(camera.width) + "x" +
                     std::to_string(camera.height) + ", another aspect ratio");
  camera.fx *= sx;
  camera.fy *= sy;
  camera.cx = (camera.cx + 0.5) * sx - 0.5;
  camera.cy = (camera.cy + 0.5) * sy - 0.5;
  camera.width = width;
  camera.height = height;
  return camera;
}

std::string frames_text(const FrameSequence& sequence) {
  return std::to_string(sequence.frames.size()) + " frame" + (sequence.frames.size() == 1 ? "" : "s");
}

// Fewer frames than this cannot teach a background model what the effector is not.
constexpr int kMinFramesToLearn = 5;

}  // namespace

void check_colour_key(const ColourKey& key) {
  cv::Mat hsv;
  cv::cvtColor(cv::Mat(1, 1, CV_8UC3, cv::Scalar(key.bgr[0], key.bgr[1], key.bgr[2])), hsv, cv::COLOR_BGR2HSV);
  const cv::Vec3b v = hsv.at<cv::Vec3b>(0, 0);
  if (v[1] < key.min_saturation * 255.0 || v[2] < key.min_value * 255.0)
    throw InputError("the marker's colour, sRGB " + std::to_string(key.bgr[2]) + "," + std::to_string(key.bgr[1]) + "," +
                     std::to_string(key.bgr[0]) + ", is " + (v[2] < key.min_value * 255.0 ? "too dark" : "a grey") +
                     " to key on: it has no hue; give a saturated colour (--marker-color R,G,B) or --marker-color none");
}

std::array<unsigned char, 3> srgb_bgr(glm::vec3 linear_rgb) {
  const auto encode = [](float c) {
    c = std::clamp(c, 0.0f, 1.0f);
    const float s = c <= 0.0031308f ? 12.92f * c : 1.055f * std::pow(c, 1.0f / 2.4f) - 0.055f;
    return static_cast<unsigned char>(std::lround(s * 255.0f));
  };
  return {encode(linear_rgb.b), encode(linear_rgb.g), encode(linear_rgb.r)};
}

glm::ivec2 first_frame_size(const std::filesystem::path& input) {
  cv::utils::logging::setLogLevel(cv::utils::logging::LOG_LEVEL_SILENT);
  const FrameSequence first = read_first_frame(input);
  return {first.width(), first.height()};
}

Acquisition acquire_curve(const std::filesystem::path& input, const std::optional<std::filesystem::path>& background,
                          const CaptureRig& rig, const AcquireOptions& options, const PreviewSink& preview,
                          const ProgressSink& progress) {
  // OpenCV's own log lines (a decoder trying a file that is not a video) are not for our users:
  // every failure reaches them as one InputError.
  cv::utils::logging::setLogLevel(cv::utils::logging::LOG_LEVEL_SILENT);
  const FrameSequence sequence = read_frame_sequence(input);
  std::optional<cv::Mat> background_image;
  if (background) background_image = read_image(*background, "a background image");
  return acquire_from_sequence(sequence, background_image ? &*background_image : nullptr, rig, options, preview, progress,
                               background ? background->string() : "background");
}

Acquisition acquire_from_sequence(const FrameSequence& sequence, const cv::Mat* background, const CaptureRig& rig,
                                  const AcquireOptions& options, const PreviewSink& preview, const ProgressSink& progress,
                                  const std::string& background_name) {
  check_frame_sequence(sequence);
  const int count = static_cast<int>(sequence.frames.size());
  const PinholeCamera camera = camera_for(rig, sequence.width(), sequence.height(), sequence.source);
  if (!(rig.fps > 0.0) || !std::isfinite(rig.fps)) throw InputError("--fps: expected a frame rate > 0");
  if (options.candidates.key) check_colour_key(*options.candidates.key);
  // Learned from the sequence, the background is what each pixel shows most of the time: with
  // fewer frames than this, the effector itself is most of what some pixels show.
  if (!background && count < kMinFramesToLearn)
    throw InputError(sequence.source + ": " + frames_text(sequence) + (count == 1 ? " is" : " are") + " too few to learn the background from (at least " +
                     std::to_string(kMinFramesToLearn) + "); give --background with an image of the scene without the model");

  if (progress) progress("background", 0, 1);
  const std::vector<cv::Mat> masks = foreground_masks(
      sequence, background ? std::optional<cv::Mat>(*background) : std::nullopt, options.foreground, background_name);
  if (progress) progress("background", 1, 1);
  std::size_t moving = 0;
  for (const cv::Mat& mask : masks) moving += static_cast<std::size_t>(cv::countNonZero(mask));
  if (moving == 0)
    throw InputError(sequence.source + ": nothing moves in its " + frames_text(sequence) +
                     ": background subtraction found no foreground (a still, or frames identical to the background)");

  // The effector never leaves its chain's reach: a candidate farther from the chain root (on the
  // motion plane) than the chain is long, with 5% and the candidate's own radius to spare, is
  // something else that moves.
  const glm::dvec3 plane_point = rig.plane_point(), plane_normal = rig.plane_normal();
  double reach = 0.0;
  for (const float length : rig.model.bone_lengths) reach += length;
  const auto reachable = [&](const Candidate& c) {
    if (reach <= 0.0) return true;
    const auto centre = camera.on_plane({c.centre.x, c.centre.y}, plane_point, plane_normal);
    const auto rim = camera.on_plane({c.centre.x + c.radius, c.centre.y}, plane_point, plane_normal);
    if (!centre || !rim) return false;
    return glm::distance(*centre, rig.chain_root) <= 1.05 * reach + glm::distance(*centre, *rim);
  };
  std::vector<std::vector<Candidate>> candidates(static_cast<std::size_t>(count));
  int with_candidates = 0, out_of_reach = 0;
  for (int i = 0; i < count; ++i) {
    auto found = find_candidates(sequence.frames[static_cast<std::size_t>(i)], masks[static_cast<std::size_t>(i)], options.candidates);
    auto& kept = candidates[static_cast<std::size_t>(i)];
    for (Candidate& c : found) (reachable(c) ? kept.push_back(c) : void(++out_of_reach));
    with_candidates += kept.empty() ? 0 : 1;
    if (progress) progress("detection", i + 1, count);
  }
  if (with_candidates == 0) {
    if (out_of_reach > 0)
      throw InputError(sequence.source + ": everything that moves like the effector stays out of the capture model's reach (" +
                       retarget::float_text(static_cast<float>(reach)) + " m from its chain root on the motion plane); is the rig (" +
                       rig.description + ") the one that filmed it?");
    if (options.candidates.key) {
      const auto& bgr = options.candidates.key->bgr;
      throw InputError(sequence.source + ": things move in its " + frames_text(sequence) +
                       ", but none has the marker's colour (sRGB " + std::to_string(bgr[2]) + ", " + std::to_string(bgr[1]) +
                       ", " + std::to_string(bgr[0]) + " within " + retarget::float_text(static_cast<float>(options.candidates.key->hue_tolerance_deg)) +
                       "° of hue); check --marker-color");
    }
    throw InputError(sequence.source + ": nothing that moves is larger than " +
                     retarget::float_text(static_cast<float>(options.candidates.min_area)) + " pixels");
  }

  const TrackResult track = track_effector(candidates, sequence.numbers, options.candidates.key, options.tracker);
  const auto hand_out_preview = [&] {
    if (!preview) return;
    std::vector<unsigned char> png;
    for (int i = 0; i < count; ++i) {
      const cv::Mat annotated = tracking_preview(sequence.frames[static_cast<std::size_t>(i)], masks[static_cast<std::size_t>(i)],
                                                 candidates[static_cast<std::size_t>(i)], track, i);
      cv::imencode(".png", annotated, png);
      preview(sequence.numbers[static_cast<std::size_t>(i)], png);
      if (progress) progress("preview", i + 1, count);
    }
  };
  if (track.lost_at) {
    hand_out_preview();
    const int at = *track.lost_at;
    throw LostTrackError(sequence.names[static_cast<std::size_t>(at)] + ": the track was lost: no candidate matched for more than " +
                         std::to_string(options.tracker.max_missed) + " frames from frame " +
                         std::to_string(sequence.numbers[static_cast<std::size_t>(at)]) +
                         " on (--max-missed); --preview DIR shows the candidates and the prediction");
  }

  // Frames before the first match and after the last are left out, as long as they are few: more
  // than a bridge may span means the effector was not found there, which is the user's to see.
  const int leading = track.first_match, trailing = count - 1 - track.last_match;
  if (track.first_match >= 0 && std::max(leading, trailing) > options.tracker.max_missed) {
    hand_out_preview();
    const bool at_start = leading >= trailing;
    const int from = at_start ? 0 : track.last_match + 1, to = at_start ? track.first_match - 1 : count - 1;
    throw LostTrackError(sequence.names[static_cast<std::size_t>(from)] + ": the effector was not tracked in frames " +
                         std::to_string(sequence.numbers[static_cast<std::size_t>(from)]) + "-" +
                         std::to_string(sequence.numbers[static_cast<std::size_t>(to)]) + (at_start ? ", before" : ", after") +
                         " the track, more than --max-missed " + std::to_string(options.tracker.max_missed) +
                         "; --preview DIR shows what was seen (leave those frames out of INPUT to take the rest)");
  }

  Acquisition result;
  result.source = sequence.source;
  result.width = sequence.width();
  result.height = sequence.height();
  result.curve.dimension = rig.plane_z == 0.0 ? 2 : 3;
  result.curve.model = rig.model;
  for (int i = 0; i < count; ++i) {
    const FrameTrack& t = track.frames[static_cast<std::size_t>(i)];
    FrameReport report;
    report.number = t.number;
    report.name = sequence.names[static_cast<std::size_t>(i)];
    report.candidates = static_cast<int>(candidates[static_cast<std::size_t>(i)].size());
    if (t.cost) report.cost = t.cost->total();
    if (t.state == TrackState::Matched || t.state == TrackState::Bridged) {
      report.outcome = t.state == TrackState::Matched ? FrameOutcome::Matched : FrameOutcome::Bridged;
      report.pixel = glm::dvec2(t.position.x, t.position.y);
      const auto world = camera.on_plane(*report.pixel, plane_point, plane_normal);
      if (!world)
        throw InputError(report.name + ": the effector's pixel (" + retarget::float_text(static_cast<float>(t.position.x)) +
                         ", " + retarget::float_text(static_cast<float>(t.position.y)) +
                         ") looks past the capture model's motion plane; is the camera the one that filmed it?");
      glm::dvec3 local = rig.to_chain_root(*world);
      if (result.curve.dimension == 2) local.z = 0.0;
      report.point = local;
      result.curve.points.push_back(glm::vec3(local));
      result.curve.times.push_back(static_cast<float>((t.number - sequence.numbers[static_cast<std::size_t>(track.first_match)]) / rig.fps));
      (t.state == TrackState::Matched ? result.matched : result.bridged) += 1;
    } else {
      ++result.untracked;
    }
    result.frames.push_back(report);
  }
  if (result.curve.points.size() < retarget::kMinCurvePoints)
    throw InputError(sequence.source + ": only " + std::to_string(result.curve.points.size()) + " of its " +
                     frames_text(sequence) + " could be tracked; a curve needs at least " +
                     std::to_string(retarget::kMinCurvePoints));

  const auto first = static_cast<std::size_t>(track.first_match), last = static_cast<std::size_t>(track.last_match);
  result.comments.push_back("acquired by crowd acquire from " + sequence.source + ": frames " +
                            std::to_string(sequence.numbers[first]) + "-" + std::to_string(sequence.numbers[last]) +
                            " at " + retarget::float_text(static_cast<float>(rig.fps)) + " fps, " +
                            std::to_string(result.matched) + " matched, " + std::to_string(result.bridged) + " bridged");
  result.comments.push_back("from " + rig.description + "; metres in the model's chain-root frame");

  hand_out_preview();
  return result;
}

}  // namespace crowd::acquire
