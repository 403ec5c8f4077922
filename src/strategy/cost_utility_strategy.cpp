// cost-utility: Burgard, Moors, Stachniss & Schneider (2005), "Coordinated multi-robot
// exploration" (IEEE T-RO 21(3)), for one robot: each frontier region's representative cell
// (its cell nearest to the robot) scores U - beta V, with U the unknown area a scan there
// would see (m^2, GoalContext::informationGain) and V its path distance (m). beta trades
// square metres of new area against metres of driving.
#include <cmath>
#include <limits>

#include "strategy/baseline_selectors.h"

namespace exsim {

namespace {

class CostUtilitySelector final : public GoalSelector {
 public:
  explicit CostUtilitySelector(double beta) : beta_(beta) {}

  std::optional<Goal> choose(GoalContext& context) override {
    std::optional<Goal> best;
    double best_score = -std::numeric_limits<double>::infinity();
    for (const FrontierRegionInfo& r : context.frontierRegions()) {
      const double V = context.pathDistance(r.nearest_cell);
      if (!std::isfinite(V)) continue;
      const double score = context.informationGain(r.nearest_cell) - beta_ * V;
      if (score > best_score) best_score = score, best = Goal{r.nearest_cell, r.nearest_cell};
    }
    return best;
  }

 private:
  double beta_;
};

}  // namespace

void registerCostUtilityStrategy(StrategyRegistry& registry) {
  StrategyInfo info;
  info.id = "cost-utility";
  info.description =
      "Burgard et al. 2005 (one robot): the frontier region maximising gain - beta * path; stop "
      "and scan at each goal";
  info.selector = "cost-utility";
  info.timing = {true, false};
  info.params = {
      {"beta_m2_per_m", "Square metres of gain one metre of path is worth [m^2/m]", 5.0, 0.0, 1e6}};
  registry.addSelector(std::move(info), [](const StrategyParams& p) {
    return std::make_unique<CostUtilitySelector>(p.get("beta_m2_per_m"));
  });
}

}  // namespace exsim
