#include "viewer/view_transform.h"

#include <gtest/gtest.h>

namespace exsim {
namespace {

ViewTransform someView() {
  ViewTransform v;
  v.pixels_per_m = 50.0;
  v.center = {2.0, 3.0};
  v.viewport = {100.0, 20.0, 800.0, 600.0};
  return v;
}

TEST(ViewTransform, CentreOfViewportShowsTheCentrePointAndYPointsUp) {
  const ViewTransform v = someView();
  const Vec2 c = v.worldToScreen({2.0, 3.0});
  EXPECT_DOUBLE_EQ(c.x, 100.0 + 400.0);
  EXPECT_DOUBLE_EQ(c.y, 20.0 + 300.0);
  // One metre right is 50 px right; one metre up is 50 px *up* (smaller y).
  const Vec2 p = v.worldToScreen({3.0, 4.0});
  EXPECT_DOUBLE_EQ(p.x, 550.0);
  EXPECT_DOUBLE_EQ(p.y, 270.0);
}

TEST(ViewTransform, ScreenToWorldInvertsWorldToScreen) {
  const ViewTransform v = someView();
  for (const Vec2 w : {Vec2{0.0, 0.0}, Vec2{-7.25, 12.5}, Vec2{100.0, -3.0}}) {
    const Vec2 back = v.screenToWorld(v.worldToScreen(w));
    EXPECT_NEAR(back.x, w.x, 1e-12);
    EXPECT_NEAR(back.y, w.y, 1e-12);
  }
}

TEST(ViewTransform, ZoomKeepsThePointUnderTheCursor) {
  ViewTransform v = someView();
  const Vec2 cursor{237.0, 501.0};
  const Vec2 before = v.screenToWorld(cursor);
  v.zoomAt(cursor, 1.25, 1.0, 1000.0);
  EXPECT_DOUBLE_EQ(v.pixels_per_m, 62.5);
  const Vec2 after = v.screenToWorld(cursor);
  EXPECT_NEAR(after.x, before.x, 1e-12);
  EXPECT_NEAR(after.y, before.y, 1e-12);
}

TEST(ViewTransform, ZoomIsClampedToItsLimits) {
  ViewTransform v = someView();
  v.zoomAt({500.0, 320.0}, 100.0, 1.0, 80.0);
  EXPECT_DOUBLE_EQ(v.pixels_per_m, 80.0);
  v.zoomAt({500.0, 320.0}, 1e-6, 4.0, 80.0);
  EXPECT_DOUBLE_EQ(v.pixels_per_m, 4.0);
}

TEST(ViewTransform, DragMovesThePictureWithTheMouse) {
  ViewTransform v = someView();
  const Vec2 world{1.0, 1.0};
  const Vec2 s0 = v.worldToScreen(world);
  v.panPixels(30.0, -10.0);
  const Vec2 s1 = v.worldToScreen(world);
  EXPECT_NEAR(s1.x - s0.x, 30.0, 1e-9);
  EXPECT_NEAR(s1.y - s0.y, -10.0, 1e-9);
}

TEST(FitView, WholeGridFitsWithTheMarginOnTheTighterSide) {
  // 10 m x 8 m; viewport 1000 x 500 px, margin 10: min(980 / 10, 480 / 8) = 60 px/m.
  const GridGeometry g{0.01, -1.0, 2.0, 1000, 800};
  const ViewTransform v = fitView(g, {0.0, 0.0, 1000.0, 500.0}, 10.0);
  EXPECT_DOUBLE_EQ(v.pixels_per_m, 60.0);
  EXPECT_DOUBLE_EQ(v.center.x, 4.0);
  EXPECT_DOUBLE_EQ(v.center.y, 6.0);
  const Vec2 top_left = v.worldToScreen({-1.0, 10.0});
  EXPECT_NEAR(top_left.y, 10.0, 1e-9);
  EXPECT_NEAR(top_left.x, 500.0 - 300.0, 1e-9);
}

}  // namespace
}  // namespace exsim
