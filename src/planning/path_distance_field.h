#pragma once

#include <cstdint>
#include <limits>
#include <queue>
#include <vector>

#include "grid/cell.h"
#include "mapping/knowledge_map.h"
#include "planning/dijkstra_workspace.h"

namespace exsim {

/// Shortest-path distances from one cell over the planner's C-space (plannerTraversable), with
/// the closest-frontier search's step costs (kOrthogonalStepCost, kDiagonalStepCost, no corner
/// cutting), computed lazily: a query settles cells only until its answer is final, and later
/// queries resume where the last one stopped. So a decision that asks for the distances of a
/// few nearby candidates pays for a small disc, not the whole component.
///
/// Distances are exact for the integer costs (Dijkstra with a binary heap), equal to what
/// gridDijkstra() writes into its workspace for the same map and start.
class PathDistanceField {
 public:
  /// Forgets the previous field; the next query starts from 'start' (which need not be
  /// traversable: then every distance is +infinity, unless relocated by the caller).
  void reset(const KnowledgeMap& map, Cell start, bool cross_thin_unknown);

  /// Scaled distance (kStepCostPerCell per cell) of a traversable cell, or kUnreachedDistance
  /// if it is unreachable or farther than 'within' (then the search stops there).
  std::uint32_t scaledDistance(Cell c, std::uint32_t within = kMaxScaledDistance);
  /// Distance in metres to stand on 'c' if it is traversable, else to stand next to it (the
  /// nearest traversable 8-neighbour plus that step); +infinity if unreachable or farther
  /// than 'within_m'.
  double distanceM(Cell c, double within_m = std::numeric_limits<double>::infinity());
  /// Cells settled so far (the work done).
  std::size_t settled() const { return settled_; }

 private:
  bool settle();  // pops one cell; false when the queue is empty
  const KnowledgeMap* map_ = nullptr;
  bool cross_ = true;
  int width_ = 0, height_ = 0;
  std::vector<std::uint32_t> dist_;
  std::vector<std::uint8_t> done_;
  std::vector<std::uint32_t> touched_;
  using Entry = std::pair<std::uint32_t, std::uint32_t>;  // (distance, index)
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> queue_;
  std::size_t settled_ = 0;
  std::uint32_t frontier_distance_ = 0;  // every cell below this is settled
};

}  // namespace exsim
