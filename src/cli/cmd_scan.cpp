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
#include "mapping/frontier_regions.h"
#include "mapping/knowledge_map.h"
#include "render/image.h"
#include "render/map_drawing.h"
#include "sensor/scanner.h"
#include "sim/sim_config.h"

namespace exsim::cli {

namespace {

struct ScanArgs {
  std::string map;
  std::string pose;
  int revolutions = 1;
  std::string scanner = "vz400";
  double resolution_m = 0.0;
  double image_resolution_m = 0.0;
  double robot_radius_m = 0.0;  // 0 = robot.radius_m of the config
  std::string config;
  std::vector<std::string> sets;
  std::string out;
  int max_side = 1600;
  bool json = false;
};

void scan(const ScanArgs& a) {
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
  KnowledgeOverlay overlay;
  overlay.robot = pose;
  overlay.robot_radius_m = config.robot.radius_m;
  // The robot stands still, so beam k leaves at heading + beamAngle(k).
  const std::int64_t total =
      static_cast<std::int64_t>(a.revolutions) * scanner.beamsPerRevolution();
  std::size_t fired = 0;
  for (std::int64_t k = 0; k < total; ++k) {
    if (!scanner.fires(k)) continue;
    const BeamResult r =
        km.scanBeam(truth, {pose.x, pose.y}, pose.theta + scanner.beamAngle(k), sc);
    overlay.beam_ends.push_back(r.end);
    ++fired;
  }
  const std::vector<FrontierRegion> regions = validFrontierRegions(km);
  std::size_t valid_cells = 0;
  for (const auto& r : regions) valid_cells += r.cells.size();
  KnowledgeViewOptions vo;
  vo.max_side = a.max_side;
  ViewFrame frame;
  const RgbImage img = drawKnowledgeView(km, regions, overlay, vo, &frame);
  writePng(a.out, img);

  if (a.json) {
    nlohmann::json j;
    j["map"] = lm.name;
    j["pose"] = {{"x", pose.x}, {"y", pose.y}, {"theta", pose.theta}};
    j["scanner"] = sc.preset;
    j["revolutions"] = a.revolutions;
    j["beams"] = fired;
    j["resolution_m"] = g.resolution;
    j["free_cells"] = km.freeCount();
    j["occupied_cells"] = km.occupiedCount();
    j["frontier_cells"] = km.frontierCount();
    j["valid_frontier_cells"] = valid_cells;
    j["explored_area_m2"] = static_cast<double>(km.freeCount()) * g.resolution * g.resolution;
    nlohmann::json list = nlohmann::json::array();
    for (const auto& r : regions) {
      list.push_back(
          {{"cells", r.cells.size()}, {"centroid_x", r.centroid_x}, {"centroid_y", r.centroid_y}});
    }
    j["valid_frontiers"] = list;
    j["image"] = {{"path", a.out},
                  {"width", img.width()},
                  {"height", img.height()},
                  {"cells_per_pixel", frame.cells_per_pixel}};
    std::cout << j.dump(2) << "\n";
  } else {
    std::cout << lm.name << ": " << fired << " beams (" << a.revolutions << " revolution"
              << (a.revolutions == 1 ? "" : "s") << ", " << sc.preset << ") from ("
              << fixed3(pose.x) << ", " << fixed3(pose.y) << ", " << fixed3(pose.theta)
              << "): " << km.freeCount() << " free, " << km.occupiedCount() << " occupied, "
              << km.frontierCount() << " frontier cells, " << regions.size()
              << " valid frontier region" << (regions.size() == 1 ? "" : "s") << " (" << valid_cells
              << " cells) -> " << a.out << " (" << img.width() << " x " << img.height() << " px)\n";
    for (const auto& r : regions) {
      std::cout << "  valid frontier: " << r.cells.size() << " cells at (" << fixed3(r.centroid_x)
                << ", " << fixed3(r.centroid_y) << ")\n";
    }
  }
}

}  // namespace

void addScanCommands(CLI::App& app) {
  auto a = std::make_shared<ScanArgs>();
  auto* sc = app.add_subcommand(
      "scan",
      "Place a standing robot on a map, fire K scanner revolutions and draw what it knows "
      "(the paper's Fig. 3): free, occupied, frontier and valid frontier cells");
  sc->add_option("--map", a->map, "Bundled map name (see 'exsim maps') or map file path")
      ->required();
  sc->add_option("--pose", a->pose, "Robot pose X,Y,THETA in metres, metres, radians (world frame)")
      ->required()
      ->allow_extra_args(false);
  sc->add_option("--revolutions", a->revolutions, "Scanner revolutions to fire (default 1)")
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
  sc->add_option("--out", a->out, "Output PNG file")->required();
  sc->add_option("--max-side", a->max_side, "Largest image side in pixels (default 1600)")
      ->check(CLI::Range(16, 20000));
  sc->add_flag("--json", a->json, "Print one JSON object with the counts and the valid frontiers");
  sc->callback([a] { scan(*a); });
}

}  // namespace exsim::cli
