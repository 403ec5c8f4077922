#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "cli/cli_runner.h"
#include "sim/sim_config.h"

#include "grid/map_io.h"
#include "mapping/frontier_regions.h"
#include "mapping/knowledge_map.h"
#include "sensor/scanner.h"

namespace exsim {
namespace {

namespace fs = std::filesystem;

using exsim_cli_test::CliRun;
using exsim_cli_test::runExsim;

fs::path tempDir() {
  const fs::path d = fs::temp_directory_path() / ("exsim_scan_cli_" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d;
}

bool isPng(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  char sig[8] = {};
  f.read(sig, 8);
  return f && std::string(sig + 1, 3) == "PNG";
}

// A 1 cm ROS map: a 3 x 2 m room (interior [0.1, 3.1] x [0.1, 2.1]), optionally with a 1 m
// doorway in its east wall into a 1.5 m deep second room.
fs::path writeRoomMap(const fs::path& dir, bool doorway) {
  const int w = doorway ? 480 : 320, h = 220;
  RawMap raw;
  raw.geometry.resolution = 0.01;
  raw.geometry.width = w;
  raw.geometry.height = h;
  raw.cells = Grid<CellState>(raw.geometry, CellState::Occupied);
  for (int y = 10; y < 210; ++y) {
    for (int x = 10; x < 310; ++x) raw.cells.at({x, y}) = CellState::Free;
    if (doorway) {
      for (int x = 320; x < 470; ++x) raw.cells.at({x, y}) = CellState::Free;
      if (y >= 60 && y < 160)
        for (int x = 310; x < 320; ++x) raw.cells.at({x, y}) = CellState::Free;
    }
  }
  const fs::path prefix = dir / (doorway ? "room_door" : "room_closed");
  saveRosMap(prefix.string(), raw);
  return prefix.string() + ".yaml";
}

TEST(ScanCli, JsonCountsAreConsistentWithTheLibrary) {
  const fs::path png = tempDir() / "simple.png";
  const CliRun r =
      runExsim("scan --map simple --pose 7.3,2.3,0.5 --out " + png.string() + " --json");
  ASSERT_EQ(r.code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["beams"].get<int>(), 360);
  EXPECT_GT(j["free_cells"].get<long>(), 1000);
  EXPECT_GT(j["occupied_cells"].get<long>(), 100);
  EXPECT_GT(j["frontier_cells"].get<long>(), 0);
  EXPECT_TRUE(isPng(png));

  // The same scan through the library gives the same numbers.
  const LoadedMap lm = loadMap("simple");
  // The C-space of a run: the robot radius plus the clearance margin (SimConfig::mapping).
  KnowledgeMap km(lm.truth.geometry(), SimConfig{}.mapping());
  const RotatingScanner s(scannerPreset("vz400"));
  for (int k = 0; k < 360; ++k) km.scanBeam(lm.truth, {7.3, 2.3}, 0.5 + s.beamAngle(k), s.config());
  EXPECT_EQ(j["free_cells"].get<std::size_t>(), km.freeCount());
  EXPECT_EQ(j["occupied_cells"].get<std::size_t>(), km.occupiedCount());
  EXPECT_EQ(j["frontier_cells"].get<std::size_t>(), km.frontierCells().size());
  const auto regions = validFrontierRegions(km);
  ASSERT_EQ(j["valid_frontiers"].size(), regions.size());
  ASSERT_FALSE(regions.empty());  // the room's doorway is in view from there
  std::size_t sum = 0;
  for (std::size_t i = 0; i < regions.size(); ++i) {
    const auto& v = j["valid_frontiers"][i];
    EXPECT_EQ(v["cells"].get<std::size_t>(), regions[i].cells.size());
    EXPECT_DOUBLE_EQ(v["centroid_x"].get<double>(), regions[i].centroid_x);
    EXPECT_DOUBLE_EQ(v["centroid_y"].get<double>(), regions[i].centroid_y);
    sum += v["cells"].get<std::size_t>();
  }
  EXPECT_EQ(j["valid_frontier_cells"].get<std::size_t>(), sum);
}

TEST(ScanCli, ClosedRoomHasNoValidFrontierAndADoorwayHas) {
  const fs::path dir = tempDir();
  const CliRun closed =
      runExsim("scan --map " + writeRoomMap(dir, false).string() + " --pose 1.6,1.1,0 --out " +
               (dir / "closed.png").string() + " --json");
  ASSERT_EQ(closed.code, 0) << closed.err;
  const nlohmann::json jc = nlohmann::json::parse(closed.out);
  EXPECT_GT(jc["frontier_cells"].get<long>(), 0);
  EXPECT_TRUE(jc["valid_frontiers"].empty());
  const CliRun door =
      runExsim("scan --map " + writeRoomMap(dir, true).string() + " --pose 1.6,1.1,0 --out " +
               (dir / "door.png").string() + " --json");
  ASSERT_EQ(door.code, 0) << door.err;
  const nlohmann::json jd = nlohmann::json::parse(door.out);
  ASSERT_FALSE(jd["valid_frontiers"].empty());
  for (const auto& v : jd["valid_frontiers"]) EXPECT_GT(v["centroid_x"].get<double>(), 3.1);
}

TEST(ScanCli, Lms200FiresHalfTheBeams) {
  const fs::path png = tempDir() / "lms.png";
  const CliRun r =
      runExsim("scan --map simple --pose 7.3,2.3,0 --scanner lms200 --revolutions 2 --out " +
               png.string() + " --json");
  ASSERT_EQ(r.code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["beams"].get<int>(), 2 * 181);
  EXPECT_EQ(j["scanner"].get<std::string>(), "lms200");
}

TEST(ScanCli, BadPoseExitsWithTwo) {
  const std::string out = " --out " + (tempDir() / "bad.png").string();
  for (const char* pose : {"50,4,0", "0.05,0.05,0", "5,4", "a,b,c", "5,4,0,1"}) {
    const CliRun r = runExsim(std::string("scan --map simple --pose ") + pose + out);
    EXPECT_EQ(r.code, 2) << pose;
    EXPECT_NE(r.err.find("--pose"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("exsim: error:"), std::string::npos) << r.err;
  }
  const CliRun r = runExsim("scan --map simple --pose 7,2,0 --scanner nosuch" + out);
  EXPECT_EQ(r.code, 2);
}

}  // namespace
}  // namespace exsim
