#include "sim/world.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "grid/error.h"
#include "robot/contact.h"

#include "support/walled_rectangles.h"

namespace exsim {
namespace {

TEST(DistanceTransform, EqualsBruteForceOnRandomSites) {
  std::mt19937_64 rng(7);
  const int w = 37, h = 23;
  for (int trial = 0; trial < 5; ++trial) {
    std::vector<std::uint8_t> site(w * h);
    for (auto& s : site) s = (rng() % 17) == 0;
    for (const bool border : {false, true}) {
      const auto d = squaredDistanceTransform(w, h, site, border);
      for (int y = 0; y < h; ++y) {
        for (int x = 0; x < w; ++x) {
          double best = 1e30;
          for (int j = 0; j < h; ++j) {
            for (int i = 0; i < w; ++i) {
              if (site[j * w + i])
                best = std::min(best, double((x - i) * (x - i) + (y - j) * (y - j)));
            }
          }
          if (border) {
            best = std::min({best, double((x + 1) * (x + 1)), double((w - x) * (w - x)),
                             double((y + 1) * (y + 1)), double((h - y) * (h - y))});
          }
          if (best >= 1e29) continue;  // no site at all in reach
          ASSERT_FLOAT_EQ(d[y * w + x], static_cast<float>(best)) << x << "," << y;
        }
      }
    }
  }
}

TEST(World, ComponentsAreFourConnected) {
  TruthMap t = exsim_test::walledRoom(10, 10, 0.1);
  // A wall with only a diagonal gap: two components, since a diagonal is no way through.
  for (int y = 0; y < 10; ++y) t.at({5, y}) = CellState::Occupied;
  t.at({5, 4}) = CellState::Free;  // a real 4-connected gap joins them
  auto w1 = World::prepare("t", "test", t);
  EXPECT_EQ(w1->cachedComponent({1, 1})->size, 8u * (4u + 3u) + 1u);
  EXPECT_EQ(w1->cachedComponent({1, 1}), w1->cachedComponent({7, 7}));  // shared
  t.at({5, 4}) = CellState::Occupied;
  auto w2 = World::prepare("t", "test", t);
  // Inner columns 1..4 and 6..8 of rows 1..8.
  const auto left = w2->cachedComponent({1, 1}), right = w2->cachedComponent({7, 7});
  ASSERT_NE(left, right);
  EXPECT_EQ(left->size, 8u * 4u);
  EXPECT_EQ(right->size, 8u * 3u);
  EXPECT_TRUE(left->mask[t.geometry().index({4, 8})]);
  EXPECT_FALSE(left->mask[t.geometry().index({6, 1})]);
  EXPECT_EQ(w2->cachedComponent({5, 4}), nullptr);  // occupied
}

TEST(World, ComponentsMatchACellByCellFlood) {
  std::mt19937_64 rng(11);
  TruthMap t = exsim_test::walledRoom(60, 40, 0.05);
  for (std::size_t i = 0; i < t.size(); ++i)
    if (rng() % 3 == 0) t[i] = CellState::Occupied;
  auto w = World::prepare("t", "test", t);
  const GridGeometry& g = t.geometry();
  for (std::size_t s = 0; s < t.size(); s += 7) {
    if (t[s] != CellState::Free) continue;
    std::vector<std::uint8_t> seen(t.size(), 0);
    std::vector<Cell> stack{g.cellAt(s)};
    seen[s] = 1;
    std::size_t n = 0;
    while (!stack.empty()) {
      const Cell c = stack.back();
      stack.pop_back();
      ++n;
      for (const Cell d :
           {Cell{c.x + 1, c.y}, Cell{c.x - 1, c.y}, Cell{c.x, c.y + 1}, Cell{c.x, c.y - 1}}) {
        if (!g.contains(d) || t.at(d) != CellState::Free || seen[g.index(d)]) continue;
        seen[g.index(d)] = 1;
        stack.push_back(d);
      }
    }
    const auto comp = w->cachedComponent(g.cellAt(s));
    ASSERT_EQ(comp->size, n);
    ASSERT_EQ(comp->mask, BitMask(seen));
  }
}

TEST(World, ClearanceIsDistanceToNearestOccupiedCentre) {
  auto w = World::prepare("t", "test", exsim_test::walledRoom(21, 11, 0.05));
  const GridGeometry& g = w->truth.geometry();
  EXPECT_NEAR(w->exactClearanceM({10, 5}), 5 * 0.05, 1e-6);
  EXPECT_NEAR(w->exactClearanceM({1, 1}), 0.05, 1e-6);
  EXPECT_EQ(w->exactClearanceM({0, 0}), 0.0f);
  EXPECT_EQ(w->clearance.at({10, 5}), 5);
  EXPECT_NEAR(w->clearanceLowerBoundM(g.index({10, 5})), 5 * 0.05, 1e-12);
}

TEST(World, StoredClearanceIsTheExactOneRoundedDown) {
  // Against a brute-force nearest site (occupied centres and the cells just beyond the
  // border) on random rooms; and the start candidates against the exact clearance.
  std::mt19937_64 rng(11);
  for (int round = 0; round < 6; ++round) {
    TruthMap t = exsim_test::walledRoom(60 + 7 * round, 45, 0.05);
    for (std::size_t i = 0; i < t.size(); ++i)
      if (rng() % (20 + 30 * round) == 0) t[i] = CellState::Occupied;
    auto w = World::prepare("t", "test", t);
    const GridGeometry& g = w->truth.geometry();
    for (int y = 0; y < g.height; ++y) {
      for (int x = 0; x < g.width; ++x) {
        std::int64_t best = std::min<std::int64_t>(
            {std::int64_t{x + 1} * (x + 1), std::int64_t{g.width - x} * (g.width - x),
             std::int64_t{y + 1} * (y + 1), std::int64_t{g.height - y} * (g.height - y)});
        for (int yy = 0; yy < g.height; ++yy)
          for (int xx = 0; xx < g.width; ++xx)
            if (t.at({xx, yy}) == CellState::Occupied)
              best = std::min<std::int64_t>(
                  best, std::int64_t{xx - x} * (xx - x) + std::int64_t{yy - y} * (yy - y));
        const auto k = static_cast<int>(std::floor(std::sqrt(static_cast<double>(best))));
        ASSERT_EQ(int{w->clearance.at({x, y})}, std::min(k, 255)) << x << "," << y;
        ASSERT_FLOAT_EQ(w->exactClearanceM({x, y}),
                        static_cast<float>(std::sqrt(static_cast<float>(best)) * 0.05))
            << x << "," << y;
      }
    }
    for (const double r : {0.06, 0.1, 0.15, 0.38}) {
      const CellSet cand = startCandidates(*w, r);
      for (const auto c : cand) ASSERT_GT(w->exactClearanceM(g.cellAt(c)), r);
      // Closed under 8-neighbours that pass: a whole component of the passing cells.
      for (const auto c : cand) {
        const Cell p = g.cellAt(c);
        for (int dy = -1; dy <= 1; ++dy)
          for (int dx = -1; dx <= 1; ++dx) {
            const Cell n{p.x + dx, p.y + dy};
            if (!g.contains(n) || w->exactClearanceM(n) <= r) continue;
            ASSERT_TRUE(cand.contains(g.index(n))) << n.x << "," << n.y << " r " << r;
          }
      }
    }
  }
}

TEST(World, SaturatedClearanceIsALowerBoundAndExactOnDemand) {
  // An open 700 x 700 room at 1 cm: its middle is 349 cells from the walls.
  auto open = World::prepare("t", "test", exsim_test::walledRoom(700, 700, 0.01));
  const Cell mid{350, 350};
  EXPECT_EQ(open->clearance.at(mid), World::kClearanceMax);
  EXPECT_NEAR(open->exactClearanceM(mid), 349 * 0.01, 1e-6);
  EXPECT_LE(open->clearanceLowerBoundM(open->truth.geometry().index(mid)),
            open->exactClearanceM(mid));
  EXPECT_NEAR(open->exactClearanceM({5, 350}), 5 * 0.01, 1e-6);
  // Start candidates past saturation (a 3 m robot) are exact all the same.
  const auto cand = startCandidates(*open, 3.0);
  ASSERT_FALSE(cand.empty());
  const GridGeometry& g = open->truth.geometry();
  std::size_t expected = 0;
  for (int y = 0; y < 700; y += 7) {
    for (int x = 0; x < 700; x += 7) {
      const bool pass = open->exactClearanceM({x, y}) > 3.0;
      expected += pass;
      ASSERT_EQ(cand.contains(g.index({x, y})), pass) << x << "," << y;
    }
  }
  EXPECT_GT(expected, 0u);
}

TEST(World, DiscSurelyClearOnlyWhenTheDiscTouchesNothing) {
  std::mt19937_64 rng(3);
  for (const double res : {0.01, 0.05}) {
    TruthMap t = exsim_test::walledRoom(90, 70, res);
    for (std::size_t i = 0; i < t.size(); ++i)
      if (rng() % 150 == 0) t[i] = CellState::Occupied;
    auto w = World::prepare("t", "test", t);
    std::uniform_real_distribution<double> ux(-0.2 * res, 90.2 * res), uy(-0.2 * res, 70.2 * res);
    int clear = 0;
    for (int k = 0; k < 20000; ++k) {
      const Vec2 c{ux(rng), uy(rng)};
      const double r = std::uniform_real_distribution<double>(0.2, 6.0)(rng) * res;
      if (!w->discSurelyClear(c, r)) continue;
      ++clear;
      ASSERT_FALSE(discOverlapsOccupied(w->truth, c, r)) << c.x << "," << c.y << " r " << r;
    }
    EXPECT_GT(clear, 1000);  // not vacuous
  }
}

TEST(StartPoses, SameSeedSameStartDifferentSeedsDiffer) {
  auto w = World::prepare("t", "test", exsim_test::walledRoom(200, 120, 0.05));
  const auto cand = startCandidates(*w, 0.38);
  ASSERT_FALSE(cand.empty());
  for (const auto c : cand) EXPECT_GT(w->exactClearanceM(w->truth.geometry().cellAt(c)), 0.38f);
  const Pose2 a = drawStart(*w, cand, 42), b = drawStart(*w, cand, 42), c = drawStart(*w, cand, 43);
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
  EXPECT_GT(a.theta, -M_PI);
  EXPECT_LE(a.theta, M_PI);
}

TEST(StartPoses, CellSetFindsTheKthCell) {
  std::mt19937_64 rng(5);
  for (const std::size_t n :
       {std::size_t{1}, std::size_t{63}, std::size_t{512}, std::size_t{1000}, std::size_t{5000}}) {
    CellSet set(n);
    std::vector<std::uint32_t> cells;
    for (std::size_t i = 0; i < n; ++i) {
      if (rng() % 3 != 0) continue;
      set.insert(i);
      cells.push_back(static_cast<std::uint32_t>(i));
    }
    set.finish();
    ASSERT_EQ(set.size(), cells.size());
    EXPECT_EQ(std::vector<std::uint32_t>(set.begin(), set.end()), cells);
    for (std::size_t k = 0; k < cells.size(); ++k) ASSERT_EQ(set[k], cells[k]) << n << " " << k;
    for (std::size_t i = 0; i < n; ++i)
      ASSERT_EQ(set.contains(i), std::binary_search(cells.begin(), cells.end(), i));
  }
}

TEST(BitMaskTest, CountRangeCountsTheSetCells) {
  std::mt19937_64 rng(9);
  const std::size_t n = 1000;
  std::vector<std::uint8_t> bytes(n);
  for (auto& b : bytes) b = rng() % 2;
  const BitMask mask(bytes);
  for (int k = 0; k < 2000; ++k) {
    std::size_t lo = rng() % (n + 1), hi = rng() % (n + 1);
    if (lo > hi) std::swap(lo, hi);
    std::size_t expected = 0;
    for (std::size_t i = lo; i < hi; ++i) expected += bytes[i];
    ASSERT_EQ(mask.countRange(lo, hi), expected) << lo << " " << hi;
  }
  EXPECT_EQ(mask.countRange(0, n), mask.count());
}

TEST(StartPoses, LargestRegionOnly) {
  TruthMap t = exsim_test::walledRoom(200, 100, 0.05);
  for (int y = 0; y < 100; ++y)
    t.at({40, y}) = CellState::Occupied;  // small room x<40, big room x>40
  auto w = World::prepare("t", "test", t);
  const auto cand = startCandidates(*w, 0.38);
  for (const auto c : cand) EXPECT_GT(w->truth.geometry().cellAt(c).x, 40);
  EXPECT_THROW(drawStart(*w, {}, 1), InputError);
}

}  // namespace
}  // namespace exsim
