#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include "sim/simulation.h"

namespace exsim {

/// The start pose for 'seed' on 'world': uniform over cells where the robot (with the C-space
/// clearance of 'config') fits, in the largest such region, with a uniform heading.
Pose2 startForSeed(const World& world, const SimConfig& config, std::uint64_t seed);

/// Runs strategy 'strategy_id' (from the default registry) from 'start' to its end.
RunResult runExploration(std::shared_ptr<const World> world, const SimConfig& config,
                         const std::string& strategy_id, Pose2 start, RecordOptions record = {});

}  // namespace exsim
