#pragma once

#include <vector>

#include "grid/cell.h"
#include "planning/reference_path.h"

namespace exsim {

/// A polyline as a ReferencePath whose corners are circular arcs of radius 'radius_m',
/// tangent to both legs. Where two neighbouring corners would need more of a leg than it has,
/// the leg is shared in proportion and those radii shrink; a full reversal (180 degrees) or a
/// radius of 0 leaves a sharp corner. Repeated points are dropped; fewer than two distinct
/// points give an empty path. No obstacle checks (planning/path_smoothing does those).
ReferencePath roundCorners(const std::vector<Vec2>& points, double radius_m);

}  // namespace exsim
