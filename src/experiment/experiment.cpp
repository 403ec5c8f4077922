#include "experiment/experiment.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <atomic>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <mutex>
#include <sstream>
#include <thread>

#include <nlohmann/json.hpp>

#include "experiment/run_output.h"
#include "experiment/single_run.h"
#include "grid/bundled_maps.h"
#include "grid/error.h"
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

// fs::exists without the exception: a name too long for the file system (ENAMETOOLONG) is
// not a file, not a filesystem_error out of exsim (found by the experiment fuzz target).
bool fileExists(const fs::path& p) {
  std::error_code ec;
  return fs::exists(p, ec);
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

}  // namespace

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
  for (const auto& m : stringList(root["maps"], path, "maps")) {
    if (findBundledMap(m)) {
      spec.maps.push_back(m);
    } else if (fileExists(base / m)) {
      spec.maps.push_back((base / m).string());
    } else if (fileExists(m)) {
      spec.maps.push_back(m);
    } else {
      throw InputError(at(path, root["maps"]) + ": maps: '" + m +
                       "' is neither a bundled map (exsim maps) nor a file");
    }
  }
  try {
    const double starts = root["starts"].as<double>();
    if (starts < 1 || starts != std::floor(starts) || starts > 1e6)
      throw YAML::Exception(root["starts"].Mark(), "");
    spec.starts = static_cast<int>(starts);
  } catch (const YAML::Exception&) {
    throw InputError(at(path, root["starts"]) + ": starts: expected a whole number >= 1");
  }
  try {
    const std::string s = root["seed"].as<std::string>();
    std::size_t used = 0;
    spec.seed = std::stoull(s, &used);
    if (used != s.size() || s.find('-') != std::string::npos) throw std::invalid_argument(s);
  } catch (const std::exception&) {
    throw InputError(at(path, root["seed"]) + ": seed: expected a non-negative whole number");
  }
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
                 {"maps", "starts", "seed", "strategies", "operator_runs", "set", "name"});
  if (root["set"]) {
    for (const auto& kv : stringList(root["set"], path, "set")) {
      const auto eq = kv.find('=');
      if (eq == std::string::npos)
        throw InputError(at(path, root["set"]) + ": set: expected key=value, got '" + kv + "'");
      applySetting(spec.config, kv.substr(0, eq), kv.substr(eq + 1), at(path, root["set"]));
    }
  }
  spec.config.validate();
  return spec;
}

std::vector<ExperimentRun> enumerateRuns(const ExperimentSpec& spec) {
  std::vector<ExperimentRun> runs;
  for (std::size_t m = 0; m < spec.maps.size(); ++m) {
    for (int s = 0; s < spec.starts; ++s) {
      for (const auto& strategy : spec.strategies) {
        ExperimentRun r;
        r.index = runs.size();
        r.map_index = m;
        r.map = spec.maps[m];
        r.strategy = strategy;
        r.start_index = s;
        r.seed = startSeed(spec.seed, spec.maps[m], s);
        runs.push_back(r);
      }
    }
  }
  return runs;
}

std::string runDirName(const ExperimentRun& r) {
  std::string map = fs::path(r.map).stem().string();
  char buf[32];
  std::snprintf(buf, sizeof buf, "%03d", r.start_index);
  return map + "__" + r.strategy + "__" + buf;
}

