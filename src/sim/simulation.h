#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <random>
#include <vector>

#include "mapping/knowledge_map.h"
#include "planning/frontier_search.h"
#include "planning/information_gain.h"
#include "planning/path_distance_field.h"
#include "planning/reference_path.h"
#include "robot/diff_drive.h"
#include "robot/path_follower.h"
#include "sensor/scanner.h"
#include "sim/run_result.h"
#include "sim/sim_config.h"
#include "sim/world.h"
#include "strategy/strategy.h"

namespace exsim {

/// What to record while running (memory grows with these).
struct RecordOptions {
  /// Record every tick's pose and wheel speeds (trajectory.csv).
  bool trajectory = true;
  /// Keep every Nth trajectory sample only. [Limit: >= 1]
  int trajectory_decimation = 1;
};

/// One exploration run: a world, a strategy, a robot with a rotating scanner.
///
/// Each tick (one beam period) runs, in this order:
///   1. the scanner fires one beam; the knowledge map, frontiers and C-space update;
///   2. the strategy decides (continue, replan, stop and scan) from this tick's events;
///   3. the controller commands the wheels (zero while stopped);
///   4. the robot moves (exact arcs) and is checked against the truth: a contact stops it.
/// There is no wall clock inside: the same inputs give the same run.
class Simulation {
 public:
  Simulation(std::shared_ptr<const World> world, const SimConfig& config,
             std::unique_ptr<Strategy> strategy, Pose2 start, RecordOptions record = {});

  /// Advances one tick; returns false once the run has ended.
  bool step();
  /// Steps until the run ends; returns the result (trajectory and events moved out).
  RunResult run();
  /// The result so far (copies the records).
  RunResult result() const;

  RunStatus status() const { return status_; }
  double time() const { return time_s_; }
  Pose2 pose() const { return pose_; }
  RobotMode mode() const { return mode_; }
  const World& world() const { return *world_; }
  const SimConfig& config() const { return config_; }
  const KnowledgeMap& knowledge() const { return knowledge_; }
  const RunMetrics& metrics() const { return metrics_; }
  /// Known free share of the reachable observable area now (metrics().reachable_area_m2 is
  /// its area), kept up to date with every beam.
  double coverageReachable() const;
  /// coverage_reachable at the robot's scale (RunMetrics::swept_coverage_reachable).
  double sweptCoverageReachable() const;
  /// The path being followed (empty when none).
  const ReferencePath& path() const { return path_; }
  /// The grid path of the last plan.
  const std::vector<Cell>& gridPath() const { return grid_path_; }
  /// The last closest-frontier search's workspace, with its distance field (paper Fig. 2).
  const DijkstraWorkspace& lastSearch() const { return search_; }
  /// The last closest-frontier search's result.
  const FrontierSearchResult& lastPlan() const { return last_plan_; }
  /// The goal, if any.
  std::optional<Cell> goal() const { return has_goal_ ? std::optional<Cell>(goal_) : std::nullopt; }
  /// The frontier cell the goal aims at, if any: the planned one, moved to the nearest valid
  /// cell of its region once explored, for strategies that watch it.
  std::optional<Cell> goalFrontier() const {
    return has_goal_ ? std::optional<Cell>(goal_frontier_) : std::nullopt;
  }
  /// Where the beam fired this tick ended (its hit, or its range), if one was fired.
  std::optional<Vec2> lastBeamEnd() const {
    return beam_fired_ ? std::optional<Vec2>(beam_end_) : std::nullopt;
  }
  /// True while a stationary full scan is under way.
  bool scanning() const { return scan_beams_left_ > 0; }
  /// True while driving back to the start after the last goal (exploration.return_home).
  bool returningHome() const { return returning_; }
  /// One byte per cell, 1 where a frontier cell may be a goal (inside the exploration area,
  /// not blacklisted); empty when every cell may.
  const std::vector<std::uint8_t>& goalAllowed() const { return goal_allowed_; }
  /// One byte per cell, 1 inside the exploration area; empty without an area.
  const std::vector<std::uint8_t>& inArea() const { return in_area_; }
  const Strategy& strategy() const { return *strategy_; }

