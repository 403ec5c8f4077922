// A viewer input script (exsim view --operator --input-script FILE), parsed and replayed.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>

#include "grid/error.h"
#include "viewer/input_script.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const auto events = exsim::parseInputScript(text, "fuzz.keys");
    double last = 0.0;
    for (const auto& e : events) {
      if (!std::isfinite(e.time_s) || e.time_s < last || e.line < 1) std::abort();
      last = e.time_s;
    }
    exsim::InputScriptPlayer player(events);
    exsim::OperatorInput input;
    const std::size_t applied = player.applyDue(last, input);
    if (applied != events.size() || !player.done()) std::abort();
  } catch (const exsim::InputError&) {
  }
  return 0;
}
