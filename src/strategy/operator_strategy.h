#pragma once

#include "strategy/strategy.h"

namespace exsim {

/// The registry key of the manual strategy.
inline constexpr const char* kOperatorStrategyId = "operator";

/// A manual strategy: a human (or an input script) drives through Simulation::setManualCommand
/// and ends the run with Simulation::finishManual; the simulation plans nothing. Recorded like
/// any strategy, under the id "operator" (paper section 5, Figs. 9-10).
class OperatorStrategy final : public Strategy {
 public:
  std::string id() const override { return kOperatorStrategyId; }
  /// Always Continue: the operator decides outside the simulation.
  StrategyAction decide(const StrategyView& view) override;
  bool manual() const override { return true; }
};

/// Adds "operator" (OperatorStrategy) to 'registry'.
void registerOperatorStrategy(StrategyRegistry& registry);

}  // namespace exsim
