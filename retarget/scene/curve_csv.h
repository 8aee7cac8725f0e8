// Curve CSV (paper II.B step 1, "read the initial motion curves"): the plain-text form of a
// RawCurve, one sample per line, for curves captured elsewhere or typed by hand.
//
// Format: optional comment lines, a header line naming the columns, then one row per sample.
//   - Comments: lines before the header whose first non-blank character is `#`. Two of them
//     carry the standard model the curve was captured on (paper II.B.1: "record the size of
//     capture object and this movement joints chains"), each at most once:
//       `# model: SKELETON:CHAIN`             (names, e.g. `arm2:arm`; both non-empty)
//       `# bone_lengths: L1, L2, ...`         (the chain's bones root to effector, > 0, in the
//                                              samples' units; only with a model line)
//     Any other comment is free text and ignored.
//   - Columns: `x` and `y` are required; `z` is optional (present: a 3D curve, else 2D with
//     z = 0); `t` is optional (seconds; absent: sample i is at i / sample_rate). Any order, each
//     at most once, names matched exactly after trimming spaces; no other column is accepted.
//   - Cells: decimal numbers ("1", "-0.25", "+3e-2"), spaces around them ignored. NaN and
//     infinity, empty cells, other text and values outside float range are rejected.
//   - Line ends LF or CRLF; a UTF-8 byte order mark before the header and blank lines are skipped.
//   - Times, when given, must be strictly increasing. At least 3 samples.
// Units: metres in the standard model's chain-root frame, seconds (RawCurve's contract). The
// returned curve's `model` is what the model lines say (bone lengths empty when none are given),
// or empty without them.
// Errors are InputError "SOURCE:LINE: what was expected, got what" (SOURCE: the path or name).
#pragma once
#include <filesystem>
#include <span>
#include <string>
#include <string_view>

#include "retarget/method/curve.h"

namespace crowd::retarget {

struct CurveCsvOptions {
  // The CSV cannot say whether its last sample joins its first: the caller decides.
  bool closed = false;
  // Hz; the time step for files without a `t` column (finite, > 0). Ignored when `t` is present.
  float sample_rate = 30.0f;
};

RawCurve parse_curve_csv(std::string_view text, const std::string& source, const CurveCsvOptions& options = {});
RawCurve load_curve_csv(const std::filesystem::path& path, const CurveCsvOptions& options = {});

// `comments` (each one line, written as `# ` + text), then the model lines when the curve has a
// model, then the header `x,y,t` (2D) or `x,y,z,t` (3D) and one row per sample; every number
// reads back bit-identical (retarget/scene/float_text.h). Writing the text to a file (atomically) is
// the caller's business. The curve must be valid (dimension 2 or 3, one time per point, a model
// name without ':' or line breaks), else InputError.
std::string write_curve_csv(const RawCurve& curve, std::span<const std::string> comments = {});

}  // namespace crowd::retarget
