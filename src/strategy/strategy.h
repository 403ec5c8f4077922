#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "grid/cell.h"
#include "mapping/knowledge_map.h"

namespace exsim {

/// What a strategy asks the simulation to do next.
enum class StrategyAction {
  /// Keep doing what the robot is doing (following, scanning, or waiting).
  Continue,
  /// Plan a new path to a goal now, without stopping.
  Replan,
  /// Stop, scan one full revolution, then report scan_finished.
  StopAndScan,
};

/// Why a plan was made; counted per run.
enum class ReplanReason {
  Initial,
  GoalReached,
  GoalExplored,
  PathBlocked,
  Contact,
  FollowFailed,
  NoPath
};

/// The name of a replan reason as written in results ("goal_reached", ...).
const char* replanReasonName(ReplanReason reason);

/// What happened this tick, as the strategy sees it. Several flags can be set at once.
struct StrategyEvents {
  /// The initial stationary scan, or a stop-and-scan, has just completed a full revolution.
  bool scan_finished = false;
  /// The robot has reached the end of its path.
  bool goal_reached = false;
  /// The frontier that the current goal aims at is no longer a valid frontier.
  bool goal_explored = false;
  /// A cell of the current path is no longer traversable.
  bool path_blocked = false;
  /// The robot touched the ground truth this tick and was stopped.
  bool contact = false;
  /// The path follower gave up on the current path.
  bool follow_failed = false;
  /// The robot has no path (after a failed plan or before the first).
  bool idle = false;
  /// The motion guard holds the robot short of its goal, within a body diameter of it: the
  /// rest of the way lies in space the scanner has not seen yet (the goal borders a frontier),
  /// so this is as close as the robot gets until the scanner looks there.
  bool held_near_goal = false;
};

/// Read-only view of the world for a strategy's decision.
struct StrategyView {
  const KnowledgeMap& knowledge;
  Pose2 pose;
  /// Simulated time. [Units: s]
  double time_s = 0.0;
  StrategyEvents events;
};

/// An exploration strategy: decides when to stop and scan and when to replan. The simulation
/// does the mechanics (planning to the closest valid frontier, following, scanning).
/// Every strategy starts with a stationary 360 degree scan, issued by the simulation.
class Strategy {
 public:
  virtual ~Strategy() = default;
  /// The registry key, also written in results.
  virtual std::string id() const = 0;
  /// Called once per tick after the map update; returns what to do next.
  virtual StrategyAction decide(const StrategyView& view) = 0;
  /// The reason recorded for a Replan answer given for 'events'.
  virtual ReplanReason replanReason(const StrategyEvents& events) const;
  /// True if the robot is driven from outside (an operator), not by planned paths.
  virtual bool manual() const { return false; }
  /// True if decide() reads events.goal_explored. Watching the goal's frontier costs a look
  /// at its region every tick; a strategy that keeps going to its goal anyway says false,
  /// and events.goal_explored stays false for it.
  virtual bool watchesGoalFrontier() const { return true; }
};

/// Makes a new strategy instance (each run owns its own).
using StrategyFactory = std::function<std::unique_ptr<Strategy>()>;

/// An explicit registry: the key is the name used by the CLI, configs and results.
class StrategyRegistry {
 public:
  /// Registers 'factory' under 'id' with a one-line description; replaces nothing (throws
  /// std::logic_error on a duplicate id).
  void add(const std::string& id, const std::string& description, StrategyFactory factory);
  /// A new instance of strategy 'id'; throws InputError listing the known ids.
  std::unique_ptr<Strategy> create(const std::string& id) const;
  bool contains(const std::string& id) const;
  /// Ids in registration order.
  std::vector<std::string> ids() const;
  /// The description given at registration.
  std::string description(const std::string& id) const;

 private:
  struct Entry {
    std::string id, description;
    StrategyFactory factory;
  };
  std::vector<Entry> entries_;
};

/// Adds the paper's four strategies: ssrg, srg, crs, cr (SPEC 7).
void registerBuiltinStrategies(StrategyRegistry& registry);

/// A registry with the built-in strategies, made once.
const StrategyRegistry& defaultStrategyRegistry();

}  // namespace exsim
