// End-to-end tests of `exsim follow`: the real binary, its JSON and its figure.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "cli/cli_runner.h"

namespace {

namespace fs = std::filesystem;

struct Result {
  int code = -1;
  std::string out;
};

// Runs exsim with 'args' (shell syntax); stderr is appended to stdout when 'merge' is set.
Result runCli(const std::string& args, bool merge = false) {
  const exsim_cli_test::CliRun run = exsim_cli_test::runExsim(args);
  return {run.code, merge ? run.out + run.err : run.out};
}

fs::path scratchDir(const std::string& name) {
  const fs::path d =
      fs::temp_directory_path() / ("exsim_follow_cli_" + name + "_" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d;
}

// A PNG file of more than 10 kB (a drawn figure, not an empty canvas).
bool isLargePng(const fs::path& f) {
  std::ifstream in(f, std::ios::binary);
  char sig[8] = {};
  in.read(sig, 8);
  return in && std::string(sig + 1, 3) == "PNG" && fs::file_size(f) > 10000;
}

nlohmann::json follow(const std::string& path_spec, const std::string& start, const fs::path& png,
                      const std::string& extra = "") {
  const Result r = runCli("follow --path '" + path_spec + "' --start=" + start + " --out '" +
                          png.string() + "' --json " + extra);
  EXPECT_EQ(r.code, 0) << r.out;
  return nlohmann::json::parse(r.out);
}

// Every path kind from a start off the path: the robot converges, finishes, and its wheels
// stay within V_m on every tick.
void expectConverged(const nlohmann::json& j, double v_max = 1.0) {
  EXPECT_TRUE(j["finished"].get<bool>());
  EXPECT_LT(std::abs(j["final_lateral_error_m"].get<double>()), 0.01);
  EXPECT_LT(j["max_lateral_error_last_half_m"].get<double>(), 0.02);
  EXPECT_LE(j["max_wheel_speed_mps"].get<double>(), v_max + 1e-12);
  EXPECT_EQ(j["fallbacks"].get<int>(), 0);
  EXPECT_LE(j["final_goal_distance_m"].get<double>(), 0.05 + 1e-9);
}

TEST(FollowCli, LineFromOneMetreOff) {
  const fs::path d = scratchDir("line");
  const auto j = follow("line", "0,1,0", d / "line.png");
  expectConverged(j);
  EXPECT_DOUBLE_EQ(j["path_length_m"].get<double>(), 10.0);
  EXPECT_NEAR(j["max_lateral_error_m"].get<double>(), 1.0, 1e-9);  // the start
  // 10 m at 0.5 m/s plus the approach and the slowdown at the end.
  EXPECT_GT(j["time_s"].get<double>(), 20.0);
  EXPECT_LT(j["time_s"].get<double>(), 24.0);
  EXPECT_TRUE(isLargePng(d / "line.png"));
  fs::remove_all(d);
}

TEST(FollowCli, CircleFromOutside) {
  const fs::path d = scratchDir("circle");
  const auto j = follow("circle:2", "0,-0.5,0", d / "c.png");
  expectConverged(j);
  EXPECT_NEAR(j["path_length_m"].get<double>(), 4.0 * M_PI, 1e-9);
  EXPECT_TRUE(isLargePng(d / "c.png"));
  fs::remove_all(d);
}

TEST(FollowCli, FigureEightFromInside) {
  const fs::path d = scratchDir("figure8");
  const auto j = follow("figure8:1.5", "0,1,0", d / "f.png");
  expectConverged(j);
  EXPECT_NEAR(j["path_length_m"].get<double>(), 6.0 * M_PI, 1e-9);
  // It drove both loops, not a shortcut through the crossing.
  EXPECT_GT(j["distance_m"].get<double>(), 6.0 * M_PI - 1.0);
  fs::remove_all(d);
}

TEST(FollowCli, PolylineWithRoundedCorners) {
  const fs::path d = scratchDir("polyline");
  const auto j = follow("polyline:0,0;4,0;4,3;0,3;0,6", "0,0.5,-0.3", d / "p.png");
  expectConverged(j);
  // Legs 4 + 3 + 4 + 3 = 14 m; three right-angle corners of radius 2b = 0.5 each save
  // 2 r - r pi / 2.
  EXPECT_NEAR(j["path_length_m"].get<double>(), 14.0 - 3.0 * (1.0 - M_PI / 4.0), 1e-9);
  fs::remove_all(d);
}

TEST(FollowCli, CsvFileWithHeaderAndComments) {
  const fs::path d = scratchDir("csv");
  {
    std::ofstream f(d / "path.csv");
    f << "x,y\n# a comment\n0,0\n\n5, 0\n5,5\n";
  }
  const auto j = follow((d / "path.csv").string(), "0,-0.4,0.2", d / "p.svg");
  expectConverged(j);
  EXPECT_NEAR(j["path_length_m"].get<double>(), 10.0 - (1.0 - M_PI / 4.0), 1e-9);
  EXPECT_TRUE(fs::file_size(d / "p.svg") > 1000);
  fs::remove_all(d);
}

TEST(FollowCli, SetChangesTheRobot) {
  const fs::path d = scratchDir("set");
  const auto fast = follow("line:6", "0,0.5,0", d / "a.png");
  const auto slow = follow("line:6", "0,0.5,0", d / "b.png",
                           "--set robot.max_wheel_speed_mps=0.5 --set robot.cruise_speed_mps=0.25");
  expectConverged(slow, 0.5);
  EXPECT_NEAR(slow["time_s"].get<double>() / fast["time_s"].get<double>(), 2.0, 0.05);
  EXPECT_EQ(slow["parameters"]["robot.cruise_speed_mps"], "0.25");
  fs::remove_all(d);
}

TEST(FollowCli, FacingAwayUsesTheFallback) {
  const fs::path d = scratchDir("away");
  const auto j = follow("line", "0,0.2,180deg", d / "a.png");
  EXPECT_TRUE(j["finished"].get<bool>());
  EXPECT_EQ(j["heading_fallbacks"].get<int>(), 1);
  EXPECT_GT(j["turn_time_s"].get<double>(), 1.0);
  EXPECT_LT(std::abs(j["final_lateral_error_m"].get<double>()), 0.01);
  EXPECT_LE(j["max_wheel_speed_mps"].get<double>(), 1.0);
  fs::remove_all(d);
}

// Bad input: exit code 2 and a message naming what was expected.
void expectBad(const std::string& args, const std::string& message) {
  const Result r = runCli(args, true);
  EXPECT_EQ(r.code, 2) << args << "\n" << r.out;
  EXPECT_NE(r.out.find(message), std::string::npos) << args << "\n" << r.out;
}

TEST(FollowCli, BadInputExitsTwoWithAMessage) {
  const fs::path d = scratchDir("bad");
  const std::string out = " --out " + (d / "x.png").string();
  expectBad("follow --path spiral:2" + out,
            "expected line[:LENGTH], circle:R, figure8:R, polyline:");
  expectBad("follow --path circle:-1" + out, "expected a radius R > 0");
  expectBad("follow --path circle" + out, "expected circle:R");
  expectBad("follow --path 'polyline:0,0;1'" + out, "point 2 is '1', expected x,y");
  expectBad("follow --path 'polyline:1,1'" + out, "at least two distinct points");
  expectBad("follow --path line --start 1,2" + out, "--start: expected X,Y,THETA");
  expectBad("follow --path line --start 1,2,north" + out, "--start: expected X,Y,THETA");
  expectBad("follow --path line --set robot.nope=1" + out, "unknown key 'robot.nope'");
  expectBad("follow --path line --set robot.cruise_speed_mps" + out, "--set: expected KEY=VALUE");
  expectBad("follow --path line --set robot.cruise_speed_mps=0.8" + out,
            "robot.cruise_speed_mps: 0.8 exceeds");
  expectBad("follow --path line --set controller.theta_a=2" + out, "controller.theta_a");
  expectBad("follow --path line --set controller.k1=abc" + out, "controller.k1: expected a number");
  expectBad("follow --path line --out " + (d / "x.gif").string(), "expected a .png, .svg or .pdf");
  expectBad("follow --path line --dt 0" + out, "--dt");
  {
    std::ofstream f(d / "bad.csv");
    f << "x,y\n0,0\n1,zz\n";
  }
  expectBad("follow --path " + (d / "bad.csv").string() + out,
            "bad.csv:3: expected two numbers x,y");
  EXPECT_FALSE(fs::exists(d / "x.png"));
  fs::remove_all(d);
}

}  // namespace
