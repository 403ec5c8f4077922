#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "planning/grid_mask.h"

namespace exsim {

/// Output of the reference Dijkstra.
struct ReferenceDijkstraResult {
  /// Distance per cell in cells (exact sqrt(2) diagonals); +infinity if unreached.
  std::vector<double> distance_cells;
  /// Cells popped with their final distance.
  std::size_t settled = 0;
};

/// A plain textbook Dijkstra over the mask's traversable cells with std::priority_queue<double>
/// and lazy deletion: same moves as gridDijkstra() (8-connected, no corner cutting) but exact
/// floating-point costs and always the whole component. For tests and as the benchmark baseline.
ReferenceDijkstraResult referenceDijkstra(const GridMask& mask, Cell start);

/// Output of the reference Dijkstra with gridDijkstra()'s integer step costs.
struct ReferenceScaledDijkstraResult {
  /// Distance per cell in scaled units (kOrthogonalStepCost, kDiagonalStepCost per step);
  /// kUnreachedDistance if unreached.
  std::vector<std::uint64_t> scaled_distance;
  /// Cells popped with their final distance.
  std::size_t settled = 0;
};

/// The same textbook search with the integer step costs of gridDijkstra(): the exact distances
/// gridDijkstra() must settle, the oracle of its property tests.
ReferenceScaledDijkstraResult referenceScaledDijkstra(const GridMask& mask, Cell start);

}  // namespace exsim
