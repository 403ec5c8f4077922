#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "render/image.h"
#include "sim/debug_draw.h"

namespace exsim {

/// The world rectangle a frame shows. [Units: m]
struct ViewRect {
  double x0 = 0.0, y0 = 0.0, x1 = 1.0, y1 = 1.0;
};

/// A DebugDraw onto an anti-aliased Cairo frame of width x height pixels showing 'view' at
/// one scale on both axes (centred, letterboxed): the video renderer's canvas. Rasters
/// larger than the frame are shrunk block by block, a dark cell (a wall) winning over the
/// block's mean colour, so walls stay visible at any scale. A raster passed again with the same
/// version is not converted again.
class CairoDraw final : public DebugDraw {
 public:
  CairoDraw(int width_px, int height_px, ViewRect view);
  ~CairoDraw() override;
  CairoDraw(const CairoDraw&) = delete;
  CairoDraw& operator=(const CairoDraw&) = delete;

  int width() const { return width_; }
  int height() const { return height_; }
  /// Pixels per metre.
  double scale() const { return scale_; }
  /// The pixel position of world point 'p' (row 0 at the top).
  Vec2 toPixel(Vec2 p) const;

  /// Fills the whole frame with 'color'.
  void clear(DebugColor color);
  void raster(const GridGeometry& geometry, const std::vector<DebugColor>& pixels,
              std::uint64_t version) override;
  void polyline(const std::vector<Vec2>& points, DebugColor color, float width_px) override;
  void circle(Vec2 center, double radius_m, DebugColor color, bool filled) override;
  void points(const std::vector<Vec2>& points, DebugColor color, float size_px) override;
  /// Lines of text in a translucent box at the top-left corner. [Units: px]
  void overlayText(const std::vector<std::string>& lines, double font_px);

  /// The frame as packed RGB bytes, row 0 at the top (ffmpeg's rawvideo rgb24), into 'out'.
  void copyRgb(std::vector<std::uint8_t>& out) const;
  /// The frame as an image.
  RgbImage image() const;

 private:
  struct Impl;
  Impl* impl_;
  int width_, height_;
  double scale_ = 1.0, off_x_ = 0.0, off_y_ = 0.0;
  ViewRect view_;
};

/// Shrinks a raster of w x h colours (row 0 at the bottom, as DebugDraw rasters) by an
/// integer 'block' into ceil(w / block) x ceil(h / block) colours (same row order), with the
/// rule of CairoDraw: the first dark colour (luminance < 80) met in a block wins, else the
/// block's mean colour.
std::vector<DebugColor> shrinkRaster(const std::vector<DebugColor>& pixels, int w, int h, int block,
                                     int* out_w, int* out_h);

}  // namespace exsim
