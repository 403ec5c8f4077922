#include "planning/frontier_search.h"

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
  return closestGoal(KnowledgeMapView{&map}, robot_cell, radius_cells, res, ws);
}

void describeParameters(FrontierSearchConfig& config, ParameterList& out) {
  out.push_back({"planning.start_search_radius_m", &config.start_search_radius_m,
                 "Search radius for a traversable start when the robot's cell is not traversable; "
                 "0 = 2 x robot "
                 "radius [m]",
                 0.0});
}

}  // namespace exsim
