#pragma once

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

/// Reusable memory of the grid Dijkstra: distance field, per-cell search mark and the bucket
/// queue. Starting a search costs O(1) (a generation stamp), so nothing is reallocated or
/// cleared per plan unless the grid size changes. The field stays readable until the next search.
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
  std::size_t size() const { return stamp_.size(); }

  /// What the last search did with cell 'i'.
  SearchMark mark(std::size_t i) const {
    const std::uint32_t s = stamp_[i];
    return s == settledStamp()  ? SearchMark::Settled
           : s == queuedStamp() ? SearchMark::Queued
                                : SearchMark::Untouched;
  }
  /// Scaled distance of cell 'i' (final if settled, tentative if queued), else kUnreachedDistance.
  std::uint32_t scaledDistance(std::size_t i) const {
    return stamp_[i] >= queuedStamp() ? dist_[i] : kUnreachedDistance;
  }
  /// Distance of cell 'i' in cells, or +infinity if unreached.
  double distanceCells(std::size_t i) const {
    const std::uint32_t d = scaledDistance(i);
    return d == kUnreachedDistance ? std::numeric_limits<double>::infinity() : d / kStepCostPerCell;
  }
  /// True if cell 'i' was settled (its distance is final).
  bool settled(std::size_t i) const { return stamp_[i] == settledStamp(); }

  // Search internals, used by gridDijkstra().
  /// Sets the tentative distance of an unsettled cell and queues it.
  void push(std::uint32_t i, std::uint32_t scaled_distance) {
    if (stamp_[i] < queuedStamp()) {
      stamp_[i] = queuedStamp();
      ++reached_;
    }
    dist_[i] = scaled_distance;
    buckets_[scaled_distance % kBucketCount].push_back(i);
  }
  /// Marks 'i' settled.
  void settle(std::uint32_t i) { stamp_[i] = settledStamp(); }
  /// The bucket of distance 'd' (the queue is circular: live entries span < kBucketCount).
  std::vector<std::uint32_t>& bucket(std::uint64_t d) { return buckets_[d % kBucketCount]; }
  /// Empties all buckets (after a search stopped early), keeping their capacity.
  void clearBuckets();
  /// Cells that received a distance in the last search (settled + queued).
  std::size_t reached() const { return reached_; }

  /// Number of circular buckets: one more than the largest step cost.
  static constexpr std::size_t kBucketCount = kDiagonalStepCost + 1;

 private:
  std::uint32_t queuedStamp() const { return 2 * generation_; }
  std::uint32_t settledStamp() const { return 2 * generation_ + 1; }

  int width_ = 0, height_ = 0;
  std::vector<std::uint32_t> dist_;
  // stamp < queuedStamp(): untouched in this search; == queued / == settled otherwise.
  std::vector<std::uint32_t> stamp_;
  std::uint32_t generation_ = 0;
  std::size_t reached_ = 0;
  std::vector<std::vector<std::uint32_t>> buckets_ =
      std::vector<std::vector<std::uint32_t>>(kBucketCount);
};

}  // namespace exsim
