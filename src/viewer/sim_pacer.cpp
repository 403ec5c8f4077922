#include "viewer/sim_pacer.h"

#include <algorithm>
#include <cmath>

namespace exsim {

std::int64_t SimPacer::ticksDue(double wall_dt_s, double speed) {
  // A frame longer than a quarter second (a stall, a dragged window) is not caught up.
  owed_s_ += std::clamp(wall_dt_s, 0.0, 0.25) * std::max(0.0, speed);
  // The epsilon keeps 1x from losing a tick to rounding when owed is a whole number of ticks.
  return static_cast<std::int64_t>(std::floor(owed_s_ / tick_s_ + 1e-9));
}

void SimPacer::ran(std::int64_t ticks, bool keep_rest) {
  owed_s_ = keep_rest ? std::max(0.0, owed_s_ - static_cast<double>(ticks) * tick_s_) : 0.0;
}

}  // namespace exsim
