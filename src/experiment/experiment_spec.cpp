#include "experiment/experiment_spec.h"

#include <glob.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include <nlohmann/json.hpp>

#include "grid/bundled_maps.h"
#include "grid/error.h"
#include "grid/map_generators.h"
#include "strategy/strategy.h"

namespace exsim {

namespace fs = std::filesystem;

namespace {

std::string at(const std::string& path, const YAML::Node& n) {
  return path + ":" + std::to_string(n.Mark().line + 1);
}

std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ull;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
  return x ^ (x >> 31);
}

std::vector<std::string> stringList(const YAML::Node& n, const std::string& path,
                                    const std::string& key) {
  if (!n.IsSequence() || n.size() == 0) {
    throw InputError(at(path, n) + ": " + key + ": expected a non-empty list");
  }
  std::vector<std::string> out;
  for (const auto& item : n) {
    if (!item.IsScalar())
      throw InputError(at(path, item) + ": " + key + ": expected a list of names");
    out.push_back(item.as<std::string>());
  }
  return out;
}

// The largest family one `generate:` entry may expand to (a typo guard, not a resource limit).
constexpr std::uint64_t kMaxFamilySize = 1000000;

std::uint64_t wholeNumber(const YAML::Node& n, const std::string& path, const std::string& key) {
  try {
    const std::string s = n.as<std::string>();
    std::size_t used = 0;
    const std::uint64_t v = std::stoull(s, &used);
    if (used != s.size() || s.find('-') != std::string::npos) throw std::invalid_argument(s);
    return v;
  } catch (const std::exception&) {
    throw InputError(at(path, n) + ": " + key + ": expected a non-negative whole number");
  }
}

// fs::exists without the exception: a name too long for the file system (ENAMETOOLONG) is
// not a file, not a filesystem_error out of exsim (found by the experiment fuzz target).
bool fileExists(const fs::path& p) {
  std::error_code ec;
  return fs::exists(p, ec);
}

const char* kEntryKinds =
    "expected a map name or file, {files: GLOB} or {generate: KIND, seeds: [FIRST, LAST]}";

// One scalar `maps:` entry: a bundled name, "KIND@SEED", or a file (beside the experiment file
// first, then as given).
std::string scalarMap(const YAML::Node& item, const std::string& path, const fs::path& base) {
  const std::string m = item.as<std::string>();
  if (findBundledMap(m) || parseGeneratedMapName(m)) return m;
  if (fileExists(base / m)) return (base / m).string();
  if (fileExists(m)) return m;
  throw InputError(at(path, item) + ": maps: '" + m +
                   "' is neither a bundled map (exsim maps), a generated map (KIND@SEED) nor a "
                   "file");
}

// {files: GLOB}: the matching map files in name order, the glob relative to the experiment file.
std::vector<std::string> globMaps(const YAML::Node& item, const std::string& path,
                                  const fs::path& base) {
  const YAML::Node pattern_node = item["files"];
  if (!pattern_node.IsScalar())
    throw InputError(at(path, pattern_node) + ": maps: files: expected a glob (\"dir/*.json\")");
  const std::string pattern = pattern_node.as<std::string>();
  const fs::path full =
      fs::path(pattern).is_absolute() || base.empty() ? fs::path(pattern) : base / pattern;
  glob_t g{};
  const int rc = ::glob(full.c_str(), GLOB_NOSORT, nullptr, &g);
  std::vector<std::string> files;
  if (rc == 0) {
    for (std::size_t i = 0; i < g.gl_pathc; ++i) files.emplace_back(g.gl_pathv[i]);
  }
  ::globfree(&g);
  if (rc != 0 && rc != GLOB_NOMATCH)
    throw InputError(at(path, pattern_node) + ": maps: files: cannot read '" + full.string() + "'");
  // Byte order, not the locale's: the same list on every machine.
  std::sort(files.begin(), files.end());
  std::vector<std::string> out;
  for (const auto& f : files) {
    std::error_code ec;
    if (!fs::is_regular_file(f, ec)) continue;
    std::string ext = fs::path(f).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    if (ext != ".json" && ext != ".yaml" && ext != ".yml") {
      throw InputError(at(path, pattern_node) + ": maps: files: '" + f +
                       "' matches but is not a map file (expected .json HouseExpo or .yaml ROS "
                       "map_server)");
    }
    out.push_back(f);
  }
  if (out.empty()) {
    throw InputError(at(path, pattern_node) + ": maps: files: '" + pattern +
                     "' matches no map file (looked for " + full.string() + ")");
  }
  return out;
}

// {generate: KIND, seeds: [FIRST, LAST]} (or seeds: N for one map): KIND@FIRST .. KIND@LAST.
std::vector<std::string> generatedFamily(const YAML::Node& item, const std::string& path) {
  const YAML::Node kind_node = item["generate"];
  if (!kind_node.IsScalar())
    throw InputError(at(path, kind_node) + ": maps: generate: expected a map kind");
  MapKind kind;
  try {
    kind = parseMapKind(kind_node.as<std::string>());
  } catch (const InputError& e) {
    throw InputError(at(path, kind_node) + ": maps: generate: " + e.what());
  }
  const YAML::Node seeds = item["seeds"];
  if (!seeds) {
    throw InputError(at(path, item) +
                     ": maps: generate: missing 'seeds' (expected seeds: [FIRST, LAST])");
  }
  std::uint64_t first = 0, last = 0;
  if (seeds.IsScalar()) {
    first = last = wholeNumber(seeds, path, "maps: seeds");
  } else if (seeds.IsSequence() && seeds.size() == 2 && seeds[0].IsScalar() &&
             seeds[1].IsScalar()) {
    first = wholeNumber(seeds[0], path, "maps: seeds");
    last = wholeNumber(seeds[1], path, "maps: seeds");
  } else {
    throw InputError(at(path, seeds) +
                     ": maps: seeds: expected [FIRST, LAST] (inclusive) or one seed");
  }
  if (last < first) {
    throw InputError(at(path, seeds) + ": maps: seeds: [" + std::to_string(first) + ", " +
                     std::to_string(last) + "] is an empty range (expected FIRST <= LAST)");
  }
  if (last - first >= kMaxFamilySize) {
    throw InputError(at(path, seeds) + ": maps: seeds: more than " +
                     std::to_string(kMaxFamilySize) + " maps in one family");
  }
  std::vector<std::string> out;
  for (std::uint64_t s = first;; ++s) {
    out.push_back(generatedMapName(kind, s));
    if (s == last) break;
  }
  return out;
}

std::vector<std::string> expandMaps(const YAML::Node& list, const std::string& path,
                                    const fs::path& base) {
  if (!list.IsSequence() || list.size() == 0)
    throw InputError(at(path, list) + ": maps: expected a non-empty list");
  std::vector<std::string> maps;
  std::map<std::string, int> line_of_name;
  for (const auto& item : list) {
    std::vector<std::string> expanded;
    if (item.IsScalar()) {
      expanded.push_back(scalarMap(item, path, base));
    } else if (item.IsMap()) {
      for (const auto& kv : item) {
        // A list or a map as a key ({generate: K, seeds: 1,[2]}) is no key name: found by
        // the experiment fuzz target (YAML's BadConversion escaped as an internal error).
        if (!kv.first.IsScalar())
          throw InputError(at(path, kv.first) + ": maps: expected a key name; " + kEntryKinds);
        const std::string key = kv.first.as<std::string>();
        if (key != "files" && key != "generate" && key != "seeds") {
          throw InputError(at(path, kv.first) + ": maps: unknown key '" + key + "'; " +
                           kEntryKinds);
        }
      }
      if (item["files"] && item["generate"]) {
        throw InputError(at(path, item) + ": maps: an entry has either files: or generate:");
      }
      if (item["files"]) {
        if (item["seeds"])
          throw InputError(at(path, item) + ": maps: seeds: belongs to generate:, not files:");
        expanded = globMaps(item, path, base);
      } else if (item["generate"]) {
        expanded = generatedFamily(item, path);
      } else {
        throw InputError(at(path, item) + ": maps: unknown kind of entry; " + kEntryKinds);
      }
    } else {
      throw InputError(at(path, item) + ": maps: " + kEntryKinds);
    }
    for (const auto& m : expanded) {
      const std::string name = experimentMapName(m);
      const int line = item.Mark().line + 1;
      const auto [it, fresh] = line_of_name.emplace(name, line);
      if (!fresh) {
        throw InputError(at(path, item) + ": maps: two maps are named '" + name +
                         "' (the other from line " + std::to_string(it->second) +
                         "); their runs would share directories");
      }
      maps.push_back(m);
    }
  }
  return maps;
}

std::uint64_t fnv1a(const std::string& text) {
  std::uint64_t h = 0xcbf29ce484222325ull;
  for (const unsigned char c : text) {
    h ^= c;
    h *= 0x100000001b3ull;
  }
  return h;
}

bool plainName(const std::string& s) {
  if (s.empty() || s.size() > 40 || s.find("__") != std::string::npos) return false;
  return std::all_of(s.begin(), s.end(), [](unsigned char c) {
    return std::isalnum(c) || c == '_' || c == '-' || c == '.';
  });
}

std::string scalarText(const YAML::Node& n, const std::string& path, const std::string& key) {
  if (!n.IsScalar()) throw InputError(at(path, n) + ": " + key + ": expected a text");
  return n.as<std::string>();
}

void checkKeys(const YAML::Node& item, const std::string& path, const std::string& what,
               std::initializer_list<const char*> allowed) {
  for (const auto& kv : item) {
    const std::string key = kv.first.IsScalar() ? kv.first.as<std::string>() : std::string("?");
    if (std::find_if(allowed.begin(), allowed.end(), [&](const char* a) { return key == a; }) ==
        allowed.end()) {
      std::string list;
      for (const char* a : allowed) list += (list.empty() ? "" : ", ") + std::string(a);
      throw InputError(at(path, kv.first) + ": " + what + ": unknown key '" + key +
                       "', expected one of " + list);
    }
  }
}

// `variants:` — a list of {name: NAME, set: [key=value, ...]}, each applied over 'base'.
std::vector<ExperimentVariant> parseVariants(const YAML::Node& list, const std::string& path,
                                             const SimConfig& base) {
  if (!list.IsSequence() || list.size() == 0) {
    throw InputError(at(path, list) +
                     ": variants: expected a non-empty list of {name: NAME, set: [key=value]}");
  }
  std::vector<ExperimentVariant> out;
  for (const auto& item : list) {
    if (!item.IsMap())
      throw InputError(at(path, item) + ": variants: expected {name: NAME, set: [key=value]}");
    checkKeys(item, path, "variants", {"name", "set"});
    if (!item["name"]) throw InputError(at(path, item) + ": variants: missing 'name'");
    ExperimentVariant v;
    v.name = scalarText(item["name"], path, "variants: name");
    if (!plainName(v.name)) {
      throw InputError(at(path, item["name"]) + ": variants: name '" + v.name +
                       "': expected 1-40 letters, digits, '_', '-' or '.' (no '__'): it names "
                       "run directories");
    }
    for (const auto& other : out) {
      if (other.name == v.name)
        throw InputError(at(path, item["name"]) + ": variants: two variants are named '" + v.name +
                         "'");
    }
    v.config = base;
    if (const YAML::Node set = item["set"]) {
      if (!set.IsSequence())
        throw InputError(at(path, set) + ": variants: set: expected a list of key=value");
      for (const auto& kv_node : set) {
        const std::string kv = scalarText(kv_node, path, "variants: set");
        const auto eq = kv.find('=');
        if (eq == std::string::npos)
          throw InputError(at(path, kv_node) + ": variants: set: expected key=value, got '" + kv +
                           "'");
        applySetting(v.config, kv.substr(0, eq), kv.substr(eq + 1), at(path, kv_node));
        v.set.push_back(kv);
      }
    }
    try {
      v.config.validate();
    } catch (const InputError& e) {
      throw InputError(at(path, item) + ": variants: '" + v.name + "': " + e.what());
    }
    out.push_back(std::move(v));
  }
  return out;
}

std::vector<std::string> strategyGroup(const YAML::Node& n, const std::string& path,
                                       const std::string& key,
                                       const std::vector<std::string>& strategies) {
  std::vector<std::string> group = stringList(n, path, key);
  for (const auto& s : group) {
    if (std::find(strategies.begin(), strategies.end(), s) == strategies.end()) {
      std::string known;
      for (const auto& k : strategies) known += (known.empty() ? "" : ", ") + k;
      throw InputError(at(path, n) + ": " + key + ": '" + s +
                       "' is not a strategy of this experiment (" + known + ")");
    }
  }
  return group;
}

// `claims:` — claims of the user's own, tested after the paper's findings (claims.h).
std::vector<Claim> parseClaims(const YAML::Node& list, const std::string& path,
                               const std::vector<std::string>& strategies) {
  if (!list.IsSequence()) throw InputError(at(path, list) + ": claims: expected a list of claims");
  std::vector<Claim> known = paperClaims();
  const std::size_t paper = known.size();
  for (const auto& item : list) {
    if (!item.IsMap())
      throw InputError(at(path, item) + ": claims: expected {id, claim, test, metric, a, b}");
    checkKeys(item, path, "claims",
              {"id", "claim", "measure", "test", "metric", "other_metric", "a", "b", "a_label",
               "b_label", "over", "of", "contrasts"});
    Claim c;
    for (const char* key : {"id", "claim", "test"}) {
      if (!item[key]) throw InputError(at(path, item) + ": claims: missing '" + key + "'");
    }
    c.id = scalarText(item["id"], path, "claims: id");
    if (!plainName(c.id))
      throw InputError(at(path, item["id"]) + ": claims: id '" + c.id +
                       "': expected letters, digits, '_', '-' or '.'");
    for (std::size_t k = 0; k < known.size(); ++k) {
      if (known[k].id == c.id)
        throw InputError(at(path, item["id"]) + ": claims: id '" + c.id + "' is taken" +
                         (k < paper ? " by a paper finding" : " by an earlier claim"));
    }
    c.text = scalarText(item["claim"], path, "claims: claim");
    if (item["measure"]) c.measure = scalarText(item["measure"], path, "claims: measure");
    const std::string test = scalarText(item["test"], path, "claims: test");
    const auto t = parseClaimTest(test);
    if (!t) {
      throw InputError(at(path, item["test"]) + ": claims: test '" + test +
                       "': expected greater, less, similar, excess_contrast or discordance");
    }
    c.test = *t;
    auto metric = [&](const char* key) {
      const std::string m = scalarText(item[key], path, std::string("claims: ") + key);
      const auto& names = claimMetricNames();
      if (std::find(names.begin(), names.end(), m) == names.end()) {
        std::string list_text;
        for (const auto& n : names) list_text += (list_text.empty() ? "" : ", ") + n;
        throw InputError(at(path, item[key]) + ": claims: " + key + " '" + m +
                         "': expected one of " + list_text);
      }
      return m;
    };
    if (item["metric"]) c.metric = metric("metric");
    if (item["a_label"]) c.a_label = scalarText(item["a_label"], path, "claims: a_label");
    if (item["b_label"]) c.b_label = scalarText(item["b_label"], path, "claims: b_label");
    if (item["over"]) {
      c.over = scalarText(item["over"], path, "claims: over");
      if (c.over != "all" && c.over != "large")
        throw InputError(at(path, item["over"]) + ": claims: over '" + c.over +
                         "': expected all or large");
    }
    switch (c.test) {
      case ClaimTest::Greater:
      case ClaimTest::Less:
      case ClaimTest::Similar:
        for (const char* key : {"a", "b"}) {
          if (!item[key])
            throw InputError(at(path, item) + ": claims: '" + c.id + "': missing '" + key +
                             "' (a list of strategies)");
        }
        c.a = strategyGroup(item["a"], path, "claims: a", strategies);
        c.b = strategyGroup(item["b"], path, "claims: b", strategies);
        break;
      case ClaimTest::Discordance:
        if (!item["other_metric"])
          throw InputError(at(path, item) + ": claims: '" + c.id +
                           "': discordance needs other_metric");
        c.other_metric = metric("other_metric");
        if (item["a"]) c.a = strategyGroup(item["a"], path, "claims: a", strategies);
        break;
      case ClaimTest::ExcessContrast: {
        if (!item["of"] || !item["contrasts"])
          throw InputError(at(path, item) + ": claims: '" + c.id +
                           "': excess_contrast needs of (a claim id) and contrasts");
        c.of = scalarText(item["of"], path, "claims: of");
        const auto base =
            std::find_if(known.begin(), known.end(), [&](const Claim& k) { return k.id == c.of; });
        if (base == known.end() ||
            (base->test != ClaimTest::Greater && base->test != ClaimTest::Less)) {
          throw InputError(at(path, item["of"]) + ": claims: of '" + c.of +
                           "': expected the id of an earlier greater or less claim");
        }
        c.metric = base->metric;
        c.a = base->a;
        c.b = base->b;
        const YAML::Node cs = item["contrasts"];
        if (!cs.IsSequence() || cs.size() == 0)
          throw InputError(at(path, cs) +
                           ": claims: contrasts: expected a list of {label, maps_a, maps_b}");
        for (const auto& ci : cs) {
          if (!ci.IsMap() || !ci["label"] || !ci["maps_a"] || !ci["maps_b"])
            throw InputError(at(path, ci) +
                             ": claims: contrasts: expected {label, maps_a, maps_b} (each a map "
                             "name, a map kind, large or small)");
          checkKeys(ci, path, "claims: contrasts", {"label", "maps_a", "maps_b"});
          c.contrasts.push_back({scalarText(ci["label"], path, "claims: contrasts: label"),
                                 scalarText(ci["maps_a"], path, "claims: contrasts: maps_a"),
                                 scalarText(ci["maps_b"], path, "claims: contrasts: maps_b")});
        }
        break;
      }
    }
    known.push_back(c);
  }
  return std::vector<Claim>(known.begin() + static_cast<long>(paper), known.end());
}

}  // namespace

