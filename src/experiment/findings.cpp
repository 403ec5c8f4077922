#include "experiment/findings.h"

#include <algorithm>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <filesystem>
#include <map>

#include "experiment/text_format.h"
#include "grid/bundled_maps.h"
#include "grid/map_generators.h"

namespace exsim {

namespace fs = std::filesystem;

namespace {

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
    maps[m].name = mapStemOf(spec.maps[m]);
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
    maps[m].area_m2 = sampleMedian(area[m]);
    if (!area[m].empty()) areas.emplace_back(maps[m].area_m2, m);
  }
  // The larger half (floor) by explored area: with the paper's five maps, the two campus maps.
  std::sort(areas.begin(), areas.end(),
            [](const auto& x, const auto& y) { return x.first > y.first; });
  for (std::size_t k = 0; k < areas.size() / 2; ++k) maps[areas[k].second].large = true;
  return maps;
}

// The group mean of 'metric' at one start, if every strategy of 'group' ended complete there
// with a value of the metric.
std::optional<double> groupValue(const ExperimentResults& res, const MapRuns& map,
                                 std::size_t start, const std::vector<std::string>& group,
                                 const std::string& metric) {
  double sum = 0;
  for (const auto& s : group) {
    auto it = map.by_start[start].find(s);
    if (it == map.by_start[start].end() || !isCompleteRun(res.records[it->second].result))
      return std::nullopt;
    const auto v = claimMetricValue(res, it->second, metric);
    if (!v) return std::nullopt;
    sum += *v;
  }
  return sum / static_cast<double>(group.size());
}

// The strategies of 'group' that the experiment ran.
std::vector<std::string> present(const ExperimentSpec& spec,
                                 const std::vector<std::string>& group) {
  std::vector<std::string> out;
  for (const auto& id : group) {
    if (std::find(spec.strategies.begin(), spec.strategies.end(), id) != spec.strategies.end())
      out.push_back(id);
  }
  return out;
}

std::string groupLabel(const std::string& label, const std::vector<std::string>& group) {
  return label.empty() ? joinText(group, "+") : label + " (" + joinText(group, "+") + ")";
}

