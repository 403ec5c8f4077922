#include "planning/path_distance_field.h"

#include <algorithm>
#include <cmath>

#include "planning/frontier_search.h"
#include "planning/grid_dijkstra.h"

namespace exsim {

namespace {

// The planner's C-space with no goals, cut at a distance: cells farther than 'cap' are
// reached but not expanded, so every distance up to 'cap' is final. The open-neighbourhood
// fast path of KnowledgeMapView is kept.
struct CappedView {
  KnowledgeMapView base;
  std::uint64_t cap;
  int width() const { return base.width(); }
  int height() const { return base.height(); }
  bool traversable(std::size_t i, int x, int y) const { return base.traversable(i, x, y); }
  bool goal(std::size_t /*i*/) const { return false; }
  bool beyondBound(int /*x*/, int /*y*/, std::uint64_t d) const { return d > cap; }
  bool openAround(std::uint32_t c, std::ptrdiff_t w) const { return base.openAround(c, w); }
};

// The first cap: room for a path this much longer than the straight line (walls, doors)...
constexpr double kFirstCapDetour = 2.0;
// ...and at least this many cells, so that candidates next to the robot cost one search.
constexpr std::uint32_t kFirstCapCells = 64;

}  // namespace

void PathDistanceField::reset(const KnowledgeMap& map, Cell start, bool cross_thin_unknown) {
  map_ = &map;
  cross_ = cross_thin_unknown;
  start_ = start;
  const GridGeometry& g = map.geometry();
  start_ok_ = g.contains(start) && plannerTraversable(map, g.index(start), cross_);
  cap_ = 0;
  searched_ = false;
  exhausted_ = false;
  settled_ = 0;
}

void PathDistanceField::raiseCap(std::uint32_t cap) {
  if (searched_ && (exhausted_ || cap <= cap_)) return;
  const GridGeometry& g = map_->geometry();
  const CappedView view{KnowledgeMapView(*map_, cross_), cap};
  const GridSearchOutcome o = gridDijkstra(view, static_cast<std::uint32_t>(g.index(start_)), ws_);
  settled_ += o.settled;
  searched_ = true;
  cap_ = cap;
  exhausted_ = o.beyond_bound == 0;  // nothing was cut: the whole component is final
}

std::uint64_t PathDistanceField::bestFinal(Cell c, bool beside) const {
  const GridGeometry& g = map_->geometry();
  std::uint64_t best = kUnreachedDistance;
  auto final_distance = [&](Cell n) -> std::uint64_t {
    if (!g.contains(n)) return kUnreachedDistance;
    const std::size_t i = g.index(n);
    const std::uint32_t d = ws_.scaledDistance(i);
    // Only traversable cells carry distances; those up to the cap (or all, once the
    // component is exhausted) are final.
    if (d == kUnreachedDistance || (!exhausted_ && d > cap_)) return kUnreachedDistance;
    return d;
  };
  if (!beside) return final_distance(c);
  for (int k = 0; k < 8; ++k) {
    const std::uint64_t d =
        final_distance({c.x + kGridDirections[k].dx, c.y + kGridDirections[k].dy});
    if (d == kUnreachedDistance) continue;
    best = std::min(best, d + (k < 4 ? kOrthogonalStepCost : kDiagonalStepCost));
  }
  return best;
}

std::uint32_t PathDistanceField::query(Cell c, bool beside, std::uint32_t within) {
  if (map_ == nullptr || !start_ok_) return kUnreachedDistance;
  // Straight-line lower bound of the answer, and the first cap it suggests.
  const double dx = c.x - start_.x, dy = c.y - start_.y;
  const double line = std::sqrt(dx * dx + dy * dy) * kStepCostPerCell;
  const double first = std::max(kFirstCapDetour * line, kFirstCapCells * kStepCostPerCell);
  for (;;) {
    if (searched_) {
      const std::uint64_t best = bestFinal(c, beside);
      // A distance from a non-final neighbour would exceed cap_ + one step, so an answer up
      // to the cap is final.
      if (best <= cap_ || exhausted_)
        return best <= within ? static_cast<std::uint32_t>(best) : kUnreachedDistance;
      if (cap_ >= within) return kUnreachedDistance;  // the answer lies beyond 'within'
    }
    const double grown = searched_ ? std::max(2.0 * cap_, first) : first;
    raiseCap(grown >= within ? within : static_cast<std::uint32_t>(grown));
  }
}

std::uint32_t PathDistanceField::scaledDistance(Cell c, std::uint32_t within) {
  if (map_ == nullptr || !map_->geometry().contains(c)) return kUnreachedDistance;
  // A cell no step enters carries no distance: answer without searching the whole component.
  if (!plannerTraversable(*map_, map_->geometry().index(c), cross_)) return kUnreachedDistance;
  return query(c, false, within);
}

double PathDistanceField::distanceM(Cell c, double within_m) {
  if (map_ == nullptr) return std::numeric_limits<double>::infinity();
  const GridGeometry& g = map_->geometry();
  const double res = g.resolution;
  const double w = within_m / res * kStepCostPerCell;
  const std::uint32_t within = w >= static_cast<double>(kMaxScaledDistance)
                                   ? kMaxScaledDistance
                                   : static_cast<std::uint32_t>(std::max(0.0, w));
  // A cell to stand on, else (a frontier cell, say, or a cell cut off from the start) from the
  // nearest traversable neighbour that is reached.
  std::uint32_t d = kUnreachedDistance;
  if (g.contains(c) && plannerTraversable(*map_, g.index(c), cross_)) d = query(c, false, within);
  if (d == kUnreachedDistance) d = query(c, true, within);
  if (d == kUnreachedDistance) return std::numeric_limits<double>::infinity();
  return d / kStepCostPerCell * res;
}

}  // namespace exsim
