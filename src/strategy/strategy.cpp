#include "strategy/strategy.h"

#include <stdexcept>

#include "grid/error.h"

namespace exsim {

const char* replanReasonName(ReplanReason reason) {
  switch (reason) {
    case ReplanReason::Initial:
      return "initial";
    case ReplanReason::GoalReached:
      return "goal_reached";
    case ReplanReason::GoalExplored:
      return "goal_explored";
    case ReplanReason::PathBlocked:
      return "path_blocked";
    case ReplanReason::Contact:
      return "contact";
    case ReplanReason::FollowFailed:
      return "follow_failed";
    case ReplanReason::NoPath:
      return "no_path";
  }
  return "unknown";
}

ReplanReason Strategy::replanReason(const StrategyEvents& e) const {
  // Most specific first: a contact or a blocked path forces the plan whatever else happened.
  if (e.contact) return ReplanReason::Contact;
  if (e.path_blocked) return ReplanReason::PathBlocked;
  if (e.follow_failed) return ReplanReason::FollowFailed;
  if (e.scan_finished) return ReplanReason::GoalReached;
  if (e.goal_reached) return ReplanReason::GoalReached;
  if (e.goal_explored) return ReplanReason::GoalExplored;
  return ReplanReason::NoPath;
}

void StrategyRegistry::add(const std::string& id, const std::string& description,
                           StrategyFactory factory) {
  if (contains(id)) throw std::logic_error("strategy '" + id + "' is registered twice");
  entries_.push_back({id, description, std::move(factory)});
}

bool StrategyRegistry::contains(const std::string& id) const {
  for (const auto& e : entries_) {
    if (e.id == id) return true;
  }
  return false;
}

std::unique_ptr<Strategy> StrategyRegistry::create(const std::string& id) const {
  for (const auto& e : entries_) {
    if (e.id == id) return e.factory();
  }
  std::string known;
  for (const auto& e : entries_) known += (known.empty() ? "" : ", ") + e.id;
  throw InputError("unknown strategy '" + id + "', expected one of: " + known);
}

std::vector<std::string> StrategyRegistry::ids() const {
  std::vector<std::string> out;
  for (const auto& e : entries_) out.push_back(e.id);
  return out;
}

std::string StrategyRegistry::description(const std::string& id) const {
  for (const auto& e : entries_) {
    if (e.id == id) return e.description;
  }
  return {};
}

const StrategyRegistry& defaultStrategyRegistry() {
  static const StrategyRegistry registry = [] {
    StrategyRegistry r;
    registerBuiltinStrategies(r);
    return r;
  }();
  return registry;
}

}  // namespace exsim
