// Goal selectors on maps where their choice is known by construction, the context's distance
// and gain queries, and whole runs of the selectors (abandonment, area, return home).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <map>

#include "experiment/run_output.h"
#include "experiment/single_run.h"
#include "grid/error.h"
#include "planning/frontier_search.h"
#include "planning/grid_dijkstra.h"
#include "planning/information_gain.h"
#include "planning/path_distance_field.h"
#include "sim/goal_context.h"
#include "sim/simulation.h"

namespace exsim {
namespace {

constexpr double kRes = 0.05;

// A knowledge map of w x h metres at 5 cm: every cell known free except the unknown boxes
// and the occupied ones (world metres, cells whose centre lies inside).
struct Box {
  double x0, y0, x1, y1;
};
KnowledgeMap knownMap(double w, double h, const std::vector<Box>& unknown,
                      const std::vector<Box>& occupied) {
  GridGeometry g;
  g.resolution = kRes;
  g.width = static_cast<int>(std::lround(w / kRes));
  g.height = static_cast<int>(std::lround(h / kRes));
  MappingConfig mc;
  mc.robot_radius_m = 0.2;
  KnowledgeMap m(g, mc);
  auto inside = [](const std::vector<Box>& boxes, Vec2 c) {
    for (const Box& b : boxes) {
      if (c.x > b.x0 && c.x < b.x1 && c.y > b.y0 && c.y < b.y1) return true;
    }
    return false;
  };
  for (int y = 0; y < g.height; ++y) {
    for (int x = 0; x < g.width; ++x) {
      const Vec2 c = g.cellCenter({x, y});
      if (inside(occupied, c))
        m.markOccupied(g.index({x, y}));
      else if (!inside(unknown, c))
        m.markFree(g.index({x, y}));
    }
  }
  return m;
}

// One decision's context on 'map' with the robot at 'pose'.
struct Decision {
  Decision(const KnowledgeMap& map, Pose2 pose) : map(map), pose(pose) {
    ws.begin(map.geometry().width, map.geometry().height);
  }
  std::optional<Goal> choose(const std::string& strategy, const StrategyParams* params = nullptr) {
    const Cell rc = map.geometry().toCell(pose.x, pose.y);
    gains.reset(30.0);
    SimGoalContext ctx(map, pose, 0.0, rc, rc, nullptr, gains, true, field, rng,
                       [&]() -> const FrontierSearchResult& {
                         closest = closestFrontier(map, rc, ws);
                         return closest;
                       });
    auto s = defaultStrategyRegistry().create(strategy, params);
    return s->selector()->choose(ctx);
  }
  const KnowledgeMap& map;
  Pose2 pose;
  DijkstraWorkspace ws;
  PathDistanceField field;
  InformationGainCache gains;
  std::mt19937_64 rng{7};
  FrontierSearchResult closest;
};

// A wall (x = 2.0 .. 2.1, y < 3) between the robot at (1.7, 1.3) and an unknown box right
// behind it (0.5 m as the crow flies, ~3.6 m around the wall's end), and an unknown strip
// along the west edge 1.2 m away: straight-line distance prefers the box behind the wall,
// path distance the strip.
KnowledgeMap wallMap() {
  return knownMap(6.0, 5.0, {{2.1, 0.0, 3.6, 1.5}, {0.0, 0.0, 0.5, 5.0}}, {{2.0, 0.0, 2.1, 3.0}});
}

TEST(GoalSelection, NearestEuclidGoesBehindTheWallClosestDoesNot) {
  const KnowledgeMap map = wallMap();
  Decision d(map, {1.7, 1.3, 0.0});
  const auto euclid = d.choose("nearest-euclid");
  ASSERT_TRUE(euclid);
  const Vec2 e = map.geometry().cellCenter(euclid->cell);
  EXPECT_GT(e.x, 2.0) << "the box behind the wall is nearer as the crow flies";
  const auto closest = d.choose("ssrg");
  ASSERT_TRUE(closest);
  const Vec2 c = map.geometry().cellCenter(*closest->frontier);
  EXPECT_LT(c.x, 0.6) << "the west strip is nearer along a path";
  // The context's path distances say why: the box is several metres away along a path.
  d.field.reset(map, map.geometry().toCell(1.7, 1.3), true);
  EXPECT_GT(d.field.distanceM(euclid->cell), 3.0);
  EXPECT_LT(d.field.distanceM(euclid->cell), 6.0);
  EXPECT_LT(d.field.distanceM(*closest->frontier), 1.5);
}

// A closet (0.6 x 0.6 m unknown, 1 m east of the robot) and a large unknown room (2.5 x 4 m)
// behind a wall to the west, through a door at its south end (~5 m of path): info-gain takes
// the room when distance is cheap and the closet when it is not.
KnowledgeMap closetAndRoom() {
  return knownMap(12.0, 6.0, {{6.9, 2.7, 7.5, 3.3}, {0.0, 1.0, 2.5, 5.0}}, {{4.0, 1.0, 4.1, 6.0}});
}

TEST(GoalSelection, InfoGainPicksTheRoomForSmallLambdaAndTheClosetForLarge) {
  const KnowledgeMap map = closetAndRoom();
  const Pose2 robot{6.0, 3.0, 0.0};
  StrategyParams p = defaultStrategyRegistry().defaultParams("info-gain");
  p.values["lambda_per_m"] = 0.0;
  Decision d0(map, robot);
  const auto room = d0.choose("info-gain", &p);
  ASSERT_TRUE(room);
  EXPECT_LT(map.geometry().cellCenter(room->cell).x, 3.0);
  p.values["lambda_per_m"] = 5.0;
  Decision d1(map, robot);
  const auto closet = d1.choose("info-gain", &p);
  ASSERT_TRUE(closet);
  EXPECT_GT(map.geometry().cellCenter(closet->cell).x, 6.5);
  // cost-utility: a large beta (distance expensive) also takes the closet, beta 0 the room.
  StrategyParams c = defaultStrategyRegistry().defaultParams("cost-utility");
  c.values["beta_m2_per_m"] = 0.0;
  Decision d2(map, robot);
  EXPECT_LT(map.geometry().cellCenter(d2.choose("cost-utility", &c)->cell).x, 3.0);
  c.values["beta_m2_per_m"] = 1000.0;
  Decision d3(map, robot);
  EXPECT_GT(map.geometry().cellCenter(d3.choose("cost-utility", &c)->cell).x, 6.5);
}

TEST(GoalSelection, RandomFrontierIsSeededAndPicksEveryRegion) {
  const KnowledgeMap map = closetAndRoom();
  std::map<bool, int> picks;  // west room or not
  for (int k = 0; k < 40; ++k) {
    Decision d(map, {6.0, 3.0, 0.0});
    d.rng.seed(static_cast<std::uint64_t>(k));
    ++picks[map.geometry().cellCenter(d.choose("random-frontier")->cell).x < 3.0];
  }
  EXPECT_GT(picks[true], 5);
  EXPECT_GT(picks[false], 5);
  Decision a(map, {6.0, 3.0, 0.0}), b(map, {6.0, 3.0, 0.0});
  EXPECT_EQ(a.choose("random-frontier")->cell, b.choose("random-frontier")->cell);
}

TEST(PathDistanceField, EqualsTheSearchFieldOnAKnownMap) {
  // Fully known (no frontier): gridDijkstra floods the component, the field answers lazily.
  const KnowledgeMap map = knownMap(6.0, 5.0, {}, {{2.0, 0.0, 2.1, 3.0}, {3.5, 2.0, 4.5, 2.6}});
  const GridGeometry& g = map.geometry();
  const Cell start = g.toCell(1.5, 0.5);
  DijkstraWorkspace ws;
  const GridSearchOutcome o = gridDijkstra(KnowledgeMapView(map, true), g.index(start), ws);
  ASSERT_FALSE(o.found);
  PathDistanceField field;
  field.reset(map, start, true);
  // Far cells first, then near ones (the field resumes, then answers from what it settled).
  for (int y = g.height - 1; y >= 0; y -= 3) {
    for (int x = g.width - 1; x >= 0; x -= 3) {
      const std::size_t i = g.index({x, y});
      EXPECT_EQ(field.scaledDistance({x, y}), ws.scaledDistance(i)) << x << "," << y;
    }
  }
  // Around the wall: longer than the straight line.
  EXPECT_GT(field.distanceM(g.toCell(2.6, 0.5)), 5.0);
}

// The planner's C-space without goals: the reference flood for the field.
struct NoGoalView {
  const KnowledgeMap* map;
  int width() const { return map->geometry().width; }
  int height() const { return map->geometry().height; }
  bool traversable(std::size_t i, int, int) const { return plannerTraversable(*map, i, true); }
  bool goal(std::size_t) const { return false; }
};

TEST(PathDistanceField, NearThenFarQueriesWithBoundsEqualTheFullFlood) {
  // Unknown space on the right (frontiers), two walls: the field's caps grow query by query.
  const KnowledgeMap map =
      knownMap(12.0, 6.0, {{8.0, 0.0, 12.0, 6.0}}, {{2.0, 0.0, 2.1, 4.0}, {5.0, 2.0, 5.1, 6.0}});
  const GridGeometry& g = map.geometry();
  const Cell start = g.toCell(1.0, 1.0);
  DijkstraWorkspace ws;
  ASSERT_FALSE(gridDijkstra(NoGoalView{&map}, g.index(start), ws).found);
  PathDistanceField field;
  field.reset(map, start, true);
  std::vector<Cell> cells;
  for (int r = 0; r < std::max(g.width, g.height); r += 7) {
    cells.push_back({std::min(start.x + r, g.width - 1), start.y});
    cells.push_back({std::min(start.x + r, g.width - 1), std::min(start.y + r / 2, g.height - 1)});
  }
  std::size_t finite = 0;
  for (const Cell& c : cells) {
    const std::uint32_t truth = ws.scaledDistance(g.index(c));
    for (const std::uint32_t within :
         {kMaxScaledDistance, 300u * kOrthogonalStepCost, 40u * kOrthogonalStepCost}) {
      const std::uint32_t expect = truth <= within ? truth : kUnreachedDistance;
      EXPECT_EQ(field.scaledDistance(c, within), expect)
          << c.x << "," << c.y << " within " << within;
    }
    finite += truth != kUnreachedDistance;
  }
  EXPECT_GT(finite, cells.size() / 2);
  // A frontier cell (unknown): the distance to stand beside it, one step past a neighbour.
  const Cell frontier = g.toCell(8.02, 1.0);
  ASSERT_TRUE(map.isFrontier(g.index(frontier)));
  double beside = std::numeric_limits<double>::infinity();
  for (int k = 0; k < 8; ++k) {
    const Cell n{frontier.x + kGridDirections[k].dx, frontier.y + kGridDirections[k].dy};
    const std::uint32_t d = ws.scaledDistance(g.index(n));
    if (d != kUnreachedDistance)
      beside = std::min(beside, (d + (k < 4 ? kOrthogonalStepCost : kDiagonalStepCost)) /
                                    kStepCostPerCell * g.resolution);
  }
  EXPECT_DOUBLE_EQ(field.distanceM(frontier), beside);
  EXPECT_TRUE(std::isinf(field.distanceM(frontier, beside - 0.05)));
}

TEST(InformationGain, UnknownDiscIsItsAreaAndWallsStopRays) {
  // All unknown but the robot's cell: the disc of radius 2 m.
  const KnowledgeMap open = knownMap(10.0, 10.0, {{0.0, 0.0, 10.0, 10.0}}, {});
  EXPECT_NEAR(informationGain(open, open.geometry().toCell(5.0, 5.0), 2.0), M_PI * 4.0,
              0.05 * M_PI * 4.0);
  // Nothing unknown: nothing to gain.
  const KnowledgeMap known = knownMap(10.0, 10.0, {}, {});
  EXPECT_DOUBLE_EQ(informationGain(known, known.geometry().toCell(5.0, 5.0), 2.0), 0.0);
  // A known wall ring at 1 m hides the unknown beyond it: only the unknown inside counts.
  const KnowledgeMap walled = knownMap(
      10.0, 10.0, {{0.0, 0.0, 10.0, 10.0}},
      {{3.9, 3.9, 6.1, 4.0}, {3.9, 6.0, 6.1, 6.1}, {3.9, 3.9, 4.0, 6.1}, {6.0, 3.9, 6.1, 6.1}});
  EXPECT_LT(informationGain(walled, walled.geometry().toCell(5.0, 5.0), 4.0), 4.5);
}

TEST(InformationGain, TheCacheRecomputesExactlyWhenCellsInRangeBecomeKnown) {
  // 10 x 10 m, all unknown: a gain at (2, 2) with range 2 m.
  KnowledgeMap map = knownMap(10.0, 10.0, {{0.0, 0.0, 10.0, 10.0}}, {});
  const GridGeometry& g = map.geometry();
  InformationGainCache cache;
  cache.reset(2.0);
  const Cell c = g.toCell(2.0, 2.0);
  const double a = cache.gain(map, c);
  EXPECT_DOUBLE_EQ(a, informationGain(map, c, 2.0));
  EXPECT_EQ(cache.computed(), 1u);
  // A cell far beyond reach becomes known: reused.
  map.markFree(g.index(g.toCell(9.0, 9.0)));
  EXPECT_DOUBLE_EQ(cache.gain(map, c), a);
  EXPECT_EQ(cache.computed(), 1u);
  // A cell within range becomes occupied: recomputed, and it equals a fresh computation.
  for (double x = 2.5; x < 2.6; x += kRes) map.markOccupied(g.index(g.toCell(x, 2.0)));
  const double b = cache.gain(map, c);
  EXPECT_EQ(cache.computed(), 2u);
  EXPECT_DOUBLE_EQ(b, informationGain(map, c, 2.0));
  EXPECT_LT(b, a);
  // A new range: rays of that range, not the old ones.
  cache.reset(3.0);
  EXPECT_DOUBLE_EQ(cache.gain(map, c), informationGain(map, c, 3.0));
  EXPECT_GT(cache.gain(map, c), b);
}

TEST(KnowledgeMap, TileCountsAreTheKnownCellsOfTheirTiles) {
  const KnowledgeMap map = knownMap(3.0, 2.0, {{0.5, 0.5, 2.5, 1.5}}, {{0.0, 0.0, 0.3, 2.0}});
  const GridGeometry& g = map.geometry();
  const int t = 1 << KnowledgeMap::kTileShift;
  for (int ty = 0; ty < map.tilesY(); ++ty) {
    for (int tx = 0; tx < map.tilesX(); ++tx) {
      std::uint64_t known = 0;
      for (int y = ty * t; y < std::min(g.height, (ty + 1) * t); ++y)
        for (int x = tx * t; x < std::min(g.width, (tx + 1) * t); ++x)
          known += map.state(g.index({x, y})) != CellState::Unknown;
      EXPECT_EQ(map.knownInTiles(tx, tx, ty, ty), known) << tx << "," << ty;
    }
  }
  EXPECT_EQ(map.knownInTiles(-5, 1000, -5, 1000), map.freeCount() + map.occupiedCount());
}

// Whole runs.

std::shared_ptr<const World> simpleWorld() {
  static std::shared_ptr<const World> w = [] {
    MapOptions o;
#ifdef EXSIM_SANITIZED
    o.resolution_m = 0.04;
#endif
    return loadWorld("simple", o);
  }();
  return w;
}

// A selector that insists on a cell no plan reaches (far outside the map's free space) first,
// then defers to the closest frontier: defined here only, as a user's one-file strategy.
class UnreachableFirstSelector final : public GoalSelector {
 public:
  std::optional<Goal> choose(GoalContext& ctx) override {
    const Cell corner{1, 1};  // inside the outer wall: never traversable
    if (ctx.allowed(corner)) return Goal{corner, corner};
    const FrontierSearchResult& r = ctx.closestFrontier();
    if (!r.found) return std::nullopt;
    return Goal{r.goal, r.frontier};
  }
};

// Registers 'Selector' (stop and scan at each goal) under 'id' once: the one-file path of a
// user's strategy.
template <class Selector>
void registerTestSelector(const std::string& id, const std::string& description) {
  StrategyRegistry& reg = strategyRegistry();
  if (reg.contains(id)) return;
  StrategyInfo info;
  info.id = id;
  info.description = description;
  info.selector = id;
  info.timing = {true, false};
  reg.addSelector(info, [](const StrategyParams&) { return std::make_unique<Selector>(); });
}

TEST(GoalSelectionRuns, AnUnreachableGoalIsAbandonedAndTheRunCompletes) {
  registerTestSelector<UnreachableFirstSelector>("test-unreachable-first",
                                                 "tests: an unreachable goal first");
  SimConfig config;
  auto w = simpleWorld();
  const RunResult r =
      runExploration(w, config, "test-unreachable-first", startForSeed(*w, config, 1));
  EXPECT_EQ(r.status, RunStatus::Complete);
  EXPECT_GE(r.metrics.goals_abandoned, 1);
  bool abandoned = false;
  for (const RunEvent& e : r.events)
    abandoned |= e.kind == "abandon" && e.detail.find("unreachable") == 0;
  EXPECT_TRUE(abandoned);
  EXPECT_EQ(r.metrics.contacts, 0);
}

// A selector that prefers unreachable goals (cells just inside the outer wall, all around it,
// a new one each time), and only once none is left the closest frontier: after 16 unreachable
// goals in one decision the simulation must go to the closest reachable frontier itself.
class UnreachableGoalsSelector final : public GoalSelector {
 public:
  std::optional<Goal> choose(GoalContext& ctx) override {
    const GridGeometry& g = ctx.knowledge().geometry();
    for (int x = 1; x < g.width - 1; ++x) {
      for (const Cell c : {Cell{x, 1}, Cell{x, g.height - 2}})
        if (ctx.allowed(c)) return Goal{c, c};
    }
    for (int y = 1; y < g.height - 1; ++y) {
      for (const Cell c : {Cell{1, y}, Cell{g.width - 2, y}})
        if (ctx.allowed(c)) return Goal{c, c};
    }
    const FrontierSearchResult& r = ctx.closestFrontier();
    if (!r.found) return std::nullopt;
    return Goal{r.goal, r.frontier};
  }
};

TEST(GoalSelectionRuns, ASelectorOfUnreachableGoalsStillExploresTheMap) {
  registerTestSelector<UnreachableGoalsSelector>(
      "test-unreachable-goals", "tests: unreachable goals first, then the closest frontier");
  SimConfig config;
  auto w = simpleWorld();
  const Pose2 start = startForSeed(*w, config, 1);
  const RunResult r = runExploration(w, config, "test-unreachable-goals", start);
  const RunResult closest = runExploration(w, config, "ssrg", start);
  EXPECT_EQ(r.status, RunStatus::Complete);
  EXPECT_EQ(r.metrics.contacts, 0);
  EXPECT_GE(r.metrics.goals_abandoned, 16);
  EXPECT_GT(r.metrics.coverage, 0.95 * closest.metrics.coverage);
  bool fell_back = false;
  for (const RunEvent& e : r.events)
    fell_back |= e.kind == "replan" && e.detail.find("closest frontier") != std::string::npos;
  EXPECT_TRUE(fell_back);
}

TEST(GoalSelectionRuns, NoProgressAbandonsTheGoalAndTheRunStillCompletes) {
  SimConfig config;
  config.exploration.goal_no_progress_s = 1.0;  // absurdly impatient: goals are given up
  auto w = simpleWorld();
  const RunResult r = runExploration(w, config, "srg", startForSeed(*w, config, 1));
  EXPECT_NE(r.status, RunStatus::Stuck);
  EXPECT_GE(r.metrics.goals_abandoned, 1);
  EXPECT_GE(r.metrics.replans_by_reason[static_cast<int>(ReplanReason::GoalAbandoned)], 1);
}

TEST(GoalSelectionRuns, TheRobotStaysInTheAreaAndCoverageCountsIt) {
  SimConfig config;
  config.exploration.area = "0,0,5,8";  // the west half of the 10 x 8 m map
  auto w = simpleWorld();
  // A start inside the area (the draw depends on the resolution: take the first that is).
  Pose2 start = startForSeed(*w, config, 1);
  for (std::uint64_t seed = 2; start.x > 4.5 && seed < 100; ++seed)
    start = startForSeed(*w, config, seed);
  ASSERT_LE(start.x, 4.5);
  const RunResult r = runExploration(w, config, "ssrg", start);
  ASSERT_EQ(r.status, RunStatus::Complete);
  // Goals lie inside the area; the body reaches at most a goal-standing offset beyond it.
  for (const TrajectorySample& s : r.trajectory)
    EXPECT_LE(s.pose.x, 5.0 + config.robot.radius_m + 2 * 0.35) << "t=" << s.t;
  EXPECT_GT(r.metrics.coverage, 0.4);  // counted over the area's cells only
  SimConfig all;
  const RunResult whole = runExploration(w, all, "ssrg", start);
  EXPECT_LT(r.metrics.exploration_time_s, whole.metrics.exploration_time_s);
}

TEST(GoalSelectionRuns, AnAreaBeyondTheMapCoversItAndAPolygonItsInside) {
  auto w = simpleWorld();
  SimConfig config;
  config.exploration.area = "-1e12,-1e12,1e12,1e12";
  const Pose2 start = startForSeed(*w, config, 1);
  Simulation all(w, config, makeStrategy("ssrg", config), start);
  std::size_t inside = 0;
  for (const std::uint8_t b : all.inArea()) inside += b;
  EXPECT_EQ(inside, w->truth.geometry().size());
  // A triangle: the cell centres inside it, by the even-odd rule.
  config.exploration.area = "0,0;10,0;0,8";
  Simulation tri(w, config, makeStrategy("ssrg", config), start);
  const GridGeometry& g = w->truth.geometry();
  for (const Cell c :
       {Cell{2, 2}, Cell{g.width - 3, g.height - 3}, Cell{g.width / 4, g.height / 4}}) {
    const Vec2 p = g.cellCenter(c);
    EXPECT_EQ(tri.inArea()[g.index(c)] != 0, p.x / 10.0 + p.y / 8.0 < 1.0) << p.x << "," << p.y;
  }
}

TEST(GoalSelectionRuns, ReturnHomeEndsAtTheStartAndIsTimedApart) {
  SimConfig config;
  config.exploration.return_home = true;
  auto w = simpleWorld();
  const Pose2 start = startForSeed(*w, config, 2);
  Simulation sim(w, config, makeStrategy("crs", config), start);
  while (sim.step()) {
  }
  const RunResult r = sim.result();
  EXPECT_EQ(r.status, RunStatus::Complete);
  EXPECT_LE(std::hypot(sim.pose().x - start.x, sim.pose().y - start.y), 0.3);
  EXPECT_GT(r.metrics.return_path_m, 0.5);
  EXPECT_GT(r.metrics.return_time_s, 1.0);
  EXPECT_NEAR(r.metrics.exploration_time_s + r.metrics.return_time_s, sim.time(), 1e-6);
}

TEST(StrategySettings, AreValidatedNamingTheKey) {
  SimConfig c;
  applySetting(c, "strategy.info-gain.lambda_per_m", "0.7");
  EXPECT_DOUBLE_EQ(c.strategyParams("info-gain").get("lambda_per_m"), 0.7);
  applySetting(c, "strategy.ssrg.stop_at_goal", "false");
  EXPECT_FALSE(c.strategyParams("ssrg").timing.stop_at_goal);
  for (const auto& [key, value] :
       std::vector<std::pair<std::string, std::string>>{{"strategy.info-gain.lambda_per_m", "-1"},
                                                        {"strategy.info-gain.nope", "1"},
                                                        {"strategy.nope.stop_at_goal", "true"},
                                                        {"strategy.ssrg.stop_at_goal", "maybe"},
                                                        {"exploration.area", "1,2,3"},
                                                        {"exploration.area", "3,0,1,2"}}) {
    try {
      applySetting(c, key, value);
      ADD_FAILURE() << key << "=" << value << " was accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << e.what();
    }
  }
  // exploration.area as a YAML list, a box or a polygon.
  SimConfig y;
  loadConfigYaml(y, "exploration:\n  area: [0, 0, 4, 3]\n", "test.yaml");
  EXPECT_EQ(y.exploration.areaPolygon().size(), 4u);
  loadConfigYaml(y, "exploration:\n  area: [[0, 0], [4, 0], [2, 3]]\n", "test.yaml");
  EXPECT_EQ(y.exploration.areaPolygon().size(), 3u);
  EXPECT_THROW(loadConfigYaml(y, "exploration:\n  area: [[0, 0], [4]]\n", "test.yaml"), InputError);
}

}  // namespace
}  // namespace exsim
