#include "grid/large_vector.h"

#include <malloc.h>
#include <sys/mman.h>

#include <cstdint>

namespace exsim {

void adviseHugePages(void* data, std::size_t bytes) {
  constexpr std::uintptr_t kHuge = std::uintptr_t{2} << 20;
  // Below a huge page no aligned one fits inside.
  if (data == nullptr || bytes < kHuge) return;
  const auto begin = reinterpret_cast<std::uintptr_t>(data);
  const std::uintptr_t lo = (begin + kHuge - 1) & ~(kHuge - 1);
  const std::uintptr_t hi = (begin + bytes) & ~(kHuge - 1);
  if (hi <= lo) return;
  // A hint only: an error (THP compiled out, an old kernel) leaves ordinary pages.
  (void)madvise(reinterpret_cast<void*>(lo), hi - lo, MADV_HUGEPAGE);
}

void keepLargeArraysOnHeap() {
  mallopt(M_MMAP_THRESHOLD, 32 << 20);
  mallopt(M_TRIM_THRESHOLD, 1 << 30);
}

}  // namespace exsim
