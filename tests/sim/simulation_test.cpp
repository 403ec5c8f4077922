// End-to-end runs of every registered strategy on small bundled maps (issue 5's contract).
#include "sim/simulation.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <set>

#include "experiment/run_output.h"
#include "experiment/single_run.h"
#include "grid/error.h"
#include "robot/contact.h"
#include "strategy/operator_strategy.h"
#include "support/walled_rectangles.h"

namespace exsim {
namespace {

// Sanitizer builds run ~10x slower: they explore the same maps at a coarser resolution.
#ifdef EXSIM_SANITIZED
constexpr double kTestResolution = 0.04;
#else
constexpr double kTestResolution = 0.0;  // the map's own (1 cm for generated indoor maps)
#endif

std::shared_ptr<const World> world(const std::string& name) {
  static std::map<std::string, std::shared_ptr<const World>> cache;
  auto& w = cache[name];
  if (!w) {
    MapOptions o;
    o.resolution_m = kTestResolution;
    w = loadWorld(name, o);
  }
  return w;
}

struct Case {
  std::string map;
  std::string strategy;
  std::uint64_t seed;
};

std::string caseName(const testing::TestParamInfo<Case>& info) {
  std::string n =
      info.param.map + "_" + info.param.strategy + "_" + std::to_string(info.param.seed);
  for (char& c : n) {
    if (c == '-') c = '_';
  }
  return n;
}

class StrategyRuns : public testing::TestWithParam<Case> {};

TEST_P(StrategyRuns, ExploresCompletelyWithoutContactWithinWheelBounds) {
  const Case& c = GetParam();
  SimConfig config;
  auto w = world(c.map);
  const Pose2 start = startForSeed(*w, config, c.seed);
  Simulation sim(w, config, makeStrategy(c.strategy, config), start);
  double max_wheel = 0;
  while (sim.step()) {
  }
  const RunResult r = sim.result();
  for (const auto& s : r.trajectory)
    max_wheel = std::max({max_wheel, std::abs(s.v_left), std::abs(s.v_right)});
  EXPECT_EQ(r.status, RunStatus::Complete);
  // The motion guard holds the robot before its body enters space the scanner has not seen,
  // so it never touches what it could not know about (SPEC 6: no contacts).
  EXPECT_EQ(r.metrics.contacts, 0);
  // Cell coverage stays below 1 by design (slivers between 1 degree beams stay unknown);
  // swept coverage counts what the sensor swept at the valid-frontier rule's scale.
  EXPECT_GE(r.metrics.swept_coverage, 0.95);
  EXPECT_GT(r.metrics.coverage, 0.4);
  EXPECT_LE(max_wheel, config.robot.max_wheel_speed_mps + 1e-12);
  EXPECT_GT(r.metrics.path_length_m, 0.5);
  // The time in the three modes adds up to the exploration time.
  EXPECT_NEAR(r.metrics.time_stopped_s + r.metrics.time_driving_s + r.metrics.time_turning_s,
              r.metrics.exploration_time_s, 1e-6);
  // Stopping strategies stop at every goal they reach (or are held just short of by unseen
  // space); the others never stop after the initial scan.
  int stops = 0, scans = 0, reached = 0, held_stops = 0;
  for (std::size_t i = 0; i < r.events.size(); ++i) {
    const RunEvent& e = r.events[i];
    stops += e.kind == "stop";
    scans += e.kind == "scan_start";
    if (e.kind == "goal_reached") ++reached;
    // A stop happens only right at a goal, or on a hold within a body diameter of it.
    if (e.kind == "stop") {
      ASSERT_GT(i, 0u);
      const std::size_t held_at = e.detail.find(" held ");
      if (held_at != std::string::npos) {
        double before_goal = 1e9;
        ASSERT_EQ(
            std::sscanf(e.detail.c_str() + held_at, " held %lf m before the goal", &before_goal), 1)
            << e.detail;
        EXPECT_LE(before_goal, 2.0 * config.robot.radius_m + 1e-9) << "at t=" << e.t;
        ++held_stops;
      } else {
        EXPECT_EQ(r.events[i - 1].kind, "goal_reached") << "at t=" << e.t;
        EXPECT_NEAR(r.events[i - 1].t, e.t, 2.0 / 72.0);
      }
    }
  }
  EXPECT_EQ(stops, r.metrics.stops);
  if (!defaultStrategyRegistry().info(c.strategy).timing.stop_at_goal) {
    EXPECT_EQ(stops, 0);
    EXPECT_EQ(scans, 1);
  } else {
    // A goal reached in the same tick as a blocked path or a contact is replanned instead.
    EXPECT_LE(stops - held_stops, reached);
    EXPECT_EQ(scans, stops + 1);
  }
}

// Every registered strategy that plans (so a new one is exercised without a line here): the
// paper's four on simple and office-cluttered with three seeds, the others (slower goal
// selection, see docs/strategies.md) on simple with two.
std::vector<Case> cases() {
  std::vector<Case> out;
  const StrategyRegistry& reg = defaultStrategyRegistry();
  for (const std::string& s : reg.ids()) {
    if (reg.info(s).manual) continue;
    const bool paper = reg.info(s).selector == "closest";
    for (const char* map : {"simple", "office-cluttered"}) {
      if (!paper && std::string(map) != "simple") continue;
      for (std::uint64_t seed : {1, 2, 3}) {
        if (!paper && seed == 3) continue;
        out.push_back({map, s, seed});
      }
    }
  }
  return out;
}

INSTANTIATE_TEST_SUITE_P(BundledMaps, StrategyRuns, testing::ValuesIn(cases()), caseName);

TEST(Simulation, StopScanReplanningGoStopsAndScansAFullTurnAtGoals) {
  SimConfig config;
  auto w = world("simple");
  const RunResult r = runExploration(w, config, "ssrg", startForSeed(*w, config, 5));
  EXPECT_GT(r.metrics.stops, 0);
  // Every stationary scan (the initial one and one per stop) lasts a full revolution.
  const double revolution = 359.0 / 72.0;
  EXPECT_GT(r.metrics.time_stopped_s, revolution * (r.metrics.stops + 1) - 1e-6);
}

// The guard is what keeps the body out of unseen space: without it the same run touches
// obstacles the scanner had not seen yet.
TEST(Simulation, MotionGuardPreventsContactsWithUnseenObstacles) {
  SimConfig config;
  auto w = world("office-cluttered");
  const Pose2 start = startForSeed(*w, config, 1);
  const RunResult guarded = runExploration(w, config, "ssrg", start);
  EXPECT_EQ(guarded.metrics.contacts, 0);
  EXPECT_GT(guarded.metrics.holds, 0);
  EXPECT_GT(guarded.metrics.time_held_s, 0.0);
  EXPECT_LE(guarded.metrics.time_held_s, guarded.metrics.time_stopped_s + 1e-9);
  config.guard.enabled = false;
  const RunResult blind = runExploration(w, config, "ssrg", start);
  EXPECT_GT(blind.metrics.contacts, 0);
  EXPECT_EQ(blind.metrics.holds, 0);
}

// crs and cr replan when the goal's frontier is explored. At 1 cm a frontier is a region: the
// single cell next to the goal is often explored while its neighbours are not, and the goal
// frontier then moves to the nearest valid cell of the region instead of forcing a new plan.
TEST(Simulation, GoalFrontierRegionSparesReplans) {
  SimConfig config;
  auto w = world("simple");
  const Pose2 start = startForSeed(*w, config, 2);
  const RunResult region = runExploration(w, config, "cr", start);
  config.search.goal_region_m = 0.0;
  const RunResult cell = runExploration(w, config, "cr", start);
  const auto explored = static_cast<std::size_t>(ReplanReason::GoalExplored);
  EXPECT_EQ(region.status, RunStatus::Complete);
  EXPECT_EQ(cell.status, RunStatus::Complete);
  EXPECT_GT(cell.metrics.replans_by_reason[explored], 0);
  EXPECT_LT(region.metrics.replans_by_reason[explored], cell.metrics.replans_by_reason[explored]);
}

// The bounded closest-frontier search finds goals at the same distance as the paper's search;
// on these runs (no ties) the same goals, so the whole run is the same, with less work.
TEST(Simulation, BoundedSearchChangesOnlyThePlanningWork) {
  for (const char* strategy : {"cr", "ssrg"}) {
    SimConfig config;
    auto w = world("simple");
    const Pose2 start = startForSeed(*w, config, 3);
    RunResult bounded = runExploration(w, config, strategy, start);
    config.search.bounded_search = false;
    RunResult plain = runExploration(w, config, strategy, start);
    EXPECT_EQ(bounded.status, RunStatus::Complete);
    EXPECT_LT(bounded.metrics.planning_cells_settled, plain.metrics.planning_cells_settled)
        << strategy;
    for (RunResult* r : {&bounded, &plain}) {
      r->metrics.wall_s = r->metrics.planning_wall_s = 0;
      r->metrics.planning_cells_settled = 0;
    }
    EXPECT_EQ(runResultJson(bounded), runResultJson(plain)) << strategy;
    ASSERT_EQ(bounded.trajectory.size(), plain.trajectory.size()) << strategy;
    for (std::size_t i = 0; i < bounded.trajectory.size(); ++i)
      ASSERT_EQ(bounded.trajectory[i].pose, plain.trajectory[i].pose) << strategy << " " << i;
  }
}

TEST(Simulation, SameSeedSameResult) {
  SimConfig config;
  auto w = world("simple");
  const Pose2 start = startForSeed(*w, config, 11);
  RunResult a = runExploration(w, config, "cr", start);
  RunResult b = runExploration(w, config, "cr", start);
  a.metrics.wall_s = b.metrics.wall_s = 0;
  a.metrics.planning_wall_s = b.metrics.planning_wall_s = 0;
  EXPECT_EQ(runResultJson(a), runResultJson(b));
  ASSERT_EQ(a.trajectory.size(), b.trajectory.size());
  for (std::size_t i = 0; i < a.trajectory.size(); ++i)
    ASSERT_EQ(a.trajectory[i].pose, b.trajectory[i].pose);
}

TEST(Simulation, TickOrderScansBeforeMoving) {
  SimConfig config;
  auto w = world("simple");
  const Pose2 start = startForSeed(*w, config, 3);
  Simulation sim(w, config, defaultStrategyRegistry().create("ssrg"), start);
  // The initial scan is stationary: one full revolution (360 beams) with the robot still.
  for (int i = 0; i < 359; ++i) {
    ASSERT_TRUE(sim.step());
    EXPECT_TRUE(sim.scanning());
    EXPECT_EQ(sim.pose(), start);
  }
  EXPECT_EQ(sim.metrics().beams, 359);
  EXPECT_NEAR(sim.time(), 359.0 / 72.0, 1e-9);
}

TEST(Simulation, KnowledgeIsNeverWrongAndTheBodyNeverOverlapsTheTruth) {
  SimConfig config;
  auto w = world("simple");
  Simulation sim(w, config, defaultStrategyRegistry().create("srg"), startForSeed(*w, config, 4));
  int ticks = 0;
  while (sim.step() && ticks < 4000) {
    ++ticks;
    if (ticks % 50) continue;
    const Pose2 p = sim.pose();
    ASSERT_FALSE(discOverlapsOccupied(w->truth, {p.x, p.y}, config.robot.radius_m));
    for (std::size_t i = 0; i < w->truth.size(); ++i) {
      const CellState k = sim.knowledge().state(i);
      if (k != CellState::Unknown) {
        ASSERT_EQ(k, w->truth[i]) << "cell " << i;
      }
    }
  }
}

TEST(Simulation, TimeoutAndBadStartsAreReported) {
  SimConfig config;
  config.limits.time_limit_s = 7.0;
  auto w = world("simple");
  const RunResult r = runExploration(w, config, "ssrg", startForSeed(*w, config, 1));
  EXPECT_EQ(r.status, RunStatus::Timeout);
  EXPECT_NEAR(r.metrics.exploration_time_s, 7.0, 1.0 / 72.0 + 1e-9);
  EXPECT_EQ(r.events.back().kind, "end");
  EXPECT_EQ(r.events.back().detail, "timeout");
  // In a wall, and outside the map.
  EXPECT_THROW(Simulation(w, config, defaultStrategyRegistry().create("ssrg"), {0.001, 0.001, 0}),
               InputError);
  EXPECT_THROW(Simulation(w, config, defaultStrategyRegistry().create("ssrg"), {-5, 3, 0}),
               InputError);
}

TEST(Simulation, AManualRunEndsByItselfOnceNoFrontierIsReachable) {
  // A closed 3 x 2 m room: the operator stands still, the first scan sees all of it, and the
  // simulation (not the viewer) ends the run a few checks later, with coverage kept by itself.
  auto w = World::prepare("room", "test", exsim_test::walledRoom(150, 100, 0.02));
  SimConfig config;
  Simulation sim(w, config, defaultStrategyRegistry().create(kOperatorStrategyId), {1.5, 1.0, 0.0});
  sim.setManualCommand(0.0, 0.0);
  double last_coverage = 0.0;
  while (sim.step()) {
    EXPECT_GE(sim.coverage(), last_coverage);
    last_coverage = sim.coverage();
    ASSERT_LT(sim.time(), 60.0) << "the run should have ended";
  }
  EXPECT_TRUE(sim.noFrontierLeft());
  const RunResult r = sim.result();
  EXPECT_EQ(r.status, RunStatus::Finished);
  EXPECT_GT(r.metrics.coverage, 0.9);
  EXPECT_DOUBLE_EQ(r.metrics.coverage, sim.coverage());
  // Ended after the first scan (5 s) plus five checks a second apart, not before.
  EXPECT_GE(sim.time(), 5.0 + 4.0 - 0.05);
  bool logged = false;
  for (const RunEvent& e : r.events) logged = logged || e.kind == "no_frontier_left";
  EXPECT_TRUE(logged);
}

}  // namespace
}  // namespace exsim
