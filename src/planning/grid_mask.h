#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "grid/cell.h"

namespace exsim {

/// A hand-made search grid: a traversability mask and a goal (valid frontier) mask. It is the
/// smallest view gridDijkstra() accepts, for tests and benchmarks without a KnowledgeMap.
/// A goal cell is expected not to be traversable (a frontier cell is unknown).
struct GridMask {
  int w = 0, h = 0;
  /// 1 = the robot centre may be here. Index y * w + x.
  std::vector<std::uint8_t> traversable_cells;
  /// 1 = a valid frontier cell.
  std::vector<std::uint8_t> goal_cells;

  GridMask() = default;
  GridMask(int width, int height, bool all_traversable = true)
      : w(width),
        h(height),
        traversable_cells(static_cast<std::size_t>(width) * static_cast<std::size_t>(height),
                          all_traversable ? 1 : 0),
        goal_cells(static_cast<std::size_t>(width) * static_cast<std::size_t>(height), 0) {}

  int width() const { return w; }
  int height() const { return h; }
  std::size_t index(Cell c) const {
    return static_cast<std::size_t>(c.y) * static_cast<std::size_t>(w) +
           static_cast<std::size_t>(c.x);
  }
  bool contains(Cell c) const { return c.x >= 0 && c.y >= 0 && c.x < w && c.y < h; }
  /// Search view: may the robot centre be in cell 'i'?
  bool traversable(std::size_t i) const { return traversable_cells[i] != 0; }
  bool traversable(std::size_t i, int /*x*/, int /*y*/) const { return traversable_cells[i] != 0; }
  /// Search view: is cell 'i' a valid frontier?
  bool goal(std::size_t i) const { return goal_cells[i] != 0; }
  /// Sets a cell traversable or not.
  void setTraversable(Cell c, bool v) { traversable_cells[index(c)] = v ? 1 : 0; }
  /// Makes a cell a goal (and not traversable, like an unknown frontier cell).
  void setGoal(Cell c) {
    goal_cells[index(c)] = 1;
    traversable_cells[index(c)] = 0;
  }
  /// Search view: the traversable cell nearest to 'from' by centre distance (ties by index)
  /// within 'max_radius_cells', or {-1, -1}; same rule as KnowledgeMap::nearestTraversable.
  Cell nearestTraversable(Cell from, int max_radius_cells) const {
    Cell best{-1, -1};
    long long best_d2 = -1;
    const long long r2 = static_cast<long long>(max_radius_cells) * max_radius_cells;
    for (int y = from.y - max_radius_cells; y <= from.y + max_radius_cells; ++y) {
      for (int x = from.x - max_radius_cells; x <= from.x + max_radius_cells; ++x) {
        const Cell c{x, y};
        if (!contains(c) || !traversable(index(c))) continue;
        const long long d2 = static_cast<long long>(x - from.x) * (x - from.x) +
                             static_cast<long long>(y - from.y) * (y - from.y);
        if (d2 > r2) continue;
        // Row-major scan visits cells in index order, so "<" keeps the lowest index on ties.
        if (best_d2 < 0 || d2 < best_d2) {
          best_d2 = d2;
          best = c;
        }
      }
    }
    return best;
  }
};

}  // namespace exsim
