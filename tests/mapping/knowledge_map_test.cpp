#include "mapping/knowledge_map.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <set>
#include <vector>

#include "sensor/scanner.h"

namespace exsim {
namespace {

// Uniform integer in [lo, hi] from the engine's raw output (portable, unlike
// std::uniform_int_distribution).
int uniformInt(std::mt19937_64& rng, int lo, int hi) {
  return lo + static_cast<int>(rng() % static_cast<std::uint64_t>(hi - lo + 1));
}
double uniform01(std::mt19937_64& rng) {
  return static_cast<double>(rng() >> 11) * 0x1.0p-53;
}

GridGeometry smallGeometry(int w, int h, double res = 0.01) {
  GridGeometry g;
  g.resolution = res;
  g.width = w;
  g.height = h;
  return g;
}

TruthMap randomRectangles(std::mt19937_64& rng, int w, int h, int rects) {
  TruthMap t(smallGeometry(w, h), CellState::Free);
  for (int r = 0; r < rects; ++r) {
    const int x0 = uniformInt(rng, 0, w - 1), y0 = uniformInt(rng, 0, h - 1);
    const int x1 = std::min(w - 1, x0 + uniformInt(rng, 0, 15));
    const int y1 = std::min(h - 1, y0 + uniformInt(rng, 0, 15));
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x) t.at({x, y}) = CellState::Occupied;
  }
  return t;
}

// The valid-frontier rule evaluated from scratch, independent of the incremental counters.
bool referenceValid(const KnowledgeMap& m, std::size_t i) {
  const GridGeometry& g = m.geometry();
  const Cell c = g.cellAt(i);
  auto st = [&](int x, int y) { return m.states().at({x, y}); };
  const bool frontier = st(c.x, c.y) == CellState::Unknown &&
                        ((c.x > 0 && st(c.x - 1, c.y) == CellState::Free) ||
                         (c.x + 1 < g.width && st(c.x + 1, c.y) == CellState::Free) ||
                         (c.y > 0 && st(c.x, c.y - 1) == CellState::Free) ||
                         (c.y + 1 < g.height && st(c.x, c.y + 1) == CellState::Free));
  if (!frontier) return false;
  const FrontierConfig& fc = m.config().frontier;
  if (fc.require_passable) {
    const double r = m.config().robot_radius_m / g.resolution;
    const int ri = static_cast<int>(r) + 1;
    for (int y = std::max(0, c.y - ri); y <= std::min(g.height - 1, c.y + ri); ++y)
      for (int x = std::max(0, c.x - ri); x <= std::min(g.width - 1, c.x + ri); ++x)
        if (st(x, y) == CellState::Occupied && (x - c.x) * (x - c.x) + (y - c.y) * (y - c.y) <=
                                                   static_cast<int>(std::floor(r * r + 1e-9)))
          return false;
  }
  if (fc.min_unknown_block_m <= 0.0) return true;
  const int b = std::max(1, static_cast<int>(std::lround(fc.min_unknown_block_m / g.resolution)));
  auto allUnknown = [&](int x0, int y0, int x1, int y1) {
    if (x0 < 0 || y0 < 0 || x1 >= g.width || y1 >= g.height) return false;
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x)
        if (st(x, y) != CellState::Unknown) return false;
    return true;
  };
  if (fc.exact_unknown_square) {
    for (int qx : {0, 1})
      for (int qy : {0, 1}) {
        const int x0 = qx ? c.x - b + 1 : c.x, y0 = qy ? c.y - b + 1 : c.y;
        if (allUnknown(x0, y0, x0 + b - 1, y0 + b - 1)) return true;
      }
    return false;
  }
  const int bx = c.x / b, by = c.y / b;
  for (int yy = by - 1; yy <= by + 1; ++yy)
    for (int xx = bx - 1; xx <= bx + 1; ++xx)
      if (xx >= 0 && yy >= 0 && allUnknown(xx * b, yy * b, xx * b + b - 1, yy * b + b - 1))
        return true;
  return false;
}

