// Fuzz target: the stored VectorCurve reader (retarget/method/vector_curve.h), and its promise that
// write_vector_curve_json takes every curve it gave and writes text that reads back to it.
#include <cstdint>

#include "retarget/method/vector_curve.h"
#include "tests/fuzz/fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace crowd;
  const auto curve =
      fuzz::parsed([&] { return retarget::parse_vector_curve_json(fuzz::text_of(data, size), "fuzz.json"); });
  if (!curve) return 0;
  (void)curve->duration();
  const std::string written = fuzz::must([&] { return retarget::write_vector_curve_json(*curve); },
                                         "write_vector_curve_json refused a curve the reader gave");
  const retarget::VectorCurve again =
      fuzz::must([&] { return retarget::parse_vector_curve_json(written, "written.json"); },
                 "the JSON that write_vector_curve_json gave does not read back");
  // Every float is written exactly, so the same curve writes the same text.
  if (fuzz::must([&] { return retarget::write_vector_curve_json(again); }, "writing the curve read back") != written)
    fuzz::broken("the JSON that write_vector_curve_json gave reads back to another curve");
  return 0;
}
