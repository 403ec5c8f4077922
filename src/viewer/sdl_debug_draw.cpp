#include "viewer/sdl_debug_draw.h"

#include <SDL.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <numbers>

namespace exsim {

namespace {

SDL_Color toSdl(DebugColor c) {
  return {c.r, c.g, c.b, c.a};
}

SDL_Vertex vertex(Vec2 p, SDL_Color c) {
  SDL_Vertex v;
  v.position = {static_cast<float>(p.x), static_cast<float>(p.y)};
  v.color = c;
  v.tex_coord = {0.0f, 0.0f};
  return v;
}

}  // namespace

SdlDebugDraw::SdlDebugDraw(SDL_Renderer* renderer, int tile_cells)
    : renderer_(renderer), tile_cells_(std::max(16, tile_cells)) {
  // A renderer may cap texture sizes (GPU back ends); tiles must fit.
  SDL_RendererInfo info;
  if (SDL_GetRendererInfo(renderer_, &info) == 0) {
    if (info.max_texture_width > 0) tile_cells_ = std::min(tile_cells_, info.max_texture_width);
    if (info.max_texture_height > 0) tile_cells_ = std::min(tile_cells_, info.max_texture_height);
  }
}

SdlDebugDraw::~SdlDebugDraw() {
  for (Tile& t : tiles_) {
    if (t.texture) SDL_DestroyTexture(t.texture);
  }
}

void SdlDebugDraw::resetTiles(const GridGeometry& g) {
  for (Tile& t : tiles_) {
    if (t.texture) SDL_DestroyTexture(t.texture);
  }
  tiles_.clear();
  tiles_geometry_ = g;
  for (int y0 = 0; y0 < g.height; y0 += tile_cells_) {
    for (int x0 = 0; x0 < g.width; x0 += tile_cells_) {
      Tile t;
      t.x0 = x0;
      t.y0 = y0;
      t.w = std::min(tile_cells_, g.width - x0);
      t.h = std::min(tile_cells_, g.height - y0);
      tiles_.push_back(t);
    }
  }
}

void SdlDebugDraw::uploadTile(Tile& t, const GridGeometry& g,
                              const std::vector<DebugColor>& pixels) {
  if (!t.texture) {
    // RGBA32 is the byte order r, g, b, a on every platform: DebugColor's layout.
    t.texture =
        SDL_CreateTexture(renderer_, SDL_PIXELFORMAT_RGBA32, SDL_TEXTUREACCESS_STREAMING, t.w, t.h);
    if (!t.texture) return;
    SDL_SetTextureScaleMode(t.texture, SDL_ScaleModeNearest);
    SDL_SetTextureBlendMode(t.texture, SDL_BLENDMODE_NONE);
  }
  void* data = nullptr;
  int pitch = 0;
  if (SDL_LockTexture(t.texture, nullptr, &data, &pitch) != 0) return;
  // Grid row 0 is at the bottom, texture row 0 at the top: copy the rows upside down.
  auto* dst = static_cast<unsigned char*>(data);
  for (int r = 0; r < t.h; ++r) {
    const std::size_t gy = static_cast<std::size_t>(t.y0 + t.h - 1 - r);
    std::memcpy(dst + static_cast<std::size_t>(r) * static_cast<std::size_t>(pitch),
                &pixels[gy * static_cast<std::size_t>(g.width) + static_cast<std::size_t>(t.x0)],
                static_cast<std::size_t>(t.w) * sizeof(DebugColor));
  }
  SDL_UnlockTexture(t.texture);
  uploaded_cells_ += static_cast<std::uint64_t>(t.w) * static_cast<std::uint64_t>(t.h);
}

void SdlDebugDraw::raster(const GridGeometry& g, const std::vector<DebugColor>& pixels,
                          std::uint64_t version) {
  static_assert(sizeof(DebugColor) == 4, "DebugColor must be 4 packed bytes");
  if (pixels.size() != g.size() || g.size() == 0) return;
  if (!(g == tiles_geometry_) || tiles_.empty()) resetTiles(g);
  // The cells in view, widened to whole cells.
  const PixelRect& vp = view_.viewport;
  const Vec2 lo = view_.screenToWorld({vp.x, vp.y + vp.h});
  const Vec2 hi = view_.screenToWorld({vp.x + vp.w, vp.y});
  const auto cellFloor = [](double v) {
    return static_cast<int>(std::clamp(std::floor(v), -1.0, 1e9));
  };
  const int vx0 = std::max(0, cellFloor((lo.x - g.origin_x) / g.resolution));
  const int vy0 = std::max(0, cellFloor((lo.y - g.origin_y) / g.resolution));
  const int vx1 = std::min(g.width, cellFloor((hi.x - g.origin_x) / g.resolution) + 1);
  const int vy1 = std::min(g.height, cellFloor((hi.y - g.origin_y) / g.resolution) + 1);
  if (vx0 >= vx1 || vy0 >= vy1) return;
  for (Tile& t : tiles_) {
    const int cx0 = std::max(vx0, t.x0), cx1 = std::min(vx1, t.x0 + t.w);
    const int cy0 = std::max(vy0, t.y0), cy1 = std::min(vy1, t.y0 + t.h);
    if (cx0 >= cx1 || cy0 >= cy1) continue;
    if (!t.uploaded || t.version != version) {
      uploadTile(t, g, pixels);
      t.version = version;
      t.uploaded = t.texture != nullptr;
    }
    if (!t.texture) continue;
    // Only the visible cells are copied, so the scaled blit never works on off-screen pixels
    // and the cell edges stay exactly where the vector layers expect them.
    const SDL_Rect src{cx0 - t.x0, (t.y0 + t.h) - cy1, cx1 - cx0, cy1 - cy0};
    const Vec2 tl =
        view_.worldToScreen({g.origin_x + cx0 * g.resolution, g.origin_y + cy1 * g.resolution});
    const Vec2 br =
        view_.worldToScreen({g.origin_x + cx1 * g.resolution, g.origin_y + cy0 * g.resolution});
    const SDL_FRect dst{static_cast<float>(tl.x), static_cast<float>(tl.y),
                        static_cast<float>(br.x - tl.x), static_cast<float>(br.y - tl.y)};
    SDL_RenderCopyF(renderer_, t.texture, &src, &dst);
  }
}

void SdlDebugDraw::pushQuad(Vec2 a, Vec2 b, Vec2 c, Vec2 d, DebugColor color) {
  const SDL_Color k = toSdl(color);
  vertices_.push_back(vertex(a, k));
  vertices_.push_back(vertex(b, k));
  vertices_.push_back(vertex(c, k));
  vertices_.push_back(vertex(a, k));
  vertices_.push_back(vertex(c, k));
  vertices_.push_back(vertex(d, k));
}

void SdlDebugDraw::flushTriangles() {
  if (vertices_.empty()) return;
  // Untextured geometry blends with the renderer's draw blend mode.
  SDL_SetRenderDrawBlendMode(renderer_, SDL_BLENDMODE_BLEND);
  SDL_RenderGeometry(renderer_, nullptr, vertices_.data(), static_cast<int>(vertices_.size()),
                     nullptr, 0);
  vertices_.clear();
}

void SdlDebugDraw::polyline(const std::vector<Vec2>& pts, DebugColor color, float width_px) {
  if (pts.size() < 2) return;
  const double half = 0.5 * std::max(1.0f, width_px);
  const PixelRect& vp = view_.viewport;
  // Screen-space thinning: a point closer than a pixel to the last one kept adds nothing.
  Vec2 prev = view_.worldToScreen(pts.front());
  for (std::size_t i = 1; i < pts.size(); ++i) {
    const Vec2 cur = view_.worldToScreen(pts[i]);
    const double dx = cur.x - prev.x, dy = cur.y - prev.y;
    const double len = std::hypot(dx, dy);
    if (len < 1.0 && i + 1 < pts.size()) continue;
    const bool off = (prev.x < vp.x - half && cur.x < vp.x - half) ||
                     (prev.y < vp.y - half && cur.y < vp.y - half) ||
                     (prev.x > vp.x + vp.w + half && cur.x > vp.x + vp.w + half) ||
                     (prev.y > vp.y + vp.h + half && cur.y > vp.y + vp.h + half);
    if (!off && len > 1e-9) {
      // Extend each segment by half the width so that joints leave no notch.
      const double ux = dx / len * half, uy = dy / len * half;
      const Vec2 a{prev.x - ux, prev.y - uy}, b{cur.x + ux, cur.y + uy};
      pushQuad({a.x - uy, a.y + ux}, {b.x - uy, b.y + ux}, {b.x + uy, b.y - ux},
               {a.x + uy, a.y - ux}, color);
    }
    prev = cur;
  }
  flushTriangles();
}

void SdlDebugDraw::circle(Vec2 center, double radius_m, DebugColor color, bool filled) {
  const Vec2 c = view_.worldToScreen(center);
  const double rp = std::max(1.0, radius_m * view_.pixels_per_m);
  const int n = std::clamp(static_cast<int>(rp), 12, 96);
  const SDL_Color k = toSdl(color);
  const double ring = 1.5;
  for (int i = 0; i < n; ++i) {
    const double a0 = 2.0 * std::numbers::pi * i / n, a1 = 2.0 * std::numbers::pi * (i + 1) / n;
    const Vec2 p0{c.x + rp * std::cos(a0), c.y - rp * std::sin(a0)};
    const Vec2 p1{c.x + rp * std::cos(a1), c.y - rp * std::sin(a1)};
    if (filled) {
      vertices_.push_back(vertex(c, k));
      vertices_.push_back(vertex(p0, k));
      vertices_.push_back(vertex(p1, k));
    } else {
      const double ri = std::max(0.0, rp - ring);
      const Vec2 q0{c.x + ri * std::cos(a0), c.y - ri * std::sin(a0)};
      const Vec2 q1{c.x + ri * std::cos(a1), c.y - ri * std::sin(a1)};
      pushQuad(q0, p0, p1, q1, color);
    }
  }
  flushTriangles();
}

void SdlDebugDraw::points(const std::vector<Vec2>& pts, DebugColor color, float size_px) {
  const double h = 0.5 * std::max(1.0f, size_px);
  const PixelRect& vp = view_.viewport;
  for (const Vec2& p : pts) {
    const Vec2 s = view_.worldToScreen(p);
    if (s.x < vp.x - h || s.y < vp.y - h || s.x > vp.x + vp.w + h || s.y > vp.y + vp.h + h)
      continue;
    pushQuad({s.x - h, s.y - h}, {s.x + h, s.y - h}, {s.x + h, s.y + h}, {s.x - h, s.y + h}, color);
  }
  flushTriangles();
}

}  // namespace exsim
