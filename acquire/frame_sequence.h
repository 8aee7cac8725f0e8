// The frames an acquisition reads (paper II.B.1: "record an animation sequence, generally under
// 50 frames"): a folder of images, such as the numbered PNGs `crowd render` writes, or a video.
//
// Contract: every frame is 8-bit BGR and all have one size. A folder's frames are its files
// ending in .png, .jpg, .jpeg or .bmp (any case), ordered by the last run of digits in the name
// when every name has one (frame_00007.png is frame 7), else, when none has, by name, numbered
// 0, 1, ...; other files are ignored. Files are read as they are and converted: greyscale spread
// to colour, alpha dropped, 16 bits scaled to 8, as long as every frame has the first's format.
// A video's frames are numbered from 0 in decoding order (its own frame rate is not read: the
// scene's or --fps is used). Frames are held in memory (2.8 MB per 1280×720 frame).
// Errors (InputError, naming the input and the frame): no such path, a folder without images,
// an unnumbered image among numbered frames, two files of one number, an image that does not
// decode, a frame whose size or format differs from the first's, a video that does not open or
// holds no frame.
#pragma once
#include <filesystem>
#include <string>
#include <vector>

#include <opencv2/core/mat.hpp>

namespace crowd::acquire {

struct FrameSequence {
  std::string source;              // the folder or video, for messages
  std::vector<cv::Mat> frames;     // CV_8UC3, BGR
  std::vector<int> numbers;        // the frame number of each
  std::vector<std::string> names;  // each frame for messages: its file, or "VIDEO frame N"

  int width() const { return frames.empty() ? 0 : frames.front().cols; }
  int height() const { return frames.empty() ? 0 : frames.front().rows; }
};

FrameSequence read_frame_sequence(const std::filesystem::path& input);
// Only the first frame (for its size), with the same checks as far as they go.
FrameSequence read_first_frame(const std::filesystem::path& input);

// Throws InputError unless `sequence` is non-empty, 8-bit BGR throughout, one size, with a number
// and a name per frame (what acquisition needs; in-memory sequences are checked with it too).
void check_frame_sequence(const FrameSequence& sequence);

// One image (a background frame, a drawing): 8-bit BGR. `what` names it in messages.
cv::Mat read_image(const std::filesystem::path& path, const std::string& what);

}  // namespace crowd::acquire
