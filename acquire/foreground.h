// Moving-object detection by background subtraction (paper II.B.1 step (1), after its ref. [9]):
// a per-pixel Gaussian-mixture (or k-nearest-neighbour) background model, and the mask of the
// pixels each frame differs from it by, cleaned of shadows and specks.
//
// The model is learned from the sequence itself (every frame, `learning_passes` times, each
// weighing alike, so a pixel the effector crosses now and then is still known as background:
// what a pixel shows in under 30% of the frames is foreground), or from one background frame
// when the user has one (a plate shot without the capture model). Then every frame is compared
// with the learned model without learning further.
#pragma once
#include <optional>
#include <vector>

#include <opencv2/core/mat.hpp>

#include "acquire/acquire_options.h"
#include "acquire/frame_sequence.h"

namespace crowd::acquire {

// One CV_8UC1 mask per frame of `sequence` (255: foreground). `background`, when given, is the
// same size as the frames (else InputError naming `background_name`).
std::vector<cv::Mat> foreground_masks(const FrameSequence& sequence, const std::optional<cv::Mat>& background,
                                      const ForegroundOptions& options, const std::string& background_name = "background");

}  // namespace crowd::acquire