void expectConsistent(const KnowledgeMap& m) {
  const std::vector<std::uint32_t> inc = m.frontierCells();
  ASSERT_EQ(inc, m.recomputeFrontiers());
  ASSERT_EQ(m.frontierCount(), inc.size());
  // The candidate list holds exactly the frontier cells the rule has not rejected, once each.
  std::vector<std::uint32_t> listed = m.candidateFrontierCells();
  std::sort(listed.begin(), listed.end());
  std::vector<std::uint32_t> candidates;
  for (const std::uint32_t i : inc)
    if (PassageMap::isCandidate(m.passage()[i])) candidates.push_back(i);
  ASSERT_EQ(listed, candidates);
  ASSERT_EQ(m.passage().candidateTotal(), candidates.size());
  for (std::size_t i = 0; i < m.states().size(); ++i) {
    ASSERT_EQ(m.isFrontier(i),
              std::binary_search(inc.begin(), inc.end(), static_cast<std::uint32_t>(i)));
    ASSERT_EQ(m.isTraversable(i), m.recomputeTraversable(i)) << "cell " << i;
    ASSERT_EQ(int{m.passage()[i]}, int{m.recomputePassage(i)}) << "cell " << i;
  }
  for (int by = 0; by < m.blocksY(); ++by)
    for (int bx = 0; bx < m.blocksX(); ++bx)
      ASSERT_EQ(m.unknownInBlock(bx, by), m.recountUnknownInBlock(bx, by));
  auto expectCandidateCounts = [&m] {
    std::size_t total = 0;
    for (int by = 0; by < m.passage().blocksY(); ++by)
      for (int bx = 0; bx < m.passage().blocksX(); ++bx) {
        ASSERT_EQ(m.passage().candidatesInBlock(bx, by), m.recountCandidatesInBlock(bx, by))
            << "candidate block " << bx << "," << by;
        total += static_cast<std::size_t>(m.passage().candidatesInBlock(bx, by));
      }
    EXPECT_EQ(m.passage().candidateTotal(), total);
  };
  expectCandidateCounts();
  for (std::uint32_t f : inc) ASSERT_EQ(m.isValidFrontier(f), referenceValid(m, f)) << "cell " << f;
  // Asking rejects cells: the counts follow, and every valid cell is still a candidate.
  expectCandidateCounts();
  std::size_t nf = 0, no = 0;
  for (std::size_t i = 0; i < m.states().size(); ++i) {
    nf += m.state(i) == CellState::Free;
    no += m.state(i) == CellState::Occupied;
  }
  EXPECT_EQ(nf, m.freeCount());
  EXPECT_EQ(no, m.occupiedCount());
}

TEST(KnowledgeMapProperty, IncrementalEqualsRecomputed) {
  std::mt19937_64 rng(12345);
  for (int trial = 0; trial < 6; ++trial) {
    const TruthMap truth = randomRectangles(rng, 120, 120, 25);
    MappingConfig mc;
    mc.robot_radius_m = 0.03 + 0.02 * trial;
    mc.frontier.min_unknown_block_m = 0.05 + 0.03 * trial;
    mc.frontier.exact_unknown_square = trial % 3 != 2;
    KnowledgeMap map(truth.geometry(), mc);
    ScannerConfig sc;
    sc.max_range_m = 0.2 + 0.2 * trial;
    sc.min_range_m = trial % 2 ? 0.05 : 0.0;
    BeamTrace trace;
    for (int batch = 0; batch < 5; ++batch) {
      const Vec2 o{uniform01(rng) * 1.2, uniform01(rng) * 1.2};
      for (int b = 0; b < 60; ++b) {
        const double a = uniform01(rng) * 6.283185307179586;
        if (b % 2) {
          traceBeam(truth, o, a, sc, trace);
          map.applyBeam(trace);
        } else {
          map.scanBeam(truth, o, a, sc);
        }
      }
      expectConsistent(map);
    }
  }
}

}  // namespace
}  // namespace exsim

