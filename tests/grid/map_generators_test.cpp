#include "grid/map_generators.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "grid/bundled_maps.h"
#include "grid/error.h"

namespace exsim {
namespace {

std::uint64_t fnv1a(const TruthMap& m) {
  std::uint64_t h = 1469598103934665603ull;
  const auto mix = [&](std::uint64_t v) {
    for (int i = 0; i < 8; ++i) {
      h ^= (v >> (8 * i)) & 0xff;
      h *= 1099511628211ull;
    }
  };
  mix(static_cast<std::uint64_t>(m.width()));
  mix(static_cast<std::uint64_t>(m.height()));
  for (std::size_t i = 0; i < m.size(); ++i) {
    h ^= static_cast<std::uint8_t>(m[i]);
    h *= 1099511628211ull;
  }
  return h;
}

// Robot-sized connectivity, computed here without the library's distance transform: per
// row the distance to the nearest occupied cell (or the grid's edge), then the smallest
// dx^2 + dy^2 over the rows within the radius. A cell fits when that is >= (r/res)^2.
std::vector<std::uint8_t> fitMask(const TruthMap& m, double radius_m) {
  const int w = m.width(), h = m.height();
  const double rc = radius_m / m.geometry().resolution;
  const long long need = static_cast<long long>(std::ceil(rc * rc - 1e-6));
  const int reach = static_cast<int>(std::ceil(rc)) + 1;
  std::vector<int> row_dist(m.size());
  for (int y = 0; y < h; ++y) {
    int last = -1;  // the edge at x = -1
    for (int x = 0; x < w; ++x) {
      if (m.at({x, y}) != CellState::Free) last = x;
      row_dist[static_cast<std::size_t>(y) * w + x] = x - last;
    }
    last = w;  // the edge at x = w
    for (int x = w - 1; x >= 0; --x) {
      if (m.at({x, y}) != CellState::Free) last = x;
      int& d = row_dist[static_cast<std::size_t>(y) * w + x];
      d = std::min(d, last - x);
    }
  }
  std::vector<std::uint8_t> fit(m.size(), 0);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      if (m.at({x, y}) != CellState::Free) continue;
      long long best = std::min<long long>(static_cast<long long>(y + 1) * (y + 1),
                                           static_cast<long long>(h - y) * (h - y));
      for (int dy = -reach; dy <= reach && best >= need; ++dy) {
        const int yy = y + dy;
        if (yy < 0 || yy >= h) continue;
        const long long dx = row_dist[static_cast<std::size_t>(yy) * w + x];
        best = std::min(best, dx * dx + static_cast<long long>(dy) * dy);
      }
      fit[static_cast<std::size_t>(y) * w + x] = best >= need;
    }
  }
  return fit;
}

// Number of connected components of 'mask' (8- or 4-connected), by breadth-first search.
int components(int w, int h, const std::vector<std::uint8_t>& mask, bool eight) {
  std::vector<std::uint8_t> seen(mask.size(), 0);
  std::vector<std::size_t> queue;
  int count = 0;
  for (std::size_t s = 0; s < mask.size(); ++s) {
    if (!mask[s] || seen[s]) continue;
    ++count;
    queue.assign(1, s);
    seen[s] = 1;
    for (std::size_t qi = 0; qi < queue.size(); ++qi) {
      const int x = static_cast<int>(queue[qi] % w), y = static_cast<int>(queue[qi] / w);
      for (int dy = -1; dy <= 1; ++dy) {
        for (int dx = -1; dx <= 1; ++dx) {
          if ((dx == 0 && dy == 0) || (!eight && dx != 0 && dy != 0)) continue;
          const int nx = x + dx, ny = y + dy;
          if (nx < 0 || ny < 0 || nx >= w || ny >= h) continue;
          const std::size_t j = static_cast<std::size_t>(ny) * w + nx;
          if (mask[j] && !seen[j]) {
            seen[j] = 1;
            queue.push_back(j);
          }
        }
      }
    }
  }
  return count;
}

void expectOneRegion(const TruthMap& m) {
  const auto fit = fitMask(m, 0.35);
  std::size_t fit_cells = 0;
  for (const auto f : fit) fit_cells += f;
  EXPECT_GT(fit_cells, m.size() / 10) << "too little room for the robot";
  EXPECT_EQ(components(m.width(), m.height(), fit, true), 1) << "robot-sized free space splits";
  std::vector<std::uint8_t> free_mask(m.size());
  for (std::size_t i = 0; i < m.size(); ++i) free_mask[i] = m[i] == CellState::Free;
  EXPECT_EQ(components(m.width(), m.height(), free_mask, false), 1) << "free space splits";
}

TEST(MapKinds, NamesRoundTrip) {
  const std::vector<std::string> names = {"simple", "office-empty", "office-cluttered",
                                          "campus-roads", "campus-buildings"};
  ASSERT_EQ(allMapKinds().size(), names.size());
  for (std::size_t i = 0; i < names.size(); ++i) {
    EXPECT_EQ(mapKindName(allMapKinds()[i]), names[i]);
    EXPECT_EQ(parseMapKind(names[i]), allMapKinds()[i]);
  }
  EXPECT_THROW(parseMapKind("office"), InputError);
}

