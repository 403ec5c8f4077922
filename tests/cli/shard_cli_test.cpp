// End-to-end tests of sharded benches: `exsim bench --shard I/N` then `exsim merge` gives the
// runs.csv one `exsim bench` writes (wall-time columns aside), a shard resumes on its own, a
// merge that does not add up exits 2 naming the runs, and a bench over a growing map
// collection keeps the same peak memory.

#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>
#include "cli/cli_runner.h"

namespace exsim {
namespace {

namespace fs = std::filesystem;

using exsim_cli_test::CliRun;
using exsim_cli_test::exsim;
using exsim_cli_test::readFile;
using exsim_cli_test::TempDir;
using exsim_cli_test::writeFile;

// The bundled HouseExpo-format plans, a small generated family and a bundled map.
std::string experiment() {
  return std::string("maps:\n  - lse-arena\n  - {files: \"") + EXSIM_SOURCE_DIR +
         "/maps/houseexpo/*.json\"}\n  - {generate: simple, seeds: [1, 3]}\n"
         "starts: 2\nseed: 9\nstrategies: [ssrg, srg, crs, cr]\nmap:\n  resolution_m: 0.1\n";
}

// runs.csv without its wall-time columns (planning_wall_s, wall_s), the rest byte for byte.
std::string runsCsvWithoutWall(const std::string& csv) {
  std::istringstream in(csv);
  std::string line, out;
  std::vector<bool> drop;
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::stringstream ss(line);
    std::string c;
    while (std::getline(ss, c, ',')) cells.push_back(c);
    if (drop.empty()) {
      for (const auto& n : cells) drop.push_back(n == "planning_wall_s" || n == "wall_s");
    }
    for (std::size_t i = 0; i < cells.size(); ++i) {
      if (i >= drop.size() || !drop[i]) out += cells[i] + ",";
    }
    out += "\n";
  }
  return out;
}

class ShardCli : public ::testing::Test {
 protected:
  void SetUp() override { writeFile(dir_.file("exp.yaml"), experiment()); }
  // Appended, not "'" + ...: GCC 12 warns (-Wrestrict, a false positive) on that once inlined.
  std::string exp() const { return std::string("'").append(dir_.file("exp.yaml")).append("'"); }
  CliRun bench(const std::string& args) {
    return exsim(dir_, "bench " + exp() + " --no-figures " + args);
  }
  TempDir dir_;
};

TEST_F(ShardCli, ShardsMergedEqualOneBench) {
  const CliRun whole = bench("--jobs 2 --out '" + dir_.file("whole") + "'");
  ASSERT_EQ(whole.code, 0) << whole.err;
  const std::string expected = runsCsvWithoutWall(readFile(dir_.file("whole/runs.csv")));
  ASSERT_EQ(std::count(expected.begin(), expected.end(), '\n'), 1 + 8 * 2 * 4);

  std::size_t runs = 0;
  for (int i = 0; i < 3; ++i) {
    const std::string out = dir_.file("s" + std::to_string(i));
    const CliRun r = bench("--jobs 1 --shard " + std::to_string(i) + "/3 --out '" + out + "'");
    ASSERT_EQ(r.code, 0) << r.err;
    const auto m = nlohmann::json::parse(readFile(out + "/shard.json"));
    EXPECT_EQ(m["shard"], i);
    EXPECT_EQ(m["shards"], 3);
    EXPECT_EQ(m["total_runs"], 64);
    runs += m["runs"].size();
    EXPECT_FALSE(fs::exists(out + "/figures"));  // the merge draws them
  }
  EXPECT_EQ(runs, 64u);
  const std::string dirs =
      "'" + dir_.file("s0") + "' '" + dir_.file("s1") + "' '" + dir_.file("s2") + "'";
  const CliRun merged = exsim(dir_, "merge '" + dir_.file("merged") + "' " + dirs);
  ASSERT_EQ(merged.code, 0) << merged.err;
  EXPECT_EQ(runsCsvWithoutWall(readFile(dir_.file("merged/runs.csv"))), expected);
  EXPECT_EQ(readFile(dir_.file("merged/summary.csv")), readFile(dir_.file("whole/summary.csv")));
  EXPECT_EQ(readFile(dir_.file("merged/experiment.yaml")),
            readFile(dir_.file("whole/experiment.yaml")));
  // The reference tours travel too: the same files as the whole bench wrote.
  std::size_t tours = 0;
  for (const auto& e : fs::directory_iterator(dir_.file("whole/reference"))) {
    const std::string name = e.path().filename().string();
    EXPECT_EQ(readFile(dir_.file("merged/reference/" + name)), readFile(e.path().string())) << name;
    ++tours;
  }
  EXPECT_GT(tours, 0u);
  // The expanded collection is listed in experiment.yaml.
  const std::string copy = readFile(dir_.file("merged/experiment.yaml"));
  for (const char* name : {"exsim-he-003.json", "simple@3", "lse-arena"})
    EXPECT_NE(copy.find(name), std::string::npos) << copy;
  EXPECT_TRUE(fs::exists(dir_.file("merged/figures/path_length.png")));
  const CliRun report = exsim(dir_, "report '" + dir_.file("merged") + "' --no-figures");
  ASSERT_EQ(report.code, 0) << report.err;
  EXPECT_NE(readFile(dir_.file("merged/report.md")).find("Runs found: 64 of 64"),
            std::string::npos);
}

TEST_F(ShardCli, IncompleteOrMixedShardsFailNamingTheRuns) {
  for (int i = 0; i < 2; ++i) {
    const CliRun r = bench("--jobs 2 --shard " + std::to_string(i) + "/2 --out '" +
                           dir_.file("s" + std::to_string(i)) + "'");
    ASSERT_EQ(r.code, 0) << r.err;
  }
  // One run of shard 1 lost, and shard 0 alone: both name exactly the missing runs.
  const auto manifest = nlohmann::json::parse(readFile(dir_.file("s1/shard.json")));
  const std::string lost = manifest["runs"][3];
  fs::remove(dir_.file("s1/runs/" + lost + "/run.json"));
  const CliRun partial = exsim(
      dir_, "merge '" + dir_.file("m1") + "' '" + dir_.file("s0") + "' '" + dir_.file("s1") + "'");
  EXPECT_EQ(partial.code, 2);
  EXPECT_NE(partial.err.find("1 missing:\n    " + lost + "\n"), std::string::npos) << partial.err;
  EXPECT_FALSE(fs::exists(dir_.file("m1")));  // nothing written

  const CliRun half = exsim(dir_, "merge '" + dir_.file("m2") + "' '" + dir_.file("s0") + "'");
  EXPECT_EQ(half.code, 2);
  EXPECT_NE(half.err.find("shards not given: 1/2"), std::string::npos) << half.err;
  for (const auto& run : manifest["runs"])
    EXPECT_NE(half.err.find("    " + run.get<std::string>()), std::string::npos) << run;

  // Shard 1 resumes on its own: only the lost run again, then the merge adds up.
  const CliRun resumed = bench("--jobs 2 --shard 1/2 --resume --out '" + dir_.file("s1") + "'");
  ASSERT_EQ(resumed.code, 0) << resumed.err;
  EXPECT_EQ(std::count(resumed.err.begin(), resumed.err.end(), '\n'), 1) << resumed.err;
  const CliRun ok = exsim(dir_, "merge '" + dir_.file("m3") + "' '" + dir_.file("s0") + "' '" +
                                    dir_.file("s1") + "' --no-figures");
  EXPECT_EQ(ok.code, 0) << ok.err;

  // A run found twice (one shard's copy put into another) is named with both places.
  fs::copy(dir_.file("s1/runs/" + lost), dir_.file("s0/runs/" + lost));
  const CliRun twice = exsim(
      dir_, "merge '" + dir_.file("m4") + "' '" + dir_.file("s0") + "' '" + dir_.file("s1") + "'");
  EXPECT_EQ(twice.code, 2);
  EXPECT_NE(twice.err.find("1 found twice:\n    " + lost + " (in "), std::string::npos)
      << twice.err;

  // A shard of another experiment (another seed) is refused.
  writeFile(dir_.file("other.yaml"), experiment() + "set: [robot.max_wheel_speed_mps=1.2]\n");
  const CliRun other =
      exsim(dir_, "bench '" + dir_.file("other.yaml") + "' --no-figures --shard 1/2 --out '" +
                      dir_.file("o1") + "'");
  ASSERT_EQ(other.code, 0) << other.err;
  const CliRun mixed = exsim(
      dir_, "merge '" + dir_.file("m5") + "' '" + dir_.file("s0") + "' '" + dir_.file("o1") + "'");
  EXPECT_EQ(mixed.code, 2);
  EXPECT_NE(mixed.err.find("shards of different experiments"), std::string::npos) << mixed.err;

  // Resuming a shard directory as another slice is refused.
  const CliRun wrong = bench("--jobs 1 --shard 0/2 --resume --out '" + dir_.file("s1") + "'");
  EXPECT_EQ(wrong.code, 2);
  EXPECT_NE(wrong.err.find("holds shard 1/2"), std::string::npos) << wrong.err;

  // Not a shard, a bad --shard.
  EXPECT_EQ(exsim(dir_, "merge '" + dir_.file("m6") + "' '" + dir_.file("nope") + "'").code, 2);
  const CliRun bad = bench("--shard 2/2 --out '" + dir_.file("b") + "'");
  EXPECT_EQ(bad.code, 2);
  EXPECT_NE(bad.err.find("--shard '2/2'"), std::string::npos) << bad.err;
}

// Peak resident memory of one `exsim ARGS` (kB), from wait4.
long peakRssKb(const std::vector<std::string>& args) {
  const pid_t pid = fork();
  if (pid == 0) {
    std::vector<char*> argv = {const_cast<char*>(EXSIM_BIN)};
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    freopen("/dev/null", "w", stdout);
    freopen("/dev/null", "w", stderr);
    execv(EXSIM_BIN, argv.data());
    _exit(127);
  }
  int status = 0;
  struct rusage usage {};
  wait4(pid, &status, 0, &usage);
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) return -1;
  return usage.ru_maxrss;
}

