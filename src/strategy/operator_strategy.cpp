#include "strategy/operator_strategy.h"

#include <memory>

namespace exsim {

StrategyAction OperatorStrategy::decide(const StrategyView& /*view*/) {
  // Nothing to decide: the commands come from the keyboard through the simulation.
  return StrategyAction::Continue;
}

void registerOperatorStrategy(StrategyRegistry& registry) {
  registry.add(kOperatorStrategyId,
               "Manual: an operator drives with the keyboard in `exsim view --operator`, seeing "
               "only the knowledge map",
               [] { return std::make_unique<OperatorStrategy>(); });
}

}  // namespace exsim
