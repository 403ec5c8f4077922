#pragma once

#include <map>
#include <string>
#include <utility>
#include <vector>

#include "grid/parameter.h"
#include "mapping/knowledge_map.h"
#include "planning/frontier_search.h"
#include "planning/path_smoothing.h"
#include "robot/robot_config.h"
#include "sensor/scanner.h"
#include "sim/motion_guard.h"
#include "strategy/strategy.h"

namespace exsim {

/// Limits and bookkeeping of one run.
struct RunLimits {
  /// A run still exploring at this simulated time ends with status "timeout". Four hours: the
  /// paper's strategies explore a 150 x 100 m campus in 35-45 minutes, the random-frontier
  /// floor in about two hours; broken runs end "stuck" long before. [Limit: > 0] [Units: s]
  double time_limit_s = 14400.0;
  /// A run that neither learns a new cell nor moves 0.25 m for this long ends "stuck". [Limit: > 0]
  /// [Units: s]
  double stuck_time_s = 120.0;
  /// Period of the timeline samples (coverage over time). [Limit: > 0] [Units: s]
  double timeline_period_s = 1.0;
  /// After a contact the robot backs off straight by this much before it follows again. [Limit: >=
  /// 0] [Units: m]
  double contact_backoff_m = 0.15;
};

/// How a map file is turned into the simulated world.
struct MapOptions {
  /// kAutoResolution (the config's "auto", the default): the map's own resolution if it is
  /// fine enough for the robot (autoMaxCellM), else the map's cells split into k x k equal
  /// cells, k the smallest that is (see autoSimResolution). kNativeResolution (0, "native"):
  /// the map's own. A number: resampled to it (finer copies cells, coarser marks a cell
  /// occupied if any cell it covers is). [Units: m]
  double resolution_m = -1.0;
  static constexpr double kAutoResolution = -1.0;
  static constexpr double kNativeResolution = 0.0;
  /// Under auto, the simulated grid is kept below this many cells (the split k is lowered);
  /// coarser cells then still keep every rule sound (SimConfig::mapping). [Units: cells]
  std::size_t auto_max_cells = std::size_t{40} * 1000 * 1000;
  /// What unknown input pixels become: "occupied" (default) or "free".
  std::string unknown_as = "occupied";
};

/// Where to explore, what to do at the end, and when to give a goal up (SPEC 7).
struct ExplorationConfig {
  /// The exploration area: "" (everywhere), a box "x0,y0,x1,y1" or a polygon
  /// "x1,y1;x2,y2;x3,y3;..." in world metres. Frontiers outside are never goals, the run is
  /// complete when none inside is left, and coverage counts the area's cells only. In YAML
  /// also a list: [x0, y0, x1, y1] or [[x1, y1], [x2, y2], ...].
  std::string area;
  /// After the last goal, plan back to the start and stop there (timed apart).
  bool return_home = false;
  /// A goal is abandoned after this many failures to reach it in a row (a contact, the
  /// follower giving up) without coming closer in between; a goal no plan reaches is
  /// abandoned at once. [Limit: >= 1]
  int max_goal_failures = 4;
  /// A goal is abandoned when the robot has not come closer to it for this long (e.g. held
  /// by the motion guard or circling). [Limit: > 0] [Units: s]
  double goal_no_progress_s = 60.0;
  /// An abandoned goal's surroundings stay barred for this long, or until the knowledge
  /// near it changes. [Limit: > 0] [Units: s]
  double blacklist_s = 120.0;
  /// Radius of the barred disc around an abandoned goal; 0 = the robot's diameter.
  /// [Limit: >= 0] [Units: m]
  double blacklist_radius_m = 0.0;