namespace {

// A CSV file's rows after the header, each with the line number (from 1) it came from.
struct CsvRow {
  std::size_t line = 0;
  std::vector<std::string> cells;
};

std::vector<CsvRow> readCsv(const std::string& path) {
  std::vector<CsvRow> rows;
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);  // header
  std::size_t line_no = 1;
  while (std::getline(in, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();  // a file saved with CRLF
    CsvRow row;
    row.line = ++line_no;
    std::stringstream ss(line);
    std::string c;
    while (std::getline(ss, c, ',')) row.cells.push_back(c);
    rows.push_back(std::move(row));
  }
  return rows;
}

// Cell 'k' of a row as a number; an InputError naming the file, line and column otherwise
// (std::stod would throw std::invalid_argument out of exsim report).
double csvDouble(const std::string& path, const CsvRow& row, std::size_t k) {
  const std::string& c = row.cells[k];
  double v = 0.0;
  const auto [end, ec] = std::from_chars(c.data(), c.data() + c.size(), v);
  if (ec != std::errc() || end != c.data() + c.size() || c.empty()) {
    throw InputError(path + ":" + std::to_string(row.line) + ": column " + std::to_string(k + 1) +
                     ": expected a number, got '" + c + "'");
  }
  return v;
}

std::size_t csvCount(const std::string& path, const CsvRow& row, std::size_t k) {
  const std::string& c = row.cells[k];
  std::size_t v = 0;
  const auto [end, ec] = std::from_chars(c.data(), c.data() + c.size(), v);
  if (ec != std::errc() || end != c.data() + c.size() || c.empty()) {
    throw InputError(path + ":" + std::to_string(row.line) + ": column " + std::to_string(k + 1) +
                     ": expected a whole number >= 0, got '" + c + "'");
  }
  return v;
}

// A whole number of run.json as T. nlohmann converts a float to an integer type with a plain
// cast, undefined out of range ("seed": -2.5 into a uint64_t; found by the run_csv fuzz
// target): only integers within T's range are accepted.
template <class T>
T wholeNumber(const std::string& path, const nlohmann::json& v, const std::string& key) {
  bool ok = false;
  T out = 0;
  if (v.is_number_unsigned()) {
    const auto u = v.get<std::uint64_t>();
    ok = u <= static_cast<std::uint64_t>(std::numeric_limits<T>::max());
    out = static_cast<T>(u);
  } else if (v.is_number_integer()) {
    const auto i = v.get<std::int64_t>();
    ok = i >= 0 ? static_cast<std::uint64_t>(i) <=
                      static_cast<std::uint64_t>(std::numeric_limits<T>::max())
                : std::numeric_limits<T>::is_signed &&
                      i >= static_cast<std::int64_t>(std::numeric_limits<T>::min());
    out = static_cast<T>(i);
  }
  if (!ok) {
    throw InputError(path + ": '" + key + "': expected a whole number in [" +
                     std::to_string(std::numeric_limits<T>::min()) + ", " +
                     std::to_string(std::numeric_limits<T>::max()) + "], got " + v.dump());
  }
  return out;
}

// The same for an optional key: 'fallback' when absent.
template <class T>
T wholeNumberOr(const std::string& path, const nlohmann::json& j, const std::string& key,
                T fallback) {
  return j.contains(key) ? wholeNumber<T>(path, j.at(key), key) : fallback;
}

}  // namespace

