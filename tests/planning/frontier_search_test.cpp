#include "planning/frontier_search.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "mapping/knowledge_map.h"
#include "planning/frontier_planner.h"
#include "planning/grid_dijkstra.h"
#include "planning/grid_mask.h"
#include "planning/reference_dijkstra.h"
#include "planning_test_util.h"
#include "sensor/scanner.h"
#include "support/walled_rectangles.h"

namespace exsim {
namespace {

using planning_test::geom;

// 40 x 20 cells of 5 cm; robot radius one cell. Known: free x in [0,29], y in [5,14], walled by
// occupied rows y = 4 and y = 15; everything else unknown. Traversable: rows 6..13 (rows 5 and
// 14 touch a wall), columns 0..29. Frontier: unknown column x = 30, rows 5..14.
KnowledgeMap corridorMap(bool closed_end = false, double min_unknown_block_m = 0.0,
                         int sliver_x = -1) {
  MappingConfig mc;
  mc.robot_radius_m = 0.05;
  mc.frontier.min_unknown_block_m = min_unknown_block_m;
  KnowledgeMap m(geom(40, 20, 0.05), mc);
  const GridGeometry& g = m.geometry();
  for (int x = 0; x <= 29; ++x) {
    for (int y = 5; y <= 14; ++y)
      if (x != sliver_x) m.markFree(g.index({x, y}));
    m.markOccupied(g.index({x, 4}));
    m.markOccupied(g.index({x, 15}));
  }
  if (closed_end)
    for (int y = 4; y <= 15; ++y) m.markOccupied(g.index({30, y}));
  return m;
}

TEST(ClosestFrontier, StraightToTheCorridorEnd) {
  const KnowledgeMap m = corridorMap();
  DijkstraWorkspace ws;
  const FrontierSearchResult r = closestFrontier(m, {5, 10}, ws);
  ASSERT_TRUE(r.found);
  EXPECT_EQ(r.status, FrontierSearchStatus::Found);
  EXPECT_FALSE(r.start_relocated);
  EXPECT_EQ(r.start, (Cell{5, 10}));
  // (29,10) is 24 straight cells away; any other cell beside the frontier needs a sideways step.
  EXPECT_EQ(r.goal, (Cell{29, 10}));
  EXPECT_EQ(r.frontier.x, 30);
  EXPECT_LE(std::abs(r.frontier.y - 10), 1);
  EXPECT_TRUE(m.isValidFrontier(m.geometry().index(r.frontier)));
  EXPECT_NEAR(r.distance_m, 24 * 0.05, 1e-9);
  ASSERT_EQ(r.path.size(), 25u);
  for (int i = 0; i < 25; ++i) EXPECT_EQ(r.path[static_cast<std::size_t>(i)], (Cell{5 + i, 10}));
  // Everything settled lies within the goal distance; there is something left in the queue.
  EXPECT_GT(r.cells_queued, 0u);
  for (std::uint32_t i = 0; i < ws.size(); ++i)
    if (ws.settled(i)) {
      EXPECT_TRUE(m.isTraversable(i));
      EXPECT_LE(ws.distanceCells(i), 24.0 + 1e-9);
    }
}

TEST(ClosestFrontier, RelocatesAStartBesideAWall) {
  const KnowledgeMap m = corridorMap();
  DijkstraWorkspace ws;
  // (5,5) is free but touches the wall; (5,6) is the only traversable cell at distance 1.
  FrontierSearchResult r = closestFrontier(m, {5, 5}, ws);
  ASSERT_TRUE(r.found);
  EXPECT_TRUE(r.start_relocated);
  EXPECT_EQ(r.robot_cell, (Cell{5, 5}));
  EXPECT_EQ(r.start, (Cell{5, 6}));
  EXPECT_EQ(r.path.front(), (Cell{5, 6}));
  EXPECT_EQ(r.goal, (Cell{29, 6}));
  EXPECT_NEAR(r.distance_m, 24 * 0.05, 1e-9);
  // Inside the wall: (5,6) is 2 cells away, within the default 2 x robot radius.
  r = closestFrontier(m, {5, 4}, ws);
  ASSERT_TRUE(r.found);
  EXPECT_EQ(r.start, (Cell{5, 6}));
  // Deep in the unknown nothing is traversable nearby.
  r = closestFrontier(m, {35, 10}, ws);
  EXPECT_FALSE(r.found);
  EXPECT_EQ(r.status, FrontierSearchStatus::NoTraversableStart);
  // A larger configured radius reaches the corridor end from there (x = 29 is 6 cells away).
  FrontierSearchConfig cfg;
  cfg.start_search_radius_m = 0.3;
  r = closestFrontier(m, {35, 10}, ws, cfg);
  ASSERT_TRUE(r.found);
  EXPECT_EQ(r.start, (Cell{29, 10}));
  EXPECT_EQ(r.goal, (Cell{29, 10}));
  EXPECT_EQ(r.distance_m, 0.0);
  EXPECT_EQ(closestFrontier(m, {40, 10}, ws).status, FrontierSearchStatus::StartOutsideMap);
}

TEST(ClosestFrontier, ClosedCorridorHasNoFrontierAndIsSearchedWhole) {
  const KnowledgeMap m = corridorMap(true);
  DijkstraWorkspace ws;
  const FrontierSearchResult r = closestFrontier(m, {5, 10}, ws);
  EXPECT_FALSE(r.found);
  EXPECT_EQ(r.status, FrontierSearchStatus::NoReachableFrontier);
  // Rows 6..13, columns 0..28 (column 29 touches the end wall).
  EXPECT_EQ(r.cells_settled, 8u * 29u);
  EXPECT_EQ(r.cells_queued, 0u);
  EXPECT_TRUE(r.path.empty());
}

TEST(PlanClosestFrontier, StraightCorridorGivesOneStraightLine) {
  const KnowledgeMap m = corridorMap();
  DijkstraWorkspace ws;
  const FrontierPlan p = planClosestFrontier(m, {5, 10}, ws);
  ASSERT_TRUE(p.search.found);
  ASSERT_EQ(p.smoothed.path.segments().size(), 1u);
  EXPECT_EQ(p.smoothed.arcs, 0);
  EXPECT_NEAR(p.smoothed.path.length(), 24 * 0.05, 1e-9);
  EXPECT_NEAR(p.smoothed.path.front().x, m.geometry().cellCenter({5, 10}).x, 1e-12);
  EXPECT_NEAR(p.smoothed.path.back().x, m.geometry().cellCenter({29, 10}).x, 1e-12);
  // The predicate is the search's C-space: walls and wall-adjacent rows are out.
  const CellPredicate t = plannerPredicate(m, true);
  EXPECT_TRUE(t({10, 10}));
  EXPECT_FALSE(t({10, 5}));
  EXPECT_FALSE(t({10, 4}));
  EXPECT_FALSE(t({-1, 10}));
}

TEST(ClosestFrontier, CrossesAThinUnknownSliverOnlyIfAllowed) {
  // An unknown column x = 15 across the corridor, as left between two beams. Square rule
  // B = 7 cells: the column is in no all-unknown 7 x 7 square, the far end x = 30 is.
  const KnowledgeMap m = corridorMap(false, 0.35, 15);
  const std::size_t sliver = m.geometry().index({15, 10});
  EXPECT_TRUE(m.isFrontier(sliver));
  EXPECT_FALSE(m.isValidFrontier(sliver));
  EXPECT_TRUE(isThinUnknown(m, sliver));
  EXPECT_FALSE(isThinUnknown(m, m.geometry().index({35, 10})));
  // A valid frontier is a goal, never a cell to cross, even where its block was swept.
  const std::size_t end = m.geometry().index({30, 10});
  ASSERT_TRUE(m.isValidFrontier(end));
  EXPECT_FALSE(isThinUnknown(m, end));
  EXPECT_FALSE(plannerTraversable(m, end, true));
  EXPECT_FALSE(isThinUnknown(m, m.geometry().index({10, 10})));  // known free
  DijkstraWorkspace ws;
  const FrontierSearchResult r = closestFrontier(m, {5, 10}, ws);
  ASSERT_TRUE(r.found);
  EXPECT_EQ(r.goal, (Cell{29, 10}));
  EXPECT_NEAR(r.distance_m, 24 * 0.05, 1e-9);
  EXPECT_NE(std::find(r.path.begin(), r.path.end(), Cell{15, 10}), r.path.end());
  FrontierSearchConfig strict;
  strict.cross_thin_unknown = false;
  const FrontierSearchResult s = closestFrontier(m, {5, 10}, ws, strict);
  EXPECT_FALSE(s.found);
  EXPECT_EQ(s.cells_settled, 8u * 15u);  // rows 6..13, columns 0..14: the sliver is a wall
}

// A 3 m room scanned once from its centre with the paper's scanner at 2 cm cells.
struct RoomScan {
  TruthMap truth;
  KnowledgeMap map;
};

RoomScan scanRoom(bool doorway) {
  const GridGeometry g = geom(300, 300, 0.02);
  TruthMap truth(g, CellState::Free);
  for (int i = 75; i <= 226; ++i) {
    for (int t = 0; t < 2; ++t) {
      truth.at({i, 75 + t}) = CellState::Occupied;
      truth.at({i, 225 + t}) = CellState::Occupied;
      truth.at({75 + t, i}) = CellState::Occupied;
      truth.at({225 + t, i}) = CellState::Occupied;
    }
  }
  if (doorway)  // 0.8 m gap in the right wall, y in [2.6, 3.4)
    for (int y = 130; y < 170; ++y)
      for (int t = 0; t < 2; ++t) truth.at({225 + t, y}) = CellState::Free;
  KnowledgeMap map(g, MappingConfig{});
  const RotatingScanner scanner(scannerPreset("vz400"));
  BeamTrace trace;
  for (int k = 0; k < scanner.beamsPerRevolution(); ++k)
    if (scanner.fire(k, truth, {3.0, 3.0, 0.0}, trace)) map.applyBeam(trace);
  return {std::move(truth), std::move(map)};
}

TEST(ClosestFrontier, ClosedRoomScannedOnceHasNoReachableFrontier) {
  const RoomScan s = scanRoom(false);
  DijkstraWorkspace ws;
  const FrontierSearchResult r = closestFrontier(s.map, s.map.geometry().toCell(3.0, 3.0), ws);
  EXPECT_FALSE(r.found) << "goal " << r.goal.x << "," << r.goal.y << " frontier " << r.frontier.x
                        << "," << r.frontier.y;
  EXPECT_GT(r.cells_settled, 1000u);
}

TEST(ClosestFrontier, RoomWithDoorwayLeadsOutThroughIt) {
  const RoomScan s = scanRoom(true);
  DijkstraWorkspace ws;
  const FrontierSearchResult r = closestFrontier(s.map, s.map.geometry().toCell(3.0, 3.0), ws);
  for (std::size_t i = 0; i < s.map.states().size(); ++i)
    if (s.map.isValidFrontier(i)) {
      ASSERT_FALSE(plannerTraversable(s.map, i, true)) << i;
    }
  ASSERT_TRUE(r.found);
  // The frontier lies outside the room (beyond the right wall), reached through the doorway.
  EXPECT_GT(r.frontier.x, 226);
  bool through_door = false;
  for (const Cell& c : r.path) {
    if (c.x == 225 || c.x == 226) through_door = through_door || (c.y >= 130 && c.y < 170);
    EXPECT_TRUE(plannerTraversable(s.map, s.map.geometry().index(c), true));
  }
  EXPECT_TRUE(through_door);
  EXPECT_GT(r.distance_m, 1.5);
}

}  // namespace
}  // namespace exsim

