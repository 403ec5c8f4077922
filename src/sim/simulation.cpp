#include "sim/simulation.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <utility>

#include "grid/error.h"
#include "grid/map_io.h"
#include "mapping/frontier_regions.h"
#include "planning/path_smoothing.h"
#include "robot/contact.h"
#include "robot/diff_drive.h"
#include "robot/path_follower.h"
#include "sim/goal_context.h"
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

// 1 for the cells whose centre lies inside the polygon (even-odd rule), row by row.
std::vector<std::uint8_t> polygonMask(const GridGeometry& g, const std::vector<Vec2>& poly) {
  std::vector<std::uint8_t> mask(g.size(), 0);
  std::vector<double> xs;
  for (int y = 0; y < g.height; ++y) {
    const double py = g.origin_y + (y + 0.5) * g.resolution;
    xs.clear();
    for (std::size_t k = 0; k < poly.size(); ++k) {
      const Vec2 a = poly[k], b = poly[(k + 1) % poly.size()];
      if ((a.y <= py) == (b.y <= py)) continue;
      xs.push_back(a.x + (py - a.y) * (b.x - a.x) / (b.y - a.y));
    }
    std::sort(xs.begin(), xs.end());
    for (std::size_t k = 0; k + 1 < xs.size(); k += 2) {
      // Cells whose centre x lies in [xs[k], xs[k+1]), clamped to the grid in floating point
      // first (an area may reach far beyond the map).
      auto column = [&](double wx) {
        const double c = std::ceil((wx - g.origin_x) / g.resolution - 0.5);
        return static_cast<int>(std::clamp(c, -1.0, static_cast<double>(g.width) + 1.0));
      };
      const int x0 = std::max(0, column(xs[k]));
      const int x1 = std::min(g.width - 1, column(xs[k + 1]) - 1);
      for (int x = x0; x <= x1; ++x) mask[g.index({x, y})] = 1;
    }
  }
  return mask;
}

std::string fmt(const char* f, double a, double b = 0.0) {
  char buf[256];
  std::snprintf(buf, sizeof buf, f, a, b);
  return buf;
}

}  // namespace

std::shared_ptr<const World> loadWorld(const std::string& name_or_path, const MapOptions& options,
                                       double auto_max_cell_m) {
  const bool automatic = options.resolution_m == MapOptions::kAutoResolution;
  MapLoadOptions lo;
  lo.resolution_m = automatic ? MapOptions::kNativeResolution : options.resolution_m;
  lo.unknown_as = options.unknown_as == "free" ? UnknownAs::Free : UnknownAs::Occupied;
  LoadedMap m = loadMap(name_or_path, lo);
  const double native = m.truth.geometry().resolution;
  if (automatic) {
    const double res =
        autoSimResolution(native, m.truth.size(), auto_max_cell_m, options.auto_max_cells);
    if (res != native) m.truth = resample(m.truth, res);
  }
  return World::prepare(m.name, m.source, std::move(m.truth), native);
}

std::shared_ptr<const World> loadWorld(const std::string& name_or_path, const SimConfig& config) {
  return loadWorld(name_or_path, config.map, config.autoMaxCellM());
}

