#include "strategy/operator_strategy.h"

#include <gtest/gtest.h>

namespace exsim {
namespace {

TEST(OperatorStrategy, IsRegisteredAsManualUnderItsId) {
  const auto s = defaultStrategyRegistry().create("operator");
  EXPECT_EQ(s->id(), "operator");
  EXPECT_TRUE(s->manual());
  EXPECT_NE(defaultStrategyRegistry().description("operator").find("exsim view --operator"),
            std::string::npos);
  // The paper's strategies are not manual.
  for (const char* id : {"ssrg", "srg", "crs", "cr"})
    EXPECT_FALSE(defaultStrategyRegistry().create(id)->manual()) << id;
}

TEST(OperatorStrategy, NeverAsksForAPlanOrAScan) {
  OperatorStrategy s;
  KnowledgeMap map(GridGeometry{0.1, 0, 0, 4, 4}, MappingConfig{});
  // Every combination of the seven event flags.
  for (int bits = 0; bits < (1 << 7); ++bits) {
    StrategyEvents e;
    e.scan_finished = bits & 1;
    e.goal_reached = bits & 2;
    e.goal_explored = bits & 4;
    e.path_blocked = bits & 8;
    e.contact = bits & 16;
    e.follow_failed = bits & 32;
    e.idle = bits & 64;
    EXPECT_EQ(s.decide({map, Pose2{}, 1.0, e}), StrategyAction::Continue) << bits;
  }
}

}  // namespace
}  // namespace exsim