RunResult readRunResult(const std::string& run_dir, bool with_series) {
  const std::string path = run_dir + "/run.json";
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot open");
  RunResult r;
  try {
    nlohmann::json j;
    in >> j;
    r.map = j.at("map").get<std::string>();
    r.strategy = j.at("strategy").get<std::string>();
    r.has_seed = !j.at("seed").is_null();
    if (r.has_seed) r.seed = wholeNumber<std::uint64_t>(path, j.at("seed"), "seed");
    r.start = {j.at("start").at("x").get<double>(), j.at("start").at("y").get<double>(),
               j.at("start").at("theta").get<double>()};
    const std::string status = j.at("status").get<std::string>();
    for (RunStatus s : {RunStatus::Running, RunStatus::Complete, RunStatus::Timeout,
                        RunStatus::Stuck, RunStatus::Finished}) {
      if (status == runStatusName(s)) r.status = s;
    }
    RunMetrics& m = r.metrics;
    m.path_length_m = j.at("path_length_m").get<double>();
    m.exploration_time_s = j.at("exploration_time_s").get<double>();
    m.explored_area_m2 = j.at("explored_area_m2").get<double>();
    m.coverage = j.at("coverage").get<double>();
    m.swept_coverage = j.value("swept_coverage", m.coverage);
    m.stops = wholeNumber<int>(path, j.at("stops"), "stops");
    m.replans = wholeNumber<int>(path, j.at("replans"), "replans");
    for (int i = 0; i < kReplanReasonCount; ++i) {
      m.replans_by_reason[i] = wholeNumberOr(path, j.at("replans_by_reason"),
                                             replanReasonName(static_cast<ReplanReason>(i)), 0);
    }
    m.fallbacks = wholeNumber<int>(path, j.at("fallbacks"), "fallbacks");
    m.contacts = wholeNumber<int>(path, j.at("contacts"), "contacts");
    m.holds = wholeNumberOr(path, j, "holds", 0);
    m.time_held_s = j.value("time_held_s", 0.0);
    m.time_stopped_s = j.at("time_stopped_s").get<double>();
    m.time_driving_s = j.at("time_driving_s").get<double>();
    m.time_turning_s = j.at("time_turning_s").get<double>();
    m.max_wheel_speed_mps = j.value("max_wheel_speed_mps", 0.0);
    m.beams = wholeNumberOr(path, j, "beams", std::int64_t{0});
    m.planning_cells_settled = wholeNumberOr(path, j, "planning_cells_settled", std::int64_t{0});
    m.planning_wall_s = j.at("planning_wall_s").get<double>();
    m.wall_s = j.at("wall_s").get<double>();
  } catch (const nlohmann::json::exception& e) {
    throw InputError(path + ": not a complete run.json: " + e.what());
  }
  if (with_series) {
    const std::string timeline = run_dir + "/timeline.csv";
    for (const CsvRow& row : readCsv(timeline)) {
      if (row.cells.size() < 5) continue;
      const auto num = [&](std::size_t k) { return csvDouble(timeline, row, k); };
      TimelineSample t{num(0), num(1), num(2), num(3), csvCount(timeline, row, 4)};
      t.swept_coverage = row.cells.size() > 5 ? num(5) : t.coverage;
      r.timeline.push_back(t);
    }
    const std::string trajectory = run_dir + "/trajectory.csv";
    for (const CsvRow& row : readCsv(trajectory)) {
      if (row.cells.size() < 7) continue;
      const auto num = [&](std::size_t k) { return csvDouble(trajectory, row, k); };
      TrajectorySample s;
      s.t = num(0);
      s.pose = {num(1), num(2), num(3)};
      s.v_left = num(4);
      s.v_right = num(5);
      const std::string& mode = row.cells[6];
      s.mode = mode == "driving"   ? RobotMode::Driving
               : mode == "turning" ? RobotMode::Turning
                                   : RobotMode::Stopped;
      r.trajectory.push_back(s);
    }
  }
  return r;
}

