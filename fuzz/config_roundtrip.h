#pragma once

// The property both config targets check: whatever a config was set to, `exsim config` prints
// YAML that loads back into the same configuration.
#include <cstdio>
#include <cstdlib>

#include "grid/error.h"
#include "sim/sim_config.h"

namespace exsim_fuzz {

inline void checkConfigRoundTrip(const exsim::SimConfig& config) {
  const std::string yaml = exsim::configToYaml(config);
  exsim::SimConfig back;
  try {
    exsim::loadConfigYaml(back, yaml, "configToYaml");
  } catch (const exsim::InputError& e) {
    std::fprintf(stderr, "configToYaml output does not load back: %s\n%s", e.what(), yaml.c_str());
    std::abort();
  }
  if (exsim::configEntries(back) != exsim::configEntries(config)) {
    std::fprintf(stderr, "configToYaml output loads back different values:\n%s", yaml.c_str());
    std::abort();
  }
}

}  // namespace exsim_fuzz
