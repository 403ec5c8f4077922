// Explores the bundled 'simple' map for a minute of simulated time with an installed exsim.
#include <exsim/experiment/single_run.h>
#include <exsim/grid/error.h>
#include <exsim/sim/simulation.h>
#include <exsim/strategy/strategy.h>
#include <cstdio>

int main() {
  try {
    exsim::SimConfig config;
    config.limits.time_limit_s = 60.0;
    const auto world = exsim::loadWorld("simple", config.map);
    const exsim::Pose2 start = exsim::startForSeed(*world, config, 7);
    const exsim::RunResult r = exsim::runExploration(world, config, "ssrg", start);
    std::printf("consumer: map %s, %zu strategies, status %s, path %.2f m, explored %.2f m2\n",
                r.map.c_str(), exsim::defaultStrategyRegistry().ids().size(),
                exsim::runStatusName(r.status), r.metrics.path_length_m,
                r.metrics.explored_area_m2);
    return r.metrics.explored_area_m2 > 1.0 ? 0 : 1;
  } catch (const exsim::InputError& e) {
    std::fprintf(stderr, "consumer: %s\n", e.what());
    return 2;
  }
}
