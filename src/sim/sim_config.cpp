#include "sim/sim_config.h"

#include <yaml-cpp/yaml.h>

#include <fstream>
#include <map>
#include <sstream>

#include "grid/error.h"

namespace exsim {

MappingConfig SimConfig::mapping() const {
  MappingConfig m;
  m.robot_radius_m = robot.radius_m + clearance_margin_m;
  m.frontier = frontier;
  return m;
}

void SimConfig::validate() const {
  robot.validate();
  controller.validate();
  if (scanner.max_range_m <= scanner.min_range_m) {
    throw InputError("scanner.max_range_m must be greater than scanner.min_range_m");
  }
  if (map.unknown_as != "occupied" && map.unknown_as != "free") {
    throw InputError("map.unknown_as: expected occupied or free, got '" + map.unknown_as + "'");
  }
}

ParameterList describeParameters(SimConfig& c) {
  ParameterList out;
  describeParameters(c.robot, out);
  describeParameters(c.controller, out);
  describeParameters(c.scanner, out);
  describeParameters(c.frontier, out);
  describeParameters(c.search, out);
  describeParameters(c.smoothing, out);
  out.push_back({"planner.clearance_margin_m", &c.clearance_margin_m,
                 "Clearance added to the robot radius for the C-space [m]", 0.0, 1.0});
  describeParameters(c.guard, out);
  out.push_back({"sim.time_limit_s", &c.limits.time_limit_s,
                 "Simulated time after which a run ends 'timeout' [s]", 1e-3, 1e7});
  out.push_back({"sim.stuck_time_s", &c.limits.stuck_time_s,
                 "A run without new knowledge or motion for this long ends 'stuck' [s]", 1e-3,
                 1e7});
  out.push_back({"sim.contact_backoff_m", &c.limits.contact_backoff_m,
                 "Distance the robot backs off after a contact before following again [m]", 0.0,
                 5.0});
  out.push_back({"sim.timeline_period_s", &c.limits.timeline_period_s,
                 "Period of timeline samples [s]", 1e-3, 1e4});
  out.push_back({"map.resolution_m", &c.map.resolution_m,
                 "Simulation resolution, 0 = the map's own [m]", 0.0, 10.0});
  out.push_back({"map.unknown_as",
                 &c.map.unknown_as,
                 "What unknown map pixels become",
                 0,
                 0,
                 {"occupied", "free"}});
  return out;
}

void applySetting(SimConfig& config, const std::string& key, const std::string& value,
                  const std::string& where) {
  if (key == "scanner.preset") {
    config.scanner = scannerPreset(value);
    return;
  }
  const ParameterList params = describeParameters(config);
  setParameter(params, key, value, where);
}

void applySettings(SimConfig& config, const std::vector<std::string>& key_values) {
  for (const auto& kv : key_values) {
    const auto eq = kv.find('=');
    if (eq == std::string::npos || eq == 0) {
      throw InputError("--set '" + kv +
                       "': expected key=value, e.g. robot.max_wheel_speed_mps=0.8");
    }
    applySetting(config, kv.substr(0, eq), kv.substr(eq + 1), "--set");
  }
}

namespace {

// More settings than any config has keys many times over: the sign of aliases repeating a
// section inside itself (a "billion laughs" file), which would expand without end.
constexpr std::size_t kMaxSettings = 10000;
// Settings nest two levels deep (scanner.preset); an alias inside the section it names
// (a: &a {b: *a}) nests without end, and would overflow the stack first.
constexpr int kMaxDepth = 8;

std::string lineOf(const std::string& where, const YAML::Node& node) {
  return where + ":" + std::to_string(node.Mark().line + 1);
}

// A setting's name: a plain scalar, not a list or a map used as a key.
std::string keyText(const YAML::Node& key, const std::string& where) {
  if (!key.IsScalar()) throw InputError(lineOf(where, key) + ": expected a setting name as key");
  return key.Scalar();
}

void flatten(const YAML::Node& node, const std::string& prefix, const std::string& where,
             std::vector<std::pair<std::string, YAML::Node>>& out, std::size_t& visited,
             int depth = 0) {
  if (depth > kMaxDepth) {
    throw InputError(lineOf(where, node) + ": settings nested more than " +
                     std::to_string(kMaxDepth) + " levels deep under '" +
                     prefix.substr(0, prefix.find('.')) + "' (does an alias contain itself?)");
  }
  if (!node.IsMap()) {
    throw InputError(where + ":" + std::to_string(node.Mark().line + 1) +
                     ": expected a map of settings" +
                     (prefix.empty() ? "" : " under '" + prefix + "'"));
  }
  for (const auto& kv : node) {
    if (++visited > kMaxSettings) {
      throw InputError(lineOf(where, kv.first) + ": more than " + std::to_string(kMaxSettings) +
                       " settings (do aliases repeat a section?)");
    }
    const std::string key = (prefix.empty() ? "" : prefix + ".") + keyText(kv.first, where);
    if (kv.second.IsMap()) {
      flatten(kv.second, key, where, out, visited, depth + 1);
    } else if (kv.second.IsScalar()) {
      out.emplace_back(key, kv.second);
    } else {
      throw InputError(where + ":" + std::to_string(kv.second.Mark().line + 1) + ": " + key +
                       ": expected a single value");
    }
  }
}

}  // namespace

void loadConfigYaml(SimConfig& config, const std::string& text, const std::string& where,
                    const std::vector<std::string>& ignore_top) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw InputError(where + ":" + std::to_string(e.mark.line + 1) + ": invalid YAML: " + e.msg);
  }
  if (root.IsNull()) return;
  if (!root.IsMap()) throw InputError(where + ": expected a YAML map of settings at the top level");
  YAML::Node filtered(YAML::NodeType::Map);
  for (const auto& kv : root) {
    const std::string k = keyText(kv.first, where);
    bool skip = false;
    for (const auto& ig : ignore_top) skip = skip || ig == k;
    if (!skip) filtered[k] = kv.second;
  }
  std::vector<std::pair<std::string, YAML::Node>> entries;
  std::size_t visited = 0;
  flatten(filtered, "", where, entries, visited);
  // A preset resets the scanner, so it must come before any other scanner key.
  for (const auto& [key, node] : entries) {
    if (key == "scanner.preset") applySetting(config, key, node.as<std::string>(), where);
  }
  for (const auto& [key, node] : entries) {
    if (key == "scanner.preset") continue;
    const std::string at = where + ":" + std::to_string(node.Mark().line + 1);
    applySetting(config, key, node.as<std::string>(), at);
  }
}

