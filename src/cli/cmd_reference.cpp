#include <chrono>
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "cli/commands.h"
#include "cli/common.h"
#include "experiment/single_run.h"
#include "grid/error.h"
#include "reference/reference_tour.h"
#include "render/cairo_draw.h"

namespace exsim::cli {

namespace {

// The map (reachable observable cells tinted), the driven tour, its viewpoints, the start.
void drawReference(const std::string& path, const World& world, const ReachableObservable& ro,
                   const ReferenceTour& tour) {
  const GridGeometry& g = world.truth.geometry();
  const double w_m = g.width * g.resolution, h_m = g.height * g.resolution;
  const int side = 1600;
  const int wpx = w_m >= h_m ? side : std::max(16, static_cast<int>(side * w_m / h_m));
  const int hpx = w_m >= h_m ? std::max(16, static_cast<int>(side * h_m / w_m)) : side;
  CairoDraw draw(wpx, hpx, {g.origin_x, g.origin_y, g.origin_x + w_m, g.origin_y + h_m});
  draw.clear({255, 255, 255, 255});
  std::vector<DebugColor> px(world.truth.size());
  for (std::size_t i = 0; i < px.size(); ++i) {
    if (world.truth[i] == CellState::Occupied) {
      px[i] = {0, 0, 0, 255};
    } else if (ro.reachable[i]) {
      px[i] = {205, 235, 205, 255};  // R: where the robot can be
    } else if (ro.observable[i]) {
      px[i] = {235, 250, 235, 255};  // seen from R
    } else {
      px[i] = {170, 170, 170, 255};  // free but never seen
    }
  }
  draw.raster(g, px, 1);
  draw.polyline(tour.path, {30, 90, 230, 255}, 2.0f);
  draw.points(tour.viewpoints, {220, 0, 0, 255}, 12.0f);
  draw.circle({tour.start.x, tour.start.y}, 0.35, {0, 160, 0, 255}, true);
  char line[160];
  std::snprintf(line, sizeof line, "reference tour: %zu viewpoints, %.1f m, %.0f s (%s)",
                tour.viewpoints.size(), tour.tour_length_m, tour.tour_time_s,
                tour.cover_solver.c_str());
  draw.overlayText({line}, 16.0);
  writePng(path, draw.image());
}

}  // namespace

void addReferenceCommands(CLI::App& app) {
  struct Args {
    std::string map, start, config, out;
    std::uint64_t seed = 0;
    std::vector<std::string> sets;
    bool json = false;
    bool every_cell = false;
  };
  auto args = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand(
      "reference",
      "Offline reference tour with the whole map known: viewpoints that see every reachable "
      "observable cell, in a short order (an upper bound of the optimal exploration)");
  cmd->add_option("--map", args->map,
                  "Bundled map name or map file (ROS .yaml, .png/.pgm, HouseExpo .json)")
      ->required();
  auto* seed =
      cmd->add_option("--seed", args->seed, "Start drawn as exsim run --seed draws it (default 0)");
  auto* start =
      cmd->add_option("--start", args->start, "Explicit start pose X,Y,THETA (m, m, rad)");
  seed->excludes(start);
  cmd->add_option("--config", args->config, "YAML config file (see exsim config)");
  cmd->add_option("--set", args->sets, "Override one setting, key=value (repeatable)");
  cmd->add_flag("--json", args->json, "Print the result as one JSON object");
  cmd->add_flag("--every-cell", args->every_cell,
                "See every reachable observable cell, not one cell per swept block (the scale "
                "at which exploration ends; the default, and what exsim bench uses)");
  cmd->add_option("--out", args->out, "Write a PNG of the viewpoints and the tour");
  cmd->callback([args, start] {
    const SimConfig config = loadSimConfig(args->config, args->sets);
    const auto t0 = std::chrono::steady_clock::now();
    auto world = loadWorld(args->map, config);  // as exsim run: auto with the robot's bound
    const double load_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const bool explicit_start = start->count() > 0;
    const Pose2 pose = explicit_start ? parsePose(args->start, "--start")
                                      : startForSeed(*world, config, args->seed);
    ReferenceOptions options;
    options.target_block_m = args->every_cell ? 0.0 : referenceBlockM(config);
    const ReferenceTour tour = computeReferenceTour(*world, config, pose, options);
    const GridGeometry& g = world->truth.geometry();
    const auto ro = world->cachedReachable(
        g.toCell(pose.x, pose.y), config.mapping().robot_radius_m, config.scanner.max_range_m);
    if (!args->out.empty()) drawReference(args->out, *world, *ro, tour);
    nlohmann::ordered_json j;
    j["map"] = world->name;
    j["seed"] =
        explicit_start ? nlohmann::ordered_json(nullptr) : nlohmann::ordered_json(args->seed);
    j["start"] = {{"x", pose.x}, {"y", pose.y}, {"theta", pose.theta}};
    nlohmann::ordered_json vps = nlohmann::ordered_json::array();
    for (const Vec2& v : tour.viewpoints) vps.push_back({v.x, v.y});
    j["viewpoints"] = vps;
    j["viewpoint_count"] = tour.viewpoints.size();
    j["tour_length_m"] = tour.tour_length_m;
    j["tour_time_s"] = tour.tour_time_s;
    j["observable_area_m2"] = tour.observable_area_m2;
    j["reachable_area_m2"] = ro->observable_area_m2;
    j["cover_solver"] = tour.cover_solver;
    j["greedy_viewpoints"] = tour.greedy_viewpoints;
    j["ilp_viewpoints"] = tour.ilp_viewpoints ? nlohmann::ordered_json(*tour.ilp_viewpoints)
                                              : nlohmann::ordered_json(nullptr);
    j["ilp_lower_bound"] = tour.ilp_lower_bound ? nlohmann::ordered_json(*tour.ilp_lower_bound)
                                                : nlohmann::ordered_json(nullptr);
    j["optimality_gap"] =
        tour.cover_gap ? nlohmann::ordered_json(*tour.cover_gap) : nlohmann::ordered_json(nullptr);
    j["tsp_solver"] = tour.tsp_solver;
    j["candidates"] = tour.candidates;
    j["targets"] = tour.targets;
    j["target_stride"] = tour.target_stride;
    j["target_block_m"] = tour.target_block_m;
    j["work_resolution_m"] = tour.work_resolution_m;
    j["unseen_targets"] = tour.unseen_targets;
    j["load_wall_s"] = load_s;
    j["wall_s"] = tour.wall_s;
    if (args->json) {
      std::cout << j.dump(2) << std::endl;
      return;
    }
    std::printf("map %s, start (%.3f, %.3f, %.3f)\n", world->name.c_str(), pose.x, pose.y,
                pose.theta);
    std::printf("viewpoints %zu (greedy %zu", tour.viewpoints.size(), tour.greedy_viewpoints);
    if (tour.ilp_viewpoints) std::printf(", ILP %zu", *tour.ilp_viewpoints);
    std::printf("), cover: %s", tour.cover_solver.c_str());
    if (tour.cover_gap) std::printf(", gap %.1f %%", 100.0 * *tour.cover_gap);
    std::printf("\ntour %.2f m, %.1f s (cruise speed + one scan per viewpoint), TSP: %s\n",
                tour.tour_length_m, tour.tour_time_s, tour.tsp_solver.c_str());
    std::printf(
        "observable area %.2f m^2 (work grid %.3f m, %zu targets, stride %d, %zu "
        "candidates)\n",
        tour.observable_area_m2, tour.work_resolution_m, tour.targets, tour.target_stride,
        tour.candidates);
    std::printf("wall time %.2f s (map %.2f s)\n", tour.wall_s, load_s);
  });
}

}  // namespace exsim::cli
