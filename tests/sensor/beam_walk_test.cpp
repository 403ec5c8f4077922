#include "sensor/beam_walk.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <random>
#include <vector>

namespace exsim {
namespace {

GridGeometry grid(int w, int h) {
  GridGeometry g;
  g.width = w;
  g.height = h;
  return g;
}

std::vector<Cell> walk(const GridGeometry& g, Cell a, Cell b, WalkResult* res = nullptr) {
  std::vector<Cell> cells;
  const WalkResult r = walkGridLine(g, a, b, [&](std::size_t i, int x, int y, int step) {
    EXPECT_EQ(i, g.index({x, y}));
    EXPECT_EQ(step, static_cast<int>(cells.size()));
    cells.push_back({x, y});
    return true;
  });
  if (res) *res = r;
  return cells;
}

// The line (0,0) -> (5,2) by hand: minor offset round(i * 2/5) = 0, 0, 1, 1, 2, 2.
const std::vector<Cell> kShallow = {{0, 0}, {1, 0}, {2, 1}, {3, 1}, {4, 2}, {5, 2}};

TEST(WalkGridLine, PinnedSequenceInAllEightOctants) {
  const GridGeometry g = grid(21, 21);
  const Cell o{10, 10};
  for (int sx : {1, -1}) {
    for (int sy : {1, -1}) {
      for (bool steep : {false, true}) {
        std::vector<Cell> expected;
        for (Cell c : kShallow) {
          const int dx = steep ? c.y : c.x, dy = steep ? c.x : c.y;
          expected.push_back({o.x + sx * dx, o.y + sy * dy});
        }
        WalkResult r;
        EXPECT_EQ(walk(g, o, expected.back(), &r), expected) << sx << " " << sy << " " << steep;
        EXPECT_EQ(r.end, WalkEnd::Reached);
        EXPECT_EQ(r.steps, 6);
      }
    }
  }
}

TEST(WalkGridLine, TiesRoundTowardsTheStart) {
  // (0,0) -> (2,1) passes exactly between (1,0) and (1,1) at x = 1.
  EXPECT_EQ(walk(grid(5, 5), {0, 0}, {2, 1}), (std::vector<Cell>{{0, 0}, {1, 0}, {2, 1}}));
  EXPECT_EQ(walk(grid(5, 5), {2, 1}, {0, 0}), (std::vector<Cell>{{2, 1}, {1, 1}, {0, 0}}));
}

TEST(WalkGridLine, AxisAndDiagonalLines) {
  EXPECT_EQ(walk(grid(5, 5), {1, 1}, {1, 4}), (std::vector<Cell>{{1, 1}, {1, 2}, {1, 3}, {1, 4}}));
  EXPECT_EQ(walk(grid(5, 5), {3, 2}, {0, 2}), (std::vector<Cell>{{3, 2}, {2, 2}, {1, 2}, {0, 2}}));
  EXPECT_EQ(walk(grid(5, 5), {4, 0}, {1, 3}), (std::vector<Cell>{{4, 0}, {3, 1}, {2, 2}, {1, 3}}));
  EXPECT_EQ(walk(grid(5, 5), {2, 2}, {2, 2}), (std::vector<Cell>{{2, 2}}));
}

TEST(WalkGridLine, MatchesExactRationalRounding) {
  // Independent reference: at major step i the minor offset is i * dmin / dmaj rounded to
  // nearest, halves towards the start.
  std::mt19937_64 rng(99);
  const GridGeometry g = grid(400, 400);
  for (int t = 0; t < 500; ++t) {
    const Cell a{static_cast<int>(rng() % 400), static_cast<int>(rng() % 400)};
    const Cell b{static_cast<int>(rng() % 400), static_cast<int>(rng() % 400)};
    const int dx = b.x - a.x, dy = b.y - a.y;
    const bool xm = std::abs(dx) >= std::abs(dy);
    const long long dmaj = xm ? std::abs(dx) : std::abs(dy);
    const long long dmin = xm ? std::abs(dy) : std::abs(dx);
    std::vector<Cell> expected;
    for (long long i = 0; i <= dmaj; ++i) {
      // m = largest integer with m < i*dmin/dmaj + 1/2, i.e. 2*m*dmaj < 2*i*dmin + dmaj.
      long long m = 0;
      while (2 * (m + 1) * dmaj < 2 * i * dmin + dmaj) ++m;
      const int ma = static_cast<int>(i), mi = static_cast<int>(m);
      const int cx = a.x + (dx >= 0 ? 1 : -1) * (xm ? ma : mi);
      const int cy = a.y + (dy >= 0 ? 1 : -1) * (xm ? mi : ma);
      expected.push_back({cx, cy});
    }
    ASSERT_EQ(walk(g, a, b), expected);
  }
}

TEST(WalkGridLine, StopsAtTheGridBorder) {
  WalkResult r;
  // Major axis leaves: (7,2) -> (12,2) on a 10-wide grid visits x = 7, 8, 9.
  EXPECT_EQ(walk(grid(10, 5), {7, 2}, {12, 2}, &r), (std::vector<Cell>{{7, 2}, {8, 2}, {9, 2}}));
  EXPECT_EQ(r.end, WalkEnd::LeftGrid);
  EXPECT_EQ(r.last, (Cell{9, 2}));
  // Minor axis leaves: (0,3) -> (5,5) on a 10 x 5 grid; the line would step to y = 5 at x = 4.
  EXPECT_EQ(walk(grid(10, 5), {0, 3}, {5, 5}, &r),
            (std::vector<Cell>{{0, 3}, {1, 3}, {2, 4}, {3, 4}}));
  EXPECT_EQ(r.end, WalkEnd::LeftGrid);
  // Start outside: nothing.
  EXPECT_TRUE(walk(grid(10, 5), {-1, 0}, {3, 0}, &r).empty());
  EXPECT_EQ(r.steps, 0);
}

TEST(WalkGridLine, VisitorStopsTheWalk) {
  const GridGeometry g = grid(10, 10);
  const WalkResult r =
      walkGridLine(g, {0, 0}, {9, 0}, [](std::size_t, int x, int, int) { return x < 4; });
  EXPECT_EQ(r.end, WalkEnd::Stopped);
  EXPECT_EQ(r.last, (Cell{4, 0}));
  EXPECT_EQ(r.steps, 5);
}

}  // namespace
}  // namespace exsim
