#include "robot/robot_config.h"

#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>
#include <string>

#include "grid/error.h"

namespace exsim {

namespace {

std::string num(double v) {
  std::ostringstream os;
  os << v;
  return os.str();
}

void requirePositive(double v, const char* key) {
  if (!(v > 0.0) || !std::isfinite(v))
    throw InputError(std::string(key) + ": expected a value > 0, got " + num(v));
}

void requireNonNegative(double v, const char* key) {
  if (!(v >= 0.0) || !std::isfinite(v))
    throw InputError(std::string(key) + ": expected a value >= 0, got " + num(v));
}

}  // namespace

void RobotConfig::validate() const {
  requirePositive(max_wheel_speed_mps, "robot.max_wheel_speed_mps");
  requirePositive(half_axle_m, "robot.half_axle_m");
  requirePositive(radius_m, "robot.radius_m");
  requirePositive(cruise_speed_mps, "robot.cruise_speed_mps");
  requireNonNegative(max_wheel_accel_mps2, "robot.max_wheel_accel_mps2");
  // Eq. (3): with u <= V_m/2 both wheels can stay in [0, V_m] for every curvature in [-1/b, 1/b].
  if (cruise_speed_mps > 0.5 * max_wheel_speed_mps) {
    throw InputError("robot.cruise_speed_mps: " + num(cruise_speed_mps) +
                     " exceeds robot.max_wheel_speed_mps / 2 = " + num(0.5 * max_wheel_speed_mps) +
                     " (u <= V_m/2 so that the curvature spans [-1/b, 1/b], paper eq. 3)");
  }
}

void ControllerConfig::validate() const {
  requirePositive(k1, "controller.k1");
  requirePositive(k2, "controller.k2");
  requirePositive(gamma, "controller.gamma");
  requirePositive(k_delta, "controller.k_delta");
  if (!(theta_a > 0.0 && theta_a < std::numbers::pi / 2.0)) {
    throw InputError("controller.theta_a: expected a value in (0, pi/2) rad, got " + num(theta_a));
  }
  if (!(fallback_heading_rad > 0.0 && fallback_heading_rad <= std::numbers::pi)) {
    throw InputError("controller.fallback_heading_rad: expected a value in (0, pi] rad, got " +
                     num(fallback_heading_rad));
  }
  requirePositive(fallback_lateral_m, "controller.fallback_lateral_m");
  requirePositive(fallback_progress_window_s, "controller.fallback_progress_window_s");
  requireNonNegative(fallback_progress_min_m, "controller.fallback_progress_min_m");
  requirePositive(turn_rate_radps, "controller.turn_rate_radps");
  requirePositive(align_tolerance_rad, "controller.align_tolerance_rad");
  // The law must take over at a heading the fallback does not fire at again.
  if (align_tolerance_rad >= fallback_heading_rad) {
    throw InputError(
        "controller.align_tolerance_rad: " + num(align_tolerance_rad) +
        " must be below controller.fallback_heading_rad = " + num(fallback_heading_rad));
  }
  if (!(corner_stop_rad > 0.0 && corner_stop_rad <= std::numbers::pi)) {
    throw InputError("controller.corner_stop_rad: expected a value in (0, pi] rad, got " +
                     num(corner_stop_rad));
  }
  requireNonNegative(end_slowdown_m, "controller.end_slowdown_m");
  if (!(end_min_speed_ratio > 0.0 && end_min_speed_ratio <= 1.0)) {
    throw InputError("controller.end_min_speed_ratio: expected a value in (0, 1], got " +
                     num(end_min_speed_ratio));
  }
  requirePositive(goal_tolerance_m, "controller.goal_tolerance_m");
}

void validateConfig(const RobotConfig& robot, const ControllerConfig& controller) {
  robot.validate();
  controller.validate();
}

void describeParameters(RobotConfig& c, ParameterList& out) {
  const double inf = std::numeric_limits<double>::infinity();
  out.push_back({"robot.max_wheel_speed_mps", &c.max_wheel_speed_mps,
                 "largest wheel speed V_m [m/s]", 0.0, inf});
  out.push_back({"robot.half_axle_m", &c.half_axle_m, "half the distance between the wheels, b [m]",
                 0.0, inf});
  out.push_back(
      {"robot.radius_m", &c.radius_m, "radius of the robot's disc footprint [m]", 0.0, inf});
  out.push_back({"robot.cruise_speed_mps", &c.cruise_speed_mps,
                 "cruise speed u of the axle midpoint, at most V_m/2 [m/s]", 0.0, inf});
  out.push_back({"robot.max_wheel_accel_mps2", &c.max_wheel_accel_mps2,
                 "bound on each wheel's acceleration, 0 = unbounded [m/s^2]", 0.0, inf});
}

void describeParameters(ControllerConfig& c, ParameterList& out) {
  const double inf = std::numeric_limits<double>::infinity();
  const double pi = std::numbers::pi;
  out.push_back({"controller.k1", &c.k1,
                 "virtual-target gain: s_dot = u cos(theta) + k1 u s1 [1/m]", 0.0, inf});
  out.push_back({"controller.k2", &c.k2, "heading-error gain, times u [1/m]", 0.0, inf});
  out.push_back({"controller.gamma", &c.gamma,
                 "weight gamma of the heading term in V1, eq. 8 [1/m^2]", 0.0, inf});
  out.push_back({"controller.theta_a", &c.theta_a, "largest approach angle, in (0, pi/2) [rad]",
                 0.0, pi / 2.0});
  out.push_back({"controller.k_delta", &c.k_delta,
                 "approach-angle steepness: delta = -theta_a tanh(k_delta y1) [1/m]", 0.0, inf});
  out.push_back({"controller.fallback_heading_rad", &c.fallback_heading_rad,
                 "turn on the spot when the heading error exceeds this [rad]", 0.0, pi});
  out.push_back(
      {"controller.fallback_lateral_m", &c.fallback_lateral_m,
       "turn on the spot when |y1| exceeds this and grew by this since the law took over [m]", 0.0,
       inf});
  out.push_back(
      {"controller.fallback_progress_window_s", &c.fallback_progress_window_s,
       "turn on the spot when the target advanced less than progress_min_m in this time [s]", 0.0,
       inf});
  out.push_back({"controller.fallback_progress_min_m", &c.fallback_progress_min_m,
                 "least advance of the virtual target per progress window [m]", 0.0, inf});
  out.push_back({"controller.turn_rate_radps", &c.turn_rate_radps,
                 "rate of the turn on the spot [rad/s]", 0.0, inf});
  out.push_back({"controller.align_tolerance_rad", &c.align_tolerance_rad,
                 "the law resumes when the heading is this close to psi(s) + delta(y1) [rad]", 0.0,
                 pi});
  out.push_back({"controller.corner_stop_rad", &c.corner_stop_rad,
                 "heading jumps above this are sharp corners: stop, turn on the spot, go on [rad]",
                 0.0, pi});
  out.push_back({"controller.end_slowdown_m", &c.end_slowdown_m,
                 "slow down over this distance before the path's end, 0 = never [m]", 0.0, inf});
  out.push_back({"controller.end_min_speed_ratio", &c.end_min_speed_ratio,
                 "floor of the end slowdown, fraction of the cruise speed", 0.0, 1.0});
  out.push_back({"controller.goal_tolerance_m", &c.goal_tolerance_m,
                 "finished within this distance of the path's end [m]", 0.0, inf});
}

}  // namespace exsim
