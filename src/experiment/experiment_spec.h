#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "experiment/claims.h"
#include "sim/sim_config.h"

namespace exsim {

// The experiment file (SPEC 9) and the run list it expands to. A `maps:` entry is a bundled
// name or a map file, a glob of map files ({files: "maps/*.json"}) or a generated family
// ({generate: office-cluttered, seeds: [1, 50]}); every entry is expanded here, before any
// run, and every expanded map has a name (the file stem, or "KIND@SEED") that names its runs.

/// One model of the robot within an experiment (issue 17): the experiment's config with the
/// variant's settings applied. Every variant runs from the same starts, so that the variants
/// compare like with like.
struct ExperimentVariant {
  /// [A-Za-z0-9_.-], unique; empty for the one variant of a file without `variants:`.
  std::string name;
  /// The "key=value" settings as written in the file, applied after the experiment's own.
  std::vector<std::string> set;
  SimConfig config;
};

/// An experiment file (YAML): maps x random starts x variants x strategies (SPEC 9).
struct ExperimentSpec {
  /// The expanded maps, in order: bundled names, "KIND@SEED" names or map file paths.
  std::vector<std::string> maps;
  /// Random starts per map. [Limit: >= 1]
  int starts = 10;
  /// Base seed; run starts derive from (seed, map name, start index).
  std::uint64_t seed = 1;
  /// Strategy ids, in order.
  std::vector<std::string> strategies;
  /// Robot, scanner, strategy and sim settings shared by every run (before a variant's).
  SimConfig config;
  /// The variants, in file order; one unnamed variant (config) when the file has none.
  std::vector<ExperimentVariant> variants;
  /// Claims of the file's `claims:`, tested by exsim report after the paper's findings.
  std::vector<Claim> claims;
  /// Run directories of recorded operator runs to include (shown beside the strategies).
  std::vector<std::string> operator_runs;
  /// Where the file was read from (for messages and relative paths).
  std::string path;

  /// True when the file declares `variants:` (runs, tables and figures then name them).
  bool namedVariants() const { return !variants.empty() && !variants.front().name.empty(); }
  /// The config of variant 'index' (the shared config when there are none).
  const SimConfig& variantConfig(std::size_t index) const {
    return index < variants.size() ? variants[index].config : config;
  }
};

/// Reads and checks an experiment file and expands its map collections: unknown maps or
/// strategies, globs matching nothing, unknown entry kinds, bad seed ranges, two maps of one
/// name, zero starts and bad types are InputErrors naming the file, line and key, raised
/// before any run starts.
ExperimentSpec loadExperiment(const std::string& path);

/// The name of an expanded map: the file stem of a path, else the name itself.
std::string experimentMapName(const std::string& map);

/// A hash of everything that decides the runs and their results (map names, starts, seed,
/// strategies, the effective config, operator runs): 16 hex digits. Shards of one experiment
/// carry the same hash, whichever copy of the file they were started from.
std::string experimentHash(const ExperimentSpec& spec);

/// The text to save as DIR/experiment.yaml for the experiment file 'file_text' (loaded as
/// 'spec'): the file as it is, or, when it names map collections, maps or operator runs by
/// relative path, the same YAML with the maps listed as expanded and paths made absolute, so
/// that the copy loads from its new place to the same runs.
std::string experimentFileCopy(const ExperimentSpec& spec, const std::string& file_text);

/// One run of an experiment.
struct ExperimentRun {
  std::size_t index = 0;
  std::size_t map_index = 0;
  std::string map;
  std::string strategy;
  /// The variant (ExperimentSpec::variants) and its name ("" without variants).
  std::size_t variant_index = 0;
  std::string variant;
  int start_index = 0;
  /// Seed the start was drawn from (shared by every strategy of this map and start index).
  std::uint64_t seed = 0;
};

/// The runs in canonical order: map, then start, then variant, then strategy.
std::vector<ExperimentRun> enumerateRuns(const ExperimentSpec& spec);

/// The run's directory name under out_dir/runs/: "<map name>__<strategy>__<start, 3 digits>",
/// with a named variant "<map name>__<variant>__<strategy>__<start>".
std::string runDirName(const ExperimentRun& run);

/// The file of the run's reference tour under out_dir/reference/ (exsim bench):
/// "<map name>[__<variant>]__<start, 3 digits>.json".
std::string referenceFileName(const ExperimentRun& run);

/// The seed of start 'start_index' on the map named 'map' (splitmix64 of the base seed and
/// both).
std::uint64_t startSeed(std::uint64_t base_seed, const std::string& map, int start_index);

/// The area of a map's grid, from its header alone (generated size, ROS image header,
/// HouseExpo bounding box), without loading its cells: the expected cost of a run on it.
/// Throws InputError for a file that cannot be read. [Units: m^2]
double mapAreaEstimateM2(const std::string& map);

}  // namespace exsim
