#pragma once

// Test worlds: walled rooms, occupied boxes, and a walled grid with random rectangles.
#include <algorithm>
#include <random>

#include "grid/grid.h"

namespace exsim_test {

/// lo + (hi - lo) u for u uniform in [0, 1) from 'rng'.
inline double uniformIn(std::mt19937_64& rng, double lo, double hi) {
  return lo + (hi - lo) * std::uniform_real_distribution<double>(0.0, 1.0)(rng);
}

/// A free w x h grid of cells of 'res' metres with its border cells occupied.
inline exsim::TruthMap walledRoom(int w, int h, double res) {
  using exsim::CellState;
  exsim::TruthMap t(exsim::GridGeometry{res, 0, 0, w, h}, CellState::Free);
  for (int x = 0; x < w; ++x) t.at({x, 0}) = t.at({x, h - 1}) = CellState::Occupied;
  for (int y = 0; y < h; ++y) t.at({0, y}) = t.at({w - 1, y}) = CellState::Occupied;
  return t;
}

/// Occupies the cells [x0, x1] x [y0, y1] of 't'.
inline void occupyBox(exsim::TruthMap& t, int x0, int y0, int x1, int y1) {
  for (int y = y0; y <= y1; ++y)
    for (int x = x0; x <= x1; ++x) t.at({x, y}) = exsim::CellState::Occupied;
}

/// Occupies 'count' boxes drawn from 'rng': the lower-left corner uniform in
/// [margin, size - max_side) along each axis, then the cells each side adds uniform in
/// [0, max_side), y first; every box stays inside the grid, off its last row and column
/// (occupyBox does not clip).
inline void occupyRandomBoxes(exsim::TruthMap& t, std::mt19937_64& rng, int count, int max_side,
                              int margin = 0) {
  const auto below = [&](int n) { return static_cast<int>(rng() % static_cast<unsigned>(n)); };
  for (int k = 0; k < count; ++k) {
    const int x = margin + below(t.width() - margin - max_side);
    const int y = margin + below(t.height() - margin - max_side);
    const int y1 = y + below(max_side);
    const int x1 = x + below(max_side);
    occupyBox(t, x, y, x1, y1);
  }
}

/// A free grid of 'geometry' with its border cells occupied and 'rects' occupied rectangles:
/// corners uniform in [corner_lo, corner_hi) cells, sides in [side_lo, side_hi) cells (clipped
/// to the grid's inside).
inline exsim::TruthMap walledRandomRectangles(std::mt19937_64& rng,
                                              const exsim::GridGeometry& geometry, int rects,
                                              double corner_lo, double corner_hi, double side_lo,
                                              double side_hi) {
  using exsim::CellState;
  exsim::TruthMap truth(geometry, CellState::Free);
  const int w = geometry.width, h = geometry.height;
  for (int x = 0; x < w; ++x) truth.at({x, 0}) = truth.at({x, h - 1}) = CellState::Occupied;
  for (int y = 0; y < h; ++y) truth.at({0, y}) = truth.at({w - 1, y}) = CellState::Occupied;
  for (int k = 0; k < rects; ++k) {
    const int x0 = static_cast<int>(uniformIn(rng, corner_lo, corner_hi));
    const int y0 = static_cast<int>(uniformIn(rng, corner_lo, corner_hi));
    const int sx = static_cast<int>(uniformIn(rng, side_lo, side_hi));
    const int sy = static_cast<int>(uniformIn(rng, side_lo, side_hi));
    for (int y = y0; y < std::min(h - 1, y0 + sy); ++y)
      for (int x = x0; x < std::min(w - 1, x0 + sx); ++x) truth.at({x, y}) = CellState::Occupied;
  }
  return truth;
}

}  // namespace exsim_test
