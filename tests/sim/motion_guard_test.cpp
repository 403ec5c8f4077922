#include "sim/motion_guard.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace exsim {
namespace {

// A 1 m x 1 m knowledge map at 1 cm, all unknown.
KnowledgeMap emptyMap() {
  GridGeometry g;
  g.width = 100;
  g.height = 100;
  g.resolution = 0.01;
  MappingConfig m;
  m.robot_radius_m = 0.1;
  return KnowledgeMap(g, m);
}

void markFreeRect(KnowledgeMap& map, int x0, int y0, int x1, int y1) {
  for (int y = y0; y <= y1; ++y)
    for (int x = x0; x <= x1; ++x) map.markFree(map.geometry().index({x, y}));
}

TEST(MotionGuard, SliverNeedsFreeCellsCloseOnBothSides) {
  KnowledgeMap map = emptyMap();
  // Free columns x = 10 and x = 13; x = 11, 12 stay unknown: a two-cell gap.
  markFreeRect(map, 10, 0, 10, 99);
  markFreeRect(map, 13, 0, 13, 99);
  EXPECT_FALSE(isSliver(map, 11, 50, 1));
  EXPECT_TRUE(isSliver(map, 11, 50, 2));
  EXPECT_TRUE(isSliver(map, 12, 50, 2));
  EXPECT_FALSE(isSliver(map, 20, 50, 8)) << "free on one side only";
  EXPECT_FALSE(isSliver(map, 11, 50, 0));
}

// An unknown cell with free cells only diagonally on both sides is how an obstacle's corner
// looks from two grazing beams, not a gap between beams (whose cells have free orthogonal
// neighbours).
TEST(MotionGuard, DiagonalNeighboursAloneDoNotMakeASliver) {
  KnowledgeMap map = emptyMap();
  map.markFree(map.geometry().index({41, 39}));
  map.markFree(map.geometry().index({39, 41}));
  EXPECT_FALSE(isSliver(map, 40, 40, 2));
  map.markFree(map.geometry().index({39, 40}));
  map.markFree(map.geometry().index({41, 40}));
  EXPECT_TRUE(isSliver(map, 40, 40, 1));
}

TEST(MotionGuard, UnknownCellTouchingAnObstacleIsNeverASliver) {
  KnowledgeMap map = emptyMap();
  markFreeRect(map, 49, 0, 49, 99);
  markFreeRect(map, 51, 0, 51, 99);
  ASSERT_TRUE(isSliver(map, 50, 50, 1));
  map.markOccupied(map.geometry().index({50, 52}));
  EXPECT_TRUE(isSliver(map, 50, 50, 1));
  map.markOccupied(map.geometry().index({50, 51}));
  EXPECT_FALSE(isSliver(map, 50, 50, 1));
}

TEST(MotionGuard, VerdictsForUnknownObstacleAndFreeSpace) {
  KnowledgeMap map = emptyMap();
  markFreeRect(map, 0, 0, 99, 59);  // y < 0.6 m known free, above unknown
  const double r = 0.2;
  // Moving within known space, and moving away from the unknown half.
  EXPECT_EQ(checkMotion(map, {0.5, 0.3}, {0.51, 0.3}, r, 2), GuardVerdict::Clear);
  EXPECT_EQ(checkMotion(map, {0.5, 0.395}, {0.5, 0.38}, r, 2), GuardVerdict::Clear);
  // The body's top is at 0.595: one more centimetre up enters the unknown rows.
  EXPECT_EQ(checkMotion(map, {0.5, 0.395}, {0.5, 0.405}, r, 2), GuardVerdict::Unknown);
  // An obstacle ahead beats unknown cells.
  map.markOccupied(map.geometry().index({50, 60}));
  EXPECT_EQ(checkMotion(map, {0.5, 0.395}, {0.5, 0.405}, r, 2), GuardVerdict::Obstacle);
  // Leaving the grid is an obstacle.
  EXPECT_EQ(checkMotion(map, {0.205, 0.3}, {0.195, 0.3}, r, 2), GuardVerdict::Obstacle);
}

TEST(MotionGuard, CellsAlreadyUnderTheBodyDoNotHoldIt) {
  // An unknown 11 x 11 patch under the robot (not a sliver), e.g. inside the scanner's
  // minimum range.
  KnowledgeMap patchy = emptyMap();
  markFreeRect(patchy, 0, 0, 99, 44);
  markFreeRect(patchy, 0, 56, 99, 99);
  markFreeRect(patchy, 0, 45, 44, 55);
  markFreeRect(patchy, 56, 45, 99, 55);
  EXPECT_EQ(checkMotion(patchy, {0.5, 0.5}, {0.51, 0.5}, 0.2, 2), GuardVerdict::Clear);
  // Approaching the same patch from outside is held.
  EXPECT_EQ(checkMotion(patchy, {0.5, 0.24}, {0.5, 0.26}, 0.2, 2), GuardVerdict::Unknown);
}

// The newly covered cells are exactly the cells that overlap the disc at 'to' (closest
// point strictly within the radius, as in the contact test) and not at 'from'.
TEST(MotionGuard, MatchesABruteForceOverlapTest) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(0.3, 0.7), step(-0.015, 0.015);
  KnowledgeMap map = emptyMap();
  const GridGeometry& g = map.geometry();
  // Scattered known free cells, a few obstacles, the rest unknown.
  for (int i = 0; i < 6000; ++i) map.markFree(rng() % g.size());
  for (int i = 0; i < 40; ++i) map.markOccupied(rng() % g.size());
  auto overlaps = [&](Vec2 c, double r, int x, int y) {
    const double dx = std::max({x * g.resolution - c.x, 0.0, c.x - (x + 1) * g.resolution});
    const double dy = std::max({y * g.resolution - c.y, 0.0, c.y - (y + 1) * g.resolution});
    return dx * dx + dy * dy < r * r;
  };
  int held = 0;
  for (int trial = 0; trial < 400; ++trial) {
    const Vec2 from{u(rng), u(rng)};
    const Vec2 to{from.x + step(rng), from.y + step(rng)};
    const double r = 0.12;
    GuardVerdict expect = GuardVerdict::Clear;
    for (int y = 0; y < g.height; ++y) {
      for (int x = 0; x < g.width; ++x) {
        if (!overlaps(to, r, x, y) || overlaps(from, r, x, y)) continue;
        const CellState s = map.state(g.index({x, y}));
        if (s == CellState::Occupied) expect = GuardVerdict::Obstacle;
        if (s == CellState::Unknown && expect == GuardVerdict::Clear && !isSliver(map, x, y, 1))
          expect = GuardVerdict::Unknown;
      }
    }
    EXPECT_EQ(checkMotion(map, from, to, r, 1), expect) << trial;
    // The listed cells (kept while the robot is held) give the same verdict.
    DiscCells a, b;
    discCells(g, from, r, a);
    discCells(g, to, r, b);
    std::vector<RowRun> runs;
    newlyCoveredRuns(a, b, runs);
    EXPECT_EQ(checkCovered(map, runs, 1), expect) << trial;
    held += expect != GuardVerdict::Clear;
  }
  EXPECT_GT(held, 100) << "the random maps should exercise holds";
}

}  // namespace
}  // namespace exsim

namespace exsim {
namespace {

// Cells wider than the gap tolerance leave no slivers: at 5 cm a one-cell gap can hide a
// pole of one cell.
TEST(MotionGuard, GapToleranceInWholeCells) {
  MotionGuardConfig c;
  c.max_gap_m = 0.02;
  EXPECT_EQ(sliverCells(c, 0.01), 2);
  EXPECT_EQ(sliverCells(c, 0.02), 1);
  EXPECT_EQ(sliverCells(c, 0.04), 0);
  EXPECT_EQ(sliverCells(c, 0.05), 0);
  c.max_gap_m = 0.0;
  EXPECT_EQ(sliverCells(c, 0.01), 0);
}

}  // namespace
}  // namespace exsim
