#include "strategy/strategy.h"

#include <gtest/gtest.h>

#include "grid/error.h"

namespace exsim {
namespace {

StrategyAction decide(Strategy& s, StrategyEvents e) {
  KnowledgeMap map(GridGeometry{0.1, 0, 0, 4, 4}, MappingConfig{});
  return s.decide({map, Pose2{}, 0.0, e});
}

TEST(StrategyRegistry, BuiltinsAreThePapersFourThenTheBaselines) {
  // The paper's four, the literature's baselines, then the manual "operator" (exsim view).
  EXPECT_EQ(defaultStrategyRegistry().ids(),
            (std::vector<std::string>{"ssrg", "srg", "crs", "cr", "nearest-euclid", "info-gain",
                                      "cost-utility", "random-frontier", "operator"}));
  for (const char* id : {"ssrg", "srg", "crs", "cr"})
    EXPECT_EQ(defaultStrategyRegistry().info(id).selector, "closest") << id;
  EXPECT_EQ(defaultStrategyRegistry().info("operator").selector, "manual");
  EXPECT_TRUE(defaultStrategyRegistry().info("operator").manual);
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

TEST(StrategyRegistry, SettingsChooseTheTimingOfAnySelector) {
  // info-gain stops at its goals by default; under cr's timing it replans instead.
  StrategyParams p = defaultStrategyRegistry().defaultParams("info-gain");
  EXPECT_TRUE(p.timing.stop_at_goal);
  EXPECT_DOUBLE_EQ(p.get("lambda_per_m"), 0.2);
  p.timing = {false, true};
  auto s = defaultStrategyRegistry().create("info-gain", &p);
  StrategyEvents reached;
  reached.goal_reached = true;
  EXPECT_EQ(decide(*s, reached), StrategyAction::Replan);
  StrategyEvents explored;
  explored.goal_explored = true;
  EXPECT_EQ(decide(*s, explored), StrategyAction::Replan);
  EXPECT_TRUE(s->watchesGoalFrontier());
  EXPECT_NE(s->selector(), nullptr);
  EXPECT_THROW(p.get("no_such_key"), std::logic_error);
}

TEST(StrategyRegistry, AnAbandonedGoalIsReplannedAtOnce) {
  StrategyEvents e;
  e.goal_abandoned = true;
  for (const char* id : {"ssrg", "srg", "crs", "cr"}) {
    auto s = defaultStrategyRegistry().create(id);
    EXPECT_EQ(decide(*s, e), StrategyAction::Replan) << id;
    EXPECT_EQ(s->replanReason(e), ReplanReason::GoalAbandoned) << id;
  }
}

}  // namespace
}  // namespace exsim
