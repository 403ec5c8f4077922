#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>

#include "grid/cell.h"

namespace exsim {

/// Geometry of a regular grid, as ROS map_server defines it: the origin is the world position
/// of the lower-left corner of cell (0,0); cell (x, y) covers
/// [origin + x*res, origin + (x+1)*res) x [origin + y*res, origin + (y+1)*res).
struct GridGeometry {
  /// Cell side. [Limit: > 0] [Units: m]
  double resolution = 0.01;
  /// World x of the lower-left corner of cell (0,0). [Units: m]
  double origin_x = 0.0;
  /// World y of the lower-left corner of cell (0,0). [Units: m]
  double origin_y = 0.0;
  /// Number of columns. [Limit: >= 0]
  int width = 0;
  /// Number of rows. [Limit: >= 0]
  int height = 0;

  /// Number of cells.
  std::size_t size() const {
    return static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
  }
  /// Width of the grid. [Units: m]
  double widthM() const { return width * resolution; }
  /// Height of the grid. [Units: m]
  double heightM() const { return height * resolution; }
  /// Returns the cell holding world point (x, y); it may lie outside the grid.
  Cell toCell(double x, double y) const {
    return {static_cast<int>(std::floor((x - origin_x) / resolution)),
            static_cast<int>(std::floor((y - origin_y) / resolution))};
  }
  Cell toCell(Vec2 p) const { return toCell(p.x, p.y); }
  /// Returns the world position of the centre of cell 'c'.
  Vec2 cellCenter(Cell c) const {
    return {origin_x + (c.x + 0.5) * resolution, origin_y + (c.y + 0.5) * resolution};
  }
  /// True if 'c' lies inside the grid.
  bool contains(Cell c) const { return c.x >= 0 && c.y >= 0 && c.x < width && c.y < height; }
  /// True if the world point lies inside the grid.
  bool containsPoint(double x, double y) const { return contains(toCell(x, y)); }
  /// Flat index of 'c': y * width + x. 'c' must be inside.
  std::size_t index(Cell c) const {
    return static_cast<std::size_t>(c.y) * static_cast<std::size_t>(width) +
           static_cast<std::size_t>(c.x);
  }
  /// The cell at flat index 'i'.
  Cell cellAt(std::size_t i) const {
    return {static_cast<int>(i % static_cast<std::size_t>(width)),
            static_cast<int>(i / static_cast<std::size_t>(width))};
  }
  friend bool operator==(const GridGeometry&, const GridGeometry&) = default;
};

/// Largest h >= 0 with h * h <= v (v >= 0), exact for integers (a circle's half-width in
/// cells at a row, say).
inline int isqrtFloor(long long v) {
  long long h = static_cast<long long>(std::sqrt(static_cast<double>(v)));
  while (h * h > v) --h;
  while ((h + 1) * (h + 1) <= v) ++h;
  return static_cast<int>(h);
}

/// Calls f(index) for every cell of the grid within 'radius_cells' of cell 'c' (centre
/// distance: dx^2 + dy^2 <= radius_cells^2), row by row.
template <class F>
void forEachCellInDisc(const GridGeometry& g, Cell c, int radius_cells, F&& f) {
  const long long r2 = static_cast<long long>(radius_cells) * radius_cells;
  for (int dy = -radius_cells; dy <= radius_cells; ++dy) {
    const int y = c.y + dy;
    if (y < 0 || y >= g.height) continue;
    const int hw = isqrtFloor(r2 - static_cast<long long>(dy) * dy);
    for (int x = std::max(0, c.x - hw); x <= std::min(g.width - 1, c.x + hw); ++x)
      f(g.index({x, y}));
  }
}

}  // namespace exsim
