#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "mapping/frontier_regions.h"
#include "mapping/knowledge_map.h"
#include "sensor/scanner.h"

namespace exsim {
namespace {

// World boxes in metres; cells whose centre lies inside are set.
void fillBox(TruthMap& t, double x0, double y0, double x1, double y1, CellState s) {
  const GridGeometry& g = t.geometry();
  for (int y = 0; y < g.height; ++y) {
    for (int x = 0; x < g.width; ++x) {
      const Vec2 c = g.cellCenter({x, y});
      if (c.x > x0 && c.x < x1 && c.y > y0 && c.y < y1) t.at({x, y}) = s;
    }
  }
}

GridGeometry geometry(double w_m, double h_m) {
  GridGeometry g;
  g.resolution = 0.01;
  g.width = static_cast<int>(std::lround(w_m / g.resolution));
  g.height = static_cast<int>(std::lround(h_m / g.resolution));
  return g;
}

// A closed 6 x 4 m room (interior [0.1, 6.1] x [0.1, 4.1]); everything else occupied.
TruthMap closedRoom() {
  TruthMap t(geometry(6.2, 4.2), CellState::Occupied);
  fillBox(t, 0.1, 0.1, 6.1, 4.1, CellState::Free);
  return t;
}

// The same room with a 1 m doorway in its east wall (x in [6.1, 6.2], y in [1.6, 2.6]) into a
// second 4 x 4 m room (interior [6.2, 10.2] x [0.1, 4.1]).
TruthMap roomWithDoorway() {
  TruthMap t(geometry(10.3, 4.2), CellState::Occupied);
  fillBox(t, 0.1, 0.1, 6.1, 4.1, CellState::Free);
  fillBox(t, 6.2, 0.1, 10.2, 4.1, CellState::Free);
  fillBox(t, 6.0, 1.6, 6.3, 2.6, CellState::Free);
  return t;
}

KnowledgeMap scanOnce(const TruthMap& truth, Pose2 pose, bool exact = true) {
  MappingConfig mc;
  mc.frontier.exact_unknown_square = exact;
  KnowledgeMap map(truth.geometry(), mc);
  RotatingScanner scanner(scannerPreset("vz400"));
  for (int k = 0; k < scanner.beamsPerRevolution(); ++k) {
    map.scanBeam(truth, {pose.x, pose.y}, pose.theta + scanner.beamAngle(k), scanner.config());
  }
  return map;
}

// Robot poses at least 0.5 m from every wall; the first is the centre.
const std::vector<Pose2> kPoses = {{3.1, 2.1, 0.0},   {1.0, 1.0, 0.3}, {5.2, 3.4, -1.0},
                                   {0.6, 3.5, 2.0},   {4.4, 0.7, 0.0}, {2.0, 2.9, 1.0},
                                   {5.55, 0.65, 0.7}, {5.5, 2.1, 0.0}};

class ValidFrontierRule : public ::testing::TestWithParam<bool> {};

TEST_P(ValidFrontierRule, ClosedRoomOneRevolutionLeavesNone) {
  const TruthMap truth = closedRoom();
  for (const Pose2& p : kPoses) {
    const KnowledgeMap map = scanOnce(truth, p, GetParam());
    // The naive rule would see plenty: slivers between beams and unhit wall cells.
    EXPECT_GT(map.frontierCells().size(), 100u);
    const auto valid = validFrontierCells(map);
    EXPECT_TRUE(valid.empty()) << "pose " << p.x << "," << p.y << ": " << valid.size()
                               << " valid frontier cells";
    EXPECT_TRUE(validFrontierRegions(map).empty());
    std::uint32_t hint = 0;  // a cell that is no frontier at all
    EXPECT_FALSE(map.anyValidFrontier(&hint));
    EXPECT_FALSE(map.anyValidFrontier());
  }
}

TEST_P(ValidFrontierRule, DoorwayLeavesValidFrontiersOnlyThroughIt) {
  const TruthMap truth = roomWithDoorway();
  for (const Pose2& p : kPoses) {
    const KnowledgeMap map = scanOnce(truth, p, GetParam());
    const auto valid = validFrontierCells(map);
    EXPECT_FALSE(valid.empty()) << "pose " << p.x << "," << p.y;
    EXPECT_FALSE(validFrontierRegions(map).empty());
    // The quick test agrees, and its hint names a valid cell, tried first next time.
    std::uint32_t hint = 0xFFFFFFFFu;
    EXPECT_TRUE(map.anyValidFrontier(&hint));
    EXPECT_TRUE(std::find(valid.begin(), valid.end(), hint) != valid.end());
    EXPECT_TRUE(map.anyValidFrontier(&hint));
    // "At the doorway": within one robot radius (0.35 m) of the opening, the segment
    // x = 6.1, y in [1.6, 2.6]; "beyond": past the room's east wall face, x >= 6.1.
    int inside = 0;
    for (auto i : valid) {
      const Vec2 c = map.geometry().cellCenter(map.geometry().cellAt(i));
      const double dy = c.y < 1.6 ? 1.6 - c.y : (c.y > 2.6 ? c.y - 2.6 : 0.0);
      const double to_door = std::hypot(6.1 - c.x, dy);
      if (c.x < 6.1 && to_door > 0.35) ++inside;
    }
    EXPECT_EQ(inside, 0) << "pose " << p.x << "," << p.y;
  }
}

INSTANTIATE_TEST_SUITE_P(ExactAndAligned, ValidFrontierRule, ::testing::Values(true, false));

TEST(ValidFrontier, ExactRuleAdmitsNoCellInFrontOfTheDoorway) {
  // From this pose the aligned 3 x 3 block rule admits sliver cells up to ~15 cm inside the
  // room in front of the doorway (a fully unknown block lies diagonally beyond the jamb);
  // the exact rule needs an all-unknown square touching the cell itself.
  const TruthMap truth = roomWithDoorway();
  const Pose2 p{5.2, 3.4, -1.0};
  auto insideCount = [&](const KnowledgeMap& map) {
    int n = 0;
    for (auto i : validFrontierCells(map)) {
      n += map.geometry().cellCenter(map.geometry().cellAt(i)).x < 6.1 ? 1 : 0;
    }
    return n;
  };
  EXPECT_GT(insideCount(scanOnce(truth, p, false)), 0);
  EXPECT_EQ(insideCount(scanOnce(truth, p, true)), 0);
}

TEST(ValidFrontier, RulePartsCanBeSwitchedOff) {
  // With both parts off every frontier cell is valid: the naive rule.
  const TruthMap truth = closedRoom();
  MappingConfig mc;
  mc.frontier.require_passable = false;
  mc.frontier.min_unknown_block_m = 0.0;
  KnowledgeMap map(truth.geometry(), mc);
  RotatingScanner scanner(scannerPreset("vz400"));
  for (int k = 0; k < 360; ++k)
    map.scanBeam(truth, {3.1, 2.1}, scanner.beamAngle(k), scanner.config());
  EXPECT_EQ(validFrontierCells(map).size(), map.frontierCells().size());
  EXPECT_EQ(map.unknownSquareSideCells(), 0);
}

}  // namespace
}  // namespace exsim

