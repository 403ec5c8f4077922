#include "robot/path_follower.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace exsim {

const char* toString(FollowMode mode) {
  switch (mode) {
    case FollowMode::Drive:
      return "drive";
    case FollowMode::TurnOnSpot:
      return "turn";
    case FollowMode::Stopped:
      return "stopped";
  }
  return "?";
}

const char* toString(FallbackReason reason) {
  switch (reason) {
    case FallbackReason::None:
      return "none";
    case FallbackReason::Heading:
      return "heading";
    case FallbackReason::Lateral:
      return "lateral";
    case FallbackReason::NoProgress:
      return "no_progress";
  }
  return "?";
}

PathFollower::PathFollower(const RobotConfig& robot, const ControllerConfig& controller)
    : robot_(robot), controller_(controller) {
  validateConfig(robot_, controller_);
}

void PathFollower::setPath(ReferencePath path, const Pose2& pose) {
  path_ = std::move(path);
  pieces_.clear();
  offsets_.clear();
  p_.piece = 0;
  p_.finished = false;
  p_.last_reason = FallbackReason::None;
  p_.law = {};
  if (path_.empty()) {
    p_.mode = FollowMode::Stopped;
    return;
  }
  // Cut at heading jumps: each piece is smooth (tangent continuous).
  double at = 0.0;
  for (const PathSegment& seg : path_.segments()) {
    const bool sharp = !pieces_.empty() &&
                       std::abs(wrapAngle(seg.start_heading -
                                          segmentEnd(pieces_.back().segments().back()).heading)) >
                           controller_.corner_stop_rad;
    if (pieces_.empty() || sharp) {
      pieces_.emplace_back();
      offsets_.push_back(at);
    }
    pieces_.back().append(seg);
    at += seg.length;
  }
  // Start on the first piece that has a path point near the robot (s along the whole path).
  const Vec2 p{pose.x, pose.y};
  const Vec2 closest = pathFrame(path_, projectNear(path_, p, 0.0, path_.length())).origin;
  const double dmin = std::hypot(p.x - closest.x, p.y - closest.y);
  const double s_all = projectFirst(path_, p, controller_.goal_tolerance_m + 0.25 * dmin);
  while (p_.piece + 1 < pieces_.size() && offsets_[p_.piece + 1] <= s_all) ++p_.piece;
  p_.s = s_all - offsets_[p_.piece];
  p_.mode = FollowMode::Drive;
  p_.error = frenetError(pieces_[p_.piece], p_.s, pose);
  p_.min_abs_y1 = std::abs(p_.error.y1);
  p_.progress_s = p_.s;
  p_.progress_t = p_.time_s;
}

void PathFollower::clearPath() {
  path_ = {};
  pieces_.clear();
  offsets_.clear();
  p_.piece = 0;
  p_.mode = FollowMode::Stopped;
  p_.finished = false;
}

bool PathFollower::checkFinished(const Pose2& pose) {
  const ReferencePath& piece = pieces_[p_.piece];
  const double len = piece.length();
  if (p_.s < len - controller_.goal_tolerance_m) return false;
  const PathFrame end = pathFrame(piece, len);
  const double dx = pose.x - end.origin.x, dy = pose.y - end.origin.y;
  const double along = dx * std::cos(end.heading) + dy * std::sin(end.heading);
  return std::hypot(dx, dy) <= controller_.goal_tolerance_m || along >= 0.0;
}

void PathFollower::startFallback(FallbackReason reason, const Pose2& pose) {
  ++p_.stats.fallbacks;
  if (reason == FallbackReason::Heading) ++p_.stats.heading_fallbacks;
  if (reason == FallbackReason::Lateral) ++p_.stats.lateral_fallbacks;
  if (reason == FallbackReason::NoProgress) ++p_.stats.progress_fallbacks;
  p_.last_reason = reason;
  p_.mode = FollowMode::TurnOnSpot;
  // Put the target at the closest path point near where it was: s1 ~ 0, so the turn aims at
  // the path from where the robot actually is. The window keeps a self-crossing path from
  // pulling s to another lap.
  const Vec2 p{pose.x, pose.y};
  const ReferencePath& piece = pieces_[p_.piece];
  const PathFrame f = pathFrame(piece, p_.s);
  const double window = std::max(1.0, 2.0 * std::hypot(p.x - f.origin.x, p.y - f.origin.y));
  p_.s = projectNear(piece, p, p_.s - window, p_.s + window);
}

