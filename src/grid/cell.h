#pragma once

#include <cmath>
#include <cstdint>

namespace exsim {

/// A grid cell: column x, row y, row 0 at the bottom (world y up).
struct Cell {
  int x = 0;
  int y = 0;
  friend bool operator==(const Cell&, const Cell&) = default;
};

/// A point in the world frame, metres.
struct Vec2 {
  double x = 0.0;
  double y = 0.0;
  friend bool operator==(const Vec2&, const Vec2&) = default;
};

/// A planar pose in the world frame: position in metres, heading in radians CCW from +x.
struct Pose2 {
  double x = 0.0;
  double y = 0.0;
  double theta = 0.0;
  friend bool operator==(const Pose2&, const Pose2&) = default;
};

/// Wraps an angle to (-pi, pi].
inline double wrapAngle(double a) {
  a = std::remainder(a, 2.0 * M_PI);
  return a <= -M_PI ? a + 2.0 * M_PI : a;
}

/// What a cell holds, in the ground truth (only Free/Occupied) and in the knowledge map.
enum class CellState : std::uint8_t { Unknown = 0, Free = 1, Occupied = 2 };

}  // namespace exsim
