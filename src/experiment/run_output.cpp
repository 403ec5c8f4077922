#include "experiment/run_output.h"

#include <charconv>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <thread>

#include <unistd.h>

#include <nlohmann/json.hpp>

#include "grid/error.h"
#include "grid/format_number.h"
#include "strategy/strategy.h"

namespace exsim {

namespace fs = std::filesystem;

void writeFileAtomically(const std::string& path, const std::function<void(std::ostream&)>& write) {
  const fs::path target(path);
  if (target.has_parent_path()) {
    std::error_code ec;
    fs::create_directories(target.parent_path(), ec);
  }
  // The temporary name is unique per process and thread, so parallel writers never collide.
  std::ostringstream tmpname;
  tmpname << path << ".tmp." << ::getpid() << "."
          << std::hash<std::thread::id>{}(std::this_thread::get_id());
  const std::string tmp = tmpname.str();
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw InputError(path + ": cannot open for writing");
    write(out);
    out.flush();
    if (!out) throw InputError(path + ": write failed");
  }
  std::error_code ec;
  fs::rename(tmp, target, ec);
  if (ec) {
    fs::remove(tmp, ec);
    throw InputError(path + ": cannot rename the temporary file into place");
  }
}

void writeFileAtomically(const std::string& path, const std::string& content) {
  writeFileAtomically(path, [&](std::ostream& out) { out << content; });
}

namespace {

nlohmann::ordered_json opt(const std::optional<double>& v) {
  return v ? nlohmann::ordered_json(*v) : nlohmann::ordered_json(nullptr);
}

nlohmann::ordered_json resultObject(const RunResult& r) {
  const RunMetrics& m = r.metrics;
  nlohmann::ordered_json j;
  j["map"] = r.map;
  j["strategy"] = r.strategy;
  j["seed"] = r.has_seed ? nlohmann::ordered_json(r.seed) : nlohmann::ordered_json(nullptr);
  j["start"] = {{"x", r.start.x}, {"y", r.start.y}, {"theta", r.start.theta}};
  j["status"] = runStatusName(r.status);
  // Only stuck runs carry it, so the run.json of every other run is as before.
  if (!r.stuck_reason.empty()) j["stuck_reason"] = r.stuck_reason;
  j["path_length_m"] = m.path_length_m;
  j["exploration_time_s"] = m.exploration_time_s;
  j["explored_area_m2"] = m.explored_area_m2;
  j["coverage"] = m.coverage;
  j["swept_coverage"] = m.swept_coverage;
  j["reachable_area_m2"] = m.reachable_area_m2;
  j["coverage_reachable"] = m.coverage_reachable;
  for (std::size_t k = 0; k < kCoverageLevels.size(); ++k)
    j[std::string("t") + kCoverageLevelNames[k] + "_s"] = opt(m.t_coverage_s[k]);
  for (std::size_t k = 0; k < kCoverageLevels.size(); ++k)
    j[std::string("path_") + kCoverageLevelNames[k] + "_m"] = opt(m.path_coverage_m[k]);
  j["swept_coverage_reachable"] = m.swept_coverage_reachable;
  for (std::size_t k = 0; k < kCoverageLevels.size(); ++k)
    j[std::string("swept_t") + kCoverageLevelNames[k] + "_s"] = opt(m.swept_t_coverage_s[k]);
  for (std::size_t k = 0; k < kCoverageLevels.size(); ++k)
    j[std::string("swept_path_") + kCoverageLevelNames[k] + "_m"] = opt(m.swept_path_coverage_m[k]);
  j["stops"] = m.stops;
  j["replans"] = m.replans;
  nlohmann::ordered_json reasons;
  for (int i = 0; i < kReplanReasonCount; ++i)
    reasons[replanReasonName(static_cast<ReplanReason>(i))] = m.replans_by_reason[i];
  j["replans_by_reason"] = reasons;
  j["fallbacks"] = m.fallbacks;
  j["contacts"] = m.contacts;
  j["holds"] = m.holds;
  j["time_held_s"] = m.time_held_s;
  j["time_stopped_s"] = m.time_stopped_s;
  j["time_driving_s"] = m.time_driving_s;
  j["time_turning_s"] = m.time_turning_s;
  j["max_wheel_speed_mps"] = m.max_wheel_speed_mps;
  j["beams"] = m.beams;
  j["planning_cells_settled"] = m.planning_cells_settled;
  j["goals_abandoned"] = m.goals_abandoned;
  j["return_path_m"] = m.return_path_m;
  j["return_time_s"] = m.return_time_s;
  j["planning_wall_s"] = m.planning_wall_s;
  j["wall_s"] = m.wall_s;
  j["real_time_factor"] = m.wall_s > 0 ? m.exploration_time_s / m.wall_s : 0.0;
  if (r.reference) {
    const ReferenceSummary& t = *r.reference;
    j["reference"] = {{"tour_length_m", t.tour_length_m},
                      {"tour_time_s", t.tour_time_s},
                      {"viewpoints", t.viewpoints},
                      {"cover_solver", t.cover_solver},
                      {"competitive_ratio_path", opt(competitiveRatioPath(r))},
                      {"competitive_ratio_time", opt(competitiveRatioTime(r))}};
  }
  return j;
}

std::string num(double v) {
  return formatFixed(v, 6);
}

}  // namespace

std::string runResultJson(const RunResult& result, const SimConfig* config, int indent) {
  nlohmann::ordered_json j = resultObject(result);
  if (config) {
    nlohmann::ordered_json c;
    for (const auto& [k, v] : configEntries(*config)) c[k] = v;
    j["config"] = c;
  }
  return j.dump(indent);
}

