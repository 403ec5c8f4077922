// Real-time factor of whole explorations: issue 5's speed target is >= 1000x on one core for
// the paper's strategies on office-cluttered at 1 cm (issue 19: 3000x, and 1000x for the
// baselines). Each iteration explores the map once from the
// start of seed 1 (the same start for every strategy). Counters: simulated seconds per wall
// second, and the share of the wall time spent in planning (the rest is the per-tick work:
// beam, map update, guard, control). 'simple' is the small-map baseline of the same run.
#include <benchmark/benchmark.h>

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "bare_beam.h"
#include "experiment/single_run.h"
#include "mapping/knowledge_map.h"
#include "sensor/scanner.h"
#include "sim/simulation.h"

namespace exsim {
namespace {

// The map as exsim run loads it with 'config': map.resolution_m (auto) with the robot's
// bound min(0.05 m, radius / 3), not a fixed 5 cm.
std::shared_ptr<const World> world(const std::string& name, const SimConfig& config) {
  static std::map<std::string, std::shared_ptr<const World>> worlds;
  auto& w = worlds[name];
  if (!w) w = loadWorld(name, config);
  return w;
}

void BM_Explore(benchmark::State& state, const char* map, const char* strategy) {
  const SimConfig config;
  const auto w = world(map, config);
  const Pose2 start = startForSeed(*w, config, 1);
  double sim_s = 0.0, wall_s = 0.0, planning_s = 0.0;
  for (auto _ : state) {
    const RunResult r = runExploration(w, config, strategy, start);
    if (r.status != RunStatus::Complete) state.SkipWithError("exploration did not complete");
    sim_s += r.metrics.exploration_time_s;
    wall_s += r.metrics.wall_s;
    planning_s += r.metrics.planning_wall_s;
  }
  state.counters["real_time_factor"] = wall_s > 0.0 ? sim_s / wall_s : 0.0;
  state.counters["planning_share"] = wall_s > 0.0 ? planning_s / wall_s : 0.0;
}

BENCHMARK_CAPTURE(BM_Explore, simple_ssrg, "simple", "ssrg")
    ->Unit(benchmark::kSecond)
    ->Iterations(1);
BENCHMARK_CAPTURE(BM_Explore, office_cluttered_ssrg, "office-cluttered", "ssrg")
    ->Unit(benchmark::kSecond)
    ->Iterations(1);
BENCHMARK_CAPTURE(BM_Explore, office_cluttered_srg, "office-cluttered", "srg")
    ->Unit(benchmark::kSecond)
    ->Iterations(1);
BENCHMARK_CAPTURE(BM_Explore, office_cluttered_crs, "office-cluttered", "crs")
    ->Unit(benchmark::kSecond)
    ->Iterations(1);
BENCHMARK_CAPTURE(BM_Explore, office_cluttered_cr, "office-cluttered", "cr")
    ->Unit(benchmark::kSecond)
    ->Iterations(1);
// The literature's baselines (issue 15) on the same start: their decisions flood the path
// distance field and cast gain rays, so they are slower than the paper's four.
BENCHMARK_CAPTURE(BM_Explore, office_cluttered_nearest_euclid, "office-cluttered", "nearest-euclid")
    ->Unit(benchmark::kSecond)
    ->Iterations(1);
BENCHMARK_CAPTURE(BM_Explore, office_cluttered_info_gain, "office-cluttered", "info-gain")
    ->Unit(benchmark::kSecond)
    ->Iterations(1);
BENCHMARK_CAPTURE(BM_Explore, office_cluttered_cost_utility, "office-cluttered", "cost-utility")
    ->Unit(benchmark::kSecond)
    ->Iterations(1);
BENCHMARK_CAPTURE(BM_Explore, office_cluttered_random_frontier, "office-cluttered",
                  "random-frontier")
    ->Unit(benchmark::kSecond)
    ->Iterations(1);

// Beam marking on the beams of a whole exploration, against the bare Bresenham writer on the
// same beams: issue 19's beam target on a run's beams. BM_MarkBeams_* (mapping_bench.cpp) fire
// from fixed poses in a hall, where beams at new angles find a few new cells each; a run's
// beams enter unknown space as the robot drives, and a prefetch tuned to the first did not
// serve the second. The beams: office-cluttered (1 cm), ssrg from seed 1's start, one a tick
// from each recorded pose (tick k fires beam k, as the simulation's scanner does), replayed
// into a fresh map; the map's construction is not timed.
struct RunBeams {
  std::shared_ptr<const World> world;
  std::vector<Vec2> origin;
  std::vector<double> angle;
};

const RunBeams& runBeams() {
  static const RunBeams beams = [] {
    RunBeams b;
    const SimConfig config;
    b.world = world("office-cluttered", config);
    const RunResult r = runExploration(b.world, config, "ssrg", startForSeed(*b.world, config, 1));
    const RotatingScanner scanner(config.scanner);
    for (std::size_t k = 0; k < r.trajectory.size(); ++k) {
      const Pose2& p = r.trajectory[k].pose;
      b.origin.push_back({p.x, p.y});
      b.angle.push_back(p.theta + scanner.beamAngle(static_cast<std::int64_t>(k)));
    }
    return b;
  }();
  return beams;
}

void BM_MarkBeams_RunReplay(benchmark::State& state) {
  const RunBeams& b = runBeams();
  const SimConfig config;
  const MappingConfig mapping = config.mapping(b.world->truth.geometry().resolution);
  std::size_t visited = 0, changed = 0;
  for (auto _ : state) {
    state.PauseTiming();
    auto map = std::make_unique<KnowledgeMap>(b.world->truth.geometry(), mapping);
    state.ResumeTiming();
    for (std::size_t k = 0; k < b.origin.size(); ++k) {
      const BeamResult r = map->scanBeam(b.world->truth, b.origin[k], b.angle[k], config.scanner);
      visited += r.visited;
      changed += r.changed;
    }
    state.PauseTiming();
    map.reset();
    state.ResumeTiming();
  }
  state.counters["beams"] = static_cast<double>(b.origin.size());
  state.counters["cells"] =
      benchmark::Counter(static_cast<double>(visited), benchmark::Counter::kIsRate);
  state.counters["changed_share"] =
      visited > 0 ? static_cast<double>(changed) / static_cast<double>(visited) : 0.0;
}
BENCHMARK(BM_MarkBeams_RunReplay)->Unit(benchmark::kMillisecond);

void BM_BareBresenham_RunReplay(benchmark::State& state) {
  const RunBeams& b = runBeams();
  const SimConfig config;
  std::size_t visited = 0;
  for (auto _ : state) {
    state.PauseTiming();
    std::vector<std::uint8_t> bytes(b.world->truth.size(), 0);
    state.ResumeTiming();
    for (std::size_t k = 0; k < b.origin.size(); ++k)
      visited +=
          bareBeam(b.world->truth, bytes, b.origin[k], b.angle[k], config.scanner.max_range_m);
    benchmark::DoNotOptimize(bytes.data());
  }
  state.counters["cells"] =
      benchmark::Counter(static_cast<double>(visited), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_BareBresenham_RunReplay)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace exsim
