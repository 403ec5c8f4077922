#include "sim/motion_guard.h"

#include <algorithm>
#include <cmath>

#include "robot/contact.h"

namespace exsim {

void describeParameters(MotionGuardConfig& config, ParameterList& out) {
  out.push_back({"guard.enabled", &config.enabled,
                 "Hold the robot rather than let its body enter space the scanner has not seen"});
  out.push_back({"guard.max_gap_m", &config.max_gap_m,
                 "Widest gap between beams the body may cover, in whole cells; 0 = none [m]", 0.0,
                 0.2});
  out.push_back({"guard.release_after_s", &config.release_after_s,
                 "Release a hold on unknown space after this long; 0 = 1.25 scanner revolutions "
                 "[s]",
                 0.0, 1e4});
}

int sliverCells(const MotionGuardConfig& config, double resolution_m) {
  if (!(config.max_gap_m > 0.0)) return 0;
  return static_cast<int>(std::floor(config.max_gap_m / resolution_m + 1e-9));
}

const char* guardVerdictName(GuardVerdict verdict) {
  switch (verdict) {
    case GuardVerdict::Clear:
      return "clear";
    case GuardVerdict::Unknown:
      return "unknown";
    case GuardVerdict::Obstacle:
      return "obstacle";
  }
  return "unknown";
}

bool isSliver(const KnowledgeMap& map, int x, int y, int sliver_cells) {
  const GridGeometry& g = map.geometry();
  auto freeAt = [&](int cx, int cy) {
    return cx >= 0 && cy >= 0 && cx < g.width && cy < g.height &&
           map.state(g.index({cx, cy})) == CellState::Free;
  };
  // An unknown cell touching a known obstacle is more likely the obstacle's unseen surface
  // (a wall seen at a grazing angle) than a gap between beams.
  for (int dy = -1; dy <= 1; ++dy) {
    for (int dx = -1; dx <= 1; ++dx) {
      const int cx = x + dx, cy = y + dy;
      if (cx >= 0 && cy >= 0 && cx < g.width && cy < g.height &&
          map.state(g.index({cx, cy})) == CellState::Occupied)
        return false;
    }
  }
  static constexpr int kAxes[2][2] = {{1, 0}, {0, 1}};
  for (const auto& a : kAxes) {
    bool plus = false, minus = false;
    for (int k = 1; k <= sliver_cells && !(plus && minus); ++k) {
      plus = plus || freeAt(x + k * a[0], y + k * a[1]);
      minus = minus || freeAt(x - k * a[0], y - k * a[1]);
    }
    if (plus && minus) return true;
  }
  return false;
}

GuardVerdict checkMotion(const KnowledgeMap& map, Vec2 from, Vec2 to, double radius_m,
                         int sliver_cells) {
  DiscCells a, b;
  discCells(map.geometry(), from, radius_m, a);
  discCells(map.geometry(), to, radius_m, b);
  return checkMotion(map, a, b, sliver_cells);
}

namespace {

// The verdict for newly covered cells fed run by run: Obstacle at the first occupied cell
// (or one outside the grid), else Unknown once a non-sliver unknown cell was seen.
class CoveredCellsCheck {
 public:
  CoveredCellsCheck(const KnowledgeMap& map, int sliver_cells)
      : map_(map), g_(map.geometry()), states_(map.states().data().data()), sliver_(sliver_cells) {}
  // Checks the cells of row y in 'cells'; false once an obstacle is found.
  bool run(int y, CellRun cells) {
    if (y < 0 || y >= g_.height || cells.lo < 0 || cells.hi >= g_.width) return false;
    const CellState* row =
        states_ + static_cast<std::size_t>(y) * static_cast<std::size_t>(g_.width);
    for (int x = cells.lo; x <= cells.hi; ++x) {
      const CellState s = row[x];
      if (s == CellState::Free) continue;  // the common case
      if (s == CellState::Occupied) return false;
      if (s == CellState::Unknown && verdict_ == GuardVerdict::Clear &&
          !isSliver(map_, x, y, sliver_))
        verdict_ = GuardVerdict::Unknown;
    }
    return true;
  }
  GuardVerdict verdict() const { return verdict_; }

 private:
  const KnowledgeMap& map_;
  const GridGeometry& g_;
  const CellState* states_;
  int sliver_;
  GuardVerdict verdict_ = GuardVerdict::Clear;
};

}  // namespace

GuardVerdict checkMotion(const KnowledgeMap& map, const DiscCells& from, const DiscCells& to,
                         int sliver_cells) {
  CoveredCellsCheck check(map, sliver_cells);
  const bool obstacle =
      anyNewlyCovered(from, to, [&](int y, CellRun run) { return !check.run(y, run); });
  return obstacle ? GuardVerdict::Obstacle : check.verdict();
}

void newlyCoveredRuns(const DiscCells& from, const DiscCells& to, std::vector<RowRun>& out) {
  out.clear();
  anyNewlyCovered(from, to, [&](int y, CellRun run) {
    out.push_back({y, run});
    return false;
  });
}

GuardVerdict checkCovered(const KnowledgeMap& map, const std::vector<RowRun>& runs,
                          int sliver_cells) {
  CoveredCellsCheck check(map, sliver_cells);
  for (const RowRun& r : runs)
    if (!check.run(r.y, r.run)) return GuardVerdict::Obstacle;
  return check.verdict();
}

}  // namespace exsim
