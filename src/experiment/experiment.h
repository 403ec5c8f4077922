#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "sim/run_result.h"
#include "sim/sim_config.h"

namespace exsim {

/// An experiment file (YAML): maps x random starts x strategies (SPEC 9).
struct ExperimentSpec {
  /// Bundled map names or map file paths, in order.
  std::vector<std::string> maps;
  /// Random starts per map. [Limit: >= 1]
  int starts = 10;
  /// Base seed; run starts derive from (seed, map, start index).
  std::uint64_t seed = 1;
  /// Strategy ids, in order.
  std::vector<std::string> strategies;
  /// Robot, scanner, strategy and sim settings shared by every run.
  SimConfig config;
  /// Run directories of recorded operator runs to include (shown beside the strategies).
  std::vector<std::string> operator_runs;
  /// Where the file was read from (for messages and relative paths).
  std::string path;
};

/// Reads and checks an experiment file: unknown maps or strategies, zero starts and bad types
/// are InputErrors naming the file, line and key, raised before any run starts.
ExperimentSpec loadExperiment(const std::string& path);

/// One run of an experiment.
struct ExperimentRun {
  std::size_t index = 0;
  std::size_t map_index = 0;
  std::string map;
  std::string strategy;
  int start_index = 0;
  /// Seed the start was drawn from (shared by every strategy of this map and start index).
  std::uint64_t seed = 0;
};

/// The runs in canonical order: map, then start, then strategy.
std::vector<ExperimentRun> enumerateRuns(const ExperimentSpec& spec);

/// The run's directory name under out_dir/runs/: "<map stem>__<strategy>__<start, 3 digits>".
std::string runDirName(const ExperimentRun& run);

/// The seed of start 'start_index' on map 'map' (splitmix64 of the base seed and both).
std::uint64_t startSeed(std::uint64_t base_seed, const std::string& map, int start_index);

/// A finished run with where it stands in the experiment.
struct ExperimentRecord {
  ExperimentRun run;
  RunResult result;
  /// The run's directory (run.json, trajectory.csv, timeline.csv, events.csv).
  std::string dir;
};

/// Options of a bench.
struct BenchOptions {
  /// Worker threads; 0 = all cores. [Limit: >= 0]
  int jobs = 0;
  /// Skip runs whose run.json already exists (from an earlier, interrupted bench).
  bool resume = false;
  /// Keep every Nth trajectory sample in the run directories. [Limit: >= 1]
  int trajectory_decimation = 9;
  /// Called after each run finishes (from worker threads, serialised): done, total.
  std::function<void(std::size_t, std::size_t, const ExperimentRecord&)> on_progress;
};

/// Runs every run of 'spec' (in parallel) into out_dir/runs/, then writes out_dir/runs.csv and
/// out_dir/summary.csv. Results are identical for any number of jobs.
std::vector<ExperimentRecord> runExperiment(const ExperimentSpec& spec, const std::string& out_dir,
                                            const BenchOptions& options);

/// Reads a run directory's run.json back into a RunResult (metrics, status, start) and
/// its timeline.csv and trajectory.csv.
RunResult readRunResult(const std::string& run_dir, bool with_series = true);

/// Summary statistics of one sample.
struct Stats {
  std::size_t n = 0;
  double mean = 0, std = 0, median = 0, min = 0, max = 0;
};
Stats computeStats(std::vector<double> values);

/// One row of summary.csv: a map x strategy cell.
struct SummaryRow {
  std::string map, strategy;
  Stats path_length_m, exploration_time_s;
  double mean_coverage = 0;
  std::size_t complete = 0;
};
std::vector<SummaryRow> summarize(const ExperimentSpec& spec,
                                  const std::vector<ExperimentRecord>& records);

/// runs.csv and summary.csv text (wall-time columns last).
std::string runsCsv(const std::vector<ExperimentRecord>& records);
std::string summaryCsv(const std::vector<SummaryRow>& rows);
/// The summary as an aligned text table for a terminal.
std::string summaryTable(const std::vector<SummaryRow>& rows);

}  // namespace exsim
