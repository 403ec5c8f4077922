#include "experiment/experiment_results.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include "experiment/run_output.h"
#include "grid/error.h"
#include "grid/format_number.h"

namespace exsim {

namespace fs = std::filesystem;

Stats computeStats(std::vector<double> v) {
  Stats s;
  s.n = v.size();
  if (v.empty()) return s;
  std::sort(v.begin(), v.end());
  double sum = 0;
  for (double x : v) sum += x;
  s.mean = sum / static_cast<double>(v.size());
  double ss = 0;
  for (double x : v) ss += (x - s.mean) * (x - s.mean);
  s.std = v.size() > 1 ? std::sqrt(ss / static_cast<double>(v.size() - 1))
                       : 0.0;  // sample standard deviation
  const std::size_t n = v.size();
  s.median = n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
  s.min = v.front();
  s.max = v.back();
  return s;
}

std::vector<SummaryRow> summarize(const ExperimentSpec& spec,
                                  const std::vector<ExperimentRecord>& records) {
  std::vector<std::string> strategies = spec.strategies;
  std::vector<std::string> variants;
  for (const auto& v : spec.variants) variants.push_back(v.name);
  for (const auto& r : records) {
    if (std::find(strategies.begin(), strategies.end(), r.run.strategy) == strategies.end())
      strategies.push_back(r.run.strategy);
    // Operator runs belong to no variant ("").
    if (std::find(variants.begin(), variants.end(), r.run.variant) == variants.end())
      variants.push_back(r.run.variant);
  }
  // Records grouped by map once: a collection of a thousand maps stays linear.
  std::map<std::string, std::vector<const ExperimentRecord*>> by_map;
  for (const auto& r : records) by_map[r.run.map].push_back(&r);
  std::vector<SummaryRow> rows;
  for (const auto& map : spec.maps) {
    const auto it = by_map.find(map);
    if (it == by_map.end()) continue;
    for (const auto& variant : variants) {
      for (const auto& strategy : strategies) {
        std::vector<double> len, time, cov;
        std::size_t complete = 0;
        for (const ExperimentRecord* r : it->second) {
          if (r->run.strategy != strategy || r->run.variant != variant) continue;
          len.push_back(r->result.metrics.path_length_m);
          time.push_back(r->result.metrics.exploration_time_s);
          cov.push_back(r->result.metrics.coverage);
          complete +=
              r->result.status == RunStatus::Complete || r->result.status == RunStatus::Finished;
        }
        if (len.empty()) continue;
        SummaryRow row;
        row.map = experimentMapName(map);
        row.variant = variant;
        row.strategy = strategy;
        row.path_length_m = computeStats(len);
        row.exploration_time_s = computeStats(time);
        row.mean_coverage = computeStats(cov).mean;
        row.complete = complete;
        rows.push_back(row);
      }
    }
  }
  return rows;
}

namespace {

std::string f6(double v) {
  return formatFixed(v, 6);
}

}  // namespace

std::string runsCsv(const std::vector<ExperimentRecord>& records) {
  // A `variant` column only when the experiment names its variants: files without keep
  // their columns.
  const bool variants = std::any_of(records.begin(), records.end(), [](const ExperimentRecord& r) {
    return !r.run.variant.empty();
  });
  std::ostringstream os;
  os << (variants ? "map,variant," : "map,")
     << "strategy,start_index,seed,start_x,start_y,start_theta,status,path_length_m,"
        "exploration_time_s,explored_area_m2,coverage,swept_coverage,stops,replans,fallbacks,"
        "contacts,holds,time_held_s,time_stopped_s,time_driving_s,time_turning_s,"
        "goals_abandoned,return_path_m,return_time_s,max_wheel_speed_mps,beams,reachable_area_m2,"
        "coverage_reachable,t50_s,t90_s,t99_s,path_50_m,path_90_m,path_99_m,"
        "swept_coverage_reachable,swept_t50_s,swept_t90_s,swept_t99_s,swept_path_50_m,"
        "swept_path_90_m,swept_path_99_m,tour_length_m,"
        "tour_time_s,competitive_ratio_path,competitive_ratio_time,planning_wall_s,wall_s\n";
  for (const auto& rec : records) {
    const RunResult& r = rec.result;
    const RunMetrics& m = r.metrics;
    os << experimentMapName(rec.run.map) << ',';
    if (variants) os << rec.run.variant << ',';
    os << rec.run.strategy << ',' << rec.run.start_index << ','
       << (r.has_seed ? std::to_string(r.seed) : std::string()) << ',' << f6(r.start.x) << ','
       << f6(r.start.y) << ',' << f6(r.start.theta) << ',' << runStatusName(r.status) << ','
       << f6(m.path_length_m) << ',' << f6(m.exploration_time_s) << ',' << f6(m.explored_area_m2)
       << ',' << f6(m.coverage) << ',' << f6(m.swept_coverage) << ',' << m.stops << ',' << m.replans
       << ',' << m.fallbacks << ',' << m.contacts << ',' << m.holds << ',' << f6(m.time_held_s)
       << ',' << f6(m.time_stopped_s) << ',' << f6(m.time_driving_s) << ',' << f6(m.time_turning_s)
       << ',' << m.goals_abandoned << ',' << f6(m.return_path_m) << ',' << f6(m.return_time_s)
       << ',' << f6(m.max_wheel_speed_mps) << ',' << m.beams << ',' << f6(m.reachable_area_m2)
       << ',' << f6(m.coverage_reachable);
    // A level never reached is an empty cell (null in run.json).
    for (const auto& t : m.t_coverage_s) os << ',' << (t ? f6(*t) : std::string());
    for (const auto& p : m.path_coverage_m) os << ',' << (p ? f6(*p) : std::string());
    os << ',' << f6(m.swept_coverage_reachable);
    for (const auto& t : m.swept_t_coverage_s) os << ',' << (t ? f6(*t) : std::string());
    for (const auto& p : m.swept_path_coverage_m) os << ',' << (p ? f6(*p) : std::string());
    // The reference tour (exsim bench) and the competitive ratios; empty without one.
    const auto cell = [&](const std::optional<double>& v) { return v ? f6(*v) : std::string(); };
    os << ','
       << cell(r.reference ? std::optional<double>(r.reference->tour_length_m) : std::nullopt)
       << ',' << cell(r.reference ? std::optional<double>(r.reference->tour_time_s) : std::nullopt)
       << ',' << cell(competitiveRatioPath(r)) << ',' << cell(competitiveRatioTime(r));
    os << ',' << f6(m.planning_wall_s) << ',' << f6(m.wall_s) << '\n';
  }
  return os.str();
}

std::string summaryCsv(const std::vector<SummaryRow>& rows) {
  const bool variants =
      std::any_of(rows.begin(), rows.end(), [](const SummaryRow& r) { return !r.variant.empty(); });
  std::ostringstream os;
  os << (variants ? "map,variant," : "map,")
     << "strategy,n,complete,path_mean_m,path_std_m,path_median_m,path_min_m,path_max_m,"
        "time_mean_s,time_std_s,time_median_s,time_min_s,time_max_s,coverage_mean\n";
  for (const auto& r : rows) {
    const Stats& p = r.path_length_m;
    const Stats& t = r.exploration_time_s;
    os << r.map << ',';
    if (variants) os << r.variant << ',';
    os << r.strategy << ',' << p.n << ',' << r.complete << ',' << f6(p.mean) << ',' << f6(p.std)
       << ',' << f6(p.median) << ',' << f6(p.min) << ',' << f6(p.max) << ',' << f6(t.mean) << ','
       << f6(t.std) << ',' << f6(t.median) << ',' << f6(t.min) << ',' << f6(t.max) << ','
       << f6(r.mean_coverage) << '\n';
  }
  return os.str();
}

std::string summaryTable(const std::vector<SummaryRow>& rows) {
  const bool variants =
      std::any_of(rows.begin(), rows.end(), [](const SummaryRow& r) { return !r.variant.empty(); });
  std::ostringstream os;
  char buf[320];
  std::snprintf(buf, sizeof buf, "%-18s %s%-9s %4s %5s %20s %20s %9s\n", "map",
                variants ? "variant      " : "", "strategy", "n", "done", "path length [m]",
                "time [s]", "coverage");
  os << buf;
  for (const auto& r : rows) {
    char p[48], t[48], v[48] = "";
    std::snprintf(p, sizeof p, "%.1f ± %.1f", r.path_length_m.mean, r.path_length_m.std);
    std::snprintf(t, sizeof t, "%.1f ± %.1f", r.exploration_time_s.mean, r.exploration_time_s.std);
    if (variants) std::snprintf(v, sizeof v, "%-12s ", r.variant.empty() ? "-" : r.variant.c_str());
    std::snprintf(buf, sizeof buf, "%-18s %s%-9s %4zu %5zu %20s %20s %9.3f\n", r.map.c_str(), v,
                  r.strategy.c_str(), r.path_length_m.n, r.complete, p, t, r.mean_coverage);
    os << buf;
  }
  return os.str();
}

void appendOperatorRuns(const ExperimentSpec& spec, std::vector<ExperimentRecord>& records) {
  for (const auto& d : spec.operator_runs) {
    ExperimentRecord rec;
    rec.result = readRunResult(d, false);
    rec.dir = d;
    rec.run.index = records.size();
    rec.run.map = rec.result.map;
    rec.run.strategy = rec.result.strategy;
    rec.run.start_index = -1;
    for (std::size_t m = 0; m < spec.maps.size(); ++m) {
      if (experimentMapName(spec.maps[m]) == rec.result.map || spec.maps[m] == rec.result.map) {
        rec.run.map_index = m;
        rec.run.map = spec.maps[m];
      }
    }
    records.push_back(std::move(rec));
  }
}

void writeResultTables(const ExperimentSpec& spec, const std::string& out_dir,
                       const std::vector<ExperimentRecord>& records) {
  writeFileAtomically((fs::path(out_dir) / "runs.csv").string(), runsCsv(records));
  writeFileAtomically((fs::path(out_dir) / "summary.csv").string(),
                      summaryCsv(summarize(spec, records)));
}

// ---- Shards ----------------------------------------------------------------------------------

void writeShardManifest(const std::string& dir, const ShardManifest& m) {
  nlohmann::ordered_json j;
  j["format"] = "exsim shard 1";
  j["experiment_hash"] = m.experiment_hash;
  j["shard"] = m.index;
  j["shards"] = m.count;
  j["total_runs"] = m.total_runs;
  j["cost_m2"] = m.cost;
  j["total_cost_m2"] = m.total_cost;
  j["runs"] = m.runs;
  writeFileAtomically((fs::path(dir) / "shard.json").string(), j.dump(1) + "\n");
}

ShardManifest readShardManifest(const std::string& dir) {
  const std::string path = (fs::path(dir) / "shard.json").string();
  std::ifstream in(path);
  if (!in) {
    throw InputError(path + ": missing; is " + dir +
                     " a directory written by exsim bench --shard I/N --out DIR?");
  }
  ShardManifest m;
  try {
    const nlohmann::json j = nlohmann::json::parse(in);
    if (j.at("format").get<std::string>() != "exsim shard 1")
      throw InputError(path + ": format: expected \"exsim shard 1\"");
    m.experiment_hash = j.at("experiment_hash").get<std::string>();
    m.index = j.at("shard").get<int>();
    m.count = j.at("shards").get<int>();
    m.total_runs = j.at("total_runs").get<std::size_t>();
    m.cost = j.at("cost_m2").get<double>();
    m.total_cost = j.at("total_cost_m2").get<double>();
    m.runs = j.at("runs").get<std::vector<std::string>>();
  } catch (const nlohmann::json::exception& e) {
    throw InputError(path + ": not a shard manifest: " + e.what());
  }
  if (m.count < 1 || m.index < 0 || m.index >= m.count)
    throw InputError(path + ": shard: expected 0 <= shard < shards");
  return m;
}

namespace {

std::string shardName(const ShardManifest& m) {
  return std::to_string(m.index) + "/" + std::to_string(m.count);
}

// Hard links keep a merge of thousands of runs cheap; a copy where links cannot be made
// (another file system).
void linkOrCopyTree(const fs::path& from, const fs::path& to) {
  std::error_code ec;
  fs::create_directories(to, ec);
  if (ec) throw InputError(to.string() + ": cannot create: " + ec.message());
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(from)) {
    const std::string name = e.path().filename().string();
    if (!e.is_regular_file() || name == "run.json") continue;
    if (name.find(".tmp") != std::string::npos) continue;  // a killed writer's leftovers
    names.push_back(name);
  }
  std::sort(names.begin(), names.end());
  names.push_back("run.json");  // last, as a bench writes it: it marks the directory whole
  for (const auto& name : names) {
    const fs::path source = from / name;
    const fs::path target = to / name;
    fs::remove(target, ec);
    fs::create_hard_link(source, target, ec);
    if (ec) {
      ec.clear();
      fs::copy_file(source, target, fs::copy_options::overwrite_existing, ec);
      if (ec) throw InputError(target.string() + ": cannot copy: " + ec.message());
    }
  }
}

}  // namespace

