#include "mapping/frontier_regions.h"

#include <algorithm>
#include <unordered_set>

#include "grid/grid_geometry.h"

namespace exsim {

std::vector<std::uint32_t> validFrontierCells(const KnowledgeMap& map) {
  // A copy: the rule drops the cells it rejects from the candidate list.
  std::vector<std::uint32_t> cells = map.candidateFrontierCells();
  std::erase_if(cells, [&map](std::uint32_t i) { return !map.isValidFrontier(i); });
  std::sort(cells.begin(), cells.end());
  return cells;
}

std::vector<FrontierRegion> validFrontierRegions(const KnowledgeMap& map) {
  const GridGeometry& g = map.geometry();
  const std::vector<std::uint32_t> cells = validFrontierCells(map);
  // A hash set, not a per-cell array: the frontier is tiny next to a large map.
  std::unordered_set<std::uint32_t> todo(cells.begin(), cells.end());
  std::vector<FrontierRegion> out;
  std::vector<std::uint32_t> stack;
  for (std::uint32_t seed : cells) {
    if (todo.erase(seed) == 0) continue;
    FrontierRegion reg;
    stack.assign(1, seed);
    while (!stack.empty()) {
      const std::uint32_t i = stack.back();
      stack.pop_back();
      reg.cells.push_back(i);
      const Cell c = g.cellAt(i);
      for (int dy = -1; dy <= 1; ++dy) {
        for (int dx = -1; dx <= 1; ++dx) {
          const Cell n{c.x + dx, c.y + dy};
          if ((dx == 0 && dy == 0) || !g.contains(n)) continue;
          const auto j = static_cast<std::uint32_t>(g.index(n));
          if (todo.erase(j) != 0) stack.push_back(j);
        }
      }
    }
    std::sort(reg.cells.begin(), reg.cells.end());
    double sx = 0.0, sy = 0.0;
    for (std::uint32_t i : reg.cells) {
      const Vec2 p = g.cellCenter(g.cellAt(i));
      sx += p.x;
      sy += p.y;
    }
    reg.centroid_x = sx / static_cast<double>(reg.cells.size());
    reg.centroid_y = sy / static_cast<double>(reg.cells.size());
    out.push_back(std::move(reg));
  }
  return out;
}

Cell nearestValidFrontierWithin(const KnowledgeMap& map, Cell from, int r) {
  const GridGeometry& g = map.geometry();
  // Rows by distance from the cell's, each only as wide as can still beat the best, so the
  // common case (a valid cell a few cells away) reads a few short rows.
  const long long r2 = static_cast<long long>(r) * r;
  long long best = r2;  // the largest squared distance still acceptable
  int best_dy = 0, best_dx = 0;
  Cell found{-1, -1};
  const int shift = PassageMap::kBlockShift;
  for (int a = 0; a <= r && static_cast<long long>(a) * a <= best; ++a) {
    for (const int dy : {-a, a}) {
      if (a == 0 && dy > 0) break;
      const int y = from.y + dy;
      if (y < 0 || y >= g.height) continue;
      const long long dy2 = static_cast<long long>(dy) * dy;
      if (dy2 > best) continue;
      const int xr = std::min(isqrtFloor(best - dy2), r);
      for (int dx = -xr; dx <= xr; ++dx) {
        const int x = from.x + dx;
        if (x < 0 || x >= g.width) continue;
        // Valid cells are candidates: skip the rest of a candidate block that holds none.
        if (map.passage().candidatesInBlock(x >> shift, y >> shift) == 0) {
          dx += ((x >> shift) << shift) + (1 << shift) - 1 - x;
          continue;
        }
        const long long d2 = static_cast<long long>(dx) * dx + dy2;
        if (d2 > best) continue;
        if (found.x >= 0 && d2 == best && (dy > best_dy || (dy == best_dy && dx > best_dx)))
          continue;
        const Cell c{x, y};
        const std::size_t i = g.index(c);
        const std::uint8_t p = map.passage()[i];
        if (!PassageMap::isCandidate(p)) continue;
        if (map.isValidFrontier(i)) {
          best = d2;
          best_dy = dy, best_dx = dx;
          found = c;
        }
      }
    }
  }
  return found;
}

}  // namespace exsim
