// Issue 20 section 1: every valid map at every resolution gives a complete run (0 contacts)
// or a stuck run that says why. The resolution rule (map.resolution_m: auto), the C-space at
// coarse cells, and the failure modes: a robot with no C-space to plan in, a map whose free
// space runs into the edge of the image.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "experiment/run_output.h"
#include "experiment/single_run.h"
#include "grid/error.h"
#include "grid/map_io.h"
#include "sim/simulation.h"
#include "support/temp_dir.h"

#include "support/walled_rectangles.h"

namespace exsim {
namespace {

RunResult explore(std::shared_ptr<const World> world, const SimConfig& config,
                  const std::string& strategy, Pose2 start) {
  RecordOptions rec;
  rec.trajectory = false;
  return runExploration(std::move(world), config, strategy, start, rec);
}

TEST(AutoResolution, KeepsFineMapsAndSplitsCoarseCellsEvenly) {
  const std::size_t big = std::size_t{1} << 40;
  EXPECT_EQ(autoSimResolution(0.01, 1000, 0.05, big), 0.01);
  EXPECT_EQ(autoSimResolution(0.05, 1000, 0.05, big), 0.05);  // 5 cm maps stay as they are
  EXPECT_EQ(autoSimResolution(0.03, 1000, 0.05, big), 0.03);
  EXPECT_DOUBLE_EQ(autoSimResolution(0.1, 1000, 0.05, big), 0.05);  // 2 x 2
  EXPECT_DOUBLE_EQ(autoSimResolution(0.5, 1000, 0.05, big), 0.05);  // 10 x 10, not 11
  EXPECT_DOUBLE_EQ(autoSimResolution(0.25, 1000, 0.05, big), 0.05);
  EXPECT_DOUBLE_EQ(autoSimResolution(0.3, 1000, 0.05, big), 0.05);
  EXPECT_DOUBLE_EQ(autoSimResolution(0.12, 1000, 0.05, big), 0.04);  // 3 x 3
  // The cell cap lowers the split: 1000 cells x 4 fits in 4000, x 9 does not.
  EXPECT_DOUBLE_EQ(autoSimResolution(0.5, 1000, 0.05, 4000), 0.25);
  EXPECT_DOUBLE_EQ(autoSimResolution(0.5, 1000, 0.05, 999), 0.5);
}

TEST(AutoResolution, BoundFollowsTheRobot) {
  SimConfig c;
  EXPECT_DOUBLE_EQ(c.autoMaxCellM(), 0.05);
  c.robot.radius_m = 0.6;
  EXPECT_DOUBLE_EQ(c.autoMaxCellM(), 0.05);
  c.robot.radius_m = 0.09;
  EXPECT_DOUBLE_EQ(c.autoMaxCellM(), 0.03);
}

TEST(AutoResolution, IsTheDefaultAndReadsBackFromYaml) {
  SimConfig c;
  EXPECT_EQ(c.map.resolution_m, MapOptions::kAutoResolution);
  EXPECT_NE(configToYaml(c).find("resolution_m: auto"), std::string::npos);
  applySetting(c, "map.resolution_m", "native");
  EXPECT_EQ(c.map.resolution_m, MapOptions::kNativeResolution);
  applySetting(c, "map.resolution_m", "auto");
  EXPECT_EQ(c.map.resolution_m, MapOptions::kAutoResolution);
  applySetting(c, "map.resolution_m", "0.1");
  EXPECT_EQ(c.map.resolution_m, 0.1);
  try {
    applySetting(c, "map.resolution_m", "fine");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("map.resolution_m"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("auto"), std::string::npos) << e.what();
  }
}

TEST(AutoResolution, LoadsACoarseMapFileAtFiveCentimetres) {
  exsim_test::TempDir dir;
  RawMap raw;
  raw.geometry = GridGeometry{0.5, 0, 0, 24, 16};
  raw.cells = Grid<CellState>(raw.geometry, CellState::Free);
  const TruthMap t = exsim_test::walledRoom(24, 16, 0.5);
  for (std::size_t i = 0; i < t.size(); ++i) raw.cells[i] = t[i];
  const std::string prefix = (dir.path() / "coarse").string();
  saveRosMap(prefix, raw);
  const auto world = loadWorld(prefix + ".yaml", SimConfig{});
  EXPECT_DOUBLE_EQ(world->truth.geometry().resolution, 0.05);
  EXPECT_EQ(world->native_resolution_m, 0.5);
  EXPECT_EQ(world->truth.geometry().width, 240);
  // Each 0.5 m cell became 10 x 10 equal cells.
  EXPECT_EQ(world->truth.at({9, 50}), CellState::Occupied);
  EXPECT_EQ(world->truth.at({10, 50}), CellState::Free);
  SimConfig native;
  applySetting(native, "map.resolution_m", "native");
  EXPECT_EQ(loadWorld(prefix + ".yaml", native)->truth.geometry().resolution, 0.5);
  // A 1 cm map is left as it is.
  EXPECT_EQ(loadWorld("simple", SimConfig{})->truth.geometry().resolution, 0.01);
}

TEST(CoarseCells, CSpaceCoversTheCellDiagonal) {
  const SimConfig c;
  // Fine cells: the clearance margin, as before.
  EXPECT_DOUBLE_EQ(c.mapping(0.01).robot_radius_m, 0.43);
  EXPECT_DOUBLE_EQ(c.mapping(0.05).robot_radius_m, 0.43);
  EXPECT_DOUBLE_EQ(c.mapping().robot_radius_m, 0.43);
  // Coarse cells: a body anywhere in a traversable cell touches no known obstacle.
  EXPECT_DOUBLE_EQ(c.mapping(0.5).robot_radius_m, 0.35 + std::sqrt(2.0) * 0.5);
}

// The case issue 20 reported: at 0.5 m cells the C-space let the robot along a wall its body
// touched, the guard held it, the same plan came back, and the run ended stuck (nav2's empty
// room: 1628 holds, stuck at 36 %).
TEST(CoarseCells, ForcedHalfMetreCellsCompleteWithoutContacts) {
  SimConfig config;
  applySetting(config, "map.resolution_m", "0.5");
  const auto world = loadWorld("nav2-empty-room", config);
  ASSERT_EQ(world->truth.geometry().resolution, 0.5);
  for (const char* s : {"ssrg", "srg", "crs", "cr"}) {
    const RunResult r = explore(world, config, s, startForSeed(*world, config, 1));
    EXPECT_EQ(r.status, RunStatus::Complete) << s << ": " << r.stuck_reason;
    EXPECT_EQ(r.metrics.contacts, 0) << s;
    EXPECT_GT(r.metrics.coverage, 0.95) << s;
    EXPECT_LT(r.metrics.holds, 20) << s;
  }
}

// A room with a wall and a doorway, drawn at 0.25 m: with auto it runs at 5 cm and every
// paper strategy explores both rooms.
TEST(CoarseCells, CoarseMapWithDoorwayCompletesUnderAuto) {
  TruthMap t = exsim_test::walledRoom(64, 32, 0.25);
  for (int y = 0; y < 32; ++y) t.at({32, y}) = CellState::Occupied;
  for (int y = 14; y < 19; ++y) t.at({32, y}) = CellState::Free;  // a 1.25 m doorway
  const auto coarse = World::prepare("two-rooms", "test", t);
  SimConfig config;
  const double res =
      autoSimResolution(0.25, t.size(), config.autoMaxCellM(), config.map.auto_max_cells);
  ASSERT_DOUBLE_EQ(res, 0.05);
  const auto world = World::prepare("two-rooms", "test", resample(t, res), 0.25);
  for (const char* s : {"ssrg", "cr"}) {
    const RunResult r = explore(world, config, s, {4.0, 4.0, 0.0});
    EXPECT_EQ(r.status, RunStatus::Complete) << s << ": " << r.stuck_reason;
    EXPECT_EQ(r.metrics.contacts, 0) << s;
    EXPECT_GT(r.metrics.coverage, 0.8) << s;  // the far room too (one room: 0.5)
  }
}

// Free space up to the edge of the image, no wall: outside the grid is not free space, so no
// frontier lies beyond the edge, the body never leaves the grid, and the run completes.
TEST(ImageEdge, FreeSpaceRunningIntoTheBorderCompletes) {
  TruthMap t(GridGeometry{0.05, 0, 0, 160, 100}, CellState::Free);
  for (int y = 30; y < 70; ++y) t.at({80, y}) = CellState::Occupied;  // something to see
  const auto world = World::prepare("open", "test", t);
  const SimConfig config;
  for (const char* s : {"ssrg", "cr"}) {
    const RunResult r = explore(world, config, s, {2.0, 2.5, 0.0});
    EXPECT_EQ(r.status, RunStatus::Complete) << s << ": " << r.stuck_reason;
    EXPECT_EQ(r.metrics.contacts, 0) << s;
    EXPECT_GT(r.metrics.coverage, 0.95) << s;
  }
}

// A corridor the body fits in (0.4 m from the walls) but the C-space (0.43 m) does not, opening
// into a room the scanner sees through it: valid frontiers are left, but the robot can plan
// from nowhere. The run ends stuck, and says why, in run.json and the end event.
TEST(StuckReason, RobotOutsideTheCSpaceSaysSo) {
  TruthMap t = exsim_test::walledRoom(240, 100, 0.05);
  for (int x = 1; x < 120; ++x) {
    for (int y = 1; y < 99; ++y)
      if (y < 42 || y > 57) t.at({x, y}) = CellState::Occupied;  // rows 42..57: 0.8 m
  }
  const auto world = World::prepare("corridor", "test", t);
  SimConfig config;
  applySetting(config, "sim.stuck_time_s", "10");
  const RunResult r = explore(world, config, "ssrg", {2.0, 2.5, 0.0});
  ASSERT_EQ(r.status, RunStatus::Stuck) << runStatusName(r.status);
  EXPECT_NE(r.stuck_reason.find("outside the C-space"), std::string::npos) << r.stuck_reason;
  const nlohmann::json j = nlohmann::json::parse(runResultJson(r, nullptr, -1));
  EXPECT_EQ(j.at("stuck_reason").get<std::string>(), r.stuck_reason);
  ASSERT_FALSE(r.events.empty());
  EXPECT_EQ(r.events.back().kind, "end");
  EXPECT_EQ(r.events.back().detail, "stuck: " + r.stuck_reason);
  // A complete run carries no stuck_reason (its run.json, and the golden hashes, unchanged).
  const auto open = World::prepare("room", "test", exsim_test::walledRoom(100, 80, 0.05));
  const RunResult c = explore(open, SimConfig{}, "ssrg", {2.5, 2.0, 0.0});
  ASSERT_EQ(c.status, RunStatus::Complete);
  EXPECT_FALSE(nlohmann::json::parse(runResultJson(c, nullptr, -1)).contains("stuck_reason"));
}

// A guard that never releases would hold the robot until the run ends stuck. A 180 degree
// scanner cannot see behind it, so holds on unknown space there must end after
// guard.release_after_s: no hold lasts longer (obstacle holds end at once with a back-off).
TEST(GuardRelease, HoldsOnUnseenSpaceEndAndTheRunCompletes) {
  SimConfig config;
  applySettings(config, {"scanner.preset=lms200", "guard.release_after_s=3"});
  const auto world = loadWorld("simple@2", [] {
    SimConfig c;
    applySetting(c, "map.resolution_m", "0.05");
    return c;
  }());
  for (const char* s : {"ssrg", "cr"}) {
    const RunResult r = explore(world, config, s, startForSeed(*world, config, 3));
    EXPECT_EQ(r.status, RunStatus::Complete) << s << ": " << r.stuck_reason;
    EXPECT_EQ(r.metrics.contacts, 0) << s;
    EXPECT_LE(r.metrics.time_held_s, r.metrics.holds * (3.0 + 0.1)) << s;
  }
}

}  // namespace
}  // namespace exsim