void loadConfigFile(SimConfig& config, const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot open config file");
  std::stringstream ss;
  ss << in.rdbuf();
  loadConfigYaml(config, ss.str(), path);
}

std::vector<std::pair<std::string, std::string>> configEntries(const SimConfig& config) {
  SimConfig copy = config;  // parameters point into a mutable config
  std::vector<std::pair<std::string, std::string>> out;
  out.emplace_back("scanner.preset", copy.scanner.preset);
  for (const Parameter& p : describeParameters(copy)) out.emplace_back(p.key, parameterValue(p));
  return out;
}

std::string configToYaml(const SimConfig& config) {
  SimConfig copy = config;
  const ParameterList params = describeParameters(copy);
  std::map<std::string, std::string> docs;
  for (const auto& p : params) docs[p.key] = p.doc;
  // Group keys by their top-level section, sections in order of first appearance.
  std::vector<std::string> sections;
  std::map<std::string, std::vector<std::pair<std::string, std::string>>> by_section;
  for (const auto& [key, value] : configEntries(config)) {
    const std::string top = key.substr(0, key.find('.'));
    if (!by_section.count(top)) sections.push_back(top);
    by_section[top].emplace_back(key, value);
  }
  std::ostringstream os;
  for (const auto& top : sections) {
    os << top << ":\n";
    for (const auto& [key, value] : by_section[top]) {
      os << "  " << key.substr(top.size() + 1) << ": " << (value.empty() ? "\"\"" : value);
      const auto d = docs.find(key);
      if (d != docs.end() && !d->second.empty()) os << "  # " << d->second;
      os << "\n";
    }
  }
  return os.str();
}

}  // namespace exsim
