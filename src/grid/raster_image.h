#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace exsim {

/// A decoded image file: samples interleaved per pixel, row 0 at the top (file order).
struct RasterImage {
  /// Pixels per row. [Limit: > 0]
  int width = 0;
  /// Rows. [Limit: > 0]
  int height = 0;
  /// 1 gray, 2 gray+alpha, 3 RGB, 4 RGBA.
  int channels = 1;
  /// Largest sample value (255 for 8-bit, 65535 for 16-bit, or a PGM's maxval).
  std::uint32_t maxval = 255;
  /// width * height * channels samples, row-major from the top-left pixel.
  std::vector<std::uint16_t> samples;

  /// True if the last channel is alpha (2 or 4 channels).
  bool hasAlpha() const { return channels == 2 || channels == 4; }
  /// Sample 'c' of pixel (x, y), y counted from the top row.
  std::uint16_t sample(int x, int y, int c) const {
    return samples[(static_cast<std::size_t>(y) * static_cast<std::size_t>(width) +
                    static_cast<std::size_t>(x)) *
                       static_cast<std::size_t>(channels) +
                   static_cast<std::size_t>(c)];
  }
};

/// Width and height of an image file, read from its header only.
struct RasterSize {
  int width = 0;
  int height = 0;
};

/// Reads a binary (P5) or ASCII (P2) PGM, 8- or 16-bit; strict: throws InputError naming
/// 'path' on a bad header, a sample above maxval, truncated or trailing data, a 0x0 image,
/// or more than 'max_cells' pixels (checked before allocating).
RasterImage readPgm(const std::string& path, std::size_t max_cells);

/// Reads a PNG of any colour type (palette expanded to RGB), 8- or 16-bit; throws
/// InputError naming 'path' on any libpng error or more than 'max_cells' pixels.
RasterImage readPng(const std::string& path, std::size_t max_cells);

/// Reads a PGM or PNG, chosen by the file's signature bytes (not its extension).
RasterImage readRasterImage(const std::string& path, std::size_t max_cells);

/// Reads only the header of a PGM or PNG; throws InputError like readRasterImage.
RasterSize readRasterSize(const std::string& path);

/// Writes an 8-bit binary PGM (P5) from 'pixels' (row 0 at the top); throws InputError.
void writePgm(const std::string& path, int width, int height,
              const std::vector<std::uint8_t>& pixels);

}  // namespace exsim
