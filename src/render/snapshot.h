#pragma once

#include <vector>

#include "render/image.h"
#include "sim/debug_draw.h"
#include "sim/simulation.h"

namespace exsim {

/// A raster picture of a simulation (map layers, path, trail, robot), scaled so that its
/// longer side is at most 'max_side' pixels; for quick looks and tests.
RgbImage snapshotImage(const Simulation& sim, const DrawLayers& layers,
                       const std::vector<Vec2>& trail, int max_side);

}  // namespace exsim
