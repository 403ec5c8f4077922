#include "planning/path_distance_field.h"

#include <cmath>
#include <limits>

#include "planning/frontier_search.h"
#include "planning/grid_dijkstra.h"

namespace exsim {

void PathDistanceField::reset(const KnowledgeMap& map, Cell start, bool cross_thin_unknown) {
  map_ = &map;
  cross_ = cross_thin_unknown;
  const GridGeometry& g = map.geometry();
  if (width_ != g.width || height_ != g.height || dist_.size() != g.size()) {
    width_ = g.width;
    height_ = g.height;
    dist_.assign(g.size(), kUnreachedDistance);
    done_.assign(g.size(), 0);
    touched_.clear();
  }
  for (const std::uint32_t i : touched_) dist_[i] = kUnreachedDistance, done_[i] = 0;
  touched_.clear();
  queue_ = {};
  settled_ = 0;
  frontier_distance_ = 0;
  if (!g.contains(start)) return;
  const auto s = static_cast<std::uint32_t>(g.index(start));
  if (!plannerTraversable(map, s, cross_)) return;
  dist_[s] = 0;
  touched_.push_back(s);
  queue_.push({0, s});
}

bool PathDistanceField::settle() {
  while (!queue_.empty()) {
    // Plain names, not a structured binding: the lambda below captures them (clang 14).
    const std::uint32_t d = queue_.top().first;
    const std::uint32_t c = queue_.top().second;
    queue_.pop();
    if (done_[c] || d != dist_[c]) continue;  // a stale entry
    done_[c] = 1;
    ++settled_;
    frontier_distance_ = d;
    const int x = static_cast<int>(c % static_cast<std::uint32_t>(width_));
    const int y = static_cast<int>(c / static_cast<std::uint32_t>(width_));
    bool open[4] = {false, false, false, false};
    auto relax = [&](int nx, int ny, std::uint32_t step) {
      const auto n = static_cast<std::uint32_t>(ny) * static_cast<std::uint32_t>(width_) +
                     static_cast<std::uint32_t>(nx);
      const std::uint64_t nd = static_cast<std::uint64_t>(d) + step;
      if (nd > kMaxScaledDistance || nd >= dist_[n]) return;
      if (dist_[n] == kUnreachedDistance) touched_.push_back(n);
      dist_[n] = static_cast<std::uint32_t>(nd);
      queue_.push({static_cast<std::uint32_t>(nd), n});
    };
    for (int k = 0; k < 4; ++k) {
      const int nx = x + kGridDirections[k].dx, ny = y + kGridDirections[k].dy;
      if (nx < 0 || ny < 0 || nx >= width_ || ny >= height_) continue;
      const std::size_t n = static_cast<std::size_t>(ny) * static_cast<std::size_t>(width_) +
                            static_cast<std::size_t>(nx);
      open[k] = plannerTraversable(*map_, n, cross_);
      if (open[k]) relax(nx, ny, kOrthogonalStepCost);
    }
    // A diagonal step only past two traversable orthogonal neighbours (no corner cutting).
    for (int k = 0; k < 4; ++k) {
      if (!open[kDiagonalComponents[k][0]] || !open[kDiagonalComponents[k][1]]) continue;
      const int nx = x + kGridDirections[4 + k].dx, ny = y + kGridDirections[4 + k].dy;
      const std::size_t n = static_cast<std::size_t>(ny) * static_cast<std::size_t>(width_) +
                            static_cast<std::size_t>(nx);
      if (plannerTraversable(*map_, n, cross_)) relax(nx, ny, kDiagonalStepCost);
    }
    return true;
  }
  return false;
}

std::uint32_t PathDistanceField::scaledDistance(Cell c, std::uint32_t within) {
  if (map_ == nullptr || c.x < 0 || c.y < 0 || c.x >= width_ || c.y >= height_)
    return kUnreachedDistance;
  const std::size_t i = static_cast<std::size_t>(c.y) * static_cast<std::size_t>(width_) +
                        static_cast<std::size_t>(c.x);
  // A cell no step enters is never settled: answer without searching the whole component.
  if (!done_[i] && !plannerTraversable(*map_, i, cross_)) return kUnreachedDistance;
  while (!done_[i]) {
    // Every cell closer than the last one settled is final: past 'within', give up.
    if (frontier_distance_ > within || !settle()) return kUnreachedDistance;
  }
  return dist_[i] <= within ? dist_[i] : kUnreachedDistance;
}

double PathDistanceField::distanceM(Cell c, double within_m) {
  const double res = map_ != nullptr ? map_->geometry().resolution : 1.0;
  const double w = within_m / res * kStepCostPerCell;
  const std::uint32_t within = w >= static_cast<double>(kMaxScaledDistance)
                                   ? kMaxScaledDistance
                                   : static_cast<std::uint32_t>(std::max(0.0, w));
  const std::uint32_t own = scaledDistance(c, within);
  if (own != kUnreachedDistance) return own / kStepCostPerCell * res;
  // Not a cell to stand on (a frontier cell, say): from the nearest traversable neighbour.
  // Neighbours are settled in order of distance, so settle until every neighbour that can
  // still be reached is final, then take the best plus its step.
  std::uint64_t best = std::numeric_limits<std::uint64_t>::max();
  for (int k = 0; k < 8; ++k) {
    const Cell n{c.x + kGridDirections[k].dx, c.y + kGridDirections[k].dy};
    const std::uint32_t d = scaledDistance(n, within);
    if (d == kUnreachedDistance) continue;
    const std::uint64_t step = k < 4 ? kOrthogonalStepCost : kDiagonalStepCost;
    best = std::min(best, static_cast<std::uint64_t>(d) + step);
  }
  if (best == std::numeric_limits<std::uint64_t>::max() || best > within)
    return std::numeric_limits<double>::infinity();
  return static_cast<double>(best) / kStepCostPerCell * res;
}

}  // namespace exsim
