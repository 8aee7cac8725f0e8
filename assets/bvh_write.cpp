// Writing a BvhMotion as BVH text. The motion is checked first against what parse_bvh accepts, so
// that every file written here reads back, bit for bit, to the motion it came from.
#include <cmath>
#include <cstddef>
#include <unordered_set>

#include "assets/bvh.h"
#include "retarget/scene/float_text.h"
#include "retarget/scene/input_error.h"

namespace crowd::assets {
namespace {

using retarget::float_text;
using retarget::InputError;

const char* channel_name(BvhChannel channel) {
  switch (channel) {
    case BvhChannel::Xposition: return "Xposition";
    case BvhChannel::Yposition: return "Yposition";
    case BvhChannel::Zposition: return "Zposition";
    case BvhChannel::Xrotation: return "Xrotation";
    case BvhChannel::Yrotation: return "Yrotation";
    case BvhChannel::Zrotation: break;
  }
  return "Zrotation";
}

bool writable_name(const std::string& name) {
  const auto blank = [](char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; };
  return !name.empty() && name.find('\n') == std::string::npos && !blank(name.front()) && !blank(name.back()) &&
         name.back() != '{';
}

// The depth-first order the text is written in must be the joints' own order, or the rows'
// values would no longer line up with the channels they belong to: each joint's parent is the
// previous joint or one of its ancestors.
void check_motion(const BvhMotion& motion) {
  const auto fail = [](const std::string& what) { throw InputError("BVH: " + what); };
  if (motion.joints.empty()) fail("expected at least one joint");
  std::vector<int> open;  // the ancestors of the next joint, root first
  std::unordered_set<std::string> names;
  for (std::size_t i = 0; i < motion.joints.size(); ++i) {
    const BvhJoint& joint = motion.joints[i];
    const std::string which = "joint " + std::to_string(i) + " \"" + joint.name + "\"";
    if (!writable_name(joint.name))
      fail(which + ": expected a non-empty name on one line without surrounding blanks or a final '{'");
    if (!names.insert(joint.name).second) fail(which + ": the name is used twice");
    if (i == 0 ? joint.parent != -1 : joint.parent < 0) fail(which + ": expected exactly one root, joint 0");
    while (!open.empty() && open.back() != joint.parent) open.pop_back();
    if (i > 0 && open.empty())
      fail(which + ": its parent is not the previous joint or one of its ancestors (joints must be in file order)");
    if (!std::isfinite(joint.offset.x) || !std::isfinite(joint.offset.y) || !std::isfinite(joint.offset.z))
      fail(which + ": expected a finite offset");
    if (joint.end_site) {
      if (!joint.channels.empty() || i == 0) fail(which + ": an End Site has a parent and no channels");
      if (joint.name != motion.joints[static_cast<std::size_t>(joint.parent)].name + "_end")
        fail(which + ": an End Site is named \"<parent name>_end\" (the name is not written)");
    } else {
      if (joint.channels.size() != 3 && joint.channels.size() != 6) fail(which + ": expected 3 or 6 channels");
      for (std::size_t a = 0; a < joint.channels.size(); ++a)
        for (std::size_t b = a + 1; b < joint.channels.size(); ++b)
          if (joint.channels[a] == joint.channels[b]) fail(which + ": a channel is given twice");
    }
    if (i > 0 && motion.joints[static_cast<std::size_t>(joint.parent)].end_site)
      fail(which + ": its parent is an End Site, which has no children");
    open.push_back(static_cast<int>(i));
  }
  if (motion.frame_count < 1) fail("expected at least one frame, got " + std::to_string(motion.frame_count));
  if (!std::isfinite(motion.frame_time) || !(motion.frame_time > 0.0f))
    fail("expected a finite frame time > 0, got " + retarget::shown_float(motion.frame_time));
  const auto expected = static_cast<std::size_t>(motion.frame_count) * static_cast<std::size_t>(motion.channel_count());
  if (motion.values.size() != expected)
    fail("expected " + std::to_string(expected) + " values (frames x channels), got " +
         std::to_string(motion.values.size()));
  for (std::size_t v = 0; v < motion.values.size(); ++v)
    if (!std::isfinite(motion.values[v])) fail("value " + std::to_string(v) + " is not finite");
}

std::string offset_line(const BvhJoint& joint) {
  return "OFFSET " + float_text(joint.offset.x) + ' ' + float_text(joint.offset.y) + ' ' + float_text(joint.offset.z) +
         '\n';
}

}  // namespace

std::string write_bvh(const BvhMotion& motion) {
  check_motion(motion);
  std::string out = "HIERARCHY\n";
  std::vector<int> open;  // joints whose '}' is still to come
  const auto close_until = [&](int parent) {
    while (!open.empty() && open.back() != parent) {
      open.pop_back();
      out.append(open.size(), '\t');
      out += "}\n";
    }
  };
  for (std::size_t i = 0; i < motion.joints.size(); ++i) {
    const BvhJoint& joint = motion.joints[i];
    close_until(joint.parent);
    const std::string indent(open.size(), '\t');
    out += indent + (joint.end_site ? std::string("End Site") : (i == 0 ? "ROOT " : "JOINT ") + joint.name) + '\n';
    out += indent + "{\n";
    out += indent + '\t' + offset_line(joint);
    if (!joint.end_site) {
      out += indent + "\tCHANNELS " + std::to_string(joint.channels.size());
      for (const BvhChannel channel : joint.channels) out += std::string(" ") + channel_name(channel);
      out += '\n';
    }
    open.push_back(static_cast<int>(i));
  }
  close_until(-1);
  out += "MOTION\nFrames: " + std::to_string(motion.frame_count) + "\nFrame Time: " + float_text(motion.frame_time) +
         '\n';
  const auto width = static_cast<std::size_t>(motion.channel_count());
  for (std::size_t v = 0; v < motion.values.size(); ++v) {
    out += float_text(motion.values[v]);
    out += (v + 1) % width == 0 ? '\n' : ' ';
  }
  return out;
}

}  // namespace crowd::assets