namespace exsim {
namespace {

// Bounded search (FrontierSearchConfig::bounded_search) against the paper's plain search on
// maps scanned from a few poses among random boxes: the same status and goal distance, and a
// legal path of that length, whatever the hint (none, too small, right, far too large).
TEST(BoundedSearch, SameGoalDistanceAsThePlainSearch) {
  std::mt19937_64 rng(777);
  auto uniform = [&rng](double lo, double hi) { return exsim_test::uniformIn(rng, lo, hi); };
  const RotatingScanner scanner(scannerPreset("vz400"));
  int compared = 0, found = 0, relocated = 0;
  for (int trial = 0; trial < 4; ++trial) {
    const GridGeometry g = geom(260, 260, 0.02);
    const TruthMap truth = exsim_test::walledRandomRectangles(rng, g, 14, 10, 240, 3, 40);
    MappingConfig mc;
    mc.robot_radius_m = 0.1 + 0.15 * trial;  // up to 0.55 m: relocations beyond two blocks
    mc.frontier.min_unknown_block_m = 0.2 + 0.05 * trial;
    mc.frontier.exact_unknown_square = trial != 3;
    KnowledgeMap map(g, mc);
    BeamTrace trace;
    for (int pose = 0; pose < 3; ++pose) {
      const Pose2 p{uniform(0.5, 4.7), uniform(0.5, 4.7), uniform(0.0, 6.28)};
      if (truth.at(g.toCell(p.x, p.y)) != CellState::Free) continue;
      for (int k = 0; k < scanner.beamsPerRevolution() / (pose + 1); ++k)
        if (scanner.fire(k, truth, p, trace)) map.applyBeam(trace);
    }
    DijkstraWorkspace ws;
    FrontierSearchConfig plain_cfg;
    plain_cfg.bounded_search = false;
    for (int q = 0; q < 120; ++q) {
      const Cell start{static_cast<int>(uniform(1, 259)), static_cast<int>(uniform(1, 259))};
      // Traversable starts, and known free ones outside the C-space (the search relocates them).
      if (map.state(g.index(start)) != CellState::Free) continue;
      const FrontierSearchResult plain = closestFrontier(map, start, ws, plain_cfg);
      relocated += plain.start_relocated ? 1 : 0;
      const double d_cells = plain.distance_m / g.resolution;
      const FrontierSearchHint hints[] = {{start, 0.0}, {start, d_cells}, {{1, 1}, 10.0 * d_cells}};
      for (int h = -1; h < 3; ++h) {
        const FrontierSearchResult r =
            closestFrontier(map, start, ws, FrontierSearchConfig{}, h < 0 ? nullptr : &hints[h]);
        ++compared;
        ASSERT_EQ(r.status, plain.status)
            << "trial " << trial << " start " << start.x << "," << start.y << " hint " << h;
        if (!plain.found) continue;
        ++found;
        EXPECT_DOUBLE_EQ(r.distance_m, plain.distance_m) << "trial " << trial << " hint " << h;
        EXPECT_NEAR(gridPathLengthCells(r.path) * g.resolution, r.distance_m, 1e-6);
        ASSERT_FALSE(r.path.empty());
        EXPECT_EQ(r.path.front(), r.start);
        EXPECT_EQ(r.start, plain.start);
        EXPECT_EQ(r.path.back(), r.goal);
        for (const Cell& c : r.path) EXPECT_TRUE(plannerTraversable(map, g.index(c), true));
        EXPECT_TRUE(map.isValidFrontier(g.index(r.frontier)));
        EXPECT_LE(std::max(std::abs(r.frontier.x - r.goal.x), std::abs(r.frontier.y - r.goal.y)),
                  1);
      }
    }
  }
  EXPECT_GT(compared, 200);
  EXPECT_GT(found, 100);
  EXPECT_GT(relocated, 20);
}

// Open known space with one unknown patch at its edge: the plain search fills a disc out to
// the patch; the bounded one little more than the way there.
TEST(BoundedSearch, SettlesFewerCellsForAFarFrontier) {
  MappingConfig mc;
  mc.robot_radius_m = 0.1;
  mc.frontier.min_unknown_block_m = 0.2;
  KnowledgeMap map(geom(200, 200, 0.05), mc);
  const GridGeometry& g = map.geometry();
  for (int y = 0; y < 200; ++y)
    for (int x = 0; x < 200; ++x)
      if (!(x >= 180 && y >= 90 && y < 110)) map.markFree(g.index({x, y}));
  DijkstraWorkspace ws;
  FrontierSearchConfig plain_cfg;
  plain_cfg.bounded_search = false;
  const Cell start{100, 100};
  const FrontierSearchResult plain = closestFrontier(map, start, ws, plain_cfg);
  const FrontierSearchResult bounded = closestFrontier(map, start, ws);
  ASSERT_TRUE(plain.found);
  ASSERT_TRUE(bounded.found);
  EXPECT_NEAR(plain.distance_m, 79 * 0.05, 1e-9);  // to x = 179, the cell before the patch
  EXPECT_DOUBLE_EQ(bounded.distance_m, plain.distance_m);
  EXPECT_GT(plain.cells_settled, 15000u);  // about the disc of radius 79 cells
  EXPECT_LT(bounded.cells_settled, plain.cells_settled / 2)
      << bounded.cells_settled << " vs " << plain.cells_settled;
}

}  // namespace
}  // namespace exsim

