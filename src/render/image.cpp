#include "render/image.h"

#include <png.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "grid/error.h"

namespace exsim {

RgbImage::RgbImage(int width, int height, Rgb fill)
    : width_(width), height_(height), pixels_(static_cast<std::size_t>(width) * height, fill) {}

void writePng(const std::string& path, const RgbImage& image) {
  const std::string tmp = path + ".tmp";
  FILE* f = std::fopen(tmp.c_str(), "wb");
  if (!f) throw InputError(path + ": cannot open for writing");
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (!png || !info || setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    std::fclose(f);
    std::remove(tmp.c_str());
    throw InputError(path + ": failed to write PNG");
  }
  png_init_io(png, f);
  png_set_IHDR(png, info, static_cast<png_uint_32>(image.width()),
               static_cast<png_uint_32>(image.height()), 8, PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  for (int y = 0; y < image.height(); ++y) {
    png_write_row(png, reinterpret_cast<png_const_bytep>(
                           &image.pixels()[static_cast<std::size_t>(y) * image.width()]));
  }
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  if (std::fclose(f) != 0) throw InputError(path + ": failed to write PNG");
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) throw InputError(path + ": cannot rename temporary file: " + ec.message());
}

RgbImage drawStateGrid(const Grid<CellState>& grid, int max_side, double* cells_per_pixel) {
  const int side = std::max(grid.width(), grid.height());
  const double scale = side > max_side ? static_cast<double>(side) / max_side : 1.0;
  const int w = std::max(1, static_cast<int>(std::ceil(grid.width() / scale)));
  const int h = std::max(1, static_cast<int>(std::ceil(grid.height() / scale)));
  RgbImage img(w, h, {128, 128, 128});
  // Occupied wins when several cells share a pixel, so thin walls stay visible.
  std::vector<std::uint8_t> best(static_cast<std::size_t>(w) * h, 0);
  for (int y = 0; y < grid.height(); ++y) {
    const int py = h - 1 - std::min(h - 1, static_cast<int>(y / scale));
    for (int x = 0; x < grid.width(); ++x) {
      const int px = std::min(w - 1, static_cast<int>(x / scale));
      const CellState s = grid.at({x, y});
      const std::uint8_t rank = s == CellState::Occupied ? 3 : s == CellState::Free ? 1 : 2;
      std::uint8_t& b = best[static_cast<std::size_t>(py) * w + px];
      if (rank > b) {
        b = rank;
        img.at(px, py) = s == CellState::Occupied ? Rgb{0, 0, 0}
                         : s == CellState::Free   ? Rgb{255, 255, 255}
                                                  : Rgb{160, 160, 160};
      }
    }
  }
  if (cells_per_pixel) *cells_per_pixel = scale;
  return img;
}

}  // namespace exsim