namespace exsim {
namespace {

TEST(FrontierRegions, EightConnectedComponentsWithCentroids) {
  GridGeometry g;
  g.width = 20;
  g.height = 20;
  g.origin_x = -1.0;
  g.origin_y = 2.0;
  MappingConfig mc;
  mc.robot_radius_m = 0.01;
  mc.frontier.require_passable = false;
  mc.frontier.min_unknown_block_m = 0.0;  // every frontier cell is valid
  KnowledgeMap m(g, mc);
  m.markFree(g.index({2, 2}));    // frontier: its 4 neighbours, one diamond = one region
  m.markFree(g.index({10, 10}));  // a second diamond
  m.markFree(g.index({12, 10}));  // shares (11,10) with it: same region, 7 cells
  const auto regions = validFrontierRegions(m);
  ASSERT_EQ(regions.size(), 2u);
  EXPECT_EQ(regions[0].cells.size(), 4u);
  EXPECT_NEAR(regions[0].centroid_x, -1.0 + 0.025, 1e-12);  // centre of cell (2,2)
  EXPECT_NEAR(regions[0].centroid_y, 2.0 + 0.025, 1e-12);
  EXPECT_EQ(regions[1].cells.size(), 7u);
  // Cells (9,10) (11,10) (13,10) (10,9) (10,11) (12,9) (12,11): mean x = 11, mean y = 10.
  EXPECT_NEAR(regions[1].centroid_x, -1.0 + 0.115, 1e-12);
  EXPECT_NEAR(regions[1].centroid_y, 2.0 + 0.105, 1e-12);
  EXPECT_TRUE(std::is_sorted(regions[1].cells.begin(), regions[1].cells.end()));
  // Diagonal contact is enough: (5,5) and (6,6) free give diamonds touching at (5,6)/(6,5).
  KnowledgeMap d(g, mc);
  d.markFree(g.index({5, 5}));
  d.markFree(g.index({6, 6}));
  EXPECT_EQ(validFrontierRegions(d).size(), 1u);
}

}  // namespace
}  // namespace exsim
