#include "strategy/strategy.h"

#include <gtest/gtest.h>

#include "grid/error.h"

namespace exsim {
namespace {

StrategyAction decide(Strategy& s, StrategyEvents e) {
  KnowledgeMap map(GridGeometry{0.1, 0, 0, 4, 4}, MappingConfig{});
  return s.decide({map, Pose2{}, 0.0, e});
}

TEST(StrategyRegistry, BuiltinsAreThePapersFourInOrder) {
  // The paper's four, then the manual "operator" (driven in exsim view).
  EXPECT_EQ(defaultStrategyRegistry().ids(),
            (std::vector<std::string>{"ssrg", "srg", "crs", "cr", "operator"}));
  for (const auto& id : defaultStrategyRegistry().ids())
    EXPECT_EQ(defaultStrategyRegistry().create(id)->id(), id);
}

TEST(StrategyRegistry, UnknownIdIsAnInputErrorListingTheKnownOnes) {
  try {
    defaultStrategyRegistry().create("nope");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("ssrg, srg, crs, cr"), std::string::npos);
  }
}

TEST(StrategyRegistry, DuplicateRegistrationIsRejected) {
  StrategyRegistry r;
  registerBuiltinStrategies(r);
  EXPECT_THROW(registerBuiltinStrategies(r), std::logic_error);
}

// SPEC 7's table, row by row.
struct Row {
  const char* id;
  StrategyAction at_goal;
  StrategyAction goal_explored;
};

TEST(FrontierStrategies, FollowTheSpecTable) {
  const Row rows[] = {{"ssrg", StrategyAction::StopAndScan, StrategyAction::Continue},
                      {"srg", StrategyAction::Replan, StrategyAction::Continue},
                      {"crs", StrategyAction::StopAndScan, StrategyAction::Replan},
                      {"cr", StrategyAction::Replan, StrategyAction::Replan}};
  for (const Row& row : rows) {
    SCOPED_TRACE(row.id);
    auto s = defaultStrategyRegistry().create(row.id);
    StrategyEvents reached;
    reached.goal_reached = true;
    EXPECT_EQ(decide(*s, reached), row.at_goal);
    StrategyEvents explored;
    explored.goal_explored = true;
    EXPECT_EQ(decide(*s, explored), row.goal_explored);
    EXPECT_EQ(decide(*s, {}), StrategyAction::Continue);
    // Blocked paths and contacts are replanned at once, without stopping, by all four.
    StrategyEvents blocked;
    blocked.path_blocked = true;
    blocked.goal_reached = true;
    EXPECT_EQ(decide(*s, blocked), StrategyAction::Replan);
    EXPECT_EQ(s->replanReason(blocked), ReplanReason::PathBlocked);
    StrategyEvents contact;
    contact.contact = true;
    EXPECT_EQ(decide(*s, contact), StrategyAction::Replan);
    EXPECT_EQ(s->replanReason(contact), ReplanReason::Contact);
    StrategyEvents scanned;
    scanned.scan_finished = true;
    EXPECT_EQ(decide(*s, scanned), StrategyAction::Replan);
  }
}

}  // namespace
}  // namespace exsim
