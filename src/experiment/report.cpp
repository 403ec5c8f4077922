#include "experiment/report.h"

#include <algorithm>
#include <cmath>
#include <cstdarg>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <numbers>
#include <optional>
#include <sstream>

#include "experiment/run_output.h"
#include "grid/bundled_maps.h"
#include "grid/error.h"
#include "grid/map_generators.h"
#include "sim/reachable.h"

namespace exsim {

namespace fs = std::filesystem;

namespace {

std::string fmt(const char* format, ...) {
  char buf[512];
  va_list args;
  va_start(args, format);
  std::vsnprintf(buf, sizeof buf, format, args);
  va_end(args);
  return buf;
}

bool isComplete(const RunResult& r) {
  return r.status == RunStatus::Complete || r.status == RunStatus::Finished;
}

std::string mapStem(const std::string& map) {
  return fs::path(map).stem().string();
}

}  // namespace

// ---- Reading -----------------------------------------------------------------------------

PathShape pathShape(const std::vector<TrajectorySample>& trajectory, double path_length_m) {
  double turn = 0.0, chord = 0.0, turn_moving = 0.0, dist_moving = 0.0;
  for (std::size_t i = 1; i < trajectory.size(); ++i) {
    const Pose2& p = trajectory[i - 1].pose;
    const Pose2& q = trajectory[i].pose;
    const double ds = std::hypot(q.x - p.x, q.y - p.y);
    const double dth = std::abs(wrapAngle(q.theta - p.theta));
    turn += dth;
    chord += ds;
    // A sample pair that moved less than a micrometre is a turn on the spot (or a stop).
    if (ds > 1e-6) {
      turn_moving += dth;
      dist_moving += ds;
    }
  }
  PathShape s;
  const double length = path_length_m > 0.0 ? path_length_m : chord;
  s.heading_change_per_m = length > 0.0 ? turn / length : 0.0;
  s.mean_abs_curvature_per_m = dist_moving > 0.0 ? turn_moving / dist_moving : 0.0;
  return s;
}

ExperimentResults readExperimentResults(const ExperimentSpec& spec, const std::string& dir,
                                        const ResultsReadOptions& options) {
  ExperimentResults out;
  out.dir = dir;
  out.spec = spec;
  auto add = [&](ExperimentRecord rec, bool keep_trajectory) {
    RunResult r = readRunResult(rec.dir, true);
    out.shapes.push_back(pathShape(r.trajectory, r.metrics.path_length_m));
    if (!keep_trajectory) {
      r.trajectory.clear();
      r.trajectory.shrink_to_fit();
    }
    if (!options.timelines) r.timeline.clear();
    rec.result = std::move(r);
    out.records.push_back(std::move(rec));
  };
  for (const ExperimentRun& run : enumerateRuns(spec)) {
    ExperimentRecord rec;
    rec.run = run;
    rec.dir = (fs::path(dir) / "runs" / runDirName(run)).string();
    if (!fs::exists(rec.dir + "/run.json")) {
      out.missing.push_back(rec.dir);
      continue;
    }
    try {
      add(std::move(rec), run.start_index == options.trajectory_start);
    } catch (const std::exception&) {
      // An unreadable run directory counts as not run; the report lists it.
      out.missing.push_back((fs::path(dir) / "runs" / runDirName(run)).string());
    }
  }
  for (const std::string& d : spec.operator_runs) {
    ExperimentRecord rec;
    rec.dir = d;
    rec.run.index = out.records.size();
    rec.run.start_index = -1;
    rec.run.map_index = spec.maps.size();  // no map of the spec, unless matched below
    const RunResult head = readRunResult(d, false);
    rec.run.map = head.map;
    rec.run.strategy = head.strategy;
    for (std::size_t m = 0; m < spec.maps.size(); ++m) {
      if (mapStem(spec.maps[m]) == head.map || spec.maps[m] == head.map) {
        rec.run.map_index = m;
        rec.run.map = spec.maps[m];
      }
    }
    add(std::move(rec), options.trajectory_start >= 0);
  }
  return out;
}

ExperimentResults loadExperimentResults(const std::string& dir, const ResultsReadOptions& options) {
  const std::string file = (fs::path(dir) / "experiment.yaml").string();
  if (!fs::exists(file)) {
    throw InputError(file + ": missing; is this a directory written by exsim bench (--out DIR)?");
  }
  return readExperimentResults(loadExperiment(file), dir, options);
}

// ---- Statistics ----------------------------------------------------------------------------

double binomialUpperTail(int n, int k) {
  if (n < 0) return 0.0;
  if (k <= 0) return 1.0;
  if (k > n) return 0.0;
  if (n <= 62) {
    // C(n, i) for i = 0..n fits in 64 bits up to n = 62, and so does their sum 2^n.
    std::uint64_t c = 1, sum = 0;
    for (int i = 0; i <= n; ++i) {
      if (i >= k) sum += c;
      c = c * static_cast<std::uint64_t>(n - i) / static_cast<std::uint64_t>(i + 1);
    }
    return static_cast<double>(static_cast<long double>(sum) / std::ldexp(1.0L, n));
  }
  long double sum = 0.0L;
  for (int i = k; i <= n; ++i) {
    const long double log_term = std::lgamma(n + 1.0L) - std::lgamma(i + 1.0L) -
                                 std::lgamma(n - i + 1.0L) - n * std::log(2.0L);
    sum += std::exp(log_term);
  }
  return static_cast<double>(std::min(1.0L, sum));
}

double signTestPValue(int holds, int fails, bool two_sided) {
  const int n = holds + fails;
  if (n <= 0) return 1.0;
  if (!two_sided) return binomialUpperTail(n, holds);
  return std::min(1.0, 2.0 * binomialUpperTail(n, std::max(holds, fails)));
}

const char* verdictName(Verdict v) {
  switch (v) {
    case Verdict::Supported:
      return "supported";
    case Verdict::NotSupported:
      return "not supported";
    case Verdict::Mixed:
      return "mixed";
    case Verdict::NotTestable:
      return "not testable";
  }
  return "?";
}

Verdict negateVerdict(Verdict v) {
  if (v == Verdict::Supported) return Verdict::NotSupported;
  if (v == Verdict::NotSupported) return Verdict::Supported;
  return v;
}

namespace {

double mean(const std::vector<double>& v) {
  if (v.empty()) return 0.0;
  double s = 0;
  for (double x : v) s += x;
  return s / static_cast<double>(v.size());
}

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

PairedTest describePairs(const std::vector<double>& a, const std::vector<double>& b) {
  PairedTest t;
  t.pairs = std::min(a.size(), b.size());
  std::vector<double> d, rel;
  for (std::size_t i = 0; i < t.pairs; ++i) {
    d.push_back(a[i] - b[i]);
    if (b[i] != 0.0) rel.push_back((a[i] - b[i]) / std::abs(b[i]));
  }
  t.mean_a = mean(std::vector<double>(a.begin(), a.begin() + static_cast<long>(t.pairs)));
  t.mean_b = mean(std::vector<double>(b.begin(), b.begin() + static_cast<long>(t.pairs)));
  t.mean_diff = mean(d);
  t.median_diff = median(d);
  t.mean_rel_diff = mean(rel);
  return t;
}

bool tied(double a, double b) {
  return std::abs(a - b) <= 1e-9 * std::max(std::abs(a), std::abs(b));
}

}  // namespace

PairedTest testGreater(const std::vector<double>& a, const std::vector<double>& b,
                       const VerdictRule& rule) {
  PairedTest t = describePairs(a, b);
  for (std::size_t i = 0; i < t.pairs; ++i) {
    if (tied(a[i], b[i])) {
      ++t.ties;
    } else if (a[i] > b[i]) {
      ++t.holds;
    } else {
      ++t.fails;
    }
  }
  t.p_value = signTestPValue(static_cast<int>(t.holds), static_cast<int>(t.fails), false);
  if (t.pairs == 0) {
    t.verdict = Verdict::NotTestable;
  } else if (t.holds <= t.fails) {
    t.verdict = Verdict::NotSupported;
  } else {
    t.verdict = t.p_value <= rule.alpha ? Verdict::Supported : Verdict::Mixed;
  }
  return t;
}

PairedTest testSimilar(const std::vector<double>& a, const std::vector<double>& b,
                       const VerdictRule& rule) {
  PairedTest t = describePairs(a, b);
  for (std::size_t i = 0; i < t.pairs; ++i) {
    const double tol = rule.similar_tolerance * 0.5 * (std::abs(a[i]) + std::abs(b[i]));
    if (tied(a[i], b[i])) ++t.ties;
    if (tied(a[i], b[i]) || std::abs(a[i] - b[i]) <= tol) {
      ++t.holds;
    } else {
      ++t.fails;
    }
  }
  // The same rule as testGreater, on "within tolerance" instead of "greater".
  t.p_value = signTestPValue(static_cast<int>(t.holds), static_cast<int>(t.fails), false);
  if (t.pairs == 0) {
    t.verdict = Verdict::NotTestable;
  } else if (t.holds <= t.fails) {
    t.verdict = Verdict::NotSupported;
  } else {
    t.verdict = t.p_value <= rule.alpha ? Verdict::Supported : Verdict::Mixed;
  }
  return t;
}

double kendallTau(const std::vector<double>& x, const std::vector<double>& y) {
  const std::size_t n = std::min(x.size(), y.size());
  if (n < 2) return 0.0;
  long long score = 0;
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = i + 1; j < n; ++j) {
      const double dx = x[i] - x[j], dy = y[i] - y[j];
      if (dx == 0.0 || dy == 0.0) continue;
      score += (dx > 0) == (dy > 0) ? 1 : -1;
    }
  }
  return static_cast<double>(score) / (0.5 * static_cast<double>(n) * static_cast<double>(n - 1));
}

