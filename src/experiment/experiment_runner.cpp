#include "experiment/experiment_runner.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <atomic>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>
#include <mutex>
#include <thread>
#include <tuple>

#include "experiment/run_output.h"
#include "experiment/single_run.h"
#include "grid/error.h"
#include "reference/reference_tour.h"

namespace exsim {

namespace fs = std::filesystem;

ShardSpec parseShard(const std::string& text, const std::string& what) {
  const auto slash = text.find('/');
  ShardSpec s;
  auto number = [](const std::string& t, int& v) {
    const auto [p, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
    return ec == std::errc() && p == t.data() + t.size() && !t.empty();
  };
  if (slash == std::string::npos || !number(text.substr(0, slash), s.index) ||
      !number(text.substr(slash + 1), s.count) || s.count < 1 || s.index < 0 ||
      s.index >= s.count) {
    throw InputError(what + " '" + text + "': expected I/N with 0 <= I < N (shard I of N)");
  }
  return s;
}

std::vector<int> assignShards(const std::vector<double>& costs, int count) {
  std::vector<int> shard(costs.size(), 0);
  if (count <= 1 || costs.empty()) return shard;
  double total = 0;
  for (const double c : costs) total += c;
  double before = 0;
  for (std::size_t i = 0; i < costs.size(); ++i) {
    // The slice holding the middle of the run's cost; by count when nothing costs anything.
    const double mid = total > 0
                           ? (before + 0.5 * costs[i]) / total
                           : (static_cast<double>(i) + 0.5) / static_cast<double>(costs.size());
    shard[i] = std::clamp(static_cast<int>(std::floor(mid * count)), 0, count - 1);
    before += costs[i];
  }
  return shard;
}

std::vector<double> runCosts(const ExperimentSpec& spec, const std::vector<ExperimentRun>& runs) {
  std::vector<double> area(spec.maps.size(), 0.0);
  for (std::size_t m = 0; m < spec.maps.size(); ++m) area[m] = mapAreaEstimateM2(spec.maps[m]);
  std::vector<double> costs;
  costs.reserve(runs.size());
  for (const auto& r : runs) costs.push_back(area[r.map_index]);
  return costs;
}

namespace {

// The reference tour of one map x start, computed by the first of its runs to need it.
struct ReferenceSlot {
  std::once_flag once;
  ReferenceSummary summary;
};

// DIR/reference/<map>__<start>.json: the tour of one map x start (viewpoints included), written
// atomically by the run that computed it.
std::string referenceJson(const ExperimentRun& run, const Pose2& start, const ReferenceTour& t) {
  nlohmann::ordered_json j;
  j["map"] = run.map;
  if (!run.variant.empty()) j["variant"] = run.variant;
  j["start_index"] = run.start_index;
  j["seed"] = run.seed;
  j["start"] = {{"x", start.x}, {"y", start.y}, {"theta", start.theta}};
  nlohmann::ordered_json vps = nlohmann::ordered_json::array();
  for (const Vec2& v : t.viewpoints) vps.push_back({v.x, v.y});
  j["viewpoints"] = vps;
  j["tour_length_m"] = t.tour_length_m;
  j["tour_time_s"] = t.tour_time_s;
  j["observable_area_m2"] = t.observable_area_m2;
  j["cover_solver"] = t.cover_solver;
  j["greedy_viewpoints"] = t.greedy_viewpoints;
  j["ilp_viewpoints"] = t.ilp_viewpoints ? nlohmann::ordered_json(*t.ilp_viewpoints)
                                         : nlohmann::ordered_json(nullptr);
  j["optimality_gap"] =
      t.cover_gap ? nlohmann::ordered_json(*t.cover_gap) : nlohmann::ordered_json(nullptr);
  j["tsp_solver"] = t.tsp_solver;
  j["target_block_m"] = t.target_block_m;
  return j.dump(2) + "\n";
}

// What decides a run's world (World::prepare of the map): the map settings and the cell size
// map.resolution_m: auto picks for the robot. Variants that agree on it share one world.
std::string worldKey(const SimConfig& config) {
  std::string key = std::to_string(config.autoMaxCellM());
  for (const auto& [k, v] : configEntries(config)) {
    if (k.rfind("map.", 0) == 0) key += "\n" + k + "=" + v;
  }
  return key;
}

// What decides a reference tour: everything but the settings of the online runs alone (the
// guard, the run limits, the strategies, path smoothing, the controller, the search).
std::string referenceKey(const SimConfig& config) {
  std::string key;
  for (const auto& [k, v] : configEntries(config)) {
    bool online_only = false;
    for (const char* p : {"guard.", "sim.", "strategy.", "smoothing.", "controller.", "search."})
      online_only = online_only || k.rfind(p, 0) == 0;
    if (!online_only) key += k + "=" + v + "\n";
  }
  return key;
}

// A map's world, loaded by the first run that needs it and dropped after its last run.
struct WorldSlot {
  std::mutex mutex;
  std::shared_ptr<const World> world;
  /// Runs of this map still to finish.
  std::size_t remaining = 0;
};

}  // namespace

std::vector<ExperimentRecord> runExperiment(const ExperimentSpec& spec, const std::string& out_dir,
                                            const BenchOptions& options, BenchStats* stats) {
  const std::vector<ExperimentRun> all_runs = enumerateRuns(spec);
  std::vector<ExperimentRun> runs;
  ShardManifest manifest;
  if (options.shard) {
    const std::vector<double> costs = runCosts(spec, all_runs);
    const std::vector<int> shard = assignShards(costs, options.shard->count);
    manifest.experiment_hash = experimentHash(spec);
    manifest.index = options.shard->index;
    manifest.count = options.shard->count;
    manifest.total_runs = all_runs.size();
    for (std::size_t i = 0; i < all_runs.size(); ++i) {
      manifest.total_cost += costs[i];
      if (shard[i] != options.shard->index) continue;
      manifest.cost += costs[i];
      manifest.runs.push_back(runDirName(all_runs[i]));
      runs.push_back(all_runs[i]);
    }
  } else {
    runs = all_runs;
  }
  std::error_code ec;
  fs::create_directories(fs::path(out_dir) / "runs", ec);
  if (ec) throw InputError(out_dir + ": cannot create the output directory: " + ec.message());
  if (options.shard && options.resume && fs::exists(fs::path(out_dir) / "shard.json")) {
    // Resuming into another experiment's or another slice's directory would mix their runs.
    const ShardManifest old = readShardManifest(out_dir);
    if (old.experiment_hash != manifest.experiment_hash || old.index != manifest.index ||
        old.count != manifest.count) {
      throw InputError(out_dir + "/shard.json: --resume: this directory holds shard " +
                       std::to_string(old.index) + "/" + std::to_string(old.count) +
                       " of experiment " + old.experiment_hash + ", not shard " +
                       std::to_string(manifest.index) + "/" + std::to_string(manifest.count) +
                       " of experiment " + manifest.experiment_hash);
    }
  }
  if (options.shard) writeShardManifest(out_dir, manifest);

  std::vector<ExperimentRecord> records(runs.size());
  std::vector<std::size_t> todo;
  for (std::size_t k = 0; k < runs.size(); ++k) {
    records[k].run = runs[k];
    records[k].dir = (fs::path(out_dir) / "runs" / runDirName(runs[k])).string();
    bool done = false;
    if (options.resume && fs::exists(records[k].dir + "/run.json")) {
      try {
        records[k].result = readRunResult(records[k].dir, false);
        done = true;
      } catch (const InputError&) {
        done = false;  // unreadable: run it again
      }
    }
    if (!done) todo.push_back(k);
  }

  // Variants that agree on what decides a world (a reference tour) share it: the first
  // variant of each kind stands for the others.
  const std::size_t variant_count = std::max<std::size_t>(1, spec.variants.size());
  std::vector<std::size_t> world_of(variant_count), reference_of(variant_count);
  for (std::size_t v = 0; v < variant_count; ++v) {
    world_of[v] = reference_of[v] = v;
    for (std::size_t u = 0; u < v; ++u) {
      if (world_of[v] == v && worldKey(spec.variantConfig(u)) == worldKey(spec.variantConfig(v)))
        world_of[v] = world_of[u];
      if (reference_of[v] == v &&
          referenceKey(spec.variantConfig(u)) == referenceKey(spec.variantConfig(v)))
        reference_of[v] = reference_of[u];
    }
  }
  // One reference tour per map x start x kind of variant, shared by its strategies' runs
  // (deterministic: it depends on the map, the start and the config only).
  using RefKey = std::tuple<std::size_t, int, std::size_t>;
  auto refKey = [&](const ExperimentRun& r) {
    return RefKey{r.map_index, r.start_index, reference_of[r.variant_index]};
  };
  std::map<RefKey, std::unique_ptr<ReferenceSlot>> references;
  for (const std::size_t k : todo) {
    auto& ref = references[refKey(records[k].run)];
    if (!ref) ref = std::make_unique<ReferenceSlot>();
  }
  auto slotIndex = [&](const ExperimentRun& r) {
    return r.map_index * variant_count + world_of[r.variant_index];
  };
  std::vector<WorldSlot> slots(spec.maps.size() * variant_count);
  for (const std::size_t k : todo) ++slots[slotIndex(records[k].run)].remaining;
  std::size_t alive = 0;

  std::mutex mutex;
  std::size_t finished = runs.size() - todo.size();
  std::atomic<std::size_t> next{0};
  std::exception_ptr failure;
  BenchStats measured;
  // Runs are taken in canonical order (map by map), so the maps in flight are at most one per
  // worker: a map's world is alive from its first run's start to its last run's end.
  auto acquire = [&](const ExperimentRun& run) {
    WorldSlot& slot = slots[slotIndex(run)];
    std::lock_guard<std::mutex> lock(slot.mutex);
    if (!slot.world) {
      slot.world = loadWorld(spec.maps[run.map_index], spec.variantConfig(run.variant_index));
      std::lock_guard<std::mutex> count(mutex);
      ++measured.worlds_loaded;
      measured.peak_worlds = std::max(measured.peak_worlds, ++alive);
    }
    return slot.world;
  };
  auto release = [&](const ExperimentRun& run) {
    WorldSlot& slot = slots[slotIndex(run)];
    std::lock_guard<std::mutex> lock(slot.mutex);
    if (--slot.remaining == 0 && slot.world) {
      slot.world.reset();
      std::lock_guard<std::mutex> count(mutex);
      --alive;
    }
  };
  auto worker = [&] {
    while (true) {
      const std::size_t k = next.fetch_add(1);
      if (k >= todo.size()) return;
      ExperimentRecord& rec = records[todo[k]];
      try {
        const SimConfig& config = spec.variantConfig(rec.run.variant_index);
        std::shared_ptr<const World> world = acquire(rec.run);
        const Pose2 start = startForSeed(*world, config, rec.run.seed);
        RecordOptions record;
        record.trajectory = true;
        record.trajectory_decimation = options.trajectory_decimation;
        RunResult result = runExploration(world, config, rec.run.strategy, start, record);
        ReferenceSlot& ref = *references.at(refKey(rec.run));
        if (options.reference)
          std::call_once(ref.once, [&] {
            // At the scale at which the runs end (one cell per swept block), so that the ratios
            // compare like with like.
            ReferenceOptions ro;
            ro.target_block_m = referenceBlockM(config);
            ro.threads = 1;  // the bench's workers already fill the cores
            const ReferenceTour tour = computeReferenceTour(*world, config, start, ro);
            ref.summary = {tour.tour_length_m, tour.tour_time_s, tour.viewpoints.size(),
                           tour.cover_solver};
            // Named after the first variant of its kind (the others share it).
            ExperimentRun named = rec.run;
            named.variant_index = reference_of[rec.run.variant_index];
            named.variant = spec.namedVariants() ? spec.variants[named.variant_index].name : "";
            writeFileAtomically(
                (fs::path(out_dir) / "reference" / referenceFileName(named)).string(),
                referenceJson(named, start, tour));
          });
        if (options.reference) result.reference = ref.summary;
        world.reset();
        result.seed = rec.run.seed;
        result.has_seed = true;
        writeRunDirectory(rec.dir, result, config);
        // On disk now: free them (clear() would keep their capacity, tens of kB a run), so that
        // memory stays flat over thousands of runs.
        decltype(result.trajectory)().swap(result.trajectory);
        decltype(result.timeline)().swap(result.timeline);
        decltype(result.events)().swap(result.events);
        rec.result = std::move(result);
        release(rec.run);
      } catch (...) {
        std::lock_guard<std::mutex> lock(mutex);
        if (!failure) failure = std::current_exception();
        next = todo.size();
        return;
      }
      std::lock_guard<std::mutex> lock(mutex);
      ++finished;
      if (options.on_progress) options.on_progress(finished, runs.size(), rec);
    }
  };
  int jobs = options.jobs > 0 ? options.jobs
                              : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  jobs = static_cast<int>(
      std::min<std::size_t>(static_cast<std::size_t>(jobs), std::max<std::size_t>(1, todo.size())));
  std::vector<std::thread> threads;
  for (int i = 0; i < jobs; ++i) threads.emplace_back(worker);
  for (auto& t : threads) t.join();
  if (stats) *stats = measured;
  if (failure) std::rethrow_exception(failure);

  appendOperatorRuns(spec, records);
  writeResultTables(spec, out_dir, records);
  return records;
}

}  // namespace exsim
