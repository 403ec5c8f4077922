#pragma once

#include <bit>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "grid/large_vector.h"

namespace exsim {

/// One bit per cell of a grid (flat index), for the masks a world shares with its runs (the
/// start's component, the reachable and observable cells): an eighth of a byte mask's memory.
class BitMask {
 public:
  BitMask() = default;
  /// 'cells' cells, none set.
  explicit BitMask(std::size_t cells)
      : cells_(cells), words_(largeVector<std::uint64_t>((cells + 63) / 64, 0)) {}
  /// The cells where 'bytes' is nonzero.
  explicit BitMask(const std::vector<std::uint8_t>& bytes) : BitMask(bytes.size()) {
    for (std::size_t i = 0; i < bytes.size(); ++i)
      if (bytes[i]) set(i);
  }

  /// Number of cells (set or not).
  std::size_t size() const { return cells_; }
  bool operator[](std::size_t i) const { return ((words_[i >> 6] >> (i & 63)) & 1u) != 0; }
  /// 1 if cell 'i' is set, else 0 (for counting).
  std::size_t bit(std::size_t i) const { return (words_[i >> 6] >> (i & 63)) & 1u; }
  void set(std::size_t i) { words_[i >> 6] |= std::uint64_t{1} << (i & 63); }
  /// Cells set.
  std::size_t count() const {
    std::size_t n = 0;
    for (const std::uint64_t w : words_) n += static_cast<std::size_t>(std::popcount(w));
    return n;
  }
  /// Cells set among [lo, hi) (lo <= hi <= size()).
  std::size_t countRange(std::size_t lo, std::size_t hi) const {
    std::size_t n = 0;
    while (lo < hi) {
      const std::size_t word = lo >> 6, bit = lo & 63;
      const std::size_t take = hi - lo < 64 - bit ? hi - lo : 64 - bit;
      const std::uint64_t bits = words_[word] >> bit;
      n += static_cast<std::size_t>(
          std::popcount(take == 64 ? bits : bits & ((std::uint64_t{1} << take) - 1)));
      lo += take;
    }
    return n;
  }
  /// Keeps only the cells also set in 'other' (of the same size).
  BitMask& operator&=(const BitMask& other) {
    for (std::size_t k = 0; k < words_.size(); ++k) words_[k] &= other.words_[k];
    return *this;
  }
  friend bool operator==(const BitMask&, const BitMask&) = default;

 private:
  std::size_t cells_ = 0;
  std::vector<std::uint64_t> words_;
};

}  // namespace exsim