void PathFollower::startPiece(std::size_t k) {
  // The robot stands at the corner: turn to the next piece, then drive it from its start.
  p_.piece = k;
  p_.s = 0.0;
  p_.mode = FollowMode::TurnOnSpot;
  ++p_.stats.corner_turns;
}

void PathFollower::resumeLaw(const Pose2& pose) {
  p_.mode = FollowMode::Drive;
  p_.error = frenetError(pieces_[p_.piece], p_.s, pose);
  p_.min_abs_y1 = std::abs(p_.error.y1);
  p_.progress_s = p_.s;
  p_.progress_t = p_.time_s;
}

FollowCommand PathFollower::stopped(double dt_s) {
  p_.stats.stopped_time_s += dt_s;
  p_.time_s += dt_s;
  return {{}, FollowMode::Stopped, p_.finished};
}

FollowCommand PathFollower::step(const Pose2& pose, double dt_s) {
  before_step_ = p_;
  if (path_.empty() || p_.finished) return stopped(dt_s);
  if (p_.mode == FollowMode::Drive && checkFinished(pose)) {
    if (p_.piece + 1 >= pieces_.size()) {
      p_.finished = true;
      p_.mode = FollowMode::Stopped;
      return stopped(dt_s);
    }
    startPiece(p_.piece + 1);
  }
  const ReferencePath& piece = pieces_[p_.piece];
  p_.error = frenetError(piece, p_.s, pose);
  if (p_.mode == FollowMode::Drive) {
    // Fallback rules (see the header). The lateral rule compares with the best |y1| since the
    // law took over, so an approach from far away is left alone but a drift away is caught.
    p_.min_abs_y1 = std::min(p_.min_abs_y1, std::abs(p_.error.y1));
    if (p_.s >= p_.progress_s + controller_.fallback_progress_min_m) {
      p_.progress_s = p_.s;
      p_.progress_t = p_.time_s;
    }
    FallbackReason reason = FallbackReason::None;
    if (std::abs(p_.error.theta) > controller_.fallback_heading_rad) {
      reason = FallbackReason::Heading;
    } else if (std::abs(p_.error.y1) > controller_.fallback_lateral_m &&
               std::abs(p_.error.y1) > p_.min_abs_y1 + controller_.fallback_lateral_m) {
      reason = FallbackReason::Lateral;
    } else if (p_.time_s - p_.progress_t > controller_.fallback_progress_window_s) {
      reason = FallbackReason::NoProgress;
    }
    if (reason != FallbackReason::None) {
      startFallback(reason, pose);
      p_.error = frenetError(piece, p_.s, pose);
    }
  }
  if (p_.mode == FollowMode::TurnOnSpot) {
    const double target = pathFrame(piece, p_.s).heading +
                          approachAngle(p_.error.y1, robot_.cruise_speed_mps, controller_);
    const double err = wrapAngle(target - pose.theta);
    if (std::abs(err) > controller_.align_tolerance_rad) {
      // Never overshoot within a tick; the wheels stay within V_m.
      double rate = std::min({controller_.turn_rate_radps, std::abs(err) / dt_s,
                              robot_.max_wheel_speed_mps / robot_.half_axle_m});
      rate = err < 0.0 ? -rate : rate;
      p_.stats.turn_time_s += dt_s;
      p_.time_s += dt_s;
      return {twistToWheels({0.0, rate}, robot_.half_axle_m), FollowMode::TurnOnSpot, false};
    }
    resumeLaw(pose);
  }
  // Drive: the law at the current target, then advance the target.
  const double u =
      endSpeed(robot_.cruise_speed_mps, piece.length() - p_.s - p_.error.s1, controller_);
  p_.law = pathFollowingLaw(p_.error, pathFrame(piece, p_.s).curvature, u, controller_, robot_);
  if (p_.law.lambda < 1.0) ++p_.stats.saturated_ticks;
  p_.s += p_.law.s_dot * dt_s;
  p_.stats.drive_time_s += dt_s;
  p_.time_s += dt_s;
  return {p_.law.wheels, FollowMode::Drive, false};
}

}  // namespace exsim
