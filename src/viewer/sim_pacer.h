#pragma once

#include <cstdint>

namespace exsim {

/// Decides how many simulation ticks a frame runs: at 'speed' times real time, the simulated
/// time owed grows by speed * wall time and is paid in whole ticks; what a frame cannot pay
/// within its budget is dropped, so a slow frame never snowballs into slower ones.
class SimPacer {
 public:
  /// 'tick_s' is the simulation's fixed tick. [Limit: > 0] [Units: s]
  explicit SimPacer(double tick_s) : tick_s_(tick_s) {}

  /// Adds 'wall_dt_s' of wall time at 'speed' (1 = real time) and returns the ticks now due.
  std::int64_t ticksDue(double wall_dt_s, double speed);
  /// Records that 'ticks' were run (<= the ticks due); the rest stays owed if 'keep_rest',
  /// else (the frame ran out of budget) all that is owed is dropped.
  void ran(std::int64_t ticks, bool keep_rest);
  /// Forgets the owed time (after a pause or a single step).
  void reset() { owed_s_ = 0.0; }
  /// Simulated time owed. [Units: s]
  double owed_s() const { return owed_s_; }

 private:
  double tick_s_;
  double owed_s_ = 0.0;
};

}  // namespace exsim
