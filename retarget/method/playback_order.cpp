#include "retarget/method/playback_order.h"

#include <cmath>
#include <string>

#include "retarget/scene/input_error.h"

namespace crowd::retarget {
namespace {

constexpr std::size_t kMinPoints = 3;

// Strict "comes first" for the paper's start rule: smaller x, then smaller y, then earlier.
bool starts_before(const RawCurve& curve, int a, int b) {
  const glm::vec3& p = curve.points[a];
  const glm::vec3& q = curve.points[b];
  if (p.x != q.x) return p.x < q.x;
  if (p.y != q.y) return p.y < q.y;
  return a < b;
}

void validate(const RawCurve& curve) {
  if (curve.points.size() < kMinPoints)
    throw InputError("curve: expected at least " + std::to_string(kMinPoints) + " samples, got " +
                     std::to_string(curve.points.size()));
  if (curve.times.size() != curve.points.size())
    throw InputError("curve: expected one time per sample, got " + std::to_string(curve.times.size()) +
                     " times for " + std::to_string(curve.points.size()) + " samples");
  for (std::size_t i = 0; i < curve.times.size(); ++i) {
    if (!std::isfinite(curve.times[i]))
      throw InputError("curve: times[" + std::to_string(i) + "]: expected a finite time");
    if (i > 0 && !(curve.times[i] > curve.times[i - 1]))
      throw InputError("curve: times[" + std::to_string(i) + "]: expected a time later than times[" +
                       std::to_string(i - 1) + "] (times strictly increase)");
  }
}

}  // namespace

int smallest_x_sample(const RawCurve& curve) {
  int best = 0;
  for (int i = 1; i < static_cast<int>(curve.points.size()); ++i)
    if (starts_before(curve, i, best)) best = i;
  return best;
}

PlaybackOrder playback_order(const RawCurve& curve, StartRule rule) {
  validate(curve);
  const int n = static_cast<int>(curve.points.size());
  const double first_time = curve.times.front();
  const double last_time = curve.times.back();

  PlaybackOrder playback;
  playback.order.resize(n);
  std::vector<double> times(n);
  if (curve.closed) {
    const int start = rule == StartRule::SmallestX ? smallest_x_sample(curve) : 0;
    const double period = (last_time - first_time) * n / (n - 1);
    playback.period = static_cast<float>(period);
    for (int p = 0; p < n; ++p) {
      const int sample = (start + p) % n;
      playback.order[p] = sample;
      times[p] = curve.times[sample] + (sample < start ? period : 0.0);
    }
  } else {
    for (int p = 0; p < n; ++p) {
      playback.order[p] = p;
      times[p] = curve.times[p];
    }
  }
  playback.times.resize(n);
  for (int p = 0; p < n; ++p) {
    float time = static_cast<float>(times[p]);
    if (p > 0 && !(time > playback.times[p - 1])) time = std::nextafter(playback.times[p - 1], HUGE_VALF);
    playback.times[p] = time;
  }
  // One loop must still end after the last played sample once rounded to float.
  while (curve.closed && !(playback.times.front() + playback.period > playback.times.back()))
    playback.period = std::nextafter(playback.period, HUGE_VALF);
  return playback;
}

}  // namespace crowd::retarget