StatusCounts countStatuses(const std::vector<ExperimentRecord>& records) {
  StatusCounts c;
  for (const auto& r : records) {
    switch (r.result.status) {
      case RunStatus::Complete:
        ++c.complete;
        break;
      case RunStatus::Timeout:
        ++c.timeout;
        break;
      case RunStatus::Stuck:
        ++c.stuck;
        break;
      case RunStatus::Finished:
        ++c.finished;
        break;
      default:
        ++c.other;
    }
  }
  return c;
}

// ---- Findings ------------------------------------------------------------------------------

namespace {

enum class Metric { PathLength, Time, HeadingChange };

double metricOf(const ExperimentResults& res, std::size_t i, Metric m) {
  const RunMetrics& x = res.records[i].result.metrics;
  switch (m) {
    case Metric::PathLength:
      return x.path_length_m;
    case Metric::Time:
      return x.exploration_time_s;
    case Metric::HeadingChange:
      return res.shapes[i].heading_change_per_m;
  }
  return 0.0;
}

// The runs of one map by start and strategy.
struct MapRuns {
  std::string name;
  std::string kind;  // bundled kind ("office-cluttered", ...) or empty
  double area_m2 = 0.0;
  bool large = false;
  // start index -> strategy -> record index
  std::vector<std::map<std::string, std::size_t>> by_start;
};

std::vector<MapRuns> groupRuns(const ExperimentResults& res) {
  const ExperimentSpec& spec = res.spec;
  std::vector<MapRuns> maps(spec.maps.size());
  std::vector<std::pair<double, std::size_t>> areas;
  for (std::size_t m = 0; m < spec.maps.size(); ++m) {
    maps[m].name = mapStem(spec.maps[m]);
    if (auto b = findBundledMap(spec.maps[m])) maps[m].kind = b->kind;
    if (auto g = parseGeneratedMapName(spec.maps[m])) maps[m].kind = mapKindName(g->kind);
    maps[m].by_start.resize(static_cast<std::size_t>(std::max(0, spec.starts)));
  }
  std::vector<std::vector<double>> area(spec.maps.size());
  for (std::size_t i = 0; i < res.records.size(); ++i) {
    const ExperimentRecord& r = res.records[i];
    if (r.run.start_index < 0 || r.run.map_index >= maps.size()) continue;
    if (static_cast<std::size_t>(r.run.start_index) >= maps[r.run.map_index].by_start.size())
      continue;
    maps[r.run.map_index].by_start[static_cast<std::size_t>(r.run.start_index)][r.run.strategy] = i;
    // Explored area over coverage estimates the free area of the start's component, from any
    // run, complete or not (a map whose runs all got stuck is still large).
    const RunMetrics& x = r.result.metrics;
    if (x.coverage > 0.01) area[r.run.map_index].push_back(x.explored_area_m2 / x.coverage);
  }
  for (std::size_t m = 0; m < maps.size(); ++m) {
    maps[m].area_m2 = median(area[m]);
    if (!area[m].empty()) areas.emplace_back(maps[m].area_m2, m);
  }
  // The larger half (floor) by explored area: with the paper's five maps, the two campus maps.
  std::sort(areas.begin(), areas.end(),
            [](const auto& x, const auto& y) { return x.first > y.first; });
  for (std::size_t k = 0; k < areas.size() / 2; ++k) maps[areas[k].second].large = true;
  return maps;
}

// The group mean of 'metric' at one start, if every strategy of 'group' ended complete there.
std::optional<double> groupValue(const ExperimentResults& res, const MapRuns& map,
                                 std::size_t start, const std::vector<std::string>& group,
                                 Metric metric) {
  double sum = 0;
  for (const auto& s : group) {
    auto it = map.by_start[start].find(s);
    if (it == map.by_start[start].end() || !isComplete(res.records[it->second].result))
      return std::nullopt;
    sum += metricOf(res, it->second, metric);
  }
  return sum / static_cast<double>(group.size());
}

std::vector<std::string> present(const ExperimentSpec& spec,
                                 std::initializer_list<const char*> ids) {
  std::vector<std::string> out;
  for (const char* id : ids) {
    if (std::find(spec.strategies.begin(), spec.strategies.end(), id) != spec.strategies.end())
      out.emplace_back(id);
  }
  return out;
}

std::string join(const std::vector<std::string>& v, const char* sep = ", ") {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : sep) + x;
  return s;
}

