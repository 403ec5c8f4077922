#pragma once

// Shared by the planning tests.
#include "grid/grid_geometry.h"

namespace exsim::planning_test {

/// The geometry of a w x h grid of 'res' metre cells with its origin at (0, 0).
inline GridGeometry geom(int w, int h, double res) {
  GridGeometry g;
  g.resolution = res;
  g.width = w;
  g.height = h;
  return g;
}

}  // namespace exsim::planning_test
