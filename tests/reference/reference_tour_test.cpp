#include "reference/reference_tour.h"

#include <gtest/gtest.h>

#include <cmath>

#include "sim/reachable.h"

#include "support/walled_rectangles.h"

namespace exsim {
namespace {

SimConfig rangeConfig(double range_m) {
  SimConfig c;
  c.scanner.max_range_m = range_m;
  return c;
}

// Every cell brute force finds observable is seen by some viewpoint of the tour: by one of
// its scans (what the tour's covers count) or a line of sight from it (the witnesses').
void expectEveryObservableCellSeen(const TruthMap& t, const ReferenceTour& tour, const SimConfig& c,
                                   Cell start) {
  const GridGeometry& g = t.geometry();
  const double range = c.scanner.max_range_m / g.resolution;
  const ReachableObservable exact =
      bruteForceReachableObservable(t, start, c.mapping().robot_radius_m, c.scanner.max_range_m);
  std::vector<std::uint8_t> seen;
  for (const Vec2& v : tour.viewpoints) markScanVisible(t, g.toCell(v), range, seen);
  std::size_t missing = 0, observable = 0, found_exact = 0;
  const auto fast =
      computeReachableObservable(t, start, c.mapping().robot_radius_m, c.scanner.max_range_m);
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (!exact.observable[i]) continue;
    ++observable;
    bool ok = seen[i] != 0;
    for (std::size_t k = 0; !ok && k < tour.viewpoints.size(); ++k)
      ok = lineOfSight(t, g.toCell(tour.viewpoints[k]), g.cellAt(i), range);
    // The tour covers what the fast computation found; a cell only brute force finds may be
    // missed (within that computation's measured error).
    if (!ok && fast.observable[i]) ++missing;
    found_exact += ok;
  }
  EXPECT_EQ(missing, 0u);
  // Within the reachable computation's error against brute force (tests/sim/reachable_test).
  EXPECT_GE(static_cast<double>(found_exact), 0.98 * static_cast<double>(observable));
}

// A straight corridor 20 m long, scanner range 5 m, start 1 m from one end: the far end is
// seen only from within 5 m of it, so any tour drives >= 20 - 5 - 1 - (half width) and one
// to about x = 15 suffices: the optimum is known by construction.
TEST(ReferenceTour, StraightCorridorIsWithinAStatedFactorOfTheOptimum) {
  const double res = 0.05;
  const TruthMap t = exsim_test::walledRoom(402, 26, res);  // 20 m x 1.2 m inside
  const SimConfig c = rangeConfig(5.0);
  const Pose2 start{1.0, 0.65, 0.0};
  auto w = World::prepare("corridor", "test", t);
  const ReferenceTour tour = computeReferenceTour(*w, c, start);
  EXPECT_DOUBLE_EQ(tour.work_resolution_m, res);
  EXPECT_EQ(tour.target_stride, 1);
  EXPECT_EQ(tour.unseen_targets, 0u);
  const double lower = (20.05 - 0.05) - 5.0 - 1.0 - 0.6;  // the far corner within range
  EXPECT_GE(tour.tour_length_m, lower);
  EXPECT_LE(tour.tour_length_m, 1.25 * (20.0 - 5.0 - 1.0 + 0.5));
  ASSERT_TRUE(tour.ilp_viewpoints.has_value());
  EXPECT_LE(*tour.ilp_viewpoints, tour.greedy_viewpoints);
  EXPECT_NEAR(tour.tour_time_s,
              tour.tour_length_m / c.robot.cruise_speed_mps +
                  5.0 * static_cast<double>(tour.viewpoints.size()),
              1e-9);
  EXPECT_EQ(tour.viewpoints.front(),
            (Vec2{t.geometry().cellCenter(t.geometry().toCell(1.0, 0.65))}));
  expectEveryObservableCellSeen(t, tour, c, t.geometry().toCell(start.x, start.y));
}

// An L-shaped corridor: 10 m along x, then 10 m up; range 4 m; start at the far end of the
// first leg. The end of the second leg needs a viewpoint within 4 m of it: the path goes
// round the corner, >= (10 - 1 - 0.6) + (10 - 4 - 0.6) by the corridor's geometry.
TEST(ReferenceTour, LShapedCorridorSeesEverythingAndRoundsTheCorner) {
  const double res = 0.05;
  TruthMap t(GridGeometry{res, 0, 0, 230, 230}, CellState::Occupied);
  exsim_test::occupyBox(t, 0, 0, 229, 229);
  for (int y = 1; y <= 24; ++y)
    for (int x = 1; x <= 224; ++x) t.at({x, y}) = CellState::Free;  // leg 1: y in (0.05, 1.25)
  for (int y = 1; y <= 224; ++y)
    for (int x = 201; x <= 224; ++x) t.at({x, y}) = CellState::Free;  // leg 2: x in (10.05, 11.25)
  const SimConfig c = rangeConfig(4.0);
  const Pose2 start{1.0, 0.65, 0.0};
  auto w = World::prepare("L", "test", t);
  const ReferenceTour tour = computeReferenceTour(*w, c, start);
  const double lower = (10.65 - 1.0) + (11.2 - 4.0 - 0.65) - 1.2;
  EXPECT_GE(tour.tour_length_m, lower);
  EXPECT_LE(tour.tour_length_m, 1.3 * (9.65 + 7.0));
  if (tour.ilp_viewpoints) {
    EXPECT_LE(*tour.ilp_viewpoints, tour.greedy_viewpoints);
  }
  expectEveryObservableCellSeen(t, tour, c, t.geometry().toCell(start.x, start.y));
}

// A cluttered room: every observable cell seen, the ILP never worse than greedy, and the same
// result with one thread as with three (deterministic).
TEST(ReferenceTour, ClutteredRoomIsCoveredAndDeterministic) {
  TruthMap t = exsim_test::walledRoom(120, 90, 0.05);
  exsim_test::occupyBox(t, 30, 20, 40, 30);
  exsim_test::occupyBox(t, 70, 50, 75, 80);
  exsim_test::occupyBox(t, 55, 1, 56, 45);  // a half wall
  const SimConfig c = rangeConfig(30.0);
  auto w = World::prepare("room", "test", t);
  const Pose2 start{1.0, 1.0, 0.3};
  ReferenceOptions one_thread, three_threads;
  one_thread.threads = 1;
  three_threads.threads = 3;
  const ReferenceTour a = computeReferenceTour(*w, c, start, one_thread);
  const ReferenceTour b = computeReferenceTour(*w, c, start, three_threads);
  // The same with any number of threads for the visibility.
  EXPECT_EQ(a.viewpoints, b.viewpoints);
  EXPECT_EQ(a.tour_length_m, b.tour_length_m);
  EXPECT_EQ(a.candidates, b.candidates);
  ASSERT_TRUE(a.ilp_viewpoints.has_value());
  EXPECT_LE(*a.ilp_viewpoints, a.greedy_viewpoints);
  EXPECT_GE(a.viewpoints.size(), 2u);  // the half wall hides one side from the start
  // A trivial lower bound: the tour reaches its farthest viewpoint.
  double farthest = 0.0;
  for (const Vec2& v : a.viewpoints)
    farthest = std::max(farthest, std::hypot(v.x - 1.0, v.y - 1.0));
  EXPECT_GE(a.tour_length_m, farthest - 0.1);
  expectEveryObservableCellSeen(t, a, c, t.geometry().toCell(start.x, start.y));
}

TEST(ReferenceTour, StartInAWallIsAnError) {
  TruthMap t = exsim_test::walledRoom(40, 40, 0.05);
  auto w = World::prepare("room", "test", t);
  EXPECT_THROW(computeReferenceTour(*w, SimConfig{}, {0.01, 0.01, 0.0}), std::exception);
}

}  // namespace
}  // namespace exsim
