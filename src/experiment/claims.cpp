#include "experiment/claims.h"

namespace exsim {

const char* claimTestName(ClaimTest test) {
  switch (test) {
    case ClaimTest::Greater:
      return "greater";
    case ClaimTest::Less:
      return "less";
    case ClaimTest::Similar:
      return "similar";
    case ClaimTest::ExcessContrast:
      return "excess_contrast";
    case ClaimTest::Discordance:
      return "discordance";
  }
  return "?";
}

std::optional<ClaimTest> parseClaimTest(const std::string& name) {
  for (ClaimTest t : {ClaimTest::Greater, ClaimTest::Less, ClaimTest::Similar,
                      ClaimTest::ExcessContrast, ClaimTest::Discordance}) {
    if (name == claimTestName(t)) return t;
  }
  return std::nullopt;
}

std::vector<Claim> paperClaims() {
  // The non-stopping strategies of the paper drive while they scan; the stopping ones stand
  // still for each scan (SPEC 6).
  const std::vector<std::string> nonstop = {"srg", "cr"}, stop = {"ssrg", "crs"};
  std::vector<Claim> out;

  Claim a1;
  a1.id = "a1";
  a1.text = "Non-stopping strategies (srg, cr) drive longer paths than stopping ones (ssrg, crs).";
  a1.measure =
      "Per start: mean path length of the non-stopping strategies against the mean of the "
      "stopping ones; holds when the non-stopping mean is longer.";
  a1.metric = "path_length_m";
  a1.a = nonstop;
  a1.b = stop;
  a1.a_label = "non-stopping";
  a1.b_label = "stopping";
  out.push_back(a1);

  Claim a2 = a1;
  a2.id = "a2";
  a2.text = "... and jerkier paths.";
  a2.measure =
      "Per start: heading change per metre of path (sum of |change of heading| over the "
      "trajectory samples, turns on the spot included, over the path length), non-stopping "
      "mean against stopping mean; holds when the non-stopping paths turn more per metre.";
  a2.metric = "heading_change_per_m";
  out.push_back(a2);

  Claim a3 = a1;
  a3.id = "a3";
  a3.text = "... especially in clutter and on large maps.";
  a3.measure =
      "The mean paired relative excess of non-stopping path length, (non-stopping - stopping) "
      "/ stopping, from a1, compared between office-cluttered and office-empty (clutter) and "
      "between the larger and the smaller half of the maps (size). A comparison of means "
      "across maps, not a significance test.";
  a3.test = ClaimTest::ExcessContrast;
  a3.of = "a1";
  a3.contrasts = {{"clutter", "office-cluttered", "office-empty"}, {"size", "large", "small"}};
  out.push_back(a3);

  Claim b;
  b.id = "b";
  b.text = "Yet non-stopping strategies finish sooner on large maps.";
  b.measure =
      "Per start: mean exploration time of the stopping strategies against the mean of the "
      "non-stopping ones; holds when the stopping mean is longer (the non-stopping ones "
      "finish sooner). The overall verdict is over the large maps.";
  b.metric = "exploration_time_s";
  b.a = stop;
  b.b = nonstop;
  b.a_label = "stopping";
  b.b_label = "non-stopping";
  b.over = "large";
  out.push_back(b);

  Claim c1;
  c1.id = "c1";
  c1.text = "ssrg and crs drive similar path lengths.";
  c1.test = ClaimTest::Similar;
  c1.metric = "path_length_m";
  c1.a = {"ssrg"};
  c1.b = {"crs"};
  out.push_back(c1);

  Claim c2;
  c2.id = "c2";
  c2.text = "... and crs finishes sooner.";
  c2.measure = "Per start: exploration time of ssrg against crs; holds when ssrg takes longer.";
  c2.metric = "exploration_time_s";
  c2.a = {"ssrg"};
  c2.b = {"crs"};
  out.push_back(c2);

  Claim d;
  d.id = "d";
  d.text = "Shorter paths do not imply quicker exploration.";
  d.measure =
      "An existence claim: every pair of strategies that ended complete from the same start is "
      "a trial; it is a counterexample when the shorter path took longer. The share of "
      "counterexamples with its 95 % Wilson interval, per map and over all maps.";
  d.test = ClaimTest::Discordance;
  d.metric = "path_length_m";
  d.other_metric = "exploration_time_s";
  out.push_back(d);
  return out;
}

std::string claimMetricUnit(const std::string& metric) {
  if (metric == "heading_change_per_m") return "rad/m";
  if (metric == "mean_abs_curvature_per_m") return "1/m";
  if (metric == "explored_area_m2") return "m²";
  if (metric.size() > 2 && metric.compare(metric.size() - 2, 2, "_m") == 0) return "m";
  if (metric.size() > 2 && metric.compare(metric.size() - 2, 2, "_s") == 0) return "s";
  return "";
}

}  // namespace exsim
