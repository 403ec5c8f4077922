#include "robot/path_follower.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "robot/corner_rounding.h"
#include "robot/follow_simulation.h"
#include "robot_test_paths.h"

namespace exsim {
namespace {

using robot_test::circle;
using robot_test::kPi;
using robot_test::straight;
constexpr double kDt = 1.0 / 72.0;

double maxWheel(const FollowRun& run) {
  double m = 0.0;
  for (const auto& s : run.samples) m = std::max(m, maxAbsWheelSpeed(s.wheels));
  return m;
}

// Largest |lateral error| from time t0 on.
double maxErrorAfter(const FollowRun& run, double t0) {
  double m = 0.0;
  for (const auto& s : run.samples) {
    if (s.t_s >= t0) m = std::max(m, std::abs(s.lateral_error_m));
  }
  return m;
}

// The true distance from a pose to a circle of radius r centred (0, r).
double circleError(const Pose2& p, double r) {
  return std::abs(std::hypot(p.x, p.y - r) - r);
}

TEST(PathFollower, StraightLineFromOneMetreOffConverges) {
  const RobotConfig robot;
  for (const double y0 : {1.0, -1.0}) {
    const FollowRun run = simulateFollowing(straight(10.0), {0.0, y0, 0.0}, robot, {}, kDt, 60.0);
    EXPECT_TRUE(run.finished);
    EXPECT_EQ(run.stats.fallbacks, 0);
    EXPECT_LE(maxWheel(run), robot.max_wheel_speed_mps);
    // The error is the robot's y here: independent of the follower's own bookkeeping.
    double max_y_after = 0.0;
    for (const auto& s : run.samples) {
      EXPECT_LE(std::abs(s.pose.y), 1.0 + 1e-9);  // never farther than at the start
      if (s.t_s > 10.0) max_y_after = std::max(max_y_after, std::abs(s.pose.y));
    }
    EXPECT_LT(max_y_after, 0.01);
    EXPECT_LT(std::abs(run.final_pose.y), 0.01);
    EXPECT_LE(run.final_goal_distance_m, ControllerConfig{}.goal_tolerance_m + 1e-9);
  }
}

TEST(PathFollower, CircleOfRadiusTwoBConverges) {
  const RobotConfig robot;
  const double r = 2.0 * robot.half_axle_m;  // 0.5 m: curvature 1 / (2b)
  for (const Pose2 start : {Pose2{0.0, -0.3, 0.0}, Pose2{0.0, 0.2, 0.3}}) {
    // Three laps: a closed path followed for a long time.
    ReferencePath path = circle(r);
    path.arc(1.0 / r, 4.0 * kPi * r);
    const FollowRun run = simulateFollowing(path, start, robot, {}, kDt, 60.0);
    EXPECT_TRUE(run.finished);
    EXPECT_EQ(run.stats.fallbacks, 0);
    EXPECT_LE(maxWheel(run), robot.max_wheel_speed_mps);
    const double e0 = circleError(start, r);
    for (const auto& s : run.samples) {
      EXPECT_LE(circleError(s.pose, r), e0 + 0.05) << "t " << s.t_s;  // bounded by the start error
      if (s.t_s > 6.0) {
        EXPECT_LT(circleError(s.pose, r), 0.01) << "t " << s.t_s;
      }
    }
    // Three laps of 3.14 m at about u: the robot did not cut the path short.
    EXPECT_NEAR(run.distance_m, path.length(), 0.5);
  }
}

TEST(PathFollower, CircleOfRadiusTwoConverges) {
  const RobotConfig robot;
  for (const Pose2 start : {Pose2{0.0, -0.5, 0.0}, Pose2{-0.3, 0.6, -0.5}}) {
    const FollowRun run = simulateFollowing(circle(2.0), start, robot, {}, kDt, 60.0);
    EXPECT_TRUE(run.finished);
    EXPECT_LE(maxWheel(run), robot.max_wheel_speed_mps);
    const double e0 = circleError(start, 2.0);
    for (const auto& s : run.samples) {
      EXPECT_LE(circleError(s.pose, 2.0), e0 + 0.05);
      if (s.t_s > 10.0) {
        EXPECT_LT(circleError(s.pose, 2.0), 0.01);
      }
    }
    EXPECT_NEAR(run.distance_m, circle(2.0).length(), 0.6);
  }
}

TEST(PathFollower, StopsAtTheEndOfThePath) {
  const ControllerConfig c;
  const FollowRun run = simulateFollowing(straight(5.0), {0, 0, 0}, {}, c, kDt, 60.0);
  ASSERT_TRUE(run.finished);
  EXPECT_LE(run.final_goal_distance_m, c.goal_tolerance_m + 1e-9);
  EXPECT_LE(run.final_pose.x, 5.0 + 1e-9);
  // 5 m at 0.5 m/s is 10 s; the slowdown over the last 0.5 m adds about 1 s.
  EXPECT_GT(run.time_s, 10.0);
  EXPECT_LT(run.time_s, 12.5);
  // Wheels slow down at the end: the last command is slow.
  EXPECT_LT(run.samples.back().wheels.left, 0.2);
}

TEST(PathFollower, HalvedSpeedsTraceTheSamePathInTwiceTheTime) {
  // A zig-zag with tight corners (radius b) from an offset, turned start: the law saturates
  // (lambda < 1) on the way, so the test also covers the wheel-speed scaling.
  const ReferencePath path = roundPolylineCorners({{0, 0}, {3, 0}, {3, 2}, {6, 2}, {6, -1}}, 0.25);
  RobotConfig fast, slow;
  slow.max_wheel_speed_mps = 0.5 * fast.max_wheel_speed_mps;
  slow.cruise_speed_mps = 0.5 * fast.cruise_speed_mps;
  const Pose2 start{0.0, 0.6, -0.7};
  const FollowRun a = simulateFollowing(path, start, fast, {}, kDt, 120.0);
  const FollowRun b = simulateFollowing(path, start, slow, {}, kDt, 240.0);
  ASSERT_TRUE(a.finished);
  ASSERT_TRUE(b.finished);
  EXPECT_GT(a.stats.saturated_ticks, 0);
  EXPECT_GT(b.stats.saturated_ticks, 0);
  EXPECT_EQ(a.stats.fallbacks, 0);
  EXPECT_LE(maxWheel(a), fast.max_wheel_speed_mps);
  EXPECT_LE(maxWheel(b), slow.max_wheel_speed_mps);
  EXPECT_NEAR(b.time_s / a.time_s, 2.0, 0.02);
  EXPECT_NEAR(b.distance_m, a.distance_m, 0.01);
  // Resample both traces by arc length every 5 cm and compare point by point.
  auto resample = [](const FollowRun& run) {
    std::vector<Vec2> out{{run.samples[0].pose.x, run.samples[0].pose.y}};
    double acc = 0.0, next = 0.05;
    for (std::size_t i = 1; i < run.samples.size(); ++i) {
      const Pose2& p = run.samples[i - 1].pose;
      const Pose2& q = run.samples[i].pose;
      const double d = std::hypot(q.x - p.x, q.y - p.y);
      while (d > 0 && acc + d >= next) {
        const double f = (next - acc) / d;
        out.push_back({p.x + f * (q.x - p.x), p.y + f * (q.y - p.y)});
        next += 0.05;
      }
      acc += d;
    }
    return out;
  };
  const auto ra = resample(a), rb = resample(b);
  const std::size_t n = std::min(ra.size(), rb.size());
  ASSERT_GT(n, 200u);
  double worst = 0.0;
  for (std::size_t i = 0; i < n; ++i)
    worst = std::max(worst, std::hypot(ra[i].x - rb[i].x, ra[i].y - rb[i].y));
  EXPECT_LT(worst, 0.01);  // 1 cm over a 13 m track
}

TEST(PathFollower, FacingAwayFallsBackThenConverges) {
  const RobotConfig robot;
  const FollowRun run = simulateFollowing(straight(10.0), {0.0, 0.3, kPi}, robot, {}, kDt, 60.0);
  EXPECT_TRUE(run.finished);
  EXPECT_EQ(run.stats.heading_fallbacks, 1);
  EXPECT_EQ(run.stats.fallbacks, 1);
  EXPECT_GT(run.stats.turn_time_s, 1.0);  // about pi / 1.5 rad/s
  EXPECT_LE(maxWheel(run), robot.max_wheel_speed_mps);
  ASSERT_FALSE(run.samples.empty());
  EXPECT_EQ(run.samples.front().mode, FollowMode::TurnOnSpot);
  // While turning the robot stays put; then it drives and converges.
  bool driving = false;
  for (const auto& s : run.samples) {
    if (s.mode == FollowMode::TurnOnSpot) {
      EXPECT_FALSE(driving) << "turned again at t " << s.t_s;
      EXPECT_NEAR(s.pose.x, 0.0, 1e-12);
      EXPECT_NEAR(s.wheels.left, -s.wheels.right, 1e-12);
    } else {
      driving = true;
    }
    if (s.t_s > 10.0) {
      EXPECT_LT(std::abs(s.pose.y), 0.01);
    }
  }
  EXPECT_TRUE(driving);
}

TEST(PathFollower, LateralDriftTriggersFallback) {
  PathFollower f({}, {});
  f.setPath(straight(10.0), {0, 0, 0});
  Pose2 p{0, 0, 0};
  for (int i = 0; i < 72; ++i) {
    f.step(p, kDt);
    p.x += 0.5 * kDt;
  }
  EXPECT_EQ(f.stats().fallbacks, 0);
  // The robot is pushed 0.8 m to the side, still facing along the path.
  p.y = 0.8;
  const FollowCommand c = f.step(p, kDt);
  EXPECT_EQ(f.stats().lateral_fallbacks, 1);
  EXPECT_EQ(f.lastFallback(), FallbackReason::Lateral);
  EXPECT_EQ(c.mode, FollowMode::TurnOnSpot);
  // It turns right, towards the path (delta < 0 for y1 > 0).
  EXPECT_LT(c.wheels.right, 0.0);
  EXPECT_GT(c.wheels.left, 0.0);
  EXPECT_NEAR(f.abscissa(), 0.5, 0.05);  // re-projected next to the robot
}

TEST(PathFollower, StartingFarOffAndApproachingIsNotALateralFallback) {
  const FollowRun run = simulateFollowing(straight(20.0), {0.0, 3.0, -0.5}, {}, {}, kDt, 80.0);
  EXPECT_TRUE(run.finished);
  EXPECT_EQ(run.stats.fallbacks, 0);
  EXPECT_LT(std::abs(run.final_pose.y), 0.01);
}

TEST(PathFollower, NoProgressTriggersFallback) {
  ControllerConfig c;
  PathFollower f({}, c);
  f.setPath(straight(10.0), {1.0, 0.0, 0.0});
  // The robot is blocked: it never moves, so the target stalls next to it.
  const Pose2 blocked{1.0, 0.0, 0.0};
  int ticks = 0;
  while (f.stats().progress_fallbacks == 0 && ticks < 72 * 20) {
    f.step(blocked, kDt);
    ++ticks;
  }
  EXPECT_EQ(f.stats().progress_fallbacks, 1);
  EXPECT_GT(ticks * kDt, c.fallback_progress_window_s);
  // The target first creeps ahead until k1 s1 balances cos(theta) (s1 = -1 / k1), which
  // takes a couple of seconds of shrinking steps; the window starts after the last 5 cm step.
  EXPECT_LT(ticks * kDt, c.fallback_progress_window_s + 3.0);
}

TEST(PathFollower, AccelerationBoundStillConverges) {
  RobotConfig robot;
  robot.max_wheel_accel_mps2 = 1.0;
  const FollowRun run = simulateFollowing(circle(2.0), {0.0, -0.5, 0.0}, robot, {}, kDt, 60.0);
  EXPECT_TRUE(run.finished);
  for (std::size_t i = 1; i < run.samples.size(); ++i) {
    EXPECT_LE(std::abs(run.samples[i].wheels.left - run.samples[i - 1].wheels.left),
              1.0 * kDt + 1e-12);
  }
  EXPECT_LT(maxErrorAfter(run, 12.0), 0.01);
}

// Distance from p to the polyline through 'pts', segment by segment.
double polylineDistance(const std::vector<Vec2>& pts, const Pose2& p) {
  double best = 1e300;
  for (std::size_t i = 0; i + 1 < pts.size(); ++i) {
    const double dx = pts[i + 1].x - pts[i].x, dy = pts[i + 1].y - pts[i].y;
    const double t =
        std::clamp(((p.x - pts[i].x) * dx + (p.y - pts[i].y) * dy) / (dx * dx + dy * dy), 0.0, 1.0);
    best = std::min(best, std::hypot(p.x - pts[i].x - t * dx, p.y - pts[i].y - t * dy));
  }
  return best;
}

TEST(PathFollower, SharpCornersStopTurnAndGoOn) {
  // Radius 0: a right angle and a full reversal, heading jumps of 90 and 180 degrees.
  const std::vector<Vec2> pts{{0, 0}, {3, 0}, {3, 3}, {3, 0.5}};
  const ReferencePath path = roundPolylineCorners(pts, 0.0);
  const ControllerConfig c;
  PathFollower probe({}, c);
  probe.setPath(path, {0, 0, 0});
  EXPECT_EQ(probe.pieces(), 3u);
  const FollowRun run = simulateFollowing(path, {0, 0, 0}, {}, c, kDt, 60.0);
  ASSERT_TRUE(run.finished);
  EXPECT_EQ(run.stats.corner_turns, 2);
  EXPECT_EQ(run.stats.fallbacks, 0);
  double worst = 0.0, near1 = 1e9, near2 = 1e9;
  for (const auto& s : run.samples) {
    worst = std::max(worst, polylineDistance(pts, s.pose));
    near1 = std::min(near1, std::hypot(s.pose.x - 3.0, s.pose.y));
    near2 = std::min(near2, std::hypot(s.pose.x - 3.0, s.pose.y - 3.0));
  }
  // The law alone would cut the right angle by about 0.25 m.
  EXPECT_LT(worst, c.goal_tolerance_m + 0.01);
  EXPECT_LE(near1, c.goal_tolerance_m);
  EXPECT_LE(near2, c.goal_tolerance_m);
  EXPECT_LE(run.final_goal_distance_m, c.goal_tolerance_m + 1e-9);
  EXPECT_NEAR(run.distance_m, 8.5, 0.1);
  // A jump below corner_stop_rad is left to the law: one piece.
  PathFollower gentle({}, c);
  gentle.setPath(roundPolylineCorners({{0, 0}, {3, 0}, {6, 0.3}}, 0.0), {0, 0, 0});
  EXPECT_EQ(gentle.pieces(), 1u);
}

TEST(PathFollower, NoPathMeansStopped) {
  PathFollower f({}, {});
  const FollowCommand c = f.step({0, 0, 0}, kDt);
  EXPECT_EQ(c.mode, FollowMode::Stopped);
  EXPECT_EQ(c.wheels, WheelSpeeds{});
  f.setPath(straight(1.0), {0, 0, 0});
  EXPECT_EQ(f.step({0, 0, 0}, kDt).mode, FollowMode::Drive);
  f.clearPath();
  EXPECT_EQ(f.step({0, 0, 0}, kDt).mode, FollowMode::Stopped);
}

}  // namespace
}  // namespace exsim

