#pragma once

#include <cstddef>
#include <vector>

namespace exsim {

/// Asks the kernel to back the 2 MiB-aligned part of [data, data + bytes) with transparent
/// huge pages (a hint: no effect where THP is off or the range is small). The per-cell arrays
/// of a large map are touched whole, and at 4 KiB a page their first touch is a page fault
/// each 4 KiB: on a 1 cm office that was a third of the world's preparation.
void adviseHugePages(void* data, std::size_t bytes);

/// A process policy for programs that make and drop many large arrays (a world's preparation
/// does): glibc's malloc takes arrays up to 32 MiB (its largest threshold) from the heap and
/// keeps freed memory there for the next, instead of mapping and unmapping each, which costs a
/// page fault every 4 KiB each time (on virtual machines, a fifth of the preparation) and makes
/// speed depend on what the process allocated before (glibc raises its threshold as it goes).
/// For a program's main(), before any large allocation: the exsim CLI and exsim_bench call it;
/// the library never does on its own.
void keepLargeArraysOnHeap();

/// 'v' resized to 'n' copies of 'value' (as v.assign(n, value)), its storage advised for huge
/// pages before it is first written when it has to be allocated anew.
template <typename T>
void assignLarge(std::vector<T>& v, std::size_t n, const T& value) {
  if (v.capacity() < n) {
    std::vector<T>().swap(v);  // frees the old storage first: the peak stays one array
    v.reserve(n);
    adviseHugePages(v.data(), n * sizeof(T));
  }
  v.assign(n, value);
}

/// A vector of 'n' copies of 'value' with storage advised for huge pages (see assignLarge).
template <typename T>
std::vector<T> largeVector(std::size_t n, const T& value = T{}) {
  std::vector<T> v;
  assignLarge(v, n, value);
  return v;
}

}  // namespace exsim
