#pragma once

#include <string>
#include <vector>

#include "grid/cell.h"
#include "grid/map_io.h"
#include "sim/sim_config.h"

namespace exsim::cli {

/// Parses "X,Y,THETA" (metres, metres, radians); throws InputError naming 'what'.
Pose2 parsePose(const std::string& text, const std::string& what);
/// 'v' with three decimals (positions in messages and summaries).
std::string fixed3(double v);

/// Loads 'map' for a command that puts a robot at 'pose' (plan, scan); throws InputError
/// naming --pose when the pose lies outside the map or in an occupied cell.
LoadedMap loadMapAtPose(const std::string& map, const MapLoadOptions& options, const Pose2& pose);

/// Defaults, then the YAML file (if any), then each key=value; validated.
SimConfig loadSimConfig(const std::string& config_file, const std::vector<std::string>& sets);

}  // namespace exsim::cli
