#include "sim/simulation.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <utility>

#include "grid/error.h"
#include "grid/map_io.h"
#include "planning/path_smoothing.h"
#include "robot/contact.h"
#include "robot/diff_drive.h"
#include "robot/path_follower.h"
#include "sim/motion_guard.h"

namespace exsim {

const char* runStatusName(RunStatus s) {
  switch (s) {
    case RunStatus::Running:
      return "running";
    case RunStatus::Complete:
      return "complete";
    case RunStatus::Timeout:
      return "timeout";
    case RunStatus::Stuck:
      return "stuck";
    case RunStatus::Finished:
      return "finished";
  }
  return "unknown";
}

const char* robotModeName(RobotMode m) {
  switch (m) {
    case RobotMode::Stopped:
      return "stopped";
    case RobotMode::Driving:
      return "driving";
    case RobotMode::Turning:
      return "turning";
  }
  return "unknown";
}

namespace {

using Clock = std::chrono::steady_clock;

double seconds(Clock::duration d) {
  return std::chrono::duration<double>(d).count();
}

std::string fmt(const char* f, double a, double b = 0.0) {
  char buf[96];
  std::snprintf(buf, sizeof buf, f, a, b);
  return buf;
}

}  // namespace

std::shared_ptr<const World> loadWorld(const std::string& name_or_path, const MapOptions& options) {
  MapLoadOptions lo;
  lo.resolution_m = options.resolution_m;
  lo.unknown_as = options.unknown_as == "free" ? UnknownAs::Free : UnknownAs::Occupied;
  LoadedMap m = loadMap(name_or_path, lo);
  return World::prepare(m.name, m.source, std::move(m.truth));
}

Simulation::Simulation(std::shared_ptr<const World> world, const SimConfig& config,
                       std::unique_ptr<Strategy> strategy, Pose2 start, RecordOptions record)
    : world_(std::move(world)),
      config_(config),
      strategy_(std::move(strategy)),
      record_(record),
      scanner_(config.scanner),
      knowledge_(world_->truth.geometry(), config.mapping()),
      follower_(config.robot, config.controller),
      start_(start),
      pose_(start) {
  config_.validate();
  const GridGeometry& g = world_->truth.geometry();
  const Cell sc = g.toCell(start.x, start.y);
  if (!g.contains(sc) || world_->truth.at(sc) != CellState::Free) {
    throw InputError(fmt("start (%.3f, %.3f) is not in a free cell of the map", start.x, start.y));
  }
  if (discOverlapsOccupied(world_->truth, {start.x, start.y}, config_.robot.radius_m)) {
    throw InputError(fmt("start (%.3f, %.3f) is too close to an obstacle for the robot's radius",
                         start.x, start.y));
  }
  dt_ = scanner_.beamPeriod();
  start_component_ = world_->component.at(sc);
  start_component_size_ = world_->component_size[static_cast<std::size_t>(start_component_)];
  progress_anchor_ = {start.x, start.y};
  in_start_component_.resize(world_->component.size());
  for (std::size_t i = 0; i < in_start_component_.size(); ++i)
    in_start_component_[i] = world_->component[i] == start_component_ ? 1 : 0;
  const int side = knowledge_.blockSideCells();
  if (side > 0) {
    const auto nb = static_cast<std::size_t>(knowledge_.blocksX()) *
                    static_cast<std::size_t>(knowledge_.blocksY());
    component_free_in_block_.assign(nb, 0);
    for (int y = 0; y < g.height; ++y) {
      for (int x = 0; x < g.width; ++x) {
        const std::size_t b =
            static_cast<std::size_t>(y / side) * static_cast<std::size_t>(knowledge_.blocksX()) +
            static_cast<std::size_t>(x / side);
        component_free_in_block_[b] += in_start_component_[g.index({x, y})];
      }
    }
  }
  // The search's distance field is allocated (and first touched) here, with the map, not
  // inside the first plan.
  search_.begin(g.width, g.height);
  if (record_.trajectory_decimation < 1) record_.trajectory_decimation = 1;
  // Every strategy begins with a stationary full revolution.
  startScan(false);
}

void Simulation::startScan(bool is_stop) {
  scan_beams_left_ = scanner_.beamsPerRevolution();
  has_goal_ = false;
  path_ = ReferencePath();
  if (is_stop) {
    ++metrics_.stops;
    // Why the robot stops: at its goal, or held by the motion guard just short of it.
    std::string detail = fmt("x=%.3f y=%.3f", pose_.x, pose_.y);
    if (held_near_goal_event_ && !goal_reached_event_)
      detail += fmt(" held %.2f m before the goal", held_before_goal_m_);
    events_.push_back({time_s_, "stop", detail});
  }
  events_.push_back({time_s_, "scan_start", is_stop ? "at goal" : "initial"});
}

void Simulation::setManualCommand(double forward_mps, double turn_rate_rps) {
  manual_forward_ = forward_mps;
  manual_turn_ = turn_rate_rps;
}

void Simulation::finishManual() {
  manual_finish_ = true;
}

void Simulation::end(RunStatus status) {
  status_ = status;
  metrics_.exploration_time_s = time_s_;
  metrics_.coverage = coverage();
  metrics_.swept_coverage = sweptCoverage();
  metrics_.explored_area_m2 = static_cast<double>(knowledge_.freeCount()) *
                              std::pow(world_->truth.geometry().resolution, 2);
  metrics_.fallbacks = follower_.stats().fallbacks;
  events_.push_back({time_s_, "end", runStatusName(status)});
  recordTimeline();
}

double Simulation::sweptCoverage() const {
  if (component_free_in_block_.empty() || start_component_size_ == 0) return coverage();
  // A block is swept from its first known cell on: add the blocks swept since last time.
  const std::vector<std::uint32_t>& log = knowledge_.sweptBlocks();
  for (; swept_blocks_seen_ < log.size(); ++swept_blocks_seen_)
    swept_free_cells_ += component_free_in_block_[log[swept_blocks_seen_]];
  return static_cast<double>(swept_free_cells_) / static_cast<double>(start_component_size_);
}

double Simulation::coverage() const {
  return start_component_size_ == 0 ? 0.0
                                    : static_cast<double>(known_free_in_component_) /
                                          static_cast<double>(start_component_size_);
}

void Simulation::recordTimeline() {
  TimelineSample s;
  s.t = time_s_;
  s.path_length_m = metrics_.path_length_m;
  s.explored_area_m2 = static_cast<double>(knowledge_.freeCount()) *
                       std::pow(world_->truth.geometry().resolution, 2);
  s.coverage = coverage();
  s.swept_coverage = sweptCoverage();
  s.frontier_cells = knowledge_.frontierCells().size();
  timeline_.push_back(s);
}

void Simulation::plan(ReplanReason reason) {
  const auto t0 = Clock::now();
  ++metrics_.replans;
  ++metrics_.replans_by_reason[static_cast<std::size_t>(reason)];
  const GridGeometry& g = knowledge_.geometry();
  if (knowledge_.anyValidFrontier(&valid_frontier_hint_)) {
    // The previous goal distance bounds the first attempt of the search.
    const bool had_goal = last_plan_.found;
    const FrontierSearchHint hint{last_plan_.start, last_plan_.distance_m / g.resolution};
    last_plan_ = closestFrontier(knowledge_, g.toCell(pose_.x, pose_.y), search_, config_.search,
                                 had_goal ? &hint : nullptr);
  } else {
    // No valid frontier anywhere: the search would settle the whole component (the largest
    // searches of a run, at its end) only to find none. Same outcome, without the search.
    last_plan_ = FrontierSearchResult{};
    last_plan_.status = FrontierSearchStatus::NoReachableFrontier;
    last_plan_.robot_cell = last_plan_.start = g.toCell(pose_.x, pose_.y);
    search_.begin(g.width, g.height);  // no stale field for the viewer
  }
  const FrontierSearchResult& r = last_plan_;
  metrics_.planning_cells_settled += static_cast<std::int64_t>(r.cells_settled);
  has_goal_ = false;
  path_ = ReferencePath();
  grid_path_.clear();
  if (r.found) {
    has_goal_ = true;
    goal_ = r.goal;
    goal_frontier_ = r.frontier;
    grid_path_ = r.path;
    path_ =
        smoothPath(r.path, knowledge_, config_.search.cross_thin_unknown, config_.smoothing).path;
    if (path_.empty()) {
      // A one-cell path: the robot is at its goal already; aim at the goal cell's centre.
      const Vec2 c = g.cellCenter(r.goal);
      path_.lineTo({pose_.x, pose_.y}, c);
    }
    follower_.setPath(path_, pose_);
    if (turn_first_) follower_.turnToPath(pose_);
    turn_first_ = false;
    checked_blocked_version_ = knowledge_.blockedVersion();
    path_cells_.clear();
    for (double s = 0.0; s <= path_.length(); s += g.resolution) {
      const Vec2 p = path_.sample(s).position;
      const Cell c = g.toCell(p.x, p.y);
      const auto i = g.contains(c) ? static_cast<std::uint32_t>(g.index(c)) : 0xFFFFFFFFu;
      if (path_cells_.empty() || path_cells_.back().index != i) path_cells_.push_back({i, s});
    }
    events_.push_back({time_s_, "replan",
                       std::string(replanReasonName(reason)) +
                           fmt(" goal=%.3f,%.3f", g.cellCenter(r.goal).x, g.cellCenter(r.goal).y)});
  } else if (r.status == FrontierSearchStatus::NoReachableFrontier && !scanned_here_) {
    // Before declaring the map explored, look once more with a full stationary turn from
    // here: a moving scanner leaves gaps that one revolution in place may still open.
    events_.push_back(
        {time_s_, "replan", std::string(replanReasonName(reason)) + " none reachable: final scan"});
    scan_beams_left_ = scanner_.beamsPerRevolution();
    events_.push_back({time_s_, "final_scan_start", ""});
  } else if (r.status == FrontierSearchStatus::NoReachableFrontier) {
    // No valid frontier is reachable: exploration is complete.
    events_.push_back({time_s_, "replan",
                       std::string(replanReasonName(reason)) + " no reachable valid frontier"});
    metrics_.planning_wall_s += seconds(Clock::now() - t0);
    follower_.clearPath();
    end(RunStatus::Complete);
    return;
  } else {
    events_.push_back(
        {time_s_, "replan", std::string(replanReasonName(reason)) + " robot not in C-space"});
  }
  metrics_.planning_wall_s += seconds(Clock::now() - t0);
}

bool Simulation::goalFrontierExplored() {
  const GridGeometry& g = knowledge_.geometry();
  if (knowledge_.isValidFrontier(g.index(goal_frontier_))) return false;
  // The cell is explored; the frontier region it belonged to may not be: aim at the valid
  // frontier cell nearest to it within the region radius (ties: the smaller dy, then dx), if
  // any. Rows by distance from the cell's, each only as wide as can still beat the best, so
  // the common case (a valid cell a few cells away) reads a few short rows.
  const int r = static_cast<int>(std::floor(config_.search.goal_region_m / g.resolution + 1e-9));
  const long long r2 = static_cast<long long>(r) * r;
  long long best = r2;  // the largest squared distance still acceptable
  int best_dy = 0, best_dx = 0;
  Cell found{-1, -1};
  const int shift = KnowledgeMap::kCandidateBlockShift;
  for (int a = 0; a <= r && static_cast<long long>(a) * a <= best; ++a) {
    for (const int dy : {-a, a}) {
      if (a == 0 && dy > 0) break;
      const int y = goal_frontier_.y + dy;
      if (y < 0 || y >= g.height) continue;
      const long long dy2 = static_cast<long long>(dy) * dy;
      if (dy2 > best) continue;
      const int xr = std::min(isqrtFloor(best - dy2), r);
      for (int dx = -xr; dx <= xr; ++dx) {
        const int x = goal_frontier_.x + dx;
        if (x < 0 || x >= g.width) continue;
        // Valid cells are candidates: skip the rest of a candidate block that holds none.
        if (knowledge_.candidatesInBlock(x >> shift, y >> shift) == 0) {
          dx += ((x >> shift) << shift) + (1 << shift) - 1 - x;
          continue;
        }
        const long long d2 = static_cast<long long>(dx) * dx + dy2;
        if (d2 > best) continue;
        if (found.x >= 0 && d2 == best && (dy > best_dy || (dy == best_dy && dx > best_dx)))
          continue;
        const Cell c{x, y};
        const std::size_t i = g.index(c);
        const std::uint8_t p = knowledge_.passage(i);
        if ((p & (KnowledgeMap::kPassFrontier | KnowledgeMap::kPassRuleFailed)) !=
            KnowledgeMap::kPassFrontier)
          continue;
        if (knowledge_.isValidFrontier(i)) {
          best = d2;
          best_dy = dy, best_dx = dx;
          found = c;
        }
      }
    }
  }
  if (found.x < 0) return true;
  goal_frontier_ = found;
  return false;
}

bool Simulation::pathBlocked() {
  if (!has_goal_ || knowledge_.blockedVersion() == checked_blocked_version_) return false;
  checked_blocked_version_ = knowledge_.blockedVersion();
  // Only the part still ahead matters: the cells from the one holding the target on.
  const double ahead = follower_.abscissa();
  auto it = std::upper_bound(path_cells_.begin(), path_cells_.end(), ahead,
                             [](double s, const PathCell& c) { return s < c.s; });
  if (it != path_cells_.begin()) --it;
  for (; it != path_cells_.end(); ++it) {
    if (it->index == 0xFFFFFFFFu ||
        !plannerTraversable(knowledge_, it->index, config_.search.cross_thin_unknown))
      return true;
  }
  return false;
}

const DiscCells& Simulation::bodyNow() {
  if (body_now_.center.x != pose_.x || body_now_.center.y != pose_.y || body_now_.rows.empty())
    discCells(world_->truth.geometry(), {pose_.x, pose_.y}, config_.robot.radius_m, body_now_);
  return body_now_;
}

const DiscCells& Simulation::bodyNext(const Pose2& next) {
  if (next.x == pose_.x && next.y == pose_.y) return bodyNow();
  if (body_next_.center.x != next.x || body_next_.center.y != next.y || body_next_.rows.empty())
    discCellsNear(world_->truth.geometry(), {next.x, next.y}, config_.robot.radius_m, bodyNow(),
                  body_next_);
  return body_next_;
}

GuardVerdict Simulation::guardHolds(const Pose2& next) {
  const bool translates = next.x != pose_.x || next.y != pose_.y;
  GuardVerdict verdict = GuardVerdict::Clear;
  if (config_.guard.enabled && !strategy_->manual() && translates) {
    const int sliver = sliverCells(config_.guard, knowledge_.geometry().resolution);
    const DiscCells& now = bodyNow();
    const DiscCells& to = bodyNext(next);
    const bool same_motion = held_runs_valid_ && held_from_.x == now.center.x &&
                             held_from_.y == now.center.y && held_to_.x == to.center.x &&
                             held_to_.y == to.center.y;
    if (same_motion) {
      verdict = checkCovered(knowledge_, held_runs_, sliver);
    } else {
      verdict = checkMotion(knowledge_, now, to, sliver);
      held_runs_valid_ = verdict != GuardVerdict::Clear;
      if (held_runs_valid_) {
        newlyCoveredRuns(now, to, held_runs_);
        held_from_ = now.center;
        held_to_ = to.center;
      }
    }
    if (released_left_m_ > 0.0) {
      released_left_m_ -= std::hypot(next.x - pose_.x, next.y - pose_.y);
      if (verdict == GuardVerdict::Unknown) verdict = GuardVerdict::Clear;
    }
  }
  const double release_s = config_.guard.release_after_s > 0.0
                               ? config_.guard.release_after_s
                               : 1.25 * scanner_.beamsPerRevolution() * dt_;
  if (verdict == GuardVerdict::Unknown && holding_ && time_s_ - hold_since_s_ >= release_s) {
    // The scanner has not seen these cells for a while from here: it cannot (a narrow field
    // of view, a minimum range), so waiting longer would not help.
    events_.push_back({time_s_, "hold_released", fmt("after %.2f s", time_s_ - hold_since_s_)});
    verdict = GuardVerdict::Clear;
    released_left_m_ = config_.robot.radius_m;
  }
  if (verdict == GuardVerdict::Clear) {
    // Rotations and stops keep a hold going; only a motion that is let through ends it.
    if (translates) holding_ = false;
    return GuardVerdict::Clear;
  }
  if (!holding_) {
    holding_ = true;
    hold_since_s_ = time_s_;
    ++metrics_.holds;
    events_.push_back({time_s_, "hold",
                       std::string(guardVerdictName(verdict)) +
                           (has_goal_ ? fmt(" %.2f m before the goal",
                                            std::max(0.0, path_.length() - follower_.abscissa()))
                                      : std::string())});
  }
  metrics_.time_held_s += dt_;
  if (verdict == GuardVerdict::Obstacle) guard_blocked_event_ = turn_first_ = true;
  if (verdict == GuardVerdict::Unknown && has_goal_ &&
      path_.length() - follower_.abscissa() <= 2.0 * config_.robot.radius_m) {
    held_near_goal_event_ = true;
    held_before_goal_m_ = std::max(0.0, path_.length() - follower_.abscissa());
  }
  return verdict;
}

bool Simulation::step() {
  if (status_ != RunStatus::Running) return false;
  const auto wall0 = Clock::now();

  // 1. Scan: one beam, then the map, frontiers and C-space.
  // Traced and applied in one pass (KnowledgeMap::scanBeam: the same cells as the scanner's
  // trace followed by applyBeam), which lists the cells it made free.
  newly_free_.clear();
  beam_fired_ = false;
  if (scanner_.fires(beam_index_)) {
    ++metrics_.beams;
    const BeamResult r = knowledge_.scanBeam(world_->truth, {pose_.x, pose_.y},
                                             pose_.theta + scanner_.beamAngle(beam_index_),
                                             config_.scanner, &newly_free_);
    for (const std::uint32_t i : newly_free_) known_free_in_component_ += in_start_component_[i];
    if (r.changed > 0) last_progress_s_ = time_s_;
    beam_fired_ = r.visited > 0;
    beam_end_ = r.end;
  }
  ++beam_index_;
  if (scan_beams_left_ > 0 && --scan_beams_left_ == 0) {
    scan_finished_event_ = true;
    scanned_here_ = true;
    events_.push_back({time_s_, "scan_end", ""});
  }

#ifdef EXSIM_VALIDATE
  for (const std::uint32_t i : newly_free_) {
    if (world_->truth[i] != CellState::Free)
      throw std::logic_error("validation: a known-free cell is occupied in the truth");
  }
#endif

  // 2. Decide.
  if (strategy_->manual()) {
    if (manual_finish_) {
      end(RunStatus::Finished);
      return false;
    }
  } else if (scan_beams_left_ == 0) {
    StrategyEvents ev;
    ev.scan_finished = scan_finished_event_;
    ev.goal_reached = goal_reached_event_;
    ev.contact = contact_event_;
    ev.follow_failed = follow_failed_event_;
    ev.path_blocked = pathBlocked() || guard_blocked_event_;
    ev.goal_explored = has_goal_ && strategy_->watchesGoalFrontier() && goalFrontierExplored();
    ev.idle = !has_goal_ && !ev.scan_finished && !ev.goal_reached;
    ev.held_near_goal = held_near_goal_event_;
    const StrategyAction action = strategy_->decide({knowledge_, pose_, time_s_, ev});
    if (action == StrategyAction::Replan) {
      const ReplanReason reason =
          initial_scan_ ? ReplanReason::Initial : strategy_->replanReason(ev);
      initial_scan_ = false;
      plan(reason);
      if (status_ != RunStatus::Running) {
        metrics_.wall_s += seconds(Clock::now() - wall0);
        return false;
      }
    } else if (action == StrategyAction::StopAndScan) {
      startScan(true);
    }
    scan_finished_event_ = goal_reached_event_ = contact_event_ = follow_failed_event_ = false;
    guard_blocked_event_ = held_near_goal_event_ = false;
  }

  // 3. Control.
  FollowCommand cmd;
  bool followed = false;
  WheelSpeeds wheels{0.0, 0.0};
  RobotMode mode = RobotMode::Stopped;
  if (strategy_->manual()) {
    wheels = twistToWheels({manual_forward_, manual_turn_}, config_.robot.half_axle_m);
    mode =
        std::abs(wheels.left + wheels.right) < 1e-9 && std::abs(wheels.left - wheels.right) > 1e-9
            ? RobotMode::Turning
            : (std::abs(wheels.left) + std::abs(wheels.right) > 1e-9 ? RobotMode::Driving
                                                                     : RobotMode::Stopped);
  } else if (backup_left_m_ > 0.0) {
    // Bumper reflex after a contact: back off straight a little before following again, so
    // the body can leave the obstacle it touched (the scanner maps it meanwhile).
    const double v = -0.5 * config_.robot.cruise_speed_mps;
    wheels = {v, v};
    mode = RobotMode::Driving;
    backup_left_m_ -= std::abs(v) * dt_;
  } else if (scan_beams_left_ == 0 && has_goal_) {
    cmd = follower_.step(pose_, dt_);
    followed = true;
    wheels = cmd.wheels;
    mode = cmd.mode == FollowMode::TurnOnSpot ? RobotMode::Turning
           : cmd.mode == FollowMode::Drive    ? RobotMode::Driving
                                              : RobotMode::Stopped;
  }

  // 4. Move, and check the body against the truth.
  // The wheel bounds (and the optional acceleration bound) apply to every command.
  wheels = limitWheelSpeeds(wheels, wheels_, config_.robot, dt_);
  Pose2 next = integrateTwist(pose_, wheelsToTwist(wheels, config_.robot.half_axle_m), dt_);
  if (const GuardVerdict held = guardHolds(next); held != GuardVerdict::Clear) {
    // Held: the command is not carried out, so the follower takes its tick back. Next to a
    // known obstacle the robot backs off as after a contact (a virtual bumper) and replans;
    // a hold while backing ends the reflex.
    if (followed) follower_.undoLastStep();
    followed = false;
    backup_left_m_ = held == GuardVerdict::Obstacle && backup_left_m_ <= 0.0
                         ? config_.limits.contact_backoff_m
                         : 0.0;
    wheels = {0.0, 0.0};
    mode = RobotMode::Stopped;
    next = pose_;
  }
  if (followed) {
    if (cmd.finished && !goal_reached_event_) {
      goal_reached_event_ = true;
      events_.push_back({time_s_, "goal_reached", fmt("x=%.3f y=%.3f", pose_.x, pose_.y)});
    }
    if (follower_.stats().fallbacks != last_fallbacks_) {
      last_fallbacks_ = follower_.stats().fallbacks;
      events_.push_back({time_s_, "fallback", toString(follower_.lastFallback())});
    }
  }
  // The body at 'pose_' touches nothing (the start is checked, and the robot only moves to
  // poses that pass), so only the cells the motion newly covers can make a contact.
  // Far from every obstacle (most ticks), the truth's clearance rules a contact out at once.
  if (!world_->discSurelyClear({next.x, next.y}, config_.robot.radius_m) &&
      discNewlyOverlapsOccupied(world_->truth, bodyNow(), bodyNext(next))) {
    // The body would touch the truth: the robot stays where it is. One contact is counted
    // (and one replan forced) per episode; the episode ends once the robot moves freely.
    if (!in_contact_) {
      ++metrics_.contacts;
      contact_event_ = true;
      events_.push_back({time_s_, "contact", fmt("x=%.3f y=%.3f", next.x, next.y)});
    }
    // A contact while backing off ends the reflex; a contact while driving starts one.
    backup_left_m_ = backup_left_m_ > 0.0 ? 0.0 : config_.limits.contact_backoff_m;
    in_contact_ = true;
    wheels = {0.0, 0.0};
    mode = RobotMode::Stopped;
  } else {
    const double u = 0.5 * (wheels.left + wheels.right);
    metrics_.path_length_m += std::abs(u) * dt_;
    if (std::abs(u) > 1e-9) {
      in_contact_ = false;
      scanned_here_ = false;
    }
    if (next.x != pose_.x || next.y != pose_.y) std::swap(body_now_, body_next_);
    pose_ = next;
  }
  wheels_ = wheels;
  metrics_.max_wheel_speed_mps =
      std::max({metrics_.max_wheel_speed_mps, std::abs(wheels.left), std::abs(wheels.right)});
  mode_ = mode;
  (mode == RobotMode::Driving   ? metrics_.time_driving_s
   : mode == RobotMode::Turning ? metrics_.time_turning_s
                                : metrics_.time_stopped_s) += dt_;
  if (record_.trajectory && tick_ % record_.trajectory_decimation == 0) {
    trajectory_.push_back({time_s_, pose_, wheels.left, wheels.right, mode});
  }
  ++tick_;
  time_s_ = static_cast<double>(tick_) * dt_;
  metrics_.exploration_time_s = time_s_;

  if (std::hypot(pose_.x - progress_anchor_.x, pose_.y - progress_anchor_.y) > 0.25) {
    progress_anchor_ = {pose_.x, pose_.y};
    last_progress_s_ = time_s_;
  }
  if (time_s_ + 1e-9 >= next_timeline_s_) {
    recordTimeline();
    next_timeline_s_ += config_.limits.timeline_period_s;
  }
  metrics_.wall_s += seconds(Clock::now() - wall0);
  if (time_s_ >= config_.limits.time_limit_s) {
    end(RunStatus::Timeout);
  } else if (!strategy_->manual() && time_s_ - last_progress_s_ >= config_.limits.stuck_time_s) {
    end(RunStatus::Stuck);
  }
  return status_ == RunStatus::Running;
}

RunResult Simulation::summary() const {
  RunResult r;
  r.strategy = strategy_->id();
  r.map = world_->name;
  r.start = start_;
  r.status = status_;
  r.metrics = metrics_;
  r.metrics.fallbacks = follower_.stats().fallbacks;
  return r;
}

RunResult Simulation::result() const {
  RunResult r = summary();
  r.trajectory = trajectory_;
  r.timeline = timeline_;
  r.events = events_;
  return r;
}

RunResult Simulation::run() {
  while (step()) {
  }
  RunResult r = summary();
  r.trajectory = std::move(trajectory_);
  r.timeline = std::move(timeline_);
  r.events = std::move(events_);
  return r;
}

}  // namespace exsim
