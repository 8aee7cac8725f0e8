#include "retarget/method/curve_sampling.h"

#include <algorithm>
#include <cmath>

#include "retarget/scene/input_error.h"

namespace crowd::retarget {

glm::vec3 curve_at_local_time(const VectorCurve& curve, float local) {
  const auto& v = curve.vertices;
  const float t = v.front().time + local;
  if (curve.closed && t >= v.back().time) {
    // The wrap segment: from the last vertex back to the first, over the rest of the period.
    const float wrap = curve.period - (v.back().time - v.front().time);
    const float f = wrap > 0.0f ? std::clamp((t - v.back().time) / wrap, 0.0f, 1.0f) : 1.0f;
    return v.back().position + (v.front().position - v.back().position) * f;
  }
  // The first vertex whose time is after t; t lies on the segment ending there.
  const auto next = std::upper_bound(v.begin(), v.end(), t, [](float value, const CurveVertex& vertex) {
    return value < vertex.time;
  });
  if (next == v.begin()) return v.front().position;
  if (next == v.end()) return v.back().position;
  const auto& a = *(next - 1);
  const auto& b = *next;
  const float f = (t - a.time) / (b.time - a.time);  // times strictly increase: no division by 0
  return a.position + (b.position - a.position) * f;
}

float playback_length(const VectorCurve& curve) {
  if (curve.vertices.empty()) return 0.0f;
  return curve.closed ? curve.period : curve.vertices.back().time - curve.vertices.front().time;
}

PlaybackMode resolved_playback(const VectorCurve& curve, PlaybackMode mode) {
  if (mode != PlaybackMode::Auto) return mode;
  return curve.closed ? PlaybackMode::Loop : PlaybackMode::PingPong;
}

PlayedTime played_time(const VectorCurve& curve, float time, PlaybackMode mode) {
  const float length = playback_length(curve);
  PlayedTime played;
  if (curve.vertices.size() <= 1 || !(length > 0.0f) || !std::isfinite(time)) return played;
  switch (resolved_playback(curve, mode)) {
    case PlaybackMode::Auto:  // resolved above
      [[fallthrough]];
    case PlaybackMode::Loop:
      played.local = std::fmod(time, length);
      if (played.local < 0.0f) played.local += length;
      break;
    case PlaybackMode::PingPong: {
      float phase = std::fmod(time, 2.0f * length);
      if (phase < 0.0f) phase += 2.0f * length;
      played.local = phase <= length ? phase : 2.0f * length - phase;
      played.direction = phase <= length ? 1 : -1;
      break;
    }
    case PlaybackMode::Clamp:
      played.local = std::clamp(time, 0.0f, length);
      break;
  }
  played.local = std::clamp(played.local, 0.0f, length);
  return played;
}

glm::vec3 sample_vector_curve(const VectorCurve& curve, float time, PlaybackMode mode) {
  if (curve.vertices.empty()) return glm::vec3(0.0f);
  const float length = playback_length(curve);
  if (curve.vertices.size() == 1 || !(length > 0.0f) || !std::isfinite(time)) return curve.vertices.front().position;
  return curve_at_local_time(curve, played_time(curve, time, mode).local);
}

std::string to_string(PlaybackMode mode) {
  switch (mode) {
    case PlaybackMode::Auto: return "auto";
    case PlaybackMode::Loop: return "loop";
    case PlaybackMode::PingPong: return "ping-pong";
    case PlaybackMode::Clamp: return "clamp";
  }
  return "loop";
}

PlaybackMode parse_playback_mode(std::string_view name, const std::string& where) {
  if (name == "auto") return PlaybackMode::Auto;
  if (name == "loop") return PlaybackMode::Loop;
  if (name == "ping-pong") return PlaybackMode::PingPong;
  if (name == "clamp") return PlaybackMode::Clamp;
  throw InputError(where + ": expected \"auto\", \"loop\", \"ping-pong\" or \"clamp\", got \"" + std::string(name) +
                   "\"");
}

}  // namespace crowd::retarget