// Paired rows of "group a > group b" (or similar) for every map.
std::vector<FindingRow> pairedRows(const ExperimentResults& res, const std::vector<MapRuns>& maps,
                                   const std::vector<std::string>& a,
                                   const std::vector<std::string>& b, Metric metric, bool similar,
                                   const VerdictRule& rule) {
  std::vector<FindingRow> rows;
  for (const MapRuns& m : maps) {
    FindingRow row;
    row.map = m.name;
    row.large = m.large;
    row.area_m2 = m.area_m2;
    std::vector<double> va, vb;
    if (!a.empty() && !b.empty()) {
      for (std::size_t s = 0; s < m.by_start.size(); ++s) {
        const auto x = groupValue(res, m, s, a, metric);
        const auto y = groupValue(res, m, s, b, metric);
        if (x && y) {
          va.push_back(*x);
          vb.push_back(*y);
        } else {
          ++row.excluded;
        }
      }
    }
    row.test = similar ? testSimilar(va, vb, rule) : testGreater(va, vb, rule);
    rows.push_back(row);
  }
  return rows;
}

Verdict combine(const std::vector<Verdict>& vs) {
  bool any = false, all_sup = true, all_not = true;
  for (Verdict v : vs) {
    if (v == Verdict::NotTestable) continue;
    any = true;
    all_sup = all_sup && v == Verdict::Supported;
    all_not = all_not && v == Verdict::NotSupported;
  }
  if (!any) return Verdict::NotTestable;
  if (all_sup) return Verdict::Supported;
  if (all_not) return Verdict::NotSupported;
  return Verdict::Mixed;
}

