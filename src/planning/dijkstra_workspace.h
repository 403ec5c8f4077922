#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

namespace exsim {

/// Scaled integer step costs of the grid Dijkstra. 3363 / 2378 = 1.41421362... approximates
/// sqrt(2) = 1.41421356... with a relative error of +4.4e-8 (a Pell-equation convergent), so a
/// distance of N cells is off by less than 4.4e-8 * N cells; orthogonal steps are exact.
inline constexpr std::uint32_t kOrthogonalStepCost = 2378;
/// Cost of a diagonal step, in the same units as kOrthogonalStepCost.
inline constexpr std::uint32_t kDiagonalStepCost = 3363;
/// Scaled cost units per cell of distance.
inline constexpr double kStepCostPerCell = kOrthogonalStepCost;
/// Largest storable distance (about 1.8 million cells); beyond it the search stops expanding.
inline constexpr std::uint32_t kMaxScaledDistance = std::numeric_limits<std::uint32_t>::max() - 1;
/// A cell the search has not reached.
inline constexpr std::uint32_t kUnreachedDistance = std::numeric_limits<std::uint32_t>::max();

/// What the last search did with a cell (for drawing the paper's Fig. 2).
enum class SearchMark : std::uint8_t { Untouched = 0, Queued = 1, Settled = 2 };

/// Reusable memory of the grid Dijkstra: one 32-bit distance per cell and the queue.
/// Nothing is reallocated per plan unless the grid size changes; starting a search resets
/// only the bounding box of the cells the previous one reached. The field stays readable
/// until the next search.
///
/// No per-cell state besides the distance: a queue entry is live iff the distance of its
/// segment equals the cell's distance, and a cell is settled iff its distance is below the distance
/// where the search stopped (ties at that distance are recorded when it stops).
class DijkstraWorkspace {
 public:
  DijkstraWorkspace() = default;

  /// Starts a new search on a width x height grid: (re)allocates only if the size changed.
  void begin(int width, int height);

  /// Grid width of the last search. [Units: cells]
  int width() const { return width_; }
  /// Grid height of the last search. [Units: cells]
  int height() const { return height_; }
  /// Number of cells of the last search's grid.
  std::size_t size() const {
    return static_cast<std::size_t>(width_) * static_cast<std::size_t>(height_);
  }
  /// What the last search did with cell 'i'.
  SearchMark mark(std::size_t i) const;
  /// Scaled distance of cell 'i' (final if settled, tentative if queued), else kUnreachedDistance.
  std::uint32_t scaledDistance(std::size_t i) const { return dist_[i]; }
  /// Distance of cell 'i' in cells, or +infinity if unreached.
  double distanceCells(std::size_t i) const {
    const std::uint32_t d = scaledDistance(i);
    return d == kUnreachedDistance ? std::numeric_limits<double>::infinity() : d / kStepCostPerCell;
  }
  /// True if cell 'i' was settled (its distance is final).
  bool settled(std::size_t i) const { return mark(i) == SearchMark::Settled; }
  /// Cells that received a distance in the last search (settled + queued).
  std::size_t reached() const { return reached_; }

  // Search internals, used by gridDijkstra().
  /// The distance array (flat index), written by the search's inner loop.
  std::uint32_t* distances() { return dist_.data(); }
  /// Records the bounding box of the reached cells (x_lo > x_hi: none), which the next
  /// begin() resets.
  void recordReached(int x_lo, int x_hi, int y_lo, int y_hi) {
    x_lo_ = x_lo, x_hi_ = x_hi, y_lo_ = y_lo, y_hi_ = y_hi;
  }
  /// Records the number of cells reached (settled + queued).
  void setReached(std::size_t n) { reached_ = n; }
  /// One of the search's two FIFO streams of queued cells (see gridDijkstra): entries
  /// [0, tail), in segments of one distance each. 'cells' is grown ahead (its size is the
  /// capacity) so the search can store a candidate unconditionally and keep it by advancing
  /// the tail by 0 or 1.
  struct Stream {
    std::vector<std::uint32_t> cells;
    std::size_t tail = 0;
    /// Makes room for 'n' more entries.
    void reserve(std::size_t n) {
      if (tail + n > cells.size()) cells.resize(std::max<std::size_t>(1024, 2 * (tail + n)));
    }
  };
  /// The stream of cells reached by an orthogonal step.
  Stream& orthogonalStream() { return orthogonal_; }
  /// The stream of cells reached by a diagonal step.
  Stream& diagonalStream() { return diagonal_; }
  /// Where the search that stopped while popping distance 'd' lists the live entries at
  /// exactly 'd' it left queued (any order), before calling stoppedAt(d).
  std::vector<std::uint32_t>& unpoppedAtStop() { return unpopped_at_stop_; }
  /// Records that the search stopped while popping distance 'd'.
  void stoppedAt(std::uint32_t d) {
    stop_distance_ = d;
    std::sort(unpopped_at_stop_.begin(), unpopped_at_stop_.end());
  }

  /// Scratch for the caller's per-block goal-distance bounds (see closestFrontier), kept here
  /// so that repeated searches reuse its memory.
  std::vector<std::uint32_t>& goalBounds() { return goal_bounds_; }
  /// Scratch for the same bounds over all candidate blocks of the map (kUnreachedDistance
  /// outside the search's window; the caller restores that after each search).
  std::vector<std::uint32_t>& mapBlockBounds() { return map_block_bounds_; }

 private:
  int width_ = 0, height_ = 0;
  std::vector<std::uint32_t> dist_;
  std::size_t reached_ = 0;
  // Bounding box of the reached cells (empty if x_lo_ > x_hi_).
  int x_lo_ = 1, x_hi_ = 0, y_lo_ = 1, y_hi_ = 0;
  // Where the search stopped early (kUnreachedDistance: it ran to exhaustion) and the cells
  // at exactly that distance that were still queued, sorted.
  std::uint32_t stop_distance_ = kUnreachedDistance;
  std::vector<std::uint32_t> unpopped_at_stop_;
  Stream orthogonal_, diagonal_;
  std::vector<std::uint32_t> goal_bounds_;
  std::vector<std::uint32_t> map_block_bounds_;
};

}  // namespace exsim
