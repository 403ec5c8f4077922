// `exsim run` and `exsim config` as a user calls them (issue 5's CLI contract).
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "cli/cli_runner.h"

namespace {

namespace fs = std::filesystem;

using exsim_cli_test::CliRun;
using exsim_cli_test::runExsim;

fs::path tempDir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / (name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

std::string firstLine(const fs::path& p) {
  std::ifstream in(p);
  std::string line;
  std::getline(in, line);
  return line;
}

// lse-arena is a 4 x 3 m real map: a whole exploration takes a fraction of a second.
const char* kMap = "--map lse-arena";

TEST(RunCli, PrintsTheContractKeysAndWritesTheRunDirectory) {
  const fs::path out = tempDir("exsim_run_cli_out");
  const CliRun r =
      runExsim(std::string("run ") + kMap + " --strategy ssrg --seed 3 --out " + out.string());
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  for (const char* key :
       {"map", "strategy", "seed", "start", "status", "path_length_m", "exploration_time_s",
        "explored_area_m2", "coverage", "stops", "replans", "fallbacks", "contacts",
        "time_stopped_s", "time_driving_s", "time_turning_s", "planning_wall_s", "wall_s"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
  for (const char* key : {"x", "y", "theta"}) EXPECT_TRUE(j["start"].contains(key)) << key;
  EXPECT_EQ(j["map"], "lse-arena");
  EXPECT_EQ(j["strategy"], "ssrg");
  EXPECT_EQ(j["seed"], 3);
  EXPECT_EQ(j["status"], "complete");
  EXPECT_NEAR(j["time_stopped_s"].get<double>() + j["time_driving_s"].get<double>() +
                  j["time_turning_s"].get<double>(),
              j["exploration_time_s"].get<double>(), 1e-6);
  EXPECT_EQ(firstLine(out / "trajectory.csv"), "t,x,y,theta,v_l,v_r,mode");
  EXPECT_EQ(firstLine(out / "timeline.csv")
                .rfind("t,path_length_m,explored_area_m2,coverage,frontier_cells", 0),
            0u);
  EXPECT_EQ(firstLine(out / "events.csv"), "t,kind,detail");
  std::ifstream rj(out / "run.json");
  const auto saved = nlohmann::json::parse(rj);
  EXPECT_EQ(saved["path_length_m"], j["path_length_m"]);
  EXPECT_EQ(saved["config"]["robot.radius_m"], "0.35");
  for (const auto& e : fs::directory_iterator(out)) {
    EXPECT_EQ(e.path().filename().string().find(".tmp"), std::string::npos) << e.path();
  }
  fs::remove_all(out);
}

TEST(RunCli, SameSeedSameResultApartFromWallTime) {
  const CliRun a = runExsim(std::string("run ") + kMap + " --strategy cr --seed 8");
  const CliRun b = runExsim(std::string("run ") + kMap + " --strategy cr --seed 8");
  ASSERT_EQ(a.code, 0) << a.err;
  ASSERT_EQ(b.code, 0) << b.err;
  auto ja = nlohmann::json::parse(a.out), jb = nlohmann::json::parse(b.out);
  for (auto* j : {&ja, &jb}) {
    j->erase("planning_wall_s");
    j->erase("wall_s");
    j->erase("real_time_factor");
    j->erase("prep_wall_s");
  }
  EXPECT_EQ(ja.dump(), jb.dump());
}

TEST(RunCli, ExplicitStartAndSettingsAreUsed) {
  // A start known to fit: the one seed 3 draws.
  const CliRun seeded = runExsim(std::string("run ") + kMap + " --strategy srg --seed 3");
  ASSERT_EQ(seeded.code, 0) << seeded.err;
  const auto s = nlohmann::json::parse(seeded.out)["start"];
  char pose[128];
  std::snprintf(pose, sizeof pose, "%.17g,%.17g,0.5", s["x"].get<double>(), s["y"].get<double>());
  const CliRun r = runExsim(std::string("run ") + kMap + " --strategy srg --start " + pose +
                            " --set robot.cruise_speed_mps=0.3");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_TRUE(j["seed"].is_null());
  EXPECT_DOUBLE_EQ(j["start"]["x"].get<double>(), s["x"].get<double>());
  EXPECT_DOUBLE_EQ(j["start"]["theta"].get<double>(), 0.5);
  EXPECT_LE(j["max_wheel_speed_mps"].get<double>(), 1.0);
}

TEST(RunCli, BadInputIsOneMessageAndExitCodeTwo) {
  struct Bad {
    std::string args, expect;
  };
  const fs::path dir = tempDir("exsim_run_cli_bad");
  {
    std::ofstream(dir / "unknown.yaml") << "robot:\n  radius_m: 0.3\n  wheels: 3\n";
    std::ofstream(dir / "mistyped.yaml") << "sim:\n  time_limit_s: soon\n";
    std::ofstream(dir / "broken.yaml") << "robot: [1, 2\n";
  }
  const Bad cases[] = {
      {std::string("run ") + kMap + " --strategy nope", "unknown strategy 'nope'"},
      {std::string("run ") + kMap + " --strategy ssrg --set robot.radius_m=-1", "robot.radius_m"},
      {std::string("run ") + kMap + " --strategy ssrg --set robot.nothing=1", "robot.nothing"},
      {std::string("run ") + kMap + " --strategy ssrg --set sim.time_limit_s=nan",
       "sim.time_limit_s"},
      {std::string("run ") + kMap + " --strategy ssrg --set robot.cruise_speed_mps=0.9", "cruise"},
      {std::string("run ") + kMap + " --strategy ssrg --start 1,2", "--start"},
      {std::string("run ") + kMap + " --strategy ssrg --start -50,0,0", "start"},
      {std::string("run ") + kMap + " --strategy ssrg --config " + (dir / "unknown.yaml").string(),
       "unknown.yaml:3"},
      {std::string("run ") + kMap + " --strategy ssrg --config " + (dir / "mistyped.yaml").string(),
       "time_limit_s"},
      {std::string("run ") + kMap + " --strategy ssrg --config " + (dir / "broken.yaml").string(),
       "broken.yaml"},
      {std::string("run ") + kMap + " --strategy ssrg --config " + (dir / "missing.yaml").string(),
       "missing.yaml"},
      {"run --map no-such-map --strategy ssrg", "no-such-map"},
      {std::string("run ") + kMap, "--strategy"},
  };
  for (const Bad& b : cases) {
    SCOPED_TRACE(b.args);
    const CliRun r = runExsim(b.args);
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find(b.expect), std::string::npos) << r.err;
    EXPECT_TRUE(r.out.empty()) << r.out;
  }
  fs::remove_all(dir);
}

TEST(ConfigCli, PrintsEveryKeyAndReadsItBack) {
  const fs::path dir = tempDir("exsim_config_cli");
  const CliRun r = runExsim(
      "config --set robot.max_wheel_speed_mps=0.8 --set robot.cruise_speed_mps=0.4 --set "
      "scanner.preset=lms200");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("max_wheel_speed_mps: 0.8"), std::string::npos);
  EXPECT_NE(r.out.find("preset: lms200"), std::string::npos);
  std::ofstream(dir / "effective.yaml") << r.out;
  const CliRun back = runExsim("config --config " + (dir / "effective.yaml").string());
  ASSERT_EQ(back.code, 0) << back.err;
  EXPECT_EQ(back.out, r.out);
  // Numbers as a person writes them: whole numbers in full, never "3e+01".
  EXPECT_NE(r.out.find("max_range_m: 30  #"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("time_limit_s: 14400  #"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("stuck_time_s: 120  #"), std::string::npos) << r.out;
  for (std::size_t at = r.out.find("e+"); at != std::string::npos; at = r.out.find("e+", at + 1)) {
    const std::size_t bol = r.out.rfind('\n', at) + 1;
    const std::size_t hash = r.out.find('#', bol);
    EXPECT_GT(at, hash) << "exponent in a value: " << r.out.substr(bol, at - bol + 4);
  }
  const CliRun list = runExsim("strategies");
  EXPECT_EQ(list.code, 0);
  for (const char* id : {"ssrg", "srg", "crs", "cr"})
    EXPECT_NE(list.out.find(id), std::string::npos) << id;
  fs::remove_all(dir);
}

}  // namespace

namespace {

TEST(StrategiesCli, ListsTheEightWithSelectorsTimingsAndParameters) {
  const auto r = exsim_cli_test::runExsim("strategies --json");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  std::vector<std::string> ids;
  for (const auto& s : j) ids.push_back(s["id"]);
  EXPECT_EQ(ids,
            (std::vector<std::string>{"ssrg", "srg", "crs", "cr", "nearest-euclid", "info-gain",
                                      "cost-utility", "random-frontier", "operator"}));
  EXPECT_EQ(j[1]["selector"], "closest");
  EXPECT_EQ(j[1]["timing"]["stop_at_goal"], false);
  EXPECT_EQ(j[5]["parameters"][0]["key"], "strategy.info-gain.lambda_per_m");
  const auto table = exsim_cli_test::runExsim("strategies");
  ASSERT_EQ(table.code, 0);
  EXPECT_NE(table.out.find("cost-utility     cost-utility"), std::string::npos) << table.out;
  EXPECT_NE(table.out.find("strategy.cost-utility.beta_m2_per_m = 5"), std::string::npos);
}

TEST(StrategiesCli, StrategySettingsAreValidatedAndPrinted) {
  auto r = exsim_cli_test::runExsim(
      "run --map simple --strategy info-gain --set strategy.info-gain.lambda_per_m=-3");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("strategy.info-gain.lambda_per_m"), std::string::npos) << r.err;
  r = exsim_cli_test::runExsim("run --map simple --strategy ssrg --set strategy.ssrg.nope=1");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("strategy.ssrg.nope"), std::string::npos) << r.err;
  r = exsim_cli_test::runExsim("run --map simple --strategy ssrg --area 1,2,3");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("exploration.area"), std::string::npos) << r.err;
  r = exsim_cli_test::runExsim("config --strategy cost-utility");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("cost-utility.beta_m2_per_m: 5"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("info-gain.lambda_per_m"), std::string::npos);
  EXPECT_EQ(exsim_cli_test::runExsim("config --strategy nope").code, 2);
}

TEST(StrategiesCli, AnyStrategyRunsInAnAreaUnderAnyTiming) {
  const auto r = exsim_cli_test::runExsim(
      "run --map simple --strategy nearest-euclid --seed 1 --area 0,0,6,8 "
      "--set strategy.nearest-euclid.stop_at_goal=false --set map.resolution_m=0.04");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["status"], "complete");
  EXPECT_EQ(j["stops"], 0);  // the timing switch took
  EXPECT_EQ(j["contacts"], 0);
}

}  // namespace
