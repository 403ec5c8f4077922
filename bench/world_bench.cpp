// World preparation and memory (issue 19): what a run pays before its first tick, and the
// bytes per map cell a run keeps resident.
//
// BM_LoadMap: loading (generating) the map at its simulated resolution. BM_PrepareWorld: the
// world's components and distance transform. BM_StartCandidates and BM_Reachable: the start
// candidates and the reachable observable area of seed 1's start, which each run on a fresh
// world computes once. BM_PrepShare runs all of it and then the exploration (ssrg, seed 1):
// counter prep_share is the preparation's share of the wall time of the whole (target
// <= 0.1). BM_RunMemory explores once and reports the peak resident memory the world and the
// run added, per map cell (counter bytes_per_cell, target <= 10), from the kernel's
// high-water mark, which it resets first (/proc/self/clear_refs).
#include <benchmark/benchmark.h>

#include <malloc.h>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <memory>
#include <string>

#include "experiment/single_run.h"
#include "grid/map_io.h"
#include "sim/simulation.h"

namespace exsim {
namespace {

using Clock = std::chrono::steady_clock;

double seconds(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double>(b - a).count();
}

// A line "<key> <kB> kB" of /proc/self/status, in bytes (0 if not found).
double procStatusBytes(const char* key) {
  std::ifstream in("/proc/self/status");
  std::string line;
  const std::string k = key;
  while (std::getline(in, line)) {
    if (line.compare(0, k.size(), k) == 0) return 1024.0 * std::stod(line.substr(k.size()));
  }
  return 0.0;
}

// Resets the kernel's peak-RSS mark (VmHWM) to the current RSS; false if not supported.
bool resetPeakRss() {
  std::ofstream out("/proc/self/clear_refs");
  out << "5";
  return static_cast<bool>(out.flush());
}

void BM_LoadMap(benchmark::State& state, const char* map) {
  for (auto _ : state) {
    benchmark::DoNotOptimize(loadMap(map, MapLoadOptions{}));
  }
}

void BM_PrepareWorld(benchmark::State& state, const char* map) {
  const SimConfig config;
  const auto base = loadWorld(map, config);
  for (auto _ : state) {
    state.PauseTiming();
    TruthMap truth = base->truth;
    state.ResumeTiming();
    benchmark::DoNotOptimize(World::prepare(map, map, std::move(truth)));
  }
  state.counters["cells"] = static_cast<double>(base->truth.size());
}

void BM_StartCandidates(benchmark::State& state, const char* map) {
  const SimConfig config;
  const auto w = loadWorld(map, config);
  const double radius = config.mapping(w->truth.geometry().resolution).robot_radius_m +
                        w->truth.geometry().resolution;
  for (auto _ : state) benchmark::DoNotOptimize(startCandidates(*w, radius));
}

void BM_Reachable(benchmark::State& state, const char* map) {
  const SimConfig config;
  const auto w = loadWorld(map, config);
  const Pose2 start = startForSeed(*w, config, 1);
  const GridGeometry& g = w->truth.geometry();
  for (auto _ : state) {
    state.PauseTiming();
    const auto fresh = World::prepare(map, map, w->truth);
    state.ResumeTiming();
    benchmark::DoNotOptimize(fresh->cachedReachable(g.toCell(start.x, start.y),
                                                    config.mapping(g.resolution).robot_radius_m,
                                                    config.scanner.max_range_m));
  }
}

void BM_PrepShare(benchmark::State& state, const char* map) {
  const SimConfig config;
  double prep_s = 0.0, run_s = 0.0;
  for (auto _ : state) {
    const auto t0 = Clock::now();
    const auto w = loadWorld(map, config);
    const Pose2 start = startForSeed(*w, config, 1);
    Simulation sim(w, config, makeStrategy("ssrg", config), start, RecordOptions{false, 1});
    const auto t1 = Clock::now();
    while (sim.step()) {
    }
    const auto t2 = Clock::now();
    if (sim.status() != RunStatus::Complete) state.SkipWithError("exploration did not complete");
    prep_s += seconds(t0, t1);
    run_s += seconds(t1, t2);
  }
  state.counters["prep_s"] = benchmark::Counter(prep_s, benchmark::Counter::kAvgIterations);
  state.counters["prep_share"] = prep_s + run_s > 0.0 ? prep_s / (prep_s + run_s) : 0.0;
}

void BM_RunMemory(benchmark::State& state, const char* map) {
  const SimConfig config;
  double bytes_per_cell = 0.0, peak_mb = 0.0;
  for (auto _ : state) {
    malloc_trim(0);  // what earlier benchmarks freed is not this run's
    const double rss0 = procStatusBytes("VmRSS:");
    if (!resetPeakRss()) state.SkipWithError("cannot reset the peak RSS (/proc/self/clear_refs)");
    std::size_t cells = 0;
    {
      const auto w = loadWorld(map, config);
      cells = w->truth.size();
      const Pose2 start = startForSeed(*w, config, 1);
      Simulation sim(w, config, makeStrategy("ssrg", config), start, RecordOptions{false, 1});
      while (sim.step()) {
      }
    }
    const double peak = procStatusBytes("VmHWM:") - rss0;
    bytes_per_cell = peak / static_cast<double>(cells);
    peak_mb = peak / 1e6;
  }
  state.counters["bytes_per_cell"] = bytes_per_cell;
  state.counters["peak_added_MB"] = peak_mb;
}

// Registered for every generated bundled map (the campus maps at their 5 cm).
const bool kRegistered = [] {
  for (const char* map :
       {"simple", "office-empty", "office-cluttered", "campus-roads", "campus-buildings"}) {
    const std::string m = map;
    benchmark::RegisterBenchmark(("BM_LoadMap/" + m).c_str(), BM_LoadMap, map)
        ->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark(("BM_PrepareWorld/" + m).c_str(), BM_PrepareWorld, map)
        ->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark(("BM_StartCandidates/" + m).c_str(), BM_StartCandidates, map)
        ->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark(("BM_Reachable/" + m).c_str(), BM_Reachable, map)
        ->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark(("BM_PrepShare/" + m).c_str(), BM_PrepShare, map)
        ->Unit(benchmark::kSecond)
        ->Iterations(1);
    benchmark::RegisterBenchmark(("BM_RunMemory/" + m).c_str(), BM_RunMemory, map)
        ->Unit(benchmark::kSecond)
        ->Iterations(1);
  }
  return true;
}();

}  // namespace
}  // namespace exsim
