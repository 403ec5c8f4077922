#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "grid/grid.h"

namespace exsim {

/// Squared Euclidean distance, in cells^2, from each cell centre to the nearest site centre
/// (exact, Felzenszwalb-Huttenlocher); the outside of the grid counts as sites when
/// 'outside_is_site'. INT32_MAX where there is no site. index = y * width + x.
std::vector<std::int32_t> squaredDistanceToSites(int width, int height,
                                                 const std::vector<std::uint8_t>& is_site,
                                                 bool outside_is_site);

/// 1 for each cell with a site centre at a squared distance below 'r2' cells^2 (the outside
/// of the grid counts as sites when 'outside_is_site'): squaredDistanceToSites(...) < r2,
/// for a fraction of its cost. index = y * width + x.
std::vector<std::uint8_t> sitesWithin(int width, int height,
                                      const std::vector<std::uint8_t>& is_site,
                                      bool outside_is_site, std::int64_t r2);

/// sitesWithin with the cells of 'map' in state 'site' as the sites ('all_but': every cell
/// not in it), without an array of them.
std::vector<std::uint8_t> stateSitesWithin(const TruthMap& map, CellState site, bool all_but,
                                           bool outside_is_site, std::int64_t r2);

/// The smallest squared cell distance at which a robot of 'radius_m' fits on a grid of
/// 'resolution_m': ceil((radius/resolution)^2), with 1e-6 cells^2 of rounding slack.
std::int64_t robotFitThresholdCells2(double radius_m, double resolution_m);

/// 1 for each free cell where a disc robot of 'radius_m' fits: no occupied cell centre and
/// no point outside the grid closer than the radius to the cell centre (distance >= radius).
std::vector<std::uint8_t> robotFitMask(const TruthMap& map, double radius_m);

/// A horizontal run of cells [x0, x1) of row y.
struct MaskRun {
  int y, x0, x1;
};

/// The runs of the largest 8-connected ('eight') or 4-connected component of the cells where
/// 'mask' is nonzero, the first such by its first cell in row-major order (none if the mask
/// is empty). Union-find over runs: much faster than a flood fill on large maps.
std::vector<MaskRun> largestComponentRuns(int width, int height,
                                          const std::vector<std::uint8_t>& mask, bool eight);

/// The runs of the 8-connected ('eight') or 4-connected component of the cells where 'mask'
/// is nonzero that holds 'cell' (none if mask[cell] is zero), in row-major order.
std::vector<MaskRun> componentRunsHolding(int width, int height,
                                          const std::vector<std::uint8_t>& mask, bool eight,
                                          std::size_t cell);

/// Number of 8-connected components of robotFitMask(map, radius_m).
int countRobotRegions(const TruthMap& map, double radius_m);

/// Makes the free space one region a robot of 'robot_radius_m' can use: keeps the largest
/// 8-connected component of robot-fitting cells, fills (marks occupied) the pockets of the
/// others, then fills every free cell not 4-connected to the kept component. If no cell
/// fits the robot, keeps the largest 4-connected free component. Returns the cells filled.
std::size_t keepMainFreeRegion(TruthMap& map, double robot_radius_m);

}  // namespace exsim
