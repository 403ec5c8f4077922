#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "grid/cell.h"

namespace exsim {

/// How a run ended.
enum class RunStatus { Running, Complete, Timeout, Stuck, Finished };

/// "running", "complete", "timeout", "stuck", "finished" (an operator ended it).
const char* runStatusName(RunStatus status);

/// What the robot does during a tick; the time in each is reported.
enum class RobotMode { Stopped, Driving, Turning };

/// "stopped", "driving", "turning".
const char* robotModeName(RobotMode mode);

/// Replan reasons, indexed by ReplanReason.
inline constexpr int kReplanReasonCount = 8;

/// The levels of coverage_reachable whose first time is reported (t50_s, t90_s, t99_s).
inline constexpr std::array<double, 3> kCoverageLevels = {0.50, 0.90, 0.99};
/// Their names in run.json and runs.csv: t<name>_s, path_<name>_m.
inline constexpr std::array<const char*, 3> kCoverageLevelNames = {"50", "90", "99"};

/// The numbers a run reports (SPEC 8).
struct RunMetrics {
  /// Integrated motion of the axle midpoint. [Units: m]
  double path_length_m = 0.0;
  /// Simulated time at the end of the run. [Units: s]
  double exploration_time_s = 0.0;
  /// Known free area. [Units: m^2]
  double explored_area_m2 = 0.0;
  /// Known free cells over the free cells of the truth component holding the start.
  double coverage = 0.0;
  /// Free cells of that component lying in a swept block: a block (side: half the valid-frontier
  /// square) holding at least one known cell. Between 1 degree beams single cells stay unknown;
  /// at the robot's scale they are explored, and this measures it.
  double swept_coverage = 0.0;
  /// The reachable observable area (sim/reachable.h): free cells the scanner could see from
  /// the robot's reachable C-space component of the start (inside the exploration area, if
  /// any). [Units: m^2]
  double reachable_area_m2 = 0.0;
  /// Known free cells of the reachable observable area over its cells.
  double coverage_reachable = 0.0;
  /// Simulated time and path length when coverage_reachable first reached each of
  /// kCoverageLevels; empty if it never did. [Units: s, m]
  std::array<std::optional<double>, 3> t_coverage_s{};
  std::array<std::optional<double>, 3> path_coverage_m{};
  /// The reachable observable cells lying in a swept block (see swept_coverage) over all of
  /// them: coverage_reachable at the robot's scale. At 1 cm with 1 degree beams a complete run
  /// ends near 0.9 cell by cell (the slivers between beams stay unknown) but near 1 here.
  double swept_coverage_reachable = 0.0;
  /// Simulated time and path length when swept_coverage_reachable first reached each of
  /// kCoverageLevels (swept_t50_s ...); empty if it never did. [Units: s, m]
  std::array<std::optional<double>, 3> swept_t_coverage_s{};
  std::array<std::optional<double>, 3> swept_path_coverage_m{};
  /// Stop-and-scan halts at goals (the initial scan is not counted).
  int stops = 0;
  /// Plans made, in total and per reason (index: ReplanReason).
  int replans = 0;
  std::array<int, kReplanReasonCount> replans_by_reason{};
  /// Times the path follower fell back to turning on the spot.
  int fallbacks = 0;
  /// Ticks in which the robot touched the truth and was stopped.
  int contacts = 0;
  /// Times the motion guard held the robot (episodes), and the time held (part of the time
  /// stopped). [Units: s]
  int holds = 0;
  double time_held_s = 0.0;
  /// Time stopped (scanning or waiting), driving, turning on the spot. [Units: s]
  double time_stopped_s = 0.0;
  double time_driving_s = 0.0;
  double time_turning_s = 0.0;
  /// Largest |wheel speed| commanded. [Units: m/s]
  double max_wheel_speed_mps = 0.0;
  /// Cells the closest-frontier searches settled, summed over all plans: the planning work,
  /// deterministic unlike the wall times.
  std::int64_t planning_cells_settled = 0;
  /// Wall time spent planning, and in the whole run (not deterministic). [Units: s]
  double planning_wall_s = 0.0;
  double wall_s = 0.0;
  /// Beams fired.
  std::int64_t beams = 0;
  /// Goals given up (SPEC 7: blacklisted for a while; events.csv says why).
  int goals_abandoned = 0;
  /// With exploration.return_home: the way back to the start after the last goal, apart
  /// from path_length_m and exploration_time_s (the time to completion). [Units: m, s]
  double return_path_m = 0.0;
  double return_time_s = 0.0;
};

/// One row of trajectory.csv.
struct TrajectorySample {
  double t = 0.0;
  Pose2 pose;
  double v_left = 0.0, v_right = 0.0;
  RobotMode mode = RobotMode::Stopped;
};

/// One row of timeline.csv.
struct TimelineSample {
  double t = 0.0;
  double path_length_m = 0.0;
  double explored_area_m2 = 0.0;
  double coverage = 0.0;
  std::size_t frontier_cells = 0;
  double swept_coverage = 0.0;
  double coverage_reachable = 0.0;
};

/// One row of events.csv.
struct RunEvent {
  double t = 0.0;
  /// "scan_start", "scan_end", "stop", "replan", "fallback", "hold", "hold_released",
  /// "contact", "abandon", "no_frontier_left" (a manual run ends by itself), "end".
  std::string kind;
  std::string detail;
};

/// The offline reference tour from the run's start (reference/reference_tour.h), attached by
/// exsim bench: the yardstick of the competitive ratios.
struct ReferenceSummary {
  /// Driven length, and that at the cruise speed plus one scan per viewpoint. [Units: m, s]
  double tour_length_m = 0.0;
  double tour_time_s = 0.0;
  std::size_t viewpoints = 0;
  std::string cover_solver;
};

/// Everything a finished run hands back.
struct RunResult {
  std::string map;
  std::string strategy;
  std::uint64_t seed = 0;
  bool has_seed = false;
  Pose2 start;
  RunStatus status = RunStatus::Running;
  /// Why a run ended stuck, in one line (empty otherwise): run.json's "stuck_reason".
  std::string stuck_reason;
  RunMetrics metrics;
  std::vector<TrajectorySample> trajectory;
  std::vector<TimelineSample> timeline;
  std::vector<RunEvent> events;
  /// Set by exsim bench (once per map x start); path_length_m / tour_length_m is the
  /// competitive ratio of the path, exploration_time_s / tour_time_s that of the time.
  std::optional<ReferenceSummary> reference;
};

/// path_length_m / tour_length_m and exploration_time_s / tour_time_s; empty without a
/// reference (or a zero-length tour for the path).
inline std::optional<double> competitiveRatioPath(const RunResult& r) {
  if (!r.reference || r.reference->tour_length_m <= 0.0) return std::nullopt;
  return r.metrics.path_length_m / r.reference->tour_length_m;
}
inline std::optional<double> competitiveRatioTime(const RunResult& r) {
  if (!r.reference || r.reference->tour_time_s <= 0.0) return std::nullopt;
  return r.metrics.exploration_time_s / r.reference->tour_time_s;
}

}  // namespace exsim
