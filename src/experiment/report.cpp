#include "experiment/report.h"

#include <algorithm>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <filesystem>
#include <map>
#include <sstream>

#include "experiment/run_output.h"
#include "experiment/text_format.h"
#include "grid/error.h"
#include "sim/reachable.h"

namespace exsim {

namespace fs = std::filesystem;

namespace {

std::string statusLine(const StatusCounts& c) {
  std::string s =
      formatText("%zu complete, %zu timeout, %zu stuck", c.complete, c.timeout, c.stuck);
  if (c.finished) s += formatText(", %zu finished by the operator", c.finished);
  if (c.other) s += formatText(", %zu other", c.other);
  return s;
}

std::string valueText(double v, const std::string& unit) {
  if (unit == "s") return formatText("%.1f", v);
  if (unit == "m") return formatText("%.2f", v);
  return formatText("%.3f", v);
}

std::string pText(double p) {
  return p >= 0.001 ? formatText("%.3f", p) : formatText("%.1e", p);
}

std::string startsText(int n) {
  return n < 0 ? std::string("–") : std::to_string(n);
}

std::string percentInterval(const Proportion& p) {
  return formatText("%.0f%% [%.0f, %.0f]", 100 * p.estimate, 100 * p.lo, 100 * p.hi);
}

std::string findingTable(const Finding& f) {
  std::ostringstream os;
  if (f.test == ClaimTest::Discordance) {
    os << "| map | large | free area [m²] | starts used (left out) | trials | counterexamples | "
          "share [95 % interval] | starts needed | verdict |\n"
          "|---|---|---:|---:|---:|---:|---:|---:|---|\n";
    for (const FindingRow& r : f.rows) {
      os << "| " << r.map << " | " << (r.large ? "yes" : "no") << " | "
         << formatText("%.1f", r.area_m2) << " | " << r.test.pairs << " (" << r.excluded << ") | "
         << r.trials << " | " << r.counterexamples << " | "
         << (r.trials ? percentInterval(r.share) : std::string("–")) << " | "
         << startsText(r.test.starts_needed) << " | **" << verdictName(r.test.verdict) << "** |\n";
    }
    return os.str();
  }
  if (f.test == ClaimTest::ExcessContrast) {
    os << "| map | large | free area [m²] | starts paired | mean relative excess of " << f.a_label
       << " over " << f.b_label << " |\n|---|---|---:|---:|---:|\n";
    for (const FindingRow& r : f.rows) {
      os << "| " << r.map << " | " << (r.large ? "yes" : "no") << " | "
         << formatText("%.1f", r.area_m2) << " | " << r.test.pairs << " | "
         << (r.test.pairs ? formatText("%+.1f%%", 100 * r.test.mean_rel_diff) : std::string("–"))
         << " |\n";
    }
    return os.str();
  }
  const std::string u = f.unit.empty() ? std::string() : " [" + f.unit + "]";
  os << "| map | large | free area [m²] | starts paired (left out) | " << f.holds_label << " | "
     << f.fails_label << " | ties | mean " << f.a_label << u << " | mean " << f.b_label << u
     << " | mean difference [95 % CI] | relative | d_z | p | p (Holm) | starts needed | verdict "
        "|\n"
     << "|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---|\n";
  for (const FindingRow& r : f.rows) {
    const PairedTest& t = r.test;
    os << "| " << r.map << " | " << (r.large ? "yes" : "no") << " | "
       << formatText("%.1f", r.area_m2) << " | " << t.pairs << " (" << r.excluded << ") | "
       << t.holds << " | " << t.fails << " | " << t.ties << " | " << valueText(t.mean_a, f.unit)
       << " | " << valueText(t.mean_b, f.unit) << " | " << valueText(t.mean_diff, f.unit) << " ["
       << valueText(t.diff_lo, f.unit) << ", " << valueText(t.diff_hi, f.unit) << "] | "
       << formatText("%+.1f%%", 100 * t.mean_rel_diff) << " | " << formatText("%.2f", t.effect_size)
       << " | " << pText(t.p_value) << " | " << pText(t.p_holm) << " | "
       << startsText(t.starts_needed) << " | **" << verdictName(t.verdict) << "** |\n";
  }
  return os.str();
}

std::string pm(const Stats& s, const char* f) {
  return formatText(f, s.mean) + " ± " + formatText(f, s.std);
}

}  // namespace

// Issue 17 §1-2: what the robot could see at all (per map, noted when it is much less than
// the free space), and the competitive ratios against the offline reference tour.
std::string reachableAndCompetitiveSection(const ExperimentResults& res,
                                           const std::vector<std::string>& map_names,
                                           const std::vector<std::string>& strategies,
                                           const std::string& h) {
  std::ostringstream os;
  os << "\n"
     << h
     << " Reachable coverage and competitive ratio\n\n"
        "`coverage_reachable` is the known free share of the *reachable observable area*: the "
        "free cells the scanner could see (line of sight within range) from some pose the robot "
        "can reach (docs/reference_tour.md). T90 is the time it first reached 90 % (runs that "
        "never did are left out and counted); *swept* is the same at the robot's scale (the "
        "reachable observable cells in blocks some beam has seen: at 1 cm the slivers between "
        "1° beams keep the cell count of a complete run near 90 %, so T90 by cells is often "
        "never reached, T90 swept is). The competitive ratio is the run's path length "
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
    const double a = sampleMedian(reach), f = sampleMedian(free_est);
    if (a < kSmallReachableShare * f)
      notes.push_back(
          formatText("**%s**: the robot can see only %.0f of about %.0f m² of free space "
                     "(%.0f %%): openings narrower than the robot. Read `coverage` "
                     "against that, or use `coverage_reachable`.",
                     map_names[m].c_str(), a, f, 100 * a / f));
  }
  for (const auto& n : notes) os << "\n- " << n;
  if (!notes.empty()) os << "\n";
  os << "\n| map | strategy | n | reachable area [m²] | coverage reachable | swept | T90 [s] "
        "(reached) | T90 swept [s] (reached) | tour [m] | tour [s] | CR path (median) | CR time "
        "(median) |\n"
        "|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  bool any_ratio = false;
  for (std::size_t m = 0; m < map_names.size(); ++m) {
    for (const auto& s : strategies) {
      std::vector<double> reach, cov, swept, t90, st90, tour_m, tour_s, crp, crt;
      std::size_t n = 0;
      for (const auto& r : res.records) {
        if (r.run.map_index != m || r.run.strategy != s) continue;
        ++n;
        const RunMetrics& x = r.result.metrics;
        reach.push_back(x.reachable_area_m2);
        cov.push_back(x.coverage_reachable);
        swept.push_back(x.swept_coverage_reachable);
        if (x.t_coverage_s[1]) t90.push_back(*x.t_coverage_s[1]);
        if (x.swept_t_coverage_s[1]) st90.push_back(*x.swept_t_coverage_s[1]);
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
        return v.empty() ? std::string("–") : formatText(f, sampleMedian(v));
      };
      os << "| " << map_names[m] << " | " << s << " | " << n << " | " << med(reach, "%.1f") << " | "
         << (cov.empty() ? std::string("–") : formatText("%.1f%%", 100 * sampleMedian(cov)))
         << " | "
         << (swept.empty() ? std::string("–") : formatText("%.1f%%", 100 * sampleMedian(swept)))
         << " | " << (t90.empty() ? std::string("–") : formatText("%.0f", sampleMedian(t90)))
         << formatText(" (%zu)", t90.size()) << " | "
         << (st90.empty() ? std::string("–") : formatText("%.0f", sampleMedian(st90)))
         << formatText(" (%zu)", st90.size()) << " | " << med(tour_m, "%.1f") << " | "
         << med(tour_s, "%.0f") << " | " << med(crp, "%.2f") << " | " << med(crt, "%.2f") << " |\n";
    }
  }
  if (!any_ratio)
    os << "\nNo reference tours in these runs (run.json without `reference`: written before "
          "exsim bench computed them).\n";
  return os.str();
}

