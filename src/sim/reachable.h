#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "grid/bit_mask.h"
#include "grid/grid.h"

namespace exsim {

/// What a robot could ever see from where it can go (SPEC 8, issue 17 §1).
///
/// R, the reachable C-space component: the cells with no occupied cell centre within the
/// C-space radius (the knowledge map's traversable rule, applied to the truth), 8-connected
/// without corner cutting, that hold the start. The reachable observable set: every free cell
/// the Bresenham line from some cell of R reaches before any occupied cell, within the range
/// (centre distance). The computation (docs/reference_tour.md) is sound: every cell it marks
/// has a checked line of sight from its witness; it may miss a cell seen only at a grazing
/// angle through an opening (tested against brute force, tests/sim/reachable_test.cpp).
struct ReachableObservable {
  static constexpr std::uint32_t kNone = 0xFFFFFFFFu;
  double cspace_radius_m = 0.0;
  double max_range_m = 0.0;
  /// The cells of R.
  BitMask reachable;
  /// The reachable observable cells (R is part of it).
  BitMask observable;
  /// Per observable cell, a cell of R that sees it (itself on R); kNone elsewhere. Empty
  /// when computed without witnesses (runs need none: 4 bytes a cell).
  std::vector<std::uint32_t> witness;
  std::size_t reachable_cells = 0;
  std::size_t observable_cells = 0;
  double observable_area_m2 = 0.0;
  /// True if 'index' is a cell of R.
  bool isReachable(std::size_t index) const { return reachable[index]; }
};

/// Below this share of the start's free component the reachable observable area is "much
/// smaller" (exsim run notes it on stderr, the report per map).
inline constexpr double kSmallReachableShare = 0.8;

/// True if the Bresenham line from 'from' to 'to' meets no occupied cell (both ends included)
/// and the centres are at most 'range_cells' apart.
bool lineOfSight(const TruthMap& truth, Cell from, Cell to, double range_cells);

/// The reachable component of 'start' and what it sees (above). Empty (no cell) when no cell
/// within twice the radius of the start is in C-space. 'clearance' (World::clearance of
/// 'truth', optional) lets most lines of sight go unwalked; 'keep_witness' false leaves
/// 'witness' empty (the rest is the same).
ReachableObservable computeReachableObservable(const TruthMap& truth, Cell start,
                                               double cspace_radius_m, double max_range_m,
                                               const Grid<std::uint8_t>* clearance = nullptr,
                                               bool keep_witness = true);

/// The same by brute force (every cell of R against every free cell in range): for tests on
/// small maps only.
ReachableObservable bruteForceReachableObservable(const TruthMap& truth, Cell start,
                                                  double cspace_radius_m, double max_range_m);

/// R alone (1 per cell), as computeReachableObservable defines it.
std::vector<std::uint8_t> reachableComponent(const TruthMap& truth, Cell start,
                                             double cspace_radius_m);

}  // namespace exsim
