#include <chrono>
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "cli/commands.h"
#include "cli/common.h"
#include "experiment/run_output.h"
#include "experiment/single_run.h"
#include "grid/error.h"
#include "grid/format_number.h"
#include "render/snapshot.h"
#include "strategy/strategy.h"

namespace exsim::cli {

namespace {

// Doors narrower than the robot: say so, so that a low coverage is not read as a failure.
void noteSmallReachableArea(const World& world, const Pose2& start, const RunMetrics& m) {
  const GridGeometry& g = world.truth.geometry();
  const Cell c = g.toCell(start.x, start.y);
  const auto component = world.cachedComponent(c);
  if (!component) return;
  const double free_m2 = static_cast<double>(component->size) * g.resolution * g.resolution;
  if (m.reachable_area_m2 < kSmallReachableShare * free_m2) {
    std::fprintf(stderr,
                 "exsim: note: the robot can see only %.0f of the %.0f m^2 free around its start "
                 "(%.0f %%: openings narrower than the robot); coverage_reachable counts that\n",
                 m.reachable_area_m2, free_m2, 100.0 * m.reachable_area_m2 / free_m2);
  }
}

// The run's JSON object with "prep_wall_s" (the world preparation's wall time, which the
// run's own wall_s leaves out) after "real_time_factor", printed with an indent of 2.
std::string withPrepWall(const std::string& run_json, double prep_wall_s) {
  const auto in = nlohmann::ordered_json::parse(run_json);
  nlohmann::ordered_json out;
  for (auto it = in.begin(); it != in.end(); ++it) {
    out[it.key()] = it.value();
    if (it.key() == "real_time_factor") out["prep_wall_s"] = prep_wall_s;
  }
  if (!out.contains("prep_wall_s")) out["prep_wall_s"] = prep_wall_s;
  return out.dump(2);
}

}  // namespace

void addRunCommands(CLI::App& app) {
  struct RunArgs {
    std::string map, strategy, start, config, out, snapshot, area;
    std::uint64_t seed = 0;
    std::vector<std::string> sets;
  };
  auto args = std::make_shared<RunArgs>();
  CLI::App* run =
      app.add_subcommand("run", "Explore a map with one strategy; prints one JSON object");
  run->add_option("--map", args->map,
                  "Bundled map name or map file (ROS .yaml, .png/.pgm, HouseExpo .json)")
      ->required();
  run->add_option("--strategy", args->strategy, "Strategy id (ssrg, srg, crs, cr, ...)")
      ->required();
  auto* seed = run->add_option(
      "--seed", args->seed, "Random start: uniform over free cells the robot fits in (default 0)");
  auto* start =
      run->add_option("--start", args->start, "Explicit start pose X,Y,THETA (m, m, rad)");
  seed->excludes(start);
  run->add_option("--config", args->config, "YAML config file (see exsim config)");
  run->add_option("--set", args->sets, "Override one setting, key=value (repeatable)");
  run->add_option("--area", args->area,
                  "Exploration area X0,Y0,X1,Y1 (m): no goal outside, coverage inside "
                  "(exploration.area)");
  run->add_option("--out", args->out,
                  "Write run.json, trajectory.csv, timeline.csv, events.csv here");
  run->add_option("--snapshot", args->snapshot,
                  "Write a PNG of the final knowledge map, path and trajectory");
  run->callback([args, start] {
    if (!args->area.empty()) args->sets.push_back("exploration.area=" + args->area);
    SimConfig config = loadSimConfig(args->config, args->sets);
    // Fail on a bad id before loading the map; a manual strategy needs someone to drive.
    if (defaultStrategyRegistry().create(args->strategy)->manual())
      throw InputError("strategy '" + args->strategy +
                       "' is driven by hand: use exsim view --operator (with --input-script to "
                       "replay timed keys)");
    // World preparation, timed apart from the run: loading (generating, resampling,
    // rasterising), the distance transform, the start, its component and reachable area.
    const auto prep_start = std::chrono::steady_clock::now();
    auto world = loadWorld(args->map, config);
    if (const double res = world->truth.geometry().resolution; res != world->native_resolution_m)
      std::cerr << "exsim: map '" << world->name
                << "': " << formatNumber(world->native_resolution_m) << " m cells simulated at "
                << formatNumber(res) << " m (map.resolution_m: "
                << (config.map.resolution_m == MapOptions::kAutoResolution
                        ? std::string("auto")
                        : formatNumber(config.map.resolution_m))
                << ")\n";
    Pose2 pose;
    const bool explicit_start = start->count() > 0;
    if (explicit_start) {
      pose = parsePose(args->start, "--start");
    } else {
      pose = startForSeed(*world, config, args->seed);
    }
    RecordOptions record;
    record.trajectory = !args->out.empty() || !args->snapshot.empty();
    Simulation sim(world, config, makeStrategy(args->strategy, config), pose, record);
    const double prep_wall_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - prep_start).count();
    // run() moves the records into the result (result() would copy them).
    RunResult result = sim.run();
    noteSmallReachableArea(*world, pose, result.metrics);
    if (!result.stuck_reason.empty())
      std::cerr << "exsim: run stuck: " << result.stuck_reason << "\n";
    if (!args->snapshot.empty()) {
      std::vector<Vec2> trail;
      for (const auto& s : result.trajectory) trail.push_back({s.pose.x, s.pose.y});
      DrawLayers layers;
      layers.truth = true;
      writePng(args->snapshot, snapshotImage(sim, layers, trail, 1600));
    }
    result.has_seed = !explicit_start;
    result.seed = args->seed;
    if (!args->out.empty()) writeRunDirectory(args->out, result, config);
    std::cout << withPrepWall(runResultJson(result, nullptr, -1), prep_wall_s) << std::endl;
  });

