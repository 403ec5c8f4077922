// Real-time factor of whole explorations: issue 5's speed target is >= 1000x on one core for
// the paper's strategies on office-cluttered at 1 cm (issue 19: 3000x, and 1000x for the
// baselines). Each iteration explores the map once from the
// start of seed 1 (the same start for every strategy). Counters: simulated seconds per wall
// second, and the share of the wall time spent in planning (the rest is the per-tick work:
// beam, map update, guard, control). 'simple' is the small-map baseline of the same run.
#include <benchmark/benchmark.h>

#include <map>
#include <memory>
#include <string>

#include "experiment/single_run.h"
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

}  // namespace
}  // namespace exsim
