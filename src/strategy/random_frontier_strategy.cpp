// random-frontier: a uniformly random frontier region, drawn from the run's seeded generator;
// the floor any strategy must beat.
#include <random>

#include "strategy/baseline_selectors.h"

namespace exsim {

namespace {

class RandomFrontierSelector final : public GoalSelector {
 public:
  std::optional<Goal> choose(GoalContext& context) override {
    const auto& regions = context.frontierRegions();
    if (regions.empty()) return std::nullopt;
    const FrontierRegionInfo& r = regions[uniformBelow(context.rng(), regions.size())];
    return Goal{r.nearest_cell, r.nearest_cell};
  }
};

}  // namespace

void registerRandomFrontierStrategy(StrategyRegistry& registry) {
  StrategyInfo info;
  info.id = "random-frontier";
  info.description =
      "A uniformly random frontier region (seeded): the floor; stop and scan at each goal";
  info.selector = "random-frontier";
  info.timing = {true, false};
  info.params = {{"seed", "Seed of the draws, mixed with the start pose (integer)", 1, 0, 1e15}};
  registry.addSelector(std::move(info), [](const StrategyParams&) {
    return std::make_unique<RandomFrontierSelector>();
  });
}

}  // namespace exsim
