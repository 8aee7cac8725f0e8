// The skeleton contract (retarget/scene/skeleton.h) as the fuzz targets check it on every skeleton a
// reader gives: joint 0 the only root, parents before children, names that tell joints apart
// (chains and scenes find joints by name), radii > 0, chains that are parent-child paths, unit
// poles and limit axes.
#pragma once
#include <cmath>
#include <set>
#include <string>

#include <glm/geometric.hpp>

#include "retarget/scene/skeleton.h"
#include "tests/fuzz/fuzz_support.h"

namespace crowd::fuzz {

inline bool unit(const glm::vec3& v) { return std::abs(glm::length(v) - 1.0f) < 1e-4f; }

inline void check_skeleton(const retarget::Skeleton& skeleton, const std::string& who) {
  if (skeleton.joints.empty()) broken(who + " gave a skeleton without joints");
  std::set<std::string> names;
  for (std::size_t j = 0; j < skeleton.joints.size(); ++j) {
    const retarget::Joint& joint = skeleton.joints[j];
    if (j == 0 ? joint.parent != -1 : (joint.parent < 0 || static_cast<std::size_t>(joint.parent) >= j))
      broken(who + " gave joint " + std::to_string(j) + " a parent that does not come before it");
    if (!names.insert(joint.name).second) broken(who + " gave two joints the name \"" + joint.name + "\"");
    if (!(joint.radius > 0.0f)) broken(who + " gave joint \"" + joint.name + "\" a radius that is not > 0");
    if (joint.limit.kind != retarget::LimitKind::None && !unit(joint.limit.axis))
      broken(who + " gave joint \"" + joint.name + "\" a limit axis that is not a unit vector");
  }
  for (const retarget::Chain& chain : skeleton.chains) {
    if (chain.joints.size() < 2) broken(who + " gave chain \"" + chain.name + "\" no bone");
    if (chain.pole && !unit(*chain.pole))
      broken(who + " gave chain \"" + chain.name + "\" a pole that is not a unit vector");
    for (std::size_t i = 0; i < chain.joints.size(); ++i) {
      const int joint = chain.joints[i];
      if (joint < 0 || static_cast<std::size_t>(joint) >= skeleton.joints.size())
        broken(who + " gave chain \"" + chain.name + "\" a joint index out of range");
      if (i > 0 && skeleton.joints[static_cast<std::size_t>(joint)].parent != chain.joints[i - 1])
        broken(who + " gave chain \"" + chain.name + "\" joints that are not parent and child");
    }
  }
}

}  // namespace crowd::fuzz
