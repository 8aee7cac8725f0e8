#include "acquire/frame_sequence.h"

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <optional>
#include <system_error>
#include <utility>

#include <opencv2/core/utility.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include "retarget/scene/input_error.h"
#include "retarget/scene/text_file.h"

namespace crowd::acquire {
namespace {

namespace fs = std::filesystem;
using retarget::InputError;

bool is_image_name(const fs::path& path) {
  std::string extension = path.extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return extension == ".png" || extension == ".jpg" || extension == ".jpeg" || extension == ".bmp";
}

// The last run of digits in the file's stem, if any (and small enough to be a frame number).
std::optional<int> number_in_name(const fs::path& path) {
  const std::string stem = path.stem().string();
  std::size_t end = stem.size();
  while (end > 0 && !std::isdigit(static_cast<unsigned char>(stem[end - 1]))) --end;
  std::size_t begin = end;
  while (begin > 0 && std::isdigit(static_cast<unsigned char>(stem[begin - 1]))) --begin;
  if (begin == end || end - begin > 9) return std::nullopt;
  return std::stoi(stem.substr(begin, end - begin));
}

std::string size_text(const cv::Mat& image) { return std::to_string(image.cols) + "x" + std::to_string(image.rows); }

std::string format_text(const cv::Mat& image) {
  const int channels = image.channels();
  std::string text = channels == 1 ? "greyscale" : channels == 2 ? "greyscale with alpha" : channels == 4 ? "colour with alpha" : "colour";
  text += image.depth() == CV_16U ? ", 16-bit" : image.depth() == CV_8U ? ", 8-bit" : ", of an unusual depth";
  return text;
}

// 8-bit BGR, whatever the file held: grey spread to three channels, alpha dropped, 16 bits
// scaled down.
cv::Mat as_bgr8(const cv::Mat& image) {
  cv::Mat eight;
  if (image.depth() == CV_16U) image.convertTo(eight, CV_8U, 1.0 / 257.0);
  else if (image.depth() == CV_8U) eight = image;
  else image.convertTo(eight, CV_8U);
  cv::Mat bgr;
  switch (eight.channels()) {
    case 1: cv::cvtColor(eight, bgr, cv::COLOR_GRAY2BGR); break;
    case 2: {
      cv::Mat grey;
      cv::extractChannel(eight, grey, 0);
      cv::cvtColor(grey, bgr, cv::COLOR_GRAY2BGR);
      break;
    }
    case 4: cv::cvtColor(eight, bgr, cv::COLOR_BGRA2BGR); break;
    default: bgr = eight; break;
  }
  return bgr;
}

FrameSequence read_folder(const fs::path& folder, std::size_t limit) {
  std::vector<fs::path> files;
  std::error_code error;
  for (fs::directory_iterator it(folder, error), end; !error && it != end; it.increment(error))
    if (is_image_name(it->path()) && it->is_regular_file()) files.push_back(it->path());
  if (error) throw InputError(folder.string() + ": cannot list the folder: " + error.message());
  if (files.empty())
    throw InputError(folder.string() + ": expected frames (.png, .jpg, .jpeg or .bmp files), found none");

  std::vector<std::pair<int, fs::path>> numbered;
  std::sort(files.begin(), files.end());
  const auto count_numbered = std::count_if(files.begin(), files.end(), [](const fs::path& p) { return number_in_name(p).has_value(); });
  const bool all_numbered = count_numbered == static_cast<std::ptrdiff_t>(files.size());
  // A plate or a note beside numbered frames is not a frame: taking it for frame 0 would shift
  // every time by a frame.
  if (count_numbered > 0 && !all_numbered)
    for (const fs::path& p : files)
      if (!number_in_name(p))
        throw InputError(p.string() + ": the other frames are numbered by their names, this one is not; move it out of " +
                         folder.string() + " (a background plate goes with --background)");
  for (std::size_t i = 0; i < files.size(); ++i)
    numbered.emplace_back(all_numbered ? *number_in_name(files[i]) : static_cast<int>(i), files[i]);
  std::stable_sort(numbered.begin(), numbered.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  for (std::size_t i = 1; i < numbered.size(); ++i)
    if (numbered[i].first == numbered[i - 1].first)
      throw InputError(numbered[i].second.string() + ": frame number " + std::to_string(numbered[i].first) +
                       " is also " + numbered[i - 1].second.filename().string() + "'s; expected one file per frame");

  if (numbered.size() > limit) numbered.resize(limit);
  // Decoding PNGs is most of the time of an acquisition from files: one frame per core at a time.
  std::vector<cv::Mat> images(numbered.size());
  cv::parallel_for_(cv::Range(0, static_cast<int>(numbered.size())), [&](const cv::Range& range) {
    for (int i = range.start; i < range.end; ++i) {
      try {
        images[static_cast<std::size_t>(i)] = cv::imread(numbered[static_cast<std::size_t>(i)].second.string(), cv::IMREAD_UNCHANGED);
      } catch (const cv::Exception&) {
      }
    }
  });
  FrameSequence sequence;
  sequence.source = folder.string();
  for (std::size_t i = 0; i < numbered.size(); ++i) {
    if (images[i].empty()) (void)read_image(numbered[i].second, "a frame");  // says why, naming the file
    if (images[i].type() != images.front().type())
      throw InputError(numbered[i].second.string() + ": the frame is " + format_text(images[i]) + ", but " +
                       numbered.front().second.filename().string() + " is " + format_text(images.front()) +
                       " (every frame of a sequence has one format)");
    sequence.frames.push_back(as_bgr8(images[i]));
    sequence.numbers.push_back(numbered[i].first);
    sequence.names.push_back(numbered[i].second.string());
  }
  check_frame_sequence(sequence);
  return sequence;
}

FrameSequence read_video(const fs::path& video, std::size_t limit) {
  // libavformat logs its own view of a bad file ("moov atom not found") on stderr; the message
  // below says what the user needs in one line. A user's own setting wins.
  ::setenv("OPENCV_FFMPEG_LOGLEVEL", "-8", 0);  // AV_LOG_QUIET
  cv::VideoCapture capture;
  try {
    capture.open(video.string());
  } catch (const cv::Exception&) {
  }
  if (!capture.isOpened())
    throw InputError(video.string() + ": cannot read it as a video (no decoder recognises it), nor is it a folder of frames");
  FrameSequence sequence;
  sequence.source = video.string();
  cv::Mat frame;
  while (sequence.frames.size() < limit) {
    bool read = false;
    try {
      read = capture.read(frame);
    } catch (const cv::Exception& e) {
      throw InputError(video.string() + ": frame " + std::to_string(sequence.frames.size()) + " does not decode: " + e.what());
    }
    if (!read || frame.empty()) break;
    if (frame.type() != CV_8UC3)
      throw InputError(video.string() + ": frame " + std::to_string(sequence.frames.size()) +
                       ": expected 8-bit colour frames");
    sequence.frames.push_back(frame.clone());
    sequence.numbers.push_back(static_cast<int>(sequence.numbers.size()));
    sequence.names.push_back(video.string() + " frame " + std::to_string(sequence.numbers.back()));
  }
  if (sequence.frames.empty()) throw InputError(video.string() + ": the video holds no frame that decodes");
  check_frame_sequence(sequence);
  return sequence;
}

}  // namespace

cv::Mat read_image(const fs::path& path, const std::string& what) {
  retarget::check_input_file(path, what);
  std::error_code error;
  if (!fs::is_regular_file(path, error)) throw InputError(path.string() + ": no such file (expected " + what + ")");
  cv::Mat image;
  try {
    image = cv::imread(path.string(), cv::IMREAD_UNCHANGED);
  } catch (const cv::Exception&) {
  }
  if (image.empty()) throw InputError(path.string() + ": not an image that decodes (PNG, JPEG or BMP), expected " + what);
  image = as_bgr8(image);
  return image;
}

void check_frame_sequence(const FrameSequence& sequence) {
  if (sequence.frames.empty()) throw InputError(sequence.source + ": expected at least one frame");
  if (sequence.numbers.size() != sequence.frames.size() || sequence.names.size() != sequence.frames.size())
    throw InputError(sequence.source + ": expected a number and a name for every frame");
  const cv::Mat& first = sequence.frames.front();
  for (std::size_t i = 0; i < sequence.frames.size(); ++i) {
    const cv::Mat& frame = sequence.frames[i];
    if (frame.type() != CV_8UC3) throw InputError(sequence.names[i] + ": expected an 8-bit colour frame");
    if (frame.size() != first.size())
      throw InputError(sequence.names[i] + ": the frame is " + size_text(frame) + ", expected " + size_text(first) +
                       " like " + sequence.names.front() + " (every frame of a sequence has one size)");
    if (i > 0 && !(sequence.numbers[i] > sequence.numbers[i - 1]))
      throw InputError(sequence.names[i] + ": frame numbers must increase");
  }
}

namespace {

FrameSequence read_frames(const fs::path& input, std::size_t limit) {
  std::error_code error;
  const auto status = fs::status(input, error);
  if (error || !fs::exists(status)) throw InputError(input.string() + ": no such folder or video");
  if (fs::is_directory(status)) return read_folder(input, limit);
  if (!fs::is_regular_file(status)) throw InputError(input.string() + ": expected a folder of frames or a video file");
  retarget::check_input_file(input, "a video");
  return read_video(input, limit);
}

}  // namespace

FrameSequence read_frame_sequence(const fs::path& input) { return read_frames(input, static_cast<std::size_t>(-1)); }
FrameSequence read_first_frame(const fs::path& input) { return read_frames(input, 1); }

}  // namespace crowd::acquire