namespace {

// The strategies of a view in order: the experiment's, then any other (the operator).
std::vector<std::string> allStrategies(const ExperimentResults& res) {
  std::vector<std::string> all = res.spec.strategies;
  for (const auto& r : res.records) {
    if (std::find(all.begin(), all.end(), r.run.strategy) == all.end())
      all.push_back(r.run.strategy);
  }
  return all;
}

// Summary tables, competitive ratios, figures and findings of one variant's view; 'h' is the
// heading level of its sections ("##" alone, "###" inside a variant's section).
std::string modelSections(const ExperimentResults& res,
                          const std::vector<std::string>& figure_files,
                          const std::vector<Finding>& findings, const VerdictRule& rule,
                          const std::string& h) {
  const ExperimentSpec& spec = res.spec;
  std::ostringstream os;
  std::vector<std::string> map_names;
  for (const auto& m : spec.maps) map_names.push_back(mapStemOf(m));
  const std::vector<std::string> all_strategies = allStrategies(res);

  os << "\n"
     << h
     << " Summary per map and strategy\n\nMean ± sample standard deviation over "
        "the runs (all runs, whatever their end; see the table above), median and range.\n";
  for (std::size_t m = 0; m < spec.maps.size(); ++m) {
    os << "\n" << h << "# " << map_names[m] << "\n\n";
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
        complete += isCompleteRun(r.result);
      }
      if (len.empty()) continue;
      const Stats l = computeStats(len), t = computeStats(time);
      os << "| " << s << " | " << l.n << " | " << complete << " | " << pm(l, "%.2f") << " | "
         << formatText("%.2f", l.median) << " | " << formatText("%.2f – %.2f", l.min, l.max)
         << " | " << pm(t, "%.1f") << " | " << formatText("%.1f", t.median) << " | "
         << formatText("%.1f – %.1f", t.min, t.max) << " | "
         << formatText("%.1f%%", 100 * sampleMean(cov)) << " | "
         << formatText("%.1f%%", 100 * sampleMean(swept)) << " | "
         << formatText("%.3f", sampleMean(turn)) << " |\n";
    }
  }

  os << reachableAndCompetitiveSection(res, map_names, all_strategies, h);

  if (!figure_files.empty()) {
    os << "\n" << h << " Figures\n\n";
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
        os << h << "# " << caption << "\n\n![" << stem << "](" << f << ")";
        if (std::find(figure_files.begin(), figure_files.end(), svg.string()) != figure_files.end())
          os << "  \n[SVG](" << svg.string() << ")";
        os << "\n\n";
      }
    }
  }

  os << "\n"
     << h << " The paper's findings, tested\n\n"
     << "Every comparison is **paired by start**: the same map, the same random start (index "
        "and pose), different strategies. Only starts where every run needed for the pair "
        "ended `complete` are paired; the others are counted as left out (a timed-out run's "
        "time and length are cut off, not measured). Per map, the table gives the mean paired "
        "difference with its 95 % percentile-bootstrap interval (10 000 resamples of the "
        "starts, seeded), Cohen's d_z (mean difference over the standard deviation of the "
        "differences) and the exact one-sided sign test (binomial, p = 1/2, ties dropped). "
        "**The p-values are corrected for testing many maps × findings at once by Holm's "
        "method** (every per-map sign test of this section is one family); verdicts use the "
        "corrected value: **supported** when the relation holds at more starts than the "
        "opposite and p (Holm) ≤ "
     << formatText("%.3g", rule.alpha)
     << "; **not supported** when it holds at no more starts than the opposite; **mixed** "
        "otherwise. With n paired starts the smallest possible one-sided p is 2^-n, so small "
        "experiments can give at most *mixed*. *Starts needed* is the number of starts per map "
        "at which the sign test would reach "
     << formatText("%.0f", 100 * rule.power)
     << " % power at the observed share of holding pairs, at the strictest level of Holm's "
        "method (α / number of tests); '–' where the data show no effect in the claimed "
        "direction. Existence claims (d) are decided by the 95 % Wilson interval of the share "
        "of counterexamples: supported when it lies above "
     << formatText("%.0f", 100 * rule.existence_share)
     << " %, not supported when it lies below. Over maps: supported (or not) when every "
        "testable map agrees, mixed otherwise.\n\n";
  for (const Finding& f : findings) {
    os << h << "# (" << f.id << ") " << f.claim << "\n\n";
    if (!f.from_paper) os << "*A claim of the experiment file.* ";
    os << "*Measured:* " << f.measure << "\n\n";
    os << findingTable(f) << "\n";
    os << "**Overall: " << verdictName(f.overall) << "** — " << f.summary;
    if (f.test != ClaimTest::ExcessContrast)
      os << (f.starts_needed >= 0
                 ? formatText("; starts needed for %.0f %% power: %d per map", 100 * rule.power,
                              f.starts_needed)
                 : std::string("; no map shows the effect, so no number of starts would "
                               "support it"))
         << formatText(" (this experiment: %d)", spec.starts);
    os << ".\n\n";
  }
  os << "Large maps (the larger half by free area, estimated per run as explored area over "
        "coverage): ";
  std::vector<std::string> large;
  if (!findings.empty()) {
    for (const auto& r : findings.front().rows) {
      if (r.large) large.push_back(r.map + formatText(" (%.0f m²)", r.area_m2));
    }
  }
  os << (large.empty() ? std::string("none (needs at least two maps)") : joinText(large)) << ".\n";
  return os.str();
}

