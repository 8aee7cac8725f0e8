// Start and end of the motion (paper II.B step 3, III.B: "set the minimum point of the initial
// motion curves in the direction of x as starting point e_start and e_end as the other side of
// the end"): the order in which a RawCurve's samples are played, and their playback times.
//
// Decisions where the paper is vague:
// - StartRule::SmallestX (default, the paper): the start is the sample with the smallest x; ties
//   go to the smallest y, then to the earliest sample.
//   * Closed curve: playback starts there and runs in the curve's own direction; the end is the
//     sample before the start (the loop closes back onto the start).
//   * Open curve: the rule does not apply. A closed loop has no first sample in time that
//     matters, so the paper's rule is free to say where playback begins; an open motion (a
//     punch, a stroke) has a beginning and an end in time, and playing it from its other end
//     would run it backwards (a punch that retracts first). So an open curve is always played
//     in its samples' time order: e_start is its first sample, e_end its last, whatever their x.
// - StartRule::CurveOrder: the captured order, index 0 first (open and closed alike).
// - Playback times keep every captured interval: a sample keeps its captured time, except that
//   a closed curve's samples before the start are shifted by one period, the period being the
//   captured span plus one mean sample interval for the closing step:
//   period = (t_last − t_first) · n / (n − 1). Times are computed in double; where float cannot
//   tell two of them apart the later one is moved to the next float up, so they always strictly
//   increase.
// Contract: the curve must have at least 3 samples, one time per sample, strictly increasing,
// else InputError.
#pragma once
#include <vector>

#include "retarget/method/curve.h"

namespace crowd::retarget {

enum class StartRule { SmallestX, CurveOrder };

struct PlaybackOrder {
  std::vector<int> order;  // order[p]: the RawCurve sample played p-th (a permutation of 0..n-1)
  std::vector<float> times;  // s, times[p]: when order[p] is played; strictly increasing
  float period = 0.0f;     // s, closed curves: one loop, times.front() to the start again; else 0
  int start() const { return order.front(); }  // e_start, a RawCurve sample index
  int end() const { return order.back(); }     // e_end
};

PlaybackOrder playback_order(const RawCurve& curve, StartRule rule = StartRule::SmallestX);

// The sample with the smallest x (ties: smallest y, then earliest) among all samples; the paper's
// e_start for a closed curve.
int smallest_x_sample(const RawCurve& curve);

}  // namespace crowd::retarget
