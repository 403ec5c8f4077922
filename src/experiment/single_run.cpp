#include "experiment/single_run.h"

#include <cstdio>

#include "grid/error.h"
#include "strategy/strategy.h"

namespace exsim {

Pose2 startForSeed(const World& world, const SimConfig& config, std::uint64_t seed) {
  // One cell more than the C-space radius, so the start cell is traversable once scanned.
  const double radius = config.mapping(world.truth.geometry().resolution).robot_radius_m +
                        world.truth.geometry().resolution;
  const auto& candidates = world.cachedStartCandidates(radius);
  if (candidates.empty()) {
    // Say what the robot needs, and at which cells: on coarse forced cells the C-space radius
    // grows by a cell diagonal (SimConfig::mapping), which can close a small map entirely.
    char buf[160];
    std::snprintf(buf, sizeof buf, " (a start needs %.2f m of clearance at %g m cells)", radius,
                  world.truth.geometry().resolution);
    throw InputError("map '" + world.name + "': no free cell has room for the robot, cannot " +
                     "place a start" + buf);
  }
  return drawStart(world, candidates, seed);
}

RunResult runExploration(std::shared_ptr<const World> world, const SimConfig& config,
                         const std::string& strategy_id, Pose2 start, RecordOptions record) {
  Simulation sim(std::move(world), config, makeStrategy(strategy_id, config), start, record);
  return sim.run();
}

}  // namespace exsim
