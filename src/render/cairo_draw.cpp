#include "render/cairo_draw.h"

#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace exsim {

namespace {

bool isDark(DebugColor c) {
  return 0.299 * c.r + 0.587 * c.g + 0.114 * c.b < 80.0;
}

void setColor(cairo_t* cr, DebugColor c) {
  cairo_set_source_rgba(cr, c.r / 255.0, c.g / 255.0, c.b / 255.0, c.a / 255.0);
}

}  // namespace

std::vector<DebugColor> shrinkRaster(const std::vector<DebugColor>& px, int w, int h, int block,
                                     int* out_w, int* out_h) {
  block = std::max(1, block);
  const int ow = (w + block - 1) / block, oh = (h + block - 1) / block;
  const std::size_t n = static_cast<std::size_t>(ow) * static_cast<std::size_t>(oh);
  std::vector<std::uint32_t> sum_r(n, 0), sum_g(n, 0), sum_b(n, 0), count(n, 0);
  // 2 = a dark colour was kept, 0 = none yet. (Frontier colours are not preferred: at 1 cm
  // every sliver between two beams is a frontier, and a block rule that kept them would paint
  // the whole explored area green.)
  std::vector<std::uint8_t> rank(n, 0);
  std::vector<DebugColor> kept(n);
  for (int y = 0; y < h; ++y) {
    const std::size_t row = static_cast<std::size_t>(y / block) * static_cast<std::size_t>(ow);
    const DebugColor* src = px.data() + static_cast<std::size_t>(y) * static_cast<std::size_t>(w);
    for (int x = 0; x < w; ++x) {
      const std::size_t o = row + static_cast<std::size_t>(x / block);
      const DebugColor c = src[x];
      sum_r[o] += c.r;
      sum_g[o] += c.g;
      sum_b[o] += c.b;
      ++count[o];
      if (rank[o] < 2) {
        const std::uint8_t r = isDark(c) ? 2 : 0;
        if (r > rank[o]) {
          rank[o] = r;
          kept[o] = c;
        }
      }
    }
  }
  std::vector<DebugColor> out(n);
  for (std::size_t i = 0; i < n; ++i) {
    if (rank[i] > 0) {
      out[i] = kept[i];
    } else if (count[i] > 0) {
      out[i] = {static_cast<std::uint8_t>(sum_r[i] / count[i]),
                static_cast<std::uint8_t>(sum_g[i] / count[i]),
                static_cast<std::uint8_t>(sum_b[i] / count[i]), 255};
    }
  }
  if (out_w) *out_w = ow;
  if (out_h) *out_h = oh;
  return out;
}

struct CairoDraw::Impl {
  cairo_surface_t* surface = nullptr;
  cairo_t* cr = nullptr;
  // The last raster, converted to a Cairo surface (row 0 at the top).
  cairo_surface_t* raster = nullptr;
  std::uint64_t raster_version = 0;
  bool has_raster = false;
  int raster_block = 1;
  GridGeometry raster_geometry;
};

CairoDraw::CairoDraw(int width_px, int height_px, ViewRect view)
    : impl_(new Impl), width_(std::max(1, width_px)), height_(std::max(1, height_px)), view_(view) {
  impl_->surface = cairo_image_surface_create(CAIRO_FORMAT_RGB24, width_, height_);
  impl_->cr = cairo_create(impl_->surface);
  const double vw = std::max(1e-9, view.x1 - view.x0), vh = std::max(1e-9, view.y1 - view.y0);
  scale_ = std::min(width_ / vw, height_ / vh);
  off_x_ = 0.5 * (width_ - scale_ * vw);
  off_y_ = 0.5 * (height_ - scale_ * vh);
}

CairoDraw::~CairoDraw() {
  if (impl_->raster) cairo_surface_destroy(impl_->raster);
  cairo_destroy(impl_->cr);
  cairo_surface_destroy(impl_->surface);
  delete impl_;
}

