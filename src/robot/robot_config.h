#pragma once

#include "grid/parameter.h"

namespace exsim {

/// The robot platform: an Irma3D-like differential drive disc (paper section 4.2, SPEC 6).
/// Defaults alone give a working robot.
struct RobotConfig {
  /// Largest wheel speed |v_l|, |v_r| (V_m). [Limit: > 0] [Units: m/s]
  double max_wheel_speed_mps = 1.0;
  /// Half the distance between the two wheels (b). [Limit: > 0] [Units: m]
  double half_axle_m = 0.25;
  /// Radius of the robot's disc footprint. [Limit: > 0] [Units: m]
  double radius_m = 0.35;
  /// Cruise speed u of the axle midpoint. [Limit: (0, V_m/2], paper eq. 3] [Units: m/s]
  double cruise_speed_mps = 0.5;
  /// Largest change of each wheel's speed per second; 0 = unbounded. [Limit: >= 0] [Units: m/s^2]
  double max_wheel_accel_mps2 = 0.0;

  /// Throws InputError naming the key if a value is out of its limits or u > V_m/2.
  void validate() const;
};

/// Gains and thresholds of the path-following controller (paper eqs. 5-11, Soetanto et al.
/// 2003) and of its turn-on-the-spot fallback. The law's gains are per metre travelled: the
/// time gains are k1*u and k2*u, so the geometry of the closed loop does not depend on the
/// speed (halving u and V_m gives the same track in twice the time).
struct ControllerConfig {
  /// Gain pulling the virtual target towards the robot: s_dot = u cos(theta) + k1 u s1.
  /// [Limit: > 0] [Units: 1/m]
  double k1 = 2.0;
  /// Gain on the heading error theta - delta. [Limit: > 0] [Units: 1/m]
  double k2 = 2.0;
  /// Weight of the heading term in the Lyapunov function V1 (eq. 8). [Limit: > 0] [Units: 1/m^2]
  double gamma = 1.0;
  /// Largest approach angle delta towards the path. [Limit: (0, pi/2)] [Units: rad]
  double theta_a = 1.0;
  /// Steepness of the approach angle: delta = -sign(u) theta_a tanh(k_delta y1). [Limit: > 0]
  /// [Units: 1/m]
  double k_delta = 2.0;

  /// Fallback when the heading relative to the path exceeds this. [Limit: (0, pi]] [Units: rad]
  double fallback_heading_rad = 100.0 * 3.14159265358979323846 / 180.0;
  /// Fallback when |y1| exceeds this bound and has grown by more than it since the law took
  /// over (a robot that starts far off and approaches is left to the law). [Limit: > 0] [Units: m]
  double fallback_lateral_m = 0.5;
  /// Fallback when the virtual target advanced less than progress_min_m in this time. [Limit: > 0]
  /// [Units: s]
  double fallback_progress_window_s = 5.0;
  /// Least advance of the virtual target per progress window. [Limit: >= 0] [Units: m]
  double fallback_progress_min_m = 0.05;
  /// Rate of the turn on the spot (wheel speeds +-b*rate, capped at V_m). [Limit: > 0] [Units:
  /// rad/s]
  double turn_rate_radps = 1.5;
  /// The law resumes when the heading is this close to the one it asks for, psi(s) + delta(y1).
  /// [Limit: > 0] [Units: rad]
  double align_tolerance_rad = 0.1;

  /// A heading jump larger than this between two segments is a sharp corner (a polyline
  /// fallback of the smoothing): the robot stops at the corner point, turns on the spot and
  /// goes on, instead of letting the law cut the corner. [Limit: (0, pi]] [Units: rad]
  double corner_stop_rad = 0.2;

  /// Start slowing down this far before the end of the path (speed ~ sqrt(remaining)). 0 = no
  /// slowdown. [Limit: >= 0] [Units: m]
  double end_slowdown_m = 0.5;
  /// Floor of the slowdown, as a fraction of the cruise speed. [Limit: (0, 1]]
  double end_min_speed_ratio = 0.1;
  /// Finished when the robot is this close to the path's end (with the target at the end). [Limit:
  /// > 0] [Units: m]
  double goal_tolerance_m = 0.02;

  /// Throws InputError naming the key for inconsistent values (theta_a not in (0, pi/2), ...).
  void validate() const;
};

/// Adds the "robot.*" parameters of 'config' to 'out'.
void describeParameters(RobotConfig& config, ParameterList& out);
/// Adds the "controller.*" parameters of 'config' to 'out'.
void describeParameters(ControllerConfig& config, ParameterList& out);
/// Validates both; throws InputError for the first inconsistent value.
void validateConfig(const RobotConfig& robot, const ControllerConfig& controller);

}  // namespace exsim
