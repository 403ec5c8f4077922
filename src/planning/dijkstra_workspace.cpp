#include "planning/dijkstra_workspace.h"

#include <algorithm>

namespace exsim {

void DijkstraWorkspace::begin(int width, int height) {
  width = std::max(0, width);
  height = std::max(0, height);
  const std::size_t n = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
  if (width != width_ || n != dist_.size()) {
    // Only a new grid shape costs an allocation.
    dist_.assign(n, kUnreachedDistance);
  } else if (x_lo_ <= x_hi_) {
    // Reset the rows of the last search's bounding box: sequential writes, and no per-cell
    // bookkeeping in the search loop beyond four comparisons per reached cell.
    for (int y = y_lo_; y <= y_hi_; ++y) {
      const auto row =
          dist_.begin() + static_cast<std::ptrdiff_t>(static_cast<std::size_t>(y) * width);
      std::fill(row + x_lo_, row + x_hi_ + 1, kUnreachedDistance);
    }
  }
  width_ = width;
  height_ = height;
  reached_ = 0;
  x_lo_ = width, x_hi_ = -1, y_lo_ = height, y_hi_ = -1;
  stop_distance_ = kUnreachedDistance;
  unpopped_at_stop_.clear();
  for (auto& b : buckets_) b.count = 0;
}

std::size_t DijkstraWorkspace::stopAt(std::uint32_t d) {
  stop_distance_ = d;
  // Bucket (d + k) % kBucketCount holds distance d + k; an entry is live iff it matches its
  // cell's distance (each cell has at most one live entry).
  std::size_t queued = 0;
  const std::size_t b0 = d % kBucketCount;
  for (std::size_t k = 0; k < kBucketCount; ++k) {
    auto& bucket = buckets_[(b0 + k) % kBucketCount];
    const std::uint64_t dk = std::uint64_t{d} + k;
    for (std::size_t j = 0; j < bucket.count; ++j) {
      const std::uint32_t i = bucket.cells[j];
      if (dist_[i] != dk) continue;
      ++queued;
      if (k == 0) unpopped_at_stop_.push_back(i);
    }
    bucket.count = 0;
  }
  std::sort(unpopped_at_stop_.begin(), unpopped_at_stop_.end());
  return queued;
}

SearchMark DijkstraWorkspace::mark(std::size_t i) const {
  const std::uint32_t d = dist_[i];
  if (d == kUnreachedDistance) return SearchMark::Untouched;
  if (d < stop_distance_) return SearchMark::Settled;
  if (d > stop_distance_) return SearchMark::Queued;
  return std::binary_search(unpopped_at_stop_.begin(), unpopped_at_stop_.end(),
                            static_cast<std::uint32_t>(i))
             ? SearchMark::Queued
             : SearchMark::Settled;
}

}  // namespace exsim