// A finding's effect in one cell of the finding x variant table.
std::string effectCell(const Finding& f) {
  std::string s = "**" + std::string(verdictName(f.overall)) + "**";
  if (f.test == ClaimTest::Discordance) {
    if (f.trials) s += " (" + percentInterval(f.share) + ")";
  } else if (f.test != ClaimTest::ExcessContrast && f.overall != Verdict::NotTestable) {
    s += formatText(" (%+.0f%%, d_z %.1f)", 100 * f.mean_rel_diff, f.mean_effect_size);
  }
  return s;
}

// What one group of strategies did under one variant, over the maps of a finding.
struct GroupNumbers {
  std::size_t runs = 0, runs_with_contact = 0;
  double metric_mean = 0.0, held_share = 0.0;
};

GroupNumbers groupNumbers(const ExperimentResults& view, const std::vector<std::string>& group,
                          const Finding& f) {
  GroupNumbers g;
  std::vector<double> values;
  double held = 0, time = 0;
  for (std::size_t i = 0; i < view.records.size(); ++i) {
    const ExperimentRecord& r = view.records[i];
    if (r.run.start_index < 0 ||
        std::find(group.begin(), group.end(), r.run.strategy) == group.end())
      continue;
    ++g.runs;
    g.runs_with_contact += r.result.metrics.contacts > 0;
    held += r.result.metrics.time_held_s;
    time += r.result.metrics.exploration_time_s;
    if (!isCompleteRun(r.result)) continue;
    if (const auto v = claimMetricValue(view, i, f.metric)) values.push_back(*v);
  }
  g.metric_mean = sampleMean(values);
  g.held_share = time > 0 ? held / time : 0.0;
  return g;
}

