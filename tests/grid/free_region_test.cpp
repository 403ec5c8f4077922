#include "grid/free_region.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <limits>
#include <random>
#include <string>
#include <vector>

namespace exsim {
namespace {

TEST(DistanceTransform, MatchesBruteForceOnRandomGrids) {
  std::mt19937_64 rng(7);
  for (int trial = 0; trial < 40; ++trial) {
    const int w = 1 + static_cast<int>(rng() % 23), h = 1 + static_cast<int>(rng() % 17);
    const unsigned density = 1 + static_cast<unsigned>(rng() % 20);  // percent of sites
    std::vector<std::uint8_t> site(static_cast<std::size_t>(w) * h);
    for (auto& s : site) s = rng() % 100 < density;
    for (const bool outside : {false, true}) {
      const auto d = squaredDistanceToSites(w, h, site, outside);
      for (int y = 0; y < h; ++y) {
        for (int x = 0; x < w; ++x) {
          long long best = std::numeric_limits<long long>::max();
          for (int sy = 0; sy < h; ++sy) {
            for (int sx = 0; sx < w; ++sx) {
              if (!site[static_cast<std::size_t>(sy) * w + sx]) continue;
              best =
                  std::min<long long>(best, 1LL * (sx - x) * (sx - x) + 1LL * (sy - y) * (sy - y));
            }
          }
          if (outside) {
            // Nearest outside point: straight across the nearest edge.
            const long long e = std::min({x + 1, y + 1, w - x, h - y});
            best = std::min(best, e * e);
          }
          const long long got = d[static_cast<std::size_t>(y) * w + x];
          if (best == std::numeric_limits<long long>::max()) {
            ASSERT_EQ(got, std::numeric_limits<std::int32_t>::max());
          } else {
            ASSERT_EQ(got, best) << "trial " << trial << " at " << x << "," << y;
          }
        }
      }
    }
  }
}

TEST(RobotFit, ThresholdIsTheSquaredRadiusInCells) {
  EXPECT_EQ(robotFitThresholdCells2(0.35, 0.01), 1225);
  EXPECT_EQ(robotFitThresholdCells2(0.35, 0.05), 49);
  EXPECT_EQ(robotFitThresholdCells2(0.35, 0.1), 13);  // 3.5^2 = 12.25
}

// A map from text rows, top row first: '#' occupied, '.' free.
TruthMap fromRows(const std::vector<std::string>& rows, double res) {
  GridGeometry g;
  g.resolution = res;
  g.width = static_cast<int>(rows[0].size());
  g.height = static_cast<int>(rows.size());
  TruthMap m(g, CellState::Occupied);
  for (int r = 0; r < g.height; ++r) {
    for (int x = 0; x < g.width; ++x) {
      m.at({x, g.height - 1 - r}) = rows[r][x] == '.' ? CellState::Free : CellState::Occupied;
    }
  }
  return m;
}

std::size_t countFree(const TruthMap& m) {
  std::size_t n = 0;
  for (std::size_t i = 0; i < m.size(); ++i) n += m[i] == CellState::Free;
  return n;
}

TEST(RobotFit, AFreeCellFitsWhenNoOccupiedCentreIsCloserThanTheRadius) {
  // 1 m cells, radius 2: the 5 x 5 free block's centre is 3 cells from the walls.
  const TruthMap m =
      fromRows({"#######", "#.....#", "#.....#", "#.....#", "#.....#", "#.....#", "#######"}, 1.0);
  const auto fit = robotFitMask(m, 2.0);
  std::vector<Cell> cells;
  for (std::size_t i = 0; i < fit.size(); ++i) {
    if (fit[i]) cells.push_back(m.geometry().cellAt(i));
  }
  // Distance 2 to the wall is still fine (>= radius): the inner 3 x 3 block fits.
  EXPECT_EQ(cells.size(), 9u);
  EXPECT_EQ(cells.front(), (Cell{2, 2}));
  EXPECT_EQ(cells.back(), (Cell{4, 4}));
  EXPECT_EQ(countRobotRegions(m, 2.0), 1);
  EXPECT_EQ(countRobotRegions(m, 3.5), 0);
}

TEST(KeepMainFreeRegion, FillsRoomsBehindTooNarrowGapsAndIsolatedPockets) {
  // Radius 2 cells. Left room 7 x 7 free, right room 5 x 5 behind a 1-cell gap, and a
  // sealed 1 x 2 pocket.
  const std::vector<std::string> rows = {
      "###############",  //
      "#.......#######",  //
      "#.......#.....#",  //
      "#.......#.....#",  //
      "#.............#",  // the one-cell gap at x = 8
      "#.......#.....#",  //
      "#.......#.....#",  //
      "#.......#######",  //
      "######.########",  // a notch: free, but joined to the left room
      "###############",  //
      "##..###########",  // a sealed pocket
      "###############",  //
  };
  TruthMap m = fromRows(rows, 1.0);
  EXPECT_EQ(countRobotRegions(m, 2.0), 2);
  const std::size_t before = countFree(m);
  const std::size_t filled = keepMainFreeRegion(m, 2.0);
  EXPECT_EQ(countRobotRegions(m, 2.0), 1);
  EXPECT_EQ(before - countFree(m), filled);
  // Left room (7 x 7 = 49) and the notch remain; the right room, the part of the gap
  // nearer the right room, and the pocket are gone.
  EXPECT_EQ(m.at({6, 3}), CellState::Free);       // the notch
  EXPECT_EQ(m.at({2, 1}), CellState::Occupied);   // the pocket
  EXPECT_EQ(m.at({11, 7}), CellState::Occupied);  // the right room's middle
  for (int y = 4; y <= 10; ++y) {
    for (int x = 1; x <= 7; ++x) EXPECT_EQ(m.at({x, y}), CellState::Free) << x << "," << y;
  }
  EXPECT_EQ(m.at({8, 7}), CellState::Free);  // the gap cell next to the left room stays
  // Nothing changes on a map that is already one region.
  TruthMap again = m;
  EXPECT_EQ(keepMainFreeRegion(again, 2.0), 0u);
  EXPECT_EQ(again, m);
}

}  // namespace
}  // namespace exsim
