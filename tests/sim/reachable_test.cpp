#include "sim/reachable.h"

#include <gtest/gtest.h>

#include <random>

#include "experiment/single_run.h"
#include "sim/world.h"

#include "support/walled_rectangles.h"

namespace exsim {
namespace {

// Two rooms: the left one 'left_w' cells wide, a wall at x = left_w with a door of 'door'
// cells in its middle.
TruthMap twoRooms(int left_w, int right_w, int h, int door, double res) {
  TruthMap t = exsim_test::walledRoom(left_w + right_w + 1, h, res);
  exsim_test::occupyBox(t, left_w, 0, left_w, h - 1);
  for (int y = h / 2 - door / 2; y < h / 2 - door / 2 + door; ++y)
    t.at({left_w, y}) = CellState::Free;
  return t;
}

struct Compared {
  std::size_t fast = 0, brute = 0, extra = 0;
};

Compared compare(const TruthMap& t, Cell start, double radius, double range) {
  const auto fast = computeReachableObservable(t, start, radius, range);
  const auto brute = bruteForceReachableObservable(t, start, radius, range);
  Compared c;
  EXPECT_EQ(fast.reachable, brute.reachable);
  for (std::size_t i = 0; i < t.size(); ++i) {
    c.fast += fast.observable[i];
    c.brute += brute.observable[i];
    c.extra += fast.observable[i] && !brute.observable[i];
    // Every marked cell has a witness of R that sees it.
    if (fast.observable[i]) {
      EXPECT_TRUE(fast.reachable[fast.witness[i]]);
      EXPECT_TRUE(lineOfSight(t, t.geometry().cellAt(fast.witness[i]), t.geometry().cellAt(i),
                              range / t.geometry().resolution));
    }
  }
  return c;
}

TEST(Reachable, EmptyRoomSeesEveryFreeCell) {
  const TruthMap t = exsim_test::walledRoom(60, 40, 0.05);
  const auto r = computeReachableObservable(t, {30, 20}, 0.4, 30.0);
  std::size_t free = 0;
  for (std::size_t i = 0; i < t.size(); ++i) free += t[i] == CellState::Free;
  EXPECT_EQ(r.observable_cells, free);
  EXPECT_LT(r.reachable_cells, free / 2);  // the band along the walls is not reachable
  EXPECT_DOUBLE_EQ(r.observable_area_m2, static_cast<double>(free) * 0.05 * 0.05);
}

// The sampling's error against brute force on cluttered rooms: sound (nothing extra) and
// within 2 % of the exact count per map, 1 % in all; the measured misses are printed.
TEST(Reachable, MatchesBruteForceOnClutteredRooms) {
  std::mt19937_64 rng(11);
  std::size_t total_brute = 0, total_fast = 0;
  for (int trial = 0; trial < 6; ++trial) {
    TruthMap t = exsim_test::walledRoom(70, 50, 0.05);
    exsim_test::occupyRandomBoxes(t, rng, 9, 5, 3);
    const auto w = World::prepare("t", "test", t);
    const auto starts = startCandidates(*w, 0.45);
    ASSERT_FALSE(starts.empty());
    const Cell start = t.geometry().cellAt(starts[starts.size() / 2]);
    const double range = trial % 2 ? 30.0 : 1.5;  // range-limited and not
    const Compared c = compare(t, start, 0.40, range);
    EXPECT_EQ(c.extra, 0u);
    EXPECT_GE(static_cast<double>(c.fast), 0.98 * static_cast<double>(c.brute)) << trial;
    total_brute += c.brute;
    total_fast += c.fast;
  }
  std::printf("reachable observable: %zu of %zu cells found (%.3f %% missed)\n", total_fast,
              total_brute, 100.0 * (1.0 - double(total_fast) / double(total_brute)));
  EXPECT_GE(static_cast<double>(total_fast), 0.99 * static_cast<double>(total_brute));
}

// A door narrower than the robot: the far room is not reachable, only what the door shows of
// it is observable, so the reachable area is much smaller than the free component.
TEST(Reachable, NarrowDoorLeavesTheFarRoomMostlyUnseen) {
  TruthMap t = twoRooms(40, 80, 50, 8, 0.05);  // door 0.4 m, robot 0.8 m wide
  exsim_test::occupyBox(t, 50, 8, 50, 41);     // a screen 0.5 m behind the door
  const Compared c = compare(t, {20, 25}, 0.40, 30.0);
  EXPECT_EQ(c.extra, 0u);
  EXPECT_GE(static_cast<double>(c.fast), 0.98 * static_cast<double>(c.brute));
  const auto r = computeReachableObservable(t, {20, 25}, 0.40, 30.0);
  std::size_t free = 0, seen_far = 0;
  for (std::size_t i = 0; i < t.size(); ++i) {
    free += t[i] == CellState::Free;
    if (t.geometry().cellAt(i).x > 40) seen_far += r.observable[i];
  }
  EXPECT_LT(static_cast<double>(r.observable_cells),
            kSmallReachableShare * static_cast<double>(free));
  EXPECT_GT(seen_far, 100u);  // the cone through the door is seen
  // A door the robot fits through: everything is seen.
  const TruthMap wide = twoRooms(40, 80, 50, 22, 0.05);
  const auto rw = computeReachableObservable(wide, {20, 25}, 0.40, 30.0);
  std::size_t wide_free = 0;
  for (std::size_t i = 0; i < wide.size(); ++i) wide_free += wide[i] == CellState::Free;
  EXPECT_EQ(rw.observable_cells, wide_free);
}

// The world's clearance (the border counts as a site there) gives the same R as the distance
// transform of the rule (where it does not), also on a map whose border is free.
TEST(Reachable, ClearanceShortcutGivesTheSameComponent) {
  std::mt19937_64 rng(5);
  TruthMap t(GridGeometry{0.05, 0, 0, 64, 48}, CellState::Free);
  exsim_test::occupyRandomBoxes(t, rng, 12, 4);
  const auto w = World::prepare("t", "test", t);
  for (const Cell s : {Cell{32, 24}, Cell{2, 2}, Cell{60, 40}}) {
    const auto a = computeReachableObservable(t, s, 0.3, 30.0, &w->clearance);
    const auto b = computeReachableObservable(t, s, 0.3, 30.0);
    EXPECT_EQ(a.reachable, b.reachable);
    EXPECT_EQ(a.observable, b.observable);
  }
  // At 1 cm the clearances are large (the robot is 30 cells): the clearance's quick accept of
  // a line of sight decides most cells, and must decide them as the line test does.
  for (int trial = 0; trial < 3; ++trial) {
    TruthMap f(GridGeometry{0.01, 0, 0, 320, 240}, CellState::Free);
    exsim_test::occupyRandomBoxes(f, rng, 14, 30);
    const auto fw = World::prepare("f", "test", f);
    const auto starts = startCandidates(*fw, 0.3);
    ASSERT_FALSE(starts.empty());
    const Cell s = f.geometry().cellAt(starts[starts.size() / 3]);
    const double range = trial == 0 ? 1.0 : 30.0;
    const auto a = computeReachableObservable(f, s, 0.3, range, &fw->clearance);
    const auto b = computeReachableObservable(f, s, 0.3, range);
    EXPECT_EQ(a.reachable, b.reachable) << trial;
    EXPECT_EQ(a.observable, b.observable) << trial;
    EXPECT_GT(a.observable_cells, a.reachable_cells) << trial;
  }
}

TEST(Reachable, StartOffCSpaceGrowsFromTheNearestCSpaceCell) {
  const TruthMap t = exsim_test::walledRoom(60, 40, 0.05);
  const auto r = computeReachableObservable(t, {2, 2}, 0.4, 30.0);
  EXPECT_GT(r.reachable_cells, 0u);
}

TEST(Reachable, WorldCachesPerComponent) {
  const auto w = World::prepare("t", "test", twoRooms(40, 40, 50, 30, 0.05));
  const auto a = w->cachedReachable({20, 25}, 0.4, 30.0);
  const auto b = w->cachedReachable({60, 25}, 0.4, 30.0);
  EXPECT_EQ(a.get(), b.get());  // one component through the wide door
  const auto c = w->cachedReachable({20, 25}, 0.4, 10.0);
  EXPECT_NE(a.get(), c.get());
}

TEST(Reachable, WitnessesAreLeftOutOnlyWhenNotAskedFor) {
  const auto w = World::prepare("t", "test", twoRooms(40, 40, 50, 30, 0.05));
  const auto a = w->cachedReachable({20, 25}, 0.4, 30.0);
  EXPECT_TRUE(a->witness.empty());  // a run's entry: no witnesses
  const auto b = w->cachedReachable({20, 25}, 0.4, 30.0, /*with_witness=*/true);
  ASSERT_EQ(b->witness.size(), w->truth.size());
  EXPECT_EQ(a->reachable, b->reachable);
  EXPECT_EQ(a->observable, b->observable);
  EXPECT_EQ(w->cachedReachable({60, 25}, 0.4, 30.0).get(), b.get());  // replaced the entry
  const auto full = computeReachableObservable(w->truth, {20, 25}, 0.4, 30.0, &w->clearance);
  EXPECT_EQ(full.witness, b->witness);
}

// T50/T90/T99 are met in order, never before the coverage reaches them, and are null when the
// run ends first.
TEST(Reachable, CoverageLevelsAreMonotoneAndNullWhenNeverReached) {
  auto world = World::prepare("rooms", "test", twoRooms(80, 80, 60, 30, 0.05));
  SimConfig config;
  const Pose2 start{2.0, 1.5, 0.0};
  RunResult r = runExploration(world, config, "ssrg", start);
  const RunMetrics& m = r.metrics;
  EXPECT_GT(m.reachable_area_m2, 0.0);
  EXPECT_GT(m.coverage_reachable, m.coverage - 1e-12);
  double last_t = 0.0, last_p = 0.0;
  for (std::size_t k = 0; k < kCoverageLevels.size(); ++k) {
    if (m.coverage_reachable < kCoverageLevels[k]) {
      EXPECT_FALSE(m.t_coverage_s[k].has_value()) << k;
      continue;
    }
    ASSERT_TRUE(m.t_coverage_s[k].has_value()) << k;
    ASSERT_TRUE(m.path_coverage_m[k].has_value()) << k;
    EXPECT_GE(*m.t_coverage_s[k], last_t);
    EXPECT_GE(*m.path_coverage_m[k], last_p);
    EXPECT_LE(*m.t_coverage_s[k], m.exploration_time_s + 1e-9);
    last_t = *m.t_coverage_s[k];
    last_p = *m.path_coverage_m[k];
    // The timeline agrees: no sample before the level's time has reached it.
    for (const TimelineSample& s : r.timeline) {
      if (s.t < last_t - 1e-9) {
        EXPECT_LT(s.coverage_reachable, kCoverageLevels[k]);
      }
    }
  }
  EXPECT_TRUE(m.t_coverage_s[0].has_value());
  // Cut short by the time limit, within the first scan: no level is met.
  SimConfig short_config;
  short_config.limits.time_limit_s = 0.5;
  const RunResult cut = runExploration(world, short_config, "ssrg", start);
  for (std::size_t k = 0; k < kCoverageLevels.size(); ++k) {
    EXPECT_FALSE(cut.metrics.t_coverage_s[k].has_value());
    EXPECT_FALSE(cut.metrics.path_coverage_m[k].has_value());
  }
}

// At the robot's scale: a block counts from its first known cell on, so the swept reachable
// coverage is never below the cell coverage, meets each level no later, and a complete run at
// 2 cm meets T99 swept even where the cells between 1 degree beams keep the cell count lower.
TEST(Reachable, SweptCoverageLevelsComeNoLaterAndACompleteRunMeetsThemAll) {
  auto world = World::prepare("rooms", "test", twoRooms(400, 400, 300, 150, 0.02));
  SimConfig config;
  const RunResult r = runExploration(world, config, "cr", {2.0, 1.5, 0.0});
  ASSERT_EQ(r.status, RunStatus::Complete);
  const RunMetrics& m = r.metrics;
  EXPECT_GE(m.swept_coverage_reachable, m.coverage_reachable - 1e-12);
  EXPECT_GT(m.swept_coverage_reachable, 0.99);
  EXPECT_LE(m.swept_coverage_reachable, 1.0);
  double last = 0.0;
  for (std::size_t k = 0; k < kCoverageLevels.size(); ++k) {
    ASSERT_TRUE(m.swept_t_coverage_s[k].has_value()) << k;
    ASSERT_TRUE(m.swept_path_coverage_m[k].has_value()) << k;
    EXPECT_GE(*m.swept_t_coverage_s[k], last);
    last = *m.swept_t_coverage_s[k];
    EXPECT_LE(last, m.exploration_time_s + 1e-9);
    if (m.t_coverage_s[k]) {
      EXPECT_LE(*m.swept_t_coverage_s[k], *m.t_coverage_s[k] + 1e-9) << k;
    }
  }
}

}  // namespace
}  // namespace exsim
