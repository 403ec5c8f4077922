#include "planning/frontier_search.h"

#include <algorithm>
#include <cmath>

#include "planning/bounded_search_tuning.h"

namespace exsim {

std::string frontierSearchStatusName(FrontierSearchStatus status) {
  switch (status) {
    case FrontierSearchStatus::Found:
      return "found";
    case FrontierSearchStatus::NoReachableFrontier:
      return "no-reachable-frontier";
    case FrontierSearchStatus::StartOutsideMap:
      return "start-outside-map";
    case FrontierSearchStatus::NoTraversableStart:
      return "no-traversable-start";
  }
  return "unknown";
}

bool goalDistanceLowerBounds(const KnowledgeMap& map, const BlockWindow& win,
                             std::vector<std::uint32_t>& out) {
  const int bw = win.width, bh = win.height;
  const std::size_t n = static_cast<std::size_t>(bw) * static_cast<std::size_t>(bh);
  // Octile distance in blocks to the nearest block holding a candidate, by two raster passes
  // of the 3 x 3 chamfer mask (exact within a rectangle: octile paths stay in the bounding
  // box of their ends). Integer weights with a ratio below sqrt 2 keep it a lower bound.
  using namespace bounded_search;
  constexpr std::uint32_t kOrth = kChamferOrthogonal, kDiag = kChamferDiagonal;
  constexpr std::uint32_t kInf = kUnreachedDistance, kFar = kChamferFar;
  out.assign(n, kFar);
  bool any = false;
  for (int by = 0; by < bh; ++by)
    for (int bx = 0; bx < bw; ++bx)
      if (map.passage().candidatesInBlock(win.bx0 + bx, win.by0 + by) > 0) {
        out[static_cast<std::size_t>(by) * bw + bx] = 0;
        any = true;
      }
  if (!any) {
    std::fill(out.begin(), out.end(), kInf);
    return false;
  }
  for (int by = 0; by < bh; ++by) {
    std::uint32_t* row = out.data() + static_cast<std::size_t>(by) * bw;
    const std::uint32_t* up = by > 0 ? row - bw : nullptr;
    for (int bx = 0; bx < bw; ++bx) {
      std::uint32_t v = row[bx];
      if (bx > 0) v = std::min(v, row[bx - 1] + kOrth);
      if (up != nullptr) {
        v = std::min(v, up[bx] + kOrth);
        if (bx > 0) v = std::min(v, up[bx - 1] + kDiag);
        if (bx + 1 < bw) v = std::min(v, up[bx + 1] + kDiag);
      }
      row[bx] = v;
    }
  }
  for (int by = bh - 1; by >= 0; --by) {
    std::uint32_t* row = out.data() + static_cast<std::size_t>(by) * bw;
    const std::uint32_t* down = by + 1 < bh ? row + bw : nullptr;
    for (int bx = bw - 1; bx >= 0; --bx) {
      std::uint32_t v = row[bx];
      if (bx + 1 < bw) v = std::min(v, row[bx + 1] + kOrth);
      if (down != nullptr) {
        v = std::min(v, down[bx] + kOrth);
        if (bx + 1 < bw) v = std::min(v, down[bx + 1] + kDiag);
        if (bx > 0) v = std::min(v, down[bx - 1] + kDiag);
      }
      row[bx] = v;
    }
  }
  // Cells of blocks D apart (octile, in blocks) are at least B (D - sqrt 2) cells apart (one
  // block less along each axis), and a goal is one step from its frontier cell; every step
  // costs at least kStepCostPerCell per cell of octile length. In scaled units, with D in
  // units of kOrth per block, and C = kBoundCostPerCell: B * D * C / kOrth - (B + 1) * sqrt 2 * C,
  // rounded down.
  constexpr std::uint64_t kSide = std::uint64_t{1} << PassageMap::kBlockShift;
  constexpr std::uint64_t kLoss =
      static_cast<std::uint64_t>((kSide + 1) * kSqrt2 * static_cast<double>(kBoundCostPerCell)) + 1;
  for (std::uint32_t& v : out) {
    if (v >= kFar) {  // no candidate in the window reaches it (cannot happen once one exists)
      v = kInf;
      continue;
    }
    const std::uint64_t scaled = std::uint64_t{v} * kSide * kBoundCostPerCell / kOrth;
    v = static_cast<std::uint32_t>(scaled > kLoss ? scaled - kLoss : 0);
  }
  return true;
}

FrontierSearchResult closestFrontier(const KnowledgeMap& map, Cell robot_cell,
                                     DijkstraWorkspace& ws, const FrontierSearchConfig& config,
                                     const FrontierSearchHint* hint,
                                     const std::uint8_t* allowed_goals) {
  using namespace bounded_search;
  const double res = map.geometry().resolution;
  const int radius_cells = startSearchRadiusCells(map, config);
  KnowledgeMapView view(map, config.cross_thin_unknown);
  view.allowed = allowed_goals;
  const GridGeometry& g = map.geometry();
  // No candidate anywhere: the plain search (it finds no goal; its field shows the component).
  if (!config.bounded_search || !g.contains(robot_cell) || map.passage().candidateTotal() == 0)
    return closestGoal(view, robot_cell, radius_cells, res, ws);

  // The search starts from the robot's cell or, outside the C-space, from the traversable
  // cell closestGoal() relocates it to (found the same way here): the window centres there.
  Cell start = robot_cell;
  if (!view.traversable(g.index(robot_cell), robot_cell.x, robot_cell.y)) {
    start = view.nearestTraversable(robot_cell, radius_cells);
    if (start.x < 0) return closestGoal(view, robot_cell, radius_cells, res, ws);
  }
  const int shift = PassageMap::kBlockShift;
  const int sbx = start.x >> shift, sby = start.y >> shift;
  // The blocks within 'r' blocks of the start's (clipped to the map).
  auto windowAround = [&](int r) {
    BlockWindow w;
    w.bx0 = std::max(0, sbx - r);
    w.by0 = std::max(0, sby - r);
    w.width = std::min(map.passage().blocksX() - 1, sbx + r) - w.bx0 + 1;
    w.height = std::min(map.passage().blocksY() - 1, sby + r) - w.by0 + 1;
    return w;
  };
  std::vector<std::uint32_t>& bounds = ws.goalBounds();
  const double side = static_cast<double>(1 << shift);
  // First bound: the previous goal distance less the way moved since (the robot went along
  // its path), but at least a share of it, plus a slack; else a little above the lower bound
  // at the start; each failed attempt raises it. The constants and their reasons:
  // planning/bounded_search_tuning.h.
  double bound_cells = 0.0;
  if (hint != nullptr) {
    const double dx = std::abs(hint->start.x - start.x);
    const double dy = std::abs(hint->start.y - start.y);
    const double moved = std::max(dx, dy) + (kSqrt2 - 1.0) * std::min(dx, dy);
    bound_cells = std::max(hint->distance_cells - moved, kHintMinShare * hint->distance_cells) +
                  kHintSlackCells;
  } else {
    const BlockWindow probe = windowAround(kProbeBlocks);
    // No candidate within the probe: the nearest is beyond it.
    double lower_cells = side * (kProbeBlocks + 1 - kSqrt2) - kSqrt2;
    if (goalDistanceLowerBounds(map, probe, bounds)) {
      const std::uint32_t at_start =
          bounds[static_cast<std::size_t>(sby - probe.by0) * probe.width + (sbx - probe.bx0)];
      if (at_start != kUnreachedDistance) lower_cells = at_start / kStepCostPerCell;
    }
    bound_cells = kLowerBoundFactor * lower_cells + kLowerBoundSlackCells;
  }
  // The window's bounds are copied into an array over the map's blocks, so the search reads
  // a cell's bound with no window test; the copy is undone on every way out.
  struct MapBounds {
    std::vector<std::uint32_t>& all;
    std::size_t stride;
    BlockWindow win{};
    void clear() {
      for (int by = 0; by < win.height; ++by)
        std::fill_n(all.begin() + static_cast<std::ptrdiff_t>(
                                      static_cast<std::size_t>(win.by0 + by) * stride + win.bx0),
                    win.width, kUnreachedDistance);
      win = {};
    }
    void set(const BlockWindow& w, const std::vector<std::uint32_t>& values) {
      clear();
      win = w;
      for (int by = 0; by < win.height; ++by)
        std::copy_n(values.begin() + static_cast<std::ptrdiff_t>(by) * win.width, win.width,
                    all.begin() + static_cast<std::ptrdiff_t>(
                                      static_cast<std::size_t>(win.by0 + by) * stride + win.bx0));
    }
    ~MapBounds() { clear(); }
  } map_bounds{ws.mapBlockBounds(), static_cast<std::size_t>(map.passage().blocksX())};
  const std::size_t n_blocks =
      map_bounds.stride * static_cast<std::size_t>(map.passage().blocksY());
  if (map_bounds.all.size() != n_blocks) map_bounds.all.assign(n_blocks, kUnreachedDistance);
  std::size_t settled = 0;
  for (int attempt = 0; attempt < kMaxAttempts; ++attempt, bound_cells *= kBoundGrowth) {
    // A cell on a shortest path to a goal within the bound has a candidate within the bound
    // of the start (start -> cell -> goal, plus one step to the frontier cell), so the blocks
    // within the bound hold all that matters; elsewhere the window only overestimates the
    // bound where no shortest path runs, and beyond it every cell is beyond the bound anyway.
    const BlockWindow win = windowAround(
        static_cast<int>(std::ceil(std::min(bound_cells / side, kMaxWindowRadiusBlocks))) +
        kWindowMarginBlocks);
    goalDistanceLowerBounds(map, win, bounds);
    map_bounds.set(win, bounds);
    view.goal_bounds = map_bounds.all.data();
    view.bounds_stride = map_bounds.stride;
    view.limit = static_cast<std::uint64_t>(
        std::min(bound_cells * kStepCostPerCell, static_cast<double>(kMaxScaledDistance)));
    FrontierSearchResult r = closestGoal(view, robot_cell, radius_cells, res, ws);
    settled += r.cells_settled;
    // Found, or nothing ruled out (the search was exhaustive), or no start: final.
    if (r.found || r.cells_beyond_bound == 0 || r.status == FrontierSearchStatus::StartOutsideMap ||
        r.status == FrontierSearchStatus::NoTraversableStart) {
      r.cells_settled = settled;
      return r;
    }
    // The next attempt would settle about as many cells as the known free space holds: the
    // plain search costs no more, and ends the ladder (a goal far away, or none reachable at
    // all, as at the end of a run).
    if (kNextAttemptCellsFactor * static_cast<double>(r.cells_settled) >=
        static_cast<double>(map.freeCount()))
      break;
  }
  view.goal_bounds = nullptr;
  FrontierSearchResult r = closestGoal(view, robot_cell, radius_cells, res, ws);
  r.cells_settled += settled;
  return r;
}

namespace {

// A block holding at least one known cell has been swept by some beam: its unknown cells are
// slivers between beams (narrower than the block side, up to ~10 m at 1 degree) or the first
// few centimetres of a shadow beside a beam. Looking only at the cell's own block (not its
// neighbours) lets the planner follow a fan of beams through a doorway seen at an angle; the
// wider 3 x 3 test closed such fans, ending exploration early.
bool ownBlockNotFullyUnknown(const KnowledgeMap& map, int bx, int by) {
  const int b = map.blockSideCells();
  return map.unknownInBlock(bx, by) < b * b;
}

}  // namespace

bool isThinUnknown(const KnowledgeMap& map, std::size_t index) {
  const int b = map.blockSideCells();
  if (b <= 0 || map.unknownSquareSideCells() <= 0 || map.state(index) != CellState::Unknown)
    return false;
  const Cell c = map.geometry().cellAt(index);
  // A valid frontier is a goal, never a cell to walk through.
  return ownBlockNotFullyUnknown(map, c.x / b, c.y / b) && !map.isValidFrontier(index);
}

void describeParameters(FrontierSearchConfig& config, ParameterList& out) {
  out.push_back({"planning.start_search_radius_m", &config.start_search_radius_m,
                 "Search radius for a traversable start when the robot's cell is not traversable; "
                 "0 = 2 x robot "
                 "radius [m]",
                 0.0});
  out.push_back({"planning.goal_region_m", &config.goal_region_m,
                 "The goal's frontier is explored once no valid frontier cell is left within "
                 "this distance of the one it aimed at; 0 = that cell alone [m]",
                 0.0, 100.0});
  out.push_back({"planning.bounded_search", &config.bounded_search,
                 "Skip cells too far from every frontier cell not rejected yet to hold the "
                 "closest goal (same goal distance, fewer cells settled)"});
  out.push_back({"planning.cross_thin_unknown", &config.cross_thin_unknown,
                 "Plan across thin unknown cells (slivers between beams) with no known obstacle "
                 "within the robot "
                 "radius"});
}

}  // namespace exsim

