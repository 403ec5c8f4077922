#include "planning/reference_dijkstra.h"

#include <cmath>
#include <functional>
#include <limits>
#include <queue>
#include <utility>

#include "planning/dijkstra_workspace.h"

namespace exsim {

namespace {

// Deliberately the obvious implementation: it is what the fast search is checked against.
// Fills 'distance' (one per cell, preset to 'unreached') from 'start'; returns the cells
// settled.
template <class Cost>
std::size_t textbookDijkstra(const GridMask& mask, Cell start, Cost orthogonal, Cost diagonal,
                             std::vector<Cost>& distance) {
  if (!mask.contains(start) || !mask.traversable(mask.index(start))) return 0;
  static constexpr int dx[8] = {1, 0, -1, 0, 1, -1, -1, 1};
  static constexpr int dy[8] = {0, 1, 0, -1, 1, 1, -1, -1};
  using Entry = std::pair<Cost, std::size_t>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> queue;
  std::vector<std::uint8_t> done(distance.size(), 0);
  std::size_t settled = 0;
  distance[mask.index(start)] = Cost{0};
  queue.push({Cost{0}, mask.index(start)});
  auto free = [&](int x, int y) {
    return mask.contains({x, y}) && mask.traversable(mask.index({x, y}));
  };
  while (!queue.empty()) {
    const auto [d, i] = queue.top();
    queue.pop();
    if (done[i]) continue;
    done[i] = 1;
    ++settled;
    const int x = static_cast<int>(i % static_cast<std::size_t>(mask.w));
    const int y = static_cast<int>(i / static_cast<std::size_t>(mask.w));
    for (int k = 0; k < 8; ++k) {
      const int nx = x + dx[k], ny = y + dy[k];
      if (!free(nx, ny)) continue;
      if (k >= 4 && !(free(x + dx[k], y) && free(x, y + dy[k]))) continue;
      const std::size_t n = mask.index({nx, ny});
      const Cost nd = d + (k < 4 ? orthogonal : diagonal);
      if (nd < distance[n]) {
        distance[n] = nd;
        queue.push({nd, n});
      }
    }
  }
  return settled;
}

std::size_t cellCount(const GridMask& mask) {
  return static_cast<std::size_t>(mask.w) * static_cast<std::size_t>(mask.h);
}

}  // namespace

ReferenceDijkstraResult referenceDijkstra(const GridMask& mask, Cell start) {
  ReferenceDijkstraResult r;
  r.distance_cells.assign(cellCount(mask), std::numeric_limits<double>::infinity());
  r.settled = textbookDijkstra(mask, start, 1.0, std::sqrt(2.0), r.distance_cells);
  return r;
}

ReferenceScaledDijkstraResult referenceScaledDijkstra(const GridMask& mask, Cell start) {
  ReferenceScaledDijkstraResult r;
  r.scaled_distance.assign(cellCount(mask), kUnreachedDistance);
  r.settled = textbookDijkstra(mask, start, std::uint64_t{kOrthogonalStepCost},
                               std::uint64_t{kDiagonalStepCost}, r.scaled_distance);
  return r;
}

}  // namespace exsim
