#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "experiment/experiment_spec.h"
#include "sim/run_result.h"

namespace exsim {

// The results of an experiment on disk: runs.csv and summary.csv written from the finished
// runs, the shard manifest of a sharded bench, and the merge of shards into one directory
// that reads as if one bench had written it.

/// A finished run with where it stands in the experiment.
struct ExperimentRecord {
  ExperimentRun run;
  RunResult result;
  /// The run's directory (run.json, trajectory.csv, timeline.csv, events.csv).
  std::string dir;
};

/// Summary statistics of one sample.
struct Stats {
  std::size_t n = 0;
  double mean = 0, std = 0, median = 0, min = 0, max = 0;
};
Stats computeStats(std::vector<double> values);

/// One row of summary.csv: a map x variant x strategy cell (variant "" without variants).
struct SummaryRow {
  std::string map, variant, strategy;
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

/// Appends the spec's operator runs to 'records' (after the strategies, in file order).
void appendOperatorRuns(const ExperimentSpec& spec, std::vector<ExperimentRecord>& records);

/// Writes out_dir/runs.csv and out_dir/summary.csv of 'records', each atomically.
void writeResultTables(const ExperimentSpec& spec, const std::string& out_dir,
                       const std::vector<ExperimentRecord>& records);

/// What a sharded bench writes to DIR/shard.json before its first run.
struct ShardManifest {
  /// experimentHash() of the expanded spec.
  std::string experiment_hash;
  /// This shard, of 'count'. [Limit: 0 <= index < count]
  int index = 0, count = 1;
  /// Runs in the whole experiment.
  std::size_t total_runs = 0;
  /// Expected cost of this shard's runs, and of all runs (map area x runs). [Units: m^2]
  double cost = 0, total_cost = 0;
  /// The run directory names (under DIR/runs/) assigned to this shard, in canonical order.
  std::vector<std::string> runs;
};
/// Writes dir/shard.json atomically.
void writeShardManifest(const std::string& dir, const ShardManifest& manifest);
/// Reads dir/shard.json; throws InputError naming the file and field.
ShardManifest readShardManifest(const std::string& dir);

/// The outcome of mergeShards.
struct MergeResult {
  ExperimentSpec spec;
  /// The merged runs in canonical order, then the operator runs.
  std::vector<ExperimentRecord> records;
};

/// Merges the shard directories 'dirs' (each written by exsim bench --shard I/N) into
/// out_dir: runs/ (hard links, or copies across file systems), runs.csv, summary.csv and
/// experiment.yaml, as one exsim bench of the experiment would have written them. Throws
/// InputError, before writing anything, when the shards come from different experiments, a
/// directory is not a shard, or runs are missing or found twice (naming each of them).
MergeResult mergeShards(const std::string& out_dir, const std::vector<std::string>& dirs);

}  // namespace exsim
