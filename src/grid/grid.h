#pragma once

#include <utility>
#include <vector>

#include "grid/grid_geometry.h"
#include "grid/large_vector.h"

namespace exsim {

/// A dense grid of T over a GridGeometry: flat storage, index = y * width + x, y up.
template <typename T>
class Grid {
 public:
  Grid() = default;
  explicit Grid(const GridGeometry& geometry, T fill = T{})
      : geometry_(geometry), cells_(largeVector(geometry.size(), fill)) {}
  /// A grid over 'geometry' holding 'cells' (one per cell, row-major).
  Grid(const GridGeometry& geometry, std::vector<T>&& cells)
      : geometry_(geometry), cells_(std::move(cells)) {}

  const GridGeometry& geometry() const { return geometry_; }
  int width() const { return geometry_.width; }
  int height() const { return geometry_.height; }
  std::size_t size() const { return cells_.size(); }
  bool contains(Cell c) const { return geometry_.contains(c); }

  T& operator[](std::size_t i) { return cells_[i]; }
  const T& operator[](std::size_t i) const { return cells_[i]; }
  T& at(Cell c) { return cells_[geometry_.index(c)]; }
  const T& at(Cell c) const { return cells_[geometry_.index(c)]; }

  std::vector<T>& data() { return cells_; }
  const std::vector<T>& data() const { return cells_; }

  friend bool operator==(const Grid&, const Grid&) = default;

 private:
  GridGeometry geometry_;
  std::vector<T> cells_;
};

/// The world: every cell Free or Occupied (never Unknown after loading).
using TruthMap = Grid<CellState>;

}  // namespace exsim
