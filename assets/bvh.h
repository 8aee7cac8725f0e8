// BVH motion capture (Biovision Hierarchy), in and out: the format CMU's mocap database and most
// animation tools exchange skeletons and motion in.
//
// Reading: the HIERARCHY (one ROOT, JOINT, End Site, OFFSET, CHANNELS with any of the six channel
// names in any order, so any rotation order) and the MOTION (Frames, Frame Time, one row of
// channel values per frame). The CMU and MotionBuilder dialects (keywords and channel names in any
// case, tabs or spaces, LF or CRLF, mixed in one file, a UTF-8 byte order mark) are read alike.
// A joint's name is the rest of its ROOT or JOINT line, so it may hold spaces; a "{" ending that
// line opens the joint's block. A CHANNELS line lists its count and all its names on that line.
// Values are kept as written: file units (the caller scales) and degrees.
// Errors (InputError "SOURCE:LINE: what was expected, got what"): a missing or unknown keyword, a
// brace out of place, a file that ends inside the hierarchy, a second ROOT, an unknown channel
// name or one given twice, a channel count that is not 3 or 6 for a root or joint or that differs
// from the names listed, a joint name used twice (End Sites included: a joint may have one), a
// row with too few or too many values, fewer or more rows than Frames says, Frames < 1, a value
// that is not a finite float, a Frame Time that is not > 0, an empty hierarchy.
//
// Writing: `write_bvh` produces text that `parse_bvh` reads back to the same joints, channels and
// values, bit for bit (retarget/scene/float_text.h): LF line ends, tab indentation, one row per frame.
// An End Site's name is not written (the reader names it "<parent name>_end" again). The motion
// must be one that `parse_bvh` could have returned (joints in file order, parents first, names
// unique, one line each without surrounding blanks, channels 3 or 6 on every joint and none on an
// End Site, which has no children, Frames >= 1, values finite); else InputError ("BVH: ...").
#pragma once
#include <filesystem>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <glm/gtc/quaternion.hpp>
#include <glm/vec3.hpp>

namespace crowd::assets {

enum class BvhChannel { Xposition, Yposition, Zposition, Xrotation, Yrotation, Zrotation };

struct BvhJoint {
  std::string name;                  // an End Site is named "<parent name>_end"
  int parent = -1;                   // index into BvhMotion::joints, -1 for the root
  glm::vec3 offset{0.0f};            // file units, in the parent's frame
  std::vector<BvhChannel> channels;  // in file order; empty for an End Site
  bool end_site = false;
};

struct BvhMotion {
  std::vector<BvhJoint> joints;  // parents before children, in file order (depth first)
  float frame_time = 0.0f;       // s
  int frame_count = 0;
  std::vector<float> values;     // frame_count × channel_count(), frame after frame (degrees, units)

  int channel_count() const;
  std::span<const float> frame(int index) const;  // index in [0, frame_count), else std::out_of_range
  int find(std::string_view joint_name) const;    // -1 when absent
};

BvhMotion parse_bvh(std::string_view text, const std::string& source);
// Reads the file (retarget/scene/text_file.h) and parses it with its path as the source.
BvhMotion load_bvh(const std::filesystem::path& path);
std::string write_bvh(const BvhMotion& motion);

// Forward kinematics of one frame (in [0, frame_count), else std::out_of_range): every joint's
// world position (file units) and rotation. Each joint's local transform is its offset plus its
// position channels (a translation in the parent's frame, wherever they stand among the channels),
// then its rotation channels composed in file order (Zrotation Yrotation Xrotation means
// R = Rz · Ry · Rx, each a right-handed rotation by the value in degrees about that axis).
// Positions are in the root's parent frame, the file's world; rotations map a joint's frame to
// the world, so a child sits at position[parent] + rotation[parent] · (offset + its positions).
// An End Site has its parent's rotation.
struct BvhPose {
  std::vector<glm::vec3> positions;
  std::vector<glm::quat> rotations;
};
BvhPose bvh_pose(const BvhMotion& motion, int frame);

// Metres per file unit for a file that does not say. The rule, in this order:
//   - CMU's files: a joint named "LHipJoint" or "RHipJoint" and one named "LowerBack" (the CMU
//     ASF skeleton's names), and the root 10 to 30 units above the lowest joint at frame 0 (CMU's
//     hips are about 17 units up): CMU ASF units, 0.0254 / 0.45 = 0.056444 m (an inch / 0.45);
//   - else the root more than 10 units above its lowest joint at frame 0: centimetres (0.01);
//   - else metres (1).
// `motion` must have a frame (std::out_of_range otherwise).
float default_bvh_units(const BvhMotion& motion);

// "cm", "m", "in" or a positive finite number of metres per unit; InputError naming `option`
// otherwise ("--units yd: expected cm, m, in or metres per unit (a number > 0)").
float parse_bvh_units(std::string_view text, const std::string& option);

}  // namespace crowd::assets