namespace exsim {

namespace {

// The planner's C-space with one goal: the target cell (plus its 8-neighbourhood, which
// gridDijkstra's "a popped cell next to a goal" gives).
struct CellGoalView {
  const KnowledgeMap* map;
  bool cross_thin_unknown;
  std::uint32_t target;
  int width() const { return map->geometry().width; }
  int height() const { return map->geometry().height; }
  bool traversable(std::size_t i, int /*x*/, int /*y*/) const {
    return i != target && plannerTraversable(*map, i, cross_thin_unknown);
  }
  bool goal(std::size_t i) const { return i == target; }
  Cell nearestTraversable(Cell from, int max_radius_cells) const {
    return map->nearestTraversable(from, max_radius_cells);
  }
};

}  // namespace

int startSearchRadiusCells(const KnowledgeMap& map, const FrontierSearchConfig& config) {
  // Twice the robot radius: the robot pushed against a newly seen obstacle is at most one
  // radius from the C-space border, so this finds a start whenever one sensibly exists.
  const double radius_m = config.start_search_radius_m > 0.0 ? config.start_search_radius_m
                                                             : 2.0 * map.config().robot_radius_m;
  return static_cast<int>(std::ceil(radius_m / map.geometry().resolution));
}

FrontierSearchResult pathToCell(const KnowledgeMap& map, Cell robot_cell, Cell target,
                                DijkstraWorkspace& ws, const FrontierSearchConfig& config) {
  const GridGeometry& g = map.geometry();
  const double res = g.resolution;
  const int radius_cells = startSearchRadiusCells(map, config);
  if (!g.contains(target)) {
    FrontierSearchResult r;
    r.robot_cell = r.start = robot_cell;
    return r;
  }
  const CellGoalView view{&map, config.cross_thin_unknown,
                          static_cast<std::uint32_t>(g.index(target))};
  FrontierSearchResult r = closestGoal(view, robot_cell, radius_cells, res, ws);
  // The target itself is not entered (a goal is never traversable in a view); if the robot
  // may stand on it, the path ends there.
  if (r.found && plannerTraversable(map, g.index(target), config.cross_thin_unknown) &&
      !(r.goal == target)) {
    const double step = (std::abs(r.goal.x - target.x) + std::abs(r.goal.y - target.y)) == 2
                            ? 1.4142135623730951
                            : 1.0;
    r.path.push_back(target);
    r.goal = target;
    r.distance_m += step * res;
  }
  return r;
}

}  // namespace exsim
