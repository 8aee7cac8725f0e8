// Reading a curve for `crowd curve ...`: a CSV of samples, with the options every curve
// subcommand shares (closedness, sample rate, units, the standard model).
#pragma once
#include <string>

#include <CLI/CLI.hpp>

#include "retarget/method/curve.h"

namespace crowd::tools {

struct CurveInputOptions {
  std::string path;
  std::string closed = "auto";  // "auto", "closed" or "open"
  float rate = 30.0f;           // Hz, when the CSV has no t column
  float units = 1.0f;           // metres per CSV unit
  // SKELETON:CHAIN of a builtin skeleton the curve was captured on (its bone lengths); empty:
  // the model the CSV's comment lines name, else arm2:arm.
  std::string model;
};

void add_curve_input_options(CLI::App& command, CurveInputOptions& options);

// Reads the CSV, applies units (to the samples and to bone lengths the CSV gives), decides
// closedness and attaches the standard model: --model when given; else the CSV's model lines
// (bone lengths from the file, or from the builtin skeleton of that name when the file gives
// none); else arm2:arm.
// "auto" closes a curve whose last sample is as close to its first as a typical step between
// neighbours (at most 1.5 × the median step), as digital contours like Teh and Chin's are.
retarget::RawCurve read_curve_input(const CurveInputOptions& options);

}  // namespace crowd::tools
