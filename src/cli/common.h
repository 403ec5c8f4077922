#pragma once

#include <string>
#include <vector>

#include "grid/cell.h"
#include "sim/sim_config.h"

namespace exsim::cli {

/// Parses "X,Y,THETA" (metres, metres, radians); throws InputError naming 'what'.
Pose2 parsePose(const std::string& text, const std::string& what);
/// Defaults, then the YAML file (if any), then each key=value; validated.
SimConfig loadSimConfig(const std::string& config_file, const std::vector<std::string>& sets);

}  // namespace exsim::cli
