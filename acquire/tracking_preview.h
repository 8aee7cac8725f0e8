// One annotated frame of an acquisition, so a user can see what was tracked: the frame dimmed,
// the foreground mask tinted over it (magenta), every candidate (yellow circle), the prediction
// (cyan cross with its 3σ ellipse), the chosen match (green) or the bridge (orange), the trail
// of positions so far (red), and a line of text with the frame's outcome and cost.
#pragma once
#include <vector>

#include <opencv2/core/mat.hpp>

#include "acquire/effector_tracker.h"
#include "acquire/marker_candidates.h"

namespace crowd::acquire {

// `index` into `track.frames`; `candidates` that frame's.
cv::Mat tracking_preview(const cv::Mat& frame, const cv::Mat& foreground, const std::vector<Candidate>& candidates,
                         const TrackResult& track, int index);

}  // namespace crowd::acquire
