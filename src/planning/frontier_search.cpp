#include "planning/frontier_search.h"

#include <algorithm>
#include <cmath>

namespace exsim {

std::string frontierSearchStatusName(FrontierSearchStatus status) {
  switch (status) {
    case FrontierSearchStatus::Found:
      return "found";
    case FrontierSearchStatus::NoReachableFrontier:
      return "no-reachable-frontier";
    case FrontierSearchStatus::StartOutsideMap:
      return "start-outside-map";
    case FrontierSearchStatus::NoTraversableStart:
      return "no-traversable-start";
  }
  return "unknown";
}

void goalDistanceLowerBounds(const KnowledgeMap& map, std::vector<std::uint32_t>& out) {
  const int bw = map.candidateBlocksX(), bh = map.candidateBlocksY();
  const std::size_t n = static_cast<std::size_t>(bw) * static_cast<std::size_t>(bh);
  // Octile distance in blocks to the nearest block holding a candidate, by two raster passes
  // of the 3 x 3 chamfer mask. Integer weights 2378 and 3362 (3362 / 2378 < sqrt 2) keep it
  // a lower bound.
  constexpr std::uint32_t kOrth = 2378, kDiag = 3362, kInf = 0xFFFFFFFFu;
  out.assign(n, kInf);
  bool any = false;
  for (int by = 0; by < bh; ++by)
    for (int bx = 0; bx < bw; ++bx)
      if (map.candidatesInBlock(bx, by) > 0) {
        out[static_cast<std::size_t>(by) * bw + bx] = 0;
        any = true;
      }
  if (!any) return;
  auto at = [&](int bx, int by) -> std::uint32_t& {
    return out[static_cast<std::size_t>(by) * bw + bx];
  };
  auto relax = [](std::uint32_t& v, std::uint32_t from, std::uint32_t step) {
    if (from != kInf) v = std::min(v, from + step);
  };
  for (int by = 0; by < bh; ++by)
    for (int bx = 0; bx < bw; ++bx) {
      std::uint32_t& v = at(bx, by);
      if (bx > 0) relax(v, at(bx - 1, by), kOrth);
      if (by > 0) {
        relax(v, at(bx, by - 1), kOrth);
        if (bx > 0) relax(v, at(bx - 1, by - 1), kDiag);
        if (bx + 1 < bw) relax(v, at(bx + 1, by - 1), kDiag);
      }
    }
  for (int by = bh - 1; by >= 0; --by)
    for (int bx = bw - 1; bx >= 0; --bx) {
      std::uint32_t& v = at(bx, by);
      if (bx + 1 < bw) relax(v, at(bx + 1, by), kOrth);
      if (by + 1 < bh) {
        relax(v, at(bx, by + 1), kOrth);
        if (bx + 1 < bw) relax(v, at(bx + 1, by + 1), kDiag);
        if (bx > 0) relax(v, at(bx - 1, by + 1), kDiag);
      }
    }
  // Cells of blocks D apart (octile, in blocks) are at least B (D - sqrt 2) cells apart (one
  // block less along each axis), and a goal is one step from its frontier cell; every step
  // costs at least kStepCostPerCell per cell of octile length.
  const double side = static_cast<double>(1 << KnowledgeMap::kCandidateBlockShift);
  constexpr double kSqrt2 = 1.4142135623730951;
  for (std::uint32_t& v : out) {
    if (v == kInf) continue;
    const double blocks = static_cast<double>(v) / kOrth;
    const double cells = std::max(0.0, side * (blocks - kSqrt2) - kSqrt2);
    v = static_cast<std::uint32_t>(std::floor(cells * (kStepCostPerCell - 1.0)));
  }
}

FrontierSearchResult closestFrontier(const KnowledgeMap& map, Cell robot_cell,
                                     DijkstraWorkspace& ws, const FrontierSearchConfig& config,
                                     const FrontierSearchHint* hint) {
  const double res = map.geometry().resolution;
  // Twice the robot radius: the robot pushed against a newly seen obstacle is at most one
  // radius from the C-space border, so this finds a start whenever one sensibly exists.
  const double radius_m = config.start_search_radius_m > 0.0 ? config.start_search_radius_m
                                                             : 2.0 * map.config().robot_radius_m;
  const int radius_cells = static_cast<int>(std::ceil(radius_m / res));
  KnowledgeMapView view{&map, config.cross_thin_unknown};
  const GridGeometry& g = map.geometry();
  if (!config.bounded_search || !g.contains(robot_cell))
    return closestGoal(view, robot_cell, radius_cells, res, ws);

  std::vector<std::uint32_t>& bounds = ws.goalBounds();
  goalDistanceLowerBounds(map, bounds);
  const int stride = map.candidateBlocksX();
  const int shift = KnowledgeMap::kCandidateBlockShift;
  const std::uint64_t at_start =
      bounds[static_cast<std::size_t>(robot_cell.y >> shift) * static_cast<std::size_t>(stride) +
             static_cast<std::size_t>(robot_cell.x >> shift)];
  // No candidate anywhere: the plain search (it finds no goal; its field shows the component).
  if (at_start >= kUnreachedDistance) return closestGoal(view, robot_cell, radius_cells, res, ws);
  // First bound: the previous goal distance plus the way moved since (a replan's goal is
  // usually near the last one) or a little above the lower bound at the start, whichever is
  // smaller; each failed attempt raises it by half. A failed attempt costs a fraction of the
  // next one, and a far goal is found with a bound of at most 1.5 times its distance.
  const double lower_cells = static_cast<double>(at_start) / kStepCostPerCell;
  double bound_cells = 1.25 * lower_cells + 32.0;
  if (hint != nullptr) {
    const double dx = std::abs(hint->start.x - robot_cell.x);
    const double dy = std::abs(hint->start.y - robot_cell.y);
    const double moved = std::max(dx, dy) + (1.4142135623730951 - 1.0) * std::min(dx, dy);
    bound_cells = hint->distance_cells + moved + 8.0;
  }
  bound_cells = std::max(bound_cells, lower_cells + 8.0);
  view.goal_bounds = bounds.data();
  view.goal_bounds_stride = stride;
  std::size_t settled = 0;
  for (int attempt = 0; attempt < 8; ++attempt, bound_cells *= 1.5) {
    view.limit = static_cast<std::uint64_t>(bound_cells * kStepCostPerCell);
    FrontierSearchResult r = closestGoal(view, robot_cell, radius_cells, res, ws);
    settled += r.cells_settled;
    // Found, or nothing ruled out (the search was exhaustive), or no start: final.
    if (r.found || r.cells_beyond_bound == 0 || r.status == FrontierSearchStatus::StartOutsideMap ||
        r.status == FrontierSearchStatus::NoTraversableStart) {
      r.cells_settled = settled;
      return r;
    }
  }
  view.goal_bounds = nullptr;
  FrontierSearchResult r = closestGoal(view, robot_cell, radius_cells, res, ws);
  r.cells_settled += settled;
  return r;
}

namespace {

// A block holding at least one known cell has been swept by some beam: its unknown cells are
// slivers between beams (narrower than the block side, up to ~10 m at 1 degree) or the first
// few centimetres of a shadow beside a beam. Looking only at the cell's own block (not its
// neighbours) lets the planner follow a fan of beams through a doorway seen at an angle; the
// wider 3 x 3 test closed such fans, ending exploration early.
bool ownBlockNotFullyUnknown(const KnowledgeMap& map, int bx, int by) {
  const int b = map.blockSideCells();
  return map.unknownInBlock(bx, by) < b * b;
}

}  // namespace

bool isThinUnknown(const KnowledgeMap& map, std::size_t index) {
  const int b = map.blockSideCells();
  if (b <= 0 || map.unknownSquareSideCells() <= 0 || map.state(index) != CellState::Unknown)
    return false;
  const Cell c = map.geometry().cellAt(index);
  // A valid frontier is a goal, never a cell to walk through.
  return ownBlockNotFullyUnknown(map, c.x / b, c.y / b) && !map.isValidFrontier(index);
}

void describeParameters(FrontierSearchConfig& config, ParameterList& out) {
  out.push_back({"planning.start_search_radius_m", &config.start_search_radius_m,
                 "Search radius for a traversable start when the robot's cell is not traversable; "
                 "0 = 2 x robot "
                 "radius [m]",
                 0.0});
  out.push_back({"planning.goal_region_m", &config.goal_region_m,
                 "The goal's frontier is explored once no valid frontier cell is left within "
                 "this distance of the one it aimed at; 0 = that cell alone [m]",
                 0.0, 100.0});
  out.push_back({"planning.bounded_search", &config.bounded_search,
                 "Skip cells too far from every frontier cell not rejected yet to hold the "
                 "closest goal (same goal distance, fewer cells settled)"});
  out.push_back({"planning.cross_thin_unknown", &config.cross_thin_unknown,
                 "Plan across thin unknown cells (slivers between beams) with no known obstacle "
                 "within the robot "
                 "radius"});
}

}  // namespace exsim