std::string variantSections(const ExperimentResults& res,
                            const std::vector<std::string>& figure_files, const VerdictRule& rule) {
  const ExperimentSpec& spec = res.spec;
  std::vector<ExperimentResults> views;
  std::vector<std::vector<Finding>> findings;
  for (std::size_t v = 0; v < spec.variants.size(); ++v) {
    views.push_back(variantResults(res, v));
    findings.push_back(analyzeFindings(views.back(), rule));
  }
  std::vector<std::string> names;
  for (const auto& v : spec.variants) names.push_back(v.name);
  std::ostringstream os;

  os << "\n## Variants\n\nEvery variant runs the same starts with the same strategies; only the "
        "settings below differ (applied over the experiment's config).\n\n"
        "| variant | settings | runs | complete | runs that touched an obstacle | contacts | time "
        "held by the guard |\n|---|---|---:|---:|---:|---:|---:|\n";
  for (std::size_t v = 0; v < views.size(); ++v) {
    std::size_t runs = 0, complete = 0, touched = 0;
    long contacts = 0;
    double held = 0, time = 0;
    for (const auto& r : views[v].records) {
      if (r.run.start_index < 0) continue;
      ++runs;
      complete += isCompleteRun(r.result);
      touched += r.result.metrics.contacts > 0;
      contacts += r.result.metrics.contacts;
      held += r.result.metrics.time_held_s;
      time += r.result.metrics.exploration_time_s;
    }
    std::vector<std::string> set;
    for (const auto& kv : spec.variants[v].set) set.push_back("`" + kv + "`");
    os << "| " << names[v] << " | " << (set.empty() ? std::string("(none)") : joinText(set))
       << " | " << runs << " | " << complete << " | " << touched << " | " << contacts << " | "
       << formatText("%.1f%%", time > 0 ? 100 * held / time : 0.0) << " |\n";
  }
  os << "\nA model whose robot drives into walls is not a fair winner: read the verdicts of a "
        "variant with contacts with that in mind.\n";
  for (const auto& f : figure_files) {
    const fs::path p(f);
    const std::string stem = p.stem().string();
    if (p.extension() != ".png" || stem.rfind("variants_", 0) != 0) continue;
    os << "\n### " << (stem == "variants_path_length" ? "Path length" : "Exploration time")
       << " per strategy and variant, mean ± standard deviation\n\n![" << stem << "](" << f
       << ")\n";
  }

  os << "\n## Findings × variants\n\nThe overall verdict of each finding under each variant "
        "(details in the variant's section below), with its effect: the mean over the maps it "
        "is about of the mean relative difference and of d_z, or for (d) the share of "
        "counterexamples with its 95 % interval.\n\n| finding | claim |";
  for (const auto& n : names) os << " " << n << " |";
  os << "\n|---|---|";
  for (std::size_t v = 0; v < names.size(); ++v) os << "---|";
  os << "\n";
  for (std::size_t k = 0; k < findings.front().size(); ++k) {
    os << "| " << findings.front()[k].id << " | " << findings.front()[k].claim << " |";
    for (std::size_t v = 0; v < findings.size(); ++v)
      os << " " << effectCell(findings[v][k]) << " |";
    os << "\n";
  }

  os << "\n## What the modeling choices change\n\nPer finding: its verdict and effect under each "
        "variant, the numbers behind them (means over the complete runs; the guard's share of "
        "the exploration time and the runs that touched an obstacle, over all runs), and how "
        "much each variant's settings move each group against the first variant ("
     << names.front() << ").\n\n";
  std::vector<std::string> settings;
  for (const auto& v : spec.variants)
    settings.push_back(v.set.empty() ? "no settings" : joinText(v.set));
  for (std::size_t k = 0; k < findings.front().size(); ++k) {
    const Finding& f0 = findings.front()[k];
    std::vector<std::string> verdicts;
    bool same = true;
    for (std::size_t v = 0; v < findings.size(); ++v) {
      verdicts.push_back(std::string(verdictName(findings[v][k].overall)) + " under " + names[v]);
      same = same && findings[v][k].overall == f0.overall;
    }
    os << "- **(" << f0.id << ")** "
       << (same ? "The same verdict under every variant: " : "The verdict changes: ")
       << joinText(verdicts, "; ") << ".";
    if (f0.test == ClaimTest::Discordance) {
      std::vector<std::string> shares;
      for (std::size_t v = 0; v < findings.size(); ++v)
        shares.push_back(names[v] + " " + percentInterval(findings[v][k].share));
      os << " Counterexamples: " << joinText(shares)
         << ". A model that changes how long strategies take (stops, holds, contacts) without "
            "changing their paths as much makes more of them.";
    } else if (f0.test != ClaimTest::ExcessContrast) {
      std::vector<std::string> effects;
      for (std::size_t v = 0; v < findings.size(); ++v)
        effects.push_back(formatText("%+.1f%% (d_z %.2f)", 100 * findings[v][k].mean_rel_diff,
                                     findings[v][k].mean_effect_size));
      os << " Effect: " << joinText(effects, " / ") << ".";
      std::vector<std::vector<double>> means;  // [group][variant]
      std::vector<std::string> group_names;
      for (const auto& [label, group] :
           {std::pair{&f0.a_label, &f0.a_group}, std::pair{&f0.b_label, &f0.b_group}}) {
        if (group->empty()) continue;
        std::vector<std::string> metric, held, touched;
        means.emplace_back();
        group_names.push_back(*label);
        for (std::size_t v = 0; v < views.size(); ++v) {
          const GroupNumbers g = groupNumbers(views[v], *group, f0);
          means.back().push_back(g.metric_mean);
          metric.push_back(valueText(g.metric_mean, f0.unit));
          held.push_back(formatText("%.0f%%", 100 * g.held_share));
          touched.push_back(formatText("%zu/%zu", g.runs_with_contact, g.runs));
        }
        os << " " << *label << ": " << f0.metric << " " << joinText(metric, " / ")
           << ", held by the guard " << joinText(held, " / ") << " of the time, runs with contact "
           << joinText(touched, " / ") << ".";
      }
      os << " (" << joinText(names, " / ") << ")";
      if (means.size() == 2) {
        std::vector<std::string> moves;
        for (std::size_t v = 1; v < views.size(); ++v) {
          auto change = [&](std::size_t g) {
            return means[g][0] != 0.0 ? 100.0 * (means[g][v] / means[g][0] - 1.0) : 0.0;
          };
          moves.push_back(names[v] + " (" + settings[v] + ") moves " + group_names[0] + " by " +
                          formatText("%+.1f%%", change(0)) + " and " + group_names[1] + " by " +
                          formatText("%+.1f%%", change(1)));
        }
        if (!moves.empty())
          os << " Against " << names.front() << ": " << joinText(moves, "; ")
             << ". Where the two groups move by different amounts, that modeling choice shifts "
                "the comparison.";
      }
    }
    os << "\n";
  }

  for (std::size_t v = 0; v < views.size(); ++v) {
    os << "\n## Variant " << names[v] << "\n";
    std::vector<std::string> set;
    for (const auto& kv : spec.variants[v].set) set.push_back("`" + kv + "`");
    os << "\nSettings: " << (set.empty() ? std::string("the experiment's own") : joinText(set))
       << ".\n";
    const std::string prefix = "figures/" + names[v] + "/";
    std::vector<std::string> figs;
    for (const auto& f : figure_files) {
      if (f.rfind(prefix, 0) == 0) figs.push_back(f);
    }
    os << modelSections(views[v], figs, findings[v], rule, "###");
  }
  return os.str();
}

}  // namespace

