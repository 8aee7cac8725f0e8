// Playing the stored curve back (paper II.B.3, "Motion curves is a series of target points of
// terminal effector"): the effector target at a character's time, interpolated between the
// VectorCurve's vertices at their captured times, so playback keeps the captured speed.
//
// Decisions: linear interpolation along the polyline (the vectorized curve IS the polyline: the
// paper connects its vertices with straight lines, III.B). Time 0 is the curve's start (the
// first vertex). A closed curve's last segment runs back to the first vertex over the rest of
// its period. Per-frame kernel: no allocation, O(log vertices).
#pragma once
#include <string>
#include <string_view>

#include <glm/vec3.hpp>

#include "retarget/method/vector_curve.h"

namespace crowd::retarget {

enum class PlaybackMode {
  Auto,     // Loop for closed curves, PingPong for open ones (whose Loop would jump back)
  Loop,     // repeat from the start (closed curves wrap through their last segment; an open
            // curve's target jumps from its end back to its start)
  PingPong, // forward, then backward, then forward ...
  Clamp,    // hold the end once played
};

// The curve's position at `time` seconds after its start. Any finite time is valid (negative
// times count back from the start by the same rule). A curve with one vertex returns it.
glm::vec3 sample_vector_curve(const VectorCurve& curve, float time, PlaybackMode mode = PlaybackMode::Auto);

// Where playback is at `time`: `local` seconds after the first vertex, in [0, playback_length],
// moving forward (+1) or, in a ping-pong's way back, backward (−1).
struct PlayedTime {
  float local = 0.0f;
  int direction = 1;
};
PlayedTime played_time(const VectorCurve& curve, float time, PlaybackMode mode = PlaybackMode::Auto);

// The position `local` seconds after the first vertex, 0 <= local <= playback_length (a closed
// curve's wrap segment included). sample_vector_curve(curve, t, mode) is
// curve_at_local_time(curve, played_time(curve, t, mode).local).
glm::vec3 curve_at_local_time(const VectorCurve& curve, float local);

// `mode` with Auto resolved: Loop for a closed curve, PingPong for an open one.
PlaybackMode resolved_playback(const VectorCurve& curve, PlaybackMode mode);

// Length in seconds of one pass (open: first to last vertex; closed: the period).
float playback_length(const VectorCurve& curve);

std::string to_string(PlaybackMode mode);  // "auto", "loop", "ping-pong", "clamp"
PlaybackMode parse_playback_mode(std::string_view name, const std::string& where);

}  // namespace crowd::retarget
