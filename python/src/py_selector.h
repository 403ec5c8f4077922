#pragma once

// Python goal selectors and the caller-driven strategy behind exsim.Simulation(strategy=None).
// Everything here that touches a Python object holds the GIL; runs release it while they
// step, so a selector written in Python takes it back for each choose() call.

#include <pybind11/pybind11.h>

#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "planning/dijkstra_workspace.h"
#include "planning/frontier_search.h"
#include "strategy/strategy.h"

namespace exsim::py {

namespace pyb = pybind11;

/// A Python selector raised (or returned something that is not a goal): the run ends with
/// this error, whose message carries the Python traceback. Raised in Python as
/// exsim.StrategyError.
class SelectorError : public std::runtime_error {
 public:
  explicit SelectorError(const std::string& what) : std::runtime_error(what) {}
};

/// Registers strategy 'id' whose goal selector is made by the Python callable 'factory'
/// (called with the strategy's settings as a dict, it returns an object with choose(ctx)).
/// Registering an id again that came from Python replaces its factory if the timing and
/// params are the same; a built-in id or other settings raise InputError.
void registerPythonStrategy(const std::string& id, const std::string& description,
                            const std::string& selector_name, TimingPolicy timing,
                            const std::vector<StrategyParamSpec>& params, pyb::object factory);

/// What happened to the goal the caller set last.
enum class CallerGoalStatus { None, Pending, Following, Reached, Replanned, Abandoned, Unreachable };
const char* callerGoalStatusName(CallerGoalStatus s);

/// The strategy of a caller-driven simulation: goes to the goal the caller sets (planned and
/// followed as any strategy's goal) or, in wheel mode, drives with the caller's wheel speeds
/// (the simulation's manual path). It never picks a goal of its own.
class CallerStrategy final : public Strategy {
 public:
  CallerStrategy(const FrontierSearchConfig& search, bool stop_at_goal)
      : search_(search), stop_at_goal_(stop_at_goal) {}
  std::string id() const override { return "caller"; }
  StrategyAction decide(const StrategyView& view) override;
  bool manual() const override { return wheels_; }
  bool watchesGoalFrontier() const override { return false; }
  GoalSelector* selector() override { return &selector_; }

  /// The next decision plans to 'cell' (leaves wheel mode).
  void setGoal(Cell cell);
  /// Wheel mode on or off.
  void setWheelMode(bool on) { wheels_ = on; }
  bool wheelMode() const { return wheels_; }
  CallerGoalStatus goalStatus() const { return status_; }
  std::optional<Cell> goal() const { return goal_; }

 private:
  class Selector final : public GoalSelector {
   public:
    explicit Selector(CallerStrategy& s) : s_(s) {}
    std::optional<Goal> choose(GoalContext&) override;

   private:
    CallerStrategy& s_;
  };
  bool reachable(const StrategyView& view);

  FrontierSearchConfig search_;
  bool stop_at_goal_;
  bool wheels_ = false;
  bool pending_ = false;
  bool active_ = false;
  bool scanning_at_goal_ = false;
  bool asked_ = false;
  std::optional<Cell> goal_;
  CallerGoalStatus status_ = CallerGoalStatus::None;
  DijkstraWorkspace ws_;
  Selector selector_{*this};
};

}  // namespace exsim::py