Simulation::Simulation(std::shared_ptr<const World> world, const SimConfig& config,
                       std::unique_ptr<Strategy> strategy, Pose2 start, RecordOptions record)
    : world_(std::move(world)),
      config_(config),
      strategy_(std::move(strategy)),
      record_(record),
      scanner_(config.scanner),
      knowledge_(world_->truth.geometry(), config.mapping(world_->truth.geometry().resolution)),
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
  progress_anchor_ = {start.x, start.y};
  // The start's component and the reachable observable cells are the world's (shared by
  // every run from that component); a run with an exploration area keeps its own copies,
  // cut to the area.
  start_component_ = world_->cachedComponent(sc);
  start_component_size_ = start_component_->size;
  in_start_component_ = &start_component_->mask;
  reachable_ =
      world_->cachedReachable(sc, config_.mapping().robot_radius_m, config_.scanner.max_range_m);
  in_observable_ = &reachable_->observable;
  observable_size_ = reachable_->observable_cells;
  // The exploration area: goals only inside, coverage counted inside.
  if (const std::vector<Vec2> area = config_.exploration.areaPolygon(); !area.empty()) {
    in_area_ = polygonMask(g, area);
    goal_allowed_ = in_area_;
    const BitMask in_area(in_area_);
    own_component_ = start_component_->mask;
    own_component_ &= in_area;
    own_observable_ = reachable_->observable;
    own_observable_ &= in_area;
    start_component_size_ = own_component_.count();
    observable_size_ = own_observable_.count();
    in_start_component_ = &own_component_;
    in_observable_ = &own_observable_;
  }
  metrics_.reachable_area_m2 = static_cast<double>(observable_size_) * g.resolution * g.resolution;
  // The run's random generator (random selectors, sampled candidates): from the strategy's
  // seed parameter, if it has one, and the start pose, so that each start draws anew.
  {
    std::uint64_t seed = 0x9E3779B97F4A7C15ull;
    if (const auto it = config_.strategies.find(strategy_->id()); it != config_.strategies.end()) {
      if (const auto v = it->second.values.find("seed"); v != it->second.values.end())
        seed ^= static_cast<std::uint64_t>(v->second);
    }
    for (const double d : {start.x, start.y, start.theta}) {
      std::uint64_t bits;
      std::memcpy(&bits, &d, sizeof bits);
      seed = (seed ^ bits) * 0x100000001B3ull;
    }
    rng_.seed(seed);
  }
  gain_cache_.reset(config_.scanner.max_range_m);
  const int side = knowledge_.blockSideCells();
  if (side > 0) {
    const auto nb = static_cast<std::size_t>(knowledge_.blocksX()) *
                    static_cast<std::size_t>(knowledge_.blocksY());
    component_free_in_block_.assign(nb, 0);
    observable_in_block_.assign(nb, 0);
    // Each block's cells on each row are one range of bits.
    for (int y = 0; y < g.height; ++y) {
      const std::size_t row = static_cast<std::size_t>(y) * static_cast<std::size_t>(g.width);
      std::size_t b =
          static_cast<std::size_t>(y / side) * static_cast<std::size_t>(knowledge_.blocksX());
      for (int x0 = 0; x0 < g.width; x0 += side, ++b) {
        const std::size_t lo = row + static_cast<std::size_t>(x0);
        const std::size_t hi = row + static_cast<std::size_t>(std::min(g.width, x0 + side));
        component_free_in_block_[b] +=
            static_cast<std::uint32_t>(in_start_component_->countRange(lo, hi));
        observable_in_block_[b] += static_cast<std::uint32_t>(in_observable_->countRange(lo, hi));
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
  if (returning_) {
    // The exploration was complete; the way home is reported apart (even if cut short).
    if (status != RunStatus::Complete)
      events_.push_back({time_s_, "return_incomplete", runStatusName(status)});
    status_ = status = RunStatus::Complete;
    metrics_.return_time_s = time_s_ - completed_time_s_;
    metrics_.return_path_m = metrics_.path_length_m - completed_path_m_;
    metrics_.exploration_time_s = completed_time_s_;
    metrics_.path_length_m = completed_path_m_;
  }
  metrics_.coverage = coverage();
  metrics_.swept_coverage = sweptCoverage();
  metrics_.coverage_reachable = coverageReachable();
  metrics_.swept_coverage_reachable = sweptCoverageReachable();
  metrics_.explored_area_m2 = static_cast<double>(knowledge_.freeCount()) *
                              std::pow(world_->truth.geometry().resolution, 2);
  metrics_.fallbacks = follower_.stats().fallbacks;
  events_.push_back({time_s_, "end",
                     std::string(runStatusName(status)) +
                         (status == RunStatus::Stuck ? ": " + stuck_reason_ : std::string())});
  recordTimeline();
}

// An operator run ends by itself once no valid frontier is reachable, as a strategy's does;
// not during a scan (the first one starts from a nearly empty map). A robot touching a wall
// stands on a cell outside the C-space, and a search from a nearby cell may start in a pocket:
// only a search from the robot's own cell counts. And the C-space of a half-seen doorway can be
// closed where the operator sees a way through: only kManualFrontierMissesToEnd failures in a
// row, kManualFrontierCheckPeriod_s apart, end the run.
void Simulation::checkManualFrontiersLeft() {
  constexpr double kManualFrontierCheckPeriod_s = 1.0;
  constexpr int kManualFrontierMissesToEnd = 5;
  if (scanning() || time_s_ + 1e-9 < manual_next_check_s_) return;
  manual_next_check_s_ = time_s_ + kManualFrontierCheckPeriod_s;
  const GridGeometry& g = knowledge_.geometry();
  const FrontierSearchResult r =
      closestFrontier(knowledge_, g.toCell(pose_.x, pose_.y), search_, config_.search, nullptr,
                      goal_allowed_.empty() ? nullptr : goal_allowed_.data());
  if (r.status != FrontierSearchStatus::NoReachableFrontier || r.start_relocated) {
    manual_frontier_misses_ = 0;
    return;
  }
  if (++manual_frontier_misses_ < kManualFrontierMissesToEnd) return;
  no_frontier_left_ = true;
  events_.push_back(
      {time_s_, "no_frontier_left", std::to_string(r.cells_settled) + " cells searched"});
}

std::string Simulation::diagnoseStuck() {
  const GridGeometry& g = knowledge_.geometry();
  const double idle_s = time_s_ - last_progress_s_;
  const std::string at = fmt("at (%.2f, %.2f)", pose_.x, pose_.y);
  // The robot's own place first: nowhere to plan from is the most basic reason.
  const Cell robot = g.toCell(pose_.x, pose_.y);
  if (planStart().x < 0) {
    // How much room the truth gives the robot here, by its clearance (the truth is known to
    // the simulation, not to the robot): the C-space needs more than the body.
    const double clearance = g.contains(robot) ? world_->exactClearanceM(robot) : 0.0;
    const double reach_m = startSearchRadiusCells(knowledge_, config_.search) * g.resolution;
    return fmt("the robot is outside the C-space: no known free cell within %.2f m keeps "
               "%.2f m from every known obstacle",
               reach_m, knowledge_.config().robot_radius_m) +
           fmt(" (the map leaves %.2f m here) ", clearance) + at;
  }
  if (holding_) {
    return fmt("the motion guard has held the robot for %.0f s", time_s_ - hold_since_s_) + " " +
           at + " and no beam reveals the cells it waits for";
  }
  if (has_goal_) {
    const Vec2 t = g.cellCenter(goal_frontier_);
    return fmt("no new cell and no 0.25 m of motion for %.0f s on the way to the goal %.2f m "
               "away ",
               idle_s, std::hypot(t.x - pose_.x, t.y - pose_.y)) +
           at;
  }
  // No goal and no plan: count what the search reaches (the reachable C-space).
  const FrontierSearchResult r =
      closestFrontier(knowledge_, robot, search_, config_.search, nullptr,
                      goal_allowed_.empty() ? nullptr : goal_allowed_.data());
  if (r.found)
    return fmt("no goal for %.0f s though a valid frontier is %.2f m away ", idle_s, r.distance_m) +
           at;
  return fmt("no goal for %.0f s: the robot's C-space component has %.0f reachable cells and "
             "no valid frontier ",
             idle_s, static_cast<double>(r.cells_settled)) +
         at;
}

double Simulation::sweptCoverage() const {
  if (component_free_in_block_.empty() || start_component_size_ == 0) return coverage();
  // A block is swept from its first known cell on: add the blocks swept since last time.
  const std::vector<std::uint32_t>& log = knowledge_.sweptBlocks();
  for (; swept_blocks_seen_ < log.size(); ++swept_blocks_seen_) {
    swept_free_cells_ += component_free_in_block_[log[swept_blocks_seen_]];
    swept_observable_cells_ += observable_in_block_[log[swept_blocks_seen_]];
  }
  return static_cast<double>(swept_free_cells_) / static_cast<double>(start_component_size_);
}

double Simulation::sweptCoverageReachable() const {
  if (observable_in_block_.empty()) return coverageReachable();
  sweptCoverage();  // brings the swept counts up to date
  return observable_size_ == 0
             ? 0.0
             : static_cast<double>(swept_observable_cells_) / static_cast<double>(observable_size_);
}

double Simulation::coverageReachable() const {
  return observable_size_ == 0
             ? 0.0
             : static_cast<double>(known_free_observable_) / static_cast<double>(observable_size_);
}

void Simulation::updateCoverageLevels() {
  // Integer test (cells), so that the level is met at the same beam on every platform.
  while (next_level_ < kCoverageLevels.size() && observable_size_ > 0 &&
         static_cast<double>(known_free_observable_) >=
             kCoverageLevels[next_level_] * static_cast<double>(observable_size_)) {
    metrics_.t_coverage_s[next_level_] = time_s_;
    metrics_.path_coverage_m[next_level_] = metrics_.path_length_m;
    ++next_level_;
  }
  if (next_swept_level_ >= kCoverageLevels.size() || observable_size_ == 0) return;
  if (observable_in_block_.empty()) {
    // No blocks (a map too small for one): the swept levels are the cell levels.
    metrics_.swept_t_coverage_s = metrics_.t_coverage_s;
    metrics_.swept_path_coverage_m = metrics_.path_coverage_m;
    next_swept_level_ = next_level_;
    return;
  }
  sweptCoverage();
  while (next_swept_level_ < kCoverageLevels.size() &&
         static_cast<double>(swept_observable_cells_) >=
             kCoverageLevels[next_swept_level_] * static_cast<double>(observable_size_)) {
    metrics_.swept_t_coverage_s[next_swept_level_] = time_s_;
    metrics_.swept_path_coverage_m[next_swept_level_] = metrics_.path_length_m;
    ++next_swept_level_;
  }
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
  s.coverage_reachable = coverageReachable();
  s.frontier_cells = knowledge_.frontierCount();
  timeline_.push_back(s);
}

Cell Simulation::planStart() const {
  const GridGeometry& g = knowledge_.geometry();
  const Cell robot = g.toCell(pose_.x, pose_.y);
  if (!g.contains(robot)) return {-1, -1};
  if (plannerTraversable(knowledge_, g.index(robot), config_.search.cross_thin_unknown))
    return robot;
  return knowledge_.nearestTraversable(robot, startSearchRadiusCells(knowledge_, config_.search));
}

void Simulation::adopt(const FrontierSearchResult& r, Cell frontier, ReplanReason reason) {
  const GridGeometry& g = knowledge_.geometry();
  has_goal_ = true;
  goal_ = r.goal;
  goal_frontier_ = frontier;
  grid_path_ = r.path;
  path_ = smoothPath(r.path, knowledge_, config_.search.cross_thin_unknown, config_.smoothing).path;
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
                     std::string(returning_ ? "home " : "") + replanReasonName(reason) +
                         fmt(" goal=%.3f,%.3f", g.cellCenter(r.goal).x, g.cellCenter(r.goal).y)});
}

