#include "robot/path_following.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <numbers>
#include <random>

#include "robot_test_paths.h"

namespace exsim {
namespace {

using robot_test::circle;
using robot_test::kPi;
using robot_test::straight;

// Uniform in [a, b] from the engine's raw 64 bits (portable, unlike std::uniform_*).
double uniform(std::mt19937_64& g, double a, double b) {
  return a + (b - a) * static_cast<double>(g() >> 11) * 0x1.0p-53;
}

TEST(Frenet, LineCoordinates) {
  const FrenetError e = frenetError(straight(10), 1.5, {2.0, 1.0, 0.3});
  EXPECT_NEAR(e.s1, 0.5, 1e-12);
  EXPECT_NEAR(e.y1, 1.0, 1e-12);
  EXPECT_NEAR(e.theta, 0.3, 1e-12);
  const FrenetError r = frenetError(straight(10), 4.0, {3.0, -0.5, -3.0});
  EXPECT_NEAR(r.s1, -1.0, 1e-12);
  EXPECT_NEAR(r.y1, -0.5, 1e-12);
  EXPECT_NEAR(r.theta, -3.0, 1e-12);
}

TEST(Frenet, ArcCoordinatesLeftIsPositive) {
  // A quarter of the way round a radius-2 circle: P = (2, 2), tangent +y, left normal -x.
  const ReferencePath c = circle(2.0);
  const FrenetError e = frenetError(c, kPi, {1.5, 2.0, kPi / 2 + 0.1});
  EXPECT_NEAR(e.s1, 0.0, 1e-12);
  EXPECT_NEAR(e.y1, 0.5, 1e-12);  // inside the circle = left of a CCW path
  EXPECT_NEAR(e.theta, 0.1, 1e-12);
  EXPECT_NEAR(pathFrame(c, kPi).curvature, 0.5, 1e-15);
}

TEST(Frenet, PathContinuesStraightBeyondItsEnds) {
  const ReferencePath c = circle(1.0);
  const PathFrame after = pathFrame(c, c.length() + 0.5);  // ends at the origin heading +x
  EXPECT_NEAR(after.origin.x, 0.5, 1e-9);
  EXPECT_NEAR(after.origin.y, 0.0, 1e-9);
  EXPECT_EQ(after.curvature, 0.0);
  const PathFrame before = pathFrame(c, -0.25);
  EXPECT_NEAR(before.origin.x, -0.25, 1e-12);
  EXPECT_EQ(before.curvature, 0.0);
}

TEST(Law, ApproachAngleTurnsTowardsThePath) {
  ControllerConfig c;
  // Left of the path (y1 > 0) driving forward: aim right (delta < 0), and vice versa.
  EXPECT_NEAR(approachAngle(0.3, 0.5, c), -c.theta_a * std::tanh(c.k_delta * 0.3), 1e-15);
  EXPECT_GT(approachAngle(-0.3, 0.5, c), 0.0);
  EXPECT_GT(approachAngle(0.3, -0.5, c), 0.0);  // reversed for u < 0
  EXPECT_LT(std::abs(approachAngle(100.0, 0.5, c)), kPi / 2);
  // Slope against a central difference.
  const double h = 1e-6;
  EXPECT_NEAR(approachAngleSlope(0.4, 0.5, c),
              (approachAngle(0.4 + h, 0.5, c) - approachAngle(0.4 - h, 0.5, c)) / (2 * h), 1e-8);
}

TEST(Law, SineQuotientIsSmoothWithCosineLimit) {
  EXPECT_NEAR(sineQuotient(1.0, 0.2), (std::sin(1.0) - std::sin(0.2)) / 0.8, 1e-15);
  EXPECT_NEAR(sineQuotient(-2.5, 0.7), (std::sin(-2.5) - std::sin(0.7)) / (-3.2), 1e-15);
  EXPECT_NEAR(sineQuotient(0.4, 0.4), std::cos(0.4), 1e-15);
  EXPECT_NEAR(sineQuotient(0.4 + 1e-9, 0.4), std::cos(0.4), 1e-9);
}

TEST(Law, OnThePathItDrivesTheCurvature) {
  ControllerConfig c;
  RobotConfig r;
  const LawOutput line = pathFollowingLaw({0, 0, 0}, 0.0, 0.5, c, r);
  EXPECT_NEAR(line.wheels.left, 0.5, 1e-15);
  EXPECT_NEAR(line.wheels.right, 0.5, 1e-15);
  EXPECT_NEAR(line.s_dot, 0.5, 1e-15);
  EXPECT_EQ(line.lambda, 1.0);
  // Curvature 0.5: omega = kappa u = 0.25, v = u -+ b omega = 0.4375 / 0.5625.
  const LawOutput arc = pathFollowingLaw({0, 0, 0}, 0.5, 0.5, c, r);
  EXPECT_NEAR(arc.omega, 0.25, 1e-15);
  EXPECT_NEAR(arc.wheels.left, 0.4375, 1e-15);
  EXPECT_NEAR(arc.wheels.right, 0.5625, 1e-15);
}

TEST(Law, LambdaScalesWheelsAndTargetTogether) {
  ControllerConfig c;
  RobotConfig r;
  // Radius b: v_r = 2u = V_m exactly, unscaled.
  EXPECT_EQ(pathFollowingLaw({0, 0, 0}, 4.0, 0.5, c, r).lambda, 1.0);
  // Curvature 8: v_r = 0.5 + 0.25 * 4 = 1.5, v_l = -0.5, so lambda = 2/3.
  const LawOutput o = pathFollowingLaw({0, 0, 0}, 8.0, 0.5, c, r);
  EXPECT_NEAR(o.lambda, 2.0 / 3.0, 1e-15);
  EXPECT_NEAR(o.wheels.right, 1.0, 1e-15);
  EXPECT_NEAR(o.wheels.left, -1.0 / 3.0, 1e-15);
  EXPECT_NEAR(o.s_dot, 0.5 * 2.0 / 3.0, 1e-15);
  EXPECT_NEAR(o.omega, 4.0 * 2.0 / 3.0, 1e-14);
}

// dV1/dt along the true kinematics (robot integrated exactly, target by s_dot) equals the
// closed form lambda * (-k1 u s1^2 + y1 u sin(delta) - k2 u (theta - delta)^2 / gamma) <= 0.
// A wrong sign anywhere in delta_dot, eq. (9) or eq. (10) breaks the equality.
TEST(Law, LyapunovDerivativeMatchesClosedForm) {
  ControllerConfig c;
  std::mt19937_64 g(12345);
  for (const bool saturate : {false, true}) {
    RobotConfig r;
    // Saturated: V_m only 1.2-1.8 times u, so lambda < 1 in many states.
    r.max_wheel_speed_mps = saturate ? 0.18 : 100.0;
    for (const ReferencePath& path : {straight(100.0), circle(2.0)}) {
      int scaled = 0;
      for (int i = 0; i < 200; ++i) {
        const double s = uniform(g, 1.0, 10.0);
        const PathFrame f = pathFrame(path, s);
        const double s1 = uniform(g, -0.8, 0.8), y1 = uniform(g, -1.0, 1.0),
                     th = uniform(g, -2.0, 2.0);
        const Pose2 pose{f.origin.x + s1 * std::cos(f.heading) - y1 * std::sin(f.heading),
                         f.origin.y + s1 * std::sin(f.heading) + y1 * std::cos(f.heading),
                         f.heading + th};
        const double u = uniform(g, 0.1, 0.15);
        const FrenetError e = frenetError(path, s, pose);
        ASSERT_NEAR(e.y1, y1, 1e-12);
        const LawOutput o = pathFollowingLaw(e, f.curvature, u, c, r);
        scaled += o.lambda < 1.0;
        const BodyTwist tw = wheelsToTwist(o.wheels, r.half_axle_m);
        const double h = 1e-5;
        const double vp =
            lyapunovV1(frenetError(path, s + o.s_dot * h, integrateTwist(pose, tw, h)), u, c);
        const double vm =
            lyapunovV1(frenetError(path, s - o.s_dot * h, integrateTwist(pose, tw, -h)), u, c);
        const double numeric = (vp - vm) / (2 * h);
        const double d = e.theta - o.delta;
        const double closed = o.lambda * (-c.k1 * u * e.s1 * e.s1 + e.y1 * u * std::sin(o.delta) -
                                          c.k2 * u * d * d / c.gamma);
        EXPECT_LE(closed, 0.0);
        EXPECT_NEAR(numeric, closed, 1e-6 * (1.0 + std::abs(closed)))
            << "state " << i << " saturate " << saturate;
      }
      if (saturate) {
        EXPECT_GT(scaled, 20);
      }
      if (!saturate) {
        EXPECT_EQ(scaled, 0);
      }
    }
  }
}

// Integrates the unsaturated closed loop with a small step; V1 never increases.
double maxV1Increase(const ReferencePath& path, Pose2 pose, double u, double duration,
                     double* v_end) {
  ControllerConfig c;
  RobotConfig r;
  r.max_wheel_speed_mps = 100.0;  // lambda = 1 throughout
  double s = path.project({pose.x, pose.y});
  const double dt = 1e-3;
  double v = lyapunovV1(frenetError(path, s, pose), u, c);
  double worst = -1.0;
  for (int k = 0; k < static_cast<int>(duration / dt); ++k) {
    const FrenetError e = frenetError(path, s, pose);
    const LawOutput o = pathFollowingLaw(e, pathFrame(path, s).curvature, u, c, r);
    EXPECT_EQ(o.lambda, 1.0);
    pose = integrateTwist(pose, wheelsToTwist(o.wheels, r.half_axle_m), dt);
    s += o.s_dot * dt;
    const double vn = lyapunovV1(frenetError(path, s, pose), u, c);
    worst = std::max(worst, vn - v);
    v = vn;
  }
  *v_end = v;
  return worst;
}

TEST(Law, LyapunovFunctionDecreasesAlongTheClosedLoop) {
  double v_end = 0.0;
  // Offset, turned away and behind the target: every term of V1 starts non-zero.
  EXPECT_LT(maxV1Increase(straight(100.0), {0.5, 0.8, -0.6}, 0.5, 20.0, &v_end), 1e-12);
  EXPECT_LT(v_end, 1e-6);
  EXPECT_LT(maxV1Increase(circle(2.0), {0.0, -0.7, 0.5}, 0.5, 20.0, &v_end), 1e-12);
  EXPECT_LT(v_end, 1e-6);
  EXPECT_LT(maxV1Increase(circle(2.0), {0.2, 0.9, -0.4}, 0.3, 20.0, &v_end), 1e-12);
  EXPECT_LT(v_end, 1e-6);
}

TEST(Law, EndSpeedSlowsDownWithAFloor) {
  ControllerConfig c;  // slowdown 0.5 m, floor 10 %
  EXPECT_DOUBLE_EQ(endSpeed(0.5, 3.0, c), 0.5);
  EXPECT_DOUBLE_EQ(endSpeed(0.5, 0.5, c), 0.5);
  EXPECT_NEAR(endSpeed(0.5, 0.125, c), 0.25, 1e-15);
  EXPECT_DOUBLE_EQ(endSpeed(0.5, 0.0, c), 0.05);
  EXPECT_DOUBLE_EQ(endSpeed(0.5, -1.0, c), 0.05);
  c.end_slowdown_m = 0.0;
  EXPECT_DOUBLE_EQ(endSpeed(0.5, 0.0, c), 0.5);
}

TEST(Projection, NearAndFirstOnClosedAndCrossingPaths) {
  const ReferencePath c = circle(1.0);
  const double len = c.length();
  // Just before the start of a closed path: the closest point is near the end, but the
  // follower wants to start at s = 0.
  const Vec2 p{-0.05, -0.2};
  const double near = projectNear(c, p, 0.0, len);
  EXPECT_GT(near, len - 0.1);
  EXPECT_EQ(projectFirst(c, p, 0.05), 0.0);
  // An exact point on the arc.
  EXPECT_NEAR(projectNear(c, {1.0, 1.0}, 0.0, len), kPi / 2, 1e-12);
  EXPECT_NEAR(projectNear(c, {1.5, 1.0}, 0.0, len), kPi / 2, 1e-12);
  // A window restricts the answer.
  EXPECT_NEAR(projectNear(c, {1.0, 1.0}, 2.0, 3.0), 2.0, 1e-12);
  // A figure eight crosses itself at the origin: s = 0, 2 pi and 4 pi are all closest.
  ReferencePath f8 = circle(1.0);
  f8.arc(-1.0, 2 * kPi);
  EXPECT_NEAR(projectNear(f8, {0.0, 0.0}, 5.0, 8.0), 2 * kPi, 1e-9);
  EXPECT_EQ(projectFirst(f8, {0.0, 0.0}, 0.0), 0.0);
  EXPECT_NEAR(signedOffset(f8, 2 * kPi + kPi / 2, {1.5, -1.0}), 0.5,
              1e-9);  // right-hand circle, outside
  EXPECT_NEAR(projectNear(straight(10), {4.0, 3.0}, 0.0, 10.0), 4.0, 1e-12);
  EXPECT_NEAR(projectNear(straight(10), {-4.0, 3.0}, 0.0, 10.0), 0.0, 1e-12);
}

}  // namespace
}  // namespace exsim
