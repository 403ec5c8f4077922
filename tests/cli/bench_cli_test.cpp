// End-to-end tests of `exsim bench`, `exsim report` and `exsim render video` on a small
// experiment (the bundled lse-arena and a tiny map written here, 2 starts, 4 strategies):
// same results for any --jobs, a killed bench resumed to the same results with no partial
// file left, bad experiment files rejected before any run, and the report and video built
// from the bench directory alone.

#include <fcntl.h>
#include <gtest/gtest.h>

#include <signal.h>
#include <stdlib.h>
#include <sys/wait.h>
#include <unistd.h>
#include <algorithm>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>
#include "cli/cli_runner.h"

namespace exsim {
namespace {

namespace fs = std::filesystem;

using exsim_cli_test::CliRun;
using exsim_cli_test::exsim;
using exsim_cli_test::q;
using exsim_cli_test::readFile;
using exsim_cli_test::TempDir;
using exsim_cli_test::writeFile;

// A 3 x 2 m room at 5 cm (60 x 40 pixels) split by a wall with a doorway at the top.
void writeTinyMap(const TempDir& dir) {
  const int w = 60, h = 40;
  std::string pgm = "P5\n" + std::to_string(w) + " " + std::to_string(h) + "\n255\n";
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const bool border = x == 0 || y == 0 || x == w - 1 || y == h - 1;
      const bool wall = x == 30 && y >= 20;  // image rows 20.. = the lower 1 m of the world
      pgm += static_cast<char>(border || wall ? 0 : 254);
    }
  }
  writeFile(dir.file("tiny.pgm"), pgm);
  writeFile(dir.file("tiny.yaml"),
            "image: tiny.pgm\nresolution: 0.05\norigin: [0.0, 0.0, 0.0]\nnegate: 0\n"
            "occupied_thresh: 0.65\nfree_thresh: 0.196\n");
}

const char* kExperiment =
    "# a small experiment for the CLI tests\n"
    "maps: [lse-arena, tiny.yaml]\n"
    "starts: 2\n"
    "seed: 11\n"
    "strategies: [ssrg, srg, crs, cr]\n"
    "sim:\n"
    "  time_limit_s: 120\n";

// runs.csv without its wall-time columns (planning_wall_s, wall_s), line by line.
std::vector<std::string> withoutWallColumns(const std::string& csv) {
  std::vector<std::string> lines;
  std::istringstream in(csv);
  std::string line;
  std::vector<bool> drop;
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::stringstream ss(line);
    std::string c;
    while (std::getline(ss, c, ',')) cells.push_back(c);
    if (drop.empty()) {
      for (const auto& name : cells) drop.push_back(name == "planning_wall_s" || name == "wall_s");
    }
    std::string kept;
    for (std::size_t i = 0; i < cells.size(); ++i) {
      if (i < drop.size() && drop[i]) continue;
      kept += cells[i] + ",";
    }
    lines.push_back(kept);
  }
  return lines;
}

std::vector<fs::path> runDirs(const std::string& out) {
  std::vector<fs::path> dirs;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(fs::path(out) / "runs", ec)) dirs.push_back(e.path());
  return dirs;
}

class BenchCli : public ::testing::Test {
 protected:
  void SetUp() override {
    writeTinyMap(dir_);
    writeFile(dir_.file("exp.yaml"), kExperiment);
  }
  TempDir dir_;
};

