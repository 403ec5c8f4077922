#pragma once

#include <cstdint>
#include <vector>

#include "grid/grid.h"
#include "grid/parameter.h"
#include "sensor/scanner.h"

namespace exsim {

/// The valid-frontier rule (SPEC 5): which frontier cells are "big enough for the robot to go
/// through". See docs/valid_frontiers.md.
struct FrontierConfig {
  /// A robot disc centred on the frontier cell must touch no known occupied cell.
  bool require_passable = true;
  /// Side of a fully unknown square block that must lie next to the frontier cell, so
  /// slivers between beams do not count; 0 disables. [Limit: >= 0] [Units: m]
  double min_unknown_block_m = 0.35;
};

/// What the robot knows and what follows from it.
struct MappingConfig {
  /// Robot disc radius for the C-space. [Limit: > 0] [Units: m]
  double robot_radius_m = 0.35;
  FrontierConfig frontier;
};

/// Adds "mapping.*" / "frontier.*" parameters to 'out' (robot radius is set by the robot's).
void describeParameters(FrontierConfig& config, ParameterList& out);

/// The knowledge map: unknown/free/occupied per cell, written only by the scanner, with the
/// frontier set and the robot's C-space kept up to date incrementally with every change.
/// Cells only ever go Unknown -> Free or Unknown -> Occupied (the truth is static).
class KnowledgeMap {
 public:
  KnowledgeMap(const GridGeometry& geometry, const MappingConfig& config);

  const GridGeometry& geometry() const;
  const MappingConfig& config() const;
  const Grid<CellState>& states() const;
  CellState state(std::size_t index) const;

  /// Applies a traced beam; returns the number of cells that changed.
  std::size_t applyBeam(const BeamTrace& beam);
  /// Marks one cell; returns true if it changed (a known cell never changes).
  bool markFree(std::size_t index);
  bool markOccupied(std::size_t index);

  /// Unknown cell with a 4-neighbour known free cell.
  bool isFrontier(std::size_t index) const;
  /// Current frontier cells (flat indices), unordered.
  const std::vector<std::uint32_t>& frontierCells() const;
  /// Known free and no known occupied cell within robot_radius_m (centre distance).
  bool isTraversable(std::size_t index) const;
  /// Number of known occupied cells within the robot radius of 'index'.
  int obstaclesWithinRadius(std::size_t index) const;
  /// A frontier cell that passes the FrontierConfig rule.
  bool isValidFrontier(std::size_t index) const;

  std::size_t freeCount() const;
  std::size_t occupiedCount() const;
  /// Incremented whenever a traversable cell stops being traversable (paths must be rechecked).
  std::uint64_t blockedVersion() const;

  /// The traversable cell nearest to 'from' (by centre distance, ties by index) within
  /// 'max_radius_cells', or {-1,-1}.
  Cell nearestTraversable(Cell from, int max_radius_cells) const;

  /// From-scratch recomputations, for tests and validation builds.
  std::vector<std::uint32_t> recomputeFrontiers() const;
  bool recomputeTraversable(std::size_t index) const;

 private:
  // Layout is the implementation's choice (flat arrays for the hot paths).
  GridGeometry geometry_;
  MappingConfig config_;
};

}  // namespace exsim
