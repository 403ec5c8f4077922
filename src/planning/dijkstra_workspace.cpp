#include "planning/dijkstra_workspace.h"

#include <algorithm>

namespace exsim {

void DijkstraWorkspace::begin(int width, int height) {
  const std::size_t n =
      static_cast<std::size_t>(std::max(0, width)) * static_cast<std::size_t>(std::max(0, height));
  width_ = width;
  height_ = height;
  reached_ = 0;
  if (n != stamp_.size()) {
    // Only a new grid size costs an allocation; a stamp of 0 means "never touched".
    stamp_.assign(n, 0);
    dist_.assign(n, kUnreachedDistance);
    generation_ = 1;
  } else if (generation_ >= std::numeric_limits<std::uint32_t>::max() / 2 - 1) {
    // The generation counter would overflow after ~2^31 searches: clear once and restart.
    std::fill(stamp_.begin(), stamp_.end(), 0);
    generation_ = 1;
  } else {
    ++generation_;
  }
  clearBuckets();
}

void DijkstraWorkspace::clearBuckets() {
  for (auto& b : buckets_) b.clear();
}

}  // namespace exsim
