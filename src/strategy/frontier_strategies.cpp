// The paper's four strategies (SPEC 7). They differ only in two choices, so one class with
// two switches serves all four; each keeps its own registry entry and id.
#include <memory>

#include "strategy/operator_strategy.h"
#include "strategy/strategy.h"

namespace exsim {

namespace {

struct FrontierPolicy {
  /// Stop and scan a full revolution on reaching the goal (else replan at once).
  bool stop_at_goal;
  /// Replan as soon as the goal frontier is explored en route (else keep going to the goal).
  bool replan_when_explored;
};

class FrontierStrategy final : public Strategy {
 public:
  FrontierStrategy(std::string id, FrontierPolicy policy) : id_(std::move(id)), policy_(policy) {}

  std::string id() const override { return id_; }

  StrategyAction decide(const StrategyView& view) override {
    const StrategyEvents& e = view.events;
    // A blocked path or a contact is replanned at once, without stopping, in every strategy.
    if (e.contact || e.path_blocked || e.follow_failed) return StrategyAction::Replan;
    if (e.scan_finished || e.idle) return StrategyAction::Replan;
    if (e.goal_reached)
      return policy_.stop_at_goal ? StrategyAction::StopAndScan : StrategyAction::Replan;
    // Held just short of the goal by unseen space: a stopping strategy scans from here (its
    // scan looks into that space anyway); the others wait for the turning scanner.
    if (e.held_near_goal && policy_.stop_at_goal) return StrategyAction::StopAndScan;
    if (e.goal_explored && policy_.replan_when_explored) return StrategyAction::Replan;
    return StrategyAction::Continue;
  }
  bool watchesGoalFrontier() const override { return policy_.replan_when_explored; }

 private:
  std::string id_;
  FrontierPolicy policy_;
};

}  // namespace

void registerBuiltinStrategies(StrategyRegistry& registry) {
  auto add = [&registry](const std::string& id, const std::string& description,
                         FrontierPolicy policy) {
    registry.add(id, description,
                 [id, policy] { return std::make_unique<FrontierStrategy>(id, policy); });
  };
  add("ssrg",
      "Stop-scan-replanning-go: stop and scan at each goal, keep going when the goal is explored "
      "en route",
      {true, false});
  add("srg",
      "Scan-replanning-go: replan at once at each goal, keep going when the goal is explored en "
      "route",
      {false, false});
  add("crs",
      "Continuously-replanning-with-stopping: stop and scan at each goal, replan when the goal is "
      "explored",
      {true, true});
  add("cr",
      "Continuously-replanning: never stop, replan at each goal and when the goal is explored",
      {false, true});
  registerOperatorStrategy(registry);
}

}  // namespace exsim
