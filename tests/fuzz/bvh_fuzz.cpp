// Fuzz target: the BVH reader (assets/bvh.h) and what the tools do with a motion it gave: write it
// back (which must be taken and read back to the same text), pose it, guess its units, make the
// skeleton a scene's "bvh:" kind stands on, and take a joint's track as a curve.
#include <cstdint>

#include "assets/bvh.h"
#include "assets/bvh_curve.h"
#include "assets/bvh_skeleton.h"
#include "tests/fuzz/fuzz_support.h"
#include "tests/fuzz/skeleton_contract.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace crowd;
  const auto motion = fuzz::parsed([&] { return assets::parse_bvh(fuzz::text_of(data, size), "fuzz.bvh"); });
  if (!motion) return 0;

  const std::string written =
      fuzz::must([&] { return assets::write_bvh(*motion); }, "write_bvh refused a motion the reader gave");
  const assets::BvhMotion again = fuzz::must([&] { return assets::parse_bvh(written, "written.bvh"); },
                                             "the text that write_bvh gave does not read back");
  // Every value is written exactly, so the same motion writes the same text.
  if (fuzz::must([&] { return assets::write_bvh(again); }, "writing the motion read back") != written)
    fuzz::broken("the text that write_bvh gave reads back to another motion");

  (void)assets::bvh_pose(*motion, 0);
  (void)assets::bvh_pose(*motion, motion->frame_count - 1);
  const float units = assets::default_bvh_units(*motion);
  fuzz::check_skeleton(fuzz::must([&] { return assets::bvh_skeleton(*motion, units, "fuzz"); },
                                  "bvh_skeleton refused a motion the reader gave"),
                       "bvh_skeleton");

  // The last joint's track relative to the root, as `crowd curve from-bvh` takes it: refused
  // (InputError) when no bone of positive length joins them or there are too few frames.
  if (motion->joints.size() < 2) return 0;
  assets::BvhCurveOptions options;
  options.source = "fuzz.bvh";
  options.joint = motion->joints.back().name;
  options.relative_to = motion->joints.front().name;
  options.metres_per_unit = units;
  try {
    (void)assets::bvh_joint_curve(*motion, options);
  } catch (const retarget::InputError&) {
  }
  return 0;
}
