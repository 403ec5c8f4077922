// A run directory as exsim report (and --resume) reads it back: run.json, timeline.csv and
// trajectory.csv, separated by NUL bytes in the input.
#include <cstddef>
#include <cstdint>

#include "experiment/experiment.h"
#include "experiment/report.h"
#include "fuzz_support.h"
#include "grid/error.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto parts = exsim_fuzz::splitParts(data, size, 3);
  exsim_fuzz::writeScratch("run.json", parts[0]);
  exsim_fuzz::writeScratch("timeline.csv", parts[1]);
  exsim_fuzz::writeScratch("trajectory.csv", parts[2]);
  try {
    const exsim::RunResult r = exsim::readRunResult(exsim_fuzz::scratchDir().string(), true);
    exsim::pathShape(r.trajectory, r.metrics.path_length_m);
  } catch (const exsim::InputError&) {
  }
  return 0;
}
