#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "grid/cell.h"
#include "grid/grid_geometry.h"

namespace exsim {

class Simulation;

/// An RGBA colour, 8 bits per channel.
struct DebugColor {
  std::uint8_t r = 0, g = 0, b = 0, a = 255;
};

/// The small drawing interface the core draws through (as Recast's duDebugDraw): the viewer
/// implements it with SDL, the video renderer with Cairo; the core knows neither.
/// All coordinates are world metres; sizes in pixels are the implementation's pixels.
class DebugDraw {
 public:
  virtual ~DebugDraw() = default;
  /// A raster covering grid 'geometry': one packed colour per cell (0xAABBGGRR little-endian
  /// byte order r,g,b,a), row 0 at the bottom. 'version' changes whenever the pixels change.
  virtual void raster(const GridGeometry& geometry, const std::vector<DebugColor>& pixels,
                      std::uint64_t version) = 0;
  /// A polyline through 'points'.
  virtual void polyline(const std::vector<Vec2>& points, DebugColor color, float width_px) = 0;
  /// A circle of radius 'radius_m'.
  virtual void circle(Vec2 center, double radius_m, DebugColor color, bool filled) = 0;
  /// Square dots of 'size_px' at 'points'.
  virtual void points(const std::vector<Vec2>& points, DebugColor color, float size_px) = 0;
};

/// Which layers drawSimulation draws.
struct DrawLayers {
  bool truth = false;           ///< ground truth under the knowledge map (faint)
  bool knowledge = true;        ///< unknown / free / occupied
  bool frontiers = true;        ///< frontier cells
  bool valid_frontiers = true;  ///< valid frontier cells (the goals' candidates)
  bool distance_wave = false;   ///< BFFPQ settled / queued cells of the last plan (paper Fig. 2)
  bool grid_path = false;       ///< the planner's grid path
  bool path = true;             ///< the smoothed reference path
  bool beam = true;             ///< the beam fired this tick
  bool trail = true;            ///< the trajectory so far
  bool robot = true;            ///< the robot disc and heading
};

/// Colours every cell of the map layer for 'sim' into 'pixels' (resized to the grid).
void composeMapRaster(const Simulation& sim, const DrawLayers& layers,
                      std::vector<DebugColor>& pixels);

/// Draws the simulation: the map raster (recomposed only when 'recompose' is true or the
/// pixels are empty), then paths, beam, trail and robot.
void drawSimulation(const Simulation& sim, const DrawLayers& layers, DebugDraw& draw,
                    std::vector<DebugColor>& raster_cache, bool recompose,
                    std::uint64_t raster_version, const std::vector<Vec2>& trail = {});

}  // namespace exsim
