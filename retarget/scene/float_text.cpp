#include "retarget/scene/float_text.h"

#include <charconv>
#include <cmath>
#include <limits>
#include <system_error>

namespace crowd::retarget {
namespace {

// decimal -> double -> float, as nlohmann::json and then JsonField::as_float read a number.
bool reads_back_through_double(const char* first, const char* last, float value) {
  double parsed = 0.0;
  const auto [end, error] = std::from_chars(first, last, parsed);
  return error == std::errc() && end == last && static_cast<float>(parsed) == value;
}

}  // namespace

std::string float_text(float value) {
  if (value == 0.0f) return std::signbit(value) ? "-0.0" : "0";
  char buffer[64];
  // The shortest text is chosen for float rounding; going through double first can, in rare cases
  // near a rounding boundary, land on the neighbouring float. max_digits10 digits never can: the
  // nearest 9-digit decimal is far closer to `value` than to either boundary.
  auto [end, error] = std::to_chars(buffer, buffer + sizeof buffer, value);
  if (error != std::errc() || !reads_back_through_double(buffer, end, value))
    end = std::to_chars(buffer, buffer + sizeof buffer, value, std::chars_format::general,
                        std::numeric_limits<float>::max_digits10)
              .ptr;
  return std::string(buffer, end);
}

std::string shown_float(float value) {
  if (std::isnan(value)) return "nan";
  if (std::isinf(value)) return value > 0.0f ? "inf" : "-inf";
  return float_text(value);
}

}  // namespace crowd::retarget
