// cost-utility: Burgard, Moors, Stachniss & Schneider (2005), "Coordinated multi-robot
// exploration" (IEEE T-RO 21(3)), for one robot: each frontier region's representative cell
// (its cell nearest to the robot) scores U - beta V, with U the unknown area a scan there
// would see (m^2, GoalContext::informationGain) and V its path distance (m). beta trades
// square metres of new area against metres of driving.
#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "strategy/baseline_selectors.h"

namespace exsim {

namespace {

class CostUtilitySelector final : public GoalSelector {
 public:
  explicit CostUtilitySelector(double beta) : beta_(beta) {}

  std::optional<Goal> choose(GoalContext& context) override {
    struct Candidate {
      Cell q;
      double gain, bound;  // bound: the score if the path were the straight line
    };
    std::vector<Candidate> candidates;
    for (const FrontierRegionInfo& r : context.frontierRegions()) {
      const double u = context.informationGain(r.nearest_cell);
      candidates.push_back(
          {r.nearest_cell, u, u - beta_ * context.euclideanDistance(r.nearest_cell)});
    }
    // Best bound first: a path is never shorter than the straight line (see info-gain).
    std::stable_sort(candidates.begin(), candidates.end(),
                     [](const Candidate& a, const Candidate& b) { return a.bound > b.bound; });
    std::optional<Goal> best;
    double best_score = -std::numeric_limits<double>::infinity();
    for (const Candidate& c : candidates) {
      if (best && c.bound <= best_score) break;
      const double within = best && beta_ > 0.0 ? (c.gain - best_score) / beta_
                                                : std::numeric_limits<double>::infinity();
      const double V = context.pathDistance(c.q, within);
      if (!std::isfinite(V)) continue;
      const double score = c.gain - beta_ * V;
      if (score > best_score) best_score = score, best = Goal{c.q, c.q};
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
