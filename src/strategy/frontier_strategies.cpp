// The built-in strategies. The paper's four (SPEC 7) are one goal selector, `closest` (BFFPQ's
// first valid frontier popped), under the four settings of the two timing switches; the
// literature's baselines are each one file with its own selector, registered here.
#include <memory>

#include "strategy/baseline_selectors.h"
#include "strategy/operator_strategy.h"
#include "strategy/strategy.h"

namespace exsim {

namespace {

/// The paper's goal: the closest valid frontier by the run's own search.
class ClosestSelector final : public GoalSelector {
 public:
  std::optional<Goal> choose(GoalContext& context) override {
    const FrontierSearchResult& r = context.closestFrontier();
    if (!r.found) return std::nullopt;
    return Goal{r.goal, r.frontier};
  }
};

}  // namespace

void registerBuiltinStrategies(StrategyRegistry& registry) {
  auto add = [&registry](const std::string& id, const std::string& description,
                         TimingPolicy timing) {
    StrategyInfo info;
    info.id = id;
    info.description = description;
    info.selector = "closest";
    info.timing = timing;
    registry.addSelector(std::move(info),
                         [](const StrategyParams&) { return std::make_unique<ClosestSelector>(); });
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
  registerNearestEuclidStrategy(registry);
  registerInfoGainStrategy(registry);
  registerCostUtilityStrategy(registry);
  registerRandomFrontierStrategy(registry);
  registerOperatorStrategy(registry);
}

}  // namespace exsim