TEST_F(BenchCli, SameResultsForAnyNumberOfJobs) {
  const CliRun one =
      exsim(dir_, "bench '" + dir_.file("exp.yaml") + "' --jobs 1 --out '" + dir_.file("j1") + "'");
  ASSERT_EQ(one.code, 0) << one.err;
  const CliRun two = exsim(dir_, "bench '" + dir_.file("exp.yaml") + "' --jobs 2 --out '" +
                                     dir_.file("j2") + "' --no-figures");
  ASSERT_EQ(two.code, 0) << two.err;
  const auto a = withoutWallColumns(readFile(dir_.file("j1/runs.csv")));
  const auto b = withoutWallColumns(readFile(dir_.file("j2/runs.csv")));
  ASSERT_EQ(a.size(), 1u + 2 * 2 * 4);  // header + maps x starts x strategies
  EXPECT_EQ(a, b);
  // The wall columns are really there (and were the only ones dropped).
  EXPECT_NE(readFile(dir_.file("j1/runs.csv")).find(",planning_wall_s,wall_s"), std::string::npos);
  // Abandoned goals and the way home (issue 15) are columns too.
  EXPECT_NE(
      readFile(dir_.file("j1/runs.csv")).find(",goals_abandoned,return_path_m,return_time_s,"),
      std::string::npos);
  EXPECT_EQ(readFile(dir_.file("j1/summary.csv")), readFile(dir_.file("j2/summary.csv")));
  // Every run has its reference tour and both competitive ratios (issue 17 §2), one tour per
  // map x start on disk.
  {
    const auto rows = withoutWallColumns(readFile(dir_.file("j1/runs.csv")));
    std::vector<std::string> header;
    std::stringstream hs(rows[0]);
    for (std::string c; std::getline(hs, c, ',');) header.push_back(c);
    const auto col = [&](const char* name) {
      return static_cast<std::size_t>(std::find(header.begin(), header.end(), name) -
                                      header.begin());
    };
    const std::size_t cp = col("competitive_ratio_path"), ct = col("competitive_ratio_time"),
                      ra = col("reachable_area_m2");
    ASSERT_LT(cp, header.size());
    ASSERT_LT(ct, header.size());
    ASSERT_LT(ra, header.size());
    for (std::size_t i = 1; i < rows.size(); ++i) {
      std::vector<std::string> cells;
      std::stringstream rs(rows[i]);
      for (std::string c; std::getline(rs, c, ',');) cells.push_back(c);
      ASSERT_GT(cells.size(), ct) << rows[i];
      EXPECT_GT(std::stod(cells[cp]), 0.0) << rows[i];
      EXPECT_GT(std::stod(cells[ct]), 0.0) << rows[i];
      EXPECT_GT(std::stod(cells[ra]), 0.0) << rows[i];
    }
    EXPECT_TRUE(fs::exists(dir_.file("j1/reference/lse-arena__000.json")));
    EXPECT_TRUE(fs::exists(dir_.file("j1/reference/tiny__001.json")));
  }

  // The experiment file travels with the results: bundled name kept, map path made absolute.
  const std::string copy = readFile(dir_.file("j1/experiment.yaml"));
  EXPECT_NE(copy.find("lse-arena"), std::string::npos);
  EXPECT_NE(copy.find(fs::path(dir_.file("tiny.yaml")).lexically_normal().string()),
            std::string::npos)
      << copy;
  // Figures: one trajectory figure per map, bars and coverage, PNG and SVG.
  for (const char* f : {"trajectories_lse-arena", "trajectories_tiny", "path_length",
                        "exploration_time", "coverage"}) {
    EXPECT_TRUE(fs::exists(dir_.file(std::string("j1/figures/") + f + ".png"))) << f;
    EXPECT_TRUE(fs::exists(dir_.file(std::string("j1/figures/") + f + ".svg"))) << f;
  }
  EXPECT_FALSE(fs::exists(dir_.file("j2/figures")));

  // The report rebuilds from the directory alone (moved away from the experiment file).
  fs::rename(dir_.file("j1"), dir_.file("moved"));
  const CliRun rep = exsim(dir_, "report '" + dir_.file("moved") + "'");
  ASSERT_EQ(rep.code, 0) << rep.err;
  const std::string md = readFile(dir_.file("moved/report.md"));
  EXPECT_NE(md.find("Runs found: 16 of 16"), std::string::npos) << md.substr(0, 800);
  EXPECT_NE(md.find("## The paper's findings, tested"), std::string::npos);
  for (const char* id : {"(a1)", "(a2)", "(a3)", "(b)", "(c1)", "(c2)", "(d)"})
    EXPECT_NE(md.find(std::string("### ") + id), std::string::npos) << id;
  EXPECT_NE(md.find("](figures/path_length.png)"), std::string::npos);
  // Linking the figures already drawn gives the same report as drawing them.
  ASSERT_EQ(exsim(dir_, "report '" + dir_.file("moved") + "' --no-figures").code, 0);
  EXPECT_EQ(readFile(dir_.file("moved/report.md")), md);
  // Every run's ending is counted: complete + timeout + stuck = 16.
  std::size_t complete = 0, timeout = 0, stuck = 0;
  ASSERT_EQ(std::sscanf(md.c_str() + md.find("- How they ended: "),
                        "- How they ended: %zu complete, %zu timeout, %zu stuck", &complete,
                        &timeout, &stuck),
            3);
  EXPECT_EQ(complete + timeout + stuck, 16u);
  EXPECT_EQ(exsim(dir_, "report '" + dir_.file("nope") + "'").code, 2);
  EXPECT_EQ(exsim(dir_, "report '" + dir_.file("moved/runs") + "'").code, 2);
}

