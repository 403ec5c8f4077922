#include "robot/contact.h"

#include <algorithm>
#include <cmath>

namespace exsim {

bool discOverlapsOccupied(const TruthMap& truth, Vec2 center, double radius_m) {
  const GridGeometry& g = truth.geometry();
  const double r2 = radius_m * radius_m;
  const Cell lo = g.toCell(center.x - radius_m, center.y - radius_m);
  const Cell hi = g.toCell(center.x + radius_m, center.y + radius_m);
  for (int y = lo.y; y <= hi.y; ++y) {
    // Distance from the centre to the row's band [y0, y1], then per cell to [x0, x1].
    const double y0 = g.origin_y + y * g.resolution;
    const double dy = std::max({y0 - center.y, 0.0, center.y - (y0 + g.resolution)});
    if (dy * dy >= r2) continue;
    for (int x = lo.x; x <= hi.x; ++x) {
      const double x0 = g.origin_x + x * g.resolution;
      const double dx = std::max({x0 - center.x, 0.0, center.x - (x0 + g.resolution)});
      if (dx * dx + dy * dy >= r2) continue;
      const Cell c{x, y};
      if (!g.contains(c) || truth.at(c) == CellState::Occupied) return true;
    }
  }
  return false;
}

}  // namespace exsim