std::string tally(const std::vector<FindingRow>& rows, bool large_only) {
  int sup = 0, nots = 0, mixed = 0, untestable = 0, n = 0;
  for (const auto& r : rows) {
    if (large_only && !r.large) continue;
    ++n;
    switch (r.test.verdict) {
      case Verdict::Supported:
        ++sup;
        break;
      case Verdict::NotSupported:
        ++nots;
        break;
      case Verdict::Mixed:
        ++mixed;
        break;
      case Verdict::NotTestable:
        ++untestable;
        break;
    }
  }
  std::string s = fmt("supported on %d of %d %s, not supported on %d, mixed on %d", sup, n,
                      large_only ? "large maps" : "maps", nots, mixed);
  if (untestable) s += fmt(", not testable on %d", untestable);
  return s;
}

void finishOverall(Finding& f, bool large_only) {
  std::vector<Verdict> vs;
  for (const auto& r : f.rows) {
    if (!large_only || r.large) vs.push_back(r.test.verdict);
  }
  f.overall = combine(vs);
  f.summary = tally(f.rows, large_only);
}

}  // namespace

std::vector<Finding> analyzeFindings(const ExperimentResults& res, const VerdictRule& rule) {
  const std::vector<MapRuns> maps = groupRuns(res);
  const auto nonstop = present(res.spec, {"srg", "cr"});
  const auto stop = present(res.spec, {"ssrg", "crs"});
  const auto ssrg = present(res.spec, {"ssrg"});
  const auto crs = present(res.spec, {"crs"});
  const std::string ns = "non-stopping (" + join(nonstop, "+") + ")";
  const std::string st = "stopping (" + join(stop, "+") + ")";
  std::vector<Finding> out;

  Finding a1;
  a1.id = "a1";
  a1.claim = "Non-stopping strategies (srg, cr) drive longer paths than stopping ones (ssrg, crs).";
  a1.measure =
      "Per start: mean path length of the non-stopping strategies against the mean of "
      "the stopping ones; holds when the non-stopping mean is longer.";
  a1.a_label = ns;
  a1.b_label = st;
  a1.unit = "m";
  a1.rows = pairedRows(res, maps, nonstop, stop, Metric::PathLength, false, rule);
  finishOverall(a1, false);
  out.push_back(a1);

  Finding a2;
  a2.id = "a2";
  a2.claim = "... and jerkier paths.";
  a2.measure =
      "Per start: heading change per metre of path (sum of |change of heading| over "
      "the trajectory samples, turns on the spot included, over the path length), "
      "non-stopping mean against stopping mean; holds when the non-stopping paths turn "
      "more per metre.";
  a2.a_label = ns;
  a2.b_label = st;
  a2.unit = "rad/m";
  a2.rows = pairedRows(res, maps, nonstop, stop, Metric::HeadingChange, false, rule);
  finishOverall(a2, false);
  out.push_back(a2);

  // a3: the relative excess of a1, compared across maps.
  Finding a3;
  a3.id = "a3";
  a3.claim = "... especially in clutter and on large maps.";
  a3.measure =
      "The mean paired relative excess of non-stopping path length, (non-stopping - "
      "stopping) / stopping, from a1, compared between office-cluttered and "
      "office-empty (clutter) and between the larger and the smaller half of the maps "
      "(size). A comparison of means across maps, not a significance test.";
  a3.a_label = ns;
  a3.b_label = st;
  a3.unit = "m";
  a3.rows = a1.rows;
  {
    std::optional<double> clutter, empty;
    std::vector<double> big, small;
    for (std::size_t m = 0; m < maps.size(); ++m) {
      const FindingRow& r = a1.rows[m];
      if (r.test.pairs == 0) continue;
      if (maps[m].kind == "office-cluttered") clutter = r.test.mean_rel_diff;
      if (maps[m].kind == "office-empty") empty = r.test.mean_rel_diff;
      (r.large ? big : small).push_back(r.test.mean_rel_diff);
    }
    Verdict vc = Verdict::NotTestable, vl = Verdict::NotTestable;
    std::string sc, sl;
    if (clutter && empty) {
      vc = *clutter > *empty ? Verdict::Supported : Verdict::NotSupported;
      sc = fmt("clutter: excess %+.1f%% on office-cluttered against %+.1f%% on office-empty (%s)",
               100 * *clutter, 100 * *empty, verdictName(vc));
    } else {
      sc = "clutter: not testable (needs both office-empty and office-cluttered)";
    }
    if (!big.empty() && !small.empty()) {
      vl = mean(big) > mean(small) ? Verdict::Supported : Verdict::NotSupported;
      sl =
          fmt("size: mean excess %+.1f%% on the larger half of the maps against %+.1f%% on the "
              "smaller half (%s)",
              100 * mean(big), 100 * mean(small), verdictName(vl));
    } else {
      sl = "size: not testable (needs at least two maps with paired starts)";
    }
    a3.overall = combine({vc, vl});
    a3.summary = sc + "; " + sl;
  }
  out.push_back(a3);

  Finding b;
  b.id = "b";
  b.claim = "Yet non-stopping strategies finish sooner on large maps.";
  b.measure =
      "Per start: mean exploration time of the stopping strategies against the mean of "
      "the non-stopping ones; holds when the stopping mean is longer (the non-stopping "
      "ones finish sooner). The overall verdict is over the large maps.";
  b.a_label = st;
  b.b_label = ns;
  b.unit = "s";
  b.rows = pairedRows(res, maps, stop, nonstop, Metric::Time, false, rule);
  finishOverall(b, true);
  if (b.overall == Verdict::NotTestable && maps.size() < 2)
    b.summary += " (needs at least two maps to tell large from small)";
  out.push_back(b);

  Finding c1;
  c1.id = "c1";
  c1.claim = "ssrg and crs drive similar path lengths.";
  c1.measure =
      fmt("Per start: path length of ssrg against crs; a pair holds when they differ by at most "
          "%.0f%% of their mean (the sign test asks whether pairs within the tolerance are "
          "significantly more common than pairs outside it).",
          100 * rule.similar_tolerance);
  c1.a_label = "ssrg";
  c1.b_label = "crs";
  c1.holds_label = "within tolerance";
  c1.fails_label = "outside";
  c1.unit = "m";
  c1.rows = pairedRows(res, maps, ssrg, crs, Metric::PathLength, true, rule);
  finishOverall(c1, false);
  out.push_back(c1);

  Finding c2;
  c2.id = "c2";
  c2.claim = "... and crs finishes sooner.";
  c2.measure = "Per start: exploration time of ssrg against crs; holds when ssrg takes longer.";
  c2.a_label = "ssrg";
  c2.b_label = "crs";
  c2.unit = "s";
  c2.rows = pairedRows(res, maps, ssrg, crs, Metric::Time, false, rule);
  finishOverall(c2, false);
  out.push_back(c2);

  Finding d;
  d.id = "d";
  d.claim = "Shorter paths do not imply quicker exploration.";
  d.measure =
      "Per start: Kendall's tau between the path lengths and the exploration times of "
      "the strategies that ended complete there (at least two). Shorter paths imply "
      "quicker exploration at that start when tau > 0; the claim is not supported "
      "where tau > 0 at significantly more starts than tau < 0 (one-sided sign test), "
      "supported where tau > 0 at no more starts than tau < 0, mixed otherwise.";
  d.a_label = "tau(path, time)";
  d.b_label = "0";
  d.holds_label = "tau > 0 (shorter was quicker)";
  d.fails_label = "tau < 0";
  d.unit = "tau";
  long long concordant = 0, discordant = 0;
  for (const MapRuns& m : maps) {
    FindingRow row;
    row.map = m.name;
    row.large = m.large;
    row.area_m2 = m.area_m2;
    std::vector<double> taus;
    for (const auto& at_start : m.by_start) {
      std::vector<double> len, time;
      for (const auto& s : res.spec.strategies) {
        auto it = at_start.find(s);
        if (it == at_start.end() || !isComplete(res.records[it->second].result)) continue;
        len.push_back(metricOf(res, it->second, Metric::PathLength));
        time.push_back(metricOf(res, it->second, Metric::Time));
      }
      if (len.size() < 2) {
        ++row.excluded;
        continue;
      }
      taus.push_back(kendallTau(len, time));
      for (std::size_t i = 0; i < len.size(); ++i) {
        for (std::size_t j = i + 1; j < len.size(); ++j) {
          const double dl = len[i] - len[j], dt = time[i] - time[j];
          if (dl == 0.0 || dt == 0.0) continue;
          ((dl > 0) == (dt > 0) ? concordant : discordant) += 1;
        }
      }
    }
    row.test = testGreater(taus, std::vector<double>(taus.size(), 0.0), rule);
    row.test.verdict = negateVerdict(row.test.verdict);
    d.rows.push_back(row);
  }
  finishOverall(d, false);
  if (concordant + discordant > 0) {
    d.summary +=
        fmt("; of %lld strategy pairs at the same start, %.0f%% had the shorter path "
            "but the longer time",
            concordant + discordant,
            100.0 * static_cast<double>(discordant) / static_cast<double>(concordant + discordant));
  }
  out.push_back(d);
  return out;
}

