#pragma once

// exsim.GoalContext: the C++ GoalContext of one decision as Python sees it. Valid only during
// the choose() call it is passed to; afterwards every access raises.

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <cstdint>
#include <vector>

#include "strategy/goal_selector.h"

namespace exsim::py {

namespace pyb = pybind11;

/// One valid frontier region (exsim.FrontierRegion).
struct PyRegion {
  int id = 0;
  std::size_t size = 0;
  pyb::tuple centroid;
  pyb::tuple nearest_cell;
  std::vector<std::uint32_t> flat;
  int width = 0;
  /// The cells as an N x 2 int32 array of (i, j).
  pyb::array_t<std::int32_t> cells() const;
};

/// Makes the Python regions of 'infos' on a grid 'width' cells wide.
pyb::list makeRegions(const std::vector<FrontierRegionInfo>& infos, int width);

class PyContext {
 public:
  explicit PyContext(GoalContext* context) : c_(context) {}
  void invalidate() { c_ = nullptr; }
  GoalContext& ctx() const;
  /// The frontier regions, made once per decision.
  pyb::list regions();
  /// A read-only copy of the knowledge map, made once per decision.
  pyb::array knowledge();
  Cell cell(pyb::handle h) const;

 private:
  GoalContext* c_;
  pyb::object regions_;
  pyb::object knowledge_;
};

/// Registers FrontierRegion and GoalContext on 'm'.
void bindContext(pyb::module_& m);

}  // namespace exsim::py