  auto cfg = std::make_shared<RunArgs>();
  CLI::App* config = app.add_subcommand(
      "config", "Print the effective configuration as YAML (defaults, a file, --set)");
  config->add_option("--config", cfg->config, "YAML config file to start from");
  config->add_option("--set", cfg->sets, "Override one setting, key=value (repeatable)");
  config->add_option("--strategy", cfg->strategy,
                     "List the strategy.* settings of this strategy only (default: all)");
  config->callback([cfg] {
    std::vector<std::string> ids;
    if (!cfg->strategy.empty()) {
      (void)defaultStrategyRegistry().info(cfg->strategy);  // an unknown id is an error
      ids.push_back(cfg->strategy);
    }
    std::cout << configToYaml(loadSimConfig(cfg->config, cfg->sets), ids);
  });

  auto json_out = std::make_shared<bool>(false);
  CLI::App* strategies =
      app.add_subcommand("strategies", "List the registered exploration strategies");
  strategies->add_flag("--json", *json_out, "Print them as a JSON array");
  strategies->callback([json_out] {
    const auto& reg = defaultStrategyRegistry();
    nlohmann::ordered_json all = nlohmann::ordered_json::array();
    for (const auto& id : reg.ids()) {
      const StrategyInfo& info = reg.info(id);
      nlohmann::ordered_json j;
      j["id"] = id;
      j["selector"] = info.selector;
      if (info.manual) {
        j["timing"] = nullptr;
      } else {
        j["timing"] = {{"stop_at_goal", info.timing.stop_at_goal},
                       {"replan_when_goal_explored", info.timing.replan_when_goal_explored}};
      }
      j["description"] = info.description;
      nlohmann::ordered_json params = nlohmann::ordered_json::array();
      for (const auto& p : info.params)
        params.push_back({{"key", "strategy." + id + "." + p.key},
                          {"default", p.default_value},
                          {"min", p.min},
                          {"max", p.max},
                          {"doc", p.doc}});
      j["parameters"] = params;
      all.push_back(j);
    }
    if (*json_out) {
      std::cout << all.dump(2) << std::endl;
      return;
    }
    std::printf("%-16s %-16s %-22s %s\n", "id", "selector", "timing", "description");
    for (const auto& j : all) {
      std::string timing = "-";
      if (!j["timing"].is_null()) {
        timing = std::string(j["timing"]["stop_at_goal"].get<bool>() ? "stop" : "go") + "," +
                 (j["timing"]["replan_when_goal_explored"].get<bool>() ? "replan-explored"
                                                                       : "keep-going");
      }
      std::printf("%-16s %-16s %-22s %s\n", j["id"].get<std::string>().c_str(),
                  j["selector"].get<std::string>().c_str(), timing.c_str(),
                  j["description"].get<std::string>().c_str());
      for (const auto& p : j["parameters"])
        std::printf("%-16s   %s = %s  (%s)\n", "", p["key"].get<std::string>().c_str(),
                    formatNumber(p["default"].get<double>()).c_str(),
                    p["doc"].get<std::string>().c_str());
    }
  });
}

}  // namespace exsim::cli
