#include "planning/frontier_planner.h"

namespace exsim {

CellPredicate plannerPredicate(const KnowledgeMap& map, bool cross_thin_unknown) {
  return [&map, cross_thin_unknown](Cell c) {
    return map.geometry().contains(c) &&
           plannerTraversable(map, map.geometry().index(c), cross_thin_unknown);
  };
}

FrontierPlan planClosestFrontier(const KnowledgeMap& map, Cell robot_cell, DijkstraWorkspace& ws,
                                 const FrontierSearchConfig& search,
                                 const SmoothingConfig& smoothing) {
  FrontierPlan plan;
  plan.search = closestFrontier(map, robot_cell, ws, search);
  if (plan.search.found) {
    plan.smoothed = smoothPath(plan.search.path, map, search.cross_thin_unknown, smoothing);
  }
  return plan;
}

}  // namespace exsim
