// An experiment file (exsim bench FILE), and the copy bench saves as experiment.yaml.
#include <cstddef>
#include <cstdint>

#include "experiment/experiment.h"
#include "experiment/report.h"
#include "fuzz_support.h"
#include "grid/error.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  const std::string path = exsim_fuzz::writeScratch("experiment.yaml", text);
  try {
    const exsim::ExperimentSpec spec = exsim::loadExperiment(path);
    if (spec.maps.empty() || spec.strategies.empty() || spec.starts < 1) std::abort();
    exsim::experimentFileCopy(spec, text);
  } catch (const exsim::InputError&) {
  }
  return 0;
}