// ---- The report ----------------------------------------------------------------------------

namespace {

std::string statusLine(const StatusCounts& c) {
  std::string s = fmt("%zu complete, %zu timeout, %zu stuck", c.complete, c.timeout, c.stuck);
  if (c.finished) s += fmt(", %zu finished by the operator", c.finished);
  if (c.other) s += fmt(", %zu other", c.other);
  return s;
}

std::string valueText(double v, const std::string& unit) {
  if (unit == "s") return fmt("%.1f", v);
  if (unit == "m") return fmt("%.2f", v);
  return fmt("%.3f", v);
}

std::string pText(double p) {
  return p >= 0.001 ? fmt("%.3f", p) : fmt("%.1e", p);
}

std::string findingTable(const Finding& f) {
  std::ostringstream os;
  if (f.unit == "tau") {
    os << "| map | large | free area [m²] | starts (left out) | " << f.holds_label << " | "
       << f.fails_label << " | tau = 0 | mean tau | p | verdict |\n"
       << "|---|---|---:|---:|---:|---:|---:|---:|---:|---|\n";
    for (const FindingRow& r : f.rows) {
      const PairedTest& t = r.test;
      os << "| " << r.map << " | " << (r.large ? "yes" : "no") << " | " << fmt("%.1f", r.area_m2)
         << " | " << t.pairs << " (" << r.excluded << ") | " << t.holds << " | " << t.fails << " | "
         << t.ties << " | " << fmt("%+.2f", t.mean_a) << " | " << pText(t.p_value) << " | **"
         << verdictName(t.verdict) << "** |\n";
    }
    return os.str();
  }
  os << "| map | large | free area [m²] | starts paired (left out) | " << f.holds_label << " | "
     << f.fails_label << " | ties | mean " << f.a_label << " [" << f.unit << "] | mean "
     << f.b_label << " [" << f.unit
     << "] | mean difference | mean relative difference | p | "
        "verdict |\n"
     << "|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---|\n";
  for (const FindingRow& r : f.rows) {
    const PairedTest& t = r.test;
    os << "| " << r.map << " | " << (r.large ? "yes" : "no") << " | " << fmt("%.1f", r.area_m2)
       << " | " << t.pairs << " (" << r.excluded << ") | " << t.holds << " | " << t.fails << " | "
       << t.ties << " | " << valueText(t.mean_a, f.unit) << " | " << valueText(t.mean_b, f.unit)
       << " | " << valueText(t.mean_diff, f.unit) << " | " << fmt("%+.1f%%", 100 * t.mean_rel_diff)
       << " | " << pText(t.p_value) << " | **" << verdictName(t.verdict) << "** |\n";
  }
  return os.str();
}

std::string pm(const Stats& s, const char* f) {
  return fmt(f, s.mean) + " ± " + fmt(f, s.std);
}

}  // namespace