TEST_F(BenchCli, KilledBenchResumesToTheSameResults) {
  const CliRun full = exsim(dir_, "bench '" + dir_.file("exp.yaml") + "' --jobs 1 --out '" +
                                      dir_.file("full") + "' --no-figures");
  ASSERT_EQ(full.code, 0) << full.err;

  const std::string out = dir_.file("killed");
  const std::string exp = dir_.file("exp.yaml");
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    const int devnull = open("/dev/null", O_WRONLY);
    dup2(devnull, STDOUT_FILENO);
    dup2(devnull, STDERR_FILENO);
    execl(EXSIM_BIN, EXSIM_BIN, "bench", exp.c_str(), "--jobs", "1", "--out", out.c_str(),
          "--no-figures", static_cast<char*>(nullptr));
    _exit(127);
  }
  // SIGKILL as soon as the first run directory is complete (its run.json exists).
  bool seen = false;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (!seen && std::chrono::steady_clock::now() < deadline) {
    for (const auto& d : runDirs(out)) seen = seen || fs::exists(d / "run.json");
    if (!seen) std::this_thread::sleep_for(std::chrono::microseconds(200));
  }
  kill(pid, SIGKILL);
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(seen);
  ASSERT_TRUE(WIFSIGNALED(status)) << "the bench finished before it could be killed";
  EXPECT_FALSE(fs::exists(fs::path(out) / "runs.csv"));
  std::size_t finished = 0;
  for (const auto& d : runDirs(out)) finished += fs::exists(d / "run.json");
  EXPECT_LT(finished, 16u);

  const CliRun resumed =
      exsim(dir_, "bench '" + exp + "' --jobs 2 --out '" + out + "' --resume --no-figures");
  ASSERT_EQ(resumed.code, 0) << resumed.err;
  EXPECT_EQ(withoutWallColumns(readFile(out + "/runs.csv")),
            withoutWallColumns(readFile(dir_.file("full/runs.csv"))));
  // Every run directory is whole, and no temporary file is left among the results.
  const auto dirs = runDirs(out);
  EXPECT_EQ(dirs.size(), 16u);
  for (const auto& d : dirs) {
    for (const char* f : {"run.json", "trajectory.csv", "timeline.csv", "events.csv"})
      EXPECT_TRUE(fs::exists(d / f)) << d << "/" << f;
    for (const auto& e : fs::directory_iterator(d))
      EXPECT_EQ(e.path().filename().string().find(".tmp"), std::string::npos) << e.path();
  }
  // The trajectories of resumed runs equal the uninterrupted ones byte for byte.
  for (const auto& d : dirs) {
    EXPECT_EQ(readFile((d / "trajectory.csv").string()),
              readFile(dir_.file("full/runs/" + d.filename().string() + "/trajectory.csv")))
        << d;
  }
}

// --no-reference skips the tours: the same runs, no DIR/reference/, empty ratio columns.
TEST_F(BenchCli, NoReferenceLeavesTheRatiosEmpty) {
  const CliRun r = exsim(dir_, "bench '" + dir_.file("exp.yaml") + "' --jobs 2 --out '" +
                                   dir_.file("noref") + "' --no-figures --no-reference");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_FALSE(fs::exists(dir_.file("noref/reference")));
  std::stringstream csv(readFile(dir_.file("noref/runs.csv")));
  std::string head, row;
  std::getline(csv, head);
  std::vector<std::string> header;
  std::stringstream hs(head);
  for (std::string c; std::getline(hs, c, ',');) header.push_back(c);
  const auto cp = static_cast<std::size_t>(
      std::find(header.begin(), header.end(), "competitive_ratio_path") - header.begin());
  ASSERT_LT(cp, header.size());
  std::size_t rows = 0;
  while (std::getline(csv, row)) {
    std::vector<std::string> cells;
    std::stringstream rs(row);
    for (std::string c; std::getline(rs, c, ',');) cells.push_back(c);
    ASSERT_GT(cells.size(), cp) << row;
    EXPECT_EQ(cells[cp], "") << row;
    ++rows;
  }
  EXPECT_EQ(rows, 16u);
}