  /// For manual strategies: the operator's command, held until changed; forward speed
  /// [m/s] and turn rate [rad/s], scaled into the wheel bounds.
  void setManualCommand(double forward_mps, double turn_rate_rps);
  /// For manual strategies: the operator declares the exploration finished.
  void finishManual();
  /// For manual strategies: true once the run ended by itself because no valid frontier was
  /// reachable from the robot (see checkManualFrontiersLeft in simulation.cpp).
  bool noFrontierLeft() const { return no_frontier_left_; }
  /// Known free cells of the start's component (inside the exploration area, if any) over
  /// its size: the run's coverage so far, kept up to date with every beam.
  double coverage() const;
  /// The same over the cells of the blocks some beam has swept (see RunMetrics).
  double sweptCoverage() const;

 private:
  // Everything of the result but the recorded series.
  RunResult summary() const;
  void plan(ReplanReason reason);
  // Follows 'r' (a found plan): sets the goal, the reference path and the cells to watch.
  void adopt(const FrontierSearchResult& r, Cell frontier, ReplanReason reason);
  // The cell plans start from: the robot's, or the nearest traversable one.
  Cell planStart() const;
  // Gives up the current goal attempt: bars the cells around 'target' for a while.
  void abandon(Cell target, const std::string& why);
  // Drops blacklist entries whose time is up or whose surroundings the scanner has changed,
  // and rebuilds goal_allowed_ when the list changed.
  void refreshBlacklist();
  void rebuildGoalAllowed();
  std::size_t knownInDisc(Cell c, int radius_cells) const;
  // Goal attempts: progress towards the target, failures in a row.
  void trackGoalProgress();
  // exploration.return_home: plans back to the start; false if no path is found.
  bool planHome(ReplanReason reason);
  void finishReturn();
  void startScan(bool is_stop);
  bool pathBlocked();
  // True once the goal's frontier region is explored (planning.goal_region_m); otherwise the
  // goal frontier moves to the nearest valid frontier cell of the region.
  bool goalFrontierExplored();
  // The motion guard on the move to 'next' (see motion_guard.h): Clear, or why to hold.
  GuardVerdict guardHolds(const Pose2& next);
  void recordTimeline();
  void end(RunStatus status);
  // Manual runs end by themselves once no valid frontier is reachable for a while.
  void checkManualFrontiersLeft();
  // Records the first time coverage_reachable (and its swept form) passes each of
  // kCoverageLevels.
  void updateCoverageLevels();
  // Why the run is stuck, in one line, from what holds it now (see stuck_reason).
  std::string diagnoseStuck();
  std::string stuck_reason_;
  // Running total of sweptCoverage(): blocks of KnowledgeMap::sweptBlocks() counted so far.
  mutable std::size_t swept_blocks_seen_ = 0;
  mutable std::size_t swept_free_cells_ = 0;
  mutable std::size_t swept_observable_cells_ = 0;

  std::shared_ptr<const World> world_;
  SimConfig config_;
  std::unique_ptr<Strategy> strategy_;
  RecordOptions record_;
  RotatingScanner scanner_;
  KnowledgeMap knowledge_;
  DijkstraWorkspace search_;
  FrontierSearchResult last_plan_;
  // A valid frontier cell seen last time, tried first by anyValidFrontier().
  std::uint32_t valid_frontier_hint_ = 0xFFFFFFFFu;
  PathFollower follower_;

  RunStatus status_ = RunStatus::Running;
  Pose2 start_;
  Pose2 pose_;
  double time_s_ = 0.0;
  double dt_ = 0.0;
  std::int64_t beam_index_ = 0;
  std::int64_t tick_ = 0;
  // This tick's beam: the cells it made free, whether it was fired, where it ended.
  std::vector<std::uint32_t> newly_free_;
  bool beam_fired_ = false;
  Vec2 beam_end_{};
  RobotMode mode_ = RobotMode::Stopped;
  WheelSpeeds wheels_{};

  int scan_beams_left_ = 0;
  bool initial_scan_ = true;
  bool has_goal_ = false;
  Cell goal_{};
  Cell goal_frontier_{};
  ReferencePath path_;
  std::vector<Cell> grid_path_;
  std::uint64_t checked_blocked_version_ = 0;
  // The cells under the reference path, sampled at the grid resolution once per plan, with the
  // abscissa where each is first met (pathBlocked checks those still ahead).
  struct PathCell {
    std::uint32_t index;
    double s;
  };
  std::vector<PathCell> path_cells_;

