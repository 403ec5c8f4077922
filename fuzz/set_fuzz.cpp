// --set strings, one per line, applied in order; the result must print and load back.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "config_roundtrip.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::vector<std::string> settings(1);
  for (std::size_t i = 0; i < size; ++i) {
    if (data[i] == '\n') {
      settings.emplace_back();
    } else {
      settings.back().push_back(static_cast<char>(data[i]));
    }
  }
  exsim::SimConfig config;
  try {
    exsim::applySettings(config, settings);
  } catch (const exsim::InputError&) {
    return 0;
  }
  exsim_fuzz::checkConfigRoundTrip(config);
  return 0;
}
