#include "planning/information_gain.h"

#include <cmath>
#include <numbers>

namespace exsim {

GainRays::GainRays(double range_m, double resolution_m)
    : range_m_(range_m),
      resolution_m_(resolution_m),
      steps_(static_cast<int>(std::floor(range_m / resolution_m))) {
  const double dtheta = 2.0 * std::numbers::pi / kGainRays;
  dx_.resize(static_cast<std::size_t>(kGainRays) * static_cast<std::size_t>(steps_));
  dy_.resize(dx_.size());
  for (int k = 0; k < kGainRays; ++k) {
    const double c = std::cos(k * dtheta), s = std::sin(k * dtheta);
    for (int i = 1; i <= steps_; ++i) {
      const std::size_t j = static_cast<std::size_t>(k) * steps_ + (i - 1);
      dx_[j] = static_cast<std::int32_t>(std::floor(0.5 + i * c));
      dy_[j] = static_cast<std::int32_t>(std::floor(0.5 + i * s));
    }
  }
}

double informationGain(const KnowledgeMap& map, Cell from, const GainRays& rays) {
  const GridGeometry& g = map.geometry();
  if (!g.contains(from)) return 0.0;
  const double dtheta = 2.0 * std::numbers::pi / kGainRays;
  const CellState* state = map.states().data().data();
  long long unknown_steps = 0;  // sum of s over every ray's unknown steps
  for (int k = 0; k < kGainRays; ++k) {
    for (int s = 1; s <= rays.steps(); ++s) {
      const int x = from.x + rays.dx(k, s), y = from.y + rays.dy(k, s);
      if (x < 0 || y < 0 || x >= g.width || y >= g.height) break;
      const CellState st = state[static_cast<std::size_t>(y) * static_cast<std::size_t>(g.width) +
                                 static_cast<std::size_t>(x)];
      if (st == CellState::Occupied) break;
      if (st == CellState::Unknown) unknown_steps += s;
    }
  }
  // Each unknown step at r = s * res adds r * dtheta * res.
  return static_cast<double>(unknown_steps) * g.resolution * g.resolution * dtheta;
}

double informationGain(const KnowledgeMap& map, Cell from, double range_m) {
  return informationGain(map, from, GainRays(range_m, map.geometry().resolution));
}

void InformationGainCache::reset(double range_m) {
  range_m_ = range_m;
  entries_.clear();
  computed_ = 0;
}

double InformationGainCache::gain(const KnowledgeMap& map, Cell cell) {
  const GridGeometry& g = map.geometry();
  if (!g.contains(cell)) return 0.0;
  // Every cell a ray visits lies within range (+ one cell for rounding) of the centre.
  const int reach = static_cast<int>(std::ceil(range_m_ / g.resolution)) + 1;
  const int s = KnowledgeMap::kTileShift;
  const std::uint64_t known = map.knownInTiles((cell.x - reach) >> s, (cell.x + reach) >> s,
                                               (cell.y - reach) >> s, (cell.y + reach) >> s);
  const auto key = static_cast<std::uint32_t>(g.index(cell));
  const auto it = entries_.find(key);
  if (it != entries_.end() && it->second.known == known) return it->second.gain;
  if (rays_.resolution() != g.resolution || rays_.range() != range_m_)
    rays_ = GainRays(range_m_, g.resolution);
  const double a = informationGain(map, cell, rays_);
  entries_[key] = {a, known};
  ++computed_;
  return a;
}

}  // namespace exsim
