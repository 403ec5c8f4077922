#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "experiment/experiment.h"

namespace exsim {

// Reading a finished experiment back from its directory, the paired statistics that test the
// paper's findings (SPEC 9), and the markdown report (exsim report).

/// How much a trajectory turns: the "jerkier paths" of the paper, measured.
struct PathShape {
  /// Sum of |heading change| (turns on the spot included) over the path length. [Units: rad/m]
  double heading_change_per_m = 0.0;
  /// Mean |curvature| while moving: |heading change| where the robot moved, over that
  /// distance (turns on the spot excluded). [Units: 1/m]
  double mean_abs_curvature_per_m = 0.0;
};

/// The shape of a (possibly decimated) trajectory. 'path_length_m' > 0 is the divisor of
/// heading_change_per_m (the run's integrated length); otherwise the samples' chord length.
PathShape pathShape(const std::vector<TrajectorySample>& trajectory, double path_length_m = 0.0);

/// What readExperimentResults keeps in memory (the trajectories of 200 runs are large).
struct ResultsReadOptions {
  /// Keep each run's timeline (coverage over time).
  bool timelines = true;
  /// Keep the trajectories of this start index and of the operator runs; -1 keeps none.
  /// Every trajectory is read once to compute its PathShape either way.
  int trajectory_start = 0;
};

/// An experiment read back from its directory.
struct ExperimentResults {
  /// The experiment directory (holding experiment.yaml, runs/, runs.csv, figures/).
  std::string dir;
  ExperimentSpec spec;
  /// Finished runs in canonical order (map, start, strategy), then the operator runs.
  std::vector<ExperimentRecord> records;
  /// The path shape of each record (same order).
  std::vector<PathShape> shapes;
  /// Run directories of the spec without a readable run.json (not run yet, or interrupted).
  std::vector<std::string> missing;
};

/// Reads every run of 'spec' found under dir/runs/ and the spec's operator runs, reading each
/// run's files once.
ExperimentResults readExperimentResults(const ExperimentSpec& spec, const std::string& dir,
                                        const ResultsReadOptions& options = {});
/// The same with the spec from dir/experiment.yaml (written by exsim bench). Throws InputError.
ExperimentResults loadExperimentResults(const std::string& dir,
                                        const ResultsReadOptions& options = {});

/// P(X >= k) for X ~ Binomial(n, 1/2), summed exactly from the binomial coefficients
/// (integers up to n = 62, log-space terms beyond).
double binomialUpperTail(int n, int k);
/// Exact sign-test p-value for 'holds' pairs where a relation holds against 'fails' where the
/// opposite holds (ties already dropped): one-sided P(X >= holds), or two-sided
/// min(1, 2 P(X >= max(holds, fails))). 1 when there is no pair.
double signTestPValue(int holds, int fails, bool two_sided);

/// The verdict on one claim, from the data.
enum class Verdict { Supported, NotSupported, Mixed, NotTestable };
/// "supported", "not supported", "mixed", "not testable".
const char* verdictName(Verdict verdict);
/// Supported <-> not supported (for claims stated as negations).
Verdict negateVerdict(Verdict verdict);

/// Thresholds of the verdicts.
struct VerdictRule {
  /// Significance level of the sign tests. [Limit: (0, 1)]
  double alpha = 0.05;
  /// Two values are "similar" when they differ by at most this fraction of their mean.
  /// [Limit: >= 0]
  double similar_tolerance = 0.10;
};

/// A paired comparison of a[i] with b[i] (same map, same start, different strategies).
struct PairedTest {
  /// Pairs compared; pairs where the relation holds, where the opposite holds, and ties.
  std::size_t pairs = 0, holds = 0, fails = 0, ties = 0;
  /// Means of a and b, mean and median of a - b, mean of (a - b) / b.
  double mean_a = 0, mean_b = 0, mean_diff = 0, median_diff = 0, mean_rel_diff = 0;
  /// Exact one-sided sign-test p-value of holds against fails.
  double p_value = 1.0;
  Verdict verdict = Verdict::NotTestable;
};

/// Tests "a > b" pair by pair: supported when it holds in more pairs than the opposite and
/// the one-sided exact sign test gives p <= alpha; not supported when it holds in at most as
/// many pairs as the opposite; mixed otherwise. Pairs equal within 1e-9 (relative) are ties.
PairedTest testGreater(const std::vector<double>& a, const std::vector<double>& b,
                       const VerdictRule& rule = {});
/// Tests "a is similar to b": a pair holds when |a - b| <= tolerance * (|a| + |b|) / 2, and
/// fails otherwise. Supported when more pairs hold than fail and the one-sided exact sign test
/// gives p <= alpha; not supported when at most half the pairs hold; mixed otherwise. Ties
/// count the pairs equal within 1e-9 (relative); they also hold.
PairedTest testSimilar(const std::vector<double>& a, const std::vector<double>& b,
                       const VerdictRule& rule = {});
/// Kendall's tau-a of (x, y): (concordant - discordant) pairs over all pairs; pairs tied in x
/// or y count as neither. 0 for fewer than two points.
double kendallTau(const std::vector<double>& x, const std::vector<double>& y);

/// The verdict on one finding for one map.
struct FindingRow {
  std::string map;
  /// One of the larger half of the maps by explored area (see analyzeFindings).
  bool large = false;
  /// Free area of the start's component, the median over the map's runs of explored area
  /// over coverage. [Units: m^2]
  double area_m2 = 0.0;
  /// Starts left out because a run needed for the pair did not end complete.
  std::size_t excluded = 0;
  PairedTest test;
};

/// One of the paper's findings tested on every map.
struct Finding {
  /// "a1", "a2", ... (the report's numbering).
  std::string id;
  /// The claim, as the paper makes it.
  std::string claim;
  /// How it is measured here (which values are paired, what "holds" means).
  std::string measure;
  /// Labels of the a and b columns ("non-stopping", "stopping").
  std::string a_label, b_label;
  /// Column labels of the pair counts: where the relation holds, where the opposite holds.
  std::string holds_label = "holds", fails_label = "opposite";
  /// The unit of the compared values ("m", "s", "rad/m", "tau").
  std::string unit;
  std::vector<FindingRow> rows;
  /// The verdict over the maps the claim is about (all maps, or the large ones).
  Verdict overall = Verdict::NotTestable;
  /// One sentence on the overall verdict, with numbers.
  std::string summary;
};

/// Tests the paper's findings (SPEC 9) on the complete runs of 'results', paired by start:
///  a1 non-stopping strategies (srg, cr) drive longer paths than stopping ones (ssrg, crs);
///  a2 ... and jerkier ones (heading change per metre);
///  a3 ... especially in clutter (office-cluttered against office-empty) and on large maps;
///  b  non-stopping strategies finish sooner on large maps;
///  c1 ssrg and crs drive similar path lengths;  c2 crs finishes sooner than ssrg;
///  d  shorter paths do not imply quicker exploration (per start, Kendall's tau between the
///     strategies' path lengths and times; the implication holds at a start when tau > 0).
/// Group values are the mean over the group's strategies at that start; a start is used only
/// when all of them ended complete. "Large" maps are the floor(n/2) maps with the largest
/// free area (FindingRow::area_m2).
std::vector<Finding> analyzeFindings(const ExperimentResults& results,
                                     const VerdictRule& rule = {});

/// Run counts by how they ended.
struct StatusCounts {
  std::size_t complete = 0, timeout = 0, stuck = 0, finished = 0, other = 0;
  std::size_t total() const { return complete + timeout + stuck + finished + other; }
};
StatusCounts countStatuses(const std::vector<ExperimentRecord>& records);

/// The markdown report: runs and how they ended, summary tables, the figures (paths relative
/// to results.dir) and every finding with its numbers and verdicts.
std::string reportMarkdown(const ExperimentResults& results,
                           const std::vector<std::string>& figure_files,
                           const VerdictRule& rule = {});

/// Writes results.dir/report.md atomically; returns its path.
std::string writeReport(const ExperimentResults& results,
                        const std::vector<std::string>& figure_files, const VerdictRule& rule = {});

}  // namespace exsim
