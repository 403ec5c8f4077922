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
  piece_ = 0;
  finished_ = false;
  last_reason_ = FallbackReason::None;
  law_ = {};
  if (path_.empty()) {
    mode_ = FollowMode::Stopped;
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
  while (piece_ + 1 < pieces_.size() && offsets_[piece_ + 1] <= s_all) ++piece_;
  s_ = s_all - offsets_[piece_];
  mode_ = FollowMode::Drive;
  error_ = frenetError(pieces_[piece_], s_, pose);
  min_abs_y1_ = std::abs(error_.y1);
  progress_s_ = s_;
  progress_t_ = time_s_;
}

void PathFollower::clearPath() {
  path_ = {};
  pieces_.clear();
  offsets_.clear();
  piece_ = 0;
  mode_ = FollowMode::Stopped;
  finished_ = false;
}

bool PathFollower::checkFinished(const Pose2& pose) {
  const ReferencePath& piece = pieces_[piece_];
  const double len = piece.length();
  if (s_ < len - controller_.goal_tolerance_m) return false;
  const PathFrame end = pathFrame(piece, len);
  const double dx = pose.x - end.origin.x, dy = pose.y - end.origin.y;
  const double along = dx * std::cos(end.heading) + dy * std::sin(end.heading);
  return std::hypot(dx, dy) <= controller_.goal_tolerance_m || along >= 0.0;
}

void PathFollower::startFallback(FallbackReason reason, const Pose2& pose) {
  ++stats_.fallbacks;
  if (reason == FallbackReason::Heading) ++stats_.heading_fallbacks;
  if (reason == FallbackReason::Lateral) ++stats_.lateral_fallbacks;
  if (reason == FallbackReason::NoProgress) ++stats_.progress_fallbacks;
  last_reason_ = reason;
  mode_ = FollowMode::TurnOnSpot;
  // Put the target at the closest path point near where it was: s1 ~ 0, so the turn aims at
  // the path from where the robot actually is. The window keeps a self-crossing path from
  // pulling s to another lap.
  const Vec2 p{pose.x, pose.y};
  const ReferencePath& piece = pieces_[piece_];
  const PathFrame f = pathFrame(piece, s_);
  const double window = std::max(1.0, 2.0 * std::hypot(p.x - f.origin.x, p.y - f.origin.y));
  s_ = projectNear(piece, p, s_ - window, s_ + window);
}

void PathFollower::startPiece(std::size_t k) {
  // The robot stands at the corner: turn to the next piece, then drive it from its start.
  piece_ = k;
  s_ = 0.0;
  mode_ = FollowMode::TurnOnSpot;
  ++stats_.corner_turns;
}

void PathFollower::resumeLaw(const Pose2& pose) {
  mode_ = FollowMode::Drive;
  error_ = frenetError(pieces_[piece_], s_, pose);
  min_abs_y1_ = std::abs(error_.y1);
  progress_s_ = s_;
  progress_t_ = time_s_;
}

FollowCommand PathFollower::stopped(double dt_s) {
  stats_.stopped_time_s += dt_s;
  time_s_ += dt_s;
  return {{}, FollowMode::Stopped, finished_};
}

FollowCommand PathFollower::step(const Pose2& pose, double dt_s) {
  if (path_.empty() || finished_) return stopped(dt_s);
  if (mode_ == FollowMode::Drive && checkFinished(pose)) {
    if (piece_ + 1 >= pieces_.size()) {
      finished_ = true;
      mode_ = FollowMode::Stopped;
      return stopped(dt_s);
    }
    startPiece(piece_ + 1);
  }
  const ReferencePath& piece = pieces_[piece_];
  error_ = frenetError(piece, s_, pose);
  if (mode_ == FollowMode::Drive) {
    // Fallback rules (see the header). The lateral rule compares with the best |y1| since the
    // law took over, so an approach from far away is left alone but a drift away is caught.
    min_abs_y1_ = std::min(min_abs_y1_, std::abs(error_.y1));
    if (s_ >= progress_s_ + controller_.fallback_progress_min_m) {
      progress_s_ = s_;
      progress_t_ = time_s_;
    }
    FallbackReason reason = FallbackReason::None;
    if (std::abs(error_.theta) > controller_.fallback_heading_rad) {
      reason = FallbackReason::Heading;
    } else if (std::abs(error_.y1) > controller_.fallback_lateral_m &&
               std::abs(error_.y1) > min_abs_y1_ + controller_.fallback_lateral_m) {
      reason = FallbackReason::Lateral;
    } else if (time_s_ - progress_t_ > controller_.fallback_progress_window_s) {
      reason = FallbackReason::NoProgress;
    }
    if (reason != FallbackReason::None) {
      startFallback(reason, pose);
      error_ = frenetError(piece, s_, pose);
    }
  }
  if (mode_ == FollowMode::TurnOnSpot) {
    const double target = pathFrame(piece, s_).heading +
                          approachAngle(error_.y1, robot_.cruise_speed_mps, controller_);
    const double err = wrapAngle(target - pose.theta);
    if (std::abs(err) > controller_.align_tolerance_rad) {
      // Never overshoot within a tick; the wheels stay within V_m.
      double rate = std::min({controller_.turn_rate_radps, std::abs(err) / dt_s,
                              robot_.max_wheel_speed_mps / robot_.half_axle_m});
      rate = err < 0.0 ? -rate : rate;
      stats_.turn_time_s += dt_s;
      time_s_ += dt_s;
      return {twistToWheels({0.0, rate}, robot_.half_axle_m), FollowMode::TurnOnSpot, false};
    }
    resumeLaw(pose);
  }
  // Drive: the law at the current target, then advance the target.
  const double u = endSpeed(robot_.cruise_speed_mps, piece.length() - s_ - error_.s1, controller_);
  law_ = pathFollowingLaw(error_, pathFrame(piece, s_).curvature, u, controller_, robot_);
  if (law_.lambda < 1.0) ++stats_.saturated_ticks;
  s_ += law_.s_dot * dt_s;
  stats_.drive_time_s += dt_s;
  time_s_ += dt_s;
  return {law_.wheels, FollowMode::Drive, false};
}

}  // namespace exsim
