#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "grid/grid.h"
#include "sensor/beam_walk.h"

namespace exsim {

/// The beam benchmarks' baseline: the Bresenham line of one beam from 'origin' at 'angle',
/// reading the truth and writing one byte per cell of 'out' (2 at the hit, 1 before it), with
/// no frontier or C-space upkeep. Returns the cells visited.
inline std::size_t bareBeam(const TruthMap& truth, std::vector<std::uint8_t>& out, Vec2 origin,
                            double angle, double max_range_m) {
  const GridGeometry& g = truth.geometry();
  const CellState* t = truth.data().data();
  std::uint8_t* o = out.data();
  const Cell end = beamEndCell(g, origin, angle, max_range_m);
  const WalkResult r = walkGridLine(g, g.toCell(origin), end, [&](std::size_t i, int, int, int) {
    const bool occ = t[i] == CellState::Occupied;
    o[i] = occ ? 2 : 1;
    return !occ;
  });
  return static_cast<std::size_t>(r.steps);
}

}  // namespace exsim
