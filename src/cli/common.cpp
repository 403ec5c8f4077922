#include "cli/common.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "grid/error.h"

namespace exsim::cli {

Pose2 parsePose(const std::string& text, const std::string& what) {
  std::vector<double> v;
  std::stringstream ss(text);
  std::string part;
  while (std::getline(ss, part, ',')) {
    double d = 0;
    auto [p, ec] = std::from_chars(part.data(), part.data() + part.size(), d);
    if (ec != std::errc() || p != part.data() + part.size() || !std::isfinite(d)) {
      throw InputError(what + " '" + text + "': expected X,Y,THETA as three numbers (m, m, rad)");
    }
    v.push_back(d);
  }
  if (v.size() != 3)
    throw InputError(what + " '" + text + "': expected X,Y,THETA as three numbers (m, m, rad)");
  return {v[0], v[1], v[2]};
}

std::string fixed3(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3f", v);
  return buf;
}

LoadedMap loadMapAtPose(const std::string& map, const MapLoadOptions& options, const Pose2& pose) {
  LoadedMap lm = loadMap(map, options);
  const GridGeometry& g = lm.truth.geometry();
  const Cell rc = g.toCell(pose.x, pose.y);
  if (!g.contains(rc)) {
    throw InputError("--pose: (" + fixed3(pose.x) + ", " + fixed3(pose.y) + ") lies outside map '" +
                     lm.name + "', which covers x in [" + fixed3(g.origin_x) + ", " +
                     fixed3(g.origin_x + g.widthM()) + "), y in [" + fixed3(g.origin_y) + ", " +
                     fixed3(g.origin_y + g.heightM()) + ") m");
  }
  if (lm.truth.at(rc) == CellState::Occupied) {
    throw InputError("--pose: (" + fixed3(pose.x) + ", " + fixed3(pose.y) +
                     ") is in an occupied cell (" + std::to_string(rc.x) + ", " +
                     std::to_string(rc.y) + ") of map '" + lm.name + "'; pick a free position");
  }
  return lm;
}

SimConfig loadSimConfig(const std::string& config_file, const std::vector<std::string>& sets) {
  SimConfig config;
  if (!config_file.empty()) loadConfigFile(config, config_file);
  applySettings(config, sets);
  config.validate();
  return config;
}

}  // namespace exsim::cli
