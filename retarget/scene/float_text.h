// Text for a float that reads back bit-identical, for every file this project writes (curve CSV,
// VectorCurve JSON). Readers parse numbers either straight to float (curve CSV, std::from_chars)
// or to double and then to float (JSON through nlohmann::json); the text is right for both.
//
// Contract: `value` must be finite. The text is the shortest decimal that survives both paths
// (at most max_digits10 = 9 significant digits), "-0.0" for negative zero (a JSON "-0" would
// read back as the integer 0), and never uses a locale.
#pragma once
#include <string>

namespace crowd::retarget {

std::string float_text(float value);

// For messages: float_text, or "nan", "inf", "-inf" for a value that is not finite.
std::string shown_float(float value);

}  // namespace crowd::retarget
