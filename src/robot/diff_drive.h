#pragma once

#include "grid/cell.h"
#include "robot/robot_config.h"

namespace exsim {

/// Set speeds of the two wheels; positive drives forward. [Units: m/s]
struct WheelSpeeds {
  double left = 0.0;
  double right = 0.0;
  friend bool operator==(const WheelSpeeds&, const WheelSpeeds&) = default;
};

/// Linear speed u of the axle midpoint [m/s] and angular rate omega [rad/s] (CCW > 0).
struct BodyTwist {
  double u = 0.0;
  double omega = 0.0;
};

/// Eq. (1): u = (v_r + v_l) / 2, omega = (v_r - v_l) / (2 b).
BodyTwist wheelsToTwist(WheelSpeeds wheels, double half_axle_m);
/// The inverse of eq. (1): v_r = u + b omega, v_l = u - b omega.
WheelSpeeds twistToWheels(BodyTwist twist, double half_axle_m);
/// Largest |v_l|, |v_r|. [Units: m/s]
double maxAbsWheelSpeed(WheelSpeeds wheels);

/// Scales both wheels by the same factor so that |v_l|, |v_r| <= V_m (keeps the curvature),
/// then, if max_wheel_accel_mps2 > 0, moves each wheel from 'current' by at most accel * dt.
WheelSpeeds limitWheelSpeeds(WheelSpeeds command, WheelSpeeds current, const RobotConfig& robot,
                             double dt_s);

/// The pose after driving the constant twist for dt: an exact circular arc (a line when
/// omega is ~0, a turn on the spot when u is 0).
Pose2 integrateTwist(const Pose2& pose, BodyTwist twist, double dt_s);

/// A differential drive robot: pose, current wheel speeds and odometry, advanced one tick at a
/// time.
class DiffDrive {
 public:
  /// Validates 'robot' (InputError) and places the robot at 'pose', wheels at rest.
  DiffDrive(const RobotConfig& robot, const Pose2& pose);

  /// Applies the limits to 'command', drives the result for dt and returns it.
  WheelSpeeds step(WheelSpeeds command, double dt_s);
  /// Stops both wheels at once (a contact: the sim's job); the pose is unchanged.
  void stop() { wheels_ = {}; }
  /// Moves the robot (e.g. to restore a pose after a contact) without driving.
  void setPose(const Pose2& pose) { pose_ = pose; }

  const Pose2& pose() const { return pose_; }
  const WheelSpeeds& wheels() const { return wheels_; }
  const RobotConfig& config() const { return robot_; }
  /// Distance driven by the axle midpoint (integral of |u|). [Units: m]
  double distance_m() const { return distance_m_; }

 private:
  RobotConfig robot_;
  Pose2 pose_;
  WheelSpeeds wheels_;
  double distance_m_ = 0.0;
};

}  // namespace exsim
