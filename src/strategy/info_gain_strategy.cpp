// info-gain: Gonzalez-Banos & Latombe (2002), "Navigation strategies for exploring indoor
// environments" (IJRR 21(10-11)): candidates q near the frontier, score A(q) exp(-lambda L(q))
// with A the unknown area a 360 degree scan from q would see (GoalContext::informationGain) and
// L the path distance to q. lambda = 0 picks the most informative candidate wherever it is;
// as lambda grows the score is ruled by L and the choice becomes the nearest frontier.
//
// Candidates: for each frontier region, its cell nearest to the robot and up to
// samples_per_region - 1 more of its cells drawn uniformly (without replacement) from the
// run's seeded generator, so a large region is represented along its length.
#include <algorithm>
#include <cmath>
#include <limits>

#include "strategy/baseline_selectors.h"

namespace exsim {

namespace {

class InfoGainSelector final : public GoalSelector {
 public:
  InfoGainSelector(double lambda_per_m, int samples)
      : lambda_per_m_(lambda_per_m), samples_(samples) {}

  std::optional<Goal> choose(GoalContext& context) override {
    const GridGeometry& g = context.knowledge().geometry();
    struct Candidate {
      Cell q;
      double gain, bound;  // bound: the score if the path were the straight line
    };
    std::vector<Candidate> candidates;
    for (const FrontierRegionInfo& r : context.frontierRegions()) {
      std::vector<Cell> cells{r.nearest_cell};
      std::vector<std::uint32_t> pool = r.cells;
      for (int k = 1; k < samples_ && !pool.empty(); ++k) {
        const std::size_t i = uniformBelow(context.rng(), pool.size());
        cells.push_back(g.cellAt(pool[i]));
        pool[i] = pool.back();
        pool.pop_back();
      }
      for (const Cell& q : cells) {
        const double a = context.informationGain(q);
        candidates.push_back({q, a, a * std::exp(-lambda_per_m_ * context.euclideanDistance(q))});
      }
    }
    // Best bound first (ties: the order drawn): a path is never shorter than the straight
    // line, so once a bound falls below the best score no later candidate can win, and each
    // path query only needs to look as far as would still beat the best.
    std::stable_sort(candidates.begin(), candidates.end(),
                     [](const Candidate& a, const Candidate& b) { return a.bound > b.bound; });
    std::optional<Goal> best;
    double best_score = -1.0;
    for (const Candidate& c : candidates) {
      if (best && c.bound <= best_score) break;
      double within = std::numeric_limits<double>::infinity();
      if (best && lambda_per_m_ > 0.0 && best_score > 0.0)
        within = std::log(c.gain / best_score) / lambda_per_m_;
      const double L = context.pathDistance(c.q, within);
      if (!std::isfinite(L)) continue;
      const double score = c.gain * std::exp(-lambda_per_m_ * L);
      if (score > best_score) best_score = score, best = Goal{c.q, c.q};
    }
    return best;
  }

 private:
  double lambda_per_m_;
  int samples_;
};

}  // namespace

void registerInfoGainStrategy(StrategyRegistry& registry) {
  StrategyInfo info;
  info.id = "info-gain";
  info.description =
      "Gonzalez-Banos & Latombe 2002: the candidate near a frontier maximising "
      "gain * exp(-lambda * path); stop and scan at each goal";
  info.selector = "info-gain";
  info.timing = {true, false};
  info.params = {
      {"lambda_per_m", "Weight of the path distance in exp(-lambda L) [1/m]", 0.2, 0.0, 100.0},
      {"samples_per_region", "Candidate cells per frontier region (the nearest + random ones)", 3,
       1, 1000}};
  registry.addSelector(std::move(info), [](const StrategyParams& p) {
    return std::make_unique<InfoGainSelector>(p.get("lambda_per_m"),
                                              static_cast<int>(p.get("samples_per_region")));
  });
}

}  // namespace exsim
