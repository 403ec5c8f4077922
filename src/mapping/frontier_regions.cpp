#include "mapping/frontier_regions.h"

#include <algorithm>
#include <unordered_set>

namespace exsim {

std::vector<std::uint32_t> validFrontierCells(const KnowledgeMap& map) {
  std::vector<std::uint32_t> cells;
  for (std::uint32_t i : map.frontierCells()) {
    if (map.isValidFrontier(i)) cells.push_back(i);
  }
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

}  // namespace exsim
