#include "viewer/sim_pacer.h"

#include <gtest/gtest.h>

namespace exsim {
namespace {

constexpr double kTick = 1.0 / 72.0;

// Runs 'frames' frames of 'dt' at 'speed', paying every tick due; returns the ticks run.
std::int64_t runFrames(SimPacer& p, int frames, double dt, double speed) {
  std::int64_t total = 0;
  for (int i = 0; i < frames; ++i) {
    const std::int64_t due = p.ticksDue(dt, speed);
    p.ran(due, true);
    total += due;
  }
  return total;
}

TEST(SimPacer, RealTimeRunsOneSecondOfTicksPerWallSecond) {
  SimPacer p(kTick);
  // 60 frames of 1/60 s: exactly 72 ticks (the remainder carries between frames).
  EXPECT_EQ(runFrames(p, 60, 1.0 / 60.0, 1.0), 72);
  EXPECT_EQ(runFrames(p, 600, 1.0 / 60.0, 1.0), 720);
}

TEST(SimPacer, SpeedMultipliesTheTicks) {
  SimPacer p(kTick);
  EXPECT_EQ(runFrames(p, 60, 1.0 / 60.0, 10.0), 720);
}

TEST(SimPacer, UnpaidTicksOfAnOverBudgetFrameAreDropped) {
  SimPacer p(kTick);
  const std::int64_t due = p.ticksDue(0.1, 100.0);  // 10 s owed = 720 ticks
  EXPECT_EQ(due, 720);
  p.ran(100, false);
  EXPECT_DOUBLE_EQ(p.owed_s(), 0.0);
  // The next frame owes only its own time again.
  EXPECT_EQ(p.ticksDue(1.0 / 72.0, 1.0), 1);
}

TEST(SimPacer, AStallIsNotCaughtUp) {
  SimPacer p(kTick);
  // A 3 s stall counts as a quarter second: 18 ticks at real time.
  EXPECT_EQ(p.ticksDue(3.0, 1.0), 18);
}

}  // namespace
}  // namespace exsim
