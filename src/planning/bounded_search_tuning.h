#pragma once

#include <cstdint>

#include "planning/dijkstra_workspace.h"

namespace exsim {

/// The tuning of closestFrontier()'s bounded search (FrontierSearchConfig::bounded_search), in
/// one place: the bound ladder and the goal-distance lower bounds it prunes with. None of it
/// changes a goal distance, only how many cells a search settles (any bound is safe: a failed
/// attempt raises it, and the ladder ends with the plain search).
namespace bounded_search {

/// sqrt(2), the length of a diagonal step in cells, as the nearest double.
inline constexpr double kSqrt2 = 1.4142135623730951;

// The first bound, from a hint (the previous search's start and goal distance).
/// Added to the hinted distance: a replan's goal is usually near the last one. [Units: cells]
inline constexpr double kHintSlackCells = 8.0;
/// The hinted distance, less the way moved since, counts at least this share of itself: the
/// robot may have backed off or been turned away.
inline constexpr double kHintMinShare = 0.5;

// The first bound without a hint, from the lower bound at the start.
/// Radius of the window whose lower bound at the start seeds the first bound (about 5 m at
/// 1 cm). [Units: blocks]
inline constexpr int kProbeBlocks = 32;
/// Factor on the lower bound at the start: a goal is rarely straight ahead.
inline constexpr double kLowerBoundFactor = 1.25;
/// Added to the scaled lower bound, which may be near zero (a candidate in the start's own
/// block). [Units: cells]
inline constexpr double kLowerBoundSlackCells = 32.0;

// The ladder.
/// Each failed attempt raises the bound by this factor: a failed attempt costs a fraction of
/// the next one, and a far goal is found with a bound of at most this times its distance.
inline constexpr double kBoundGrowth = 1.5;
/// Attempts before the plain search: enough for the bound to outgrow any map (1.5^24 > 16,000),
/// so the plain search after them is a safety net only.
inline constexpr int kMaxAttempts = 24;
/// The cells the next attempt settles, relative to this one's: the settled area grows with the
/// square of the bound. Once that reaches the known free space the plain search costs no more.
inline constexpr double kNextAttemptCellsFactor = kBoundGrowth * kBoundGrowth;
static_assert(kNextAttemptCellsFactor == 2.25);
/// Blocks added to the bound's radius for an attempt's window: the start's place inside its
/// block and the goal's step to its frontier cell, with room to spare. [Units: blocks]
inline constexpr int kWindowMarginBlocks = 2;
/// Cap on the bound's radius in blocks before it is converted to int. [Units: blocks]
inline constexpr double kMaxWindowRadiusBlocks = 1e8;

// The lower bounds (goalDistanceLowerBounds): an octile chamfer over blocks, scaled to cells.
/// floor(sqrt(n)) at compile time.
constexpr std::uint32_t floorSqrt(std::uint64_t n) {
  std::uint64_t r = 0;
  while ((r + 1) * (r + 1) <= n) ++r;
  return static_cast<std::uint32_t>(r);
}
/// Chamfer weight of an orthogonal block step: the step cost of one cell.
inline constexpr std::uint32_t kChamferOrthogonal = kOrthogonalStepCost;
/// Chamfer weight of a diagonal block step: the largest integer below sqrt(2) times the
/// orthogonal weight (2 O^2 is no square), so the chamfer never exceeds the octile distance.
/// kDiagonalStepCost lies just above sqrt(2) O, hence one less.
inline constexpr std::uint32_t kChamferDiagonal =
    floorSqrt(2 * std::uint64_t{kChamferOrthogonal} * kChamferOrthogonal);
static_assert(kChamferDiagonal == 3362 && kChamferDiagonal == kDiagonalStepCost - 1);
static_assert(std::uint64_t{kChamferDiagonal} * kChamferDiagonal <
              2 * std::uint64_t{kChamferOrthogonal} * kChamferOrthogonal);
static_assert(std::uint64_t{kDiagonalStepCost} * kDiagonalStepCost >
              2 * std::uint64_t{kOrthogonalStepCost} * kOrthogonalStepCost);
/// Scaled cost per cell of octile length that the bound assumes: one unit below what every
/// step costs (kOrthogonalStepCost per cell, a diagonal more than sqrt(2) times that), a
/// margin that keeps the bound below the true cost through the rounding of its sqrt(2) terms.
inline constexpr std::uint32_t kBoundCostPerCell = kOrthogonalStepCost - 1;
static_assert(kBoundCostPerCell == 2377);
/// "No candidate yet" inside the chamfer passes: above any real value (those stay below 2^30
/// for windows under 300,000 blocks across) and far below overflow, so a relaxation is a min.
inline constexpr std::uint32_t kChamferFar = std::uint32_t{1} << 30;

}  // namespace bounded_search

}  // namespace exsim