void Simulation::plan(ReplanReason reason) {
  const auto t0 = Clock::now();
  ++metrics_.replans;
  ++metrics_.replans_by_reason[static_cast<std::size_t>(reason)];
  const GridGeometry& g = knowledge_.geometry();
  const Cell robot_cell = g.toCell(pose_.x, pose_.y);
  // A failure of the goal being attempted: after too many in a row, without getting closer
  // in between, it is given up.
  // A blocked path is not counted: it is how new obstacles are learnt (a path blocked again
  // and again without getting closer is caught by the no-progress time instead).
  if (attempt_active_ &&
      (reason == ReplanReason::Contact || reason == ReplanReason::FollowFailed)) {
    if (attempt_best_m_ < attempt_best_at_failure_m_ - config_.robot.radius_m)
      attempt_failures_ = 0;  // it got closer since the last failure: a fresh try
    attempt_best_at_failure_m_ = attempt_best_m_;
    if (++attempt_failures_ >= config_.exploration.max_goal_failures)
      abandon(attempt_target_, std::string(replanReasonName(reason)) + " " +
                                   std::to_string(attempt_failures_) + " times");
  }
  refreshBlacklist();
  const std::uint8_t* allowed = goal_allowed_.empty() ? nullptr : goal_allowed_.data();
  has_goal_ = false;
  path_ = ReferencePath();
  grid_path_.clear();

  // No valid frontier that may be a goal anywhere: nothing is left to explore, whatever the
  // selector (and no search would find one: it would settle the whole component, the
  // largest searches of a run, at its end, only to find none).
  const bool any =
      allowed == nullptr
          ? knowledge_.anyValidFrontier(&valid_frontier_hint_)
          : !allowedFrontierRegions(knowledge_, {pose_.x, pose_.y}, &goal_allowed_).empty();
  // The closest-frontier search, as the paper's selector (and any other) asks for it.
  FrontierSearchResult closest;
  auto runClosest = [&]() -> const FrontierSearchResult& {
    // The previous goal distance bounds the first attempt of the search.
    const bool had_goal = last_plan_.found;
    const FrontierSearchHint hint{last_plan_.start, last_plan_.distance_m / g.resolution};
    closest = closestFrontier(knowledge_, robot_cell, search_, config_.search,
                              had_goal ? &hint : nullptr, allowed);
    metrics_.planning_cells_settled += static_cast<std::int64_t>(closest.cells_settled);
    return closest;
  };

  GoalSelector* selector = strategy_->selector();
  FrontierSearchStatus status = FrontierSearchStatus::NoReachableFrontier;
  const Cell start = planStart();
  if (!any) {
    last_plan_ = FrontierSearchResult{};
    last_plan_.status = FrontierSearchStatus::NoReachableFrontier;
    last_plan_.robot_cell = last_plan_.start = robot_cell;
    search_.begin(g.width, g.height);  // no stale field for the viewer
  } else if (start.x < 0) {
    last_plan_ = FrontierSearchResult{};
    last_plan_.status = status = g.contains(robot_cell) ? FrontierSearchStatus::NoTraversableStart
                                                        : FrontierSearchStatus::StartOutsideMap;
    last_plan_.robot_cell = last_plan_.start = robot_cell;
  } else if (selector == nullptr) {
    // A strategy without a selector of its own goes to the closest frontier.
    last_plan_ = runClosest();
    status = last_plan_.status;
    if (last_plan_.found) adopt(last_plan_, last_plan_.frontier, reason);
  } else {
    // Goals that cannot be reached are given up one by one and the selector asked again.
    constexpr int kSelectorAttempts = 16;
    int abandoned = 0;
    for (int attempt = 0; attempt < kSelectorAttempts && !has_goal_; ++attempt) {
      SimGoalContext ctx(knowledge_, pose_, time_s_, robot_cell, start,
                         allowed == nullptr ? nullptr : &goal_allowed_, gain_cache_,
                         config_.search.cross_thin_unknown, distance_field_, rng_, runClosest);
      const std::optional<Goal> goal = selector->choose(ctx);
      metrics_.planning_cells_settled += static_cast<std::int64_t>(ctx.distanceCellsSettled());
      if (ctx.searchedClosest()) {
        last_plan_ = closest;
        status = closest.status;
      }
      if (!goal) {
        // The selector sees nothing left that it may pick: exploration is complete for it.
        status = FrontierSearchStatus::NoReachableFrontier;
        break;
      }
      const Cell frontier = goal->frontier.value_or(goal->cell);
      if (!(ctx.searchedClosest() && closest.found && closest.goal == goal->cell)) {
        // Not the search's own goal: plan to it.
        last_plan_ = pathToCell(knowledge_, robot_cell, goal->cell, search_, config_.search);
        metrics_.planning_cells_settled += static_cast<std::int64_t>(last_plan_.cells_settled);
      }
      if (last_plan_.found) {
        status = FrontierSearchStatus::Found;
        adopt(last_plan_, frontier, reason);
        // A new goal far from the one attempted starts a new attempt.
        const Vec2 f = g.cellCenter(frontier), t = g.cellCenter(attempt_target_);
        if (!attempt_active_ || std::hypot(f.x - t.x, f.y - t.y) > 2.0 * config_.robot.radius_m) {
          attempt_active_ = true;
          attempt_target_ = frontier;
          attempt_failures_ = 0;
          attempt_best_m_ = attempt_best_at_failure_m_ = std::hypot(f.x - pose_.x, f.y - pose_.y);
          attempt_progress_s_ = time_s_;
        }
      } else {
        abandon(frontier, "unreachable");
        allowed = goal_allowed_.empty() ? nullptr : goal_allowed_.data();
        status = FrontierSearchStatus::NoReachableFrontier;
        ++abandoned;
      }
    }
    // The selector chose goals no plan reaches (a straight-line choice behind walls, say)
    // until it gave up or ran out of attempts: the run must not end while a reachable
    // frontier remains (the barred discs may hide one), so go to the closest one.
    if (abandoned > 0 && !has_goal_) {
      last_plan_ = runClosest();
      status = last_plan_.status;
      if (last_plan_.found) {
        events_.push_back({time_s_, "replan",
                           std::string(replanReasonName(reason)) +
                               " selector's goals unreachable: closest frontier"});
        adopt(last_plan_, last_plan_.frontier, reason);
      }
    }
  }

  if (has_goal_) {
    // planned
  } else if (status == FrontierSearchStatus::NoReachableFrontier && !scanned_here_) {
    // Before declaring the map explored, look once more with a full stationary turn from
    // here: a moving scanner leaves gaps that one revolution in place may still open.
    events_.push_back(
        {time_s_, "replan", std::string(replanReasonName(reason)) + " none reachable: final scan"});
    scan_beams_left_ = scanner_.beamsPerRevolution();
    events_.push_back({time_s_, "final_scan_start", ""});
  } else if (status == FrontierSearchStatus::NoReachableFrontier) {
    // No valid frontier is reachable: exploration is complete.
    events_.push_back(
        {time_s_, "replan",
         std::string(replanReasonName(reason)) + " no reachable valid frontier" +
             (blacklist_.empty() ? std::string()
                                 : " (" + std::to_string(blacklist_.size()) + " barred)")});
    metrics_.planning_wall_s += seconds(Clock::now() - t0);
    follower_.clearPath();
    attempt_active_ = false;
    if (config_.exploration.return_home && !returning_) {
      returning_ = true;
      completed_time_s_ = time_s_;
      completed_path_m_ = metrics_.path_length_m;
      events_.push_back({time_s_, "return_home", fmt("to x=%.3f y=%.3f", start_.x, start_.y)});
      if (!planHome(ReplanReason::GoalReached)) finishReturn();
      return;
    }
    end(RunStatus::Complete);
    return;
  } else {
    events_.push_back(
        {time_s_, "replan", std::string(replanReasonName(reason)) + " robot not in C-space"});
  }
  metrics_.planning_wall_s += seconds(Clock::now() - t0);
}