std::vector<ExperimentRecord> runExperiment(const ExperimentSpec& spec, const std::string& out_dir,
                                            const BenchOptions& options) {
  const std::vector<ExperimentRun> runs = enumerateRuns(spec);
  std::error_code ec;
  fs::create_directories(fs::path(out_dir) / "runs", ec);
  if (ec) throw InputError(out_dir + ": cannot create the output directory: " + ec.message());

  // Worlds are loaded once and shared read-only by all workers.
  std::vector<std::shared_ptr<const World>> worlds;
  for (const auto& m : spec.maps) worlds.push_back(loadWorld(m, spec.config.map));

  std::vector<ExperimentRecord> records(runs.size());
  std::vector<std::size_t> todo;
  for (const auto& r : runs) {
    records[r.index].run = r;
    records[r.index].dir = (fs::path(out_dir) / "runs" / runDirName(r)).string();
    bool done = false;
    if (options.resume && fs::exists(records[r.index].dir + "/run.json")) {
      try {
        records[r.index].result = readRunResult(records[r.index].dir, false);
        done = true;
      } catch (const InputError&) {
        done = false;  // unreadable: run it again
      }
    }
    if (!done) todo.push_back(r.index);
  }

  std::mutex mutex;
  std::size_t finished = runs.size() - todo.size();
  std::atomic<std::size_t> next{0};
  std::exception_ptr failure;
  auto worker = [&] {
    while (true) {
      const std::size_t k = next.fetch_add(1);
      if (k >= todo.size()) return;
      ExperimentRecord& rec = records[todo[k]];
      try {
        const auto& world = worlds[rec.run.map_index];
        const Pose2 start = startForSeed(*world, spec.config, rec.run.seed);
        RecordOptions record;
        record.trajectory = true;
        record.trajectory_decimation = options.trajectory_decimation;
        RunResult result = runExploration(world, spec.config, rec.run.strategy, start, record);
        result.seed = rec.run.seed;
        result.has_seed = true;
        writeRunDirectory(rec.dir, result, spec.config);
        result.trajectory.clear();  // on disk now; keep memory flat over thousands of runs
        result.timeline.clear();
        result.events.clear();
        rec.result = std::move(result);
      } catch (...) {
        std::lock_guard<std::mutex> lock(mutex);
        if (!failure) failure = std::current_exception();
        next = todo.size();
        return;
      }
      std::lock_guard<std::mutex> lock(mutex);
      ++finished;
      if (options.on_progress) options.on_progress(finished, runs.size(), rec);
    }
  };
  int jobs = options.jobs > 0 ? options.jobs
                              : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  jobs = static_cast<int>(
      std::min<std::size_t>(static_cast<std::size_t>(jobs), std::max<std::size_t>(1, todo.size())));
  std::vector<std::thread> threads;
  for (int i = 0; i < jobs; ++i) threads.emplace_back(worker);
  for (auto& t : threads) t.join();
  if (failure) std::rethrow_exception(failure);

  // Operator runs join the records (after the strategies, in file order).
  for (const auto& d : spec.operator_runs) {
    ExperimentRecord rec;
    rec.result = readRunResult(d, false);
    rec.dir = d;
    rec.run.index = records.size();
    rec.run.map = rec.result.map;
    rec.run.strategy = rec.result.strategy;
    rec.run.start_index = -1;
    for (std::size_t m = 0; m < spec.maps.size(); ++m) {
      if (fs::path(spec.maps[m]).stem().string() == rec.result.map ||
          spec.maps[m] == rec.result.map) {
        rec.run.map_index = m;
        rec.run.map = spec.maps[m];
      }
    }
    records.push_back(std::move(rec));
  }

  writeFileAtomically((fs::path(out_dir) / "runs.csv").string(), runsCsv(records));
  writeFileAtomically((fs::path(out_dir) / "summary.csv").string(),
                      summaryCsv(summarize(spec, records)));
  return records;
}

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
  for (const auto& r : records) {
    if (std::find(strategies.begin(), strategies.end(), r.run.strategy) == strategies.end())
      strategies.push_back(r.run.strategy);
  }
  std::vector<SummaryRow> rows;
  for (const auto& map : spec.maps) {
    for (const auto& strategy : strategies) {
      std::vector<double> len, time, cov;
      std::size_t complete = 0;
      for (const auto& r : records) {
        if (r.run.map != map || r.run.strategy != strategy) continue;
        len.push_back(r.result.metrics.path_length_m);
        time.push_back(r.result.metrics.exploration_time_s);
        cov.push_back(r.result.metrics.coverage);
        complete +=
            r.result.status == RunStatus::Complete || r.result.status == RunStatus::Finished;
      }
      if (len.empty()) continue;
      SummaryRow row;
      row.map = fs::path(map).stem().string();
      row.strategy = strategy;
      row.path_length_m = computeStats(len);
      row.exploration_time_s = computeStats(time);
      row.mean_coverage = computeStats(cov).mean;
      row.complete = complete;
      rows.push_back(row);
    }
  }
  return rows;
}

