#pragma once

#include "grid/cell.h"
#include "mapping/knowledge_map.h"

namespace exsim {

/// Rays of the information-gain estimate: one every 360 / kGainRays degrees.
inline constexpr int kGainRays = 90;

/// The unknown area a 360 degree scan from 'from' would see on the knowledge map, within
/// 'range_m': kGainRays rays, each walked cell by cell (steps of one resolution) from the
/// point outwards through free and unknown cells and stopped by the first known occupied
/// cell or the grid's edge. Each unknown step at distance r adds the area of its slice of
/// the ray's sector, r * (2 pi / kGainRays) * resolution, so the sum estimates square metres
/// independently of the ray count. [Units: m^2]
double informationGain(const KnowledgeMap& map, Vec2 from, double range_m);

}  // namespace exsim
