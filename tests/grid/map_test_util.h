#pragma once

// Helpers for the map tests: temporary folders, raw files, and tiny independent image writers
// and readers, so that expected values never come from the code under test.

#include <gtest/gtest.h>
#include <png.h>
#include <stdlib.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <vector>

#include "grid/error.h"
#include "support/file_io.h"
#include "support/temp_dir.h"

namespace exsim::test {

/// The shared scratch directory (tests/support/temp_dir.h).
struct TempDir : exsim_test::TempDir {
  TempDir() : exsim_test::TempDir("exsim_map_test") {}
};

using exsim_test::readFile;
using exsim_test::writeFile;

/// A binary PGM: header "P5\nW H\nMAXVAL\n" and the samples (1 or 2 bytes, big-endian).
inline std::string pgmBytes(int w, int h, unsigned maxval, const std::vector<unsigned>& samples) {
  std::string s =
      "P5\n" + std::to_string(w) + " " + std::to_string(h) + "\n" + std::to_string(maxval) + "\n";
  for (unsigned v : samples) {
    if (maxval > 255) s += static_cast<char>((v >> 8) & 0xff);
    s += static_cast<char>(v & 0xff);
  }
  return s;
}

/// A ROS map_server YAML with the given image and fields; 'extra' is appended verbatim.
inline std::string rosYaml(const std::string& image, const std::string& extra = "",
                           double occupied = 0.65, double free = 0.196, int negate = 0) {
  return "image: " + image +
         "\nresolution: 0.05\norigin: [0.0, 0.0, 0.0]\nnegate: " + std::to_string(negate) +
         "\noccupied_thresh: " + std::to_string(occupied) +
         "\nfree_thresh: " + std::to_string(free) + "\n" + extra;
}

/// Writes a PNG with libpng: 'color_type' a PNG_COLOR_TYPE_*, 8 or 16 bits, samples
/// interleaved per pixel from the top-left.
inline void writeTestPng(const std::string& path, int w, int h, int color_type, int bit_depth,
                         const std::vector<unsigned>& samples) {
  FILE* f = std::fopen(path.c_str(), "wb");
  ASSERT_NE(f, nullptr);
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png_create_info_struct(png);
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    std::fclose(f);
    FAIL() << "libpng write failed";
  }
  png_init_io(png, f);
  png_set_IHDR(png, info, static_cast<png_uint_32>(w), static_cast<png_uint_32>(h), bit_depth,
               color_type, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
               PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  const int channels = color_type == PNG_COLOR_TYPE_GRAY         ? 1
                       : color_type == PNG_COLOR_TYPE_GRAY_ALPHA ? 2
                       : color_type == PNG_COLOR_TYPE_RGB        ? 3
                                                                 : 4;
  const std::size_t bytes_per_sample = bit_depth == 16 ? 2 : 1;
  std::vector<unsigned char> row(static_cast<std::size_t>(w) * channels * bytes_per_sample);
  for (int y = 0; y < h; ++y) {
    for (int k = 0; k < w * channels; ++k) {
      const unsigned v = samples[static_cast<std::size_t>(y) * w * channels + k];
      if (bit_depth == 16) {
        row[2 * k] = static_cast<unsigned char>(v >> 8);
        row[2 * k + 1] = static_cast<unsigned char>(v & 0xff);
      } else {
        row[k] = static_cast<unsigned char>(v);
      }
    }
    png_write_row(png, row.data());
  }
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  std::fclose(f);
}

/// A tiny, independent reader of binary 8-bit PGMs (comments allowed in the header).
struct TestPgm {
  int width = 0, height = 0, maxval = 0;
  std::vector<unsigned char> pixels;  // row 0 at the top
};

inline TestPgm readTestPgm(const std::string& path) {
  const std::string b = readFile(path);
  TestPgm p;
  std::size_t i = 2;
  int fields[3] = {0, 0, 0};
  for (int& field : fields) {
    for (;;) {
      while (i < b.size() && std::isspace(static_cast<unsigned char>(b[i]))) ++i;
      if (i < b.size() && b[i] == '#') {
        while (i < b.size() && b[i] != '\n') ++i;
      } else {
        break;
      }
    }
    while (i < b.size() && std::isdigit(static_cast<unsigned char>(b[i])))
      field = field * 10 + (b[i++] - '0');
  }
  ++i;
  p.width = fields[0];
  p.height = fields[1];
  p.maxval = fields[2];
  p.pixels.assign(b.begin() + static_cast<std::ptrdiff_t>(i), b.end());
  return p;
}

/// Runs 'fn' and checks that it throws InputError whose message holds every 'parts' entry.
inline void expectInputError(const std::function<void()>& fn,
                             const std::vector<std::string>& parts) {
  try {
    fn();
    ADD_FAILURE() << "expected InputError";
  } catch (const InputError& e) {
    const std::string msg = e.what();
    for (const auto& p : parts) {
      EXPECT_NE(msg.find(p), std::string::npos) << "message '" << msg << "' lacks '" << p << "'";
    }
  } catch (const std::exception& e) {
    ADD_FAILURE() << "expected InputError, got another exception: " << e.what();
  }
}

}  // namespace exsim::test
