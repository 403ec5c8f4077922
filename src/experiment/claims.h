#pragma once

#include <optional>
#include <string>
#include <vector>

namespace exsim {

// The claims an experiment tests (SPEC 9, issue 17): the paper's findings written as data,
// and any claim the experiment file adds under `claims:`. A claim names two groups of
// strategies, a metric and a test; analyzeFindings (findings.h) pairs the groups' runs by
// start and decides it, map by map.

/// How a claim is tested.
enum class ClaimTest {
  /// Group a's metric is larger than group b's, start by start (exact sign test).
  Greater,
  /// Group a's metric is smaller than group b's (Greater with the groups swapped).
  Less,
  /// a and b are within VerdictRule::similar_tolerance of each other, start by start.
  Similar,
  /// The mean relative excess (a - b) / b of the claim 'of' is larger on one set of maps than
  /// on another (a comparison of means across maps, not a significance test).
  ExcessContrast,
  /// An existence claim: among pairs of strategies run from the same start, the one with the
  /// smaller 'metric' had the larger 'other_metric' in a share of the pairs whose 95 %
  /// interval lies above VerdictRule::existence_share.
  Discordance,
};

/// "greater", "less", "similar", "excess_contrast", "discordance".
const char* claimTestName(ClaimTest test);
std::optional<ClaimTest> parseClaimTest(const std::string& name);

/// Two sets of maps whose mean relative excess an ExcessContrast compares. A selector is
/// "large" or "small" (the halves by free area), a map kind ("office-cluttered") or a map
/// name.
struct MapContrast {
  std::string label;
  std::string maps_a, maps_b;
};

/// One claim.
struct Claim {
  /// Short id, the report's numbering ("a1", "b", or the user's own).
  std::string id;
  /// The claim as stated.
  std::string text;
  /// How it is measured; written from the other fields when empty.
  std::string measure;
  ClaimTest test = ClaimTest::Greater;
  /// A metric name of claimMetricNames().
  std::string metric = "path_length_m";
  /// Discordance: the metric the smaller 'metric' should not imply a smaller value of.
  std::string other_metric;
  /// The strategy groups (a group's value at a start is the mean over its strategies).
  /// Discordance: 'a' lists the strategies whose pairs count (empty: all of the experiment).
  std::vector<std::string> a, b;
  /// Labels of the groups in tables ("non-stopping"); the ids joined when empty.
  std::string a_label, b_label;
  /// The maps the overall verdict is over: "all" or "large".
  std::string over = "all";
  /// ExcessContrast: the id of the Greater claim whose excess is compared, and how.
  std::string of;
  std::vector<MapContrast> contrasts;
};

/// The paper's findings (SPEC 9) as claims: a1, a2, a3, b, c1, c2, d.
std::vector<Claim> paperClaims();

/// The metrics a claim may compare: path_length_m, exploration_time_s, heading_change_per_m
/// and the numeric run metrics of runs.csv (coverage, coverage_reachable, t90_s, contacts,
/// time_held_s, competitive_ratio_path, ...).
const std::vector<std::string>& claimMetricNames();
/// The unit of a metric for tables: "m", "s", "rad/m", "" ...
std::string claimMetricUnit(const std::string& metric);

}  // namespace exsim
