#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "experiment/claims.h"
#include "experiment/experiment_reading.h"
#include "experiment/paired_tests.h"
#include "experiment/statistics.h"

namespace exsim {

// The claims of an experiment (the paper's findings and the file's own, claims.h) tested on
// its runs, map by map, paired by start (SPEC 9, issue 17).

/// The verdict on one claim for one map.
struct FindingRow {
  std::string map;
  /// One of the larger half of the maps by explored area (see analyzeFindings).
  bool large = false;
  /// Free area of the start's component, the median over the map's runs of explored area
  /// over coverage. [Units: m^2]
  double area_m2 = 0.0;
  /// Starts left out because a run needed for the pair did not end complete.
  std::size_t excluded = 0;
  /// Greater / Less / Similar: the paired test.
  PairedTest test;
  /// Discordance: trials (pairs of strategies from one start), counterexamples among them,
  /// and the share with its 95 % Wilson interval.
  std::size_t trials = 0, counterexamples = 0;
  Proportion share;
};

/// One claim tested on every map.
struct Finding {
  /// "a1", "a2", ... (the report's numbering) or the file's id.
  std::string id;
  /// The claim as stated.
  std::string claim;
  /// How it is measured here (which values are paired, what "holds" means).
  std::string measure;
  ClaimTest test = ClaimTest::Greater;
  std::string metric;
  /// The strategies of groups a and b that the experiment ran (as tested: a "less" claim's
  /// groups swapped); Discordance: the strategies whose pairs count, in a_group.
  std::vector<std::string> a_group, b_group;
  /// Labels of the a and b columns ("non-stopping (srg+cr)", "stopping (ssrg+crs)").
  std::string a_label, b_label;
  /// Column labels of the pair counts: where the relation holds, where the opposite holds.
  std::string holds_label = "holds", fails_label = "opposite";
  /// The unit of the compared values ("m", "s", "rad/m").
  std::string unit;
  /// True for the paper's findings, false for the experiment file's claims.
  bool from_paper = true;
  std::vector<FindingRow> rows;
  /// The verdict over the maps the claim is about (all maps, or the large ones).
  Verdict overall = Verdict::NotTestable;
  /// Discordance: the share over every map.
  std::size_t trials = 0, counterexamples = 0;
  Proportion share;
  /// Starts per map needed for the verdict at the observed effect (the largest over the maps
  /// it is about; -1 when no map shows an effect in the claimed direction).
  int starts_needed = -1;
  /// Mean over the maps it is about of the mean relative difference (a - b) / b, and of
  /// Cohen's d_z: the effect size in one number.
  double mean_rel_diff = 0.0, mean_effect_size = 0.0;
  /// One sentence on the overall verdict, with numbers.
  std::string summary;
};

/// Tests paperClaims() and then results.spec.claims on the complete runs of 'results', paired
/// by start. A group's value at a start is the mean over its strategies; a start is used only
/// when all of them ended complete (and have the metric). "Large" maps are the floor(n/2)
/// maps with the largest free area (FindingRow::area_m2). The p-values of every per-map sign
/// test (greater, less, similar) are adjusted together by Holm's method and the verdicts use
/// the adjusted values. Discordance claims are decided by their Wilson interval against
/// rule.existence_share. Run it on one variant's view (variantResults).
std::vector<Finding> analyzeFindings(const ExperimentResults& results,
                                     const VerdictRule& rule = {});

/// The value of 'metric' (claimMetricNames) for record 'i' of 'results'; nullopt when the run
/// has none (a T90 never reached, no reference tour).
std::optional<double> claimMetricValue(const ExperimentResults& results, std::size_t i,
                                       const std::string& metric);

}  // namespace exsim