std::string experimentMapName(const std::string& map) {
  if (findBundledMap(map) || parseGeneratedMapName(map)) return map;
  return fs::path(map).stem().string();
}

std::uint64_t startSeed(std::uint64_t base_seed, const std::string& map, int start_index) {
  std::uint64_t h = splitmix64(base_seed);
  for (const unsigned char c : map) h = splitmix64(h ^ c);
  return splitmix64(h ^ static_cast<std::uint64_t>(start_index));
}

ExperimentSpec loadExperiment(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot open experiment file");
  std::stringstream ss;
  ss << in.rdbuf();
  YAML::Node root;
  try {
    root = YAML::Load(ss.str());
  } catch (const YAML::Exception& e) {
    throw InputError(path + ":" + std::to_string(e.mark.line + 1) + ": invalid YAML: " + e.msg);
  }
  if (!root.IsMap())
    throw InputError(path + ": expected a YAML map with maps, starts, seed and strategies");
  ExperimentSpec spec;
  spec.path = path;
  for (const char* key : {"maps", "starts", "seed", "strategies"}) {
    if (!root[key]) throw InputError(path + ": missing key '" + key + "'");
  }
  const fs::path base = fs::path(path).parent_path();
  spec.maps = expandMaps(root["maps"], path, base);
  try {
    const double starts = root["starts"].as<double>();
    if (starts < 1 || starts != std::floor(starts) || starts > 1e6)
      throw YAML::Exception(root["starts"].Mark(), "");
    spec.starts = static_cast<int>(starts);
  } catch (const YAML::Exception&) {
    throw InputError(at(path, root["starts"]) + ": starts: expected a whole number >= 1");
  }
  spec.seed = wholeNumber(root["seed"], path, "seed");
  for (const auto& id : stringList(root["strategies"], path, "strategies")) {
    if (!defaultStrategyRegistry().contains(id)) {
      std::string known;
      for (const auto& k : defaultStrategyRegistry().ids())
        known += (known.empty() ? "" : ", ") + k;
      throw InputError(at(path, root["strategies"]) + ": strategies: unknown strategy '" + id +
                       "', expected one of " + known);
    }
    if (defaultStrategyRegistry().create(id)->manual()) {
      throw InputError(
          at(path, root["strategies"]) + ": strategies: '" + id +
          "' is driven by hand; record it with exsim view --operator --out DIR and list DIR "
          "under operator_runs");
    }
    spec.strategies.push_back(id);
  }
  if (root["operator_runs"]) {
    for (const auto& d : stringList(root["operator_runs"], path, "operator_runs")) {
      const fs::path p = fileExists(base / d) ? base / d : fs::path(d);
      if (!fileExists(p / "run.json")) {
        throw InputError(at(path, root["operator_runs"]) + ": operator_runs: '" + d +
                         "' has no run.json");
      }
      spec.operator_runs.push_back(p.string());
    }
  }
  // Every other top-level section is a config section (robot:, scanner:, sim:, ...); 'set' wins.
  loadConfigYaml(spec.config, ss.str(), path,
                 {"maps", "starts", "seed", "strategies", "operator_runs", "set", "name",
                  "variants", "claims"});
  if (root["set"]) {
    for (const auto& kv : stringList(root["set"], path, "set")) {
      const auto eq = kv.find('=');
      if (eq == std::string::npos)
        throw InputError(at(path, root["set"]) + ": set: expected key=value, got '" + kv + "'");
      applySetting(spec.config, kv.substr(0, eq), kv.substr(eq + 1), at(path, root["set"]));
    }
  }
  spec.config.validate();
  if (root["variants"]) {
    spec.variants = parseVariants(root["variants"], path, spec.config);
  } else {
    spec.variants = {ExperimentVariant{"", {}, spec.config}};
  }
  if (root["claims"]) spec.claims = parseClaims(root["claims"], path, spec.strategies);
  return spec;
}

