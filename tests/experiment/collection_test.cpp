// Map collections in experiment files ({files: GLOB}, {generate: KIND, seeds: [A, B]}), the
// experiment hash, the shard partition, and the runner's bound on worlds held in memory.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <numeric>
#include <set>
#include <string>
#include <vector>

#include "experiment/experiment.h"
#include "grid/error.h"
#include "grid/map_generators.h"
#include "sim/simulation.h"
#include "support/file_io.h"
#include "support/temp_dir.h"

namespace exsim {
namespace {

namespace fs = std::filesystem;
using exsim_test::TempDir;
using exsim_test::writeFile;

std::string houseExpo(double w, double h) {
  const std::string W = std::to_string(w), H = std::to_string(h);
  return "{\"id\": \"t\", \"verts\": [[0, 0], [" + W + ", 0], [" + W + ", " + H + "], [0, " + H +
         "]]}";
}

const char* kTail = "starts: 1\nseed: 3\nstrategies: [ssrg, cr]\nmap:\n  resolution_m: 0.1\n";

TEST(MapCollections, GlobAndGeneratedFamilyExpandInOrderWithNames) {
  TempDir dir;
  writeFile(dir.file("plans/b.json"), houseExpo(4, 3));
  writeFile(dir.file("plans/a.json"), houseExpo(5, 3));
  writeFile(dir.file("plans/notes.txt.bak"), "");  // does not match *.json
  writeFile(dir.file("exp.yaml"),
            "maps:\n  - simple\n  - {files: \"plans/*.json\"}\n  - {generate: office-empty, seeds: "
            "[3, 5]}\n" +
                std::string(kTail));
  const ExperimentSpec spec = loadExperiment(dir.file("exp.yaml"));
  std::vector<std::string> names;
  for (const auto& m : spec.maps) names.push_back(experimentMapName(m));
  EXPECT_EQ(names, (std::vector<std::string>{"simple", "a", "b", "office-empty@3", "office-empty@4",
                                             "office-empty@5"}));
  const auto runs = enumerateRuns(spec);
  ASSERT_EQ(runs.size(), 6u * 2);
  EXPECT_EQ(runDirName(runs[2]), "a__ssrg__000");
  EXPECT_EQ(runDirName(runs[7]), "office-empty@3__cr__000");
  // A family member is the generator's map of that seed.
  const std::shared_ptr<const World> w = loadWorld("office-empty@4", spec.config.map);
  EXPECT_EQ(w->truth.data(), generateMap(MapKind::OfficeEmpty, 4, 0.1).data());
  EXPECT_NE(w->truth.data(), generateMap(MapKind::OfficeEmpty, 5, 0.1).data());
}

TEST(MapCollections, BadEntriesFailWithFileLineAndKey) {
  TempDir dir;
  writeFile(dir.file("plans/a.json"), houseExpo(4, 3));
  writeFile(dir.file("plans/a.yaml"), "image: a.pgm\nresolution: 0.05\norigin: [0, 0, 0]\n");
  struct Case {
    std::string maps;
    std::string expect;
  };
  const std::vector<Case> cases = {
      {"  - {files: \"none/*.json\"}\n", "matches no map file"},
      {"  - {generate: mansion, seeds: [1, 2]}\n", "unknown map kind 'mansion'"},
      {"  - {generate: simple, seeds: [5, 2]}\n", "empty range"},
      {"  - {generate: simple, seeds: [1, -2]}\n", "non-negative whole number"},
      {"  - {generate: simple}\n", "missing 'seeds'"},
      {"  - {generate: simple, seeds: [1, 2, 3]}\n", "expected [FIRST, LAST]"},
      {"  - {maze: simple}\n", "unknown key 'maze'"},
      {"  - {files: \"plans/*.json\", generate: simple, seeds: 1}\n", "either files: or generate:"},
      {"  - [simple]\n", "expected a map name or file"},
      {"  - {files: \"plans/a.*\"}\n", "two maps are named 'a'"},
      {"  - simple@3\n  - {generate: simple, seeds: [2, 4]}\n", "two maps are named 'simple@3'"},
  };
  for (const Case& c : cases) {
    writeFile(dir.file("exp.yaml"), "maps:\n" + c.maps + kTail);
    try {
      loadExperiment(dir.file("exp.yaml"));
      ADD_FAILURE() << c.maps << ": accepted";
    } catch (const InputError& e) {
      const std::string msg = e.what();
      EXPECT_NE(msg.find(c.expect), std::string::npos) << c.maps << ": " << msg;
      EXPECT_NE(msg.find(dir.file("exp.yaml") + ":"), std::string::npos) << msg;
      EXPECT_NE(msg.find("maps"), std::string::npos) << msg;
    }
  }
}

TEST(MapCollections, TheExpandedCopyLoadsToTheSameExperiment) {
  TempDir dir;
  writeFile(dir.file("plans/a.json"), houseExpo(4, 3));
  const std::string text =
      "maps:\n  - {files: \"plans/*.json\"}\n  - {generate: simple, seeds: "
      "[1, 2]}\n" +
      std::string(kTail);
  writeFile(dir.file("exp.yaml"), text);
  const ExperimentSpec spec = loadExperiment(dir.file("exp.yaml"));
  const std::string copy = experimentFileCopy(spec, text);
  EXPECT_NE(copy.find("simple@2"), std::string::npos) << copy;
  writeFile(dir.file("elsewhere/experiment.yaml"), copy);
  const ExperimentSpec again = loadExperiment(dir.file("elsewhere/experiment.yaml"));
  EXPECT_EQ(experimentHash(again), experimentHash(spec));
  const auto a = enumerateRuns(spec), b = enumerateRuns(again);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(runDirName(a[i]), runDirName(b[i]));
    EXPECT_EQ(a[i].seed, b[i].seed);
  }
  // Anything that changes the runs changes the hash.
  ExperimentSpec other = spec;
  other.starts = 2;
  EXPECT_NE(experimentHash(other), experimentHash(spec));
  other = spec;
  applySetting(other.config, "robot.max_wheel_speed_mps", "0.9");
  EXPECT_NE(experimentHash(other), experimentHash(spec));
}

TEST(Shards, ContiguousSlicesOfAboutEqualCost) {
  // Map areas 1, 1, 1, 1, 8 (runs of two strategies each): by cost, not by count, the large
  // map's two runs make one shard and the eight small ones the other.
  std::vector<double> costs = {1, 1, 1, 1, 1, 1, 1, 1, 8, 8};
  const std::vector<int> two = assignShards(costs, 2);
  EXPECT_EQ(two, (std::vector<int>{0, 0, 0, 0, 0, 0, 0, 0, 1, 1}));
  // Every shard a contiguous slice; each costs about total / N (within the largest run).
  costs.clear();
  for (int m = 0; m < 200; ++m) {
    for (int s = 0; s < 4; ++s) costs.push_back(1.0 + (m * 37 % 11));
  }
  const double total = std::accumulate(costs.begin(), costs.end(), 0.0);
  for (const int n : {1, 2, 3, 7, 64}) {
    const std::vector<int> shard = assignShards(costs, n);
    std::vector<double> cost(static_cast<std::size_t>(n), 0.0);
    for (std::size_t i = 0; i < costs.size(); ++i) {
      if (i > 0) {
        EXPECT_GE(shard[i], shard[i - 1]);
      }
      cost[static_cast<std::size_t>(shard[i])] += costs[i];
    }
    for (const double c : cost) EXPECT_NEAR(c, total / n, 11.0 + 1e-9) << n << " shards";
    EXPECT_EQ(shard, assignShards(costs, n));  // deterministic
  }
  EXPECT_EQ(parseShard("3/4").index, 3);
  EXPECT_EQ(parseShard("3/4").count, 4);
  for (const char* bad : {"4/4", "-1/2", "1", "1/0", "a/b", "1/2x", ""})
    EXPECT_THROW(parseShard(bad), InputError) << bad;
}

TEST(Runner, HoldsAtMostOneWorldPerWorkerAndLoadsEachMapOnce) {
  TempDir dir;
  writeFile(dir.file("exp.yaml"),
            "maps:\n  - {generate: simple, seeds: [1, 12]}\nstarts: 2\nseed: 3\nstrategies: [crs, "
            "cr]\nmap:\n  resolution_m: 0.1\n");
  const ExperimentSpec spec = loadExperiment(dir.file("exp.yaml"));
  for (const int jobs : {1, 2}) {
    BenchOptions options;
    options.jobs = jobs;
    BenchStats stats;
    const auto records =
        runExperiment(spec, dir.file("out" + std::to_string(jobs)), options, &stats);
    EXPECT_EQ(records.size(), 12u * 2 * 2);
    EXPECT_EQ(stats.worlds_loaded, 12u);
    EXPECT_GE(stats.peak_worlds, 1u);
    EXPECT_LE(stats.peak_worlds, static_cast<std::size_t>(jobs));
  }
  // A shard loads only its own maps.
  BenchOptions options;
  options.jobs = 2;
  options.shard = ShardSpec{1, 3};
  BenchStats stats;
  const auto records = runExperiment(spec, dir.file("shard1"), options, &stats);
  EXPECT_EQ(records.size(), 16u);
  EXPECT_EQ(stats.worlds_loaded, 4u);
  const ShardManifest m = readShardManifest(dir.file("shard1"));
  EXPECT_EQ(m.experiment_hash, experimentHash(spec));
  EXPECT_EQ(m.index, 1);
  EXPECT_EQ(m.count, 3);
  EXPECT_EQ(m.total_runs, 48u);
  ASSERT_EQ(m.runs.size(), 16u);
  EXPECT_EQ(m.runs.front(), "simple@5__crs__000");
}

}  // namespace
}  // namespace exsim
