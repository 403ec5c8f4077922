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
  out.push_back({"planning.cross_thin_unknown", &config.cross_thin_unknown,
                 "Plan across thin unknown cells (slivers between beams) with no known obstacle "
                 "within the robot "
                 "radius"});
}

}  // namespace exsim
