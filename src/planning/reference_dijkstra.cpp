#include "planning/reference_dijkstra.h"

#include <cmath>
#include <functional>
#include <limits>
#include <queue>
#include <utility>

namespace exsim {

ReferenceDijkstraResult referenceDijkstra(const GridMask& mask, Cell start) {
  ReferenceDijkstraResult r;
  const double inf = std::numeric_limits<double>::infinity();
  r.distance_cells.assign(static_cast<std::size_t>(mask.w) * static_cast<std::size_t>(mask.h), inf);
  if (!mask.contains(start) || !mask.traversable(mask.index(start))) return r;
  // Deliberately the obvious implementation: it is what the fast search is checked against.
  static constexpr int dx[8] = {1, 0, -1, 0, 1, -1, -1, 1};
  static constexpr int dy[8] = {0, 1, 0, -1, 1, 1, -1, -1};
  using Entry = std::pair<double, std::size_t>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> queue;
  std::vector<std::uint8_t> done(r.distance_cells.size(), 0);
  r.distance_cells[mask.index(start)] = 0.0;
  queue.push({0.0, mask.index(start)});
  auto free = [&](int x, int y) {
    return mask.contains({x, y}) && mask.traversable(mask.index({x, y}));
  };
  while (!queue.empty()) {
    const auto [d, i] = queue.top();
    queue.pop();
    if (done[i]) continue;
    done[i] = 1;
    ++r.settled;
    const int x = static_cast<int>(i % static_cast<std::size_t>(mask.w));
    const int y = static_cast<int>(i / static_cast<std::size_t>(mask.w));
    for (int k = 0; k < 8; ++k) {
      const int nx = x + dx[k], ny = y + dy[k];
      if (!free(nx, ny)) continue;
      if (k >= 4 && !(free(x + dx[k], y) && free(x, y + dy[k]))) continue;
      const std::size_t n = mask.index({nx, ny});
      const double nd = d + (k < 4 ? 1.0 : std::sqrt(2.0));
      if (nd < r.distance_cells[n]) {
        r.distance_cells[n] = nd;
        queue.push({nd, n});
      }
    }
  }
  return r;
}

}  // namespace exsim
