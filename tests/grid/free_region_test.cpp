#include "grid/free_region.h"

#include <gtest/gtest.h>

#include <algorithm>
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

TEST(SitesWithin, IsTheDistanceTransformBelowTheThreshold) {
  std::mt19937_64 rng(23);
  for (int trial = 0; trial < 300; ++trial) {
    const int w = 1 + static_cast<int>(rng() % 40), h = 1 + static_cast<int>(rng() % 30);
    const unsigned density = static_cast<unsigned>(rng() % 12);  // percent of sites, 0 too
    std::vector<std::uint8_t> site(static_cast<std::size_t>(w) * h);
    for (auto& c : site) c = rng() % 100 < density;
    // Thresholds from none to past the grid's size, and every small one.
    const std::int64_t r2 = trial < 40 ? trial : static_cast<std::int64_t>(rng() % 3000);
    for (const bool outside : {false, true}) {
      const auto d = squaredDistanceToSites(w, h, site, outside);
      const auto near = sitesWithin(w, h, site, outside, r2);
      ASSERT_EQ(near.size(), d.size());
      for (std::size_t i = 0; i < d.size(); ++i)
        ASSERT_EQ(near[i] != 0, d[i] < r2)
            << "trial " << trial << " cell " << i << " r2 " << r2 << " outside " << outside;
    }
  }
}

// Radii past 255 cells store the vertical distances in 16 or 32 bits: tall grids.
TEST(SitesWithin, IsTheDistanceTransformBelowTheThresholdForLargeRadii) {
  std::mt19937_64 rng(29);
  struct Case {
    int w, h;
    std::int64_t r2;
  };
  for (const Case c : {Case{3, 400, 70000}, Case{5, 300, 300 * 300}, Case{2, 70000, 5000000000},
                       Case{1, 66000, 66000LL * 66000}}) {
    std::vector<std::uint8_t> site(static_cast<std::size_t>(c.w) * c.h, 0);
    for (int k = 0; k < 3; ++k) site[rng() % site.size()] = 1;
    for (const bool outside : {false, true}) {
      const auto d = squaredDistanceToSites(c.w, c.h, site, outside);
      const auto near = sitesWithin(c.w, c.h, site, outside, c.r2);
      for (std::size_t i = 0; i < d.size(); ++i)
        ASSERT_EQ(near[i] != 0, d[i] < c.r2) << c.h << " cell " << i << " outside " << outside;
    }
  }
}