std::string reportMarkdown(const ExperimentResults& res,
                           const std::vector<std::string>& figure_files, const VerdictRule& rule) {
  const ExperimentSpec& spec = res.spec;
  const bool named = spec.namedVariants();
  std::ostringstream os;
  std::vector<std::string> map_names;
  for (const auto& m : spec.maps) map_names.push_back(mapStemOf(m));
  os << "# Experiment report: " << fs::path(res.dir).lexically_normal().filename().string()
     << "\n\n";
  os << "Written by `exsim report` from the runs in this directory; the experiment file is "
        "`experiment.yaml` (a copy of the file given to `exsim bench`).\n\n";
  os << "- Maps: " << joinText(map_names) << "\n";
  os << "- Random starts per map: " << spec.starts << ", seed " << spec.seed << "\n";
  os << "- Strategies: " << joinText(spec.strategies) << "\n";
  const std::size_t variant_count = std::max<std::size_t>(1, spec.variants.size());
  if (named) {
    std::vector<std::string> names;
    for (const auto& v : spec.variants) names.push_back(v.name);
    os << "- Variants: " << joinText(names) << " (the same starts for each)\n";
  }
  if (!spec.operator_runs.empty()) os << "- Operator runs: " << spec.operator_runs.size() << "\n";
  const std::size_t expected = spec.maps.size() * static_cast<std::size_t>(spec.starts) *
                               spec.strategies.size() * variant_count;
  const std::size_t strategy_runs = res.records.size() - spec.operator_runs.size();
  os << "- Runs found: " << strategy_runs << " of " << expected;
  if (!res.missing.empty()) os << " (" << res.missing.size() << " missing or unreadable)";
  os << "\n";

  // How the runs ended.
  std::vector<ExperimentRecord> strategy_records(
      res.records.begin(), res.records.begin() + static_cast<long>(strategy_runs));
  os << "- How they ended: " << statusLine(countStatuses(strategy_records)) << "\n\n";
  os << "## How the runs ended\n\n| map | " << (named ? "variant | " : "")
     << "strategy | runs | complete | timeout | stuck |\n|---|" << (named ? "---|" : "")
     << "---|---:|---:|---:|---:|\n";
  const std::vector<std::string> all_strategies = allStrategies(res);
  for (std::size_t m = 0; m < spec.maps.size(); ++m) {
    for (std::size_t v = 0; v < variant_count; ++v) {
      for (const auto& s : all_strategies) {
        std::vector<ExperimentRecord> sel;
        for (const auto& r : res.records) {
          const bool in_variant = r.run.start_index < 0 ? v == 0 : r.run.variant_index == v;
          if (r.run.map_index == m && r.run.strategy == s && in_variant) sel.push_back(r);
        }
        if (sel.empty()) continue;
        const StatusCounts c = countStatuses(sel);
        os << "| " << map_names[m] << " | ";
        if (named) os << (sel.front().run.start_index < 0 ? "–" : spec.variants[v].name) << " | ";
        os << s << " | " << c.total() << " | " << c.complete + c.finished << " | " << c.timeout
           << " | " << c.stuck << " |\n";
      }
    }
  }
  if (!res.missing.empty()) {
    os << "\nMissing runs (no readable run.json):\n\n";
    for (std::size_t i = 0; i < res.missing.size() && i < 20; ++i)
      os << "- `" << fs::path(res.missing[i]).filename().string() << "`\n";
    if (res.missing.size() > 20) os << "- ... and " << res.missing.size() - 20 << " more\n";
  }

  if (named) {
    os << variantSections(res, figure_files, rule);
  } else {
    const ExperimentResults view = variantResults(res, 0);
    os << modelSections(view, figure_files, analyzeFindings(view, rule), rule, "##");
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
