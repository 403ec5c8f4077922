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
    case ReplanReason::GoalAbandoned:
      return "goal_abandoned";
  }
  return "unknown";
}

ReplanReason Strategy::replanReason(const StrategyEvents& e) const {
  // Most specific first: a contact or a blocked path forces the plan whatever else happened.
  if (e.contact) return ReplanReason::Contact;
  if (e.path_blocked) return ReplanReason::PathBlocked;
  if (e.follow_failed) return ReplanReason::FollowFailed;
  if (e.goal_abandoned) return ReplanReason::GoalAbandoned;
  if (e.scan_finished) return ReplanReason::GoalReached;
  if (e.goal_reached) return ReplanReason::GoalReached;
  if (e.goal_explored) return ReplanReason::GoalExplored;
  return ReplanReason::NoPath;
}

StrategyAction TimingPolicy::decide(const StrategyEvents& e) const {
  // A blocked path or a contact is replanned at once, without stopping, in every strategy.
  if (e.contact || e.path_blocked || e.follow_failed || e.goal_abandoned)
    return StrategyAction::Replan;
  if (e.scan_finished || e.idle) return StrategyAction::Replan;
  if (e.goal_reached) return stop_at_goal ? StrategyAction::StopAndScan : StrategyAction::Replan;
  // Held just short of the goal by unseen space: a stopping strategy scans from here (its
  // scan looks into that space anyway); the others wait for the turning scanner.
  if (e.held_near_goal && stop_at_goal) return StrategyAction::StopAndScan;
  if (e.goal_explored && replan_when_goal_explored) return StrategyAction::Replan;
  return StrategyAction::Continue;
}

double StrategyParams::get(const std::string& key) const {
  const auto it = values.find(key);
  if (it == values.end())
    throw std::logic_error("strategy parameter '" + key + "' is not declared");
  return it->second;
}

void StrategyRegistry::add(StrategyInfo info, StrategyFactory factory) {
  if (contains(info.id)) throw std::logic_error("strategy '" + info.id + "' is registered twice");
  for (const auto& p : info.params) {
    if (p.key == "stop_at_goal" || p.key == "replan_when_goal_explored")
      throw std::logic_error("strategy '" + info.id + "' redeclares the timing key " + p.key);
  }
  entries_.push_back({std::move(info), std::move(factory)});
}

void StrategyRegistry::addSelector(StrategyInfo info, GoalSelectorFactory factory) {
  const std::string id = info.id;
  add(std::move(info), [id, factory = std::move(factory)](const StrategyParams& p) {
    return std::make_unique<SelectorStrategy>(id, p.timing, factory(p));
  });
}

void StrategyRegistry::add(const std::string& id, const std::string& description,
                           std::function<std::unique_ptr<Strategy>()> factory) {
  StrategyInfo info;
  info.id = id;
  info.description = description;
  // A hand-written Strategy says itself whether it is manual; ask one instance once.
  info.manual = factory()->manual();
  info.selector = info.manual ? "manual" : "closest";
  add(std::move(info), [factory = std::move(factory)](const StrategyParams&) { return factory(); });
}

const StrategyRegistry::Entry* StrategyRegistry::find(const std::string& id) const {
  for (const auto& e : entries_) {
    if (e.info.id == id) return &e;
  }
  return nullptr;
}

bool StrategyRegistry::contains(const std::string& id) const {
  return find(id) != nullptr;
}

const StrategyInfo& StrategyRegistry::info(const std::string& id) const {
  if (const Entry* e = find(id)) return e->info;
  std::string known;
  for (const auto& e : entries_) known += (known.empty() ? "" : ", ") + e.info.id;
  throw InputError("unknown strategy '" + id + "', expected one of: " + known);
}

StrategyParams StrategyRegistry::defaultParams(const std::string& id) const {
  const StrategyInfo& i = info(id);
  StrategyParams p;
  p.timing = i.timing;
  for (const auto& spec : i.params) p.values[spec.key] = spec.default_value;
  return p;
}

std::unique_ptr<Strategy> StrategyRegistry::create(const std::string& id,
                                                   const StrategyParams* params) const {
  const StrategyInfo& i = info(id);  // throws for an unknown id
  const StrategyParams p = params != nullptr ? *params : defaultParams(id);
  return find(i.id)->factory(p);
}

std::vector<std::string> StrategyRegistry::ids() const {
  std::vector<std::string> out;
  for (const auto& e : entries_) out.push_back(e.info.id);
  return out;
}

std::string StrategyRegistry::description(const std::string& id) const {
  const Entry* e = find(id);
  return e != nullptr ? e->info.description : std::string();
}

StrategyRegistry& strategyRegistry() {
  static StrategyRegistry registry = [] {
    StrategyRegistry r;
    registerBuiltinStrategies(r);
    return r;
  }();
  return registry;
}

const StrategyRegistry& defaultStrategyRegistry() {
  return strategyRegistry();
}

}  // namespace exsim
