#pragma once

#include <cstdint>
#include <limits>
#include <optional>
#include <random>
#include <vector>

#include "grid/cell.h"
#include "mapping/knowledge_map.h"
#include "planning/frontier_search.h"

namespace exsim {

/// Where a strategy wants to go. The simulation plans to it with the run's planner (same
/// C-space, path extraction and smoothing as the paper's search) and follows the path.
struct Goal {
  /// The target: a traversable cell to stand on, or a frontier cell to stand next to. The
  /// plan ends on the first cell reached (by the C-space Dijkstra) that is the target or one
  /// of its 8-neighbours.
  Cell cell;
  /// The frontier cell this goal looks into, if any: crs and cr watch it (goal_explored) and
  /// the run blacklists around it when the goal is abandoned. Defaults to 'cell'.
  std::optional<Cell> frontier;
};

/// An 8-connected group of valid frontier cells that a selector may pick (inside the
/// exploration area, not blacklisted).
struct FrontierRegionInfo {
  /// Index in GoalContext::frontierRegions(), stable within one decision.
  int id = 0;
  /// Flat cell indices, ascending.
  std::vector<std::uint32_t> cells;
  /// Mean of the cells' centres. [Units: m]
  Vec2 centroid;
  /// The region's cell nearest to the robot in straight-line distance (ties: smallest index).
  Cell nearest_cell;
  std::size_t size() const { return cells.size(); }
};

/// What a goal selector may ask about the decision at hand. Everything is computed on demand
/// and cached for the decision: a selector that asks for no region, distance or gain pays
/// for none.
class GoalContext {
 public:
  virtual ~GoalContext() = default;
  /// The robot's knowledge map (read only).
  virtual const KnowledgeMap& knowledge() const = 0;
  virtual Pose2 pose() const = 0;
  /// Simulated time. [Units: s]
  virtual double timeS() const = 0;
  /// The cell holding the robot.
  virtual Cell robotCell() const = 0;
  /// The valid frontier regions a selector may pick, ordered by their smallest cell index.
  virtual const std::vector<FrontierRegionInfo>& frontierRegions() = 0;
  /// Shortest-path distance from the robot over the planner's C-space, with exactly BFFPQ's
  /// step costs; for a cell the robot cannot stand on (a frontier cell), the distance to its
  /// nearest traversable 8-neighbour plus that step. +infinity if unreachable, or farther
  /// than 'within_m' (a selector that knows how far a candidate may be and still win says
  /// so, and the search stops there). One resumable Dijkstra per decision serves every
  /// query. [Units: m]
  virtual double pathDistance(Cell cell,
                              double within_m = std::numeric_limits<double>::infinity()) = 0;
  /// Straight-line distance from the robot's position to the cell's centre. [Units: m]
  virtual double euclideanDistance(Cell cell) const = 0;
  /// Unknown area a 360 degree scan from the cell would see on the current knowledge map
  /// within the scanner's range (planning/information_gain.h). Cached per cell. [Units: m^2]
  virtual double informationGain(Cell cell) = 0;
  /// The paper's BFFPQ: the closest valid frontier that may be picked, by the run's own search
  /// (bounded, hinted by the previous plan). Run at most once per decision.
  virtual const FrontierSearchResult& closestFrontier() = 0;
  /// True if 'cell' may be a goal: inside the exploration area and not blacklisted.
  virtual bool allowed(Cell cell) const = 0;
  /// The run's random generator (seeded from the strategy's seed parameter and the start).
  virtual std::mt19937_64& rng() = 0;
};

/// A uniform draw in [0, n) from 'rng' (n > 0) by rejection, the same on every standard
/// library (std::uniform_int_distribution is not), so seeded runs repeat everywhere.
inline std::size_t uniformBelow(std::mt19937_64& rng, std::size_t n) {
  const std::uint64_t limit = ~std::uint64_t{0} - (~std::uint64_t{0} % n);
  std::uint64_t x;
  do {
    x = rng();
  } while (x >= limit);
  return static_cast<std::size_t>(x % n);
}

/// Where to go: picks the next goal. One instance per run; it may keep state across decisions.
class GoalSelector {
 public:
  virtual ~GoalSelector() = default;
  /// The next goal, or nothing if no goal is left that this selector would pick (the run then
  /// makes its final scan and ends complete).
  virtual std::optional<Goal> choose(GoalContext& context) = 0;
};

}  // namespace exsim
