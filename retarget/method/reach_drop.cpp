// Dropping unreachable targets: the walk back along the played curve (reach_drop.h). In float,
// operation for operation as shaders/include/motion.glsl does it.
#include "retarget/method/reach_drop.h"

#include <cmath>

namespace crowd::retarget {
namespace {

// The curve's knots in local time: every vertex, and a closed curve's end of the wrap segment.
class Knots {
 public:
  explicit Knots(const VectorCurve& curve)
      : curve_(curve), count_(static_cast<int>(curve.vertices.size()) + (curve.closed ? 1 : 0)) {}
  int count() const { return count_; }
  float at(int i) const {
    const auto& v = curve_.vertices;
    return i < static_cast<int>(v.size()) ? v[static_cast<std::size_t>(i)].time - v.front().time : curve_.period;
  }
  // The nearest knot strictly before (direction +1: a smaller time) or after (−1) `local`, or −1.
  int behind(float local, int direction) const {
    int low = 0, high = count_;  // the first knot whose time is >= local (direction +1) or > local (−1)
    while (low < high) {
      const int middle = (low + high) / 2;
      const bool before = direction > 0 ? at(middle) < local : at(middle) <= local;
      if (before) low = middle + 1; else high = middle;
    }
    if (direction > 0) return low - 1;
    return low < count_ ? low : -1;
  }

 private:
  const VectorCurve& curve_;
  int count_;
};

}  // namespace

DropResult drop_unreachable(const VectorCurve& curve, const GridMapping& mapping, const ReachLimits& reach, float time,
                            PlaybackMode mode, glm::vec3 mapped) {
  DropResult result;
  result.target = mapped;
  if (within_reach(mapped, reach)) return result;
  mode = resolved_playback(curve, mode);
  const PlayedTime played = played_time(curve, time, mode);
  const auto inside_at = [&](float local) { return within_reach(map_point(mapping, curve_at_local_time(curve, local)), reach); };

  const float length = playback_length(curve);
  const Knots knots(curve);
  float local = played.local;  // the last point tried, outside
  int direction = played.direction;
  float budget = length;
  for (int step = 0; step < 2 * knots.count() + 4 && budget > 0.0f; ++step) {
    const int k = knots.behind(local, direction);
    if (k < 0) {
      // An end of the curve: where playback came from before it.
      if (mode == PlaybackMode::Clamp) break;
      if (mode == PlaybackMode::PingPong) {
        direction = -direction;
        continue;
      }
      local = length;  // a loop: the closing point (closed) or the end of the previous pass (open)
      if (!curve.closed && inside_at(local)) {
        result.target = map_point(mapping, curve_at_local_time(curve, local));
        result.dropped = true;
        return result;
      }
      continue;
    }
    float next = knots.at(k);
    if (std::fabs(next - local) > budget) next = local - static_cast<float>(direction) * budget;
    budget -= std::fabs(next - local);
    // The segment in steps: its middle may pass through the reach while both ends lie outside.
    float outside = local;
    for (int s = 1; s <= kDropSubsteps; ++s) {
      const float at = local + (next - local) * (static_cast<float>(s) / static_cast<float>(kDropSubsteps));
      if (!inside_at(at)) {
        outside = at;
        continue;
      }
      // The crossing between `at` (inside) and `outside`.
      float inside = at;
      for (int b = 0; b < kDropBisections; ++b) {
        const float middle = 0.5f * (inside + outside);
        if (inside_at(middle)) inside = middle; else outside = middle;
      }
      result.target = map_point(mapping, curve_at_local_time(curve, inside));
      result.dropped = true;
      return result;
    }
    local = next;
  }
  clamp_to_reach(result.target, reach);
  result.clamped = true;
  return result;
}

}  // namespace crowd::retarget
