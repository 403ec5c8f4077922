#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>

#include "grid/cell.h"
#include "grid/grid_geometry.h"

namespace exsim {

/// How a walk along a grid line ended.
enum class WalkEnd : std::uint8_t {
  /// The visitor returned false (e.g. an obstacle).
  Stopped,
  /// The end cell was visited.
  Reached,
  /// The next cell would lie outside the grid (or the start cell did).
  LeftGrid
};

/// Result of walkGridLine: how it ended and the last cell visited.
struct WalkResult {
  WalkEnd end = WalkEnd::LeftGrid;
  /// Last cell visited (the start cell if only it was); undefined when 'steps' is 0.
  Cell last;
  /// Number of cells visited.
  int steps = 0;
};

/// Walks the integer Bresenham line from 'a' to 'b' (both cells; 'b' may lie outside the grid),
/// calling visit(flat_index, x, y, step) for each cell inside the grid in order, step 0 = 'a'.
/// The walk stops when visit returns false, after 'b', or before the first cell outside the
/// grid. Ties (the exact line passes midway between two minor-axis cells) round towards 'a'.
template <class Visit>
inline WalkResult walkGridLine(const GridGeometry& g, Cell a, Cell b, Visit&& visit) {
  WalkResult res;
  if (!g.contains(a)) return res;
  const int dx = b.x - a.x;
  const int dy = b.y - a.y;
  const int adx = std::abs(dx);
  const int ady = std::abs(dy);
  const int sx = dx >= 0 ? 1 : -1;
  const int sy = dy >= 0 ? 1 : -1;
  const std::ptrdiff_t w = g.width;
  const bool x_major = adx >= ady;
  const long long dmaj = x_major ? adx : ady;
  const long long dmin = x_major ? ady : adx;
  // Steps the major axis can take before it leaves the grid: checked once, not per cell.
  long long n = dmaj;
  long long room;
  if (x_major) {
    room = sx > 0 ? (g.width - 1 - a.x) : a.x;
  } else {
    room = sy > 0 ? (g.height - 1 - a.y) : a.y;
  }
  const bool clipped = room < n;
  if (clipped) n = room;
  const std::ptrdiff_t step_maj = x_major ? sx : sy * w;
  const std::ptrdiff_t step_min = x_major ? sy * w : sx;
  const int min_lo = 0;
  const int min_hi = x_major ? g.height : g.width;
  const int min_dir = x_major ? sy : sx;
  int maj = x_major ? a.x : a.y;
  int min = x_major ? a.y : a.x;
  std::ptrdiff_t idx = static_cast<std::ptrdiff_t>(g.index(a));
  long long e = 2 * dmin - dmaj;
  for (long long i = 0;; ++i) {
    const int cx = x_major ? maj : min;
    const int cy = x_major ? min : maj;
    res.last = {cx, cy};
    res.steps = static_cast<int>(i) + 1;
    if (!visit(static_cast<std::size_t>(idx), cx, cy, static_cast<int>(i))) {
      res.end = WalkEnd::Stopped;
      return res;
    }
    if (i == n) break;
    if (e > 0) {
      min += min_dir;
      // Only a minor-axis step can leave the grid sideways.
      if (min < min_lo || min >= min_hi) {
        res.end = WalkEnd::LeftGrid;
        return res;
      }
      idx += step_min;
      e -= 2 * dmaj;
    }
    e += 2 * dmin;
    maj += x_major ? sx : sy;
    idx += step_maj;
  }
  res.end = clipped ? WalkEnd::LeftGrid : WalkEnd::Reached;
  return res;
}

/// The cell a beam from 'origin' at world 'angle' reaches at 'range_m' (it may lie outside).
inline Cell beamEndCell(const GridGeometry& g, Vec2 origin, double angle, double range_m) {
  // Clamped so that an absurd range cannot overflow the int conversion.
  const double lim = 1.0e9;
  auto cellOf = [&](double v, double o) {
    double c = std::floor((v - o) / g.resolution);
    c = c < -lim ? -lim : (c > lim ? lim : c);
    return static_cast<int>(c);
  };
  return {cellOf(origin.x + range_m * std::cos(angle), g.origin_x),
          cellOf(origin.y + range_m * std::sin(angle), g.origin_y)};
}

}  // namespace exsim
