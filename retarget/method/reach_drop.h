// Dropping unreachable targets (ReachMode::Drop, retarget/method/target_surface.h), the paper's own
// wording in IV.B: "we must limit the area of mapping motion curve, and only in the area within
// the scope the point can be effective". A mapped target outside the chain's reachable area
// (retarget/method/reach.h) is not effective: the effector holds the last reachable target, the point
// where the played curve last left the area.
//
// Every frame is solved from its time alone (retarget/method/character_retarget.h), so "last" is found
// by walking back along the curve from the current point, in the order it was played: toward
// the start on a forward pass, toward the end on a ping-pong's way back, across the wrap of a
// closed loop, over the jump back of a looping open curve (to the end of the previous pass),
// turning at a ping-pong's ends, and stopping at the start of a clamped one. Each segment is
// tried at kDropSubsteps points, each mapped (a segment whose ends both lie outside may pass
// through the reach between them); at the first one inside, the crossing is found by
// kDropBisections bisections of the curve's time (the segment is straight on the source surface,
// not on the target's). The walk covers at most one pass of the curve; when no point of it is
// reachable, the target is clamped instead.
#pragma once
#include <glm/vec3.hpp>

#include "retarget/method/curve_sampling.h"
#include "retarget/method/grid_mapping.h"
#include "retarget/method/reach.h"
#include "retarget/method/vector_curve.h"

namespace crowd::retarget {

inline constexpr int kDropSubsteps = 8;
inline constexpr int kDropBisections = 20;

struct DropResult {
  glm::vec3 target{0.0f};  // chain-root frame: the mapped point itself when it is reachable
  bool dropped = false;    // the mapped point was outside and a point behind it is held
  bool clamped = false;    // nothing on the curve is reachable: the point was clamped instead
};

// The target at curve time `time` (the character's clock times its speed plus its phase) under
// `mode`; `mapped` is the curve's point at that time, mapped (the caller has it already).
// Allocates nothing.
DropResult drop_unreachable(const VectorCurve& curve, const GridMapping& mapping, const ReachLimits& reach, float time,
                            PlaybackMode mode, glm::vec3 mapped);

}  // namespace crowd::retarget
