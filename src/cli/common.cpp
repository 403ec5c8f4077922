#include "cli/common.h"

#include <charconv>
#include <cmath>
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

SimConfig loadSimConfig(const std::string& config_file, const std::vector<std::string>& sets) {
  SimConfig config;
  if (!config_file.empty()) loadConfigFile(config, config_file);
  applySettings(config, sets);
  config.validate();
  return config;
}

}  // namespace exsim::cli
