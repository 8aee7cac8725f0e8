// The paper's acquisition of the initial motion curve (II.B.1, Fig. 6), whole: frames → moving
// regions (background subtraction) → effector candidates (the marker's colour) → one track
// (Kalman prediction and cost matching; a candidate the capture model could not reach, farther
// from its chain root on the motion plane than its chain is long, is never the effector) →
// pixels onto the capture model's motion plane → a
// RawCurve in the model's chain-root frame, timed by the frame rate, carrying the model.
//
// The curve holds one sample per tracked frame, from the first match to the last: matched frames
// at their candidate, bridged frames at the bridge (acquire/effector_tracker.h). Frames before
// the first match or after the last are left out and reported; a track lost in between is an
// InputError naming the frame (see --preview), so no curve is made up.
//
// Errors (InputError naming the input and, where it applies, the frame; LostTrackError for a
// lost track, after the preview of every frame was handed out, since it shows why): what
// acquire/frame_sequence.h rejects; frames whose size is not the rig camera's (another size of
// the same aspect is fine: the intrinsics are scaled to it); a sequence in which nothing moves;
// moving regions of which none has the marker's colour or is within reach; a marker colour
// without hue; fewer than 5 frames without a background image; a lost track, or more than
// max_missed frames untracked before the first match or after the last (LostTrackError);
// fewer than 3 tracked frames; a pixel whose ray misses the motion plane.
#pragma once
#include <array>
#include <filesystem>
#include <functional>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "acquire/acquire_options.h"
#include "acquire/capture_rig.h"
#include "retarget/method/curve.h"
#include "retarget/scene/input_error.h"

namespace cv {
class Mat;
}

namespace crowd::acquire {

struct FrameSequence;

class LostTrackError : public retarget::InputError {
 public:
  using retarget::InputError::InputError;
};

enum class FrameOutcome { Untracked, Matched, Bridged };

struct FrameReport {
  int number = 0;
  std::string name;                      // the file, or "VIDEO frame N"
  FrameOutcome outcome = FrameOutcome::Untracked;
  int candidates = 0;                    // how many the frame had within the model's reach
  std::optional<glm::dvec2> pixel;       // px, where the effector was taken to be
  std::optional<glm::dvec3> point;       // m, chain-root frame: the curve's sample
  std::optional<double> cost;            // the matched candidate's (acquire/match_cost.h)
};

struct Acquisition {
  retarget::RawCurve curve;
  std::vector<FrameReport> frames;       // one per input frame
  std::string source;
  int width = 0, height = 0;
  int matched = 0, bridged = 0, untracked = 0;
  std::vector<std::string> comments;     // where the curve came from, for its CSV
};

// An annotated frame (acquire/tracking_preview.h) as PNG bytes, for `--preview`.
using PreviewSink = std::function<void(int number, std::span<const unsigned char> png)>;
// Progress of the long stages: `stage` names it, `done` of `total` steps.
using ProgressSink = std::function<void(const std::string& stage, int done, int total)>;

// `background`: a frame of the scene without the capture model, instead of learning the
// background from the sequence.
Acquisition acquire_curve(const std::filesystem::path& input, const std::optional<std::filesystem::path>& background,
                          const CaptureRig& rig, const AcquireOptions& options, const PreviewSink& preview = {},
                          const ProgressSink& progress = {});

// The same on frames in memory (`background` may be null).
Acquisition acquire_from_sequence(const FrameSequence& sequence, const cv::Mat* background, const CaptureRig& rig,
                                  const AcquireOptions& options, const PreviewSink& preview = {},
                                  const ProgressSink& progress = {}, const std::string& background_name = "background");

// InputError unless the key has a hue to key on (saturated and bright enough: not a grey,
// black or white).
void check_colour_key(const ColourKey& key);

// The size (width, height) of the first frame of a folder or video, as read_frame_sequence
// would read it; InputError as it would give.
glm::ivec2 first_frame_size(const std::filesystem::path& input);

// A linear RGB colour (a scene's) as the 8-bit sRGB, BGR-ordered value an image of it holds.
std::array<unsigned char, 3> srgb_bgr(glm::vec3 linear_rgb);

}  // namespace crowd::acquire
