// A HouseExpo JSON map, rasterised at 1 cm (the loader's default). The polygon may
// legitimately describe a large area, so the cell limit is lowered to keep runs fast.
#include <cstddef>
#include <cstdint>
#include <cstdlib>

#include "fuzz_support.h"
#include "grid/error.h"
#include "grid/map_io.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path =
      exsim_fuzz::writeScratch("map.json", std::string(reinterpret_cast<const char*>(data), size));
  try {
    const exsim::RawMap m = exsim::loadHouseExpo(path, 0.0, std::size_t{1} << 22);
    if (m.cells.size() != m.geometry.size() || m.geometry.width <= 0 || m.geometry.height <= 0) {
      std::abort();
    }
  } catch (const exsim::InputError&) {
  }
  return 0;
}
