#include "planning/grid_dijkstra.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <random>
#include <string>
#include <vector>

#include "planning/frontier_search.h"
#include "planning/grid_mask.h"
#include "planning/reference_dijkstra.h"

namespace exsim {
namespace {

constexpr std::uint32_t O = kOrthogonalStepCost;
constexpr std::uint32_t D = kDiagonalStepCost;
const double kSqrt2 = std::sqrt(2.0);

std::uint32_t at(const GridMask& m, int x, int y) {
  return static_cast<std::uint32_t>(m.index({x, y}));
}

// Every step is to an 8-neighbour, every cell traversable, diagonals never cut a corner.
void expectValidPath(const GridMask& m, const std::vector<Cell>& path) {
  for (const Cell& c : path) {
    ASSERT_TRUE(m.contains(c));
    EXPECT_TRUE(m.traversable(m.index(c))) << c.x << "," << c.y;
  }
  for (std::size_t i = 1; i < path.size(); ++i) {
    const int dx = path[i].x - path[i - 1].x, dy = path[i].y - path[i - 1].y;
    ASSERT_TRUE(std::abs(dx) <= 1 && std::abs(dy) <= 1 && (dx != 0 || dy != 0));
    if (dx != 0 && dy != 0) {
      EXPECT_TRUE(m.traversable(m.index({path[i - 1].x + dx, path[i - 1].y})));
      EXPECT_TRUE(m.traversable(m.index({path[i - 1].x, path[i - 1].y + dy})));
    }
  }
}

TEST(RowOfIndex, DividesEveryIndexExactly) {
  // Widths around powers of two and odd ones; indices near multiples of the width (where an
  // inexact reciprocal would be off by one) and up to the largest 32-bit value.
  std::mt19937 rng(7);
  for (const std::uint32_t w : {1u, 2u, 3u, 7u, 255u, 256u, 257u, 1000u, 2411u, 4095u, 4096u, 4097u,
                                65535u, 65536u, 1u << 20, 4294967295u}) {
    const RowOfIndex row(w);
    for (int i = 0; i < 20000; ++i) {
      const std::uint64_t q = rng() % (std::uint64_t{4294967295u} / w + 1);
      for (const std::uint64_t c : {q * w, q * w + w - 1, q * w + rng() % w}) {
        if (c > 4294967295u) continue;
        ASSERT_EQ(row(static_cast<std::uint32_t>(c)), c / w) << "c=" << c << " w=" << w;
      }
    }
    EXPECT_EQ(row(4294967295u), 4294967295u / w);
  }
}

TEST(GridDijkstra, StraightCorridorStopsAtCellBesideFrontier) {
  GridMask m(6, 1);
  m.setGoal({5, 0});
  DijkstraWorkspace ws;
  const GridSearchOutcome o = gridDijkstra(m, at(m, 0, 0), ws);
  ASSERT_TRUE(o.found);
  EXPECT_EQ(o.goal, at(m, 4, 0));
  EXPECT_EQ(o.frontier, at(m, 5, 0));
  EXPECT_EQ(o.scaled_distance, 4 * O);
  // Cells 0..4 were popped; the goal's neighbours are not queued after the goal test.
  EXPECT_EQ(o.settled, 5u);
  EXPECT_EQ(o.queued, 0u);
  const std::vector<Cell> path = extractGridPath(m, ws, o.goal);
  EXPECT_EQ(path, (std::vector<Cell>{{0, 0}, {1, 0}, {2, 0}, {3, 0}, {4, 0}}));
}

TEST(GridDijkstra, OpenGridDistancesAreOctileAndExact) {
  GridMask m(7, 5);
  DijkstraWorkspace ws;
  const GridSearchOutcome o = gridDijkstra(m, at(m, 3, 2), ws);
  EXPECT_FALSE(o.found);
  EXPECT_EQ(o.settled, 35u);
  EXPECT_EQ(o.queued, 0u);
  for (int y = 0; y < 5; ++y) {
    for (int x = 0; x < 7; ++x) {
      const int a = std::abs(x - 3), b = std::abs(y - 2);
      const std::uint32_t expected =
          static_cast<std::uint32_t>(std::max(a, b) - std::min(a, b)) * O +
          static_cast<std::uint32_t>(std::min(a, b)) * D;
      EXPECT_EQ(ws.scaledDistance(at(m, x, y)), expected) << x << "," << y;
      EXPECT_EQ(ws.mark(at(m, x, y)), SearchMark::Settled);
    }
  }
  EXPECT_NEAR(ws.distanceCells(at(m, 0, 0)), 1.0 + 2.0 * kSqrt2, 1e-6);
}

TEST(GridDijkstra, LCorridorDistanceAndPath) {
  // Row 0 from x=0..4, then column x=4 up to y=4; a frontier above the top.
  GridMask m(5, 6, false);
  for (int x = 0; x <= 4; ++x) m.setTraversable({x, 0}, true);
  for (int y = 0; y <= 4; ++y) m.setTraversable({4, y}, true);
  m.setGoal({4, 5});
  DijkstraWorkspace ws;
  const GridSearchOutcome o = gridDijkstra(m, at(m, 0, 0), ws);
  ASSERT_TRUE(o.found);
  // (3,4) is blocked, so the goal is the column top; no diagonal is legal in a 1-wide L.
  EXPECT_EQ(o.goal, at(m, 4, 4));
  EXPECT_EQ(o.scaled_distance, 8 * O);
  EXPECT_EQ(o.settled, 9u);
  const std::vector<Cell> path = extractGridPath(m, ws, o.goal);
  EXPECT_EQ(path, (std::vector<Cell>{
                      {0, 0}, {1, 0}, {2, 0}, {3, 0}, {4, 0}, {4, 1}, {4, 2}, {4, 3}, {4, 4}}));
}

TEST(GridDijkstra, NoCornerCutting) {
  GridMask m(2, 2);
  DijkstraWorkspace ws;
  gridDijkstra(m, at(m, 0, 0), ws);
  EXPECT_EQ(ws.scaledDistance(at(m, 1, 1)), D);
  // One blocked orthogonal neighbour forbids the diagonal: the way round costs 2.
  m.setTraversable({1, 0}, false);
  gridDijkstra(m, at(m, 0, 0), ws);
  EXPECT_EQ(ws.scaledDistance(at(m, 1, 1)), 2 * O);
  EXPECT_EQ(ws.mark(at(m, 1, 0)), SearchMark::Untouched);
  // Both blocked: unreachable although diagonally adjacent.
  m.setTraversable({0, 1}, false);
  const GridSearchOutcome o = gridDijkstra(m, at(m, 0, 0), ws);
  EXPECT_EQ(o.settled, 1u);
  EXPECT_EQ(ws.scaledDistance(at(m, 1, 1)), kUnreachedDistance);
  EXPECT_EQ(ws.mark(at(m, 1, 1)), SearchMark::Untouched);
}

TEST(GridDijkstra, WallWithGap) {
  // 9 x 7, wall at x = 4 except a gap at y = 5; frontier cell (8,1) on the far side.
  GridMask m(9, 7);
  for (int y = 0; y < 7; ++y)
    if (y != 5) m.setTraversable({4, y}, false);
  m.setGoal({8, 1});
  DijkstraWorkspace ws;
  const GridSearchOutcome o = gridDijkstra(m, at(m, 1, 1), ws);
  ASSERT_TRUE(o.found);
  // By hand: (1,1)->(3,5) = 2 diag + 2 orth; (3,5)->(4,5)->(5,5) = 2 orth (no diagonal into or
  // out of the gap: it would cut the wall); (5,5)->(7,2) = 2 diag + 1 orth. (7,2) is the
  // nearest 8-neighbour of the frontier from (5,5) ((8,2) is 3 diagonals, (7,1) 2 diag + 2).
  EXPECT_EQ(o.goal, at(m, 7, 2));
  EXPECT_EQ(o.frontier, at(m, 8, 1));
  EXPECT_EQ(o.scaled_distance, 4 * D + 5 * O);
  const std::vector<Cell> path = extractGridPath(m, ws, o.goal);
  expectValidPath(m, path);
  ASSERT_FALSE(path.empty());
  EXPECT_EQ(path.front(), (Cell{1, 1}));
  EXPECT_EQ(path.back(), (Cell{7, 2}));
  EXPECT_NE(std::find(path.begin(), path.end(), Cell{4, 5}), path.end());
  EXPECT_NEAR(gridPathLengthCells(path), 4 * kSqrt2 + 5, 1e-9);
}

TEST(GridDijkstra, UnreachableFrontierSettlesOnlyTheStartSide) {
  GridMask m(8, 5);
  for (int y = 0; y < 5; ++y) m.setTraversable({3, y}, false);
  m.setGoal({6, 2});
  DijkstraWorkspace ws;
  const GridSearchOutcome o = gridDijkstra(m, at(m, 0, 0), ws);
  EXPECT_FALSE(o.found);
  EXPECT_EQ(o.settled, 3u * 5u);  // columns 0..2
  EXPECT_EQ(o.queued, 0u);
  EXPECT_EQ(ws.mark(at(m, 5, 2)), SearchMark::Untouched);
}

TEST(GridDijkstra, StartBesideFrontierIsTheGoal) {
  GridMask m(3, 3);
  m.setGoal({2, 2});
  DijkstraWorkspace ws;
  const GridSearchOutcome o = gridDijkstra(m, at(m, 1, 1), ws);
  ASSERT_TRUE(o.found);
  EXPECT_EQ(o.goal, at(m, 1, 1));
  EXPECT_EQ(o.scaled_distance, 0u);
  EXPECT_EQ(o.settled, 1u);
  EXPECT_EQ(o.queued, 0u);
  EXPECT_EQ(extractGridPath(m, ws, o.goal), (std::vector<Cell>{{1, 1}}));
}

TEST(GridDijkstra, QueuedCellsAreTheOpenRing) {
  // Open 9x9 grid, frontier far away in a corner: when the goal pops, the settled cells are
  // exactly those with distance below the goal's (ties are popped in an unspecified order).
  GridMask m(9, 9);
  m.setGoal({8, 8});
  DijkstraWorkspace ws;
  const GridSearchOutcome o = gridDijkstra(m, at(m, 0, 0), ws);
  ASSERT_TRUE(o.found);
  EXPECT_EQ(o.scaled_distance, 7 * D);  // (7,7), the diagonal to the corner
  std::size_t settled = 0, queued = 0;
  for (std::uint32_t i = 0; i < m.traversable_cells.size(); ++i) {
    if (ws.mark(i) == SearchMark::Settled) {
      ++settled;
      EXPECT_LE(ws.scaledDistance(i), o.scaled_distance);
    } else if (ws.mark(i) == SearchMark::Queued) {
      ++queued;
      EXPECT_GE(ws.scaledDistance(i), o.scaled_distance);
    } else {
      EXPECT_EQ(ws.scaledDistance(i), kUnreachedDistance);
    }
  }
  EXPECT_EQ(settled, o.settled);
  EXPECT_EQ(queued, o.queued);
  EXPECT_GT(queued, 0u);
}

TEST(GridDijkstra, WorkspaceReuseForgetsThePreviousSearch) {
  GridMask a(6, 4);
  GridMask b(6, 4);
  for (int y = 0; y < 4; ++y) b.setTraversable({2, y}, false);
  DijkstraWorkspace ws;
  gridDijkstra(a, at(a, 0, 0), ws);
  EXPECT_EQ(ws.mark(at(a, 5, 3)), SearchMark::Settled);
  const GridSearchOutcome o = gridDijkstra(b, at(b, 0, 0), ws);
  EXPECT_EQ(o.settled, 8u);
  EXPECT_EQ(ws.mark(at(b, 5, 3)), SearchMark::Untouched);
  EXPECT_EQ(ws.scaledDistance(at(b, 5, 3)), kUnreachedDistance);
  EXPECT_EQ(ws.scaledDistance(at(b, 1, 3)), 2 * O + D);
  // A different size reallocates and still works.
  GridMask c(3, 3);
  gridDijkstra(c, at(c, 0, 0), ws);
  EXPECT_EQ(ws.size(), 9u);
  EXPECT_EQ(ws.scaledDistance(at(c, 2, 2)), 2 * D);
}

TEST(GridDijkstra, EarlyStopLeavesNoStaleDistancesForTheNextSearch) {
  // First search stops at a frontier next to the start with its ring still queued; the next
  // one on a same-size grid, walled off from that ring, must not see those distances.
  GridMask a(10, 10);
  a.setGoal({6, 5});
  DijkstraWorkspace ws;
  const GridSearchOutcome o = gridDijkstra(a, at(a, 4, 5), ws);
  ASSERT_TRUE(o.found);
  EXPECT_EQ(o.goal, at(a, 5, 5));
  EXPECT_GT(o.queued, 0u);
  GridMask b(10, 10, false);
  b.setTraversable({0, 0}, true);
  b.setTraversable({1, 0}, true);
  const GridSearchOutcome p = gridDijkstra(b, at(b, 0, 0), ws);
  EXPECT_EQ(p.settled, 2u);
  for (std::uint32_t i = 0; i < 100; ++i) {
    if (i == at(b, 0, 0) || i == at(b, 1, 0)) continue;
    EXPECT_EQ(ws.scaledDistance(i), kUnreachedDistance) << i;
    EXPECT_EQ(ws.mark(i), SearchMark::Untouched) << i;
  }
}

TEST(ClosestGoal, RelocatesANonTraversableStart) {
  GridMask m(7, 7);
  // The robot's cell and its 4-neighbours blocked; the four diagonals tie as nearest and
  // (2,2) has the smallest index.
  for (Cell c : {Cell{3, 3}, Cell{2, 3}, Cell{4, 3}, Cell{3, 2}, Cell{3, 4}})
    m.setTraversable(c, false);
  m.setGoal({0, 0});
  DijkstraWorkspace ws;
  const FrontierSearchResult r = closestGoal(m, {3, 3}, 2, 0.1, ws);
  ASSERT_TRUE(r.found);
  EXPECT_TRUE(r.start_relocated);
  EXPECT_EQ(r.robot_cell, (Cell{3, 3}));
  EXPECT_EQ(r.start, (Cell{2, 2}));
  EXPECT_EQ(r.path.front(), (Cell{2, 2}));
  // From (2,2) the frontier's neighbour (1,1) is one diagonal away.
  EXPECT_EQ(r.goal, (Cell{1, 1}));
  EXPECT_EQ(r.frontier, (Cell{0, 0}));
  EXPECT_NEAR(r.distance_m, kSqrt2 * 0.1, 1e-7);
}

TEST(ClosestGoal, ReportsWhyNothingWasFound) {
  GridMask m(5, 5);
  DijkstraWorkspace ws;
  EXPECT_EQ(closestGoal(m, {-1, 2}, 2, 0.1, ws).status, FrontierSearchStatus::StartOutsideMap);
  EXPECT_EQ(closestGoal(m, {2, 5}, 2, 0.1, ws).status, FrontierSearchStatus::StartOutsideMap);
  const FrontierSearchResult none = closestGoal(m, {2, 2}, 2, 0.1, ws);
  EXPECT_FALSE(none.found);
  EXPECT_EQ(none.status, FrontierSearchStatus::NoReachableFrontier);
  EXPECT_EQ(none.cells_settled, 25u);
  GridMask blocked(5, 5, false);
  EXPECT_EQ(closestGoal(blocked, {2, 2}, 2, 0.1, ws).status,
            FrontierSearchStatus::NoTraversableStart);
}

// A random grid of w x h cells with about 'blocked_percent' of them not traversable.
GridMask randomGrid(std::mt19937_64& rng, int w, int h, unsigned blocked_percent) {
  GridMask m(w, h);
  for (auto& t : m.traversable_cells) t = (rng() % 100) < blocked_percent ? 0 : 1;
  return m;
}

// Checks gridDijkstra() from 'start' on 'm' against the textbook Dijkstra with the same integer
// costs (the oracle): with no goal cells, the same reachable set and exactly the same distances;
// with goals, it stops at a closest one, with exact distances for every settled cell, and the
// workspace's marks agree with the counts it reports.
void expectMatchesOracle(const GridMask& m, Cell start, DijkstraWorkspace& ws,
                         const std::string& where, int& found) {
  GridMask open = m;
  std::fill(open.goal_cells.begin(), open.goal_cells.end(), 0);
  const ReferenceScaledDijkstraResult oracle = referenceScaledDijkstra(open, start);
  const ReferenceDijkstraResult exact = referenceDijkstra(open, start);
  ASSERT_EQ(oracle.settled, exact.settled) << where;

  const GridSearchOutcome full = gridDijkstra(open, at(open, start.x, start.y), ws);
  EXPECT_FALSE(full.found) << where;
  EXPECT_EQ(full.settled, oracle.settled) << where;
  EXPECT_EQ(full.queued, 0u) << where;
  EXPECT_EQ(ws.reached(), oracle.settled) << where;
  for (std::uint32_t i = 0; i < oracle.scaled_distance.size(); ++i) {
    const std::uint64_t d = oracle.scaled_distance[i];
    if (d == kUnreachedDistance) {
      ASSERT_EQ(ws.mark(i), SearchMark::Untouched) << where << " cell " << i;
      continue;
    }
    ASSERT_TRUE(ws.settled(i)) << where << " cell " << i;
    ASSERT_EQ(ws.scaledDistance(i), d) << where << " cell " << i;
    // The integer costs agree with exact sqrt(2) diagonals within the scaling error.
    const double r = exact.distance_cells[i];
    ASSERT_NEAR(ws.distanceCells(i), r, 1e-7 * r + 1e-9) << where << " cell " << i;
  }

  // The closest cell next to a goal, by the oracle.
  std::uint64_t best = kUnreachedDistance;
  for (int y = 0; y < m.h; ++y) {
    for (int x = 0; x < m.w; ++x) {
      const std::uint64_t d = oracle.scaled_distance[m.index({x, y})];
      if (d == kUnreachedDistance) continue;
      for (const GridDirection& dir : kGridDirections) {
        const Cell n{x + dir.dx, y + dir.dy};
        if (m.contains(n) && m.goal(m.index(n))) best = std::min(best, d);
      }
    }
  }
  const GridSearchOutcome o = gridDijkstra(m, at(m, start.x, start.y), ws);
  ASSERT_EQ(o.found, best != kUnreachedDistance) << where;
  if (!o.found) {
    EXPECT_EQ(o.settled, oracle.settled) << where;
    return;
  }
  ++found;
  EXPECT_EQ(o.scaled_distance, best) << where;
  EXPECT_EQ(oracle.scaled_distance[o.goal], best) << where;
  const int gx = static_cast<int>(o.goal) % m.w, gy = static_cast<int>(o.goal) / m.w;
  const int fx = static_cast<int>(o.frontier) % m.w, fy = static_cast<int>(o.frontier) / m.w;
  EXPECT_TRUE(std::abs(fx - gx) <= 1 && std::abs(fy - gy) <= 1 && m.goal(o.frontier)) << where;
  // Settled cells have their final distance, at most the goal's; queued ones a tentative one,
  // at least the goal's; the marks add up to the reported counts.
  std::size_t settled = 0, queued = 0;
  for (std::uint32_t i = 0; i < oracle.scaled_distance.size(); ++i) {
    const SearchMark mark = ws.mark(i);
    if (mark == SearchMark::Settled) {
      ++settled;
      EXPECT_EQ(ws.scaledDistance(i), oracle.scaled_distance[i]) << where << " cell " << i;
      EXPECT_LE(ws.scaledDistance(i), best) << where << " cell " << i;
    } else if (mark == SearchMark::Queued) {
      ++queued;
      EXPECT_GE(ws.scaledDistance(i), oracle.scaled_distance[i]) << where << " cell " << i;
      EXPECT_GE(ws.scaledDistance(i), best) << where << " cell " << i;
    } else {
      EXPECT_EQ(ws.scaledDistance(i), kUnreachedDistance) << where << " cell " << i;
    }
  }
  EXPECT_EQ(settled, o.settled) << where;
  EXPECT_EQ(queued, o.queued) << where;
  EXPECT_EQ(ws.reached(), o.settled + o.queued) << where;
  const std::vector<Cell> path = extractGridPath(m, ws, o.goal);
  expectValidPath(m, path);
  ASSERT_FALSE(path.empty()) << where;
  EXPECT_EQ(path.front(), start) << where;
  EXPECT_EQ(path.back(), (Cell{gx, gy})) << where;
  EXPECT_NEAR(gridPathLengthCells(path), exact.distance_cells[o.goal],
              1e-9 * static_cast<double>(path.size()))
      << where;
  const FrontierSearchResult r = closestGoal(m, start, 0, 1.0, ws);
  ASSERT_TRUE(r.found) << where;
  EXPECT_EQ(r.distance_m, static_cast<double>(best) / kStepCostPerCell) << where;
  EXPECT_EQ(r.path, path) << where;
}

// Random grids of 5..80 cells a side, obstacles of 0..50 %, a few random starts each and goal
// cells of 0..10 % of the blocked ones, one workspace throughout (as in a run, where sizes
// rarely change): the bucket-queue search against the oracle.
TEST(GridDijkstraProperty, MatchesReferenceOnRandomGrids) {
  std::mt19937_64 rng(20240611);
  DijkstraWorkspace ws;
  int searches = 0, found = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const int w = 5 + static_cast<int>(rng() % 76);
    const int h = 5 + static_cast<int>(rng() % 76);
    GridMask m = randomGrid(rng, w, h, static_cast<unsigned>(rng() % 51));
    const unsigned goal_permille = static_cast<unsigned>(rng() % 101);
    for (std::size_t i = 0; i < m.goal_cells.size(); ++i)
      if (!m.traversable_cells[i] && rng() % 1000 < goal_permille) m.goal_cells[i] = 1;
    for (int s = 0; s < 3; ++s) {
      const Cell start{static_cast<int>(rng() % static_cast<unsigned>(w)),
                       static_cast<int>(rng() % static_cast<unsigned>(h))};
      if (!m.traversable(m.index(start))) continue;
      expectMatchesOracle(m, start, ws,
                          "trial " + std::to_string(trial) + " start " + std::to_string(start.x) +
                              "," + std::to_string(start.y),
                          found);
      ++searches;
      if (HasFatalFailure()) return;
    }
  }
  // Enough of both outcomes to mean something.
  EXPECT_GT(searches, 500);
  EXPECT_GT(found, 200);
  EXPECT_GT(searches - found, 100);
}

// Grids large enough for the queue's streams to be compacted (more than
// TwoStepBucketQueue::kCompactAfter consumed entries) and for many levels to be in flight.
TEST(GridDijkstraProperty, MatchesReferenceOnLargeGrids) {
  std::mt19937_64 rng(99);
  DijkstraWorkspace ws;
  int found = 0;
  for (int trial = 0; trial < 6; ++trial) {
    const int w = 150 + static_cast<int>(rng() % 250);
    const int h = 150 + static_cast<int>(rng() % 250);
    GridMask m = randomGrid(rng, w, h, static_cast<unsigned>(rng() % 30));
    for (std::size_t i = 0; i < m.goal_cells.size(); ++i)
      if (!m.traversable_cells[i] && rng() % 5000 == 0) m.goal_cells[i] = 1;
    const Cell start{w / 2, h / 2};
    m.setTraversable(start, true);
    expectMatchesOracle(m, start, ws, "large trial " + std::to_string(trial), found);
    if (HasFatalFailure()) return;
  }
}

}  // namespace
}  // namespace exsim