// Issue 17 §1-2: what the robot could see at all (per map, noted when it is much less than
// the free space), and the competitive ratios against the offline reference tour.
std::string reachableAndCompetitiveSection(const ExperimentResults& res,
                                           const std::vector<std::string>& map_names,
                                           const std::vector<std::string>& strategies) {
  std::ostringstream os;
  os << "\n## Reachable coverage and competitive ratio\n\n"
        "`coverage_reachable` is the known free share of the *reachable observable area*: the "
        "free cells the scanner could see (line of sight within range) from some pose the robot "
        "can reach (docs/reference_tour.md). T90 is the time it first reached 90 % (runs that "
        "never did are left out and counted). The competitive ratio is the run's path length "
        "(time) over that of the offline reference tour from the same start, which knows the "
        "map: a near-optimal tour, so an **upper bound** of the optimum and the ratios are "
        "**estimates from below** (theory: a 26.5-competitive strategy for simple polygons, "
        "Hoffmann et al. 2001; 4/3 for simple grid polygons, with a lower bound of 7/6, Icking "
        "et al. 2005). The tour stops for each scan while a run also sees as it drives, so a "
        "path ratio below 1 is possible; the time ratio charges the tour its scans.\n";
  // Per map: reachable area against the free area estimate (explored area over coverage).
  std::vector<std::string> notes;
  for (std::size_t m = 0; m < map_names.size(); ++m) {
    std::vector<double> reach, free_est;
    for (const auto& r : res.records) {
      if (r.run.map_index != m) continue;
      const RunMetrics& x = r.result.metrics;
      if (x.reachable_area_m2 > 0) reach.push_back(x.reachable_area_m2);
      if (x.coverage > 0.01) free_est.push_back(x.explored_area_m2 / x.coverage);
    }
    if (reach.empty() || free_est.empty()) continue;
    const double a = median(reach), f = median(free_est);
    if (a < kSmallReachableShare * f)
      notes.push_back(
          fmt("**%s**: the robot can see only %.0f of about %.0f m² of free space "
              "(%.0f %%): openings narrower than the robot. Read `coverage` "
              "against that, or use `coverage_reachable`.",
              map_names[m].c_str(), a, f, 100 * a / f));
  }
  for (const auto& n : notes) os << "\n- " << n;
  if (!notes.empty()) os << "\n";
  os << "\n| map | strategy | n | reachable area [m²] | coverage reachable | T90 [s] (reached) | "
        "tour [m] | tour [s] | CR path (median) | CR time (median) |\n"
        "|---|---|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  bool any_ratio = false;
  for (std::size_t m = 0; m < map_names.size(); ++m) {
    for (const auto& s : strategies) {
      std::vector<double> reach, cov, t90, tour_m, tour_s, crp, crt;
      std::size_t n = 0;
      for (const auto& r : res.records) {
        if (r.run.map_index != m || r.run.strategy != s) continue;
        ++n;
        const RunMetrics& x = r.result.metrics;
        reach.push_back(x.reachable_area_m2);
        cov.push_back(x.coverage_reachable);
        if (x.t_coverage_s[1]) t90.push_back(*x.t_coverage_s[1]);
        if (r.result.reference) {
          tour_m.push_back(r.result.reference->tour_length_m);
          tour_s.push_back(r.result.reference->tour_time_s);
        }
        if (const auto v = competitiveRatioPath(r.result)) crp.push_back(*v);
        if (const auto v = competitiveRatioTime(r.result)) crt.push_back(*v);
      }
      if (n == 0) continue;
      any_ratio = any_ratio || !crp.empty();
      auto med = [&](const std::vector<double>& v, const char* f) {
        return v.empty() ? std::string("–") : fmt(f, median(v));
      };
      os << "| " << map_names[m] << " | " << s << " | " << n << " | " << med(reach, "%.1f") << " | "
         << (cov.empty() ? std::string("–") : fmt("%.1f%%", 100 * median(cov))) << " | "
         << (t90.empty() ? std::string("–") : fmt("%.0f", median(t90))) << fmt(" (%zu)", t90.size())
         << " | " << med(tour_m, "%.1f") << " | " << med(tour_s, "%.0f") << " | "
         << med(crp, "%.2f") << " | " << med(crt, "%.2f") << " |\n";
    }
  }
  if (!any_ratio)
    os << "\nNo reference tours in these runs (run.json without `reference`: written before "
          "exsim bench computed them).\n";
  return os.str();
}

