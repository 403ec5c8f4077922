#include "sim/sim_config.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

#include "grid/error.h"

namespace exsim {

double SimConfig::autoMaxCellM() const {
  return std::min(0.05, robot.radius_m / 3.0);
}

double autoSimResolution(double native_m, std::size_t cells, double max_cell_m,
                         std::size_t max_cells) {
  if (!(native_m > max_cell_m)) return native_m;
  // 1e-9: 0.5 / 0.05 is 10, not 10.000000000000002.
  auto k = static_cast<std::size_t>(std::ceil(native_m / max_cell_m - 1e-9));
  while (k > 1 &&
         static_cast<double>(cells) * static_cast<double>(k * k) > static_cast<double>(max_cells))
    --k;
  return native_m / static_cast<double>(k);
}

MappingConfig SimConfig::mapping(double resolution_m) const {
  MappingConfig m;
  m.robot_radius_m = robot.radius_m + std::max(clearance_margin_m, std::sqrt(2.0) * resolution_m);
  m.frontier = frontier;
  return m;
}

std::vector<Vec2> parseArea(const std::string& text, const std::string& where) {
  std::vector<Vec2> poly;
  if (text.empty()) return poly;
  auto fail = [&]() -> std::vector<Vec2> {
    throw InputError((where.empty() ? std::string() : where + ": ") + "exploration.area: '" + text +
                     "': expected a box x0,y0,x1,y1 (x0 < x1, y0 < y1) or a polygon "
                     "x1,y1;x2,y2;x3,y3;... of at least 3 points, in metres");
  };
  auto numbers = [&](const std::string& part) {
    std::vector<double> out;
    std::stringstream ss(part);
    std::string item;
    while (std::getline(ss, item, ',')) {
      std::size_t used = 0;
      double v = 0.0;
      try {
        v = std::stod(item, &used);
      } catch (const std::exception&) {
        fail();
      }
      while (used < item.size() && std::isspace(static_cast<unsigned char>(item[used]))) ++used;
      if (used != item.size() || !std::isfinite(v)) fail();
      out.push_back(v);
    }
    return out;
  };
  if (text.find(';') == std::string::npos) {
    const std::vector<double> b = numbers(text);
    if (b.size() != 4 || !(b[0] < b[2]) || !(b[1] < b[3])) return fail();
    return {{b[0], b[1]}, {b[2], b[1]}, {b[2], b[3]}, {b[0], b[3]}};
  }
  std::stringstream ss(text);
  std::string point;
  while (std::getline(ss, point, ';')) {
    const std::vector<double> xy = numbers(point);
    if (xy.size() != 2) return fail();
    poly.push_back({xy[0], xy[1]});
  }
  if (poly.size() < 3) return fail();
  return poly;
}

std::vector<Vec2> ExplorationConfig::areaPolygon() const {
  return parseArea(area, "");
}

StrategyParams SimConfig::strategyParams(const std::string& id) const {
  const auto it = strategies.find(id);
  if (it != strategies.end()) return it->second;
  return defaultStrategyRegistry().defaultParams(id);
}

std::unique_ptr<Strategy> makeStrategy(const std::string& id, const SimConfig& config) {
  const StrategyParams p = config.strategyParams(id);
  return defaultStrategyRegistry().create(id, &p);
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
  (void)exploration.areaPolygon();  // throws naming the key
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
  out.push_back(
      {"map.resolution_m",
       &c.map.resolution_m,
       "Simulation resolution: auto = the map's own unless coarser than min(0.05 m, "
       "robot radius / 3), then its cells split evenly to that; native (0) = the map's "
       "own; a number resamples [m]",
       0.0,
       10.0,
       {},
       {{"auto", MapOptions::kAutoResolution}, {"native", MapOptions::kNativeResolution}}});
  out.push_back({"map.unknown_as",
                 &c.map.unknown_as,
                 "What unknown map pixels become",
                 0,
                 0,
                 {"occupied", "free"}});
  ExplorationConfig& e = c.exploration;
  out.push_back({"exploration.area", &e.area,
                 "Exploration area: '' (all), box x0,y0,x1,y1 or polygon x,y;x,y;... [m]"});
  out.push_back({"exploration.return_home", &e.return_home,
                 "After the last goal, drive back to the start (timed apart)"});
  out.push_back({"exploration.max_goal_failures", &e.max_goal_failures,
                 "Contacts or follow failures in a row (no progress between) that abandon a goal",
                 1, 1000});
  out.push_back({"exploration.goal_no_progress_s", &e.goal_no_progress_s,
                 "A goal the robot has not come closer to for this long is abandoned [s]", 1e-3,
                 1e7});
  out.push_back({"exploration.blacklist_s", &e.blacklist_s,
                 "An abandoned goal is barred this long, or until the map near it changes [s]",
                 1e-3, 1e7});
  out.push_back({"exploration.blacklist_radius_m", &e.blacklist_radius_m,
                 "Radius barred around an abandoned goal, 0 = the robot's diameter [m]", 0.0, 1e3});
  // strategy.<id>.<key> for every registered strategy that is not driven by hand.
  const StrategyRegistry& registry = defaultStrategyRegistry();
  for (const std::string& id : registry.ids()) {
    const StrategyInfo& info = registry.info(id);
    if (info.manual) continue;
    auto it = c.strategies.find(id);
    if (it == c.strategies.end()) it = c.strategies.emplace(id, registry.defaultParams(id)).first;
    StrategyParams& p = it->second;
    const std::string k = "strategy." + id + ".";
    out.push_back({k + "stop_at_goal", &p.timing.stop_at_goal,
                   "On reaching the goal: stop and scan (false: replan at once)"});
    out.push_back({k + "replan_when_goal_explored", &p.timing.replan_when_goal_explored,
                   "Replan when the goal's frontier is explored en route (false: keep going)"});
    for (const StrategyParamSpec& spec : info.params)
      out.push_back({k + spec.key, &p.values[spec.key], spec.doc, spec.min, spec.max});
  }
  return out;
}

namespace {

// Settings applied one after the other to one config. The parameter list (some 150 keys with
// their docs) is described once, on the first key that needs it, not once per setting: its
// pointers stay valid, since a setting only writes through them and a scanner preset assigns
// the scanner in place. Loading a config of N keys was O(N^2) in building that list.
class SettingApplier {
 public:
  explicit SettingApplier(SimConfig& config) : config_(config) {}