Vec2 CairoDraw::toPixel(Vec2 p) const {
  return {off_x_ + (p.x - view_.x0) * scale_, height_ - off_y_ - (p.y - view_.y0) * scale_};
}

void CairoDraw::clear(DebugColor color) {
  cairo_save(impl_->cr);
  cairo_set_source_rgb(impl_->cr, color.r / 255.0, color.g / 255.0, color.b / 255.0);
  cairo_paint(impl_->cr);
  cairo_restore(impl_->cr);
}

void CairoDraw::raster(const GridGeometry& g, const std::vector<DebugColor>& pixels,
                       std::uint64_t version) {
  if (g.width <= 0 || g.height <= 0 || pixels.size() < g.size()) return;
  cairo_t* cr = impl_->cr;
  const double cell_px = g.resolution * scale_;
  // Shrink by whole blocks until one raster pixel covers at least one frame pixel, so that
  // the dark-wins rule (not a filter) decides what a frame pixel shows.
  const int block = cell_px < 1.0 ? static_cast<int>(std::ceil(1.0 / cell_px - 1e-9)) : 1;
  const bool same = impl_->has_raster && impl_->raster_version == version &&
                    impl_->raster_block == block && impl_->raster_geometry.width == g.width &&
                    impl_->raster_geometry.height == g.height;
  if (!same) {
    int w = g.width, h = g.height;
    std::vector<DebugColor> shrunk;
    const std::vector<DebugColor>* src = &pixels;
    if (block > 1) {
      shrunk = shrinkRaster(pixels, g.width, g.height, block, &w, &h);
      src = &shrunk;
    }
    if (impl_->raster) cairo_surface_destroy(impl_->raster);
    impl_->raster = cairo_image_surface_create(CAIRO_FORMAT_RGB24, w, h);
    cairo_surface_flush(impl_->raster);
    unsigned char* data = cairo_image_surface_get_data(impl_->raster);
    const int stride = cairo_image_surface_get_stride(impl_->raster);
    for (int y = 0; y < h; ++y) {
      // Raster row 0 is the bottom of the world; surface row 0 is the top.
      auto* row =
          reinterpret_cast<std::uint32_t*>(data + static_cast<std::ptrdiff_t>(h - 1 - y) * stride);
      const DebugColor* s = src->data() + static_cast<std::size_t>(y) * static_cast<std::size_t>(w);
      for (int x = 0; x < w; ++x)
        row[x] = (std::uint32_t{s[x].r} << 16) | (std::uint32_t{s[x].g} << 8) | s[x].b;
    }
    cairo_surface_mark_dirty(impl_->raster);
    impl_->has_raster = true;
    impl_->raster_version = version;
    impl_->raster_block = block;
    impl_->raster_geometry = g;
  }
  const int sw = cairo_image_surface_get_width(impl_->raster);
  const int sh = cairo_image_surface_get_height(impl_->raster);
  const double px_per_texel = cell_px * block;
  const Vec2 top_left = toPixel({g.origin_x, g.origin_y + g.heightM()});
  cairo_save(cr);
  cairo_translate(cr, top_left.x, top_left.y);
  // The last block may cover cells past the grid; the surface spans sw * block cells.
  cairo_scale(cr, px_per_texel, px_per_texel);
  cairo_translate(cr, 0, g.height / static_cast<double>(block) - sh);
  cairo_set_source_surface(cr, impl_->raster, 0, 0);
  cairo_pattern_set_filter(cairo_get_source(cr),
                           px_per_texel >= 1.0 ? CAIRO_FILTER_NEAREST : CAIRO_FILTER_GOOD);
  cairo_rectangle(cr, 0, 0, sw, sh);
  cairo_fill(cr);
  cairo_restore(cr);
}

void CairoDraw::polyline(const std::vector<Vec2>& pts, DebugColor color, float width_px) {
  if (pts.size() < 2) return;
  cairo_t* cr = impl_->cr;
  const Vec2 p0 = toPixel(pts[0]);
  cairo_move_to(cr, p0.x, p0.y);
  for (std::size_t i = 1; i < pts.size(); ++i) {
    const Vec2 p = toPixel(pts[i]);
    cairo_line_to(cr, p.x, p.y);
  }
  setColor(cr, color);
  cairo_set_line_width(cr, width_px);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
  cairo_stroke(cr);
}

