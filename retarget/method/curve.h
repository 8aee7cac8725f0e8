// RawCurve: the captured motion of one end effector (paper II.B.1, "the initial motion curve"),
// before anything is extracted from it. Offline data: built once, then read-only.
//
// Contract: points are in metres in the standard model's chain-root frame (the project's convention: curves are
// stored in the standard model's chain-root frame), +Y up. A 2D curve has z == 0 for every point
// and lies in the chain-root frame's XY plane. Times are in seconds, strictly increasing.
// A closed curve's last point connects back to its first (the first point is not repeated).
#pragma once
#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

namespace crowd::retarget {

// The model the curve was captured on (paper II.B.1: "record the size of capture object and this
// movement joints chains"): which chain moved the effector, and its bone lengths, root to tip.
struct StandardModel {
  std::string skeleton;            // skeleton name, e.g. "arm2"
  std::string chain;               // chain name within it, e.g. "arm"
  std::vector<float> bone_lengths; // m, root to effector; empty: unknown (no scaling possible)
  float total_length() const;
};

struct RawCurve {
  int dimension = 2;               // 2 or 3
  bool closed = false;
  std::vector<glm::vec3> points;   // m, chain-root frame
  std::vector<float> times;        // s, one per point, strictly increasing
  StandardModel model;
};

// A curve needs this many samples for a cusp or a chord to mean anything.
inline constexpr std::size_t kMinCurvePoints = 3;

// Throws InputError ("curve: ...") unless there are kMinCurvePoints or more samples, all finite.
void validate_curve_points(std::span<const glm::vec3> points);

}  // namespace crowd::retarget