bool Simulation::planHome(ReplanReason reason) {
  const GridGeometry& g = knowledge_.geometry();
  const Cell robot_cell = g.toCell(pose_.x, pose_.y);
  const Cell home = g.toCell(start_.x, start_.y);
  has_goal_ = false;
  path_ = ReferencePath();
  grid_path_.clear();
  if (++home_attempts_ > 50) return false;
  // Within a cell of the start: home already.
  if (std::hypot(pose_.x - start_.x, pose_.y - start_.y) <= std::max(g.resolution, 0.05))
    return false;
  last_plan_ = pathToCell(knowledge_, robot_cell, home, search_, config_.search);
  metrics_.planning_cells_settled += static_cast<std::int64_t>(last_plan_.cells_settled);
  if (!last_plan_.found) {
    events_.push_back({time_s_, "replan", "home: no path to the start"});
    return false;
  }
  adopt(last_plan_, home, reason);
  return true;
}

void Simulation::finishReturn() {
  follower_.clearPath();
  has_goal_ = false;
  end(RunStatus::Complete);
}

void Simulation::abandon(Cell target, const std::string& why) {
  const GridGeometry& g = knowledge_.geometry();
  ++metrics_.goals_abandoned;
  const double radius_m = config_.exploration.blacklist_radius_m > 0.0
                              ? config_.exploration.blacklist_radius_m
                              : 2.0 * config_.robot.radius_m;
  const int rc = std::max(1, static_cast<int>(std::ceil(radius_m / g.resolution)));
  blacklist_.push_back(
      {target, rc, time_s_ + config_.exploration.blacklist_s, knownInDisc(target, rc)});
  events_.push_back({time_s_, "abandon",
                     why + fmt(" goal=%.3f,%.3f", g.cellCenter(target).x, g.cellCenter(target).y)});
  attempt_active_ = false;
  attempt_failures_ = 0;
  rebuildGoalAllowed();
}

