#pragma once

#include "mapping/knowledge_map.h"
#include "planning/dijkstra_workspace.h"
#include "planning/frontier_search.h"
#include "planning/path_smoothing.h"

namespace exsim {

/// One closest-frontier plan: the BFFPQ result and the reference path made from its grid path.
struct FrontierPlan {
  FrontierSearchResult search;
  /// The smoothed reference path (empty if no goal or if the robot is at the goal).
  SmoothedPath smoothed;
};

/// The planner's C-space as a cell predicate (plannerTraversable), for path smoothing and for
/// checking a path against a newer map. 'map' must outlive the predicate.
CellPredicate plannerPredicate(const KnowledgeMap& map, bool cross_thin_unknown);

/// closestFrontier() then smoothPath() over the same C-space.
FrontierPlan planClosestFrontier(const KnowledgeMap& map, Cell robot_cell, DijkstraWorkspace& ws,
                                 const FrontierSearchConfig& search = {},
                                 const SmoothingConfig& smoothing = {});

}  // namespace exsim
