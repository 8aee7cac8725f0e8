// Command-line values with a shape, parsed in one place so that every option reads and refuses
// them alike: "--frames A-B", "--size WxH", other "AxB" pairs, lists of numbers such as "X,Y,Z"
// and lists of integers such as "--counts 100,1000".
#pragma once
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace crowd::tools {

// A whole decimal integer (optional minus sign, nothing else); nullopt otherwise or on overflow.
std::optional<int> parse_integer(std::string_view text);

// Comma-separated integers, each in [low, high], at least one. Throws retarget::InputError naming
// `option` and the item, saying `expected` (e.g. "character counts").
std::vector<int> parse_integer_list(const std::string& text, const std::string& option, int low, int high,
                                    const std::string& expected);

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

// `count` finite numbers separated by commas (e.g. a position "0.3,1.4,1.5"). Throws
// retarget::InputError naming `option` and saying `expected` when it is not.
std::vector<double> parse_numbers(const std::string& text, std::size_t count, const std::string& option,
                                  const std::string& expected);

}  // namespace crowd::tools
