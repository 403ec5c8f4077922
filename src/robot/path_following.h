#pragma once

#include "grid/cell.h"
#include "planning/reference_path.h"
#include "robot/diff_drive.h"
#include "robot/robot_config.h"

namespace exsim {

// The path-following law of the paper (eqs. 5-11, Soetanto, Lapierre, Pascoal 2003) with the
// wheel-speed bound of Indiveri et al. 2007, as free functions a test can call one by one.
//
// Frames and signs. P(s) is the path point at abscissa s with tangent t = (cos psi, sin psi)
// and left normal n = (-sin psi, cos psi); kappa_r > 0 turns left. The robot's axle midpoint
// Q has Frenet coordinates s1 = (Q - P).t (ahead > 0) and y1 = (Q - P).n (left of the path > 0),
// and heading error theta = theta_m - psi (CCW > 0).

/// The Serret-Frenet frame at abscissa s. Beyond either end the path continues along its end
/// tangent (curvature 0), so the law stays defined when the target runs past the end.
struct PathFrame {
  /// P(s). [Units: m]
  Vec2 origin;
  /// Tangent heading psi(s). [Units: rad]
  double heading = 0.0;
  /// kappa_r(s), left > 0. [Units: 1/m]
  double curvature = 0.0;
};

/// The robot in the Frenet frame at P(s).
struct FrenetError {
  /// Along-track offset of the robot ahead of P(s). [Units: m]
  double s1 = 0.0;
  /// Cross-track offset, left of the path > 0. [Units: m]
  double y1 = 0.0;
  /// Heading relative to the path tangent, wrapped to (-pi, pi]. [Units: rad]
  double theta = 0.0;
};

/// What the law commands for one state.
struct LawOutput {
  /// Wheel speeds, already scaled by lambda: |v_l|, |v_r| <= V_m. [Units: m/s]
  WheelSpeeds wheels;
  /// Rate of the virtual target's abscissa, scaled by lambda. [Units: m/s]
  double s_dot = 0.0;
  /// Angular rate of the robot, scaled by lambda. [Units: rad/s]
  double omega = 0.0;
  /// Commanded rate of the heading error (eq. 9), scaled by lambda. [Units: rad/s]
  double theta_dot = 0.0;
  /// Approach angle delta(y1, u). [Units: rad]
  double delta = 0.0;
  /// Time scale lambda = min(1, V_m / max(|v_r|, |v_l|)) of the unscaled law.
  double lambda = 1.0;
};

/// The frame at abscissa 's' (with the straight extensions beyond the ends).
PathFrame pathFrame(const ReferencePath& path, double s);
/// The robot 'pose' in the Frenet frame at P(s).
FrenetError frenetError(const ReferencePath& path, double s, const Pose2& pose);

/// delta(y1, u) = -sign(u) theta_a tanh(k_delta y1). [Units: rad]
double approachAngle(double y1, double u, const ControllerConfig& c);
/// d delta / d y1 for the same u. [Units: rad/m]
double approachAngleSlope(double y1, double u, const ControllerConfig& c);
/// (sin theta - sin delta) / (theta - delta), smooth through theta = delta (limit cos delta).
double sineQuotient(double theta, double delta);

/// Eqs. (9)-(11) at one state with forward speed u and path curvature kappa_r at P(s), then
/// the common time scaling by lambda so that both wheels stay within +-V_m.
LawOutput pathFollowingLaw(const FrenetError& e, double curvature, double u,
                           const ControllerConfig& c, const RobotConfig& robot);

/// V1 = (s1^2 + y1^2) / 2 + (theta - delta)^2 / (2 gamma) (eq. 8). [Units: m^2]
double lyapunovV1(const FrenetError& e, double u, const ControllerConfig& c);

/// The forward speed near the end of the path: u while more than end_slowdown_m remains, then
/// u sqrt(remaining / end_slowdown_m), never below u * end_min_speed_ratio. [Units: m/s]
double endSpeed(double cruise_speed_mps, double remaining_m, const ControllerConfig& c);

/// The abscissa in [s_lo, s_hi] (clamped to the path) of the path point closest to 'p'.
double projectNear(const ReferencePath& path, Vec2 p, double s_lo, double s_hi);
/// The first abscissa (in path order) whose distance to 'p' is within 'slack_m' of the
/// smallest: on a closed or self-crossing path a robot at the start gets s = 0, not s = L.
double projectFirst(const ReferencePath& path, Vec2 p, double slack_m);
/// Signed distance from 'p' to the path point at abscissa 's' along its normal (left > 0). [Units:
/// m]
double signedOffset(const ReferencePath& path, double s, Vec2 p);

}  // namespace exsim
