#include "robot/diff_drive.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "grid/error.h"
#include "robot_test_paths.h"

namespace exsim {
namespace {

using robot_test::kPi;

TEST(DiffDrive, TwistAndWheelsFollowEquationOne) {
  // v_r = 0.8, v_l = 0.2, b = 0.25: u = 0.5, omega = 0.6 / 0.5 = 1.2.
  const BodyTwist t = wheelsToTwist({0.2, 0.8}, 0.25);
  EXPECT_DOUBLE_EQ(t.u, 0.5);
  EXPECT_DOUBLE_EQ(t.omega, 1.2);
  const WheelSpeeds w = twistToWheels(t, 0.25);
  EXPECT_DOUBLE_EQ(w.left, 0.2);
  EXPECT_DOUBLE_EQ(w.right, 0.8);
}

TEST(DiffDrive, FullCircleReturnsToStart) {
  // u = 0.5, omega = 1: radius 0.5, period 2 pi; 720 ticks of 2 pi / 720.
  Pose2 p{1.0, -2.0, 0.3};
  const int n = 720;
  for (int i = 0; i < n; ++i) p = integrateTwist(p, {0.5, 1.0}, 2.0 * kPi / n);
  EXPECT_NEAR(p.x, 1.0, 1e-9);
  EXPECT_NEAR(p.y, -2.0, 1e-9);
  EXPECT_NEAR(wrapAngle(p.theta - 0.3), 0.0, 1e-9);
}

TEST(DiffDrive, QuarterTurnLandsOnTheCircle) {
  // From the origin heading +x, a left arc of radius R = u / omega = 2 for a quarter turn
  // ends at (R, R) heading +y, in one step (exact integration, not a chord approximation).
  const Pose2 p = integrateTwist({0, 0, 0}, {1.0, 0.5}, kPi);
  EXPECT_NEAR(p.x, 2.0, 1e-12);
  EXPECT_NEAR(p.y, 2.0, 1e-12);
  EXPECT_NEAR(p.theta, kPi / 2, 1e-12);
}

TEST(DiffDrive, ArcMatchesFineStepEuler) {
  const BodyTwist tw{0.7, -0.9};
  const double dt = 0.4;
  const Pose2 exact = integrateTwist({0.5, 0.5, 1.0}, tw, dt);
  Pose2 e{0.5, 0.5, 1.0};
  const int n = 200000;
  for (int i = 0; i < n; ++i) {
    e.x += tw.u * std::cos(e.theta) * dt / n;
    e.y += tw.u * std::sin(e.theta) * dt / n;
    e.theta += tw.omega * dt / n;
  }
  EXPECT_NEAR(exact.x, e.x, 1e-5);
  EXPECT_NEAR(exact.y, e.y, 1e-5);
  EXPECT_NEAR(exact.theta, e.theta, 1e-9);
}

TEST(DiffDrive, StraightAndTurnOnSpot) {
  const Pose2 s = integrateTwist({0, 0, kPi / 4}, {1.0, 0.0}, 2.0);
  EXPECT_NEAR(s.x, std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(s.y, std::sqrt(2.0), 1e-12);
  const Pose2 r = integrateTwist({3, 4, 0}, {0.0, 1.0}, 1.0);
  EXPECT_DOUBLE_EQ(r.x, 3.0);
  EXPECT_DOUBLE_EQ(r.y, 4.0);
  EXPECT_NEAR(r.theta, 1.0, 1e-15);
  // omega tiny but non-zero: no 0/0, and the same as the line to first order.
  const Pose2 t = integrateTwist({0, 0, 0}, {1.0, 1e-12}, 1.0);
  EXPECT_NEAR(t.x, 1.0, 1e-12);
  EXPECT_NEAR(t.y, 0.5e-12, 1e-15);
}

TEST(DiffDrive, SpeedLimitScalesBothWheelsAndKeepsCurvature) {
  RobotConfig r;  // V_m = 1
  const WheelSpeeds w = limitWheelSpeeds({0.5, 2.0}, {}, r, 0.1);
  EXPECT_DOUBLE_EQ(w.right, 1.0);
  EXPECT_DOUBLE_EQ(w.left, 0.25);
  const WheelSpeeds n = limitWheelSpeeds({-3.0, 1.5}, {}, r, 0.1);
  EXPECT_DOUBLE_EQ(n.left, -1.0);
  EXPECT_DOUBLE_EQ(n.right, 0.5);
  // Within the limit nothing changes.
  EXPECT_EQ(limitWheelSpeeds({0.3, -0.4}, {}, r, 0.1), (WheelSpeeds{0.3, -0.4}));
}

TEST(DiffDrive, AccelerationBoundRampsEachWheel) {
  RobotConfig r;
  r.max_wheel_accel_mps2 = 2.0;  // 0.2 m/s per 0.1 s tick
  DiffDrive d(r, {});
  EXPECT_NEAR(d.step({1.0, 1.0}, 0.1).left, 0.2, 1e-12);
  EXPECT_NEAR(d.step({1.0, 1.0}, 0.1).right, 0.4, 1e-12);
  EXPECT_NEAR(d.step({1.0, -1.0}, 0.1).right, 0.2, 1e-12);
  EXPECT_NEAR(d.wheels().left, 0.6, 1e-12);
  // Odometry: 0.1 * (0.2 + 0.4 + 0.4) metres.
  EXPECT_NEAR(d.distance_m(), 0.1, 1e-12);
}

TEST(DiffDrive, DriveIntegratesThePose) {
  DiffDrive d({}, {0, 0, 0});
  for (int i = 0; i < 72; ++i) d.step({0.5, 0.5}, 1.0 / 72);
  EXPECT_NEAR(d.pose().x, 0.5, 1e-12);
  EXPECT_NEAR(d.pose().y, 0.0, 1e-15);
  EXPECT_NEAR(d.distance_m(), 0.5, 1e-12);
}

TEST(RobotConfig, ValidateRejectsInconsistentValues) {
  RobotConfig r;
  EXPECT_NO_THROW(r.validate());
  r.cruise_speed_mps = 0.6;  // > V_m / 2
  EXPECT_THROW(r.validate(), InputError);
  try {
    r.validate();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("robot.cruise_speed_mps"), std::string::npos);
  }
  r = {};
  r.half_axle_m = 0.0;
  EXPECT_THROW(r.validate(), InputError);
  r = {};
  r.max_wheel_accel_mps2 = -1.0;
  EXPECT_THROW(r.validate(), InputError);
}

TEST(RobotConfig, ParametersHaveTheDocumentedKeys) {
  RobotConfig r;
  ControllerConfig c;
  ParameterList p;
  describeParameters(r, p);
  describeParameters(c, p);
  for (const char* key : {"robot.max_wheel_speed_mps", "robot.half_axle_m", "robot.radius_m",
                          "robot.cruise_speed_mps", "robot.max_wheel_accel_mps2", "controller.k1",
                          "controller.k2", "controller.gamma", "controller.theta_a",
                          "controller.k_delta", "controller.goal_tolerance_m"}) {
    const Parameter* q = findParameter(p, key);
    ASSERT_NE(q, nullptr) << key;
    EXPECT_FALSE(q->doc.empty()) << key;
  }
  setParameter(p, "robot.max_wheel_speed_mps", "2");
  setParameter(p, "controller.theta_a", "0.5");
  EXPECT_DOUBLE_EQ(r.max_wheel_speed_mps, 2.0);
  EXPECT_DOUBLE_EQ(c.theta_a, 0.5);
}

TEST(ControllerConfig, ValidateRejectsInconsistentValues) {
  ControllerConfig c;
  EXPECT_NO_THROW(c.validate());
  for (double bad : {0.0, kPi / 2, 2.0, -0.1}) {
    c = {};
    c.theta_a = bad;
    EXPECT_THROW(c.validate(), InputError) << bad;
  }
  c = {};
  c.k2 = 0.0;
  EXPECT_THROW(c.validate(), InputError);
  c = {};
  c.align_tolerance_rad = c.fallback_heading_rad;
  EXPECT_THROW(c.validate(), InputError);
}

}  // namespace
}  // namespace exsim
