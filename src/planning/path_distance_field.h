#pragma once

#include <cstdint>
#include <limits>

#include "grid/cell.h"
#include "mapping/knowledge_map.h"
#include "planning/dijkstra_workspace.h"

namespace exsim {

/// Shortest-path distances from one cell over the planner's C-space (plannerTraversable), with
/// the closest-frontier search's step costs (kOrthogonalStepCost, kDiagonalStepCost, no corner
/// cutting), computed lazily for a goal selector's candidates.
///
/// The field is gridDijkstra's (the bucket queue of BFFPQ) run up to a distance cap: every
/// cell at most 'cap' from the start then holds its exact distance. A query whose answer is
/// not yet final raises the cap (at least doubling it, at most to what the caller still
/// cares about, 'within') and searches again from scratch; the areas searched grow
/// geometrically, so the repeats cost a small constant factor over one search to the final
/// cap. A decision that asks about a few nearby candidates pays for a small disc, not the
/// whole component; one that asks about an unreachable cell floods the component once.
///
/// Distances equal what gridDijkstra() writes into its workspace for the same map and start.
class PathDistanceField {
 public:
  /// Forgets the previous field; the next query starts from 'start' (which need not be
  /// traversable: then every distance is +infinity, unless relocated by the caller).
  void reset(const KnowledgeMap& map, Cell start, bool cross_thin_unknown);

  /// Scaled distance (kStepCostPerCell per cell) of a traversable cell, or kUnreachedDistance
  /// if it is unreachable or farther than 'within'.
  std::uint32_t scaledDistance(Cell c, std::uint32_t within = kMaxScaledDistance);
  /// Distance in metres to stand on 'c' if it is traversable, else to stand next to it (the
  /// nearest traversable 8-neighbour plus that step); +infinity if unreachable or farther
  /// than 'within_m'.
  double distanceM(Cell c, double within_m = std::numeric_limits<double>::infinity());
  /// Cells settled over all searches since reset() (the work done).
  std::size_t settled() const { return settled_; }

 private:
  // Smallest answer for 'c' (on it, or beside it when 'beside') among cells whose distance
  // is final; kUnreachedDistance if none. 64-bit: a neighbour's distance plus its step.
  std::uint64_t bestFinal(Cell c, bool beside) const;
  // Searches again with every distance up to 'cap' final (no-op if it already is).
  void raiseCap(std::uint32_t cap);
  std::uint32_t query(Cell c, bool beside, std::uint32_t within);

  const KnowledgeMap* map_ = nullptr;
  bool cross_ = true;
  Cell start_{-1, -1};
  bool start_ok_ = false;
  DijkstraWorkspace ws_;
  std::uint32_t cap_ = 0;   // every distance <= cap_ in ws_ is final
  bool searched_ = false;   // ws_ holds a search from start_
  bool exhausted_ = false;  // the last search settled the whole component
  std::size_t settled_ = 0;
};

}  // namespace exsim
