// Command-line values with a shape: "--frames A-B", "--size WxH" and other "AxB" pairs.
#pragma once
#include <string>
#include <utility>

namespace crowd::tools {

struct FrameRange {
  int first = 0;
  int last = 0;  // inclusive
};

// "7" or "0-59"; both ends in [0, retarget::kMaxFrame] and first ≤ last. Throws retarget::InputError naming `option`.
FrameRange parse_frame_range(const std::string& text, const std::string& option);

struct ImageSize {
  int width = 0;
  int height = 0;
};

// "1280x720", each side in [16, 16384]. Throws retarget::InputError naming `option`.
ImageSize parse_image_size(const std::string& text, const std::string& option);

// Two integers written "AxB" (e.g. grid cells "6x8"). Throws retarget::InputError naming
// `option` and saying `expected` (e.g. "ROWSxCOLUMNS, e.g. 6x8") when it is not.
std::pair<int, int> parse_pair(const std::string& text, const std::string& option, const std::string& expected);

}  // namespace crowd::tools
