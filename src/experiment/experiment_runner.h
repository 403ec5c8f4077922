#pragma once

#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "experiment/experiment_results.h"
#include "experiment/experiment_spec.h"

namespace exsim {

// Running an experiment's runs on local threads, all of them or one shard of them. Worlds are
// loaded when a run first needs them and dropped when their map's last run ends, so memory
// is bounded by the maps in flight (at most one per thread), not by the collection.

/// One shard of N: a deterministic slice of the run list. [Limit: 0 <= index < count]
struct ShardSpec {
  int index = 0;
  int count = 1;
};

/// Parses "I/N" (0 <= I < N); throws InputError naming 'what'.
ShardSpec parseShard(const std::string& text, const std::string& what = "--shard");

/// The shard of each run: the run list cut, in canonical order, into 'count' contiguous slices
/// of about equal total cost (a run goes to the slice holding the middle of its cost), so that
/// a map's runs stay together and each slice costs about total / count. Deterministic.
std::vector<int> assignShards(const std::vector<double>& run_costs, int count);

/// The expected cost of each run of 'runs': its map's area estimate. [Units: m^2]
std::vector<double> runCosts(const ExperimentSpec& spec, const std::vector<ExperimentRun>& runs);

/// Options of a bench.
struct BenchOptions {
  /// Worker threads; 0 = all cores. [Limit: >= 0]
  int jobs = 0;
  /// Skip runs whose run.json already exists (from an earlier, interrupted bench).
  bool resume = false;
  /// Keep every Nth trajectory sample in the run directories. [Limit: >= 1]
  int trajectory_decimation = 9;
  /// Compute the reference tour of each map x start (and the competitive ratios).
  bool reference = true;
  /// Run only this shard's runs, and write out_dir/shard.json before the first.
  std::optional<ShardSpec> shard;
  /// Called after each run finishes (from worker threads, serialised): done, total.
  std::function<void(std::size_t, std::size_t, const ExperimentRecord&)> on_progress;
};

/// What a bench measured about itself.
struct BenchStats {
  /// Most worlds held in memory at once.
  std::size_t peak_worlds = 0;
  /// Worlds loaded (each map of the runs once).
  std::size_t worlds_loaded = 0;
};

/// Runs the runs of 'spec' (of options.shard, if set; in parallel) into out_dir/runs/, then
/// writes out_dir/runs.csv and out_dir/summary.csv of them. Results are identical for any
/// number of jobs and any sharding.
std::vector<ExperimentRecord> runExperiment(const ExperimentSpec& spec, const std::string& out_dir,
                                            const BenchOptions& options,
                                            BenchStats* stats = nullptr);

}  // namespace exsim
