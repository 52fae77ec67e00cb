// The frame rule: frame k (t_k = k / fps) is taken at the first tick whose time >= t_k.

#include <gtest/gtest.h>

#include <cmath>

#include "core/random.h"
#include "render/frame_scheduler.h"

namespace teletwin::render {
namespace {

// runs the scheduler over ticks 0..n_ticks with MuJoCo's own time accumulation (t += dt) and
// returns the tick of every frame emitted (a tick appears once per frame it emits)
std::vector<int64_t> TicksOfFrames(double fps, double dt, int64_t n_ticks) {
  FrameScheduler s(fps, dt);
  std::vector<int64_t> ticks;
  double t = 0;
  for (int64_t n = 0; n <= n_ticks; ++n) {
    for (int i = s.FramesDue(t); i > 0; --i) ticks.push_back(n);
    t += dt;
  }
  return ticks;
}

TEST(FrameSchedulerTest, AnalyticThirtyFpsAtTwoMilliseconds) {
  // t_1 = 33.33 ms -> tick 17 (34 ms); t_3 = 100 ms is exactly tick 50 despite the rounding of
  // 50 additions of 0.002
  const auto ticks = TicksOfFrames(30, 0.002, 500);
  ASSERT_EQ(ticks.size(), 31u);  // frames at 0, 1/30, ..., 30/30 s
  EXPECT_EQ(ticks[0], 0);
  EXPECT_EQ(ticks[1], 17);
  EXPECT_EQ(ticks[2], 34);
  EXPECT_EQ(ticks[3], 50);
  EXPECT_EQ(ticks[30], 500);
  EXPECT_EQ(FrameScheduler::TickOfFrame(1, 30, 0.002), 17);
  EXPECT_EQ(FrameScheduler::TickOfFrame(3, 30, 0.002), 50);
}

TEST(FrameSchedulerTest, LongTimestepRepeatsFrames) {
  // dt = 0.1 s at 25 fps: each tick after the first covers 2.5 frame periods
  const auto ticks = TicksOfFrames(25, 0.1, 4);
  // t = 0: frame 0; 0.1: frames 1, 2 (0.04, 0.08); 0.2: 3, 4, 5; 0.3: 6, 7; 0.4: 8, 9, 10
  const std::vector<int64_t> expected = {0, 1, 1, 2, 2, 2, 3, 3, 4, 4, 4};
  EXPECT_EQ(ticks, expected);
}

TEST(FrameSchedulerTest, RandomRatesMatchTheClosedForm) {
  Rng rng(2024, "frame_scheduler");
  for (int trial = 0; trial < 300; ++trial) {
    const double fps = std::round(rng.Uniform(1, 120));
    const double dt = rng.Uniform(1e-4, 0.05);
    const int64_t n_ticks = 2000;
    const auto ticks = TicksOfFrames(fps, dt, n_ticks);
    // every frame k sits at the first tick n with n * dt >= k / fps
    for (size_t k = 0; k < ticks.size(); ++k) {
      ASSERT_EQ(ticks[k], FrameScheduler::TickOfFrame(static_cast<int64_t>(k), fps, dt))
          << "fps " << fps << " dt " << dt << " frame " << k;
      const double t_k = k / fps;
      EXPECT_GE(ticks[k] * dt, t_k - kTickTolerance * dt);
      if (ticks[k] > 0) {
        EXPECT_LT((ticks[k] - 1) * dt, t_k);
      }
    }
    // frame count: all k with k / fps <= n_ticks * dt
    const auto expected = static_cast<size_t>(std::floor(n_ticks * dt * fps + 1e-6)) + 1;
    EXPECT_EQ(ticks.size(), expected) << "fps " << fps << " dt " << dt;
  }
}

TEST(FrameSchedulerTest, RejectsNonPositiveRates) {
  EXPECT_THROW(FrameScheduler(0, 0.001), std::invalid_argument);
  EXPECT_THROW(FrameScheduler(30, 0), std::invalid_argument);
  EXPECT_THROW(FrameScheduler(30, -1), std::invalid_argument);
}

}  // namespace
}  // namespace teletwin::render