namespace exsim {
namespace {

// A held robot (the sim's motion guard) does not move; the follower must then behave as if
// that tick had not happened, or its virtual target would run ahead and fire a no-progress
// fallback.
TEST(PathFollower, UndoneStepsLeaveNoTrace) {
  RobotConfig robot;
  ControllerConfig controller;
  PathFollower held(robot, controller), free(robot, controller);
  Pose2 pose{0.0, 0.3, 0.2};
  held.setPath(straight(4.0), pose);
  free.setPath(straight(4.0), pose);
  for (int k = 0; k < 300; ++k) {
    const FollowCommand a = free.step(pose, kDt);
    // 50 held ticks every 100: steps that are taken back.
    if (k % 100 < 50) {
      for (int j = 0; j < 3; ++j) {
        held.step(pose, kDt);
        held.undoLastStep();
      }
    }
    const FollowCommand b = held.step(pose, kDt);
    ASSERT_EQ(a.wheels.left, b.wheels.left) << k;
    ASSERT_EQ(a.wheels.right, b.wheels.right) << k;
    ASSERT_EQ(free.abscissa(), held.abscissa()) << k;
    pose = integrateTwist(pose, wheelsToTwist(a.wheels, robot.half_axle_m), kDt);
  }
  EXPECT_EQ(free.stats().fallbacks, held.stats().fallbacks);
  EXPECT_EQ(free.stats().drive_time_s, held.stats().drive_time_s);
}

}  // namespace
}  // namespace exsim
