#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli/commands.h"
#include "cli/common.h"
#include "grid/error.h"
#include "grid/map_io.h"
#include "mapping/knowledge_map.h"
#include "planning/frontier_planner.h"
#include "render/image.h"
#include "render/plan_drawing.h"
#include "sensor/scanner.h"
#include "sim/sim_config.h"

namespace exsim::cli {

namespace {

struct PlanArgs {
  std::string map;
  std::string pose;
  int revolutions = 1;
  std::string scanner = "vz400";
  double resolution_m = 0.0;
  double image_resolution_m = 0.0;
  double robot_radius_m = 0.0;  // 0 = robot.radius_m of the config
  std::string config;
  std::vector<std::string> sets;
  bool known_free_only = false;
  std::string out;
  int max_side = 1600;
  bool json = false;
};

void plan(const PlanArgs& a) {
  const Pose2 pose = parsePose(a.pose, "--pose");
  const ScannerConfig sc = scannerPreset(a.scanner);
  MapLoadOptions opt;
  opt.resolution_m = a.resolution_m;
  opt.image_resolution_m = a.image_resolution_m;
  const LoadedMap lm = loadMapAtPose(a.map, opt, pose);
  const TruthMap& truth = lm.truth;
  const GridGeometry& g = truth.geometry();

  // The C-space of a run: robot radius plus the clearance margin, from the same config.
  SimConfig config = loadSimConfig(a.config, a.sets);
  if (a.robot_radius_m > 0.0) config.robot.radius_m = a.robot_radius_m;
  MappingConfig mc = config.mapping(g.resolution);
  KnowledgeMap km(g, mc);
  const RotatingScanner scanner(sc);
  // The robot stands still, so beam k leaves at heading + beamAngle(k).
  const std::int64_t total =
      static_cast<std::int64_t>(a.revolutions) * scanner.beamsPerRevolution();
  for (std::int64_t k = 0; k < total; ++k) {
    if (scanner.fires(k))
      km.scanBeam(truth, {pose.x, pose.y}, pose.theta + scanner.beamAngle(k), sc);
  }

  FrontierSearchConfig fc = config.search;
  fc.cross_thin_unknown = !a.known_free_only;
  // The paper's breadth-first filling as it is (Fig. 2), not the simulation's bounded search.
  fc.bounded_search = false;
  SmoothingConfig smoothing = config.smoothing;
  DijkstraWorkspace ws;
  const auto t0 = std::chrono::steady_clock::now();
  const FrontierPlan p = planClosestFrontier(km, g.toCell(pose.x, pose.y), ws, fc, smoothing);
  const double plan_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  const FrontierSearchResult& r = p.search;

  PlanDrawingOptions dopt;
  dopt.max_side = a.max_side;
  dopt.cross_thin_unknown = fc.cross_thin_unknown;
  const RgbImage img = drawPlanView(km, ws, r, &p.smoothed, pose, dopt);
  writePng(a.out, img);

  const double grid_len_m = gridPathLengthCells(r.path) * g.resolution;
  if (a.json) {
    nlohmann::json j;
    j["map"] = lm.name;
    j["pose"] = {{"x", pose.x}, {"y", pose.y}, {"theta", pose.theta}};
    j["status"] = frontierSearchStatusName(r.status);
    j["cells_settled"] = r.cells_settled;
    j["cells_queued"] = r.cells_queued;
    j["start_relocated"] = r.start_relocated;
    j["plan_wall_ms"] = plan_ms;
    if (r.found) {
      const Vec2 gc = g.cellCenter(r.goal), fcell = g.cellCenter(r.frontier);
      j["goal"] = {{"x", gc.x}, {"y", gc.y}, {"cell_x", r.goal.x}, {"cell_y", r.goal.y}};
      j["goal_x"] = gc.x;
      j["goal_y"] = gc.y;
      j["frontier_x"] = fcell.x;
      j["frontier_y"] = fcell.y;
      j["distance_m"] = r.distance_m;
      j["grid_path_length_m"] = grid_len_m;
      j["grid_path_cells"] = r.path.size();
      j["path_length_m"] = p.smoothed.path.length();
      j["max_curvature"] = p.smoothed.path.maxCurvature();
      j["arcs"] = p.smoothed.arcs;
      j["sharp_corners"] = p.smoothed.sharp_corners;
      const Vec2 s = g.cellCenter(r.start);
      j["start"] = {{"x", s.x}, {"y", s.y}};
    } else {
      j["goal"] = nullptr;
    }
    j["image"] = {{"path", a.out}, {"width", img.width()}, {"height", img.height()}};
    std::cout << j.dump(2) << "\n";
  } else if (r.found) {
    const Vec2 gc = g.cellCenter(r.goal);
    std::cout << lm.name << ": closest valid frontier goal (" << fixed3(gc.x) << ", "
              << fixed3(gc.y) << "), " << fixed3(r.distance_m) << " m by grid (" << r.path.size()
              << " cells), reference path " << fixed3(p.smoothed.path.length()) << " m with "
              << p.smoothed.arcs << " arcs and " << p.smoothed.sharp_corners << " sharp corners; "
              << r.cells_settled << " cells settled, " << r.cells_queued << " queued"
              << (r.start_relocated ? ", start relocated" : "") << " -> " << a.out << "\n";
  } else {
    std::cout << lm.name << ": no reachable valid frontier (" << frontierSearchStatusName(r.status)
              << "); " << r.cells_settled << " cells settled -> " << a.out << "\n";
  }
}

}  // namespace

void addPlanCommands(CLI::App& app) {
  auto a = std::make_shared<PlanArgs>();
  auto* sc = app.add_subcommand(
      "plan",
      "Scan from a standing robot, find the closest valid frontier (BFFPQ) and the "
      "reference path to it, and draw the search (the paper's Fig. 2)");
  sc->add_option("--map", a->map, "Bundled map name (see 'exsim maps') or map file path")
      ->required();
  sc->add_option("--pose", a->pose, "Robot pose X,Y,THETA in metres, metres, radians (world frame)")
      ->required()
      ->allow_extra_args(false);
  sc->add_option("--revolutions", a->revolutions, "Scanner revolutions before planning (default 1)")
      ->check(CLI::Range(1, 1000));
  sc->add_option("--scanner", a->scanner, "Scanner preset (default vz400)")
      ->check(CLI::IsMember(scannerPresetNames()));
  sc->add_option("--resolution", a->resolution_m,
                 "Resample the map to this cell size in metres (default: the map's own)")
      ->check(CLI::NonNegativeNumber);
  sc->add_option("--image-resolution", a->image_resolution_m,
                 "Metres per pixel of a plain .png/.pgm map image (required for those)")
      ->check(CLI::NonNegativeNumber);
  sc->add_option("--config", a->config, "YAML config file (robot, planner margin, frontier rule)");
  sc->add_option("--set", a->sets, "Override one setting, key=value (repeatable)");
  sc->add_option("--robot-radius", a->robot_radius_m,
                 "Robot disc radius in metres (default: robot.radius_m, 0.35; the C-space adds "
                 "planner.clearance_margin_m as in runs)")
      ->check(CLI::PositiveNumber);
  sc->add_flag("--known-free-only", a->known_free_only,
               "Plan over known free cells only (do not cross thin unknown slivers between beams)");
  sc->add_option("--out", a->out, "Output PNG file")->required();
  sc->add_option("--max-side", a->max_side, "Largest image side in pixels (default 1600)")
      ->check(CLI::Range(16, 20000));
  sc->add_flag(
      "--json", a->json,
      "Print one JSON object: goal_x, goal_y, path_length_m, grid_path_length_m, cells_settled, "
      "max_curvature, ... ('goal': null when no valid frontier is reachable)");
  sc->callback([a] { plan(*a); });
}

}  // namespace exsim::cli
