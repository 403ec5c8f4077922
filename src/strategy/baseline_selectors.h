#pragma once

#include "strategy/strategy.h"

namespace exsim {

// The literature's baselines (docs/strategies.md), one file each.

/// `nearest-euclid` (Yamauchi 1997): the region nearest as the crow flies.
void registerNearestEuclidStrategy(StrategyRegistry& registry);
/// `info-gain` (Gonzalez-Banos & Latombe 2002): maximise A(q) exp(-lambda L(q)).
void registerInfoGainStrategy(StrategyRegistry& registry);
/// `cost-utility` (Burgard et al. 2005, one robot): maximise U - beta V.
void registerCostUtilityStrategy(StrategyRegistry& registry);
/// `random-frontier`: a seeded uniformly random region, the floor.
void registerRandomFrontierStrategy(StrategyRegistry& registry);

}  // namespace exsim