// Paired rows of "group a > group b" (or similar) for every map.
std::vector<FindingRow> pairedRows(const ExperimentResults& res, const std::vector<MapRuns>& maps,
                                   const std::vector<std::string>& a,
                                   const std::vector<std::string>& b, const std::string& metric,
                                   bool similar, const VerdictRule& rule, std::uint64_t seed) {
  std::vector<FindingRow> rows;
  for (std::size_t m = 0; m < maps.size(); ++m) {
    const MapRuns& map = maps[m];
    FindingRow row;
    row.map = map.name;
    row.large = map.large;
    row.area_m2 = map.area_m2;
    std::vector<double> va, vb;
    if (!a.empty() && !b.empty()) {
      for (std::size_t s = 0; s < map.by_start.size(); ++s) {
        const auto x = groupValue(res, map, s, a, metric);
        const auto y = groupValue(res, map, s, b, metric);
        if (x && y) {
          va.push_back(*x);
          vb.push_back(*y);
        } else {
          ++row.excluded;
        }
      }
    }
    const std::uint64_t row_seed = seed * 1000003u + m;
    row.test = similar ? testSimilar(va, vb, rule, row_seed) : testGreater(va, vb, rule, row_seed);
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
  std::string s = formatText("supported on %d of %d %s, not supported on %d, mixed on %d", sup, n,
                             large_only ? "large maps" : "maps", nots, mixed);
  if (untestable) s += formatText(", not testable on %d", untestable);
  return s;
}

// The verdict of an existence claim from the interval of its share of counterexamples.
Verdict existenceVerdict(std::size_t trials, const Proportion& share, const VerdictRule& rule) {
  if (trials == 0) return Verdict::NotTestable;
  if (share.lo > rule.existence_share) return Verdict::Supported;
  if (share.hi < rule.existence_share) return Verdict::NotSupported;
  return Verdict::Mixed;
}

// Trials for a one-sided test of a share p against p0 at level 'alpha' with 'power' (normal
// approximation); -1 when p <= p0.
int trialsNeeded(double p, double p0, double alpha, double power) {
  if (!(p > p0) || p >= 1.0) return p >= 1.0 && p0 < 1.0 ? 1 : -1;
  const double za = normalQuantile(1.0 - alpha), zb = normalQuantile(power);
  const double n =
      std::pow((za * std::sqrt(p0 * (1 - p0)) + zb * std::sqrt(p * (1 - p))) / (p - p0), 2.0);
  return n > 1e7 ? -1 : static_cast<int>(std::ceil(n));
}

// Does a map selector of an excess contrast (claims.h) pick map 'm'?
bool selects(const std::string& selector, const MapRuns& m) {
  if (selector == "large") return m.large;
  if (selector == "small") return !m.large;
  return selector == m.kind || selector == m.name;
}

std::string generatedMeasure(const Claim& c, const std::string& a, const std::string& b,
                             const VerdictRule& rule) {
  switch (c.test) {
    case ClaimTest::Greater:
    case ClaimTest::Less:
      return "Per start: " + c.metric + " of " + a + " against " + b + "; holds when " + a +
             " has the larger value.";
    case ClaimTest::Similar:
      return formatText(
          "Per start: %s of %s against %s; a pair holds when they differ by at most %.0f%% "
          "of their mean.",
          c.metric.c_str(), a.c_str(), b.c_str(), 100 * rule.similar_tolerance);
    case ClaimTest::Discordance:
      return "An existence claim: every pair of strategies that ended complete from the same "
             "start is a trial; it is a counterexample when the smaller " +
             c.metric + " came with the larger " + c.other_metric + ".";
    case ClaimTest::ExcessContrast:
      return "The mean paired relative excess of (" + c.of + ") compared between sets of maps.";
  }
  return "";
}

}  // namespace

namespace {

// Every metric a claim may compare, with how to read it from a run: the one list behind
// claimMetricNames() and claimMetricValue(), built once.
struct ClaimMetric {
  const char* name;
  std::optional<double> (*get)(const RunResult& run, const PathShape* shape);
};

std::optional<double> some(double v) {
  return v;
}

const std::vector<ClaimMetric>& claimMetrics() {
  using R = const RunResult&;
  using S = const PathShape*;
  static const std::vector<ClaimMetric> table = {
      {"path_length_m", [](R r, S) { return some(r.metrics.path_length_m); }},
      {"exploration_time_s", [](R r, S) { return some(r.metrics.exploration_time_s); }},
      {"heading_change_per_m",
       [](R, S s) { return s ? some(s->heading_change_per_m) : std::nullopt; }},
      {"mean_abs_curvature_per_m",
       [](R, S s) { return s ? some(s->mean_abs_curvature_per_m) : std::nullopt; }},
      {"coverage", [](R r, S) { return some(r.metrics.coverage); }},
      {"swept_coverage", [](R r, S) { return some(r.metrics.swept_coverage); }},
      {"coverage_reachable", [](R r, S) { return some(r.metrics.coverage_reachable); }},
      {"explored_area_m2", [](R r, S) { return some(r.metrics.explored_area_m2); }},
      {"t50_s", [](R r, S) { return r.metrics.t_coverage_s[0]; }},
      {"t90_s", [](R r, S) { return r.metrics.t_coverage_s[1]; }},
      {"t99_s", [](R r, S) { return r.metrics.t_coverage_s[2]; }},
      {"path_50_m", [](R r, S) { return r.metrics.path_coverage_m[0]; }},
      {"path_90_m", [](R r, S) { return r.metrics.path_coverage_m[1]; }},
      {"path_99_m", [](R r, S) { return r.metrics.path_coverage_m[2]; }},
      {"swept_coverage_reachable", [](R r, S) { return some(r.metrics.swept_coverage_reachable); }},
      {"swept_t50_s", [](R r, S) { return r.metrics.swept_t_coverage_s[0]; }},
      {"swept_t90_s", [](R r, S) { return r.metrics.swept_t_coverage_s[1]; }},
      {"swept_t99_s", [](R r, S) { return r.metrics.swept_t_coverage_s[2]; }},
      {"contacts", [](R r, S) { return some(r.metrics.contacts); }},
      {"holds", [](R r, S) { return some(r.metrics.holds); }},
      {"time_held_s", [](R r, S) { return some(r.metrics.time_held_s); }},
      {"time_stopped_s", [](R r, S) { return some(r.metrics.time_stopped_s); }},
      {"stops", [](R r, S) { return some(r.metrics.stops); }},
      {"replans", [](R r, S) { return some(r.metrics.replans); }},
      {"goals_abandoned", [](R r, S) { return some(r.metrics.goals_abandoned); }},
      {"competitive_ratio_path", [](R r, S) { return competitiveRatioPath(r); }},
      {"competitive_ratio_time", [](R r, S) { return competitiveRatioTime(r); }},
  };
  return table;
}

}  // namespace