TEST(LargestComponentRuns, TheFirstLargestComponentByConnectivity) {
  // Rows from y = 0 up. Two 3-cell blobs that touch only diagonally, and a 4-cell bar.
  const std::vector<std::string> rows = {
      "##..#",  // y = 0: cells (2,0), (3,0)
      "#.###",  // y = 1: (1,1): diagonal to (2,0)
      "#.###",  // y = 2: (1,2)
      "#####",  //
      ".#..#",  // y = 4: (0,4), and (2,4), (3,4)
      "....#",  // y = 5
  };
  std::vector<std::uint8_t> mask;
  const int w = 5, h = static_cast<int>(rows.size());
  for (const auto& r : rows)
    for (const char c : r) mask.push_back(c == '.');
  auto cells = [&](const std::vector<MaskRun>& runs) {
    std::vector<std::size_t> out;
    for (const MaskRun& r : runs)
      for (int x = r.x0; x < r.x1; ++x) out.push_back(static_cast<std::size_t>(r.y) * w + x);
    return out;
  };
  const auto eight = cells(largestComponentRuns(w, h, mask, true));
  const auto four = cells(largestComponentRuns(w, h, mask, false));
  // Top: (0,4),(2,4),(3,4),(0..3,5) = 7 cells, one component either way. Bottom: 4 cells
  // 8-connected, 2 + 2 four-connected.
  EXPECT_EQ(eight.size(), 7u);
  EXPECT_EQ(four.size(), 7u);
  EXPECT_EQ(eight.front(), std::size_t{4 * w + 0});
  // Ties go to the component met first in row order.
  const std::vector<std::uint8_t> two = {1, 0, 1, 0, 0, 0, 1, 0, 1};  // 3 x 3: four corners
  const auto tie = largestComponentRuns(3, 3, two, false);
  ASSERT_EQ(tie.size(), 1u);
  EXPECT_EQ(tie[0].y, 0);
  EXPECT_EQ(tie[0].x0, 0);
  EXPECT_TRUE(largestComponentRuns(3, 3, std::vector<std::uint8_t>(9, 0), true).empty());
  // Bottom blob alone: 4 cells 8-connected, but only 2 four-connected.
  std::vector<std::uint8_t> bottom(mask.size(), 0);
  for (int y = 0; y < 3; ++y)
    for (int x = 0; x < w; ++x)
      bottom[static_cast<std::size_t>(y) * w + x] = mask[static_cast<std::size_t>(y) * w + x];
  EXPECT_EQ(cells(largestComponentRuns(w, h, bottom, true)).size(), 4u);
  EXPECT_EQ(cells(largestComponentRuns(w, h, bottom, false)).size(), 2u);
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

// Components of 'mask' (8- or 4-connected), numbered in row-major order of their first cell
// (as keepMainFreeRegion numbers them), with their sizes.
std::vector<int> labelComponents(int w, int h, const std::vector<std::uint8_t>& mask, bool eight,
                                 std::vector<std::size_t>& sizes) {
  std::vector<int> label(mask.size(), -1);
  sizes.clear();
  std::vector<std::size_t> stack;
  for (std::size_t seed = 0; seed < mask.size(); ++seed) {
    if (!mask[seed] || label[seed] >= 0) continue;
    const int id = static_cast<int>(sizes.size());
    sizes.push_back(0);
    label[seed] = id;
    stack.assign(1, seed);
    while (!stack.empty()) {
      const std::size_t i = stack.back();
      stack.pop_back();
      ++sizes.back();
      const int x = static_cast<int>(i % w), y = static_cast<int>(i / w);
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          if ((dx == 0 && dy == 0) || (!eight && dx != 0 && dy != 0)) continue;
          const int nx = x + dx, ny = y + dy;
          if (nx < 0 || ny < 0 || nx >= w || ny >= h) continue;
          const std::size_t j = static_cast<std::size_t>(ny) * w + nx;
          if (mask[j] && label[j] < 0) {
            label[j] = id;
            stack.push_back(j);
          }
        }
    }
  }
  return label;
}

