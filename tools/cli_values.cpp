#include "tools/cli_values.h"

#include <charconv>
#include <cmath>
#include <optional>
#include <string_view>

#include "retarget/scene/input_error.h"
#include "retarget/scene/scene.h"

namespace crowd::tools {

std::optional<int> parse_integer(std::string_view text) {
  int value = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (error != std::errc() || end != text.data() + text.size() || text.empty()) return std::nullopt;
  return value;
}

std::vector<int> parse_integer_list(const std::string& text, const std::string& option, int low, int high,
                                    const std::string& expected) {
  const auto fail = [&](std::string_view item) {
    return retarget::InputError(option + " " + text + ": expected " + expected + ", comma-separated integers in [" +
                                std::to_string(low) + ", " + std::to_string(high) + "], got \"" + std::string(item) + "\"");
  };
  std::vector<int> values;
  std::string_view rest = text;
  while (true) {
    const auto comma = rest.find(',');
    const std::string_view item = rest.substr(0, comma);
    const auto value = parse_integer(item);
    if (!value || *value < low || *value > high) throw fail(item);
    values.push_back(*value);
    if (comma == std::string_view::npos) break;
    rest.remove_prefix(comma + 1);
  }
  return values;
}

FrameRange parse_frame_range(const std::string& text, const std::string& option) {
  const auto fail = [&](const std::string& why) {
    return retarget::InputError(option + " " + text + ": " + why + " (expected FRAME or FIRST-LAST, e.g. 0-59)");
  };
  const auto dash = text.find('-', 1);
  const auto first = parse_integer(std::string_view(text).substr(0, dash));
  const auto last = dash == std::string::npos ? first : parse_integer(std::string_view(text).substr(dash + 1));
  if (!first || !last) throw fail("not a frame range");
  if (*first < 0 || *last < 0) throw fail("frames are numbered from 0");
  if (*first > retarget::kMaxFrame || *last > retarget::kMaxFrame)
    throw fail("frames are numbered up to " + std::to_string(retarget::kMaxFrame));
  if (*last < *first) throw fail("the last frame comes before the first");
  return {*first, *last};
}

std::pair<int, int> parse_pair(const std::string& text, const std::string& option, const std::string& expected) {
  const auto x = text.find('x');
  const auto a = x == std::string::npos ? std::nullopt : parse_integer(std::string_view(text).substr(0, x));
  const auto b = x == std::string::npos ? std::nullopt : parse_integer(std::string_view(text).substr(x + 1));
  if (!a || !b) throw retarget::InputError(option + " " + text + ": expected " + expected);
  return {*a, *b};
}

std::vector<double> parse_numbers(const std::string& text, std::size_t count, const std::string& option,
                                  const std::string& expected) {
  std::vector<double> values;
  std::string_view rest = text;
  while (true) {
    const auto comma = rest.find(',');
    const std::string_view cell = rest.substr(0, comma);
    double value = 0.0;
    const auto [end, error] = std::from_chars(cell.data(), cell.data() + cell.size(), value);
    if (cell.empty() || error != std::errc() || end != cell.data() + cell.size() || !std::isfinite(value))
      throw retarget::InputError(option + " " + text + ": expected " + expected);
    values.push_back(value);
    if (comma == std::string_view::npos) break;
    rest.remove_prefix(comma + 1);
  }
  if (values.size() != count) throw retarget::InputError(option + " " + text + ": expected " + expected);
  return values;
}

ImageSize parse_image_size(const std::string& text, const std::string& option) {
  const auto [width, height] = parse_pair(text, option, "WIDTHxHEIGHT in pixels, e.g. 1280x720");
  if (width < 16 || height < 16 || width > 16384 || height > 16384)
    throw retarget::InputError(option + " " + text + ": each side must be between 16 and 16384 pixels");
  return {width, height};
}

}  // namespace crowd::tools