  void apply(const std::string& key, const std::string& value, const std::string& where) {
    if (key == "scanner.preset") {
      config_.scanner = scannerPreset(value);
      return;
    }
    if (key == "exploration.area") (void)parseArea(value, where);
    if (!described_) {
      params_ = describeParameters(config_);
      described_ = true;
    }
    setParameter(params_, key, value, where);
  }

 private:
  SimConfig& config_;
  ParameterList params_;
  bool described_ = false;
};

}  // namespace

void applySetting(SimConfig& config, const std::string& key, const std::string& value,
                  const std::string& where) {
  SettingApplier(config).apply(key, value, where);
}

void applySettings(SimConfig& config, const std::vector<std::string>& key_values) {
  SettingApplier applier(config);
  for (const auto& kv : key_values) {
    const auto eq = kv.find('=');
    if (eq == std::string::npos || eq == 0) {
      throw InputError("--set '" + kv +
                       "': expected key=value, e.g. robot.max_wheel_speed_mps=0.8");
    }
    applier.apply(kv.substr(0, eq), kv.substr(eq + 1), "--set");
  }
}

namespace {

// exploration.area given as a YAML list: [x0, y0, x1, y1] or [[x, y], [x, y], ...].
std::string areaText(const YAML::Node& seq, const std::string& where) {
  const std::string at = where + ":" + std::to_string(seq.Mark().line + 1);
  std::string text;
  bool points = seq.size() > 0 && seq[0].IsSequence();
  for (std::size_t i = 0; i < seq.size(); ++i) {
    const YAML::Node& item = seq[i];
    if (points) {
      if (!item.IsSequence() || item.size() != 2 || !item[0].IsScalar() || !item[1].IsScalar())
        throw InputError(at + ": exploration.area: expected [x, y] points");
      if (i > 0) text += ';';
      text += item[0].as<std::string>();
      text += ',';
      text += item[1].as<std::string>();
    } else {
      if (!item.IsScalar())
        throw InputError(at + ": exploration.area: expected [x0, y0, x1, y1] or [[x, y], ...]");
      if (i > 0) text += ',';
      text += item.as<std::string>();
    }
  }
  (void)parseArea(text, at);
  return text;
}

// More settings than any config has keys many times over (it has under 100): the sign of
// aliases repeating a section inside itself (a "billion laughs" file), which would expand
// without end. (10000 until the fuzz campaign: every mutated bomb flattened 10000 nodes.)
constexpr std::size_t kMaxSettings = 1000;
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
    if (key == "exploration.area" && kv.second.IsSequence()) {
      out.emplace_back(key, YAML::Node(areaText(kv.second, where)));
    } else if (kv.second.IsMap()) {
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
  SettingApplier applier(config);
  for (const auto& [key, node] : entries) {
    if (key == "scanner.preset") applier.apply(key, node.as<std::string>(), where);
  }
  for (const auto& [key, node] : entries) {
    if (key == "scanner.preset") continue;
    const std::string at = where + ":" + std::to_string(node.Mark().line + 1);
    applier.apply(key, node.as<std::string>(), at);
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

std::string configToYaml(const SimConfig& config, const std::vector<std::string>& strategy_ids) {
  SimConfig copy = config;
  const ParameterList params = describeParameters(copy);
  std::map<std::string, std::string> docs;
  for (const auto& p : params) docs[p.key] = p.doc;
  // Group keys by their top-level section, sections in order of first appearance.
  std::vector<std::string> sections;
  std::map<std::string, std::vector<std::pair<std::string, std::string>>> by_section;
  auto listed = [&](const std::string& key) {
    if (strategy_ids.empty() || key.rfind("strategy.", 0) != 0) return true;
    for (const auto& id : strategy_ids) {
      if (key.rfind("strategy." + id + ".", 0) == 0) return true;
    }
    return false;
  };
  for (const auto& [key, value] : configEntries(config)) {
    if (!listed(key)) continue;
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
