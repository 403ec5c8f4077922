// End-to-end tests of `exsim plan`.

#include <gtest/gtest.h>
#include <stdlib.h>
#include <sys/wait.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli/cli_runner.h"
#include "grid/raster_image.h"
#include "render/plan_drawing.h"

namespace exsim {
namespace {

namespace fs = std::filesystem;

using exsim_cli_test::CliRun;
using exsim_cli_test::exsim;
using exsim_cli_test::q;
using exsim_cli_test::readFile;
using exsim_cli_test::TempDir;
using exsim_cli_test::writeFile;

// A 6 m x 6 m ROS map at 5 cm: a 3 m room (walls 0.1 m thick on x, y = 1.5 and 4.5) in free
// space, optionally with a 1 m doorway in its east wall (y in [2.5, 3.5)). Returns the YAML.
std::string writeRoomMap(const TempDir& dir, bool doorway) {
  const int n = 120;
  std::vector<std::uint8_t> px(static_cast<std::size_t>(n) * n, 254);
  auto occupy = [&](int x, int y) { px[static_cast<std::size_t>(n - 1 - y) * n + x] = 0; };
  for (int i = 30; i < 92; ++i) {
    for (int t = 0; t < 2; ++t) {
      occupy(i, 30 + t);
      occupy(i, 90 + t);
      occupy(30 + t, i);
      if (!(doorway && i >= 50 && i < 70)) occupy(90 + t, i);
    }
  }
  const std::string stem = doorway ? "room_door" : "room_closed";
  writePgm(dir.file(stem + ".pgm"), n, n, px);
  std::ofstream(dir.file(stem + ".yaml"))
      << "image: " << stem << ".pgm\nresolution: 0.05\norigin: [0.0, 0.0, 0.0]\n"
      << "negate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n";
  return dir.file(stem + ".yaml");
}

bool hasColour(const RasterImage& img, Rgb c) {
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x)
      if (img.sample(x, y, 0) == c.r && img.sample(x, y, 1) == c.g && img.sample(x, y, 2) == c.b)
        return true;
  return false;
}

TEST(PlanCli, DoorwayRoomPlansThroughTheDoorAndDrawsTheSearch) {
  TempDir dir;
  const std::string map = writeRoomMap(dir, true);
  const std::string png = dir.file("plan.png");
  const CliRun r =
      exsim(dir, "plan --map " + q(map) + " --pose 3.0,3.0,0 --out " + q(png) + " --json");
  ASSERT_EQ(r.code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  ASSERT_FALSE(j["goal"].is_null()) << r.out;
  EXPECT_EQ(j["status"], "found");
  const double gx = j["goal_x"], gy = j["goal_y"];
  const double grid_len = j["grid_path_length_m"], path_len = j["path_length_m"];
  // The only unknown big enough to explore lies outside, so the goal is at or beyond the door
  // (the robot disc must clear the jambs: |y - 3| <= 0.5 - 0.35 in the doorway).
  EXPECT_GT(gx, 4.4);
  EXPECT_GE(grid_len, std::hypot(gx - 3.0, gy - 3.0) - 1e-9);
  EXPECT_NEAR(grid_len, j["distance_m"].get<double>(), 1e-6);
  EXPECT_LE(path_len, grid_len + 1e-9);
  EXPECT_GT(path_len, 0.0);
  EXPECT_LE(j["max_curvature"].get<double>(), 1.0 / 0.25 + 1e-9);
  EXPECT_GT(j["cells_settled"].get<long>(), 100);
  EXPECT_FALSE(j["start_relocated"].get<bool>());
  // The picture shows the search (red and yellow cells), the goal and both paths.
  const RasterImage img = readRasterImage(png, 100000000);
  EXPECT_EQ(img.width, j["image"]["width"].get<int>());
  EXPECT_TRUE(hasColour(img, plan_colors::kQueued));
  EXPECT_TRUE(hasColour(img, plan_colors::kSettledNear) || hasColour(img, plan_colors::kIsoLine));
  EXPECT_TRUE(hasColour(img, plan_colors::kGoal));
  EXPECT_TRUE(hasColour(img, plan_colors::kSmoothPath));
  EXPECT_TRUE(hasColour(img, plan_colors::kOccupied));
}

TEST(PlanCli, ClosedRoomHasNoGoal) {
  TempDir dir;
  const std::string map = writeRoomMap(dir, false);
  const CliRun r = exsim(
      dir, "plan --map " + q(map) + " --pose 3.0,3.0,0 --out " + q(dir.file("p.png")) + " --json");
  ASSERT_EQ(r.code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_TRUE(j["goal"].is_null()) << r.out;
  EXPECT_EQ(j["status"], "no-reachable-frontier");
  // The whole C-space of the room was searched: interior cells 32..89 on each axis, less the
  // 8 cells next to each wall (the run's C-space radius: 0.35 m robot + 0.08 m margin =
  // 8.6 cells): 42 x 42 cells, if the scan saw every wall cell.
  EXPECT_NEAR(j["cells_settled"].get<double>(), 42.0 * 42.0, 60.0);
  EXPECT_TRUE(fs::exists(dir.file("p.png")));
}

TEST(PlanCli, PlainTextSummary) {
  TempDir dir;
  const std::string map = writeRoomMap(dir, true);
  const CliRun r =
      exsim(dir, "plan --map " + q(map) + " --pose 2.5,2.5,1.0 --revolutions 2 --out " +
                     q(dir.file("p.png")));
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("closest valid frontier goal"), std::string::npos) << r.out;
}

TEST(PlanCli, BadPosesExitTwoNamingThePose) {
  TempDir dir;
  const std::string map = writeRoomMap(dir, true);
  const std::string out = " --out " + q(dir.file("p.png"));
  // In the wall at x = 1.5.
  CliRun r = exsim(dir, "plan --map " + q(map) + " --pose 1.52,3.0,0" + out);
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("--pose"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("occupied"), std::string::npos) << r.err;
  r = exsim(dir, "plan --map " + q(map) + " --pose 7.0,3.0,0" + out);
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("outside"), std::string::npos) << r.err;
  r = exsim(dir, "plan --map " + q(map) + " --pose 3.0,3.0" + out);
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("X,Y,THETA"), std::string::npos) << r.err;
  r = exsim(dir, "plan --map " + q(dir.file("missing.yaml")) + " --pose 3,3,0" + out);
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("missing.yaml"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir.file("p.png")));
}

}  // namespace
}  // namespace exsim
