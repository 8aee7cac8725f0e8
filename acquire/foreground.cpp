#include "acquire/foreground.h"

#include <algorithm>

#include <opencv2/imgproc.hpp>
#include <opencv2/video/background_segm.hpp>

#include "retarget/scene/input_error.h"

namespace crowd::acquire {
namespace {

// Shadow pixels come out of both subtractors as 127, foreground as 255.
constexpr double kShadowLevel = 127.0;

cv::Ptr<cv::BackgroundSubtractor> make_subtractor(const ForegroundOptions& options, int history) {
  if (options.subtractor == Subtractor::Knn) {
    auto knn = cv::createBackgroundSubtractorKNN(history, options.knn_distance, options.remove_shadows);
    return knn;
  }
  auto mog2 = cv::createBackgroundSubtractorMOG2(history, options.variance_threshold, options.remove_shadows);
  mog2->setBackgroundRatio(options.background_ratio);
  return mog2;
}

cv::Mat cleaned(const cv::Mat& raw, const ForegroundOptions& options) {
  cv::Mat mask;
  // Shadows (127) fall below the threshold, foreground (255) stays.
  cv::threshold(raw, mask, kShadowLevel, 255.0, cv::THRESH_BINARY);
  const auto disc = [](int radius) {
    return cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(2 * radius + 1, 2 * radius + 1));
  };
  if (options.open_radius > 0) cv::morphologyEx(mask, mask, cv::MORPH_OPEN, disc(options.open_radius));
  if (options.close_radius > 0) cv::morphologyEx(mask, mask, cv::MORPH_CLOSE, disc(options.close_radius));
  return mask;
}

// The frame as the model sees it: scaled to the model's width.
cv::Mat model_view(const cv::Mat& frame, double scale) {
  if (scale >= 1.0) return frame;
  cv::Mat small;
  cv::resize(frame, small, cv::Size(), scale, scale, cv::INTER_AREA);
  return small;
}

// Back to the frame's size; a pixel touched by the model's foreground at all counts, so the
// marker's rim is never cut by the coarser mask.
cv::Mat full_size(const cv::Mat& mask, cv::Size size) {
  if (mask.size() == size) return mask;
  cv::Mat up;
  cv::resize(mask, up, size, 0.0, 0.0, cv::INTER_LINEAR);
  cv::threshold(up, up, 0.0, 255.0, cv::THRESH_BINARY);
  cv::dilate(up, up, cv::getStructuringElement(cv::MORPH_RECT, cv::Size(3, 3)));
  return up;
}

}  // namespace

std::vector<cv::Mat> foreground_masks(const FrameSequence& sequence, const std::optional<cv::Mat>& background,
                                      const ForegroundOptions& options, const std::string& background_name) {
  check_frame_sequence(sequence);
  const int frames = static_cast<int>(sequence.frames.size());
  const double scale = options.model_width > 0 && sequence.width() > options.model_width
                           ? static_cast<double>(options.model_width) / sequence.width()
                           : 1.0;
  cv::Mat raw;
  cv::Ptr<cv::BackgroundSubtractor> model;
  if (background) {
    if (background->size() != sequence.frames.front().size() || background->type() != CV_8UC3)
      throw retarget::InputError(background_name + ": the background is " + std::to_string(background->cols) + "x" +
                                 std::to_string(background->rows) + ", expected an 8-bit colour image the size of the frames (" +
                                 std::to_string(sequence.width()) + "x" + std::to_string(sequence.height()) + ")");
    model = make_subtractor(options, 1);
    // Learning rate 1: the model becomes this one frame.
    model->apply(model_view(*background, scale), raw, 1.0);
  } else {
    // History of the whole sequence, so every frame weighs alike (an automatic learning rate of
    // 1 / frames once the history is full).
    model = make_subtractor(options, std::max(frames, 2));
    for (int pass = 0; pass < std::max(options.learning_passes, 1); ++pass)
      for (const cv::Mat& frame : sequence.frames) model->apply(model_view(frame, scale), raw, -1.0);
  }
  std::vector<cv::Mat> masks;
  masks.reserve(sequence.frames.size());
  for (const cv::Mat& frame : sequence.frames) {
    model->apply(model_view(frame, scale), raw, 0.0);
    masks.push_back(full_size(cleaned(raw, options), frame.size()));
  }
  return masks;
}

}  // namespace crowd::acquire