namespace exsim {
namespace {

TEST(KnowledgeMapScanBeam, SameAsTraceThenApply) {
  std::mt19937_64 rng(777);
  const TruthMap truth = randomRectangles(rng, 150, 150, 30);
  for (const char* preset : {"vz400", "lms200"}) {
    ScannerConfig sc = scannerPreset(preset);
    sc.max_range_m = 1.0;
    sc.min_range_m = 0.03;
    MappingConfig mc;
    mc.robot_radius_m = 0.05;
    mc.frontier.min_unknown_block_m = 0.1;
    KnowledgeMap a(truth.geometry(), mc), b(truth.geometry(), mc);
    BeamTrace trace;
    for (int k = 0; k < 400; ++k) {
      const Vec2 o{0.1 + 1.3 * uniform01(rng), 0.1 + 1.3 * uniform01(rng)};
      if (truth.at(truth.geometry().toCell(o)) == CellState::Occupied) continue;
      const double ang = 6.283185307179586 * uniform01(rng);
      const BeamResult r = a.scanBeam(truth, o, ang, sc);
      traceDivergentBeam(truth, o, ang, sc, trace);
      ASSERT_EQ(r.changed, b.applyBeam(trace));
      ASSERT_EQ(r.hit, trace.hit);
      ASSERT_NEAR(r.end.x, trace.end.x, 1e-12);
      ASSERT_NEAR(r.end.y, trace.end.y, 1e-12);
    }
    EXPECT_EQ(a.states(), b.states());
    EXPECT_EQ(a.frontierCells(), b.frontierCells());
    EXPECT_EQ(a.candidateFrontierCells(), b.candidateFrontierCells());  // same order, too
    EXPECT_EQ(a.blockedVersion(), b.blockedVersion());
    EXPECT_GT(a.blockedVersion(), 0u);
    expectConsistent(a);
  }
}

TEST(KnowledgeMapCSpace, DiscIsCellCentreDistance) {
  // r = 0.03 m at 1 cm: R^2 = 9 cells; (3,0) is inside, (2,3) (13) and (3,1) (10) are not.
  GridGeometry g;
  g.width = 20;
  g.height = 20;
  MappingConfig mc;
  mc.robot_radius_m = 0.03;
  KnowledgeMap m(g, mc);
  EXPECT_EQ(m.radiusSquaredCells(), 9);
  for (int y = 0; y < 20; ++y)
    for (int x = 0; x < 20; ++x) m.markFree(g.index({x, y}));
  EXPECT_EQ(m.blockedVersion(), 0u);
  EXPECT_TRUE(m.isTraversable(g.index({5, 5})));
  // markFree on a known cell changes nothing.
  EXPECT_FALSE(m.markFree(g.index({5, 5})));
  EXPECT_FALSE(m.markOccupied(g.index({5, 5})));
  GridGeometry g2 = g;
  KnowledgeMap k(g2, mc);
  for (int y = 0; y < 20; ++y)
    for (int x = 0; x < 20; ++x)
      if (!(x == 10 && (y == 10 || y == 11))) k.markFree(g.index({x, y}));
  const std::uint64_t v0 = k.blockedVersion();
  EXPECT_TRUE(k.markOccupied(g.index({10, 10})));
  EXPECT_EQ(k.blockedVersion(), v0 + 1);
  int blocked = 0;
  for (int y = 0; y < 20; ++y)
    for (int x = 0; x < 20; ++x) blocked += k.isTraversable(g.index({x, y})) ? 0 : 1;
  // Cells with dx^2 + dy^2 <= 9: 29 of them (1 + 4*3 on the axes, 4*4 off-axis
  // (1,1)(1,2)(2,1)(2,2)).
  EXPECT_EQ(blocked, 29);
  EXPECT_FALSE(k.isTraversable(g.index({13, 10})));
  EXPECT_TRUE(k.isTraversable(g.index({14, 10})));
  EXPECT_TRUE(k.isTraversable(g.index({13, 11})));
  EXPECT_TRUE(k.isTraversable(g.index({12, 13})));
  EXPECT_TRUE(k.obstacleWithinRadius(g.index({12, 12})));
  EXPECT_FALSE(k.obstacleWithinRadius(g.index({14, 10})));
  EXPECT_EQ(k.freeCount(), 398u);
  EXPECT_EQ(k.occupiedCount(), 1u);
  // (10,11) unknown -> occupied: (10,14) was traversable and is not any more.
  EXPECT_TRUE(k.markOccupied(g.index({10, 11})));
  EXPECT_EQ(k.blockedVersion(), v0 + 2);
  EXPECT_FALSE(k.isTraversable(g.index({10, 14})));
  EXPECT_TRUE(k.obstacleWithinRadius(g.index({10, 14})));
}

TEST(KnowledgeMapCSpace, NearestTraversable) {
  GridGeometry g;
  g.width = 30;
  g.height = 30;
  MappingConfig mc;
  mc.robot_radius_m = 0.02;
  KnowledgeMap m(g, mc);
  EXPECT_EQ(m.nearestTraversable({5, 5}, 10), (Cell{-1, -1}));
  m.markFree(g.index({9, 5}));
  m.markFree(g.index({5, 1}));  // same distance 4 as (9,5); lower index wins
  EXPECT_EQ(m.nearestTraversable({5, 5}, 10), (Cell{5, 1}));
  EXPECT_EQ(m.nearestTraversable({5, 5}, 3), (Cell{-1, -1}));
  m.markFree(g.index({7, 7}));  // distance^2 8 < 16
  EXPECT_EQ(m.nearestTraversable({5, 5}, 10), (Cell{7, 7}));
  m.markOccupied(g.index({8, 8}));  // (7,7) is within 0.02 m (2 cells) of it now
  EXPECT_EQ(m.nearestTraversable({5, 5}, 10), (Cell{5, 1}));
  m.markFree(g.index({5, 5}));
  EXPECT_EQ(m.nearestTraversable({5, 5}, 0), (Cell{5, 5}));
}

TEST(KnowledgeMapFrontier, SingleCellAndBorders) {
  GridGeometry g;
  g.width = 5;
  g.height = 4;
  KnowledgeMap m(g, MappingConfig{});
  m.markFree(g.index({0, 0}));
  EXPECT_EQ(m.frontierCells(),
            (std::vector<std::uint32_t>{1, 5}));  // (1,0) and (0,1); nothing outside
  EXPECT_EQ(m.frontierCount(), 2u);
  m.markOccupied(1);
  EXPECT_EQ(m.frontierCells(), (std::vector<std::uint32_t>{5}));
  m.markFree(5);
  EXPECT_EQ(m.frontierCells(), (std::vector<std::uint32_t>{6, 10}));
  EXPECT_EQ(m.frontierCount(), 2u);
}

}  // namespace
}  // namespace exsim