namespace exsim {
namespace {

// A small random knowledge map at 5 cm: known free rectangles in unknown space (their edges are
// the frontier), with known obstacles and cells left unknown (slivers) inside them.
KnowledgeMap randomKnowledgeMap(std::mt19937_64& rng, int w, int h) {
  MappingConfig mc;
  mc.robot_radius_m = 0.05 * static_cast<double>(1 + rng() % 2);
  mc.frontier.min_unknown_block_m = 0.05 * static_cast<double>(rng() % 8);
  mc.frontier.exact_unknown_square = rng() % 2 == 0;
  KnowledgeMap map(geom(w, h, 0.05), mc);
  const GridGeometry& g = map.geometry();
  const unsigned obstacle_percent = static_cast<unsigned>(rng() % 8);
  const unsigned sliver_percent = static_cast<unsigned>(rng() % 4);
  const int rects = 1 + static_cast<int>(rng() % 5);
  for (int r = 0; r < rects; ++r) {
    const int x0 = static_cast<int>(rng() % static_cast<unsigned>(w));
    const int y0 = static_cast<int>(rng() % static_cast<unsigned>(h));
    const int x1 = std::min(w - 1, x0 + static_cast<int>(rng() % static_cast<unsigned>(w)));
    const int y1 = std::min(h - 1, y0 + static_cast<int>(rng() % static_cast<unsigned>(h)));
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x) {
        const unsigned roll = static_cast<unsigned>(rng() % 100);
        if (roll < obstacle_percent)
          map.markOccupied(g.index({x, y}));
        else if (roll >= obstacle_percent + sliver_percent)
          map.markFree(g.index({x, y}));
      }
  }
  return map;
}

// The plain and the bounded search, alike otherwise, with the given thin-unknown rule.
struct SearchConfigs {
  FrontierSearchConfig plain, bounded;
};
SearchConfigs plainAndBounded(bool cross_thin_unknown) {
  SearchConfigs c;
  c.plain.bounded_search = false;
  c.plain.cross_thin_unknown = cross_thin_unknown;
  c.bounded = c.plain;
  c.bounded.bounded_search = true;
  return c;
}

// What a run of oracle checks saw.
struct OracleCounts {
  int searches = 0, found = 0, relocated = 0, pruned = 0;
};

// Random knowledge maps of 'min_side'..'max_side' cells a side, random frontier rules, goal
// masks and starts: closestFrontier(), plain and bounded (no hint, too small, right, far too
// large), against the oracle: the textbook Dijkstra with gridDijkstra()'s integer costs over
// the planner's C-space (plannerTraversable) with the view's goals (valid frontier cells,
// allowed ones only). The map view takes gridDijkstra()'s fast paths (openAround,
// neighbourMasks, beyondBound) that a GridMask never does.
void expectMatchesOracleOnRandomMaps(std::uint64_t seed, int trials, int min_side, int max_side,
                                     OracleCounts& counts) {
  std::mt19937_64 rng(seed);
  DijkstraWorkspace ws;
  const auto span = static_cast<unsigned>(max_side - min_side + 1);
  for (int trial = 0; trial < trials; ++trial) {
    const int w = min_side + static_cast<int>(rng() % span);
    const int h = min_side + static_cast<int>(rng() % span);
    const KnowledgeMap map = randomKnowledgeMap(rng, w, h);
    const GridGeometry& g = map.geometry();
    std::vector<std::uint8_t> allowed;
    if (rng() % 3 == 0) {
      allowed.resize(g.size());
      for (auto& a : allowed) a = rng() % 4 != 0 ? 1 : 0;
    }
    const std::uint8_t* allow = allowed.empty() ? nullptr : allowed.data();
    for (const bool cross : {true, false}) {
      const auto [plain_cfg, bounded_cfg] = plainAndBounded(cross);
      GridMask mask(w, h, false);
      KnowledgeMapView view(map, cross);
      view.allowed = allow;
      for (std::size_t i = 0; i < g.size(); ++i) {
        mask.traversable_cells[i] = plannerTraversable(map, i, cross) ? 1 : 0;
        mask.goal_cells[i] = view.goal(i) ? 1 : 0;
      }
      for (int s = 0; s < 4; ++s) {
        const Cell start{static_cast<int>(rng() % static_cast<unsigned>(w)),
                         static_cast<int>(rng() % static_cast<unsigned>(h))};
        const std::string where = "trial " + std::to_string(trial) + " cross " +
                                  std::to_string(cross) + " start " + std::to_string(start.x) +
                                  "," + std::to_string(start.y);
        const FrontierSearchResult plain =
            closestFrontier(map, start, ws, plain_cfg, nullptr, allow);
        ++counts.searches;
        counts.relocated += plain.start_relocated ? 1 : 0;
        double oracle_m = -1.0;  // the oracle's goal distance, < 0 if none
        if (plain.status != FrontierSearchStatus::NoTraversableStart) {
          ASSERT_TRUE(mask.traversable(mask.index(plain.start))) << where;
          const ReferenceScaledDijkstraResult oracle = referenceScaledDijkstra(mask, plain.start);
          std::uint64_t best = kUnreachedDistance;
          for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x) {
              const std::uint64_t d = oracle.scaled_distance[mask.index({x, y})];
              if (d == kUnreachedDistance) continue;
              for (const GridDirection& dir : kGridDirections) {
                const Cell n{x + dir.dx, y + dir.dy};
                if (mask.contains(n) && mask.goal(mask.index(n))) best = std::min(best, d);
              }
            }
          if (best != kUnreachedDistance)
            oracle_m = static_cast<double>(best) / kStepCostPerCell * g.resolution;
        }
        ASSERT_EQ(plain.found, oracle_m >= 0.0) << where;
        if (plain.found) {
          ++counts.found;
          EXPECT_EQ(plain.distance_m, oracle_m) << where;
        }
        const double d_cells = plain.found ? plain.distance_m / g.resolution : 0.0;
        const FrontierSearchHint hints[] = {
            {start, 0.0}, {start, d_cells}, {{0, 0}, 10.0 * d_cells + 50.0}};
        for (int k = -1; k < 3; ++k) {
          const FrontierSearchResult r =
              closestFrontier(map, start, ws, bounded_cfg, k < 0 ? nullptr : &hints[k], allow);
          ASSERT_EQ(r.status, plain.status) << where << " hint " << k;
          counts.pruned += r.cells_settled < plain.cells_settled ? 1 : 0;
          EXPECT_EQ(r.start, plain.start) << where << " hint " << k;
          if (!r.found) continue;
          EXPECT_EQ(r.distance_m, plain.distance_m) << where << " hint " << k;
          ASSERT_FALSE(r.path.empty()) << where;
          EXPECT_EQ(r.path.front(), r.start) << where;
          EXPECT_EQ(r.path.back(), r.goal) << where;
          for (const Cell& c : r.path) EXPECT_TRUE(mask.traversable(mask.index(c))) << where;
          EXPECT_NEAR(gridPathLengthCells(r.path) * g.resolution, r.distance_m, 1e-6) << where;
          EXPECT_TRUE(mask.goal(mask.index(r.frontier))) << where;
          EXPECT_LE(std::max(std::abs(r.frontier.x - r.goal.x), std::abs(r.frontier.y - r.goal.y)),
                    1)
              << where;
        }
      }
    }
  }
}

