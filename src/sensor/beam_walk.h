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

namespace detail {

// The Bresenham loop for one major axis, so that the hot loop carries no axis test.
template <bool XMajor, class Visit>
inline WalkResult walkMajor(const GridGeometry& g, Cell a, Cell b, Visit& visit) {
  WalkResult res;
  const int dx = b.x - a.x;
  const int dy = b.y - a.y;
  const int sx = dx >= 0 ? 1 : -1;
  const int sy = dy >= 0 ? 1 : -1;
  const long long dmaj = XMajor ? std::abs(dx) : std::abs(dy);
  const long long dmin = XMajor ? std::abs(dy) : std::abs(dx);
  const int smaj = XMajor ? sx : sy;
  const int smin = XMajor ? sy : sx;
  // Steps the major axis can take before it leaves the grid: checked once, not per cell.
  const int maj0 = XMajor ? a.x : a.y;
  const int maj_size = XMajor ? g.width : g.height;
  const long long room = smaj > 0 ? (maj_size - 1 - maj0) : maj0;
  const bool clipped = room < dmaj;
  const long long n = clipped ? room : dmaj;
  const std::ptrdiff_t w = g.width;
  const std::ptrdiff_t step_maj = XMajor ? sx : sy * w;
  const std::ptrdiff_t step_min = XMajor ? sy * w : sx;
  const int min_size = XMajor ? g.height : g.width;
  int maj = maj0;
  int mn = XMajor ? a.y : a.x;
  std::ptrdiff_t idx = static_cast<std::ptrdiff_t>(g.index(a));
  long long e = 2 * dmin - dmaj;
  const long long e_up = 2 * dmin;
  const long long e_down = 2 * dmaj;
  for (long long i = 0;; ++i) {
    if (!visit(static_cast<std::size_t>(idx), XMajor ? maj : mn, XMajor ? mn : maj,
               static_cast<int>(i))) {
      res.end = WalkEnd::Stopped;
      res.last = XMajor ? Cell{maj, mn} : Cell{mn, maj};
      res.steps = static_cast<int>(i) + 1;
      return res;
    }
    if (i == n) {
      res.end = clipped ? WalkEnd::LeftGrid : WalkEnd::Reached;
      res.last = XMajor ? Cell{maj, mn} : Cell{mn, maj};
      res.steps = static_cast<int>(i) + 1;
      return res;
    }
    if (e > 0) {
      // Only a minor-axis step can leave the grid sideways.
      if (static_cast<unsigned>(mn + smin) >= static_cast<unsigned>(min_size)) {
        res.end = WalkEnd::LeftGrid;
        res.last = XMajor ? Cell{maj, mn} : Cell{mn, maj};
        res.steps = static_cast<int>(i) + 1;
        return res;
      }
      mn += smin;
      idx += step_min;
      e -= e_down;
    }
    e += e_up;
    maj += smaj;
    idx += step_maj;
  }
}

}  // namespace detail

/// Walks the integer Bresenham line from 'a' to 'b' (both cells; 'b' may lie outside the grid),
/// calling visit(flat_index, x, y, step) -> bool for each cell inside the grid in order, step 0
/// = 'a'. The walk stops when visit returns false, after 'b', or before the first cell outside
/// the grid. Ties (the exact line passes midway between two minor-axis cells) round towards 'a'.
template <class Visit>
inline WalkResult walkGridLine(const GridGeometry& g, Cell a, Cell b, Visit&& visit) {
  if (!g.contains(a)) return WalkResult{};
  if (std::abs(b.x - a.x) >= std::abs(b.y - a.y)) return detail::walkMajor<true>(g, a, b, visit);
  return detail::walkMajor<false>(g, a, b, visit);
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