  // Events carried to the next decision.
  bool contact_event_ = false;
  bool in_contact_ = false;
  // True after a full stationary revolution, until the robot moves.
  bool scanned_here_ = false;
  double backup_left_m_ = 0.0;
  bool goal_reached_event_ = false;
  bool follow_failed_event_ = false;
  bool scan_finished_event_ = false;
  // Motion guard: holding the robot since 'hold_since_s_'; a hold on a known obstacle asks
  // for a new path.
  bool holding_ = false;
  double hold_since_s_ = 0.0;
  bool guard_blocked_event_ = false;
  bool held_near_goal_event_ = false;
  // Held by a known obstacle: the next path starts with a turn on the spot towards it.
  bool turn_first_ = false;
  double held_before_goal_m_ = 0.0;
  // The body's cells at the current pose and at the next one (each computed once per pose).
  DiscCells body_now_, body_next_;
  const DiscCells& bodyNow();
  const DiscCells& bodyNext(const Pose2& next);
  // The cells the last held motion would newly cover, from body centre held_from_ to
  // held_to_: while held, the same motion is tested again each tick (against a map that has
  // changed), so its cells are listed once.
  std::vector<RowRun> held_runs_;
  Vec2 held_from_{}, held_to_{};
  bool held_runs_valid_ = false;
  // After a released hold the body may go this much further into unseen space.
  double released_left_m_ = 0.0;

  // Manual driving.
  double manual_forward_ = 0.0;
  double manual_turn_ = 0.0;
  bool manual_finish_ = false;
  double manual_next_check_s_ = 0.0;
  int manual_frontier_misses_ = 0;
  bool no_frontier_left_ = false;

  // Stuck detection: last time something was learnt or the robot moved away from an anchor.
  double last_progress_s_ = 0.0;
  Vec2 progress_anchor_{};
  int last_fallbacks_ = 0;
  double next_timeline_s_ = 0.0;

  // The start's free component (the world's).
  std::shared_ptr<const FreeComponent> start_component_;
  std::size_t start_component_size_ = 0;
  std::size_t known_free_in_component_ = 0;
  // The cells of the start's component (inside the area, if any): the world's mask, or
  // own_component_ with an area.
  const BitMask* in_start_component_ = nullptr;
  BitMask own_component_;
  // The reachable observable cells (in the area, if any): the world's, or own_observable_
  // with an area.
  std::shared_ptr<const ReachableObservable> reachable_;
  const BitMask* in_observable_ = nullptr;
  BitMask own_observable_;
  std::size_t observable_size_ = 0;
  std::size_t known_free_observable_ = 0;
  std::size_t next_level_ = 0, next_swept_level_ = 0;
  // Per knowledge-map block: free cells of the start component, reachable observable cells.
  std::vector<std::uint32_t> component_free_in_block_;
  std::vector<std::uint32_t> observable_in_block_;

  // Goal selection (SPEC 7): the distance field shared by a decision's queries, the run's
  // random generator, the cells that may be goals.
  PathDistanceField distance_field_;
  // Information gains of goal candidates, kept across decisions (exact: see the class).
  InformationGainCache gain_cache_;
  std::mt19937_64 rng_;
  std::vector<std::uint8_t> in_area_;
  std::vector<std::uint8_t> goal_allowed_;
  struct Barred {
    Cell cell;
    int radius_cells;
    double until_s;
    std::size_t known_cells;  // known cells of its disc when it was barred
  };
  std::vector<Barred> blacklist_;
  // The goal being attempted: its frontier cell, failures in a row, best distance so far.
  bool attempt_active_ = false;
  Cell attempt_target_{};
  int attempt_failures_ = 0;
  double attempt_best_m_ = 0.0;
  double attempt_best_at_failure_m_ = 0.0;
  double attempt_progress_s_ = 0.0;
  bool abandon_event_ = false;
  // Return home: on the way back since the exploration completed at completed_time_s_.
  bool returning_ = false;
  double completed_time_s_ = 0.0;
  double completed_path_m_ = 0.0;
  int home_attempts_ = 0;

  RunMetrics metrics_;
  std::vector<TrajectorySample> trajectory_;
  std::vector<TimelineSample> timeline_;
  std::vector<RunEvent> events_;
};

/// Loads a map the way a run sees it (resolution and unknown handling from 'options'; under
/// auto, cells no coarser than 'auto_max_cell_m', see autoSimResolution).
std::shared_ptr<const World> loadWorld(const std::string& name_or_path, const MapOptions& options,
                                       double auto_max_cell_m = 0.05);
/// loadWorld with the config's map options and its robot's auto bound (autoMaxCellM).
std::shared_ptr<const World> loadWorld(const std::string& name_or_path, const SimConfig& config);

}  // namespace exsim
