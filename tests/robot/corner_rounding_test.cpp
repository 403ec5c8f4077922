#include "robot/corner_rounding.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "robot_test_paths.h"

namespace exsim {
namespace {

using robot_test::kPi;

// Each segment starts where the previous one ends, with the same heading unless 'sharp'.
void expectContinuous(const ReferencePath& p, bool allow_sharp = false) {
  const auto& segs = p.segments();
  for (std::size_t i = 1; i < segs.size(); ++i) {
    const PathSample end = segmentEnd(segs[i - 1]);
    EXPECT_NEAR(end.position.x, segs[i].start.x, 1e-9) << i;
    EXPECT_NEAR(end.position.y, segs[i].start.y, 1e-9) << i;
    if (!allow_sharp) {
      EXPECT_NEAR(wrapAngle(end.heading - segs[i].start_heading), 0.0, 1e-9) << i;
    }
  }
}

TEST(RoundCorners, RightAngleGetsAQuarterArc) {
  const ReferencePath p = roundPolylineCorners({{0, 0}, {4, 0}, {4, 4}}, 1.0);
  ASSERT_EQ(p.segments().size(), 3u);
  EXPECT_NEAR(p.segments()[0].length, 3.0, 1e-12);
  EXPECT_NEAR(p.segments()[1].curvature, 1.0, 1e-12);  // left turn
  EXPECT_NEAR(p.segments()[1].length, kPi / 2, 1e-12);
  EXPECT_NEAR(p.segments()[2].length, 3.0, 1e-9);
  EXPECT_NEAR(p.length(), 6.0 + kPi / 2, 1e-9);
  EXPECT_NEAR(p.back().x, 4.0, 1e-12);
  EXPECT_NEAR(p.back().y, 4.0, 1e-12);
  expectContinuous(p);
  // The arc's midpoint is r (sqrt 2 - 1) from the corner.
  const Vec2 mid = p.sample(3.0 + kPi / 4).position;
  EXPECT_NEAR(std::hypot(mid.x - 4.0, mid.y), std::sqrt(2.0) - 1.0, 1e-9);
}

TEST(RoundCorners, ShortLegsShrinkTheRadius) {
  // Two opposite right angles 1 m apart: each wants tan(45) * 2 = 2 m of leg, the shared leg
  // gives each 0.5 m, so both radii become 0.5 and the middle leg vanishes.
  const ReferencePath p = roundPolylineCorners({{0, 0}, {1, 0}, {1, 1}, {2, 1}}, 2.0);
  ASSERT_EQ(p.segments().size(), 4u);
  EXPECT_NEAR(p.segments()[0].length, 0.5, 1e-12);
  EXPECT_NEAR(p.segments()[1].curvature, 2.0, 1e-12);
  EXPECT_NEAR(p.segments()[2].curvature, -2.0, 1e-9);
  EXPECT_NEAR(p.segments()[3].length, 0.5, 1e-9);
  EXPECT_NEAR(p.length(), 1.0 + kPi / 2, 1e-9);
  EXPECT_NEAR(p.maxCurvature(), 2.0, 1e-9);
  expectContinuous(p);
}

TEST(RoundCorners, StraightReversedAndRepeatedPoints) {
  const ReferencePath s = roundPolylineCorners({{0, 0}, {1, 0}, {1, 0}, {2, 0}}, 0.5);
  EXPECT_NEAR(s.length(), 2.0, 1e-12);
  EXPECT_EQ(s.maxCurvature(), 0.0);
  // A full reversal cannot be rounded: a sharp corner.
  const ReferencePath r = roundPolylineCorners({{0, 0}, {1, 0}, {0, 0}}, 0.5);
  ASSERT_EQ(r.segments().size(), 2u);
  EXPECT_NEAR(r.length(), 2.0, 1e-12);
  expectContinuous(r, true);
  EXPECT_TRUE(roundPolylineCorners({{1, 1}}, 0.5).empty());
  EXPECT_TRUE(roundPolylineCorners({{1, 1}, {1, 1}}, 0.5).empty());
  // Radius 0: the polyline itself.
  EXPECT_NEAR(roundPolylineCorners({{0, 0}, {4, 0}, {4, 4}}, 0.0).length(), 8.0, 1e-12);
}

TEST(RoundCorners, ObtuseCornerRightTurn) {
  // A 45 degree right turn with r = 1: tangent length tan(22.5 deg).
  const double d = std::tan(kPi / 8);
  const ReferencePath p = roundPolylineCorners({{0, 0}, {3, 0}, {5, -2}}, 1.0);
  ASSERT_EQ(p.segments().size(), 3u);
  EXPECT_NEAR(p.segments()[0].length, 3.0 - d, 1e-12);
  EXPECT_NEAR(p.segments()[1].curvature, -1.0, 1e-12);
  EXPECT_NEAR(p.segments()[1].length, kPi / 4, 1e-12);
  EXPECT_NEAR(p.segments()[2].length, 2.0 * std::sqrt(2.0) - d, 1e-9);
  expectContinuous(p);
}

}  // namespace
}  // namespace exsim
