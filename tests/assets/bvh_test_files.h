// What the BVH tests share: the shared CMU clips, and a small MotionBuilder-style file written
// here so that the dialect's quirks are exercised whether or not the shared data is present.
#pragma once
#include <filesystem>
#include <string>

#include "retarget/scene/input_error.h"

namespace crowd::assets::testing {

inline const std::filesystem::path kSharedData(CROWD_SHARED_DATA_DIR);
inline const std::filesystem::path kCmuWave = kSharedData / "mocap/cmu_13_26_direct_traffic_wave.bvh";
inline const std::filesystem::path kCmuClips[] = {kCmuWave, kSharedData / "mocap/cmu_02_01_walk.bvh",
                                                 kSharedData / "mocap/cmu_05_06_dance.bvh"};

// MotionBuilder writes CRLF, tabs, names with a namespace, position channels after rotations,
// other rotation orders than CMU's ZYX and six channels on joints below the root. This file has
// all of that, an End Site at depth 4, a "{" on its JOINT line and keywords in other cases; its
// root's channels, Yposition Zrotation Xposition Xrotation Zposition Yrotation, interleave the
// positions with a ZXY rotation; the spine rotates XYZ.
inline std::string motionbuilder_bvh() {
  std::string text =
      "HIERARCHY\r\n"
      "ROOT mixamorig:Hips\r\n"
      "{\r\n"
      "\tOFFSET\t1.5\t-2\t0.25\r\n"
      "\tCHANNELS 6 Yposition Zrotation Xposition Xrotation Zposition Yrotation\r\n"
      "\tJOINT mixamorig:Spine\r\n"
      "\t{\r\n"
      "\t\tOFFSET 0 10.5 -1.25\r\n"
      "\t\tCHANNELS 3 Xrotation Yrotation Zrotation\r\n"
      "\t\tJOINT mixamorig:RightArm {\r\n"
      "\t\t\tOFFSET -15 5 0\r\n"
      "\t\t\tCHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\r\n"
      "\t\t\tjoint mixamorig:RightForeArm\r\n"
      "\t\t\t{\r\n"
      "\t\t\t\tOFFSET -25 0 0\r\n"
      "\t\t\t\tCHANNELS 3 zrotation xrotation yrotation\r\n"
      "\t\t\t\tEnd Site\r\n"
      "\t\t\t\t{\r\n"
      "\t\t\t\t\tOFFSET -20 0 0\r\n"
      "\t\t\t\t}\r\n"
      "\t\t\t}\r\n"
      "\t\t}\r\n"
      "\t}\r\n"
      "\tJOINT mixamorig:LeftUpLeg\r\n"
      "\t{\r\n"
      "\t\tOFFSET 8 -5 0\r\n"
      "\t\tCHANNELS 3 Yrotation Xrotation Zrotation\r\n"
      "\t\tend site\r\n"
      "\t\t{\r\n"
      "\t\t\tOFFSET 0 -45 0\r\n"
      "\t\t}\r\n"
      "\t}\r\n"
      "}\r\n"
      "MOTION\r\n"
      "Frames:\t3\r\n"
      "Frame time: 0.0333333\r\n";
  // root (Ypos Zrot Xpos Xrot Zpos Yrot), spine (X Y Z), arm (pos, Z X Y), forearm (Z X Y), leg (Y X Z)
  text += "90\t0\t0\t0\t0\t0\t0\t0\t0\t0\t0\t0\t0\t0\t0\t0\t0\t0\t0\t0\t0\r\n";
  text += "91.5\t90\t2\t0\t-3\t0\t0\t0\t90\t0.5\t0\t0\t0\t90\t0\t-90\t0\t0\t30\t0\t0\r\n";
  text += "89\t12.5\t-1\t-20\t4\t33\t-7.25\t15\t60\t1\t-2\t3\t45\t-30\t10\t20\t-40\t5\t-10\t25\t35\r\n";
  return text;
}

// The message of the InputError `action` throws, or "no error".
template <class Action>
std::string input_error(Action&& action) {
  try {
    action();
  } catch (const retarget::InputError& e) {
    return e.what();
  }
  return "no error";
}

}  // namespace crowd::assets::testing
