#pragma once

#include "grid/cell.h"
#include "grid/grid_geometry.h"

namespace exsim {

/// A rectangle of window pixels (x right, y down).
struct PixelRect {
  double x = 0.0;
  double y = 0.0;
  double w = 1.0;
  double h = 1.0;
};

/// Maps world metres (y up) to window pixels (y down): a scale and the world point shown at
/// the viewport's centre. A plain value, so zoom and pan are testable without a window.
struct ViewTransform {
  /// Scale. [Limit: > 0] [Units: px/m]
  double pixels_per_m = 10.0;
  /// World point shown at the centre of the viewport. [Units: m]
  Vec2 center;
  /// Where the map is drawn in the window. [Units: px]
  PixelRect viewport;

  /// The window pixel of world point 'p'.
  Vec2 worldToScreen(Vec2 p) const;
  /// The world point under window pixel 'px'.
  Vec2 screenToWorld(Vec2 px) const;
  /// Multiplies the scale by 'factor', clamped to [min_ppm, max_ppm], keeping the world point
  /// under window pixel 'px' where it is (zoom around the cursor).
  void zoomAt(Vec2 px, double factor, double min_ppm, double max_ppm);
  /// Moves the picture by (dx, dy) window pixels (a drag).
  void panPixels(double dx, double dy);
};

/// The view that shows the whole grid 'geometry' centred in 'viewport', with 'margin_px' free
/// on every side.
ViewTransform fitView(const GridGeometry& geometry, const PixelRect& viewport,
                      double margin_px = 10.0);

}  // namespace exsim
