#pragma once

// Reference paths and constants shared by the robot tests.
#include <numbers>

#include "planning/reference_path.h"

namespace exsim::robot_test {

inline constexpr double kPi = std::numbers::pi;

/// A straight path of 'len' metres from the origin along +x.
inline ReferencePath straight(double len) {
  ReferencePath p;
  p.lineTo({0, 0}, {len, 0});
  return p;
}

/// A full circle of radius r through the origin, heading +x, centre (0, r), counter-clockwise.
inline ReferencePath circle(double r) {
  ReferencePath p;
  p.append({{0, 0}, 0.0, 1.0 / r, 2.0 * kPi * r});
  return p;
}

}  // namespace exsim::robot_test
