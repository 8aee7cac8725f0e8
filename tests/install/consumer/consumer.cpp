// Uses each installed library once: the method retargets the built-in default scene's curve onto
// a character and solves its arms (retarget), a BVH clip round-trips (assets), and the
// acquisition refuses a missing drawing by name (acquire). Prints what it did; exit 1 on a
// wrong result.
#include <cstdio>
#include <string>
#include <vector>

#include "acquire/drawing_curve.h"
#include "assets/bvh.h"
#include "retarget/scene/crowd.h"
#include "retarget/method/crowd_motion.h"
#include "retarget/scene/input_error.h"
#include "retarget/scene/scene.h"

int main() {
  using namespace crowd;
  retarget::Scene scene = retarget::builtin_scene("default");
  scene.characters.count = 3;
  const auto characters = retarget::generate_crowd(scene.characters, scene.seed, scene.motion);
  const retarget::CrowdMotion motion(scene);
  const retarget::Character& character = characters.at(2);
  std::vector<retarget::CharacterRetarget> retargets;
  for (std::size_t d = 0; d < motion.drives(character.kind).size(); ++d) retargets.push_back(motion.make_drive(character, d));
  const auto& kind = scene.characters.kinds.at(static_cast<std::size_t>(character.kind));
  std::vector<glm::vec3> joints(kind.skeleton.joints.size());
  std::vector<retarget::DrivePose> drives(retargets.size());
  retarget::pose_character(motion, character, retargets, 0.5f, joints, drives);
  std::printf("retarget: %zu joints posed, %zu chains, effector error %.3g m\n", joints.size(), drives.size(),
              static_cast<double>(drives.at(0).ik.error));
  if (drives.empty() || !(drives[0].ik.error <= scene.motion.tolerance)) return 1;

  const std::string clip =
      "HIERARCHY\nROOT Hips\n{\n  OFFSET 0 0 0\n  CHANNELS 3 Xposition Yposition Zposition\n  JOINT Arm\n  {\n"
      "    OFFSET 0 10 0\n    CHANNELS 3 Zrotation Xrotation Yrotation\n    End Site\n    {\n      OFFSET 0 5 0\n    }\n"
      "  }\n}\nMOTION\nFrames: 2\nFrame Time: 0.0333333\n0 0 0 0 0 0\n1 2 3 10 20 30\n";
  const assets::BvhMotion bvh = assets::parse_bvh(clip, "clip.bvh");
  const assets::BvhMotion again = assets::parse_bvh(assets::write_bvh(bvh), "again.bvh");
  std::printf("assets:   BVH of %d frames read, written and read back\n", again.frame_count);
  if (again.frame_count != 2) return 1;

  try {
    (void)acquire::curve_from_drawing("no-such-drawing.png", acquire::DrawingOptions{});
    return 1;
  } catch (const retarget::InputError& error) {
    std::printf("acquire:  %s\n", error.what());
  }
  return 0;
}
