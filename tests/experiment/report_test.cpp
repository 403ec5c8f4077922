// The report's statistics (exact sign test, paired tests, Kendall's tau, path shape), the
// findings' verdicts on synthetic runs with known relations, and reading an experiment
// directory back.

#include "experiment/report.h"

#include <gtest/gtest.h>
#include <stdlib.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>
#include <vector>

#include "experiment/run_output.h"
#include "grid/error.h"
#include "support/temp_dir.h"

namespace exsim {
namespace {

namespace fs = std::filesystem;

// ---- Exact binomial tails against hand-computed sums ----------------------------------------

TEST(BinomialTail, SmallCasesMatchHandComputedSums) {
  // n = 10: C(10,10) = 1, C(10,9) = 10, C(10,8) = 45; 2^10 = 1024.
  EXPECT_DOUBLE_EQ(binomialUpperTail(10, 10), 1.0 / 1024);
  EXPECT_DOUBLE_EQ(binomialUpperTail(10, 9), 11.0 / 1024);
  EXPECT_DOUBLE_EQ(binomialUpperTail(10, 8), 56.0 / 1024);
  // 1 + 10 + 45 + 120 + 210 = 386 for k = 6.
  EXPECT_DOUBLE_EQ(binomialUpperTail(10, 6), 386.0 / 1024);
  EXPECT_DOUBLE_EQ(binomialUpperTail(5, 5), 1.0 / 32);
  EXPECT_DOUBLE_EQ(binomialUpperTail(4, 3), 5.0 / 16);
  EXPECT_DOUBLE_EQ(binomialUpperTail(10, 0), 1.0);
  EXPECT_DOUBLE_EQ(binomialUpperTail(10, 11), 0.0);
  EXPECT_DOUBLE_EQ(binomialUpperTail(0, 0), 1.0);
}

TEST(BinomialTail, LargeNAgreesWithAPmfRecursion) {
  // Above n = 62 the tail is summed in log space; check it against p_{i+1} = p_i (n-i)/(i+1).
  for (const auto& [n, k] : std::vector<std::pair<int, int>>{{63, 40}, {100, 60}, {200, 90}}) {
    long double p = std::pow(0.5L, n), tail = 0;
    for (int i = 0; i <= n; ++i) {
      if (i >= k) tail += p;
      p = p * (n - i) / (i + 1);
    }
    EXPECT_NEAR(binomialUpperTail(n, k), static_cast<double>(tail),
                1e-12 * static_cast<double>(tail) + 1e-300)
        << n << " " << k;
  }
  // A case known to four digits: P(X >= 60 | n = 100) = 0.02844.
  EXPECT_NEAR(binomialUpperTail(100, 60), 0.02844, 5e-5);
}

TEST(SignTest, OneAndTwoSided) {
  EXPECT_DOUBLE_EQ(signTestPValue(9, 1, false), 11.0 / 1024);
  EXPECT_DOUBLE_EQ(signTestPValue(9, 1, true), 22.0 / 1024);
  EXPECT_DOUBLE_EQ(signTestPValue(1, 9, true), 22.0 / 1024);
  EXPECT_DOUBLE_EQ(signTestPValue(1, 9, false), 1023.0 / 1024);
  EXPECT_DOUBLE_EQ(signTestPValue(5, 5, true), 1.0);
  EXPECT_DOUBLE_EQ(signTestPValue(0, 0, false), 1.0);
  EXPECT_DOUBLE_EQ(signTestPValue(3, 0, false), 1.0 / 8);
}

// ---- Paired tests --------------------------------------------------------------------------

TEST(PairedTests, GreaterHoldingEverywhereIsSupported) {
  std::vector<double> a, b;
  for (int i = 0; i < 10; ++i) {
    b.push_back(10.0 + i);
    a.push_back(12.0 + i);  // a - b = 2, (a - b) / b = 2 / (10 + i)
  }
  const PairedTest t = testGreater(a, b);
  EXPECT_EQ(t.pairs, 10u);
  EXPECT_EQ(t.holds, 10u);
  EXPECT_EQ(t.fails, 0u);
  EXPECT_DOUBLE_EQ(t.p_value, 1.0 / 1024);
  EXPECT_EQ(t.verdict, Verdict::Supported);
  EXPECT_DOUBLE_EQ(t.mean_diff, 2.0);
  EXPECT_DOUBLE_EQ(t.median_diff, 2.0);
  EXPECT_DOUBLE_EQ(t.mean_a, 16.5);
  EXPECT_DOUBLE_EQ(t.mean_b, 14.5);
  double rel = 0;
  for (int i = 0; i < 10; ++i) rel += 2.0 / (10.0 + i) / 10.0;
  EXPECT_NEAR(t.mean_rel_diff, rel, 1e-15);
  // The opposite claim on the same data.
  const PairedTest u = testGreater(b, a);
  EXPECT_EQ(u.holds, 0u);
  EXPECT_EQ(u.fails, 10u);
  EXPECT_EQ(u.verdict, Verdict::NotSupported);
}

TEST(PairedTests, WeakMajorityIsMixedAndTiesAreDropped) {
  // Six of ten pairs greater: p = 386 / 1024, not significant.
  std::vector<double> a = {2, 2, 2, 2, 2, 2, 0, 0, 0, 0}, b(10, 1.0);
  PairedTest t = testGreater(a, b);
  EXPECT_EQ(t.holds, 6u);
  EXPECT_EQ(t.fails, 4u);
  EXPECT_DOUBLE_EQ(t.p_value, 386.0 / 1024);
  EXPECT_EQ(t.verdict, Verdict::Mixed);
  // Eight greater and two equal: the sign test runs on n = 8, p = 1 / 256.
  a = {2, 2, 2, 2, 2, 2, 2, 2, 1, 1};
  t = testGreater(a, b);
  EXPECT_EQ(t.ties, 2u);
  EXPECT_EQ(t.holds, 8u);
  EXPECT_DOUBLE_EQ(t.p_value, 1.0 / 256);
  EXPECT_EQ(t.verdict, Verdict::Supported);
  // Half and half is not support.
  a = {2, 2, 2, 0, 0, 0};
  EXPECT_EQ(testGreater(a, std::vector<double>(6, 1.0)).verdict, Verdict::NotSupported);
  EXPECT_EQ(testGreater({}, {}).verdict, Verdict::NotTestable);
}

TEST(PairedTests, SimilarCountsPairsWithinTheTolerance) {
  std::vector<double> a, b;
  for (int i = 0; i < 10; ++i) {
    b.push_back(100.0);
    a.push_back(i < 9 ? 105.0 : 150.0);  // 5% apart (inside 10%) nine times, 40% once
  }
  PairedTest t = testSimilar(a, b);
  EXPECT_EQ(t.holds, 9u);
  EXPECT_EQ(t.fails, 1u);
  EXPECT_DOUBLE_EQ(t.p_value, 11.0 / 1024);
  EXPECT_EQ(t.verdict, Verdict::Supported);
  // A tolerance of 4% puts the 5% pairs outside: not similar.
  VerdictRule tight;
  tight.similar_tolerance = 0.04;
  t = testSimilar(a, b, tight);
  EXPECT_EQ(t.holds, 0u);
  EXPECT_EQ(t.verdict, Verdict::NotSupported);
  // Seven of ten within: p = 176 / 1024 > 0.05, mixed.
  for (int i = 7; i < 10; ++i) a[i] = 150.0;
  t = testSimilar(a, b);
  EXPECT_EQ(t.holds, 7u);
  EXPECT_DOUBLE_EQ(t.p_value, 176.0 / 1024);
  EXPECT_EQ(t.verdict, Verdict::Mixed);
}

TEST(KendallTau, KnownOrderings) {
  EXPECT_DOUBLE_EQ(kendallTau({1, 2, 3}, {10, 20, 30}), 1.0);
  EXPECT_DOUBLE_EQ(kendallTau({1, 2, 3}, {30, 20, 10}), -1.0);
  // Pairs (1,2) concordant, (1,3) concordant, (2,3) discordant: (2 - 1) / 3.
  EXPECT_DOUBLE_EQ(kendallTau({1, 2, 3}, {1, 3, 2}), 1.0 / 3);
  // A tie in x counts as neither: only (1,3) and (2,3) count, both concordant, over 3 pairs.
  EXPECT_DOUBLE_EQ(kendallTau({1, 1, 3}, {1, 2, 3}), 2.0 / 3);
  EXPECT_DOUBLE_EQ(kendallTau({1}, {1}), 0.0);
}

TEST(PathShape, TurnsOnTheSpotAndArcs) {
  // Three straight metres with two quarter turns on the spot between them.
  std::vector<TrajectorySample> square;
  for (const Pose2 p : {Pose2{0, 0, 0}, Pose2{1, 0, 0}, Pose2{1, 0, std::numbers::pi / 2},
                        Pose2{1, 1, std::numbers::pi / 2}, Pose2{1, 1, std::numbers::pi},
                        Pose2{0, 1, std::numbers::pi}}) {
    TrajectorySample s;
    s.pose = p;
    square.push_back(s);
  }
  PathShape sh = pathShape(square);
  EXPECT_NEAR(sh.heading_change_per_m, std::numbers::pi / 3, 1e-12);
  EXPECT_NEAR(sh.mean_abs_curvature_per_m, 0.0, 1e-12);  // straight while moving
  // With the integrated length given as the divisor instead of the chords.
  EXPECT_NEAR(pathShape(square, 6.0).heading_change_per_m, std::numbers::pi / 6, 1e-12);

  // A circle of radius 2, counter-clockwise: curvature 1/2, across the +-pi wrap.
  std::vector<TrajectorySample> arc;
  const int n = 2000;
  for (int i = 0; i <= n; ++i) {
    const double a = 2 * std::numbers::pi * i / n;
    TrajectorySample s;
    s.pose = {2 * std::cos(a), 2 * std::sin(a), wrapAngle(a + std::numbers::pi / 2)};
    arc.push_back(s);
  }
  sh = pathShape(arc);
  EXPECT_NEAR(sh.mean_abs_curvature_per_m, 0.5, 1e-5);
  EXPECT_NEAR(sh.heading_change_per_m, 0.5, 1e-5);
}

// ---- Findings on synthetic runs with known relations -----------------------------------------

// Two maps x 10 starts x the four strategies. With L = 10 + s and T = 100 + 7 s at start s:
//  office-empty (large, 300 m^2): ssrg (L, T), crs (L, 0.9 T), srg = cr (1.5 L, 0.8 T);
//  office-cluttered (100 m^2):    ssrg (L, T), crs (1.3 L, 0.9 T), srg = cr (2 L, 1.2 T);
// non-stopping paths turn 2 rad/m, stopping ones 1 rad/m; srg timed out at cluttered start 3.
ExperimentResults syntheticResults() {
  ExperimentResults res;
  res.dir = "/nonexistent";
  res.spec.maps = {"office-empty", "office-cluttered"};
  res.spec.starts = 10;
  res.spec.strategies = {"ssrg", "srg", "crs", "cr"};
  for (std::size_t m = 0; m < 2; ++m) {
    for (int s = 0; s < 10; ++s) {
      const double L = 10.0 + s, T = 100.0 + 7.0 * s;
      for (const std::string id : {"ssrg", "srg", "crs", "cr"}) {
        ExperimentRecord rec;
        rec.run.index = res.records.size();
        rec.run.map_index = m;
        rec.run.map = res.spec.maps[m];
        rec.run.strategy = id;
        rec.run.start_index = s;
        RunResult& r = rec.result;
        r.status = RunStatus::Complete;
        const bool nonstop = id == "srg" || id == "cr";
        double len = L, time = T;
        if (m == 0) {
          if (id == "crs") time = 0.9 * T;
          if (nonstop) len = 1.5 * L, time = 0.8 * T;
        } else {
          if (id == "crs") len = 1.3 * L, time = 0.9 * T;
          if (nonstop) len = 2.0 * L, time = 1.2 * T;
        }
        if (m == 1 && s == 3 && id == "srg") r.status = RunStatus::Timeout;
        r.metrics.path_length_m = len;
        r.metrics.exploration_time_s = time;
        r.metrics.explored_area_m2 = m == 0 ? 300.0 : 100.0;
        r.metrics.coverage = 1.0;  // so the free area is the explored area
        PathShape shape;
        shape.heading_change_per_m = nonstop ? 2.0 : 1.0;
        res.records.push_back(rec);
        res.shapes.push_back(shape);
      }
    }
  }
  return res;
}

const Finding& find(const std::vector<Finding>& fs, const std::string& id) {
  for (const auto& f : fs) {
    if (f.id == id) return f;
  }
  throw std::runtime_error("no finding " + id);
}

TEST(Findings, VerdictsFollowTheKnownRelations) {
  const ExperimentResults res = syntheticResults();
  const auto fs = analyzeFindings(res);
  ASSERT_EQ(fs.size(), 7u);

  const Finding& a1 = find(fs, "a1");
  ASSERT_EQ(a1.rows.size(), 2u);
  EXPECT_TRUE(a1.rows[0].large);
  EXPECT_FALSE(a1.rows[1].large);
  EXPECT_EQ(a1.rows[0].test.pairs, 10u);
  EXPECT_DOUBLE_EQ(a1.rows[0].test.p_value, 1.0 / 1024);
  EXPECT_DOUBLE_EQ(a1.rows[0].test.mean_a, 1.5 * 14.5);
  EXPECT_DOUBLE_EQ(a1.rows[0].test.mean_b, 14.5);
  EXPECT_NEAR(a1.rows[0].test.mean_rel_diff, 0.5, 1e-12);
  // The timed-out srg run leaves start 3 of the cluttered map out: 9 pairs, p = 1/512.
  EXPECT_EQ(a1.rows[1].test.pairs, 9u);
  EXPECT_EQ(a1.rows[1].excluded, 1u);
  EXPECT_DOUBLE_EQ(a1.rows[1].test.p_value, 1.0 / 512);
  // Stopping mean there is (L + 1.3 L) / 2 against 2 L: excess 2 / 1.15 - 1.
  EXPECT_NEAR(a1.rows[1].test.mean_rel_diff, 2.0 / 1.15 - 1.0, 1e-12);
  EXPECT_EQ(a1.overall, Verdict::Supported);

  EXPECT_EQ(find(fs, "a2").overall, Verdict::Supported);
  EXPECT_DOUBLE_EQ(find(fs, "a2").rows[0].test.mean_a, 2.0);

  // Clutter: +74% on cluttered against +50% on empty (supported); size: the large map has
  // the smaller excess (not supported); together mixed.
  const Finding& a3 = find(fs, "a3");
  EXPECT_EQ(a3.overall, Verdict::Mixed);
  EXPECT_NE(a3.summary.find("clutter: excess +73.9% on office-cluttered against +50.0%"),
            std::string::npos)
      << a3.summary;

  // Non-stopping finish sooner on the large map only; the overall verdict is over large maps.
  const Finding& b = find(fs, "b");
  EXPECT_EQ(b.rows[0].test.verdict, Verdict::Supported);
  EXPECT_EQ(b.rows[1].test.verdict, Verdict::NotSupported);
  EXPECT_EQ(b.overall, Verdict::Supported);

  // ssrg and crs paths equal on the empty office, 30% apart on the cluttered one.
  const Finding& c1 = find(fs, "c1");
  EXPECT_EQ(c1.rows[0].test.holds, 10u);
  EXPECT_EQ(c1.rows[0].test.verdict, Verdict::Supported);
  EXPECT_EQ(c1.rows[1].test.holds, 0u);
  EXPECT_EQ(c1.rows[1].test.verdict, Verdict::NotSupported);
  EXPECT_EQ(c1.overall, Verdict::Mixed);

  const Finding& c2 = find(fs, "c2");
  EXPECT_EQ(c2.rows[0].test.verdict, Verdict::Supported);
  EXPECT_EQ(c2.rows[1].test.verdict, Verdict::Supported);
  EXPECT_NEAR(c2.rows[0].test.mean_rel_diff, 1.0 / 0.9 - 1.0, 1e-12);
  EXPECT_EQ(c2.overall, Verdict::Supported);

  // (d) counts same-start pairs of strategies where the shorter path took longer. Empty
  // office: of the five pairs per start, ssrg-crs tie in length and srg-cr in both, and in the
  // other four the shorter path was slower: 40 of 40. Cluttered: only ssrg-crs (ssrg shorter
  // but slower) of five pairs, and of three at start 3 (srg timed out): 10 of 48.
  const Finding& d = find(fs, "d");
  EXPECT_EQ(d.test, ClaimTest::Discordance);
  EXPECT_EQ(d.rows[0].trials, 40u);
  EXPECT_EQ(d.rows[0].counterexamples, 40u);
  EXPECT_EQ(d.rows[0].test.verdict, Verdict::Supported);
  EXPECT_EQ(d.rows[1].trials, 48u);
  EXPECT_EQ(d.rows[1].counterexamples, 10u);
  EXPECT_EQ(d.rows[1].test.pairs, 10u);  // starts used
  // Wilson 95 % for 10 / 48: [0.1173, 0.3426], above 5 %: supported there too.
  EXPECT_NEAR(d.rows[1].share.lo, 0.1173, 5e-4);
  EXPECT_NEAR(d.rows[1].share.hi, 0.3426, 5e-4);
  EXPECT_EQ(d.rows[1].test.verdict, Verdict::Supported);
  EXPECT_EQ(d.trials, 88u);
  EXPECT_EQ(d.counterexamples, 50u);
  EXPECT_EQ(d.overall, Verdict::Supported);

  // Every paired test has its bootstrap interval around a constant difference: the empty
  // office's non-stopping paths are 0.5 L longer, L = 10..19, so the interval lies within
  // [5, 9.5] and holds the mean 7.25; d_z is large and positive.
  const PairedTest& t = a1.rows[0].test;
  EXPECT_NEAR(t.mean_diff, 7.25, 1e-12);
  EXPECT_GE(t.diff_lo, 5.0);
  EXPECT_LE(t.diff_hi, 9.5);
  EXPECT_LE(t.diff_lo, 7.25);
  EXPECT_GE(t.diff_hi, 7.25);
  EXPECT_GT(t.effect_size, 2.0);
  // Holm over the family keeps p = 1/1024 significant; every holding pair: few starts needed.
  EXPECT_GE(t.p_holm, t.p_value);
  EXPECT_LE(t.p_holm, 0.05);
  EXPECT_GT(t.starts_needed, 0);
  EXPECT_LE(t.starts_needed, 10);
}

// With five starts a sign test holding everywhere has p = 1/32 < 0.05, but not after Holm's
// correction over the ten per-map tests of the paper's findings: mixed, and more starts needed.
TEST(Findings, HolmsCorrectionTurnsSmallSamplesMixed) {
  ExperimentResults res = syntheticResults();
  res.spec.starts = 5;
  std::vector<ExperimentRecord> records;
  std::vector<PathShape> shapes;
  for (std::size_t i = 0; i < res.records.size(); ++i) {
    if (res.records[i].run.start_index < 5) {
      records.push_back(res.records[i]);
      shapes.push_back(res.shapes[i]);
    }
  }
  res.records = records;
  res.shapes = shapes;
  const auto fs = analyzeFindings(res);
  const PairedTest& t = find(fs, "a1").rows[0].test;
  EXPECT_DOUBLE_EQ(t.p_value, 1.0 / 32);
  EXPECT_GT(t.p_holm, 0.05);
  EXPECT_EQ(t.verdict, Verdict::Mixed);
  EXPECT_EQ(find(fs, "a1").overall, Verdict::Mixed);
  EXPECT_GT(find(fs, "a1").starts_needed, 5);
}

// A claim of the experiment file is tested like the paper's: "crs explores in less time than
// ssrg" holds at every start on both maps (0.9 T against T).
TEST(Findings, ClaimsOfTheExperimentFileAreTested) {
  ExperimentResults res = syntheticResults();
  Claim c;
  c.id = "quick";
  c.text = "crs finishes sooner than ssrg.";
  c.test = ClaimTest::Less;
  c.metric = "exploration_time_s";
  c.a = {"crs"};
  c.b = {"ssrg"};
  res.spec.claims.push_back(c);
  const auto fs = analyzeFindings(res);
  ASSERT_EQ(fs.size(), 8u);
  const Finding& f = find(fs, "quick");
  EXPECT_FALSE(f.from_paper);
  EXPECT_EQ(f.rows[0].test.holds, 10u);
  EXPECT_EQ(f.rows[1].test.holds, 10u);
  EXPECT_EQ(f.overall, Verdict::Supported);
  // "a < b" is tested as "b > a": the relative difference is ssrg's excess over crs.
  EXPECT_NEAR(f.rows[0].test.mean_rel_diff, 1.0 / 0.9 - 1.0, 1e-12);
  EXPECT_NE(reportMarkdown(res, {}).find("### (quick) crs finishes sooner than ssrg."),
            std::string::npos);
}

TEST(Findings, ReportStatesCountsAndVerdicts) {
  const ExperimentResults res = syntheticResults();
  const StatusCounts c = countStatuses(res.records);
  EXPECT_EQ(c.complete, 79u);
  EXPECT_EQ(c.timeout, 1u);
  EXPECT_EQ(c.total(), 80u);
  const std::string md =
      reportMarkdown(res, {"figures/path_length.png", "figures/path_length.svg"});
  EXPECT_NE(md.find("79 complete, 1 timeout, 0 stuck"), std::string::npos);
  EXPECT_NE(md.find("](figures/path_length.png)"), std::string::npos);
  EXPECT_NE(md.find("[SVG](figures/path_length.svg)"), std::string::npos);
  const auto a1 = md.find("### (a1)"), a2 = md.find("### (a2)");
  ASSERT_NE(a1, std::string::npos);
  ASSERT_NE(a2, std::string::npos);
  const std::string a1_text = md.substr(a1, a2 - a1);
  EXPECT_NE(a1_text.find("**Overall: supported**"), std::string::npos) << a1_text;
  EXPECT_NE(a1_text.find("| office-cluttered | no | 100.0 | 9 (1) | 9 | 0 | 0 |"),
            std::string::npos)
      << a1_text;
}

TEST(Findings, MissingStrategiesAreNotTestable) {
  ExperimentResults res = syntheticResults();
  res.spec.strategies = {"ssrg", "crs"};  // no non-stopping strategy in this experiment
  const auto fs = analyzeFindings(res);
  EXPECT_EQ(find(fs, "a1").overall, Verdict::NotTestable);
  EXPECT_EQ(find(fs, "b").overall, Verdict::NotTestable);
  EXPECT_EQ(find(fs, "c2").overall, Verdict::Supported);
}

// ---- Reading an experiment directory ---------------------------------------------------------

// Each test's scratch directory.
struct ReportTempDir : exsim_test::TempDir {
  ReportTempDir() : exsim_test::TempDir("exsim_report") {}
};

TEST(ReadResults, ReadsRunDirectoriesOnceAndListsMissingOnes) {
  ReportTempDir dir;
  {
    std::ofstream(dir.path() / "experiment.yaml")
        << "maps: [lse-arena]\nstarts: 2\nseed: 3\nstrategies: [ssrg, cr]\n";
  }
  const ExperimentSpec spec = loadExperiment((dir.path() / "experiment.yaml").string());
  // Three of the four runs, each with a trajectory of one metre and one quarter turn.
  for (const ExperimentRun& run : enumerateRuns(spec)) {
    if (run.strategy == "cr" && run.start_index == 1) continue;
    RunResult r;
    r.map = "lse-arena";
    r.strategy = run.strategy;
    r.status = RunStatus::Complete;
    r.metrics.path_length_m = 1.0;
    r.metrics.exploration_time_s = 10.0 + run.start_index;
    for (const Pose2 p : {Pose2{1, 1, 0}, Pose2{2, 1, 0}, Pose2{2, 1, std::numbers::pi / 2}}) {
      TrajectorySample s;
      s.pose = p;
      r.trajectory.push_back(s);
    }
    r.timeline.push_back({0.0, 0.0, 0.0, 0.0, 0});
    r.timeline.push_back({10.0, 1.0, 5.0, 0.5, 3});
    writeRunDirectory((dir.path() / "runs" / runDirName(run)).string(), r, spec.config);
  }
  const ExperimentResults res = loadExperimentResults(dir.path().string());
  ASSERT_EQ(res.records.size(), 3u);
  ASSERT_EQ(res.missing.size(), 1u);
  EXPECT_NE(res.missing[0].find("lse-arena__cr__001"), std::string::npos);
  ASSERT_EQ(res.shapes.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_NEAR(res.shapes[i].heading_change_per_m, std::numbers::pi / 2, 1e-5);
    EXPECT_EQ(res.records[i].result.timeline.size(), 2u);
    // Only start 0 keeps its trajectory in memory.
    EXPECT_EQ(res.records[i].result.trajectory.size(),
              res.records[i].run.start_index == 0 ? 3u : 0u);
  }
  EXPECT_DOUBLE_EQ(res.records[2].result.metrics.exploration_time_s, 11.0);
  EXPECT_THROW(loadExperimentResults((dir.path() / "runs").string()), InputError);
}

TEST(ExperimentFileCopy, RelativeMapPathsBecomeAbsolute) {
  const std::string bundled_only = "# comment kept\nmaps: [lse-arena]\nstarts: 1\n";
  ExperimentSpec spec;
  spec.maps = {"lse-arena"};
  EXPECT_EQ(experimentFileCopy(spec, bundled_only), bundled_only);

  spec.path = "exp/e.yaml";
  spec.maps = {"lse-arena", "exp/maps/tiny.yaml"};
  const std::string copy =
      experimentFileCopy(spec, "maps: [lse-arena, maps/tiny.yaml]\nstarts: 2\nseed: 1\n");
  const std::string abs = fs::absolute("exp/maps/tiny.yaml").lexically_normal().string();
  EXPECT_NE(copy.find(abs), std::string::npos) << copy;
  EXPECT_NE(copy.find("lse-arena"), std::string::npos);
  EXPECT_NE(copy.find("starts: 2"), std::string::npos);
}

}  // namespace
}  // namespace exsim
