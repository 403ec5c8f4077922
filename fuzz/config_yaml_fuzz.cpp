// A config file (what --config reads); whatever loads must print and load back the same.
#include <cstddef>
#include <cstdint>

#include "config_roundtrip.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  exsim::SimConfig config;
  try {
    exsim::loadConfigYaml(config, text, "fuzz.yaml");
  } catch (const exsim::InputError&) {
    return 0;
  }
  exsim_fuzz::checkConfigRoundTrip(config);
  try {
    config.validate();
  } catch (const exsim::InputError&) {
  }
  return 0;
}
