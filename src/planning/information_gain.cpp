#include "planning/information_gain.h"

#include <cmath>
#include <numbers>

namespace exsim {

double informationGain(const KnowledgeMap& map, Vec2 from, double range_m) {
  const GridGeometry& g = map.geometry();
  const double res = g.resolution;
  const double dtheta = 2.0 * std::numbers::pi / kGainRays;
  const int steps = static_cast<int>(std::floor(range_m / res));
  double area = 0.0;
  for (int k = 0; k < kGainRays; ++k) {
    const double cx = std::cos(k * dtheta), cy = std::sin(k * dtheta);
    double unknown_r = 0.0;  // sum of r over this ray's unknown steps
    for (int s = 1; s <= steps; ++s) {
      const double r = s * res;
      const Cell c = g.toCell(from.x + r * cx, from.y + r * cy);
      if (!g.contains(c)) break;
      const CellState st = map.state(g.index(c));
      if (st == CellState::Occupied) break;
      if (st == CellState::Unknown) unknown_r += r;
    }
    area += unknown_r * dtheta * res;
  }
  return area;
}

}  // namespace exsim
