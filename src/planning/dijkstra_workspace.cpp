#include "planning/dijkstra_workspace.h"

#include <algorithm>

#include "grid/large_vector.h"

namespace exsim {

void DijkstraWorkspace::begin(int width, int height) {
  width = std::max(0, width);
  height = std::max(0, height);
  const std::size_t n = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
  if (width != width_ || n != dist_.size()) {
    // Only a new grid shape costs an allocation.
    assignLarge(dist_, n, kUnreachedDistance);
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
  orthogonal_.tail = diagonal_.tail = 0;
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
