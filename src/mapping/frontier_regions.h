#pragma once

#include <cstdint>
#include <vector>

#include "mapping/knowledge_map.h"

namespace exsim {

/// An 8-connected group of valid frontier cells.
struct FrontierRegion {
  /// Flat indices, ascending.
  std::vector<std::uint32_t> cells;
  /// Mean of the cell centres' x. [Units: m]
  double centroid_x = 0.0;
  /// Mean of the cell centres' y. [Units: m]
  double centroid_y = 0.0;
};

/// The 8-connected components of the valid frontier cells, ordered by their smallest index.
std::vector<FrontierRegion> validFrontierRegions(const KnowledgeMap& map);

/// The valid frontier cell nearest to 'from' within 'radius_cells' (Euclidean; ties: the
/// smaller dy, then the smaller dx), or {-1, -1} if none: where a goal's frontier region
/// went once the cell it aimed at was explored (crs and cr watch it).
Cell nearestValidFrontierWithin(const KnowledgeMap& map, Cell from, int radius_cells);

/// The valid frontier cells, ascending.
std::vector<std::uint32_t> validFrontierCells(const KnowledgeMap& map);

}  // namespace exsim