namespace {

std::string f6(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.6f", v);
  return buf;
}

}  // namespace

std::string runsCsv(const std::vector<ExperimentRecord>& records) {
  std::ostringstream os;
  os << "map,strategy,start_index,seed,start_x,start_y,start_theta,status,path_length_m,"
        "exploration_time_s,"
        "explored_area_m2,coverage,swept_coverage,stops,replans,fallbacks,contacts,holds,time_held_"
        "s,"
        "time_stopped_s,"
        "time_driving_s,"
        "time_turning_s,"
        "max_wheel_speed_mps,beams,planning_wall_s,wall_s\n";
  for (const auto& rec : records) {
    const RunResult& r = rec.result;
    const RunMetrics& m = r.metrics;
    os << fs::path(rec.run.map).stem().string() << ',' << rec.run.strategy << ','
       << rec.run.start_index << ',' << (r.has_seed ? std::to_string(r.seed) : std::string()) << ','
       << f6(r.start.x) << ',' << f6(r.start.y) << ',' << f6(r.start.theta) << ','
       << runStatusName(r.status) << ',' << f6(m.path_length_m) << ',' << f6(m.exploration_time_s)
       << ',' << f6(m.explored_area_m2) << ',' << f6(m.coverage) << ',' << f6(m.swept_coverage)
       << ',' << m.stops << ',' << m.replans << ',' << m.fallbacks << ',' << m.contacts << ','
       << m.holds << ',' << f6(m.time_held_s) << ',' << f6(m.time_stopped_s) << ','
       << f6(m.time_driving_s) << ',' << f6(m.time_turning_s) << ',' << f6(m.max_wheel_speed_mps)
       << ',' << m.beams << ',' << f6(m.planning_wall_s) << ',' << f6(m.wall_s) << '\n';
  }
  return os.str();
}

std::string summaryCsv(const std::vector<SummaryRow>& rows) {
  std::ostringstream os;
  os << "map,strategy,n,complete,path_mean_m,path_std_m,path_median_m,path_min_m,path_max_m,time_"
        "mean_s,time_std_s,"
        "time_median_s,time_min_s,time_max_s,coverage_mean\n";
  for (const auto& r : rows) {
    const Stats& p = r.path_length_m;
    const Stats& t = r.exploration_time_s;
    os << r.map << ',' << r.strategy << ',' << p.n << ',' << r.complete << ',' << f6(p.mean) << ','
       << f6(p.std) << ',' << f6(p.median) << ',' << f6(p.min) << ',' << f6(p.max) << ','
       << f6(t.mean) << ',' << f6(t.std) << ',' << f6(t.median) << ',' << f6(t.min) << ','
       << f6(t.max) << ',' << f6(r.mean_coverage) << '\n';
  }
  return os.str();
}

std::string summaryTable(const std::vector<SummaryRow>& rows) {
  std::ostringstream os;
  char buf[256];
  std::snprintf(buf, sizeof buf, "%-18s %-9s %4s %5s %20s %20s %9s\n", "map", "strategy", "n",
                "done", "path length [m]", "time [s]", "coverage");
  os << buf;
  for (const auto& r : rows) {
    char p[48], t[48];
    std::snprintf(p, sizeof p, "%.1f ± %.1f", r.path_length_m.mean, r.path_length_m.std);
    std::snprintf(t, sizeof t, "%.1f ± %.1f", r.exploration_time_s.mean, r.exploration_time_s.std);
    std::snprintf(buf, sizeof buf, "%-18s %-9s %4zu %5zu %20s %20s %9.3f\n", r.map.c_str(),
                  r.strategy.c_str(), r.path_length_m.n, r.complete, p, t, r.mean_coverage);
    os << buf;
  }
  return os.str();
}

}  // namespace exsim
