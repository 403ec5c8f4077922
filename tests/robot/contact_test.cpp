#include "robot/contact.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace exsim {
namespace {

// 8 x 8 cells of 0.25 m (binary-exact), origin (0, 0); cell (2, 2) = [0.5, 0.75]^2 occupied.
TruthMap oneObstacle() {
  GridGeometry g;
  g.resolution = 0.25;
  g.width = 8;
  g.height = 8;
  TruthMap t(g, CellState::Free);
  t.at({2, 2}) = CellState::Occupied;
  return t;
}

// A free grid with each cell occupied with chance 1 / one_in (drawn in index order).
TruthMap scatteredObstacles(std::mt19937_64& rng, const GridGeometry& g, unsigned one_in) {
  TruthMap t(g, CellState::Free);
  for (std::size_t i = 0; i < t.size(); ++i)
    if (rng() % one_in == 0) t[i] = CellState::Occupied;
  return t;
}

TEST(Contact, SideOfACell) {
  const TruthMap t = oneObstacle();
  // Centre 0.25 m left of the cell's left side: touching at r = 0.25 is no overlap.
  EXPECT_FALSE(discOverlapsOccupied(t, {0.25, 0.625}, 0.24));
  EXPECT_FALSE(discOverlapsOccupied(t, {0.25, 0.625}, 0.25));
  EXPECT_TRUE(discOverlapsOccupied(t, {0.25, 0.625}, 0.2500001));
}

TEST(Contact, CornerOfACellIsExactNotTheBoundingBox) {
  const TruthMap t = oneObstacle();
  // The cell's corner (0.5, 0.5) is at sqrt(2) * 0.125 = 0.1768 m from (0.375, 0.375); the
  // disc's bounding box reaches into the cell well before the disc does.
  EXPECT_FALSE(discOverlapsOccupied(t, {0.375, 0.375}, 0.17));
  EXPECT_TRUE(discOverlapsOccupied(t, {0.375, 0.375}, 0.18));
  // Centre inside the occupied cell.
  EXPECT_TRUE(discOverlapsOccupied(t, {0.6, 0.6}, 0.01));
}

TEST(Contact, OutsideTheGridCountsAsOccupied) {
  const TruthMap t = oneObstacle();
  EXPECT_FALSE(discOverlapsOccupied(t, {1.5, 1.5}, 0.3));
  EXPECT_TRUE(discOverlapsOccupied(t, {0.2, 1.5}, 0.3));     // pokes out on the left
  EXPECT_TRUE(discOverlapsOccupied(t, {1.5, 1.9}, 0.15));    // and at the top (height 2 m)
  EXPECT_FALSE(discOverlapsOccupied(t, {1.5, 1.75}, 0.25));  // touching the top edge
  EXPECT_TRUE(discOverlapsOccupied(t, {-3.0, -3.0}, 0.1));   // wholly outside
}

TEST(Contact, FreeGridHasNoContact) {
  GridGeometry g;
  g.resolution = 0.01;
  g.origin_x = -1.0;
  g.origin_y = -1.0;
  g.width = 200;
  g.height = 200;
  TruthMap t(g, CellState::Free);
  EXPECT_FALSE(discOverlapsOccupied(t, {0.0, 0.0}, 0.35));
  t.at(g.toCell(0.345, 0.0)) = CellState::Occupied;  // cell [0.34, 0.35) x [0, 0.01)
  EXPECT_TRUE(discOverlapsOccupied(t, {0.0, 0.0}, 0.35));
  EXPECT_FALSE(discOverlapsOccupied(t, {-0.02, 0.0}, 0.35));
}

// Every cell of the grid tested one by one, plus the outside: a disc overlaps an outside cell
// exactly when its centre is outside or it reaches strictly beyond an edge of the grid.
bool bruteForce(const TruthMap& t, Vec2 c, double r) {
  const GridGeometry& g = t.geometry();
  const double x0 = g.origin_x, y0 = g.origin_y, x1 = x0 + g.widthM(), y1 = y0 + g.heightM();
  if (r <= 0.0) return false;
  if (c.x - r < x0 || c.x + r > x1 || c.y - r < y0 || c.y + r > y1) return true;
  for (int y = 0; y < g.height; ++y) {
    for (int x = 0; x < g.width; ++x) {
      if (t.at({x, y}) != CellState::Occupied) continue;
      const double ax = g.origin_x + x * g.resolution, ay = g.origin_y + y * g.resolution;
      const double dx = std::max({ax - c.x, 0.0, c.x - ax - g.resolution});
      const double dy = std::max({ay - c.y, 0.0, c.y - ay - g.resolution});
      if (dx * dx + dy * dy < r * r) return true;
    }
  }
  return false;
}

// Uniform in [a, b), from the top 53 bits of one draw.
double uniformIn(std::mt19937_64& rng, double a, double b) {
  return a + (b - a) * static_cast<double>(rng() >> 11) * 0x1.0p-53;
}

TEST(Contact, MatchesBruteForceOnRandomDiscs) {
  std::mt19937_64 rng(7);
  auto uniform = [&](double a, double b) { return uniformIn(rng, a, b); };
  const TruthMap t = scatteredObstacles(rng, {0.1, -1.0, -0.5, 30, 25}, 40);
  int hits = 0, misses = 0;
  for (int k = 0; k < 3000; ++k) {
    const Vec2 c{uniform(-1.5, 2.5), uniform(-1.0, 2.5)};
    const double r = uniform(0.0, 0.5);
    const bool expected = bruteForce(t, c, r);
    ASSERT_EQ(discOverlapsOccupied(t, c, r), expected) << c.x << " " << c.y << " r " << r;
    (expected ? hits : misses)++;
  }
  EXPECT_GT(hits, 300);
  EXPECT_GT(misses, 300);
}

// A body that touches nothing moves a little: the newly covered cells decide, exactly as the
// whole body would.
TEST(Contact, NewlyCoveredCellsDecideForABodyThatTouchesNothing) {
  std::mt19937_64 rng(11);
  auto uniform = [&](double a, double b) { return uniformIn(rng, a, b); };
  const TruthMap t = scatteredObstacles(rng, {0.05, 0.0, 0.0, 60, 50}, 60);
  const GridGeometry& g = t.geometry();
  int moves = 0, contacts = 0;
  DiscCells from, to;
  for (int k = 0; k < 20000 && moves < 2000; ++k) {
    const Vec2 a{uniform(-0.2, 3.2), uniform(-0.2, 2.7)};
    const double r = uniform(0.02, 0.3);
    discCells(g, a, r, from);
    if (discOverlapsOccupied(t, from)) continue;
    const Vec2 b{a.x + uniform(-0.08, 0.08), a.y + uniform(-0.08, 0.08)};
    discCells(g, b, r, to);
    const bool expected = discOverlapsOccupied(t, to);
    ASSERT_EQ(discNewlyOverlapsOccupied(t, from, to), expected) << a.x << "," << a.y << " r " << r;
    ASSERT_FALSE(discNewlyOverlapsOccupied(t, from, from));
    ++moves;
    contacts += expected ? 1 : 0;
  }
  EXPECT_EQ(moves, 2000);
  EXPECT_GT(contacts, 100);
  EXPECT_GT(moves - contacts, 100);
}

// The rows found from a nearby disc's are the rows found from scratch: small moves (the
// body from tick to tick), moves across several cells, other radii, odd origins.
TEST(Contact, DiscCellsFromANearbyDiscAreTheDiscCells) {
  std::mt19937_64 rng(5);
  auto uniform = [&](double a, double b) { return uniformIn(rng, a, b); };
  for (const double res : {0.01, 0.05}) {
    GridGeometry g;
    g.resolution = res;
    g.width = 400;
    g.height = 300;
    g.origin_x = -0.37;
    g.origin_y = 0.113;
    DiscCells near, expected, got;
    for (int k = 0; k < 3000; ++k) {
      const double r = k % 7 == 0 ? uniform(0.001, 0.05) : uniform(0.05, 0.4);
      const Vec2 a{uniform(-1.0, 4.0), uniform(-0.5, 3.5)};
      const double step = k % 3 == 0 ? 0.02 : k % 3 == 1 ? 3.0 * res : 0.5;
      const Vec2 b{a.x + uniform(-step, step), a.y + uniform(-step, step)};
      discCells(g, a, r, near);
      discCells(g, b, r, expected);
      discCellsNear(g, b, r, near, got);
      ASSERT_EQ(got.row_lo, expected.row_lo);
      ASSERT_EQ(got.rows.size(), expected.rows.size());
      for (std::size_t i = 0; i < got.rows.size(); ++i) {
        ASSERT_EQ(got.rows[i].empty(), expected.rows[i].empty()) << "row " << i << " k " << k;
        if (expected.rows[i].empty()) continue;
        ASSERT_EQ(got.rows[i].lo, expected.rows[i].lo) << "row " << i << " k " << k;
        ASSERT_EQ(got.rows[i].hi, expected.rows[i].hi) << "row " << i << " k " << k;
      }
      // Another radius: from scratch, the same rows.
      discCellsNear(g, b, r * 1.5, near, got);
      discCells(g, b, r * 1.5, expected);
      ASSERT_EQ(got.rows.size(), expected.rows.size());
    }
  }
}

}  // namespace
}  // namespace exsim