TEST(Generators, SizesAndResolutionsAsDocumented) {
  struct Want {
    MapKind kind;
    double res, w_m, h_m;
  };
  const std::vector<Want> want = {{MapKind::Simple, 0.01, 10, 8},
                                  {MapKind::OfficeEmpty, 0.01, 25, 15},
                                  {MapKind::OfficeCluttered, 0.01, 25, 15},
                                  {MapKind::CampusRoads, 0.05, 150, 100},
                                  {MapKind::CampusBuildings, 0.05, 150, 100}};
  for (const auto& w : want) {
    SCOPED_TRACE(mapKindName(w.kind));
    EXPECT_EQ(defaultResolution(w.kind), w.res);
    const GridGeometry g = generatedGeometry(w.kind);
    EXPECT_EQ(g.resolution, w.res);
    EXPECT_EQ(g.width, static_cast<int>(std::lround(w.w_m / w.res)));
    EXPECT_EQ(g.height, static_cast<int>(std::lround(w.h_m / w.res)));
    EXPECT_EQ(g.origin_x, 0.0);
    EXPECT_EQ(g.origin_y, 0.0);
  }
  // The generated grid is that geometry; a non-dividing resolution rounds the cell count up.
  const TruthMap s = generateMap(MapKind::Simple, 5, 0.03);
  EXPECT_EQ(s.width(), 334);
  EXPECT_EQ(s.height(), 267);
  EXPECT_EQ(s.geometry(), generatedGeometry(MapKind::Simple, 0.03));
  EXPECT_THROW(generateMap(MapKind::Simple, 1, 0.2), InputError);
  EXPECT_THROW(generateMap(MapKind::Simple, 1, -0.01), InputError);
  EXPECT_THROW(generateMap(MapKind::CampusRoads, 1, std::nan("")), InputError);
}

TEST(Generators, SameSeedSameBytesDifferentSeedDifferentMap) {
  for (const MapKind k : allMapKinds()) {
    SCOPED_TRACE(mapKindName(k));
    const double res = k == MapKind::CampusRoads || k == MapKind::CampusBuildings ? 0.25 : 0.05;
    const TruthMap a = generateMap(k, 42, res);
    const TruthMap b = generateMap(k, 42, res);
    EXPECT_EQ(fnv1a(a), fnv1a(b));
    EXPECT_EQ(a, b);
    EXPECT_NE(fnv1a(a), fnv1a(generateMap(k, 43, res)));
  }
  // At the default resolution too, for the largest indoor and outdoor kinds.
  EXPECT_EQ(fnv1a(generateMap(MapKind::OfficeCluttered, 9)),
            fnv1a(generateMap(MapKind::OfficeCluttered, 9)));
  EXPECT_EQ(fnv1a(generateMap(MapKind::CampusRoads, 9)),
            fnv1a(generateMap(MapKind::CampusRoads, 9)));
}

TEST(Generators, OneRobotSizedFreeRegionForSeveralSeeds) {
  for (const MapKind k : allMapKinds()) {
    const bool campus = k == MapKind::CampusRoads || k == MapKind::CampusBuildings;
    for (std::uint64_t seed = 1; seed <= 6; ++seed) {
      SCOPED_TRACE(mapKindName(k) + " seed " + std::to_string(seed));
      expectOneRegion(generateMap(k, seed, campus ? 0.1 : 0.05));
    }
  }
}

TEST(Generators, OneRobotSizedFreeRegionAtTheDefaultResolution) {
  for (const MapKind k : allMapKinds()) {
    SCOPED_TRACE(mapKindName(k));
    expectOneRegion(generateMap(k, kBundledMapSeed));
  }
}

TEST(Generators, OuterBorderIsOccupiedAndIndoorWallsAtLeastFiveCentimetres) {
  for (const MapKind k : allMapKinds()) {
    SCOPED_TRACE(mapKindName(k));
    const TruthMap m = generateMap(k, 3);
    const bool campus = k == MapKind::CampusRoads || k == MapKind::CampusBuildings;
    // 5 cm = 5 cells at 1 cm; outdoor, the 1 cell rim at 5 cm.
    const int rim = campus ? 1 : 5;
    for (int y = 0; y < m.height(); ++y) {
      for (int x = 0; x < m.width(); ++x) {
        const bool on_rim = x < rim || y < rim || x >= m.width() - rim || y >= m.height() - rim;
        if (on_rim) {
          ASSERT_EQ(m.at({x, y}), CellState::Occupied) << x << "," << y;
        }
      }
    }
  }
}

TEST(Generators, ClutteredOfficeIsTheEmptyOfficePlusFurniture) {
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    const TruthMap empty = generateMap(MapKind::OfficeEmpty, seed, 0.05);
    const TruthMap cluttered = generateMap(MapKind::OfficeCluttered, seed, 0.05);
    std::size_t extra = 0;
    for (std::size_t i = 0; i < empty.size(); ++i) {
      if (cluttered[i] == CellState::Free) {
        ASSERT_EQ(empty[i], CellState::Free);
      }
      extra += empty[i] == CellState::Free && cluttered[i] == CellState::Occupied;
    }
    // Furniture covers a few percent of the floor.
    EXPECT_GT(extra, empty.size() / 50);
  }
}

TEST(Generators, CampusRoadsAreNarrowStripsBetweenBlocks) {
  // Roads: most free cells lie within 5 m of an occupied block.
  const TruthMap m = generateMap(MapKind::CampusRoads, 2, 0.25);
  const auto fit = fitMask(m, 5.0);
  std::size_t free_cells = 0, far = 0;
  for (std::size_t i = 0; i < m.size(); ++i) {
    free_cells += m[i] == CellState::Free;
    far += fit[i];
  }
  EXPECT_GT(free_cells, m.size() / 5);
  EXPECT_LT(free_cells, m.size() * 3 / 4);
  EXPECT_LT(far, free_cells / 10);
}

}  // namespace
}  // namespace exsim
