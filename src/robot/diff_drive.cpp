#include "robot/diff_drive.h"

#include <algorithm>
#include <cmath>

namespace exsim {

BodyTwist wheelsToTwist(WheelSpeeds w, double b) {
  return {0.5 * (w.right + w.left), (w.right - w.left) / (2.0 * b)};
}

WheelSpeeds twistToWheels(BodyTwist t, double b) {
  return {t.u - b * t.omega, t.u + b * t.omega};
}

double maxAbsWheelSpeed(WheelSpeeds w) {
  return std::max(std::abs(w.left), std::abs(w.right));
}

WheelSpeeds limitWheelSpeeds(WheelSpeeds cmd, WheelSpeeds current, const RobotConfig& robot,
                             double dt_s) {
  // A common factor keeps the commanded curvature: the robot slows down along the same arc.
  const double m = maxAbsWheelSpeed(cmd);
  if (m > robot.max_wheel_speed_mps) {
    const double f = robot.max_wheel_speed_mps / m;
    cmd.left *= f;
    cmd.right *= f;
  }
  if (robot.max_wheel_accel_mps2 > 0.0) {
    const double dv = robot.max_wheel_accel_mps2 * dt_s;
    cmd.left = std::clamp(cmd.left, current.left - dv, current.left + dv);
    cmd.right = std::clamp(cmd.right, current.right - dv, current.right + dv);
  }
  // Both ends of the clamp lie within +-V_m, so the result does too; this only guards rounding.
  cmd.left = std::clamp(cmd.left, -robot.max_wheel_speed_mps, robot.max_wheel_speed_mps);
  cmd.right = std::clamp(cmd.right, -robot.max_wheel_speed_mps, robot.max_wheel_speed_mps);
  return cmd;
}

Pose2 integrateTwist(const Pose2& pose, BodyTwist twist, double dt) {
  // Chord form of the exact arc: the displacement has length |2 R sin(dtheta/2)| and points
  // along the mean heading. sin(h)/h is evaluated by its series near 0, so there is no
  // separate straight-line branch and no 0/0.
  const double dtheta = twist.omega * dt;
  const double h = 0.5 * dtheta;
  const double sinc = std::abs(h) < 1e-4 ? 1.0 - h * h / 6.0 : std::sin(h) / h;
  const double chord = twist.u * dt * sinc;
  const double mid = pose.theta + h;
  return {pose.x + chord * std::cos(mid), pose.y + chord * std::sin(mid),
          wrapAngle(pose.theta + dtheta)};
}

DiffDrive::DiffDrive(const RobotConfig& robot, const Pose2& pose) : robot_(robot), pose_(pose) {
  robot_.validate();
}

WheelSpeeds DiffDrive::step(WheelSpeeds command, double dt_s) {
  wheels_ = limitWheelSpeeds(command, wheels_, robot_, dt_s);
  const BodyTwist twist = wheelsToTwist(wheels_, robot_.half_axle_m);
  pose_ = integrateTwist(pose_, twist, dt_s);
  distance_m_ += std::abs(twist.u) * dt_s;
  return wheels_;
}

}  // namespace exsim
