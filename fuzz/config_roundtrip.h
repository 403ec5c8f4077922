#pragma once

// The property both config targets check: whatever a config was set to, `exsim config` prints
// YAML that loads back into the same configuration.
#include <cstddef>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <string>
#include <unordered_set>
#include <utility>
#include <vector>

#include "grid/error.h"
#include "sim/sim_config.h"

namespace exsim_fuzz {

// The round trip is a YAML print and parse of every key (with its doc), several times the
// work of the input's own parse; most inputs that load give a configuration an earlier input
// gave (a mutation in a comment, a value written another way). Each distinct configuration is
// checked once per process, remembered by a 64-bit hash of its values (8 bytes, not the 3 KB
// of text: a long campaign stays far below -rss_limit_mb).
inline bool alreadyChecked(const std::vector<std::pair<std::string, std::string>>& entries) {
  static std::unordered_set<std::size_t> seen;
  std::string key;
  for (const auto& [k, v] : entries) key.append(k).append(1, '=').append(v).append(1, '\n');
  return !seen.insert(std::hash<std::string>{}(key)).second;
}

inline void checkConfigRoundTrip(const exsim::SimConfig& config) {
  if (alreadyChecked(exsim::configEntries(config))) return;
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