TEST(BoundedSearchProperty, MatchesTheOracleOnSmallRandomKnowledgeMaps) {
  OracleCounts n;
  expectMatchesOracleOnRandomMaps(4242, 200, 5, 80, n);
  EXPECT_GT(n.found, 300);
  EXPECT_GT(n.searches - n.found, 100);
  EXPECT_GT(n.relocated, 20);
}

// Maps of many blocks, where the bound ladder rules cells out.
TEST(BoundedSearchProperty, MatchesTheOracleOnLargerRandomKnowledgeMaps) {
  OracleCounts n;
  expectMatchesOracleOnRandomMaps(4343, 100, 100, 250, n);
  EXPECT_GT(n.found, 150);
  EXPECT_GT(n.pruned, 100);  // bounded searches that settled fewer cells than the plain one
}

}  // namespace
}  // namespace exsim

namespace exsim {
namespace {

// The oracle's view of one search: the textbook Dijkstra with gridDijkstra()'s integer costs
// from 'start' over the planner's C-space (plannerTraversable) with the view's goals (valid
// frontier cells, allowed ones only), and the cells the goal may be: those next to a goal at
// the least distance.
struct OracleGoals {
  GridMask mask{1, 1};
  ReferenceScaledDijkstraResult field;
  std::uint64_t best = kUnreachedDistance;  // the goal distance, kUnreachedDistance if none
  std::vector<std::uint32_t> ties;          // the cells next to a goal at distance 'best'
  bool bordersGoal(Cell c) const {
    for (const GridDirection& dir : kGridDirections) {
      const Cell n{c.x + dir.dx, c.y + dir.dy};
      if (mask.contains(n) && mask.goal(mask.index(n))) return true;
    }
    return false;
  }
};

OracleGoals oracleGoals(const KnowledgeMap& map, bool cross, const std::uint8_t* allowed,
                        Cell start) {
  const GridGeometry& g = map.geometry();
  OracleGoals o;
  o.mask = GridMask(g.width, g.height, false);
  KnowledgeMapView view(map, cross);
  view.allowed = allowed;
  for (std::size_t i = 0; i < g.size(); ++i) {
    o.mask.traversable_cells[i] = plannerTraversable(map, i, cross) ? 1 : 0;
    o.mask.goal_cells[i] = view.goal(i) ? 1 : 0;
  }
  o.field = referenceScaledDijkstra(o.mask, start);
  for (int y = 0; y < g.height; ++y)
    for (int x = 0; x < g.width; ++x) {
      const std::uint64_t d = o.field.scaled_distance[o.mask.index({x, y})];
      if (d == kUnreachedDistance || d > o.best || !o.bordersGoal({x, y})) continue;
      if (d < o.best) o.ties.clear();
      o.best = d;
      o.ties.push_back(static_cast<std::uint32_t>(o.mask.index({x, y})));
    }
  return o;
}

// 'r' (its distance field still in 'ws') against the oracle: found iff the oracle reaches a
// goal, the same goal distance, a goal among the equally close ones by the documented tie
// rule (the first popped cell next to a goal: no other cell the search settled borders one;
// the frontier cell the first goal neighbour in kGridDirections order), a legal path of that
// length.
void expectOracleGoal(const OracleGoals& o, const FrontierSearchResult& r,
                      const DijkstraWorkspace& ws, double resolution, const std::string& where) {
  ASSERT_EQ(r.found, o.best != kUnreachedDistance) << where;
  if (!r.found) return;
  const std::size_t goal = o.mask.index(r.goal);
  EXPECT_EQ(r.distance_m, static_cast<double>(o.best) / kStepCostPerCell * resolution) << where;
  EXPECT_EQ(ws.scaledDistance(goal), o.best) << where;
  EXPECT_NE(std::find(o.ties.begin(), o.ties.end(), goal), o.ties.end())
      << where << " goal " << r.goal.x << "," << r.goal.y;
  Cell first_frontier{-1, -1};
  for (const GridDirection& dir : kGridDirections) {
    const Cell n{r.goal.x + dir.dx, r.goal.y + dir.dy};
    if (o.mask.contains(n) && o.mask.goal(o.mask.index(n))) {
      first_frontier = n;
      break;
    }
  }
  EXPECT_EQ(r.frontier, first_frontier) << where;
  for (std::uint32_t i = 0; i < ws.size(); ++i) {
    if (i == goal || !ws.settled(i)) continue;
    const Cell c{static_cast<int>(i % static_cast<std::uint32_t>(o.mask.w)),
                 static_cast<int>(i / static_cast<std::uint32_t>(o.mask.w))};
    ASSERT_FALSE(o.bordersGoal(c)) << where << " settled " << c.x << "," << c.y;
  }
  ASSERT_FALSE(r.path.empty()) << where;
  EXPECT_EQ(r.path.front(), r.start) << where;
  EXPECT_EQ(r.path.back(), r.goal) << where;
  for (const Cell& c : r.path) ASSERT_TRUE(o.mask.traversable(o.mask.index(c))) << where;
  EXPECT_NEAR(gridPathLengthCells(r.path) * resolution, r.distance_m, 1e-6) << where;
}

// Knowledge maps as exploration makes them: among random boxes, a full scan, then the robot
// moves to the goal and scans again, until no frontier is left. At every stop: the plain
// search, the bounded one with the simulation's hint (the last search's start and distance)
// and without, across thin unknown and on known free space only, against the oracle.
TEST(BoundedSearchProperty, MatchesTheOracleMidExploration) {
  const RotatingScanner scanner(scannerPreset("vz400"));
  int stops = 0, found = 0, tied = 0, pruned = 0, differ = 0;
  for (std::uint64_t seed = 1; seed <= 8; ++seed) {
    std::mt19937_64 rng(900 + seed);
    auto uniform = [&rng](double lo, double hi) { return exsim_test::uniformIn(rng, lo, hi); };
    const GridGeometry g = geom(240, 240, 0.02);
    const TruthMap truth = exsim_test::walledRandomRectangles(rng, g, 12, 10, 220, 3, 40);
    MappingConfig mc;
    mc.robot_radius_m = 0.08 + 0.04 * static_cast<double>(seed % 4);
    mc.frontier.min_unknown_block_m = 0.1 + 0.05 * static_cast<double>(seed % 3);
    mc.frontier.exact_unknown_square = seed % 4 != 0;
    KnowledgeMap map(g, mc);
    // Every other map restricts the goals to an exploration area (two thirds of the width).
    std::vector<std::uint8_t> area;
    if (seed % 2 == 0) {
      area.assign(g.size(), 0);
      for (int y = 0; y < g.height; ++y)
        for (int x = 0; x < 2 * g.width / 3; ++x) area[g.index({x, y})] = 1;
    }
    const std::uint8_t* allowed = area.empty() ? nullptr : area.data();
    Pose2 pose;
    do {
      pose = {uniform(0.3, 4.5), uniform(0.3, 4.5), uniform(0.0, 6.28)};
    } while (truth.at(g.toCell(pose.x, pose.y)) != CellState::Free);
    DijkstraWorkspace ws;
    FrontierSearchHint last[2];
    bool has_last[2] = {false, false};
    BeamTrace trace;
    for (int step = 0; step < 30; ++step) {
      for (int k = 0; k < scanner.beamsPerRevolution(); ++k)
        if (scanner.fire(k, truth, pose, trace)) map.applyBeam(trace);
      const Cell robot = g.toCell(pose.x, pose.y);
      Cell next{-1, -1};
      for (const bool cross : {true, false}) {
        const auto [plain_cfg, bounded_cfg] = plainAndBounded(cross);
        const std::string where = "seed " + std::to_string(seed) + " step " + std::to_string(step) +
                                  " cross " + std::to_string(cross);
        const FrontierSearchResult plain =
            closestFrontier(map, robot, ws, plain_cfg, nullptr, allowed);
        ++stops;
        if (plain.status == FrontierSearchStatus::NoTraversableStart ||
            plain.status == FrontierSearchStatus::StartOutsideMap)
          continue;
        const OracleGoals o = oracleGoals(map, cross, allowed, plain.start);
        expectOracleGoal(o, plain, ws, g.resolution, where + " plain");
        found += plain.found ? 1 : 0;
        tied += o.ties.size() > 1 ? 1 : 0;
        const bool hinted = has_last[cross];
        const FrontierSearchHint* const hints[] = {hinted ? &last[cross] : nullptr, nullptr};
        for (const FrontierSearchHint* hint : hints) {
          const FrontierSearchResult r =
              closestFrontier(map, robot, ws, bounded_cfg, hint, allowed);
          EXPECT_EQ(r.status, plain.status) << where;
          EXPECT_EQ(r.start, plain.start) << where;
          expectOracleGoal(o, r, ws, g.resolution,
                           where + (hint != nullptr ? " bounded, hinted" : " bounded"));
          pruned += r.cells_settled < plain.cells_settled ? 1 : 0;
          differ += r.found && r.goal != plain.goal ? 1 : 0;
          if (hint == nullptr) break;  // no hint yet: one bounded search
        }
        if (!plain.found) continue;
        last[cross] = {plain.start, plain.distance_m / g.resolution};
        has_last[cross] = true;
        if (cross) next = plain.goal;
      }
      if (next.x < 0) break;  // explored (as far as the planner reaches)
      const Vec2 c = g.cellCenter(next);
      pose = {c.x, c.y, uniform(0.0, 6.28)};
    }
  }
  // 178 stops, 151 goals, 5 ties, 148 pruned searches when written.
  EXPECT_GT(stops, 120);
  EXPECT_GT(found, 100);
  EXPECT_GT(tied, 2);     // stops where several cells are equally close
  EXPECT_GT(pruned, 80);  // bounded searches that settled fewer cells than the plain one
  RecordProperty("goals_differing_from_the_plain_search", differ);
}

}  // namespace
}  // namespace exsim
