// `exsim reference` as a user calls it (issue 17 §2).
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "cli/cli_runner.h"

namespace {

using exsim_cli_test::runExsim;

TEST(ReferenceCli, JsonHasTheContractKeysAndThePngIsWritten) {
  exsim_cli_test::TempDir dir("exsim_reference_cli");
  const std::string png = dir.file("tour.png");
  const auto r = runExsim("reference --map lse-arena --seed 3 --json --out '" + png + "'");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  for (const char* k :
       {"map", "seed", "start", "viewpoints", "tour_length_m", "tour_time_s", "observable_area_m2",
        "cover_solver", "optimality_gap", "tsp_solver", "greedy_viewpoints", "ilp_viewpoints"})
    EXPECT_TRUE(j.contains(k)) << k;
  EXPECT_GE(j["viewpoints"].size(), 1u);
  EXPECT_GT(j["observable_area_m2"].get<double>(), 0.0);
  EXPECT_GE(j["tour_time_s"].get<double>(), 5.0 * static_cast<double>(j["viewpoints"].size()));
  EXPECT_TRUE(std::filesystem::exists(png));
  // The start is the one exsim run draws for the same seed.
  const auto run = runExsim("run --map lse-arena --strategy cr --seed 3 --set sim.time_limit_s=1");
  ASSERT_EQ(run.code, 0) << run.err;
  const auto rj = nlohmann::json::parse(run.out);
  EXPECT_DOUBLE_EQ(j["start"]["x"].get<double>(), rj["start"]["x"].get<double>());
  EXPECT_DOUBLE_EQ(j["start"]["theta"].get<double>(), rj["start"]["theta"].get<double>());
  // Same input, same tour.
  const auto again = runExsim("reference --map lse-arena --seed 3 --json");
  const auto j2 = nlohmann::json::parse(again.out);
  EXPECT_EQ(j["viewpoints"], j2["viewpoints"]);
  EXPECT_EQ(j["tour_length_m"], j2["tour_length_m"]);
}

TEST(ReferenceCli, BadInputIsOneMessageAndExitCodeTwo) {
  const auto missing = runExsim("reference --map /nonexistent/nowhere.yaml");
  EXPECT_EQ(missing.code, 2);
  EXPECT_NE(missing.err.find("/nonexistent/nowhere.yaml"), std::string::npos) << missing.err;
  const auto wall = runExsim("reference --map lse-arena --start 0.01,0.01,0");
  EXPECT_EQ(wall.code, 2);
  EXPECT_NE(wall.err.find("start"), std::string::npos) << wall.err;
  const auto both = runExsim("reference --map lse-arena --seed 1 --start 1,1,0");
  EXPECT_EQ(both.code, 2);
  const auto key = runExsim("reference --map lse-arena --set scanner.nope=1");
  EXPECT_EQ(key.code, 2);
  EXPECT_NE(key.err.find("scanner.nope"), std::string::npos) << key.err;
}

}  // namespace
