#include "experiment/single_run.h"

#include "strategy/strategy.h"

namespace exsim {

Pose2 startForSeed(const World& world, const SimConfig& config, std::uint64_t seed) {
  // One cell more than the C-space radius, so the start cell is traversable once scanned.
  const double radius = config.mapping(world.truth.geometry().resolution).robot_radius_m +
                        world.truth.geometry().resolution;
  return drawStart(world, world.cachedStartCandidates(radius), seed);
}

RunResult runExploration(std::shared_ptr<const World> world, const SimConfig& config,
                         const std::string& strategy_id, Pose2 start, RecordOptions record) {
  Simulation sim(std::move(world), config, makeStrategy(strategy_id, config), start, record);
  return sim.run();
}

}  // namespace exsim
