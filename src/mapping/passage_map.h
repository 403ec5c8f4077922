#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace exsim {

/// The planner's view of the knowledge map, one byte per cell, kept up to date by
/// KnowledgeMap with every change so that the closest-frontier search reads one byte per
/// neighbour (and a neighbourhood in a few words); and the frontier cells the valid-frontier
/// rule has not rejected yet ("candidates"), counted per block, so that a search can bound
/// its distance to the nearest valid frontier from below.
///
/// A byte holds a kind (kTraversable: KnowledgeMap::isTraversable; kThinCandidate: unknown,
/// no known obstacle within the robot radius, in a block some beam has swept; else 0), then
/// kFrontier for frontier cells, kRuleFailed once the rule rejected the cell (final), and
/// kCrossable, derived from the others by withCrossable(). Only KnowledgeMap writes it; readers
/// get it const through KnowledgeMap::passage().
class PassageMap {
 public:
  static constexpr std::uint8_t kTraversable = 1;
  static constexpr std::uint8_t kThinCandidate = 2;
  static constexpr std::uint8_t kKindMask = 3;
  static constexpr std::uint8_t kFrontier = 4;
  /// The valid-frontier rule has failed for this frontier cell (it never passes again).
  static constexpr std::uint8_t kRuleFailed = 8;
  /// Traversable when planning across thin unknown, with no rule to ask: kTraversable, or
  /// kThinCandidate and not a candidate frontier cell.
  static constexpr std::uint8_t kCrossable = 16;

  /// A frontier cell the rule has not rejected: the rule must be asked whether it is valid.
  static constexpr bool isCandidate(std::uint8_t p) {
    return (p & (kFrontier | kRuleFailed)) == kFrontier;
  }
  /// The kind bits (kTraversable, kThinCandidate or 0).
  static constexpr std::uint8_t kind(std::uint8_t p) {
    return static_cast<std::uint8_t>(p & kKindMask);
  }
  /// 'p' with its kCrossable bit derived from its other bits.
  static constexpr std::uint8_t withCrossable(std::uint8_t p) {
    const bool crossable =
        kind(p) == kTraversable || (kind(p) == kThinCandidate && !isCandidate(p));
    return static_cast<std::uint8_t>((p & ~kCrossable) | (crossable ? kCrossable : 0));
  }

  /// Side of a candidate block: 2^kBlockShift cells.
  static constexpr int kBlockShift = 4;

  /// One zero byte per cell of a width x height grid, no candidates.
  void reset(int width, int height);

  /// The byte of cell 'i'.
  std::uint8_t operator[](std::size_t i) const { return bytes_[i]; }
  std::uint8_t& operator[](std::size_t i) { return bytes_[i]; }
  /// The bytes, row-major (for word-wide reads of a neighbourhood).
  const std::uint8_t* data() const { return bytes_.data(); }
  std::uint8_t* data() { return bytes_.data(); }
  std::size_t size() const { return bytes_.size(); }

  /// Number of candidate blocks along x.
  int blocksX() const { return blocks_x_; }
  /// Number of candidate blocks along y.
  int blocksY() const { return blocks_y_; }
  /// Candidate frontier cells in block (bx, by).
  int candidatesInBlock(int bx, int by) const {
    return counts_[static_cast<std::size_t>(by) * static_cast<std::size_t>(blocks_x_) +
                   static_cast<std::size_t>(bx)];
  }
  /// Candidate frontier cells over the whole map.
  std::size_t candidateTotal() const { return total_; }
  /// Counts cell (x, y) in (out of) its block's candidates.
  void addCandidate(int x, int y) {
    ++count(x, y);
    ++total_;
  }
  void removeCandidate(int x, int y) {
    --count(x, y);
    --total_;
  }

 private:
  std::uint16_t& count(int x, int y) {
    return counts_[static_cast<std::size_t>(y >> kBlockShift) *
                       static_cast<std::size_t>(blocks_x_) +
                   static_cast<std::size_t>(x >> kBlockShift)];
  }
  std::vector<std::uint8_t> bytes_;
  std::vector<std::uint16_t> counts_;
  std::size_t total_ = 0;
  int blocks_x_ = 0, blocks_y_ = 0;
};

}  // namespace exsim