std::size_t Simulation::knownInDisc(Cell c, int rc) const {
  std::size_t n = 0;
  forEachCellInDisc(knowledge_.geometry(), c, rc,
                    [&](std::size_t i) { n += knowledge_.state(i) != CellState::Unknown; });
  return n;
}

void Simulation::refreshBlacklist() {
  if (blacklist_.empty()) return;
  const std::size_t before = blacklist_.size();
  // An entry lapses when its time is up, or once the scanner has changed its surroundings
  // (5 % of the disc's cells newly known): the reason it failed may be gone.
  std::erase_if(blacklist_, [&](const Barred& b) {
    if (time_s_ >= b.until_s) return true;
    const std::size_t disc = static_cast<std::size_t>(3.14159 * b.radius_cells * b.radius_cells);
    return knownInDisc(b.cell, b.radius_cells) >=
           b.known_cells + std::max<std::size_t>(1, disc / 20);
  });
  if (blacklist_.size() != before) rebuildGoalAllowed();
}

void Simulation::rebuildGoalAllowed() {
  const GridGeometry& g = knowledge_.geometry();
  if (blacklist_.empty()) {
    goal_allowed_ = in_area_;  // empty without an area
    return;
  }
  if (in_area_.empty())
    goal_allowed_.assign(g.size(), 1);
  else
    goal_allowed_ = in_area_;
  for (const Barred& b : blacklist_)
    forEachCellInDisc(g, b.cell, b.radius_cells, [&](std::size_t i) { goal_allowed_[i] = 0; });
}