std::string experimentHash(const ExperimentSpec& spec) {
  std::ostringstream os;
  os << "exsim experiment 1\nstarts " << spec.starts << "\nseed " << spec.seed << "\n";
  for (const auto& m : spec.maps) os << "map " << experimentMapName(m) << "\n";
  for (const auto& s : spec.strategies) os << "strategy " << s << "\n";
  for (const auto& [k, v] : configEntries(spec.config)) os << "config " << k << "=" << v << "\n";
  for (const auto& d : spec.operator_runs) os << "operator_run " << fs::path(d).filename() << "\n";
  // Without variants the hash is what it was before variants existed.
  if (spec.namedVariants()) {
    for (const auto& v : spec.variants) {
      os << "variant " << v.name << "\n";
      for (const auto& kv : v.set) os << "variant_set " << kv << "\n";
    }
  }
  char buf[20];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(fnv1a(os.str())));
  return buf;
}

std::string experimentFileCopy(const ExperimentSpec& spec, const std::string& file_text) {
  YAML::Node root = YAML::Load(file_text);
  bool changed = false;
  // The maps as expanded: names stay names, files become absolute paths.
  YAML::Node maps(YAML::NodeType::Sequence);
  for (const auto& m : spec.maps) {
    if (findBundledMap(m) || parseGeneratedMapName(m)) {
      maps.push_back(m);
    } else {
      maps.push_back(fs::absolute(m).lexically_normal().string());
    }
  }
  const YAML::Node given = root["maps"];
  bool same = given.IsSequence() && given.size() == maps.size();
  for (std::size_t i = 0; same && i < maps.size(); ++i)
    same = given[i].IsScalar() && given[i].as<std::string>() == maps[i].as<std::string>();
  if (!same) {
    root["maps"] = maps;
    changed = true;
  }
  if (root["operator_runs"] && root["operator_runs"].IsSequence()) {
    YAML::Node list = root["operator_runs"];
    for (std::size_t i = 0; i < list.size() && i < spec.operator_runs.size(); ++i) {
      const std::string abs = fs::absolute(spec.operator_runs[i]).lexically_normal().string();
      if (abs != list[i].as<std::string>()) {
        list[i] = abs;
        changed = true;
      }
    }
  }
  if (!changed) return file_text;
  YAML::Emitter e;
  e << root;
  return "# Copy of " + fs::absolute(spec.path).lexically_normal().string() +
         " (maps listed as expanded, map and operator-run paths made absolute)\n" +
         std::string(e.c_str()) + "\n";
}