TEST_F(ShardCli, PeakMemoryStaysFlatAsTheCollectionGrows) {
#ifdef EXSIM_SANITIZED
  // ASan keeps freed memory in quarantine, so a dropped world still counts in the RSS.
  GTEST_SKIP() << "peak RSS is not meaningful under AddressSanitizer";
#endif
  // simple at 2 cm: 500 x 400 cells, about 2 MB a world; 48 worlds held at once would add
  // about 100 MB over 6.
  auto collection = [&](int maps) {
    const std::string file = dir_.file("c" + std::to_string(maps) + ".yaml");
    writeFile(file, "maps:\n  - {generate: simple, seeds: [1, " + std::to_string(maps) +
                        "]}\nstarts: 1\nseed: 1\nstrategies: [crs]\nmap:\n  resolution_m: 0.02\n");
    return peakRssKb({"bench", file, "--jobs", "2", "--no-figures", "--out",
                      dir_.file("out" + std::to_string(maps))});
  };
  const long small = collection(6);
  const long large = collection(48);
  ASSERT_GT(small, 0);
  ASSERT_GT(large, 0);
  EXPECT_LT(large - small, 16 * 1024)
      << "peak RSS " << small << " kB for 6 maps, " << large << " kB for 48";
}

}  // namespace
}  // namespace exsim
