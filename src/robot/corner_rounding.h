#pragma once

#include <vector>

#include "grid/cell.h"
#include "planning/reference_path.h"

namespace exsim {

/// A polyline as a ReferencePath whose corners are circular arcs of radius 'radius_m',
/// tangent to both legs. Where two neighbouring corners would need more of a leg than it has,
/// the leg is shared in proportion and those radii shrink; a full reversal (180 degrees) or a
/// radius of 0 leaves a sharp corner. Repeated points are dropped; fewer than two distinct
/// points give an empty path. No C-space checks: planning/path_smoothing.h does those for
/// planned paths; this one serves given polylines (exsim follow, tests).
ReferencePath roundPolylineCorners(const std::vector<Vec2>& points, double radius_m);

}  // namespace exsim