void CairoDraw::circle(Vec2 center, double radius_m, DebugColor color, bool filled) {
  cairo_t* cr = impl_->cr;
  const Vec2 c = toPixel(center);
  // At least a few pixels, so the robot stays visible on a big map.
  const double r = std::max(filled ? 2.5 : 3.0, radius_m * scale_);
  cairo_new_sub_path(cr);
  cairo_arc(cr, c.x, c.y, r, 0, 2 * std::numbers::pi);
  setColor(cr, color);
  if (filled) {
    cairo_fill(cr);
  } else {
    cairo_set_line_width(cr, 1.5);
    cairo_stroke(cr);
  }
}

void CairoDraw::points(const std::vector<Vec2>& pts, DebugColor color, float size_px) {
  cairo_t* cr = impl_->cr;
  const double h = 0.5 * std::max(1.0f, size_px);
  for (const auto& p : pts) {
    const Vec2 q = toPixel(p);
    cairo_rectangle(cr, q.x - h, q.y - h, 2 * h, 2 * h);
  }
  setColor(cr, color);
  cairo_fill(cr);
}

void CairoDraw::overlayText(const std::vector<std::string>& lines, double font_px) {
  if (lines.empty()) return;
  cairo_t* cr = impl_->cr;
  cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, font_px);
  cairo_font_extents_t fe;
  cairo_font_extents(cr, &fe);
  double w = 0;
  for (const auto& l : lines) {
    cairo_text_extents_t e;
    cairo_text_extents(cr, l.c_str(), &e);
    w = std::max(w, e.x_advance);
  }
  const double pad = 0.5 * font_px, line_h = fe.height;
  cairo_rectangle(cr, pad, pad, w + 2 * pad, line_h * static_cast<double>(lines.size()) + pad);
  cairo_set_source_rgba(cr, 1, 1, 1, 0.78);
  cairo_fill(cr);
  cairo_set_source_rgb(cr, 0.05, 0.05, 0.05);
  for (std::size_t i = 0; i < lines.size(); ++i) {
    cairo_move_to(cr, 2 * pad, pad + fe.ascent + 0.25 * pad + line_h * static_cast<double>(i));
    cairo_show_text(cr, lines[i].c_str());
  }
}

void CairoDraw::copyRgb(std::vector<std::uint8_t>& out) const {
  cairo_surface_flush(impl_->surface);
  const unsigned char* data = cairo_image_surface_get_data(impl_->surface);
  const int stride = cairo_image_surface_get_stride(impl_->surface);
  out.resize(static_cast<std::size_t>(width_) * static_cast<std::size_t>(height_) * 3);
  std::uint8_t* o = out.data();
  for (int y = 0; y < height_; ++y) {
    const auto* row =
        reinterpret_cast<const std::uint32_t*>(data + static_cast<std::ptrdiff_t>(y) * stride);
    for (int x = 0; x < width_; ++x) {
      const std::uint32_t v = row[x];
      *o++ = static_cast<std::uint8_t>(v >> 16);
      *o++ = static_cast<std::uint8_t>(v >> 8);
      *o++ = static_cast<std::uint8_t>(v);
    }
  }
}

RgbImage CairoDraw::image() const {
  std::vector<std::uint8_t> rgb;
  copyRgb(rgb);
  RgbImage img(width_, height_);
  for (int y = 0; y < height_; ++y) {
    for (int x = 0; x < width_; ++x) {
      const std::size_t i =
          (static_cast<std::size_t>(y) * static_cast<std::size_t>(width_) + x) * 3;
      img.at(x, y) = {rgb[i], rgb[i + 1], rgb[i + 2]};
    }
  }
  return img;
}

}  // namespace exsim
