// A PGM file (P2 or P5, 8 or 16 bit), read whole and header only.
#include <cstddef>
#include <cstdint>
#include <cstdlib>

#include "fuzz_support.h"
#include "grid/error.h"
#include "grid/map_io.h"
#include "grid/raster_image.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path =
      exsim_fuzz::writeScratch("img.pgm", std::string(reinterpret_cast<const char*>(data), size));
  try {
    const exsim::RasterImage img = exsim::readPgm(path, exsim::kDefaultMaxCells);
    if (img.width <= 0 || img.height <= 0 || img.channels != 1 ||
        img.samples.size() != static_cast<std::size_t>(img.width) * img.height) {
      std::abort();
    }
    for (const auto s : img.samples) {
      if (s > img.maxval) std::abort();
    }
    const exsim::RasterSize sz = exsim::readRasterSize(path);
    if (sz.width != img.width || sz.height != img.height) std::abort();
  } catch (const exsim::InputError&) {
  }
  try {
    exsim::loadImageMap(path, 0.05);
  } catch (const exsim::InputError&) {
  }
  return 0;
}
