#include "robot/contact.h"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace exsim {

namespace {

// Squared distance from p to the interval [a, a + len] (0 inside).
double gap(double p, double a, double len) {
  const double d = std::max(std::max(a - p, p - (a + len)), 0.0);
  return d * d;
}

// The rows a disc may overlap, widened by one so rounding cannot drop one (discRowOverlap
// decides each).
void discRowRange(const GridGeometry& g, Vec2 center, double radius_m, int& lo, int& hi) {
  lo = static_cast<int>(std::floor((center.y - radius_m - g.origin_y) / g.resolution)) - 1;
  hi = static_cast<int>(std::floor((center.y + radius_m - g.origin_y) / g.resolution)) + 1;
}

}  // namespace

CellRun discRowOverlap(const GridGeometry& g, Vec2 center, double radius_m, int y) {
  const double res = g.resolution;
  const double r2 = radius_m * radius_m;
  const double dy2 = gap(center.y, g.origin_y + y * res, res);
  if (!(radius_m > 0.0) || dy2 >= r2) return {};
  // The cells of this row that overlap the disc form one run around the centre: those whose
  // x interval meets (cx - w, cx + w). The floor() ends are widened by one cell and the
  // cells near them decided by the exact test, so rounding cannot add or drop a cell.
  const double w = std::sqrt(r2 - dy2);
  CellRun run;
  run.lo = static_cast<int>(std::floor((center.x - w - g.origin_x) / res)) - 1;
  run.hi = static_cast<int>(std::floor((center.x + w - g.origin_x) / res)) + 1;
  auto overlaps = [&](int x) { return gap(center.x, g.origin_x + x * res, res) + dy2 < r2; };
  while (run.lo <= run.hi && !overlaps(run.lo)) ++run.lo;
  while (run.hi >= run.lo && !overlaps(run.hi)) --run.hi;
  return run;
}

void discCells(const GridGeometry& g, Vec2 center, double radius_m, DiscCells& out) {
  out.center = center;
  out.radius_m = radius_m;
  out.rows.clear();
  if (!(radius_m > 0.0)) return;
  int row_hi = 0;
  discRowRange(g, center, radius_m, out.row_lo, row_hi);
  for (int y = out.row_lo; y <= row_hi; ++y)
    out.rows.push_back(discRowOverlap(g, center, radius_m, y));
}

void discCellsNear(const GridGeometry& g, Vec2 center, double radius_m, const DiscCells& near,
                   DiscCells& out) {
  if (near.radius_m != radius_m || near.rows.empty()) {
    discCells(g, center, radius_m, out);
    return;
  }
  out.center = center;
  out.radius_m = radius_m;
  out.rows.clear();
  if (!(radius_m > 0.0)) return;
  const double res = g.resolution;
  const double r2 = radius_m * radius_m;
  int row_hi = 0;
  discRowRange(g, center, radius_m, out.row_lo, row_hi);
  for (int y = out.row_lo; y <= row_hi; ++y) {
    const CellRun was = near.row(y);
    const double dy2 = gap(center.y, g.origin_y + y * res, res);
    auto overlaps = [&](int x) { return gap(center.x, g.origin_x + x * res, res) + dy2 < r2; };
    // A row's overlapping cells are one run (a disc meets a row of squares in an interval):
    // an old end that still overlaps steps outwards while the next cell does; one that no
    // longer does steps inwards to the first that does. With neither end in the run (the row
    // was or has become empty, or moved off its old cells), from scratch.
    const bool lo_in = !was.empty() && dy2 < r2 && overlaps(was.lo);
    const bool hi_in = !was.empty() && dy2 < r2 && overlaps(was.hi);
    if (!lo_in && !hi_in) {
      out.rows.push_back(discRowOverlap(g, center, radius_m, y));
      continue;
    }
    CellRun run;
    if (lo_in) {
      run.lo = was.lo;
      while (overlaps(run.lo - 1)) --run.lo;
    } else {
      run.lo = was.lo + 1;  // was.lo lies left of the run, whose cell was.hi is
      while (!overlaps(run.lo)) ++run.lo;
    }
    if (hi_in) {
      run.hi = was.hi;
      while (overlaps(run.hi + 1)) ++run.hi;
    } else {
      run.hi = was.hi - 1;  // was.hi lies right of the run, whose cell was.lo is
      while (!overlaps(run.hi)) --run.hi;
    }
    out.rows.push_back(run);
  }
}

bool discOverlapsOccupied(const TruthMap& truth, const DiscCells& disc) {
  const GridGeometry& g = truth.geometry();
  const auto* cells = reinterpret_cast<const unsigned char*>(truth.data().data());
  for (std::size_t k = 0; k < disc.rows.size(); ++k) {
    const CellRun run = disc.rows[k];
    if (run.empty()) continue;
    const int y = disc.row_lo + static_cast<int>(k);
    // Any overlapping cell outside the grid counts as occupied.
    if (y < 0 || y >= g.height || run.lo < 0 || run.hi >= g.width) return true;
    const unsigned char* row =
        cells + static_cast<std::size_t>(y) * static_cast<std::size_t>(g.width);
    if (std::memchr(row + run.lo, static_cast<int>(CellState::Occupied),
                    static_cast<std::size_t>(run.hi - run.lo + 1))) {
      return true;
    }
  }
  return false;
}

bool discNewlyOverlapsOccupied(const TruthMap& truth, const DiscCells& from, const DiscCells& to) {
  const GridGeometry& g = truth.geometry();
  const auto* cells = reinterpret_cast<const unsigned char*>(truth.data().data());
  return anyNewlyCovered(from, to, [&](int y, CellRun run) {
    // Any cell outside the grid counts as occupied.
    if (y < 0 || y >= g.height || run.lo < 0 || run.hi >= g.width) return true;
    const unsigned char* row =
        cells + static_cast<std::size_t>(y) * static_cast<std::size_t>(g.width);
    return std::memchr(row + run.lo, static_cast<int>(CellState::Occupied),
                       static_cast<std::size_t>(run.hi - run.lo + 1)) != nullptr;
  });
}

bool discOverlapsOccupied(const TruthMap& truth, Vec2 center, double radius_m) {
  DiscCells disc;
  discCells(truth.geometry(), center, radius_m, disc);
  return discOverlapsOccupied(truth, disc);
}

}  // namespace exsim