std::vector<ExperimentRun> enumerateRuns(const ExperimentSpec& spec) {
  std::vector<ExperimentRun> runs;
  for (std::size_t m = 0; m < spec.maps.size(); ++m) {
    const std::string name = experimentMapName(spec.maps[m]);
    for (int s = 0; s < spec.starts; ++s) {
      // Seeded by the map's name, not its path: the same starts wherever the file lies.
      // The same start for every variant: the variants differ in the model, not the trial.
      const std::uint64_t seed = startSeed(spec.seed, name, s);
      const std::size_t variants = std::max<std::size_t>(1, spec.variants.size());
      for (std::size_t v = 0; v < variants; ++v) {
        for (const auto& strategy : spec.strategies) {
          ExperimentRun r;
          r.index = runs.size();
          r.map_index = m;
          r.map = spec.maps[m];
          r.strategy = strategy;
          r.variant_index = v;
          r.variant = v < spec.variants.size() ? spec.variants[v].name : std::string();
          r.start_index = s;
          r.seed = seed;
          runs.push_back(r);
        }
      }
    }
  }
  return runs;
}

std::string runDirName(const ExperimentRun& r) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%03d", r.start_index);
  const std::string variant = r.variant.empty() ? std::string() : r.variant + "__";
  return experimentMapName(r.map) + "__" + variant + r.strategy + "__" + buf;
}

