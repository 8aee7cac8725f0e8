// Fuzz target: the curve CSV reader (retarget/scene/curve_csv.h), open and closed, and its promise that
// write_curve_csv gives text that reads back to the same curve, bit for bit.
#include <bit>
#include <cstdint>

#include "retarget/scene/curve_csv.h"
#include "tests/fuzz/fuzz_support.h"

namespace {

using crowd::retarget::RawCurve;

bool same_floats(float a, float b) { return std::bit_cast<std::uint32_t>(a) == std::bit_cast<std::uint32_t>(b); }

bool same_curve(const RawCurve& a, const RawCurve& b) {
  if (a.dimension != b.dimension || a.closed != b.closed || a.points.size() != b.points.size() ||
      a.times.size() != b.times.size() || a.model.skeleton != b.model.skeleton || a.model.chain != b.model.chain ||
      a.model.bone_lengths.size() != b.model.bone_lengths.size())
    return false;
  for (std::size_t i = 0; i < a.points.size(); ++i)
    for (int axis = 0; axis < 3; ++axis)
      if (!same_floats(a.points[i][axis], b.points[i][axis])) return false;
  for (std::size_t i = 0; i < a.times.size(); ++i)
    if (!same_floats(a.times[i], b.times[i])) return false;
  for (std::size_t i = 0; i < a.model.bone_lengths.size(); ++i)
    if (!same_floats(a.model.bone_lengths[i], b.model.bone_lengths[i])) return false;
  return true;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace crowd;
  const std::string_view text = fuzz::text_of(data, size);
  // The CSV cannot say whether it is closed; the last byte decides, so both kinds are read.
  retarget::CurveCsvOptions options;
  options.closed = size > 0 && (data[size - 1] & 1) != 0;
  const auto curve = fuzz::parsed([&] { return retarget::parse_curve_csv(text, "fuzz.csv", options); });
  if (!curve) return 0;
  const std::string written =
      fuzz::must([&] { return retarget::write_curve_csv(*curve); }, "write_curve_csv refused a curve the reader gave");
  const RawCurve again = fuzz::must([&] { return retarget::parse_curve_csv(written, "written.csv", options); },
                                    "the CSV that write_curve_csv gave does not read back");
  if (!same_curve(*curve, again)) fuzz::broken("the CSV that write_curve_csv gave reads back to another curve");
  return 0;
}
