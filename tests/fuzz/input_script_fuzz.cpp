// Fuzz target: the viewer's input scripts (engine/viewer/input_script.h, `crowd view --script`).
#include <cstdint>

#include "engine/viewer/input_script.h"
#include "tests/fuzz/fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace crowd;
  const auto events =
      fuzz::parsed([&] { return engine::viewer::parse_input_script(fuzz::text_of(data, size), "fuzz.txt"); });
  if (!events) return 0;
  // The header's promise: frames never decrease.
  for (std::size_t i = 1; i < events->size(); ++i)
    if ((*events)[i].frame < (*events)[i - 1].frame) fuzz::broken("parse_input_script gave decreasing frames");
  return 0;
}
