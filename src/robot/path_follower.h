#pragma once

#include "planning/reference_path.h"
#include "robot/diff_drive.h"
#include "robot/path_following.h"
#include "robot/robot_config.h"

namespace exsim {

/// What the follower is doing.
enum class FollowMode {
  /// The path-following law drives (eqs. 9-11).
  Drive,
  /// Turning on the spot: a fallback (towards the path, to the heading the law asks for) or
  /// a sharp corner of the path (to the next segment's heading).
  TurnOnSpot,
  /// No path, or finished: wheels at rest.
  Stopped,
};

/// Why a fallback fired.
enum class FallbackReason { None, Heading, Lateral, NoProgress };

/// Name of a mode ("drive", "turn", "stopped").
const char* toString(FollowMode mode);
/// Name of a reason ("none", "heading", "lateral", "no_progress").
const char* toString(FallbackReason reason);

/// One tick's command.
struct FollowCommand {
  /// Wheel speeds to set, within +-V_m. [Units: m/s]
  WheelSpeeds wheels;
  FollowMode mode = FollowMode::Stopped;
  /// True once the robot reached the end of the path (it stays true until setPath).
  bool finished = false;
};

/// Counters since the last setPath or resetStats.
struct FollowStats {
  /// Turns on the spot started (all reasons).
  int fallbacks = 0;
  int heading_fallbacks = 0;
  int lateral_fallbacks = 0;
  int progress_fallbacks = 0;
  /// Turns on the spot at sharp corners of the path (not fallbacks).
  int corner_turns = 0;
  /// Ticks in which lambda < 1 scaled the law down.
  int saturated_ticks = 0;
  /// Time in each mode. [Units: s]
  double drive_time_s = 0.0;
  double turn_time_s = 0.0;
  double stopped_time_s = 0.0;
};

/// Follows a ReferencePath with the Lyapunov law and a virtual target of abscissa s, falling
/// back to a turn on the spot when the law cannot follow (paper section 5, SPEC 6).
///
/// Fallback rules, checked every Drive tick: |theta| > fallback_heading_rad; |y1| greater than
/// fallback_lateral_m and than its smallest value since the law took over plus
/// fallback_lateral_m; or the target advanced less than fallback_progress_min_m within
/// fallback_progress_window_s. Then s is re-projected onto the path near the robot and the robot
/// turns on the spot to psi(s) + delta(y1), the heading the law converges to, which points at
/// the path ahead (|delta| < theta_a < pi/2); the law resumes once the heading is within
/// align_tolerance_rad of it, so the heading rule cannot fire again at once.
///
/// Sharp corners: the path is cut into pieces where the heading jumps by more than
/// corner_stop_rad. Each piece is driven to its end like a whole path, then the robot turns on
/// the spot to the next piece's heading and goes on, so it does not cut the corner.
///
/// Finish: the robot is within goal_tolerance_m of the end with s within goal_tolerance_m of
/// the end, or has crossed the end's normal line with s there; the wheels are then stopped.
class PathFollower {
 public:
  /// Validates both configs (InputError).
  PathFollower(const RobotConfig& robot, const ControllerConfig& controller);

  /// Starts following 'path' from 'pose': s is the first path point within 25 % (plus the goal
  /// tolerance) of the closest distance (projectFirst), so a closed path starts at s = 0.
  /// The counters keep running (see resetStats).
  void setPath(ReferencePath path, const Pose2& pose);
  /// Turns on the spot towards the path before driving it (counted as a heading fallback):
  /// for a robot that was stopped next to an obstacle, where the law's curved approach would
  /// swing the body into it.
  void turnToPath(const Pose2& pose) {
    if (!path_.empty() && !p_.finished) startFallback(FallbackReason::Heading, pose);
  }
  /// Drops the path: the follower commands zero speeds.
  void clearPath();
  /// Zeroes the counters.
  void resetStats() { p_.stats = {}; }

  /// One control tick at the robot's current pose; advances s by s_dot * dt.
  FollowCommand step(const Pose2& pose, double dt_s);
  /// Takes back the last step(): the robot did not carry out its command (a safety guard
  /// held it), so s, the mode, the timers and the counters return to what they were.
  void undoLastStep() { p_ = before_step_; }

  bool hasPath() const { return !path_.empty(); }
  const ReferencePath& path() const { return path_; }
  /// Abscissa of the virtual target along the whole path. [Units: m]
  double abscissa() const { return offsets_.empty() ? p_.s : offsets_[p_.piece] + p_.s; }
  /// Number of pieces the path was cut into at sharp corners (1 for a smooth path).
  std::size_t pieces() const { return pieces_.size(); }
  FollowMode mode() const { return p_.mode; }
  bool finished() const { return p_.finished; }
  /// The reason of the last fallback.
  FallbackReason lastFallback() const { return p_.last_reason; }
  const FollowStats& stats() const { return p_.stats; }
  /// The Frenet error at the last tick.
  const FrenetError& lastError() const { return p_.error; }
  /// The law's output at the last Drive tick.
  const LawOutput& lastLaw() const { return p_.law; }
  const RobotConfig& robotConfig() const { return robot_; }
  const ControllerConfig& controllerConfig() const { return controller_; }

 private:
  void startPiece(std::size_t k);
  void startFallback(FallbackReason reason, const Pose2& pose);
  void resumeLaw(const Pose2& pose);
  bool checkFinished(const Pose2& pose);
  FollowCommand drive(const Pose2& pose, double dt_s);
  FollowCommand stopped(double dt_s);

  RobotConfig robot_;
  ControllerConfig controller_;
  ReferencePath path_;
  // The path cut at sharp corners, and where each piece starts along path_.
  std::vector<ReferencePath> pieces_;
  std::vector<double> offsets_;
  // Everything step() changes, kept together so undoLastStep() can restore it.
  struct Progress {
    std::size_t piece = 0;
    double s = 0.0;  // along the current piece
    FollowMode mode = FollowMode::Stopped;
    bool finished = false;
    FallbackReason last_reason = FallbackReason::None;
    FrenetError error;
    LawOutput law;
    FollowStats stats;
    double time_s = 0.0;
    double min_abs_y1 = 0.0;
    double progress_s = 0.0;
    double progress_t = 0.0;
  };
  Progress p_;
  Progress before_step_;
};

}  // namespace exsim
