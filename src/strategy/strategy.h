#pragma once

#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "grid/cell.h"
#include "mapping/knowledge_map.h"
#include "strategy/goal_selector.h"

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
  NoPath,
  GoalAbandoned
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
  /// The current goal was given up (blacklisted: it kept failing or made no progress).
  bool goal_abandoned = false;
};

/// Read-only view of the world for a strategy's decision.
struct StrategyView {
  const KnowledgeMap& knowledge;
  Pose2 pose;
  /// Simulated time. [Units: s]
  double time_s = 0.0;
  StrategyEvents events;
};

/// When to stop, scan and replan: the paper's two switches (SPEC 7's table) and the event
/// handling every strategy shares.
struct TimingPolicy {
  /// On reaching the goal: stop and scan a full revolution (else replan at once).
  bool stop_at_goal = true;
  /// When the goal's frontier is explored en route: replan at once (else keep going).
  bool replan_when_goal_explored = false;

  /// The action for this tick's events: a blocked path, a contact or a failed follow is
  /// replanned at once, without stopping; then the two switches.
  StrategyAction decide(const StrategyEvents& events) const;
};

/// The settings of one strategy (strategy.<id>.<key>): its timing switches and its selector's
/// own numbers, by key.
struct StrategyParams {
  TimingPolicy timing;
  std::map<std::string, double> values;
  /// The number called 'key'; throws std::logic_error if the strategy declared none.
  double get(const std::string& key) const;
};

/// One number a strategy declares, settable as strategy.<id>.<key>.
struct StrategyParamSpec {
  std::string key;
  /// One line: what it is, with units.
  std::string doc;
  double default_value = 0.0;
  double min = 0.0;
  double max = 0.0;
};

/// What the registry knows of a strategy (exsim strategies prints it).
struct StrategyInfo {
  std::string id;
  /// One line.
  std::string description;
  /// The goal selector's name ("closest", "nearest-euclid", ...; "manual" for the operator).
  std::string selector = "closest";
  TimingPolicy timing;
  std::vector<StrategyParamSpec> params;
  /// True for a strategy driven from outside (no selector, no timing).
  bool manual = false;
};

/// An exploration strategy: where to go (its goal selector) and when to stop, scan and
/// replan (its decide()). The simulation does the mechanics (planning to the goal,
/// following, scanning). Every strategy starts with a stationary 360 degree scan, issued by
/// the simulation.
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
  /// Where to go next; nullptr = the paper's closest valid frontier (BFFPQ).
  virtual GoalSelector* selector() { return nullptr; }
};

/// A strategy made of a goal selector and a timing policy: the form of every built-in one.
class SelectorStrategy final : public Strategy {
 public:
  SelectorStrategy(std::string id, TimingPolicy timing, std::unique_ptr<GoalSelector> selector)
      : id_(std::move(id)), timing_(timing), selector_(std::move(selector)) {}
  std::string id() const override { return id_; }
  StrategyAction decide(const StrategyView& view) override { return timing_.decide(view.events); }
  bool watchesGoalFrontier() const override { return timing_.replan_when_goal_explored; }
  GoalSelector* selector() override { return selector_.get(); }
  const TimingPolicy& timing() const { return timing_; }

 private:
  std::string id_;
  TimingPolicy timing_;
  std::unique_ptr<GoalSelector> selector_;
};

/// Makes a new strategy instance from its settings (each run owns its own).
using StrategyFactory = std::function<std::unique_ptr<Strategy>(const StrategyParams&)>;
/// Makes a new goal selector from its strategy's settings.
using GoalSelectorFactory = std::function<std::unique_ptr<GoalSelector>(const StrategyParams&)>;

/// An explicit registry: the key is the name used by the CLI, configs and results.
class StrategyRegistry {
 public:
  /// Registers a strategy; replaces nothing (throws std::logic_error on a duplicate id).
  void add(StrategyInfo info, StrategyFactory factory);
  /// Registers 'info.id' as a SelectorStrategy: the selector from 'factory' under the timing
  /// of its settings (info.timing unless set otherwise).
  void addSelector(StrategyInfo info, GoalSelectorFactory factory);
  /// Registers a strategy with no settings of its own (the form of a hand-written Strategy).
  void add(const std::string& id, const std::string& description,
           std::function<std::unique_ptr<Strategy>()> factory);
  /// A new instance of strategy 'id' with its default settings, or with 'params'; throws
  /// InputError listing the known ids.
  std::unique_ptr<Strategy> create(const std::string& id,
                                   const StrategyParams* params = nullptr) const;
  bool contains(const std::string& id) const;
  /// Ids in registration order.
  std::vector<std::string> ids() const;
  /// The description given at registration.
  std::string description(const std::string& id) const;
  /// What was registered under 'id'; throws InputError for an unknown id.
  const StrategyInfo& info(const std::string& id) const;
  /// The default settings of 'id'.
  StrategyParams defaultParams(const std::string& id) const;

 private:
  struct Entry {
    StrategyInfo info;
    StrategyFactory factory;
  };
  const Entry* find(const std::string& id) const;
  std::vector<Entry> entries_;
};

/// Adds the built-in strategies: the paper's four (ssrg, srg, crs, cr: SPEC 7), the
/// literature's baselines and the operator.
void registerBuiltinStrategies(StrategyRegistry& registry);

/// The process's registry, made once with the built-in strategies; more can be added (a
/// user's strategy, a Python selector) before runs start.
StrategyRegistry& strategyRegistry();
/// The same registry, read only.
const StrategyRegistry& defaultStrategyRegistry();

}  // namespace exsim
