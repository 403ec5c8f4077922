#include "render/map_drawing.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace exsim {

namespace {

void drawLine(RgbImage& img, int x0, int y0, int x1, int y1, Rgb c) {
  const int dx = std::abs(x1 - x0), dy = -std::abs(y1 - y0);
  const int sx = x0 < x1 ? 1 : -1, sy = y0 < y1 ? 1 : -1;
  int err = dx + dy;
  for (int guard = 0; guard < 100000; ++guard) {
    img.set(x0, y0, c);
    if (x0 == x1 && y0 == y1) break;
    const int e2 = 2 * err;
    if (e2 >= dy) {
      err += dy;
      x0 += sx;
    }
    if (e2 <= dx) {
      err += dx;
      y0 += sy;
    }
  }
}

void fillDisc(RgbImage& img, double cx, double cy, double r, Rgb c) {
  const int r0 = static_cast<int>(std::floor(cy - r)), r1 = static_cast<int>(std::ceil(cy + r));
  for (int y = r0; y <= r1; ++y) {
    for (int x = static_cast<int>(std::floor(cx - r)); x <= static_cast<int>(std::ceil(cx + r));
         ++x) {
      const double dx = x + 0.5 - cx, dy = y + 0.5 - cy;
      if (dx * dx + dy * dy <= r * r) img.set(x, y, c);
    }
  }
}

}  // namespace

RgbImage drawKnowledgeView(const KnowledgeMap& map, const std::vector<FrontierRegion>& regions,
                           const KnowledgeOverlay& overlay, const KnowledgeViewOptions& options,
                           ViewFrame* frame_out) {
  const GridGeometry& g = map.geometry();
  const Grid<CellState>& st = map.states();
  // Crop: the known cells and the robot disc, plus a margin, inside the grid.
  int x0 = g.width, y0 = g.height, x1 = -1, y1 = -1;
  for (int y = 0; y < g.height; ++y) {
    for (int x = 0; x < g.width; ++x) {
      if (st.at({x, y}) == CellState::Unknown) continue;
      x0 = std::min(x0, x);
      x1 = std::max(x1, x);
      y0 = std::min(y0, y);
      y1 = std::max(y1, y);
    }
  }
  const Cell rc = g.toCell(overlay.robot.x, overlay.robot.y);
  const int rr = static_cast<int>(std::ceil(overlay.robot_radius_m / g.resolution));
  x0 = std::min(x0, rc.x - rr);
  x1 = std::max(x1, rc.x + rr);
  y0 = std::min(y0, rc.y - rr);
  y1 = std::max(y1, rc.y + rr);
  const int m = static_cast<int>(std::ceil(options.margin_m / g.resolution));
  x0 = std::max(0, x0 - m);
  y0 = std::max(0, y0 - m);
  x1 = std::min(g.width - 1, x1 + m);
  y1 = std::min(g.height - 1, y1 + m);
  if (x1 < x0 || y1 < y0) {
    x0 = y0 = 0;
    x1 = g.width - 1;
    y1 = g.height - 1;
  }
  const int cw = x1 - x0 + 1, ch = y1 - y0 + 1;
  const int side = std::max(cw, ch);
  const int max_side = std::max(16, options.max_side);
  // Zoom in by whole pixels per cell, or out by whole cells per pixel.
  int zoom = 1, shrink = 1;
  if (side <= max_side) {
    zoom = std::clamp(max_side / side, 1, std::max(1, options.max_zoom));
  } else {
    shrink = (side + max_side - 1) / max_side;
  }
  const int w = zoom > 1 ? cw * zoom : (cw + shrink - 1) / shrink;
  const int h = zoom > 1 ? ch * zoom : (ch + shrink - 1) / shrink;
  RgbImage img(w, h, view_colors::kUnknown);

  // Rank per cell; the highest rank in a pixel wins.
  std::vector<std::uint8_t> rank(static_cast<std::size_t>(w) * h, 0);
  const Rgb colors[] = {view_colors::kUnknown, view_colors::kFree, view_colors::kOccupied,
                        view_colors::kFrontier};
  auto paint = [&](int x, int y, std::uint8_t r) {
    const int cx = x - x0, cy = y - y0;
    if (zoom > 1) {
      for (int py = 0; py < zoom; ++py) {
        for (int px = 0; px < zoom; ++px) {
          const int ix = cx * zoom + px, iy = h - 1 - (cy * zoom + py);
          std::uint8_t& b = rank[static_cast<std::size_t>(iy) * w + ix];
          if (r >= b) {
            b = r;
            img.at(ix, iy) = colors[r];
          }
        }
      }
    } else {
      const int ix = cx / shrink, iy = h - 1 - cy / shrink;
      std::uint8_t& b = rank[static_cast<std::size_t>(iy) * w + ix];
      if (r >= b) {
        b = r;
        img.at(ix, iy) = colors[r];
      }
    }
  };
  for (int y = y0; y <= y1; ++y) {
    for (int x = x0; x <= x1; ++x) {
      const CellState s = st.at({x, y});
      if (s != CellState::Unknown)
        paint(x, y, s == CellState::Free ? 1 : 2);
      else if (map.isFrontier(g.index({x, y})))
        paint(x, y, 3);
    }
  }
  auto inCrop = [&](Cell c) { return c.x >= x0 && c.x <= x1 && c.y >= y0 && c.y <= y1; };
  // World point -> pixel coordinates (continuous).
  const double ppc = zoom > 1 ? zoom : 1.0 / shrink;  // pixels per cell
  auto toPx = [&](Vec2 p, double* px, double* py) {
    *px = ((p.x - g.origin_x) / g.resolution - x0) * ppc;
    *py = h - ((p.y - g.origin_y) / g.resolution - y0) * ppc;
  };
  // Valid frontiers are a cell or two wide: drawn as small discs so that they stand out.
  const double halo = std::max(1.5, 0.004 * std::max(w, h));
  for (const FrontierRegion& reg : regions) {
    for (std::uint32_t i : reg.cells) {
      const Cell c = g.cellAt(i);
      if (!inCrop(c)) continue;
      double px, py;
      toPx(g.cellCenter(c), &px, &py);
      fillDisc(img, px, py, halo, view_colors::kValidFrontier);
    }
  }

  double rx, ry;
  toPx({overlay.robot.x, overlay.robot.y}, &rx, &ry);
  if (overlay.beam_line_every > 0) {
    for (std::size_t k = 0; k < overlay.beam_ends.size();
         k += static_cast<std::size_t>(overlay.beam_line_every)) {
      double ex, ey;
      toPx(overlay.beam_ends[k], &ex, &ey);
      drawLine(img, static_cast<int>(rx), static_cast<int>(ry), static_cast<int>(ex),
               static_cast<int>(ey), view_colors::kBeam);
    }
  }
  const double dot = std::max(1.0, ppc * 0.8);
  for (const Vec2& e : overlay.beam_ends) {
    double ex, ey;
    toPx(e, &ex, &ey);
    fillDisc(img, ex, ey, dot, view_colors::kBeamEnd);
  }
  const double rpx = std::max(2.0, overlay.robot_radius_m / g.resolution * ppc);
  fillDisc(img, rx, ry, rpx, view_colors::kRobot);
  drawLine(img, static_cast<int>(rx), static_cast<int>(ry),
           static_cast<int>(rx + 1.4 * rpx * std::cos(overlay.robot.theta)),
           static_cast<int>(ry - 1.4 * rpx * std::sin(overlay.robot.theta)), {255, 255, 0});
  if (frame_out) *frame_out = {x0, y0, x1, y1, 1.0 / ppc};
  return img;
}

}  // namespace exsim