std::string referenceFileName(const ExperimentRun& r) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%03d.json", r.start_index);
  const std::string variant = r.variant.empty() ? std::string() : r.variant + "__";
  return experimentMapName(r.map) + "__" + variant + buf;
}

double mapAreaEstimateM2(const std::string& map) {
  if (const auto g = parseGeneratedMapName(map)) {
    const Vec2 size = generatedSizeM(g->kind);
    return size.x * size.y;
  }
  if (const auto bundled = findBundledMap(map)) {
    if (bundled->kind != "ros") {
      const Vec2 size = generatedSizeM(parseMapKind(bundled->kind));
      return size.x * size.y;
    }
    return bundled->width_m * bundled->height_m;
  }
  std::string ext = fs::path(map).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (ext == ".yaml" || ext == ".yml") {
    const BundledMapInfo info = describeRosMap(experimentMapName(map), map);
    return info.width_m * info.height_m;
  }
  if (ext == ".json") {
    // HouseExpo: the bounding box of the outline.
    std::ifstream in(map);
    if (!in) throw InputError(map + ": cannot open HouseExpo JSON");
    try {
      const nlohmann::json j = nlohmann::json::parse(in);
      double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
      for (const auto& v : j.at("verts")) {
        const double x = v.at(0).get<double>(), y = v.at(1).get<double>();
        x0 = std::min(x0, x);
        x1 = std::max(x1, x);
        y0 = std::min(y0, y);
        y1 = std::max(y1, y);
      }
      return x1 > x0 && y1 > y0 ? (x1 - x0) * (y1 - y0) : 1.0;
    } catch (const nlohmann::json::exception& e) {
      throw InputError(map + ": not a HouseExpo JSON ('verts' of [x, y] points): " + e.what());
    }
  }
  return 1.0;  // a plain image: its size needs a resolution; every such map costs the same
}

}  // namespace exsim
