#pragma once

#include <functional>
#include <ostream>
#include <string>

#include "sim/run_result.h"
#include "sim/sim_config.h"

namespace exsim {

/// Writes 'content' to 'path' atomically: a temporary file beside it, flushed, then renamed,
/// so a killed process never leaves a half-written file that looks whole. Throws InputError.
void writeFileAtomically(const std::string& path, const std::string& content);
/// The same with the content streamed by 'write' (no copy of it in memory).
void writeFileAtomically(const std::string& path, const std::function<void(std::ostream&)>& write);

/// The run's summary as one JSON object (the `exsim run` stdout contract); with 'config' the
/// effective configuration is added under "config". 'indent' < 0 gives one line.
std::string runResultJson(const RunResult& result, const SimConfig* config = nullptr,
                          int indent = 2);

/// Writes run.json, trajectory.csv, timeline.csv and events.csv into 'dir' (created), each
/// atomically; run.json last, so its presence marks a complete run directory.
void writeRunDirectory(const std::string& dir, const RunResult& result, const SimConfig& config);

/// Reads back run.json of a run directory: map, strategy, start, seed and the config, so the
/// run can be replayed exactly (e.g. to render a video). Throws InputError.
struct RunSpec {
  std::string map;
  std::string strategy;
  Pose2 start;
  std::uint64_t seed = 0;
  bool has_seed = false;
  SimConfig config;
};
RunSpec readRunSpec(const std::string& run_dir);

/// Reads a run directory's run.json back into a RunResult (metrics, status, start) and, with
/// 'with_series', its timeline.csv and trajectory.csv. Throws InputError.
RunResult readRunResult(const std::string& run_dir, bool with_series = true);

}  // namespace exsim