const std::vector<std::string>& claimMetricNames() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> out;
    for (const ClaimMetric& m : claimMetrics()) out.emplace_back(m.name);
    return out;
  }();
  return names;
}

std::optional<double> claimMetricValue(const ExperimentResults& res, std::size_t i,
                                       const std::string& metric) {
  const PathShape* shape = i < res.shapes.size() ? &res.shapes[i] : nullptr;
  for (const ClaimMetric& m : claimMetrics()) {
    if (metric == m.name) return m.get(res.records[i].result, shape);
  }
  return std::nullopt;
}

std::vector<Finding> analyzeFindings(const ExperimentResults& res, const VerdictRule& rule) {
  const std::vector<MapRuns> maps = groupRuns(res);
  std::vector<Claim> claims = paperClaims();
  const std::size_t paper = claims.size();
  claims.insert(claims.end(), res.spec.claims.begin(), res.spec.claims.end());
  std::vector<Finding> out(claims.size());

  // 1. Every claim but the contrasts, map by map.
  for (std::size_t k = 0; k < claims.size(); ++k) {
    const Claim& c = claims[k];
    Finding& f = out[k];
    f.id = c.id;
    f.claim = c.text;
    f.test = c.test;
    f.metric = c.metric;
    f.from_paper = k < paper;
    f.unit = claimMetricUnit(c.metric);
    std::vector<std::string> a = present(res.spec, c.a), b = present(res.spec, c.b);
    std::string a_label = c.a_label, b_label = c.b_label;
    if (c.test == ClaimTest::Less) {
      // "a < b" is "b > a".
      std::swap(a, b);
      std::swap(a_label, b_label);
    }
    f.a_group = a;
    f.b_group = b;
    f.a_label = groupLabel(a_label, a);
    f.b_label = groupLabel(b_label, b);
    f.measure = c.measure.empty() ? generatedMeasure(c, f.a_label, f.b_label, rule) : c.measure;
    if (c.test == ClaimTest::Similar) {
      f.holds_label = "within tolerance";
      f.fails_label = "outside";
    }
    switch (c.test) {
      case ClaimTest::Greater:
      case ClaimTest::Less:
      case ClaimTest::Similar:
        f.rows = pairedRows(res, maps, a, b, c.metric, c.test == ClaimTest::Similar, rule, k + 1);
        break;
      case ClaimTest::Discordance: {
        const std::vector<std::string> group = c.a.empty() ? res.spec.strategies : a;
        f.a_group = group;
        f.b_group.clear();
        f.a_label = joinText(group, "+");
        f.holds_label = "counterexamples";
        f.fails_label = "trials";
        for (const MapRuns& m : maps) {
          FindingRow row;
          row.map = m.name;
          row.large = m.large;
          row.area_m2 = m.area_m2;
          for (const auto& at_start : m.by_start) {
            std::vector<double> x, y;
            for (const auto& s : group) {
              const auto it = at_start.find(s);
              if (it == at_start.end() || !isCompleteRun(res.records[it->second].result)) continue;
              const auto u = claimMetricValue(res, it->second, c.metric);
              const auto v = claimMetricValue(res, it->second, c.other_metric);
              if (!u || !v) continue;
              x.push_back(*u);
              y.push_back(*v);
            }
            if (x.size() < 2) {
              ++row.excluded;
              continue;
            }
            ++row.test.pairs;  // starts used
            for (std::size_t i = 0; i < x.size(); ++i) {
              for (std::size_t j = i + 1; j < x.size(); ++j) {
                const double dx = x[i] - x[j], dy = y[i] - y[j];
                if (dx == 0.0 || dy == 0.0) continue;  // a tie decides nothing
                ++row.trials;
                row.counterexamples += (dx > 0) != (dy > 0);
              }
            }
          }
          row.share =
              wilsonInterval(static_cast<int>(row.counterexamples), static_cast<int>(row.trials));
          row.test.verdict = existenceVerdict(row.trials, row.share, rule);
          if (row.trials > 0 && row.test.pairs > 0) {
            const int n = trialsNeeded(row.share.estimate, rule.existence_share, 0.025, rule.power);
            const double per_start =
                static_cast<double>(row.trials) / static_cast<double>(row.test.pairs);
            row.test.starts_needed =
                n < 0 ? -1 : static_cast<int>(std::ceil(static_cast<double>(n) / per_start));
          }
          f.rows.push_back(row);
        }
        break;
      }
      case ClaimTest::ExcessContrast:
        break;  // below, once the claim it compares is decided
    }
  }

  // 2. Holm's correction over every per-map sign test of this analysis.
  std::vector<std::pair<std::size_t, std::size_t>> tests;
  std::vector<double> p;
  for (std::size_t k = 0; k < out.size(); ++k) {
    const ClaimTest t = claims[k].test;
    if (t != ClaimTest::Greater && t != ClaimTest::Less && t != ClaimTest::Similar) continue;
    for (std::size_t r = 0; r < out[k].rows.size(); ++r) {
      if (out[k].rows[r].test.pairs == 0) continue;
      tests.emplace_back(k, r);
      p.push_back(out[k].rows[r].test.p_value);
    }
  }
  const std::vector<double> adjusted = holmAdjust(p);
  // The first step of Holm's method compares with alpha / m: the level a new experiment's
  // tests must reach at worst.
  const double strict_alpha = rule.alpha / static_cast<double>(std::max<std::size_t>(1, p.size()));
  for (std::size_t i = 0; i < tests.size(); ++i) {
    PairedTest& t = out[tests[i].first].rows[tests[i].second].test;
    t.p_holm = adjusted[i];
    t.verdict = signVerdict(t, t.p_holm, rule.alpha);
    const std::size_t decided = t.holds + t.fails;
    if (decided > 0 && t.holds > t.fails) {
      const double p_holds = static_cast<double>(t.holds) / static_cast<double>(decided);
      const int n = startsForPower(p_holds, rule.power, strict_alpha);
      // Ties decide nothing: starts = pairs needed over the share of starts that decide.
      t.starts_needed = n < 0 ? -1
                              : static_cast<int>(std::ceil(n * static_cast<double>(t.pairs) /
                                                           static_cast<double>(decided)));
    }
  }

  // 3. Contrasts, and the verdicts over maps.
  for (std::size_t k = 0; k < out.size(); ++k) {
    const Claim& c = claims[k];
    Finding& f = out[k];
    const bool large_only = c.over == "large";
    if (c.test == ClaimTest::ExcessContrast) {
      const auto base =
          std::find_if(out.begin(), out.end(), [&](const Finding& g) { return g.id == c.of; });
      if (base == out.end()) continue;
      f.rows = base->rows;
      f.a_group = base->a_group;
      f.b_group = base->b_group;
      f.a_label = base->a_label;
      f.b_label = base->b_label;
      f.unit = base->unit;
      std::vector<Verdict> verdicts;
      std::vector<std::string> parts;
      for (const MapContrast& mc : c.contrasts) {
        std::vector<double> xa, xb;
        std::vector<std::string> na, nb;
        for (std::size_t m = 0; m < maps.size(); ++m) {
          const FindingRow& r = base->rows[m];
          if (r.test.pairs == 0) continue;
          if (selects(mc.maps_a, maps[m])) {
            xa.push_back(r.test.mean_rel_diff);
            na.push_back(maps[m].name);
          } else if (selects(mc.maps_b, maps[m])) {
            xb.push_back(r.test.mean_rel_diff);
            nb.push_back(maps[m].name);
          }
        }
        if (xa.empty() || xb.empty()) {
          verdicts.push_back(Verdict::NotTestable);
          parts.push_back(mc.label + ": not testable (needs paired starts on " + mc.maps_a +
                          " and on " + mc.maps_b + " maps)");
          continue;
        }
        const Verdict v =
            sampleMean(xa) > sampleMean(xb) ? Verdict::Supported : Verdict::NotSupported;
        verdicts.push_back(v);
        const bool named = mc.maps_a != "large" && mc.maps_a != "small";
        parts.push_back(
            named ? formatText("%s: excess %+.1f%% on %s against %+.1f%% on %s (%s)",
                               mc.label.c_str(), 100 * sampleMean(xa), joinText(na).c_str(),
                               100 * sampleMean(xb), joinText(nb).c_str(), verdictName(v))
                  : formatText(
                        "%s: mean excess %+.1f%% on the %s maps against %+.1f%% on the %s ones "
                        "(%s)",
                        mc.label.c_str(), 100 * sampleMean(xa), mc.maps_a.c_str(),
                        100 * sampleMean(xb), mc.maps_b.c_str(), verdictName(v)));
      }
      f.overall = combine(verdicts);
      f.summary = joinText(parts, "; ");
      continue;
    }
    std::vector<Verdict> vs;
    std::vector<double> rel, eff;
    for (const FindingRow& r : f.rows) {
      if (large_only && !r.large) continue;
      vs.push_back(r.test.verdict);
      if (r.test.pairs > 0 && c.test != ClaimTest::Discordance) {
        rel.push_back(r.test.mean_rel_diff);
        eff.push_back(r.test.effect_size);
      }
      if (r.test.starts_needed > f.starts_needed) f.starts_needed = r.test.starts_needed;
      f.trials += r.trials;
      f.counterexamples += r.counterexamples;
    }
    f.mean_rel_diff = sampleMean(rel);
    f.mean_effect_size = sampleMean(eff);
    if (c.test == ClaimTest::Discordance) {
      f.share = wilsonInterval(static_cast<int>(f.counterexamples), static_cast<int>(f.trials));
      f.overall = existenceVerdict(f.trials, f.share, rule);
      f.summary =
          f.trials == 0
              ? std::string("no two strategies ended complete from one start")
              : formatText(
                    "%zu of %zu same-start pairs (%.0f%%, 95%% interval %.0f–%.0f%%) had the "
                    "smaller %s but the larger %s; the claim needs the interval above %.0f%%",
                    f.counterexamples, f.trials, 100 * f.share.estimate, 100 * f.share.lo,
                    100 * f.share.hi, c.metric.c_str(), c.other_metric.c_str(),
                    100 * rule.existence_share);
      continue;
    }
    f.overall = combine(vs);
    f.summary = tally(f.rows, large_only);
    if (f.overall == Verdict::NotTestable && large_only && maps.size() < 2)
      f.summary += " (needs at least two maps to tell large from small)";
  }
  return out;
}

}  // namespace exsim
