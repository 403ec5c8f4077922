#include "render/snapshot.h"

#include <algorithm>
#include <cmath>

namespace exsim {

namespace {

// A DebugDraw onto an RgbImage: nearest-pixel raster, 1-pixel lines, no anti-aliasing.
class ImageDraw final : public DebugDraw {
 public:
  ImageDraw(RgbImage& img, const GridGeometry& g, double scale) : img_(img), g_(g), scale_(scale) {}

  void raster(const GridGeometry& g, const std::vector<DebugColor>& px, std::uint64_t) override {
    for (int y = 0; y < img_.height(); ++y) {
      for (int x = 0; x < img_.width(); ++x) {
        const int cx = std::min(g.width - 1, static_cast<int>(x * scale_));
        const int cy = std::min(g.height - 1, static_cast<int>((img_.height() - 1 - y) * scale_));
        const DebugColor c = px[g.index({cx, cy})];
        img_.at(x, y) = {c.r, c.g, c.b};
      }
    }
  }
  void polyline(const std::vector<Vec2>& pts, DebugColor c, float width) override {
    for (std::size_t i = 1; i < pts.size(); ++i) line(pts[i - 1], pts[i], c, width);
  }
  void circle(Vec2 center, double r, DebugColor c, bool filled) override {
    const int n = 48;
    if (filled) {
      const double rp = r / (g_.resolution * scale_);
      const auto [px, py] = toPixel(center);
      for (int dy = -static_cast<int>(rp); dy <= static_cast<int>(rp); ++dy) {
        for (int dx = -static_cast<int>(rp); dx <= static_cast<int>(rp); ++dx) {
          if (dx * dx + dy * dy <= rp * rp) blend(px + dx, py + dy, c);
        }
      }
      return;
    }
    for (int i = 0; i < n; ++i) {
      const double a0 = 2 * M_PI * i / n, a1 = 2 * M_PI * (i + 1) / n;
      line({center.x + r * std::cos(a0), center.y + r * std::sin(a0)},
           {center.x + r * std::cos(a1), center.y + r * std::sin(a1)}, c, 1);
    }
  }
  void points(const std::vector<Vec2>& pts, DebugColor c, float) override {
    for (const auto& p : pts) {
      const auto [x, y] = toPixel(p);
      blend(x, y, c);
    }
  }

 private:
  std::pair<int, int> toPixel(Vec2 p) const {
    const double cx = (p.x - g_.origin_x) / g_.resolution / scale_;
    const double cy = (p.y - g_.origin_y) / g_.resolution / scale_;
    return {static_cast<int>(std::floor(cx)), img_.height() - 1 - static_cast<int>(std::floor(cy))};
  }
  void blend(int x, int y, DebugColor c) {
    if (x < 0 || y < 0 || x >= img_.width() || y >= img_.height()) return;
    Rgb& d = img_.at(x, y);
    const int a = c.a;
    d = {static_cast<std::uint8_t>((c.r * a + d.r * (255 - a)) / 255),
         static_cast<std::uint8_t>((c.g * a + d.g * (255 - a)) / 255),
         static_cast<std::uint8_t>((c.b * a + d.b * (255 - a)) / 255)};
  }
  void line(Vec2 a, Vec2 b, DebugColor c, float width) {
    const auto [x0, y0] = toPixel(a);
    const auto [x1, y1] = toPixel(b);
    const int steps = std::max({std::abs(x1 - x0), std::abs(y1 - y0), 1});
    const int w = std::max(0, static_cast<int>(width / 2));
    for (int i = 0; i <= steps; ++i) {
      const int x = x0 + (x1 - x0) * i / steps, y = y0 + (y1 - y0) * i / steps;
      for (int dy = -w; dy <= w; ++dy) {
        for (int dx = -w; dx <= w; ++dx) blend(x + dx, y + dy, c);
      }
    }
  }

  RgbImage& img_;
  GridGeometry g_;
  double scale_;
};

}  // namespace

RgbImage snapshotImage(const Simulation& sim, const DrawLayers& layers,
                       const std::vector<Vec2>& trail, int max_side) {
  const GridGeometry& g = sim.knowledge().geometry();
  const int side = std::max(g.width, g.height);
  const double scale = side > max_side ? static_cast<double>(side) / max_side : 1.0;
  RgbImage img(std::max(1, static_cast<int>(g.width / scale)),
               std::max(1, static_cast<int>(g.height / scale)));
  ImageDraw draw(img, g, scale);
  std::vector<DebugColor> cache;
  drawSimulation(sim, layers, draw, cache, true, 0, trail);
  return img;
}

}  // namespace exsim