  /// The area's polygon (a box as 4 corners); empty = no area. Throws InputError.
  std::vector<Vec2> areaPolygon() const;
};

/// Parses an exploration area ("" / "x0,y0,x1,y1" / "x1,y1;x2,y2;..."), throwing InputError
/// with 'where' and the expected forms.
std::vector<Vec2> parseArea(const std::string& text, const std::string& where);

/// Everything a run is configured by. Defaults alone give a working run (the paper's setup).
struct SimConfig {
  RobotConfig robot;
  ControllerConfig controller;
  ScannerConfig scanner;
  FrontierConfig frontier;
  FrontierSearchConfig search;
  SmoothingConfig smoothing;
  /// Extra clearance added to the robot radius for the C-space, so following errors of a
  /// few centimetres do not become contacts. [Limit: >= 0] [Units: m]
  double clearance_margin_m = 0.08;
  MotionGuardConfig guard;
  RunLimits limits;
  MapOptions map;
  ExplorationConfig exploration;
  /// strategy.<id>.<key>: each registered strategy's settings, filled with its defaults
  /// when first described (see describeParameters).
  std::map<std::string, StrategyParams> strategies;

  /// The settings of strategy 'id' (its registry defaults unless set). Throws InputError for
  /// an unknown id.
  StrategyParams strategyParams(const std::string& id) const;

  /// The knowledge-map settings that follow from this config on a grid of 'resolution_m'
  /// (0: any). The C-space radius is the robot radius plus the larger of the clearance margin
  /// and a cell's diagonal: C-space judges cells by their centres, the body touches their
  /// squares, and a body anywhere in a traversable cell must touch no known obstacle (on
  /// coarse grids the margin alone does not cover it: at 0.5 m the body reaches 0.35 m into
  /// a neighbour whose centre lies 0.5 m away). Unchanged up to margin / sqrt 2 (5.6 cm).
  MappingConfig mapping(double resolution_m = 0.0) const;
  /// Throws InputError if fields contradict each other (e.g. cruise speed above V_m / 2).
  void validate() const;
  /// The coarsest cell map.resolution_m: auto keeps: min(0.05 m, robot radius / 3). 5 cm is
  /// the resolution of the bundled real maps and campus kinds, on which every strategy
  /// completes; a small robot keeps three cells across its radius. [Units: m]
  double autoMaxCellM() const;
};

/// The simulation resolution that map.resolution_m: auto picks for a map of 'native_m' cells
/// and 'cells' cells: native_m if it is at most 'max_cell_m', else native_m / k for the
/// smallest whole k with native_m / k <= max_cell_m (each map cell becomes k x k cells, so
/// the map is copied exactly), k lowered (down to 1) while the grid would exceed 'max_cells'.
double autoSimResolution(double native_m, std::size_t cells, double max_cell_m,
                         std::size_t max_cells);

/// Every settable key of 'config', pointing into it ("robot.max_wheel_speed_mps", ...).
ParameterList describeParameters(SimConfig& config);

/// Applies one "key=value" (as given to --set); "scanner.preset" first resets the scanner to
/// that preset. Throws InputError naming the key and what was expected.
void applySetting(SimConfig& config, const std::string& key, const std::string& value,
                  const std::string& where = "");
/// Applies "key=value" strings in order.
void applySettings(SimConfig& config, const std::vector<std::string>& key_values);

/// Reads a YAML config file (nested maps: "robot: {max_wheel_speed_mps: 1.0}") into 'config';
/// unknown keys and bad values are errors naming the file, line and key.
void loadConfigFile(SimConfig& config, const std::string& path);
/// Applies every scalar in a YAML text's nested maps, keys flattened with dots. 'where' names
/// the source in errors. Keys listed in 'ignore_top' (top-level) are skipped.
void loadConfigYaml(SimConfig& config, const std::string& yaml_text, const std::string& where,
                    const std::vector<std::string>& ignore_top = {});

/// The effective configuration as flattened key/value pairs, in a stable order.
std::vector<std::pair<std::string, std::string>> configEntries(const SimConfig& config);
/// The effective configuration as YAML, readable by loadConfigFile (comments give the docs).
/// strategy.* keys are listed for 'strategy_ids' only (all registered ones if empty).
std::string configToYaml(const SimConfig& config,
                         const std::vector<std::string>& strategy_ids = {});

/// A new instance of strategy 'id' from the process's registry with the settings in 'config'.
std::unique_ptr<Strategy> makeStrategy(const std::string& id, const SimConfig& config);

}  // namespace exsim
