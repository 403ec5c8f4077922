#include "viewer/operator_input.h"

#include <gtest/gtest.h>

#include <cmath>

namespace exsim {
namespace {

RobotConfig robot() {
  RobotConfig r;  // V_m 1.0 m/s, b 0.25 m, cruise 0.5 m/s
  return r;
}

double maxWheel(BodyTwist t, const RobotConfig& r) {
  return std::max(std::abs(t.u - r.half_axle_m * t.omega), std::abs(t.u + r.half_axle_m * t.omega));
}

TEST(OperatorCommand, UpDrivesAtCruiseSpeedAndLeftTurnsCounterClockwise) {
  const BodyTwist f = operatorCommand(true, false, false, false, robot());
  EXPECT_DOUBLE_EQ(f.u, 0.5);
  EXPECT_DOUBLE_EQ(f.omega, 0.0);
  const BodyTwist b = operatorCommand(false, true, false, false, robot());
  EXPECT_DOUBLE_EQ(b.u, -0.5);
  const BodyTwist l = operatorCommand(false, false, true, false, robot());
  EXPECT_DOUBLE_EQ(l.u, 0.0);
  EXPECT_DOUBLE_EQ(l.omega, 1.5);
  const BodyTwist r = operatorCommand(false, false, false, true, robot());
  EXPECT_DOUBLE_EQ(r.omega, -1.5);
  const BodyTwist none = operatorCommand(true, true, true, true, robot());
  EXPECT_DOUBLE_EQ(none.u, 0.0);
  EXPECT_DOUBLE_EQ(none.omega, 0.0);
}

TEST(OperatorCommand, TurnRateIsLoweredSoThatBothWheelsStayWithinVm) {
  OperatorControlConfig fast;
  fast.turn_rate_rps = 10.0;
  // Driving at 0.5 m/s leaves (1.0 - 0.5) / 0.25 = 2 rad/s for turning.
  const BodyTwist t = operatorCommand(true, false, true, false, robot(), fast);
  EXPECT_DOUBLE_EQ(t.u, 0.5);
  EXPECT_DOUBLE_EQ(t.omega, 2.0);
  EXPECT_DOUBLE_EQ(maxWheel(t, robot()), 1.0);
  // On the spot, all of V_m: 1.0 / 0.25 = 4 rad/s.
  const BodyTwist s = operatorCommand(false, false, false, true, robot(), fast);
  EXPECT_DOUBLE_EQ(s.omega, -4.0);
  EXPECT_DOUBLE_EQ(maxWheel(s, robot()), 1.0);
  // A forward speed above V_m is capped at V_m, leaving no turn.
  OperatorControlConfig reckless;
  reckless.forward_mps = 3.0;
  const BodyTwist c = operatorCommand(true, false, true, false, robot(), reckless);
  EXPECT_DOUBLE_EQ(c.u, 1.0);
  EXPECT_DOUBLE_EQ(c.omega, 0.0);
}

TEST(OperatorInput, ArrowsAndWasdAreHeldUntilReleased) {
  OperatorInput in;
  in.press(ViewerKey::W);
  EXPECT_DOUBLE_EQ(in.command(robot()).u, 0.5);
  in.press(ViewerKey::Up);
  in.release(ViewerKey::W);  // Up still held
  EXPECT_DOUBLE_EQ(in.command(robot()).u, 0.5);
  in.release(ViewerKey::Up);
  EXPECT_DOUBLE_EQ(in.command(robot()).u, 0.0);
  in.press(ViewerKey::A);
  EXPECT_DOUBLE_EQ(in.command(robot()).omega, 1.5);
  in.press(ViewerKey::D);
  EXPECT_DOUBLE_EQ(in.command(robot()).omega, 0.0);
}

TEST(OperatorInput, SpaceStopsEvenWithKeysStillDown) {
  OperatorInput in;
  in.press(ViewerKey::Up);
  in.press(ViewerKey::Left);
  in.press(ViewerKey::Space);
  EXPECT_DOUBLE_EQ(in.command(robot()).u, 0.0);
  EXPECT_DOUBLE_EQ(in.command(robot()).omega, 0.0);
  in.release(ViewerKey::Up);  // the release after a stop changes nothing
  EXPECT_DOUBLE_EQ(in.command(robot()).u, 0.0);
  in.press(ViewerKey::Down);
  EXPECT_DOUBLE_EQ(in.command(robot()).u, -0.5);
  EXPECT_FALSE(in.finishRequested());
}

TEST(OperatorInput, FOrEnterFinishes) {
  OperatorInput a, b;
  a.press(ViewerKey::F);
  b.press(ViewerKey::Enter);
  EXPECT_TRUE(a.finishRequested());
  EXPECT_TRUE(b.finishRequested());
}

TEST(ViewerKey, NamesRoundTripInAnyCaseAndReturnMeansEnter) {
  for (const ViewerKey k :
       {ViewerKey::Up, ViewerKey::Down, ViewerKey::Left, ViewerKey::Right, ViewerKey::W,
        ViewerKey::A, ViewerKey::S, ViewerKey::D, ViewerKey::Space, ViewerKey::F, ViewerKey::Enter})
    EXPECT_EQ(viewerKeyFromName(viewerKeyName(k)), k);
  EXPECT_EQ(viewerKeyFromName("left"), ViewerKey::Left);
  EXPECT_EQ(viewerKeyFromName("SPACE"), ViewerKey::Space);
  EXPECT_EQ(viewerKeyFromName("Return"), ViewerKey::Enter);
  EXPECT_FALSE(viewerKeyFromName("Q").has_value());
  EXPECT_FALSE(viewerKeyFromName("").has_value());
}

}  // namespace
}  // namespace exsim
