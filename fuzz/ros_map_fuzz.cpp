// A ROS map_server YAML and its image: the input is the YAML, a NUL byte, then the image
// file's bytes (saved as "img", which seeds name in their 'image' key).
#include <cstddef>
#include <cstdint>

#include "fuzz_support.h"
#include "grid/error.h"
#include "grid/map_io.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto parts = exsim_fuzz::splitParts(data, size, 2);
  const std::string yaml = exsim_fuzz::writeScratch("map.yaml", parts[0]);
  exsim_fuzz::writeScratch("img", parts[1]);
  try {
    const exsim::LoadedMap m = exsim::loadMap(yaml);
    if (m.truth.size() != m.truth.geometry().size()) std::abort();
  } catch (const exsim::InputError&) {
  }
  return 0;
}
