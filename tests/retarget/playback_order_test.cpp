#include "retarget/method/playback_order.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "retarget/scene/input_error.h"
#include "tests/retarget/curve_shapes.h"

namespace crowd::retarget {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

RawCurve with_times(std::vector<glm::vec3> points, std::vector<float> times, bool closed) {
  RawCurve curve;
  curve.closed = closed;
  curve.points = std::move(points);
  curve.times = std::move(times);
  return curve;
}

TEST(PlaybackOrder, ClosedCurveStartsAtTheSmallestXAndEndsJustBeforeIt) {
  // Smallest x = -1 at samples 2 and 3; the smaller y (-2, sample 3) wins.
  const RawCurve curve = with_times({{0, 0, 0}, {1, 1, 0}, {-1, 0, 0}, {-1, -2, 0}, {0, -3, 0}},
                                    {0.0f, 0.5f, 1.0f, 1.5f, 2.0f}, true);
  EXPECT_EQ(smallest_x_sample(curve), 3);
  const PlaybackOrder playback = playback_order(curve);
  EXPECT_THAT(playback.order, ElementsAre(3, 4, 0, 1, 2));
  EXPECT_EQ(playback.start(), 3);
  EXPECT_EQ(playback.end(), 2);
  // period = 2 s · 5 / 4: the captured span plus one mean interval for the closing step.
  EXPECT_FLOAT_EQ(playback.period, 2.5f);
  EXPECT_THAT(playback.times, ElementsAre(1.5f, 2.0f, 2.5f, 3.0f, 3.5f));
}

TEST(PlaybackOrder, TiesGoToTheEarliestSample) {
  const RawCurve curve = with_times({{1, 0, 0}, {0, 0, 0}, {2, 0, 0}, {0, 0, 0}}, {0, 1, 2, 3}, true);
  EXPECT_EQ(smallest_x_sample(curve), 1);
  EXPECT_EQ(playback_order(curve).start(), 1);
}

TEST(PlaybackOrder, CurveOrderKeepsTheCapturedOrder) {
  const RawCurve curve = test::curve_of(test::square(3, 3.0f), true);
  const PlaybackOrder closed = playback_order(test::curve_of(test::rotated_start(test::square(3, 3.0f), 4), true),
                                              StartRule::CurveOrder);
  EXPECT_EQ(closed.start(), 0);
  EXPECT_EQ(closed.end(), 11);
  EXPECT_EQ(closed.times, curve.times);
  RawCurve open = curve;
  open.closed = false;
  const PlaybackOrder forwards = playback_order(open, StartRule::CurveOrder);
  EXPECT_EQ(forwards.period, 0.0f);
  EXPECT_EQ(forwards.times, curve.times);
}

TEST(PlaybackOrder, OpenCurveIsPlayedInItsTimeOrderWhateverItsX) {
  // The smallest x is inside (sample 1), and the last sample's x is smaller than the first's:
  // an open motion still runs forwards in time, from its first sample to its last.
  for (const StartRule rule : {StartRule::SmallestX, StartRule::CurveOrder}) {
    const RawCurve forwards = with_times({{0, 0, 0}, {-5, 1, 0}, {3, 0, 0}}, {0.0f, 0.25f, 1.0f}, false);
    const PlaybackOrder a = playback_order(forwards, rule);
    EXPECT_THAT(a.order, ElementsAre(0, 1, 2));
    EXPECT_THAT(a.times, ElementsAre(0.0f, 0.25f, 1.0f));

    // A punch: out along -x, back along +x. Its end has the smaller x, and it must not retract first.
    const RawCurve punch = with_times({{3, 0, 0}, {-5, 1, 0}, {0, 0, 0}}, {0.0f, 0.25f, 1.0f}, false);
    const PlaybackOrder b = playback_order(punch, rule);
    EXPECT_THAT(b.order, ElementsAre(0, 1, 2));
    EXPECT_EQ(b.start(), 0);
    EXPECT_EQ(b.end(), 2);
    EXPECT_THAT(b.times, ElementsAre(0.0f, 0.25f, 1.0f));
    EXPECT_EQ(b.period, 0.0f);
  }
}

TEST(PlaybackOrder, TimesStayStrictlyIncreasingWhereFloatRounds) {
  // Shifted by the period (2^24 · 3 / 2), samples 0 and 1 land 0.001 s apart where float steps by 2.
  const RawCurve curve = with_times({{0, 0, 0}, {1, 0, 0}, {-1, 0, 0}}, {0.0f, 0.001f, 16777216.0f}, true);
  const PlaybackOrder playback = playback_order(curve);
  EXPECT_THAT(playback.order, ElementsAre(2, 0, 1));
  ASSERT_EQ(playback.times.size(), 3u);
  EXPECT_LT(playback.times[0], playback.times[1]);
  EXPECT_LT(playback.times[1], playback.times[2]);
  EXPECT_GT(playback.times[0] + playback.period, playback.times[2]);
}

TEST(PlaybackOrder, RejectsInvalidCurves) {
  EXPECT_THAT([] { (void)playback_order(with_times({{0, 0, 0}, {1, 0, 0}}, {0, 1}, false)); },
              ThrowsMessage<InputError>(HasSubstr("expected at least 3 samples, got 2")));
  EXPECT_THAT([] { (void)playback_order(with_times({{0, 0, 0}, {1, 0, 0}, {2, 0, 0}}, {0, 1}, false)); },
              ThrowsMessage<InputError>(HasSubstr("expected one time per sample")));
  EXPECT_THAT([] { (void)playback_order(with_times({{0, 0, 0}, {1, 0, 0}, {2, 0, 0}}, {0, 1, 1}, false)); },
              ThrowsMessage<InputError>(HasSubstr("times[2]: expected a time later than times[1]")));
  EXPECT_THAT([] { (void)playback_order(with_times({{0, 0, 0}, {1, 0, 0}, {2, 0, 0}}, {0, NAN, 1}, false)); },
              ThrowsMessage<InputError>(HasSubstr("times[1]: expected a finite time")));
}

}  // namespace
}  // namespace crowd::retarget
