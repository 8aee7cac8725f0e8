// Fuzz target: the skeleton JSON reader (retarget/scene/skeleton.h), the contract of what it gives, and
// the rest-pose queries every user of a skeleton makes first.
#include <cstdint>

#include "retarget/scene/skeleton.h"
#include "tests/fuzz/fuzz_support.h"
#include "tests/fuzz/skeleton_contract.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace crowd;
  const auto skeleton =
      fuzz::parsed([&] { return retarget::parse_skeleton(fuzz::text_of(data, size), "fuzz.json"); });
  if (!skeleton) return 0;
  fuzz::check_skeleton(*skeleton, "parse_skeleton");
  (void)skeleton->rest_positions();
  for (const retarget::Chain& chain : skeleton->chains) (void)skeleton->chain_bone_lengths(chain);
  for (std::size_t j = 0; j < skeleton->joints.size(); ++j) (void)skeleton->joint_sphere_radius(static_cast<int>(j));
  return 0;
}