MergeResult mergeShards(const std::string& out_dir, const std::vector<std::string>& dirs) {
  if (dirs.empty()) throw InputError("merge: expected at least one shard directory");
  const fs::path out_abs = fs::weakly_canonical(fs::absolute(out_dir));
  std::vector<ShardManifest> manifests;
  std::set<fs::path> seen;
  for (const auto& d : dirs) {
    if (!fs::is_directory(d)) throw InputError(d + ": not a directory");
    const fs::path abs = fs::weakly_canonical(fs::absolute(d));
    if (abs == out_abs)
      throw InputError(d + ": is the output directory; merge into a directory of its own");
    if (!seen.insert(abs).second) throw InputError(d + ": given twice");
    manifests.push_back(readShardManifest(d));
  }
  // Same experiment: the same hash everywhere, and the spec read back matches it.
  for (std::size_t i = 1; i < manifests.size(); ++i) {
    if (manifests[i].experiment_hash != manifests[0].experiment_hash) {
      throw InputError("merge: " + dirs[i] + " (experiment " + manifests[i].experiment_hash +
                       ") and " + dirs[0] + " (experiment " + manifests[0].experiment_hash +
                       ") are shards of different experiments");
    }
  }
  for (std::size_t i = 0; i < manifests.size(); ++i) {
    for (std::size_t k = 0; k < i; ++k) {
      if (manifests[i].index == manifests[k].index && manifests[i].count == manifests[k].count) {
        throw InputError("merge: " + dirs[k] + " and " + dirs[i] + " are both shard " +
                         shardName(manifests[i]));
      }
    }
  }
  const std::string spec_file = (fs::path(dirs[0]) / "experiment.yaml").string();
  if (!fs::exists(spec_file)) throw InputError(spec_file + ": missing");
  MergeResult result;
  result.spec = loadExperiment(spec_file);
  const std::string hash = experimentHash(result.spec);
  if (hash != manifests[0].experiment_hash) {
    throw InputError(spec_file + ": expands to experiment " + hash + ", but " + dirs[0] +
                     "/shard.json says " + manifests[0].experiment_hash +
                     " (maps or config changed since the shard ran?)");
  }

  // Every run exactly once.
  const std::vector<ExperimentRun> runs = enumerateRuns(result.spec);
  std::vector<std::size_t> source(runs.size(), dirs.size());
  std::vector<std::string> missing, duplicated;
  for (const auto& run : runs) {
    const std::string name = runDirName(run);
    std::vector<std::size_t> found;
    for (std::size_t i = 0; i < dirs.size(); ++i) {
      if (fs::exists(fs::path(dirs[i]) / "runs" / name / "run.json")) found.push_back(i);
    }
    if (found.empty()) {
      missing.push_back(name);
    } else if (found.size() > 1) {
      std::string where;
      for (const auto i : found) where += (where.empty() ? "" : ", ") + dirs[i];
      duplicated.push_back(name + " (in " + where + ")");
    } else {
      source[run.index] = found[0];
    }
  }
  if (!missing.empty() || !duplicated.empty()) {
    std::ostringstream msg;
    msg << "merge: the shards do not hold each of the " << runs.size() << " runs exactly once";
    if (!missing.empty()) {
      // Which shards were not given at all, when they all agree on the shard count.
      std::set<int> given;
      bool one_count = true;
      for (const auto& m : manifests) {
        given.insert(m.index);
        one_count = one_count && m.count == manifests[0].count;
      }
      if (one_count && static_cast<int>(given.size()) < manifests[0].count) {
        msg << "; shards not given:";
        for (int i = 0; i < manifests[0].count; ++i) {
          if (!given.count(i)) msg << " " << i << "/" << manifests[0].count;
        }
      }
      msg << "\n  " << missing.size() << " missing:";
      for (const auto& m : missing) msg << "\n    " << m;
    }
    if (!duplicated.empty()) {
      msg << "\n  " << duplicated.size() << " found twice:";
      for (const auto& d : duplicated) msg << "\n    " << d;
    }
    throw InputError(msg.str());
  }

  std::error_code ec;
  fs::create_directories(fs::path(out_dir) / "runs", ec);
  if (ec) throw InputError(out_dir + ": cannot create the output directory: " + ec.message());
  for (const auto& run : runs) {
    ExperimentRecord rec;
    rec.run = run;
    rec.dir = (fs::path(out_dir) / "runs" / runDirName(run)).string();
    const fs::path from = fs::path(dirs[source[run.index]]) / "runs" / runDirName(run);
    try {
      rec.result = readRunResult(from.string(), false);
    } catch (const InputError& e) {
      throw InputError(std::string("merge: ") + e.what());
    }
    linkOrCopyTree(from, rec.dir);
    result.records.push_back(std::move(rec));
  }
  // The reference tours (DIR/reference/*.json): a map x start split across shards was computed
  // in each, deterministically, so any copy will do.
  for (const auto& d : dirs) {
    const fs::path ref_dir = fs::path(d) / "reference";
    if (!fs::is_directory(ref_dir, ec)) continue;
    fs::create_directories(fs::path(out_dir) / "reference", ec);
    for (const auto& e : fs::directory_iterator(ref_dir, ec)) {
      const std::string name = e.path().filename().string();
      if (e.path().extension() != ".json" || name.find(".tmp") != std::string::npos) continue;
      const fs::path target = fs::path(out_dir) / "reference" / name;
      fs::remove(target, ec);
      fs::create_hard_link(e.path(), target, ec);
      if (ec) {
        ec.clear();
        fs::copy_file(e.path(), target, fs::copy_options::overwrite_existing, ec);
        if (ec) throw InputError(target.string() + ": cannot copy: " + ec.message());
      }
    }
  }
  appendOperatorRuns(result.spec, result.records);
  std::ifstream in(spec_file, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  writeFileAtomically((fs::path(out_dir) / "experiment.yaml").string(), text.str());
  writeResultTables(result.spec, out_dir, result.records);
  return result;
}

}  // namespace exsim
