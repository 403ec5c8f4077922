#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "experiment/experiment.h"

namespace exsim {

// Reading a finished experiment back from its directory (exsim report, figures), and the
// views of it the report works on: one variant's runs, how the runs ended.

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
  /// Finished runs in canonical order (map, start, variant, strategy), then the operator runs.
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

/// The runs of variant 'index' (and the operator runs) as an experiment of that variant alone:
/// spec.config is the variant's, spec.variants holds it alone. Every analysis of one model
/// (summary, figures, findings) runs on such a view.
ExperimentResults variantResults(const ExperimentResults& results, std::size_t index);

/// Complete, or finished by the operator: a run whose length and time are measured.
bool isCompleteRun(const RunResult& result);

/// Run counts by how they ended.
struct StatusCounts {
  std::size_t complete = 0, timeout = 0, stuck = 0, finished = 0, other = 0;
  std::size_t total() const { return complete + timeout + stuck + finished + other; }
};
StatusCounts countStatuses(const std::vector<ExperimentRecord>& records);

}  // namespace exsim
