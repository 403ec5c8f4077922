#pragma once

#include <bit>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include "grid/cell.h"
#include "grid/parameter.h"
#include "mapping/knowledge_map.h"
#include "planning/dijkstra_workspace.h"
#include "planning/grid_dijkstra.h"

namespace exsim {

// BFFPQ (paper section 3, Fig. 2): the closest frontier by Dijkstra over the C-space.
//
// Goal definition: the goal is the first cell popped by the Dijkstra from the start cell that
// is traversable (all popped cells are) and has an 8-neighbour that is a *valid* frontier cell
// (KnowledgeMap::isValidFrontier). A frontier cell is unknown, so the robot can never stand
// on it; the goal is where the robot stands to look into it. That frontier cell is reported
// too (the goal's first such neighbour in kGridDirections order). If the start cell
// itself borders a valid frontier, the goal is the start (distance 0).
//
// C-space crossing thin unknown cells: a thin-beam scanner (1 degree at 1 cm) leaves unknown
// sliver lines between neighbouring beams beyond ~0.6 m. Known-free-only C-space (SPEC 4 read
// literally) is then cut into radial strips that an 8-connected search without corner cutting
// cannot leave, so frontiers a few metres away are unreachable after a stationary scan. By
// default the planner also crosses *thin* unknown cells: unknown, no known occupied cell
// within the robot radius, not a valid frontier, and in a block of the valid-frontier rule
// that some beam has swept (not fully unknown). The planner never enters a fully unknown
// block; unknown cells of swept blocks (slivers, the edge of a shadow) it may cross. The path
// of such a plan can contain unknown cells: check it with plannerTraversable, not with
// KnowledgeMap::isTraversable.

/// Options of the closest-frontier search.
struct FrontierSearchConfig {
  /// How far to look for a traversable start cell when the robot's own cell is not
  /// traversable; 0 = twice the robot radius. [Limit: >= 0] [Units: m]
  double start_search_radius_m = 0.0;
  /// Also plan across thin unknown cells (slivers between beams, see above); false = known
  /// free C-space only.
  bool cross_thin_unknown = true;
  /// A goal's frontier counts as explored (the replan trigger of crs and cr) once no valid
  /// frontier cell is left within this distance of the frontier cell it aimed at: at 1 cm a
  /// frontier is a region of cells, and the one next to the goal is often explored while its
  /// neighbours are not. 0 = that single cell. [Limit: >= 0] [Units: m]
  double goal_region_m = 0.35;
  /// Bounded search: skip cells whose distance plus a lower bound of their distance to any
  /// frontier cell the rule has not rejected exceeds a bound, raised until a goal is found
  /// (then the plain search). The goal distance is the same as without it (ties may pick
  /// another goal); the search settles far fewer cells. false = the paper's search as is.
  /// Its tuning: planning/bounded_search_tuning.h.
  bool bounded_search = true;
};

/// How far, in cells, a search looks for a traversable start when the robot's own cell is not
/// (config.start_search_radius_m, or twice the robot radius when that is 0).
int startSearchRadiusCells(const KnowledgeMap& map, const FrontierSearchConfig& config);

/// Where the previous search from nearby ended: its start and goal distance bound the next
/// search's first attempt.
struct FrontierSearchHint {
  Cell start;
  /// Goal distance of that search. [Units: cells]
  double distance_cells = 0.0;
};

/// Why a search ended.
enum class FrontierSearchStatus {
  /// A goal was found.
  Found,
  /// The reachable C-space holds no cell next to a valid frontier.
  NoReachableFrontier,
  /// The robot's cell lies outside the grid.
  StartOutsideMap,
  /// Neither the robot's cell nor any cell within the start search radius is traversable.
  NoTraversableStart,
};

/// The name of a status ("found", "no-reachable-frontier", ...).
std::string frontierSearchStatusName(FrontierSearchStatus status);

/// The result of one closest-frontier search; the distance field stays in the workspace.
struct FrontierSearchResult {
  /// True if a goal was found.
  bool found = false;
  FrontierSearchStatus status = FrontierSearchStatus::NoReachableFrontier;
  /// The cell holding the robot.
  Cell robot_cell;
  /// The cell the search started from (robot_cell unless relocated).
  Cell start;
  /// True if robot_cell was not traversable and the nearest traversable cell was used.
  bool start_relocated = false;
  /// The goal: a traversable cell with a valid frontier 8-neighbour.
  Cell goal;
  /// The valid frontier cell next to 'goal' that made it a goal.
  Cell frontier;
  /// Grid path from 'start' to 'goal', both included (the backward search of the paper).
  std::vector<Cell> path;
  /// Shortest-path distance start -> goal. [Units: m]
  double distance_m = 0.0;
  /// Cells popped with their final distance (red in the paper's Fig. 2).
  std::size_t cells_settled = 0;
  /// Cells still queued when the search stopped (yellow in Fig. 2).
  std::size_t cells_queued = 0;
  /// True if some distance exceeded the integer range (about 1.8 million cells) and was cut.
  bool distance_overflow = false;
  /// Cells a bounded search ruled out in its last attempt (see bounded_search).
  std::size_t cells_beyond_bound = 0;
};

/// The search on any view (see grid_dijkstra.h) with a nearestTraversable(Cell, int) method:
/// relocates the start if needed, runs gridDijkstra(), extracts the path.
template <class View>
FrontierSearchResult closestGoal(const View& view, Cell robot_cell, int start_search_radius_cells,
                                 double resolution_m, DijkstraWorkspace& ws) {
  FrontierSearchResult r;
  r.robot_cell = robot_cell;
  r.start = robot_cell;
  if (robot_cell.x < 0 || robot_cell.y < 0 || robot_cell.x >= view.width() ||
      robot_cell.y >= view.height()) {
    r.status = FrontierSearchStatus::StartOutsideMap;
    return r;
  }
  auto index = [&](Cell c) {
    return static_cast<std::uint32_t>(static_cast<std::size_t>(c.y) *
                                          static_cast<std::size_t>(view.width()) +
                                      static_cast<std::size_t>(c.x));
  };
  if (!view.traversable(index(robot_cell), robot_cell.x, robot_cell.y)) {
    const Cell near = view.nearestTraversable(robot_cell, start_search_radius_cells);
    if (near.x < 0) {
      r.status = FrontierSearchStatus::NoTraversableStart;
      return r;
    }
    r.start = near;
    r.start_relocated = true;
  }
  const GridSearchOutcome o = gridDijkstra(view, index(r.start), ws);
  r.cells_settled = o.settled;
  r.cells_queued = o.queued;
  r.distance_overflow = o.distance_overflow;
  r.cells_beyond_bound = o.beyond_bound;
  if (!o.found) {
    r.status = FrontierSearchStatus::NoReachableFrontier;
    return r;
  }
  const auto w = static_cast<std::uint32_t>(view.width());
  r.found = true;
  r.status = FrontierSearchStatus::Found;
  r.goal = {static_cast<int>(o.goal % w), static_cast<int>(o.goal / w)};
  r.frontier = {static_cast<int>(o.frontier % w), static_cast<int>(o.frontier / w)};
  r.distance_m = o.scaled_distance / kStepCostPerCell * resolution_m;
  r.path = extractGridPath(view, ws, o.goal);
  return r;
}

/// True if 'index' is an unknown cell that is not a valid frontier and whose own block
/// (KnowledgeMap::blockSideCells) is not fully unknown, i.e. was swept by some beam: a sliver
/// between beams or the first few centimetres of a shadow. Always false when the
/// unknown-square rule is off.
bool isThinUnknown(const KnowledgeMap& map, std::size_t index);

/// The planner's C-space: KnowledgeMap::isTraversable, or, if cross_thin_unknown, a thin
/// unknown cell with no known occupied cell within the robot radius. Reads the map's
/// passage() byte; a valid-frontier check only for thin candidates on the frontier.
inline bool plannerTraversable(const KnowledgeMap& map, std::size_t index,
                               bool cross_thin_unknown) {
  const std::uint8_t p = map.passage()[index];
  const std::uint8_t kind = PassageMap::kind(p);
  if (kind == PassageMap::kTraversable) return true;
  if (kind != PassageMap::kThinCandidate || !cross_thin_unknown) return false;
  if (p & PassageMap::kCrossable) return true;
  // A thin candidate that is not crossable is a frontier cell the rule must be asked about:
  // a valid frontier is a goal, never a cell to walk through.
  return !map.isValidFrontier(index);
}

/// A window of candidate blocks (KnowledgeMap::candidatesInBlock): [bx0, bx0 + width) x
/// [by0, by0 + height).
struct BlockWindow {
  int bx0 = 0, by0 = 0, width = 0, height = 0;
};

/// Search view over a KnowledgeMap: traversable = plannerTraversable, goal = valid frontier.
struct KnowledgeMapView {
  KnowledgeMapView(const KnowledgeMap& m, bool cross)
      : map(&m), cross_thin_unknown(cross), passage(m.passage().data()) {}
  const KnowledgeMap* map;
  bool cross_thin_unknown;
  /// map->passage().data(), read directly by the fast paths below.
  const std::uint8_t* passage;
  int width() const { return map->geometry().width; }
  int height() const { return map->geometry().height; }
  bool traversable(std::size_t i, int /*x*/, int /*y*/) const {
    return plannerTraversable(*map, i, cross_thin_unknown);
  }
  /// Optional bound (see FrontierSearchConfig::bounded_search): per candidate block of the
  /// whole map (row stride 'bounds_stride'), a lower bound of the scaled distance from any of
  /// its cells to a goal, kUnreachedDistance where none is known (every cell there is beyond
  /// the bound); cells with distance + bound > limit are not expanded. limit <=
  /// kMaxScaledDistance, so that kUnreachedDistance is beyond it at any distance.
  const std::uint32_t* goal_bounds = nullptr;
  std::size_t bounds_stride = 0;
  std::uint64_t limit = 0;
  /// Optional, one byte per cell: a valid frontier cell is a goal only where this is nonzero
  /// (an exploration area, blacklisted goals). Null: every valid frontier cell is a goal.
  const std::uint8_t* allowed = nullptr;
  bool beyondBound(int x, int y, std::uint64_t d) const {
    if (goal_bounds == nullptr) return false;
    const std::size_t b = static_cast<std::size_t>(y >> PassageMap::kBlockShift) * bounds_stride +
                          static_cast<std::size_t>(x >> PassageMap::kBlockShift);
    return d + goal_bounds[b] > limit;
  }
  bool goal(std::size_t i) const {
    const std::uint8_t p = map->passage()[i];
    return PassageMap::isCandidate(p) && (allowed == nullptr || allowed[i] != 0) &&
           map->isValidFrontier(i);
  }
  Cell nearestTraversable(Cell from, int max_radius_cells) const {
    return map->nearestTraversable(from, max_radius_cells);
  }
  /// The fastest path of gridDijkstra, for a cell 'c' whose 8 neighbours lie in the grid (of
  /// width 'w'): true if all 8 are crossable (then none is a goal), read as three words.
  /// Planning across thin unknown only (else false: neighbourMasks decides).
  bool openAround(std::uint32_t c, std::ptrdiff_t w) const {
    if (!cross_thin_unknown) return false;
    // Bytes c-w-1..c-w+2, c-1..c+2 and c+w-2..c+w+1: all inside the grid for such a cell
    // (the last row's load ends at c+w+1, not c+w+2, which may lie past the grid).
    const std::uint8_t* p = passage + c;
    std::uint32_t up, mid, down;
    std::memcpy(&up, p - w - 1, 4);
    std::memcpy(&mid, p - 1, 4);
    std::memcpy(&down, p + w - 2, 4);
    constexpr std::uint32_t X = PassageMap::kCrossable;
    if constexpr (std::endian::native == std::endian::little) {
      const std::uint32_t all = up & (down >> 8) & (mid | X << 8);
      return (all & (X | X << 8 | X << 16)) == (X | X << 8 | X << 16);
    } else {
      const std::uint32_t all = up & (down << 8) & (mid | X << 16);
      return (all & (X << 24 | X << 16 | X << 8)) == (X << 24 | X << 16 | X << 8);
    }
  }
  /// The fast path of gridDijkstra for a cell 'c' whose 8 neighbours c + offset[k] all lie in
  /// the grid: bit k of 'traversable' and of 'goal' as traversable() and goal() would say.
  /// One byte per neighbour; the valid-frontier rule runs only for frontier cells it has not
  /// rejected yet.
  void neighbourMasks(std::uint32_t c, const std::ptrdiff_t* offset, unsigned& traversable,
                      unsigned& goal) const {
    // By the low passage bits: whether the rule must be asked. Traversable across thin
    // unknown is the crossable bit; on known free space only, kind bits 01.
    static constexpr auto kAsk = [] {
      struct Table {
        std::uint8_t ask[16];
      } t{};
      for (unsigned p = 0; p < 16; ++p) t.ask[p] = PassageMap::isCandidate(p) ? 1 : 0;
      return t;
    }();
    unsigned p[8];
    unsigned all = 0xFFu, any = 0;
    for (int k = 0; k < 8; ++k) {
      p[k] = passage[static_cast<std::size_t>(c + offset[k])];
      all &= p[k];
      any |= p[k];
    }
    // Open space, the common case: every neighbour traversable (kind bits 01; across thin
    // unknown: crossable, which slivers between beams are too). Such cells are never goals.
    const bool open = cross_thin_unknown
                          ? (all & PassageMap::kCrossable) != 0
                          : (all & PassageMap::kTraversable) && !(any & PassageMap::kThinCandidate);
    if (open) {
      traversable = 0xFFu;
      goal = 0;
      return;
    }
    unsigned t = 0, ask = 0;
    for (int k = 0; k < 8; ++k) {
      const bool trav = cross_thin_unknown ? (p[k] & PassageMap::kCrossable) != 0
                                           : PassageMap::kind(static_cast<std::uint8_t>(p[k])) ==
                                                 PassageMap::kTraversable;
      t |= static_cast<unsigned>(trav) << k;
      ask |= static_cast<unsigned>(kAsk.ask[p[k] & 15u]) << k;
    }
    unsigned g = 0;
    while (ask) {
      const int k = __builtin_ctz(ask);
      ask &= ask - 1;
      const auto n = static_cast<std::size_t>(c + offset[k]);
      if (map->isValidFrontier(n)) {
        // A valid frontier cell is never crossed; outside the allowed cells it is no goal.
        if (allowed == nullptr || allowed[n] != 0) g |= 1u << k;
      } else if (cross_thin_unknown &&
                 PassageMap::kind(map->passage()[n]) == PassageMap::kThinCandidate) {
        t |= 1u << k;  // a thin candidate that is no valid frontier: thin unknown
      }
    }
    traversable = t;
    goal = g;
  }
};

/// BFFPQ: the closest valid frontier from the robot at 'robot_cell' over the map's C-space.
/// With config.bounded_search, the first attempt's bound comes from 'hint' (the previous
/// search, if given) or from the lower bound at the start; cells_settled counts all attempts.
/// 'allowed_goals' (one byte per cell, may be null) restricts the goals as
/// KnowledgeMapView::allowed does.
FrontierSearchResult closestFrontier(const KnowledgeMap& map, Cell robot_cell,
                                     DijkstraWorkspace& ws, const FrontierSearchConfig& config = {},
                                     const FrontierSearchHint* hint = nullptr,
                                     const std::uint8_t* allowed_goals = nullptr);

/// The shortest path over the map's C-space from the robot to 'target' or one of its
/// 8-neighbours (the first such cell the Dijkstra pops), as a FrontierSearchResult: goal =
/// that cell, frontier = 'target'. NoReachableFrontier if none is reachable.
FrontierSearchResult pathToCell(const KnowledgeMap& map, Cell robot_cell, Cell target,
                                DijkstraWorkspace& ws, const FrontierSearchConfig& config = {});

/// Fills 'out' (row-major over 'window', which must lie in the map's candidate blocks) with a
/// lower bound of the scaled distance (kStepCostPerCell per cell) from any cell of each block
/// to any goal next to a candidate frontier cell of the window (one the valid-frontier rule
/// has not rejected); kUnreachedDistance where the window holds none. For a cell whose
/// nearest candidate lies in the window, it bounds the distance to every goal. Returns
/// whether the window holds a candidate.
bool goalDistanceLowerBounds(const KnowledgeMap& map, const BlockWindow& window,
                             std::vector<std::uint32_t>& out);

/// Adds "planning.*" parameters for 'config' to 'out'.
void describeParameters(FrontierSearchConfig& config, ParameterList& out);

}  // namespace exsim
