#include "viewer/view_transform.h"

#include <algorithm>

namespace exsim {

Vec2 ViewTransform::worldToScreen(Vec2 p) const {
  return {viewport.x + 0.5 * viewport.w + (p.x - center.x) * pixels_per_m,
          viewport.y + 0.5 * viewport.h - (p.y - center.y) * pixels_per_m};
}

Vec2 ViewTransform::screenToWorld(Vec2 px) const {
  return {center.x + (px.x - viewport.x - 0.5 * viewport.w) / pixels_per_m,
          center.y - (px.y - viewport.y - 0.5 * viewport.h) / pixels_per_m};
}

void ViewTransform::zoomAt(Vec2 px, double factor, double min_ppm, double max_ppm) {
  const Vec2 anchor = screenToWorld(px);
  pixels_per_m = std::clamp(pixels_per_m * factor, min_ppm, max_ppm);
  // Solve for the centre that puts 'anchor' back under 'px'.
  const Vec2 moved = screenToWorld(px);
  center.x += anchor.x - moved.x;
  center.y += anchor.y - moved.y;
}

void ViewTransform::panPixels(double dx, double dy) {
  center.x -= dx / pixels_per_m;
  center.y += dy / pixels_per_m;
}

ViewTransform fitView(const GridGeometry& g, const PixelRect& viewport, double margin_px) {
  ViewTransform v;
  v.viewport = viewport;
  const double w = std::max(1.0, viewport.w - 2.0 * margin_px);
  const double h = std::max(1.0, viewport.h - 2.0 * margin_px);
  const double wm = std::max(g.widthM(), g.resolution);
  const double hm = std::max(g.heightM(), g.resolution);
  v.pixels_per_m = std::min(w / wm, h / hm);
  v.center = {g.origin_x + 0.5 * g.widthM(), g.origin_y + 0.5 * g.heightM()};
  return v;
}

}  // namespace exsim