void Simulation::trackGoalProgress() {
  if (!attempt_active_ || !has_goal_ || returning_) return;
  const Vec2 t = knowledge_.geometry().cellCenter(attempt_target_);
  const double d = std::hypot(t.x - pose_.x, t.y - pose_.y);
  // Progress is coming closer by a few cells (not creeping by rounding).
  if (d < attempt_best_m_ - std::max(0.05, 2.0 * knowledge_.geometry().resolution)) {
    attempt_best_m_ = d;
    attempt_progress_s_ = time_s_;
  } else if (time_s_ - attempt_progress_s_ >= config_.exploration.goal_no_progress_s) {
    abandon(attempt_target_, fmt("no progress for %.0f s", time_s_ - attempt_progress_s_));
    abandon_event_ = true;
  }
}

bool Simulation::goalFrontierExplored() {
  const GridGeometry& g = knowledge_.geometry();
  if (knowledge_.isValidFrontier(g.index(goal_frontier_))) return false;
  // The cell is explored; the frontier region it belonged to may not be: aim at its valid
  // frontier cell nearest to the one aimed at, within the region radius, if any.
  const int r = static_cast<int>(std::floor(config_.search.goal_region_m / g.resolution + 1e-9));
  const Cell found = nearestValidFrontierWithin(knowledge_, goal_frontier_, r);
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
    for (const std::uint32_t i : newly_free_) {
      known_free_in_component_ += in_start_component_->bit(i);
      known_free_observable_ += in_observable_->bit(i);
    }
    updateCoverageLevels();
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
    checkManualFrontiersLeft();
    if (manual_finish_ || no_frontier_left_) {
      end(RunStatus::Finished);
      metrics_.wall_s += seconds(Clock::now() - wall0);
      return false;
    }
  } else if (scan_beams_left_ == 0 && returning_) {
    // On the way home: arrive, or plan again when the way is blocked.
    const bool failed = contact_event_ || follow_failed_event_ || guard_blocked_event_ ||
                        pathBlocked() || !has_goal_;
    if (goal_reached_event_ || (failed && !planHome(ReplanReason::PathBlocked))) {
      finishReturn();
      metrics_.wall_s += seconds(Clock::now() - wall0);
      return false;
    }
    scan_finished_event_ = goal_reached_event_ = contact_event_ = follow_failed_event_ = false;
    guard_blocked_event_ = held_near_goal_event_ = false;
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
    ev.goal_abandoned = abandon_event_;
    if (ev.goal_reached) attempt_active_ = false;  // the attempt succeeded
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
    guard_blocked_event_ = held_near_goal_event_ = abandon_event_ = false;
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

  trackGoalProgress();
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
    stuck_reason_ = diagnoseStuck();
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
  r.stuck_reason = stuck_reason_;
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
