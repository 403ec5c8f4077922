#include <cstdio>
#include <iostream>
#include <string>
#include <vector>

#include "cli/commands.h"
#include "cli/common.h"
#include "experiment/run_output.h"
#include "experiment/single_run.h"
#include "grid/error.h"
#include "render/snapshot.h"
#include "strategy/strategy.h"

namespace exsim::cli {

void addRunCommands(CLI::App& app) {
  struct RunArgs {
    std::string map, strategy, start, config, out, snapshot;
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
  run->add_option("--out", args->out,
                  "Write run.json, trajectory.csv, timeline.csv, events.csv here");
  run->add_option("--snapshot", args->snapshot,
                  "Write a PNG of the final knowledge map, path and trajectory");
  run->callback([args, start] {
    SimConfig config = loadSimConfig(args->config, args->sets);
    // Fail on a bad id before loading the map; a manual strategy needs someone to drive.
    if (defaultStrategyRegistry().create(args->strategy)->manual())
      throw InputError("strategy '" + args->strategy +
                       "' is driven by hand: use exsim view --operator (with --input-script to "
                       "replay timed keys)");
    auto world = loadWorld(args->map, config.map);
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
    while (sim.step()) {
    }
    RunResult result = sim.result();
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
    std::cout << runResultJson(result, nullptr, 2) << std::endl;
  });

  auto cfg = std::make_shared<RunArgs>();
  CLI::App* config = app.add_subcommand(
      "config", "Print the effective configuration as YAML (defaults, a file, --set)");
  config->add_option("--config", cfg->config, "YAML config file to start from");
  config->add_option("--set", cfg->sets, "Override one setting, key=value (repeatable)");
  config->callback([cfg] { std::cout << configToYaml(loadSimConfig(cfg->config, cfg->sets)); });

  CLI::App* strategies =
      app.add_subcommand("strategies", "List the registered exploration strategies");
  strategies->callback([] {
    const auto& reg = defaultStrategyRegistry();
    for (const auto& id : reg.ids())
      std::printf("%-6s %s\n", id.c_str(), reg.description(id).c_str());
  });
}

}  // namespace exsim::cli
