// nearest-euclid: Yamauchi (1997), "A frontier-based approach for autonomous exploration",
// with straight-line distance: the frontier region whose nearest cell is closest to the robot
// as the crow flies. A region behind a wall can win although its path is long: that is the
// point of the baseline against BFFPQ's path distance.
#include <limits>

#include "strategy/baseline_selectors.h"

namespace exsim {

namespace {

class NearestEuclidSelector final : public GoalSelector {
 public:
  std::optional<Goal> choose(GoalContext& context) override {
    const FrontierRegionInfo* best = nullptr;
    double best_d = std::numeric_limits<double>::infinity();
    for (const FrontierRegionInfo& r : context.frontierRegions()) {
      const double d = context.euclideanDistance(r.nearest_cell);
      if (d < best_d) best_d = d, best = &r;  // ties: the region listed first
    }
    if (best == nullptr) return std::nullopt;
    return Goal{best->nearest_cell, best->nearest_cell};
  }
};

}  // namespace

void registerNearestEuclidStrategy(StrategyRegistry& registry) {
  StrategyInfo info;
  info.id = "nearest-euclid";
  info.description =
      "Yamauchi 1997: the frontier region nearest in straight-line distance; stop and scan at "
      "each goal";
  info.selector = "nearest-euclid";
  info.timing = {true, false};
  registry.addSelector(std::move(info), [](const StrategyParams&) {
    return std::make_unique<NearestEuclidSelector>();
  });
}

}  // namespace exsim