TEST_F(BenchCli, BadExperimentFilesFailBeforeAnyRun) {
  struct Case {
    const char* name;
    std::string yaml;
    const char* key;
  };
  const std::string tail = "seed: 1\nstrategies: [ssrg]\n";
  const std::vector<Case> cases = {
      {"unknown_map", "maps: [no-such-map]\nstarts: 1\n" + tail, "maps"},
      {"unknown_strategy", "maps: [lse-arena]\nstarts: 1\nseed: 1\nstrategies: [ssrg, zigzag]\n",
       "strategies"},
      {"zero_starts", "maps: [lse-arena]\nstarts: 0\n" + tail, "starts"},
      {"starts_not_a_number", "maps: [lse-arena]\nstarts: ten\n" + tail, "starts"},
      {"seed_negative", "maps: [lse-arena]\nstarts: 1\nseed: -4\nstrategies: [ssrg]\n", "seed"},
      {"maps_not_a_list", "maps: 5\nstarts: 1\n" + tail, "maps"},
      {"missing_strategies", "maps: [lse-arena]\nstarts: 1\nseed: 1\n", "strategies"},
      {"bad_config_value", "maps: [lse-arena]\nstarts: 1\n" + tail + "sim:\n  time_limit_s: soon\n",
       "time_limit_s"},
  };
  for (const Case& c : cases) {
    const std::string file = dir_.file(std::string(c.name) + ".yaml");
    writeFile(file, c.yaml);
    const std::string out = dir_.file(std::string("out_") + c.name);
    const CliRun r = exsim(dir_, "bench '" + file + "' --out '" + out + "'");
    EXPECT_EQ(r.code, 2) << c.name << ": " << r.err;
    EXPECT_NE(r.err.find(file), std::string::npos) << c.name << ": " << r.err;
    EXPECT_NE(r.err.find(c.key), std::string::npos) << c.name << ": " << r.err;
    EXPECT_EQ(r.err.find("\n"), r.err.size() - 1) << c.name << ": one line: " << r.err;
    EXPECT_FALSE(fs::exists(out)) << c.name << ": nothing may be written before the runs";
  }
}

TEST_F(BenchCli, VideoOfABenchRunOfAMapFile) {
  const std::string out = dir_.file("b");
  const std::string exp = dir_.file("exp.yaml");
  // One start is enough here.
  std::string one = kExperiment;
  one.replace(one.find("starts: 2"), 9, "starts: 1");
  writeFile(exp, one);
  ASSERT_EQ(exsim(dir_, "bench '" + exp + "' --out '" + out + "' --no-figures").code, 0);
  const std::string run = out + "/runs/tiny__crs__000";
  ASSERT_TRUE(fs::exists(run + "/run.json"));
  // run.json names the map by its stem only; the video finds the file through experiment.yaml.
  const nlohmann::json j = nlohmann::json::parse(readFile(run + "/run.json"));
  EXPECT_EQ(j.at("map").get<std::string>(), "tiny");
  const double t = j.at("exploration_time_s").get<double>();

  const std::string mp4 = dir_.file("tiny.mp4");
  const CliRun r =
      exsim(dir_, "render video '" + run + "' --out '" + mp4 + "' --fps 5 --speed 10 --size 120");
  if (r.code == 2 && r.err.find("not found on PATH") != std::string::npos)
    GTEST_SKIP() << "ffmpeg not installed";
  ASSERT_EQ(r.code, 0) << r.err;
  const std::size_t frames = static_cast<std::size_t>(std::floor(t / 2.0 + 1e-9)) + 2;
  EXPECT_NE(r.out.find(std::to_string(frames) + " frames of 120x80"), std::string::npos) << r.out;
  EXPECT_GT(fs::file_size(mp4), 1000u);

  // Without ffmpeg on PATH: a clear error and exit code 2.
  const CliRun no = exsim(dir_, "render video '" + run + "' --out '" + dir_.file("x.mp4") + "'",
                          "PATH=/nonexistent");
  EXPECT_EQ(no.code, 2);
  EXPECT_NE(no.err.find("not found on PATH"), std::string::npos) << no.err;
  EXPECT_FALSE(fs::exists(dir_.file("x.mp4")));
}

}  // namespace
}  // namespace exsim
