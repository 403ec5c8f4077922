#pragma once

#include "grid/cell.h"
#include "grid/parameter.h"
#include "mapping/knowledge_map.h"
#include "robot/contact.h"

namespace exsim {

// The motion guard: a safety layer between the controller and the wheels (like a collision
// monitor on a real robot). One beam at a time leaves the space around a moving robot
// unseen for up to a revolution, so a body allowed into unknown space meets obstacles the
// scanner had no chance to see. The guard holds the robot whenever a motion would make its
// body cover a cell that is known occupied, or unknown and not a sliver, until the scanner
// has looked there. Only the cells the body newly covers count, so a robot whose body
// already overlaps unknown space (at the start, after a turn) can still move out of it.
//
// A sliver is an unknown cell with known free cells close on both sides along x or y, the
// gap between two neighbouring beams, that touches no known occupied cell (such a cell is
// more likely an obstacle's unseen surface). Free cells only diagonally on both sides do not
// count: that is how an obstacle's corner looks between two grazing beams.
// Only an obstacle feature as thin as the gap fits in it. With 1 degree beams at 1 cm, gaps
// are 1 cell wide 0.6 m from where a beam left and 2 cells at 1.1 m.

/// Settings of the motion guard ("guard.*").
struct MotionGuardConfig {
  /// Hold the robot rather than let its body enter unseen space.
  bool enabled = true;
  /// Widest gap between beams that counts as seen: an unknown cell is a sliver if known free
  /// cells lie within this distance, in whole cells, on both sides (so none when a cell is
  /// wider: at 5 cm a one-cell gap can hide a pole). Wider tolerances let obstacle corners
  /// poking into wider gaps touch the body (at 1 cm, 3 cm already does in cluttered rooms).
  /// [Limit: 0..0.2] [Units: m]
  double max_gap_m = 0.02;
  /// A hold on unknown space that lasts this long is released (the scanner cannot see the
  /// cells, e.g. behind a narrow field of view); 0 = 1.25 scanner revolutions. [Limit: >= 0]
  /// [Units: s]
  double release_after_s = 0.0;
};

/// The sliver tolerance of 'config' in whole cells at 'resolution_m' (see max_gap_m).
int sliverCells(const MotionGuardConfig& config, double resolution_m);

/// Adds "guard.*" parameters for 'config' to 'out'.
void describeParameters(MotionGuardConfig& config, ParameterList& out);

/// What a motion would run into.
enum class GuardVerdict {
  /// The body newly covers only known free cells and slivers.
  Clear,
  /// It would newly cover an unknown cell that is not a sliver.
  Unknown,
  /// It would newly cover a known occupied cell or leave the grid.
  Obstacle,
};

/// "clear", "unknown", "obstacle".
const char* guardVerdictName(GuardVerdict verdict);

/// True if the unknown cell (x, y) is a sliver: no known occupied 8-neighbour, and along x or
/// along y a known free cell within 'sliver_cells' on both sides.
bool isSliver(const KnowledgeMap& map, int x, int y, int sliver_cells);

/// The guard's test for moving the body (a disc of 'radius_m', cells overlapping it by the
/// contact test's rule) from 'from' to 'to': the worst cell among those that overlap the disc
/// at 'to' but not at 'from'. Obstacle beats Unknown.
GuardVerdict checkMotion(const KnowledgeMap& map, Vec2 from, Vec2 to, double radius_m,
                         int sliver_cells);
/// The same test on precomputed body cells (robot/contact.h), of equal radius.
GuardVerdict checkMotion(const KnowledgeMap& map, const DiscCells& from, const DiscCells& to,
                         int sliver_cells);

/// A run of cells of row y.
struct RowRun {
  int y = 0;
  CellRun run;
};
/// The cells that 'to' covers and 'from' does not (anyNewlyCovered), listed row by row: kept
/// by the simulation while the robot is held, when the same motion is tested every tick.
void newlyCoveredRuns(const DiscCells& from, const DiscCells& to, std::vector<RowRun>& out);
/// checkMotion's verdict for the cells listed by newlyCoveredRuns (the same verdict).
GuardVerdict checkCovered(const KnowledgeMap& map, const std::vector<RowRun>& runs,
                          int sliver_cells);

}  // namespace exsim