void writeRunDirectory(const std::string& dir, const RunResult& r, const SimConfig& config) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw InputError(dir + ": cannot create the output directory: " + ec.message());
  // Streamed into the files: a long run's records in a string as well would double them.
  writeFileAtomically(dir + "/trajectory.csv", [&](std::ostream& traj) {
    traj << "t,x,y,theta,v_l,v_r,mode\n";
    for (const auto& s : r.trajectory) {
      traj << num(s.t) << ',' << num(s.pose.x) << ',' << num(s.pose.y) << ',' << num(s.pose.theta)
           << ',' << num(s.v_left) << ',' << num(s.v_right) << ',' << robotModeName(s.mode) << '\n';
    }
  });
  writeFileAtomically(dir + "/timeline.csv", [&](std::ostream& tl) {
    tl << "t,path_length_m,explored_area_m2,coverage,frontier_cells,swept_coverage,"
          "coverage_reachable\n";
    for (const auto& s : r.timeline) {
      tl << num(s.t) << ',' << num(s.path_length_m) << ',' << num(s.explored_area_m2) << ','
         << num(s.coverage) << ',' << s.frontier_cells << ',' << num(s.swept_coverage) << ','
         << num(s.coverage_reachable) << '\n';
    }
  });
  writeFileAtomically(dir + "/events.csv", [&](std::ostream& ev) {
    ev << "t,kind,detail\n";
    for (const auto& e : r.events) ev << num(e.t) << ',' << e.kind << ",\"" << e.detail << "\"\n";
  });
  writeFileAtomically(dir + "/run.json", runResultJson(r, &config) + "\n");
}

RunSpec readRunSpec(const std::string& run_dir) {
  const std::string path = run_dir + "/run.json";
  std::ifstream in(path);
  if (!in)
    throw InputError(path + ": cannot open (is this a run directory written by exsim run --out?)");
  nlohmann::json j;
  try {
    in >> j;
  } catch (const nlohmann::json::exception& e) {
    throw InputError(path + ": invalid JSON: " + e.what());
  }
  RunSpec spec;
  try {
    spec.map = j.at("map").get<std::string>();
    spec.strategy = j.at("strategy").get<std::string>();
    spec.start = {j.at("start").at("x").get<double>(), j.at("start").at("y").get<double>(),
                  j.at("start").at("theta").get<double>()};
    if (!j.at("seed").is_null()) {
      spec.seed = j.at("seed").get<std::uint64_t>();
      spec.has_seed = true;
    }
    const auto& c = j.at("config");
    if (c.contains("scanner.preset"))
      applySetting(spec.config, "scanner.preset", c["scanner.preset"].get<std::string>());
    for (const auto& [k, v] : c.items()) {
      if (k != "scanner.preset") applySetting(spec.config, k, v.get<std::string>(), path);
    }
  } catch (const nlohmann::json::exception& e) {
    throw InputError(path + ": missing or mistyped field: " + e.what());
  }
  return spec;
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
    if (const auto it = j.find("stuck_reason"); it != j.end() && it->is_string())
      r.stuck_reason = it->get<std::string>();
    RunMetrics& m = r.metrics;
    m.path_length_m = j.at("path_length_m").get<double>();
    m.exploration_time_s = j.at("exploration_time_s").get<double>();
    m.explored_area_m2 = j.at("explored_area_m2").get<double>();
    m.coverage = j.at("coverage").get<double>();
    m.swept_coverage = j.value("swept_coverage", m.coverage);
    m.reachable_area_m2 = j.value("reachable_area_m2", 0.0);
    m.coverage_reachable = j.value("coverage_reachable", 0.0);
    m.swept_coverage_reachable = j.value("swept_coverage_reachable", 0.0);
    auto opt = [&](const std::string& key) -> std::optional<double> {
      if (!j.contains(key) || j.at(key).is_null()) return std::nullopt;
      return j.at(key).get<double>();
    };
    for (std::size_t k = 0; k < kCoverageLevels.size(); ++k) {
      m.t_coverage_s[k] = opt(std::string("t") + kCoverageLevelNames[k] + "_s");
      m.path_coverage_m[k] = opt(std::string("path_") + kCoverageLevelNames[k] + "_m");
      m.swept_t_coverage_s[k] = opt(std::string("swept_t") + kCoverageLevelNames[k] + "_s");
      m.swept_path_coverage_m[k] = opt(std::string("swept_path_") + kCoverageLevelNames[k] + "_m");
    }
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
    m.goals_abandoned = wholeNumberOr(path, j, "goals_abandoned", 0);
    m.return_path_m = j.value("return_path_m", 0.0);
    m.return_time_s = j.value("return_time_s", 0.0);
    m.planning_wall_s = j.at("planning_wall_s").get<double>();
    m.wall_s = j.at("wall_s").get<double>();
    if (j.contains("reference") && j.at("reference").is_object()) {
      const auto& t = j.at("reference");
      ReferenceSummary ref;
      ref.tour_length_m = t.at("tour_length_m").get<double>();
      ref.tour_time_s = t.at("tour_time_s").get<double>();
      ref.viewpoints = wholeNumber<std::size_t>(path, t.at("viewpoints"), "reference.viewpoints");
      ref.cover_solver = t.value("cover_solver", std::string());
      r.reference = ref;
    }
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
      t.coverage_reachable = row.cells.size() > 6 ? num(6) : 0.0;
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

}  // namespace exsim
