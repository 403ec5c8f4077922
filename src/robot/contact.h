#pragma once

#include "grid/cell.h"
#include "grid/grid.h"

#include <vector>

namespace exsim {

/// True if the disc of 'radius_m' around 'center' overlaps an occupied cell of the ground
/// truth: exact disc-versus-square test over the cells of the disc's bounding box (a cell
/// overlaps when its closest point is strictly nearer than the radius; touching does not
/// count). Cells outside the grid count as occupied. The sim calls it every tick; a contact
/// stops the robot, is counted and forces a replan (the sim's job, SPEC 6).
bool discOverlapsOccupied(const TruthMap& truth, Vec2 center, double radius_m);

/// Cells x in [lo, hi] of one grid row (lo > hi: none).
struct CellRun {
  int lo = 1, hi = 0;
  bool empty() const { return lo > hi; }
};

/// The cells of grid row 'y' that overlap the disc, by the same exact test as
/// discOverlapsOccupied (one contiguous run per row); not clipped to the grid.
CellRun discRowOverlap(const GridGeometry& geometry, Vec2 center, double radius_m, int y);

/// The cells a disc overlaps, row by row: rows[k] is row row_lo + k (discRowOverlap). Kept by
/// the simulation for the robot's body, so each pose's rows are computed once.
struct DiscCells {
  Vec2 center{};
  double radius_m = 0.0;
  int row_lo = 0;
  std::vector<CellRun> rows;
  /// The run of row 'y' (empty outside the disc).
  CellRun row(int y) const {
    const int k = y - row_lo;
    return k >= 0 && k < static_cast<int>(rows.size()) ? rows[static_cast<std::size_t>(k)]
                                                       : CellRun{};
  }
};

/// Fills 'out' with the cells of the disc (reusing its memory).
void discCells(const GridGeometry& geometry, Vec2 center, double radius_m, DiscCells& out);

/// discCells, the same rows, found from those of 'near' (a disc of the same radius close by,
/// such as the body one tick earlier): each row's ends move from near's by the exact test,
/// a cell at a time, instead of being found from scratch. 'near' must not be 'out'.
void discCellsNear(const GridGeometry& geometry, Vec2 center, double radius_m,
                   const DiscCells& near, DiscCells& out);

/// Calls f(y, run) for each run of cells of 'to' that 'from' does not cover (at most two a
/// row; not clipped to any grid) until f returns true; returns whether it did.
template <class F>
bool anyNewlyCovered(const DiscCells& from, const DiscCells& to, F&& f) {
  for (std::size_t k = 0; k < to.rows.size(); ++k) {
    const CellRun next = to.rows[k];
    if (next.empty()) continue;
    const int y = to.row_lo + static_cast<int>(k);
    const CellRun now = from.row(y);
    CellRun parts[2] = {next, {}};
    if (!now.empty() && now.hi >= next.lo && now.lo <= next.hi) {
      parts[0] = {next.lo, now.lo - 1};
      parts[1] = {now.hi + 1, next.hi};
    }
    for (const CellRun& part : parts)
      if (!part.empty() && f(y, part)) return true;
  }
  return false;
}

/// discOverlapsOccupied for precomputed disc cells.
bool discOverlapsOccupied(const TruthMap& truth, const DiscCells& disc);

/// True if a cell of 'to' that 'from' does not cover is occupied in the truth (or outside the
/// grid): for a body moving from a pose known to touch nothing, the same answer as
/// discOverlapsOccupied(truth, to) from the few newly covered cells of each row.
bool discNewlyOverlapsOccupied(const TruthMap& truth, const DiscCells& from, const DiscCells& to);

}  // namespace exsim