namespace exsim {
namespace {

TEST(FrontierParameters, KeysSetTheFields) {
  FrontierConfig c;
  ParameterList params;
  describeParameters(c, params);
  setParameter(params, "frontier.require_passable", "false");
  setParameter(params, "frontier.min_unknown_block_m", "0.5");
  setParameter(params, "frontier.exact_unknown_square", "false");
  EXPECT_FALSE(c.require_passable);
  EXPECT_DOUBLE_EQ(c.min_unknown_block_m, 0.5);
  EXPECT_FALSE(c.exact_unknown_square);
  EXPECT_ANY_THROW(setParameter(params, "frontier.min_unknown_block_m", "-0.1"));
}

TEST(KnowledgeMapBlocks, BlockSides) {
  GridGeometry g;
  g.width = 100;
  g.height = 50;
  MappingConfig mc;  // B = 0.35 m = 35 cells
  KnowledgeMap exact(g, mc);
  EXPECT_EQ(exact.unknownSquareSideCells(), 35);
  EXPECT_EQ(exact.blockSideCells(), 18);
  EXPECT_EQ(exact.blocksX(), 6);  // ceil(100 / 18)
  EXPECT_EQ(exact.blocksY(), 3);
  EXPECT_EQ(exact.unknownInBlock(5, 2), 10 * 14);  // cut by the border: 100-90 by 50-36
  mc.frontier.exact_unknown_square = false;
  KnowledgeMap aligned(g, mc);
  EXPECT_EQ(aligned.blockSideCells(), 35);
  EXPECT_EQ(aligned.unknownInBlock(0, 0), 35 * 35);
  aligned.markFree(g.index({3, 4}));
  aligned.markOccupied(g.index({40, 4}));
  EXPECT_EQ(aligned.unknownInBlock(0, 0), 35 * 35 - 1);
  EXPECT_EQ(aligned.unknownInBlock(1, 0), 35 * 35 - 1);
}

}  // namespace
}  // namespace exsim
