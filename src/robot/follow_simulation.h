#pragma once

#include <vector>

#include "planning/reference_path.h"
#include "robot/diff_drive.h"
#include "robot/path_follower.h"
#include "robot/robot_config.h"

namespace exsim {

/// One tick of a path-following run, taken before the robot moves.
struct FollowSample {
  /// Simulated time. [Units: s]
  double t_s = 0.0;
  Pose2 pose;
  /// Wheel speeds applied during this tick (after the limits). [Units: m/s]
  WheelSpeeds wheels;
  /// Signed distance to the path (left > 0), at the closest point near the target. [Units: m]
  double lateral_error_m = 0.0;
  /// The virtual target's abscissa. [Units: m]
  double abscissa_m = 0.0;
  FollowMode mode = FollowMode::Stopped;
};

/// A whole run of the follower on an empty plane.
struct FollowRun {
  std::vector<FollowSample> samples;
  FollowStats stats;
  /// The follower reported the end of the path before the time limit.
  bool finished = false;
  /// Simulated time until finished or the limit. [Units: s]
  double time_s = 0.0;
  /// Distance driven. [Units: m]
  double distance_m = 0.0;
  /// Final pose and its distance to the path's end. [Units: m]
  Pose2 final_pose;
  double final_goal_distance_m = 0.0;
  /// Signed distance to the path at the end. [Units: m]
  double final_lateral_error_m = 0.0;
};

/// Drives PathFollower + DiffDrive from 'start' at a fixed tick until the follower finishes or
/// 'time_limit_s' passes (no obstacles: a test bench for the controller, used by exsim follow).
FollowRun simulateFollowing(const ReferencePath& path, const Pose2& start, const RobotConfig& robot,
                            const ControllerConfig& controller, double dt_s, double time_limit_s);

}  // namespace exsim
