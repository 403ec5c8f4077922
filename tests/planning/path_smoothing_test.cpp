#include "planning/path_smoothing.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "mapping/knowledge_map.h"
#include "planning/frontier_planner.h"
#include "planning/frontier_search.h"
#include "planning/grid_mask.h"
#include "planning_test_util.h"
#include "sensor/scanner.h"
#include "support/walled_rectangles.h"

namespace exsim {
namespace {

using planning_test::geom;

CellPredicate maskPredicate(const GridMask& m) {
  return [&m](Cell c) { return m.contains(c) && m.traversable(m.index(c)); };
}

// Marks traversable exactly the cells whose centre satisfies 'inside'.
template <class F>
GridMask maskFrom(const GridGeometry& g, F inside) {
  GridMask m(g.width, g.height, false);
  for (int y = 0; y < g.height; ++y)
    for (int x = 0; x < g.width; ++x) m.setTraversable({x, y}, inside(g.cellCenter({x, y})));
  return m;
}

double dist(Vec2 a, Vec2 b) {
  return std::hypot(a.x - b.x, a.y - b.y);
}

// Consecutive segments meet in position; headings agree except at 'sharp' corners.
void expectContinuous(const ReferencePath& path, int sharp) {
  int jumps = 0;
  const auto& s = path.segments();
  for (std::size_t i = 1; i < s.size(); ++i) {
    const PathSample e = segmentEnd(s[i - 1]);
    EXPECT_LT(dist(e.position, s[i].start), 1e-9) << "join " << i;
    if (std::abs(wrapAngle(e.heading - s[i].start_heading)) > 1e-9) ++jumps;
  }
  EXPECT_EQ(jumps, sharp);
}

TEST(SegmentInCSpace, ThickLineForbidsCuttingACorner) {
  const GridGeometry g = geom(4, 4, 0.1);
  GridMask m(4, 4);
  const CellPredicate t = maskPredicate(m);
  EXPECT_TRUE(segmentInCSpace(g.cellCenter({0, 0}), g.cellCenter({3, 3}), g, t));
  m.setTraversable({1, 0}, false);
  // The diagonal through the corner (1,1) of cells (0,0),(1,0),(0,1),(1,1) touches (1,0).
  EXPECT_FALSE(segmentInCSpace(g.cellCenter({0, 0}), g.cellCenter({1, 1}), g, t));
  // A row-centre line stays within its row: the blocked cell below does not matter.
  EXPECT_TRUE(segmentInCSpace(g.cellCenter({0, 1}), g.cellCenter({3, 1}), g, t));
  // A shallow line from (0,0) to (3,1) crosses x = 0.1 at y = 0.067: inside cell (1,0).
  EXPECT_FALSE(segmentInCSpace(g.cellCenter({0, 0}), g.cellCenter({3, 1}), g, t));
  // Leaving the grid is never in C-space.
  EXPECT_FALSE(segmentInCSpace(g.cellCenter({0, 3}), {0.05, 0.45}, g, t));
}

TEST(SegmentInCSpace, QuickTestImpliesTheSampledOne) {
  // Random segments (cell centres, arbitrary points, axis-parallel and near-flat ones) over a
  // grid with scattered blocked cells and a nonzero origin: whenever the quick superset test
  // says yes, the sampled test does too, and segmentInCSpace (quick test, then sampling)
  // always agrees with the sampling alone.
  GridGeometry g = geom(60, 50, 0.05);
  g.origin_x = -1.3;
  g.origin_y = 0.7;
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> ux(g.origin_x - 0.1, g.origin_x + 60 * 0.05 + 0.1);
  std::uniform_real_distribution<double> uy(g.origin_y - 0.1, g.origin_y + 50 * 0.05 + 0.1);
  int quick_yes = 0, sampled_yes = 0;
  for (int trial = 0; trial < 40; ++trial) {
    GridMask m(g.width, g.height);
    for (int k = 0; k < 6 + trial; ++k)
      m.setTraversable({static_cast<int>(rng() % 60), static_cast<int>(rng() % 50)}, false);
    const CellPredicate t = maskPredicate(m);
    for (int i = 0; i < 500; ++i) {
      Vec2 a{ux(rng), uy(rng)}, b{ux(rng), uy(rng)};
      switch (i % 5) {
        case 0:  // cell centres, as the shortening uses
          a = g.cellCenter({static_cast<int>(rng() % 60), static_cast<int>(rng() % 50)});
          b = g.cellCenter({static_cast<int>(rng() % 60), static_cast<int>(rng() % 50)});
          break;
        case 1:  // horizontal or vertical
          if (rng() % 2)
            b.y = a.y;
          else
            b.x = a.x;
          break;
        case 2:  // almost horizontal
          b.y = a.y + 1e-7 * (static_cast<double>(rng() % 200) - 100.0);
          break;
        case 3:  // short
          b = {a.x + 0.02 * std::cos(i * 0.7), a.y + 0.02 * std::sin(i * 0.7)};
          break;
        default:
          break;
      }
      const Vec2 d{b.x - a.x, b.y - a.y};
      const bool sampled =
          pieceInCSpace({a, std::atan2(d.y, d.x), 0.0, std::hypot(d.x, d.y)}, g, t);
      const bool quick = segmentSurelyInCSpace(a, b, g, t);
      if (quick) {
        EXPECT_TRUE(sampled) << a.x << "," << a.y << " -> " << b.x << "," << b.y;
      }
      EXPECT_EQ(segmentInCSpace(a, b, g, t), sampled);
      quick_yes += quick ? 1 : 0;
      sampled_yes += sampled ? 1 : 0;
    }
  }
  // The quick test is not vacuous: it decides most segments that are in C-space.
  EXPECT_GT(sampled_yes, 1000);
  EXPECT_GT(quick_yes, sampled_yes * 3 / 4);
}

TEST(ShortenPath, OpenRoomCollapsesToOneSegment) {
  const GridGeometry g = geom(20, 10, 0.05);
  GridMask m(20, 10);
  std::vector<Cell> path;
  for (int x = 0; x <= 10; ++x) path.push_back({x, 0});
  for (int y = 1; y <= 5; ++y) path.push_back({10, y});
  const std::vector<Vec2> s = shortenPath(path, g, maskPredicate(m));
  ASSERT_EQ(s.size(), 2u);
  EXPECT_EQ(s[0], g.cellCenter({0, 0}));
  EXPECT_EQ(s[1], g.cellCenter({10, 5}));
}

TEST(ShortenPath, KeepsThePathThroughAGap) {
  // Wall at x = 10 with a gap at y = 15: the line of sight bends there.
  const GridGeometry g = geom(21, 20, 0.05);
  GridMask m(21, 20);
  for (int y = 0; y < 20; ++y)
    if (y != 15) m.setTraversable({10, y}, false);
  m.setGoal({20, 0});
  DijkstraWorkspace ws;
  const FrontierSearchResult r = closestGoal(m, {0, 0}, 0, g.resolution, ws);
  ASSERT_TRUE(r.found);
  const CellPredicate t = maskPredicate(m);
  const std::vector<Vec2> s = shortenPath(r.path, g, t);
  ASSERT_GE(s.size(), 3u);
  EXPECT_EQ(s.front(), g.cellCenter({0, 0}));
  EXPECT_EQ(s.back(), g.cellCenter(r.goal));
  for (std::size_t i = 1; i < s.size(); ++i) EXPECT_TRUE(segmentInCSpace(s[i - 1], s[i], g, t));
  // The polyline must cross the wall's column (centre x = 0.525) in the gap row.
  bool crosses_in_gap = false;
  for (std::size_t i = 1; i < s.size(); ++i) {
    const double xa = s[i - 1].x, xb = s[i].x, xw = g.cellCenter({10, 0}).x;
    if ((xa - xw) * (xb - xw) <= 0 && xa != xb) {
      const double y = s[i - 1].y + (xw - xa) / (xb - xa) * (s[i].y - s[i - 1].y);
      crosses_in_gap = crosses_in_gap || g.toCell(xw, y).y == 15;
    }
  }
  EXPECT_TRUE(crosses_in_gap);
}

TEST(RoundCorners, LCorridorOneArcAtPreferredRadius) {
  // C-space: horizontal strip y in [0,1], x in [0,3] plus vertical strip x in [2,3], y in [0,3]
  // (metres). Centre-line corner at (2.5,0.5): a left turn by 90 degrees. The 0.5 m arc has
  // tangent length 0.5 * tan(45 deg) = 0.5, centre (2.0,1.0), staying >= 0.5 m from the
  // inner corner (2,1) of the L, so it fits.
  const GridGeometry g = geom(60, 60, 0.05);
  const GridMask m =
      maskFrom(g, [](Vec2 p) { return (p.y < 1.0 && p.x < 3.0) || (p.x > 2.0 && p.x < 3.0); });
  const SmoothedPath s = roundCorners({{0.5, 0.5}, {2.5, 0.5}, {2.5, 2.5}}, g, maskPredicate(m));
  EXPECT_EQ(s.arcs, 1);
  EXPECT_EQ(s.reduced_arcs, 0);
  EXPECT_EQ(s.sharp_corners, 0);
  const auto& seg = s.path.segments();
  ASSERT_EQ(seg.size(), 3u);
  EXPECT_NEAR(seg[0].length, 1.5, 1e-12);
  EXPECT_NEAR(seg[1].start.x, 2.0, 1e-12);
  EXPECT_NEAR(seg[1].start.y, 0.5, 1e-12);
  EXPECT_NEAR(seg[1].curvature, 2.0, 1e-12);
  EXPECT_NEAR(seg[1].length, 0.25 * M_PI, 1e-12);
  EXPECT_NEAR(seg[2].start.x, 2.5, 1e-9);
  EXPECT_NEAR(seg[2].start.y, 1.0, 1e-9);
  EXPECT_NEAR(seg[2].length, 1.5, 1e-9);
  EXPECT_NEAR(s.path.length(), 3.0 + 0.25 * M_PI, 1e-9);
  EXPECT_NEAR(s.path.back().x, 2.5, 1e-9);
  EXPECT_NEAR(s.path.back().y, 2.5, 1e-9);
  expectContinuous(s.path, 0);
}

// A corridor of half-width w around an L centre line with the corner at the origin-shifted
// point P = (1.5, 0.5) turning left (up). A 90 degree arc of radius r bulges 0.293 r
// (= r (1 - 1/sqrt 2)) towards the inner corner, which lies w away on both axes.
GridMask narrowL(const GridGeometry& g, double w) {
  return maskFrom(g, [w](Vec2 p) {
    return (std::abs(p.y - 0.5) <= w && p.x <= 1.5 + w) ||
           (std::abs(p.x - 1.5) <= w && p.y >= 0.5 - w);
  });
}

TEST(RoundCorners, FallsBackToASmallerRadius) {
  const GridGeometry g = geom(250, 250, 0.01);
  const GridMask m = narrowL(g, 0.1);  // 0.293 * 0.5 = 0.146 > 0.1: the 0.5 m arc leaves
  const SmoothedPath s = roundCorners({{0.2, 0.5}, {1.5, 0.5}, {1.5, 2.0}}, g, maskPredicate(m));
  ASSERT_EQ(s.arcs, 1);
  EXPECT_EQ(s.reduced_arcs, 1);
  const double r = 1.0 / s.path.segments()[1].curvature;
  EXPECT_GE(r, 0.25 - 1e-12);
  EXPECT_LT(r, 0.5);
  // The arc stays within the corridor up to the thick-check margin of one cell.
  EXPECT_LE(r * (1 - 1 / std::sqrt(2.0)), 0.1 + 0.01);
  expectContinuous(s.path, 0);
}

TEST(RoundCorners, SharpCornerWhenNoArcFits) {
  const GridGeometry g = geom(250, 250, 0.01);
  const GridMask m = narrowL(g, 0.05);  // 0.293 * 0.25 = 0.073 > 0.05 + one cell
  const SmoothedPath s = roundCorners({{0.2, 0.5}, {1.5, 0.5}, {1.5, 2.0}}, g, maskPredicate(m));
  EXPECT_EQ(s.arcs, 0);
  EXPECT_EQ(s.sharp_corners, 1);
  ASSERT_EQ(s.path.segments().size(), 2u);
  EXPECT_EQ(s.path.maxCurvature(), 0.0);
  EXPECT_NEAR(s.path.length(), 1.3 + 1.5, 1e-9);
  expectContinuous(s.path, 1);
}

TEST(RoundCorners, ShortMiddleSegmentIsShared) {
  // Free space; an S of two opposite 90 degree turns 0.6 m apart: each corner may use 0.3 m,
  // so both get r = 0.3 / tan(45 deg) = 0.3 and the arcs meet with no line between.
  const GridGeometry g = geom(40, 20, 0.1);
  GridMask m(40, 20);
  const SmoothedPath s =
      roundCorners({{0.5, 0.5}, {1.5, 0.5}, {1.5, 1.1}, {2.5, 1.1}}, g, maskPredicate(m));
  EXPECT_EQ(s.arcs, 2);
  EXPECT_EQ(s.reduced_arcs, 2);
  ASSERT_EQ(s.path.segments().size(), 4u);
  EXPECT_NEAR(s.path.segments()[1].curvature, 1 / 0.3, 1e-9);
  EXPECT_NEAR(s.path.segments()[2].curvature, -1 / 0.3, 1e-9);
  EXPECT_NEAR(s.path.length(), 2 * 0.7 + 0.3 * M_PI, 1e-9);
  expectContinuous(s.path, 0);
  // 0.4 m apart, the first corner's half (0.2 m) is below the minimum radius: it stays sharp
  // and leaves the whole middle segment to the second, which gets r = 0.4 / tan(45 deg).
  const SmoothedPath t =
      roundCorners({{0.5, 0.5}, {1.5, 0.5}, {1.5, 0.9}, {2.5, 0.9}}, g, maskPredicate(m));
  EXPECT_EQ(t.sharp_corners, 1);
  ASSERT_EQ(t.arcs, 1);
  ASSERT_EQ(t.path.segments().size(), 3u);
  EXPECT_NEAR(t.path.segments()[1].curvature, -1 / 0.4, 1e-9);
  EXPECT_NEAR(t.path.segments()[1].start.y, 0.5, 1e-12);
  EXPECT_NEAR(t.path.length(), 1.0 + 0.2 * M_PI + 0.6, 1e-9);
  expectContinuous(t.path, 1);
}

TEST(RoundCorners, DegenerateInputs) {
  const GridGeometry g = geom(40, 20, 0.1);
  GridMask m(40, 20);
  const CellPredicate t = maskPredicate(m);
  EXPECT_TRUE(roundCorners({}, g, t).path.empty());
  EXPECT_TRUE(roundCorners({{1, 1}}, g, t).path.empty());
  EXPECT_TRUE(roundCorners({{1, 1}, {1, 1}}, g, t).path.empty());
  // Collinear points make one line.
  const SmoothedPath c = roundCorners({{0.5, 0.5}, {1, 0.5}, {2, 0.5}, {3.5, 0.5}}, g, t);
  ASSERT_EQ(c.path.segments().size(), 1u);
  EXPECT_NEAR(c.path.length(), 3.0, 1e-12);
  // A U-turn cannot be rounded by a tangent arc: sharp, back along the line.
  const SmoothedPath u = roundCorners({{0.5, 0.5}, {2.5, 0.5}, {1.0, 0.5}}, g, t);
  EXPECT_EQ(u.sharp_corners, 1);
  EXPECT_NEAR(u.path.length(), 3.5, 1e-12);
  // A one-cell grid path is already at its goal.
  EXPECT_TRUE(smoothPath({{3, 3}}, g, t).path.empty());
  const SmoothedPath two = smoothPath({{3, 3}, {4, 4}}, g, t);
  ASSERT_EQ(two.path.segments().size(), 1u);
  EXPECT_NEAR(two.path.length(), 0.1 * std::sqrt(2.0), 1e-12);
}

// Random maps of rectangles: plan, smooth, and check the reference path never leaves C-space.
TEST(SmoothPathProperty, DensifiedPathStaysInCSpace) {
  std::mt19937_64 rng(77);
  DijkstraWorkspace ws;
  const SmoothingConfig cfg;
  int arcs = 0;
  for (int trial = 0; trial < 25; ++trial) {
    const GridGeometry g = geom(120, 90, 0.05);
    GridMask m(g.width, g.height);
    const int blocks = 6 + static_cast<int>(rng() % 10);
    for (int b = 0; b < blocks; ++b) {
      const int x0 = static_cast<int>(rng() % 110), y0 = static_cast<int>(rng() % 80);
      const int bw = 2 + static_cast<int>(rng() % 25), bh = 2 + static_cast<int>(rng() % 25);
      for (int y = y0; y < std::min(g.height, y0 + bh); ++y)
        for (int x = x0; x < std::min(g.width, x0 + bw); ++x) m.setTraversable({x, y}, false);
    }
    const Cell start{static_cast<int>(rng() % 120), static_cast<int>(rng() % 90)};
    const Cell goal{static_cast<int>(rng() % 120), static_cast<int>(rng() % 90)};
    m.setTraversable(start, true);
    m.setGoal(goal);
    const FrontierSearchResult r = closestGoal(m, start, 0, g.resolution, ws);
    if (!r.found) continue;
    const CellPredicate t = maskPredicate(m);
    const SmoothedPath s = smoothPath(r.path, g, t, cfg);
    arcs += s.arcs;
    if (r.path.size() == 1) {
      EXPECT_TRUE(s.path.empty());
      continue;
    }
    ASSERT_FALSE(s.path.empty());
    EXPECT_LT(dist(s.path.front(), g.cellCenter(start)), 1e-9);
    EXPECT_LT(dist(s.path.back(), g.cellCenter(r.goal)), 1e-9);
    EXPECT_LE(s.path.maxCurvature(), 1.0 / cfg.min_turn_radius_m + 1e-9);
    // Shortcuts and arcs only shorten: never longer than the grid path.
    EXPECT_LE(s.path.length(), r.distance_m + 1e-6);
    expectContinuous(s.path, s.sharp_corners);
    for (const Vec2& p : s.path.densify(g.resolution / 4)) {
      const Cell c = g.toCell(p);
      ASSERT_TRUE(g.contains(c) && m.traversable(m.index(c)))
          << "trial " << trial << " at " << p.x << "," << p.y;
    }
  }
  EXPECT_GT(arcs, 0);  // the property was exercised on rounded corners, not only polylines
}

// The KnowledgeMap overload is the predicate version with plannerTraversable inlined: the
// same polyline and the same pieces, bit for bit, on scanned maps with thin unknown.
TEST(SmoothPath, KnowledgeMapOverloadEqualsThePredicateVersion) {
  std::mt19937_64 rng(41);
  auto uniform = [&rng](double lo, double hi) { return exsim_test::uniformIn(rng, lo, hi); };
  const RotatingScanner scanner(scannerPreset("vz400"));
  int compared = 0;
  for (int trial = 0; trial < 3; ++trial) {
    const GridGeometry g = geom(200, 200, 0.02);
    const TruthMap truth = exsim_test::walledRandomRectangles(rng, g, 10, 10, 180, 3, 30);
    MappingConfig mc;
    mc.robot_radius_m = 0.1;
    mc.frontier.min_unknown_block_m = 0.2;
    KnowledgeMap map(g, mc);
    BeamTrace trace;
    for (int pose = 0; pose < 3; ++pose) {
      const Pose2 p{uniform(0.5, 3.5), uniform(0.5, 3.5), uniform(0.0, 6.28)};
      if (truth.at(g.toCell(p.x, p.y)) != CellState::Free) continue;
      for (int k = 0; k < scanner.beamsPerRevolution(); ++k)
        if (scanner.fire(k, truth, p, trace)) map.applyBeam(trace);
      DijkstraWorkspace ws;
      const FrontierSearchResult r = closestFrontier(map, g.toCell(p.x, p.y), ws);
      if (!r.found || r.path.size() < 3) continue;
      for (const bool cross : {true, false}) {
        const SmoothedPath a = smoothPath(r.path, g, plannerPredicate(map, cross));
        const SmoothedPath b = smoothPath(r.path, map, cross);
        ASSERT_EQ(a.polyline.size(), b.polyline.size());
        for (std::size_t i = 0; i < a.polyline.size(); ++i) {
          EXPECT_EQ(a.polyline[i].x, b.polyline[i].x);
          EXPECT_EQ(a.polyline[i].y, b.polyline[i].y);
        }
        ASSERT_EQ(a.path.segments().size(), b.path.segments().size());
        for (std::size_t i = 0; i < a.path.segments().size(); ++i) {
          EXPECT_EQ(a.path.segments()[i].length, b.path.segments()[i].length);
          EXPECT_EQ(a.path.segments()[i].curvature, b.path.segments()[i].curvature);
        }
        EXPECT_EQ(a.arcs, b.arcs);
        ++compared;
      }
    }
  }
  EXPECT_GE(compared, 4);
}

}  // namespace
}  // namespace exsim
