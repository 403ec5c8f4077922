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

FrontierSearchResult closestFrontier(const KnowledgeMap& map, Cell robot_cell,
                                     DijkstraWorkspace& ws, const FrontierSearchConfig& config) {
  const double res = map.geometry().resolution;
  // Twice the robot radius: the robot pushed against a newly seen obstacle is at most one
  // radius from the C-space border, so this finds a start whenever one sensibly exists.
  const double radius_m = config.start_search_radius_m > 0.0 ? config.start_search_radius_m
                                                             : 2.0 * map.config().robot_radius_m;
  const int radius_cells = static_cast<int>(std::ceil(radius_m / res));
  return closestGoal(KnowledgeMapView{&map, config.cross_thin_unknown}, robot_cell, radius_cells,
                     res, ws);
}

bool isThinUnknown(const KnowledgeMap& map, std::size_t index) {
  const int b = map.blockSideCells();
  const int sq = map.unknownSquareSideCells();
  if (b <= 0 || sq <= 0 || map.state(index) != CellState::Unknown) return false;
  const Cell c = map.geometry().cellAt(index);
  const int full = b * b;
  int bx0, bx1, by0, by1;
  if (map.config().frontier.exact_unknown_square) {
    // Every all-unknown square of side sq holding this cell lies in the window
    // [c - sq + 1, c + sq - 1] and holds a whole block (b = (sq + 1) / 2): with no fully
    // unknown block wholly inside the window, the cell is in no such square.
    const int lo_x = c.x - sq + 1, hi_x = c.x + sq - 1, lo_y = c.y - sq + 1, hi_y = c.y + sq - 1;
    auto ceil_div = [b](int v) { return v >= 0 ? (v + b - 1) / b : -((-v) / b); };
    auto floor_div = [b](int v) { return v >= 0 ? v / b : -((-v + b - 1) / b); };
    bx0 = ceil_div(lo_x), bx1 = floor_div(hi_x + 1) - 1;
    by0 = ceil_div(lo_y), by1 = floor_div(hi_y + 1) - 1;
  } else {
    // The aligned-block rule looks at the 3 x 3 blocks around the cell's block.
    bx0 = c.x / b - 1, bx1 = c.x / b + 1, by0 = c.y / b - 1, by1 = c.y / b + 1;
  }
  for (int y = std::max(0, by0); y <= std::min(map.blocksY() - 1, by1); ++y)
    for (int x = std::max(0, bx0); x <= std::min(map.blocksX() - 1, bx1); ++x)
      if (map.unknownInBlock(x, y) == full) return false;
  return true;
}

void describeParameters(FrontierSearchConfig& config, ParameterList& out) {
  out.push_back({"planning.start_search_radius_m", &config.start_search_radius_m,
                 "Search radius for a traversable start when the robot's cell is not traversable; "
                 "0 = 2 x robot "
                 "radius [m]",
                 0.0});
  out.push_back({"planning.cross_thin_unknown", &config.cross_thin_unknown,
                 "Plan across thin unknown cells (slivers between beams) with no known obstacle "
                 "within the robot "
                 "radius"});
}

}  // namespace exsim