// keepMainFreeRegion as its comment states it, round after round until one region is left,
// by plain flood fills: the oracle for the fast version's shortcuts.
void keepMainFreeRegionByRounds(TruthMap& m, double radius) {
  const int w = m.width(), h = m.height();
  const std::int64_t r2 = robotFitThresholdCells2(radius, m.geometry().resolution);
  std::vector<std::uint8_t> main_mask(m.size(), 0);
  bool have_main = false;
  std::vector<std::size_t> sizes;
  for (;;) {
    // The robot fits where the nearest occupied cell or outside point is at r2 or more.
    std::vector<std::uint8_t> fit(m.size());
    for (std::size_t i = 0; i < m.size(); ++i) fit[i] = m[i] != CellState::Free;
    const auto d2 = squaredDistanceToSites(w, h, fit, true);
    for (std::size_t i = 0; i < m.size(); ++i) fit[i] = m[i] == CellState::Free && d2[i] >= r2;
    const std::vector<int> label = labelComponents(w, h, fit, true, sizes);
    if (sizes.empty()) break;
    const int main = static_cast<int>(std::max_element(sizes.begin(), sizes.end()) - sizes.begin());
    std::vector<std::uint8_t> other(m.size(), 0);
    for (std::size_t i = 0; i < m.size(); ++i) {
      main_mask[i] = label[i] == main;
      other[i] = label[i] >= 0 && label[i] != main;
    }
    have_main = true;
    if (sizes.size() == 1) break;
    const auto d_main = squaredDistanceToSites(w, h, main_mask, false);
    const auto d_other = squaredDistanceToSites(w, h, other, false);
    for (std::size_t i = 0; i < m.size(); ++i)
      if (m[i] == CellState::Free && (other[i] || (d_other[i] < r2 && d_main[i] >= r2)))
        m[i] = CellState::Occupied;
  }
  std::vector<std::uint8_t> free_mask(m.size());
  for (std::size_t i = 0; i < m.size(); ++i) free_mask[i] = m[i] == CellState::Free;
  const std::vector<int> label = labelComponents(w, h, free_mask, false, sizes);
  std::vector<std::uint8_t> keep(sizes.size(), 0);
  if (have_main) {
    for (std::size_t i = 0; i < m.size(); ++i)
      if (main_mask[i] && label[i] >= 0) keep[static_cast<std::size_t>(label[i])] = 1;
  } else if (!sizes.empty()) {
    keep[static_cast<std::size_t>(std::max_element(sizes.begin(), sizes.end()) - sizes.begin())] =
        1;
  }
  for (std::size_t i = 0; i < m.size(); ++i)
    if (label[i] >= 0 && !keep[static_cast<std::size_t>(label[i])]) m[i] = CellState::Occupied;
}

// On random maps with many pockets, some nearer the main region than the radius (which takes
// more than one round): the same map as the rounds written out, one region left, and a
// second call fills nothing.
TEST(KeepMainFreeRegion, MatchesTheRoundsWrittenOutOnRandomMaps) {
  std::mt19937_64 rng(19);
  int several_regions = 0;
  for (int trial = 0; trial < 200; ++trial) {
    const int w = 12 + static_cast<int>(rng() % 40), h = 12 + static_cast<int>(rng() % 30);
    GridGeometry g;
    g.resolution = 1.0;
    g.width = w;
    g.height = h;
    TruthMap m(g, CellState::Free);
    // Walls as random segments, a cell or two thick, most with a door a little narrower or
    // wider than the robot (the jambs of a door a little too narrow take clearance from both
    // sides: the pockets' filling then reaches the main region, and one more round follows).
    const int walls = 3 + static_cast<int>(rng() % 14);
    for (int k = 0; k < walls; ++k) {
      const int x0 = static_cast<int>(rng() % w), y0 = static_cast<int>(rng() % h);
      const bool vertical = rng() % 2 == 0;
      const int len = 3 + static_cast<int>(rng() % 30), thick = 1 + static_cast<int>(rng() % 2);
      const int door_at = static_cast<int>(rng() % len), door = static_cast<int>(rng() % 9);
      for (int a = 0; a < len; ++a) {
        if (a >= door_at && a < door_at + door) continue;
        for (int t = 0; t < thick; ++t) {
          const Cell c = vertical ? Cell{x0 + t, y0 + a} : Cell{x0 + a, y0 + t};
          if (m.contains(c)) m.at(c) = CellState::Occupied;
        }
      }
    }
    const double radius = 1.0 + static_cast<double>(rng() % 30) / 10.0;
    several_regions += countRobotRegions(m, radius) > 1;
    TruthMap expected = m;
    keepMainFreeRegionByRounds(expected, radius);
    keepMainFreeRegion(m, radius);
    ASSERT_EQ(m, expected) << "trial " << trial;
    EXPECT_LE(countRobotRegions(m, radius), 1) << "trial " << trial;
    TruthMap again = m;
    EXPECT_EQ(keepMainFreeRegion(again, radius), 0u) << "trial " << trial;
  }
  EXPECT_GT(several_regions, 50);  // the maps do exercise the filling
}

}  // namespace
}  // namespace exsim