std::string reportMarkdown(const ExperimentResults& res,
                           const std::vector<std::string>& figure_files, const VerdictRule& rule) {
  const ExperimentSpec& spec = res.spec;
  std::ostringstream os;
  std::vector<std::string> map_names;
  for (const auto& m : spec.maps) map_names.push_back(mapStem(m));
  os << "# Experiment report: " << fs::path(res.dir).lexically_normal().filename().string()
     << "\n\n";
  os << "Written by `exsim report` from the runs in this directory; the experiment file is "
        "`experiment.yaml` (a copy of the file given to `exsim bench`).\n\n";
  os << "- Maps: " << join(map_names) << "\n";
  os << "- Random starts per map: " << spec.starts << ", seed " << spec.seed << "\n";
  os << "- Strategies: " << join(spec.strategies) << "\n";
  if (!spec.operator_runs.empty()) os << "- Operator runs: " << spec.operator_runs.size() << "\n";
  const std::size_t expected =
      spec.maps.size() * static_cast<std::size_t>(spec.starts) * spec.strategies.size();
  const std::size_t strategy_runs = res.records.size() - spec.operator_runs.size();
  os << "- Runs found: " << strategy_runs << " of " << expected;
  if (!res.missing.empty()) os << " (" << res.missing.size() << " missing or unreadable)";
  os << "\n";

  // How the runs ended.
  std::vector<ExperimentRecord> strategy_records(
      res.records.begin(), res.records.begin() + static_cast<long>(strategy_runs));
  os << "- How they ended: " << statusLine(countStatuses(strategy_records)) << "\n\n";
  os << "## How the runs ended\n\n| map | strategy | runs | complete | timeout | stuck |\n"
        "|---|---|---:|---:|---:|---:|\n";
  std::vector<std::string> all_strategies = spec.strategies;
  for (const auto& r : res.records) {
    if (std::find(all_strategies.begin(), all_strategies.end(), r.run.strategy) ==
        all_strategies.end())
      all_strategies.push_back(r.run.strategy);
  }
  for (std::size_t m = 0; m < spec.maps.size(); ++m) {
    for (const auto& s : all_strategies) {
      std::vector<ExperimentRecord> sel;
      for (const auto& r : res.records) {
        if (r.run.map_index == m && r.run.strategy == s) sel.push_back(r);
      }
      if (sel.empty()) continue;
      const StatusCounts c = countStatuses(sel);
      os << "| " << map_names[m] << " | " << s << " | " << c.total() << " | "
         << c.complete + c.finished << " | " << c.timeout << " | " << c.stuck << " |\n";
    }
  }
  if (!res.missing.empty()) {
    os << "\nMissing runs (no readable run.json):\n\n";
    for (std::size_t i = 0; i < res.missing.size() && i < 20; ++i)
      os << "- `" << fs::path(res.missing[i]).filename().string() << "`\n";
    if (res.missing.size() > 20) os << "- ... and " << res.missing.size() - 20 << " more\n";
  }

  // Summary tables, one per map.
  os << "\n## Summary per map and strategy\n\nMean ± sample standard deviation over the runs "
        "(all runs, whatever their end; see the table above), median and range.\n";
  for (std::size_t m = 0; m < spec.maps.size(); ++m) {
    os << "\n### " << map_names[m] << "\n\n";
    os << "| strategy | n | complete | path length [m] | median | min – max | time [s] | median "
          "| min – max | coverage | swept coverage | heading change [rad/m] |\n"
          "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
    for (const auto& s : all_strategies) {
      std::vector<double> len, time, cov, swept, turn;
      std::size_t complete = 0;
      for (std::size_t i = 0; i < res.records.size(); ++i) {
        const auto& r = res.records[i];
        if (r.run.map_index != m || r.run.strategy != s) continue;
        len.push_back(r.result.metrics.path_length_m);
        time.push_back(r.result.metrics.exploration_time_s);
        cov.push_back(r.result.metrics.coverage);
        swept.push_back(r.result.metrics.swept_coverage);
        turn.push_back(res.shapes[i].heading_change_per_m);
        complete += isComplete(r.result);
      }
      if (len.empty()) continue;
      const Stats l = computeStats(len), t = computeStats(time);
      os << "| " << s << " | " << l.n << " | " << complete << " | " << pm(l, "%.2f") << " | "
         << fmt("%.2f", l.median) << " | " << fmt("%.2f – %.2f", l.min, l.max) << " | "
         << pm(t, "%.1f") << " | " << fmt("%.1f", t.median) << " | "
         << fmt("%.1f – %.1f", t.min, t.max) << " | " << fmt("%.1f%%", 100 * mean(cov)) << " | "
         << fmt("%.1f%%", 100 * mean(swept)) << " | " << fmt("%.3f", mean(turn)) << " |\n";
    }
  }

  os << reachableAndCompetitiveSection(res, map_names, all_strategies);

  if (!figure_files.empty()) {
    os << "\n## Figures\n\n";
    for (const auto& f : figure_files) {
      const fs::path p(f);
      if (p.extension() == ".png") {
        fs::path svg = p;
        svg.replace_extension(".svg");
        const std::string stem = p.stem().string();
        std::string caption = stem;
        if (stem.rfind("trajectories_", 0) == 0) {
          caption = "Trajectories on " + stem.substr(13) +
                    " from start 0, one panel per "
                    "strategy (paper Figs. 6–8)";
        } else if (stem == "path_length") {
          caption = "Path length, mean ± standard deviation (paper Fig. 9)";
        } else if (stem == "exploration_time") {
          caption = "Exploration time, mean ± standard deviation (paper Fig. 10)";
        } else if (stem == "coverage") {
          caption = "Coverage over time";
        } else if (stem == "swept_coverage") {
          caption = "Swept coverage over time (free cells in blocks some beam has seen)";
        }
        os << "### " << caption << "\n\n![" << stem << "](" << f << ")";
        if (std::find(figure_files.begin(), figure_files.end(), svg.string()) != figure_files.end())
          os << "  \n[SVG](" << svg.string() << ")";
        os << "\n\n";
      }
    }
  }

  os << "\n## The paper's findings, tested\n\n"
     << "Every comparison is **paired by start**: the same map, the same random start (index "
        "and pose), different strategies. Only starts where every run needed for the pair "
        "ended `complete` are paired; the others are counted as left out (a timed-out run's "
        "time and length are cut off, not measured). Verdicts per map: **supported** when the "
        "relation holds at more starts than the opposite and the exact one-sided sign test "
        "(binomial, p = 1/2, ties dropped) gives p ≤ "
     << fmt("%.3g", rule.alpha)
     << "; **not supported** when it holds at no more starts than the opposite; **mixed** "
        "otherwise. With n paired starts the smallest possible one-sided p is 2^-n (n = 4: "
        "0.0625), so small experiments can give at most *mixed*. Over maps: supported (or not) "
        "when every testable map agrees, mixed otherwise.\n\n";
  for (const Finding& f : analyzeFindings(res, rule)) {
    os << "### (" << f.id << ") " << f.claim << "\n\n";
    os << "*Measured:* " << f.measure << "\n\n";
    if (f.id != "a3") {
      os << findingTable(f) << "\n";
    } else {
      os << "| map | large | free area [m²] | starts paired | mean relative excess of the "
            "non-stopping path length |\n|---|---|---:|---:|---:|\n";
      for (const FindingRow& r : f.rows) {
        os << "| " << r.map << " | " << (r.large ? "yes" : "no") << " | " << fmt("%.1f", r.area_m2)
           << " | " << r.test.pairs << " | "
           << (r.test.pairs ? fmt("%+.1f%%", 100 * r.test.mean_rel_diff) : std::string("–"))
           << " |\n";
      }
      os << "\n";
    }
    os << "**Overall: " << verdictName(f.overall) << "** — " << f.summary << ".\n\n";
  }
  os << "Large maps (the larger half by free area, estimated per run as explored area over "
        "coverage): ";
  {
    std::vector<std::string> large;
    const auto maps = groupRuns(res);
    for (const auto& m : maps) {
      if (m.large) large.push_back(m.name + fmt(" (%.0f m²)", m.area_m2));
    }
    os << (large.empty() ? std::string("none (needs at least two maps)") : join(large)) << ".\n";
  }
  return os.str();
}

std::string writeReport(const ExperimentResults& res, const std::vector<std::string>& figure_files,
                        const VerdictRule& rule) {
  const std::string path = (fs::path(res.dir) / "report.md").string();
  writeFileAtomically(path, reportMarkdown(res, figure_files, rule));
  return path;
}

}  // namespace exsim
