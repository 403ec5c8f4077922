#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "grid/grid.h"

namespace exsim {

/// An 8-bit RGB colour.
struct Rgb {
  std::uint8_t r = 0, g = 0, b = 0;
  friend bool operator==(const Rgb&, const Rgb&) = default;
};

/// A simple RGB raster, row 0 at the top (image convention).
class RgbImage {
 public:
  RgbImage() = default;
  RgbImage(int width, int height, Rgb fill = {255, 255, 255});
  int width() const { return width_; }
  int height() const { return height_; }
  Rgb& at(int x, int y) { return pixels_[static_cast<std::size_t>(y) * width_ + x]; }
  const Rgb& at(int x, int y) const { return pixels_[static_cast<std::size_t>(y) * width_ + x]; }
  /// Sets a pixel if it is inside the image.
  void set(int x, int y, Rgb c) {
    if (x >= 0 && y >= 0 && x < width_ && y < height_) at(x, y) = c;
  }
  const std::vector<Rgb>& pixels() const { return pixels_; }

 private:
  int width_ = 0, height_ = 0;
  std::vector<Rgb> pixels_;
};

/// Writes 'image' as an 8-bit RGB PNG, atomically (temp file, then rename); throws InputError.
void writePng(const std::string& path, const RgbImage& image);

/// Draws a grid of CellState (truth or knowledge) scaled to fit within max_side pixels:
/// free white, occupied black, unknown grey. Grid row 0 ends at the bottom of the image.
/// Returns the image and sets 'cells_per_pixel' (>= 1 when the grid is larger than max_side).
RgbImage drawStateGrid(const Grid<CellState>& grid, int max_side,
                       double* cells_per_pixel = nullptr);

}  // namespace exsim
