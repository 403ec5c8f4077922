#pragma once

#include <functional>
#include <vector>

#include "grid/cell.h"
#include "grid/grid_geometry.h"
#include "grid/parameter.h"
#include "planning/reference_path.h"

namespace exsim {

/// How a grid path becomes the robot's reference path (SPEC 6).
struct SmoothingConfig {
  /// Smallest corner arc radius: the half axle b, so |kappa| <= 1/b. [Limit: > 0] [Units: m]
  double min_turn_radius_m = 0.25;
  /// Radius tried first at every corner. [Limit: >= min_turn_radius_m] [Units: m]
  double preferred_turn_radius_m = 0.5;
  /// Each retry multiplies the radius by this, down to the minimum. [Limit: (0, 1)]
  double radius_shrink_factor = 0.8;
  /// Shorten the grid path by line of sight before rounding corners.
  bool shorten = true;
};

/// Adds "smoothing.*" parameters for 'config' to 'out'.
void describeParameters(SmoothingConfig& config, ParameterList& out);

/// True if the robot centre may be in cell 'c' (cells outside the grid are never asked).
using CellPredicate = std::function<bool(Cell)>;

/// A reference path and how it was made.
struct SmoothedPath {
  /// Lines and arcs from the start cell centre to the goal cell centre; empty for a
  /// one-point path (already at the goal).
  ReferencePath path;
  /// The corner points after line-of-sight shortening (cell centres), start and goal included.
  std::vector<Vec2> polyline;
  /// Corners rounded with an arc.
  int arcs = 0;
  /// Arcs smaller than the preferred radius (the preferred one did not fit).
  int reduced_arcs = 0;
  /// Corners left sharp (no arc of at least the minimum radius fits): a heading jump there.
  int sharp_corners = 0;
};

/// True if every cell within resolution/8 (Chebyshev) of the segment or arc 'piece' is inside
/// the grid and traversable: a thick supercover that also forbids cutting a blocked corner.
bool pieceInCSpace(const PathSegment& piece, const GridGeometry& geometry,
                   const CellPredicate& traversable);
/// pieceInCSpace for the straight segment a -> b.
bool segmentInCSpace(Vec2 a, Vec2 b, const GridGeometry& geometry,
                     const CellPredicate& traversable);
/// A quick sufficient test for segmentInCSpace (which tries it first): true only if every
/// cell meeting the segment a -> b grown by a little over resolution/8 in x and y, a
/// superset of the cells segmentInCSpace reads, is inside the grid and traversable.
bool segmentSurelyInCSpace(Vec2 a, Vec2 b, const GridGeometry& geometry,
                           const CellPredicate& traversable);

/// Greedy line-of-sight shortening: from each kept point, jumps to a farthest grid-path cell
/// whose centre is visible in C-space (exponential then binary search over the path index),
/// then drops every kept point whose neighbours see each other; every kept segment passes
/// segmentInCSpace. Returns cell centres, start and goal included.
std::vector<Vec2> shortenPath(const std::vector<Cell>& grid_path, const GridGeometry& geometry,
                              const CellPredicate& traversable);

/// Rounds each corner of 'polyline' (whose segments are assumed in C-space) with a circular
/// arc tangent to both segments: the preferred radius, else smaller ones down to the minimum,
/// else a sharp corner. An arc's tangent length may use a whole end segment but only half of
/// a segment shared with another corner; the arc itself must pass pieceInCSpace.
SmoothedPath roundCorners(const std::vector<Vec2>& polyline, const GridGeometry& geometry,
                          const CellPredicate& traversable, const SmoothingConfig& config = {});

/// The whole chain: cell centres, shortenPath (if configured), roundCorners.
SmoothedPath smoothPath(const std::vector<Cell>& grid_path, const GridGeometry& geometry,
                        const CellPredicate& traversable, const SmoothingConfig& config = {});

class KnowledgeMap;
/// smoothPath in the planner's C-space of 'map' (plannerTraversable), the same path as with
/// that test as the predicate, with the test inlined.
SmoothedPath smoothPath(const std::vector<Cell>& grid_path, const KnowledgeMap& map,
                        bool cross_thin_unknown, const SmoothingConfig& config = {});

}  // namespace exsim
