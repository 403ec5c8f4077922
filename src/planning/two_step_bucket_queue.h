#pragma once

#include <algorithm>
#include <cassert>
#include <cstddef>
#include <cstdint>

#include "planning/dijkstra_workspace.h"

namespace exsim {

/// Which step reached a queued cell; each kind has its own stream.
enum class StepKind : int { Orthogonal = 0, Diagonal = 1 };

/// The priority queue of gridDijkstra(): a bucket queue specialised to exactly two step costs,
/// kOrthogonalStepCost (O) and kDiagonalStepCost (D). Distances are sums of O's and D's, so
/// most integers between two that occur never do; a bucket per integer would scan them, while
/// this queue finds the next distance that occurs without looking at the others.
///
/// Invariant. Levels (distances) are popped in increasing order. While level L is popped, a
/// cell can only be queued at L + O (an orthogonal step) or L + D (a diagonal one), so the
/// levels that receive orthogonal steps form an increasing sequence, and so do those that
/// receive diagonal ones. Each kind of step therefore appends its cells to its own FIFO
/// stream (sequential memory, in the workspace) in one segment per level, and a ring per
/// stream lists its segments as {distance, first entry}. The next level is the smaller of
/// the two rings' heads; a level in both is popped from both. Levels in flight lie in
/// (L, L + D], so a ring never holds more than D + 1 of them. An entry is live iff its
/// segment's distance still equals the cell's distance: a cell whose distance improves is
/// queued again and its older entry goes stale (the queue keeps no per-cell state).
///
/// Compaction. The entries before a stream's first listed segment are consumed; once they
/// outnumber the entries after them (so each entry moves at most once on average) and at
/// least kCompactAfter of them, the rest moves to the front of the stream.
///
/// Use: popLevel() names the level's segments; the caller reserve()s room, writes new cells
/// past tail(kind) through cells(kind) (a store may be kept or not by advancing its own
/// count), then closeLevel() lists what it wrote as the segments at L + O and L + D.
///
/// The per-level calls are forced inline (they run once per distance level, and levels are
/// many and small); the rare compaction move stays out of line.
class TwoStepBucketQueue {
 public:
  using Stream = DijkstraWorkspace::Stream;
  /// Ring slots per stream: more than the D + 1 levels that can be in flight.
  static constexpr std::uint32_t kRingLevels = 4096;
  static_assert(kRingLevels > kDiagonalStepCost + 1 && kDiagonalStepCost > kOrthogonalStepCost);
  /// Consumed entries a stream must hold before it is compacted (keeps small searches free of
  /// copies).
  static constexpr std::size_t kCompactAfter = std::size_t{1} << 14;

  /// The segments of one popped level: entries [orth_begin, orth_end) of the orthogonal stream
  /// and [diag_begin, diag_end) of the diagonal one (either may be empty).
  struct Level {
    std::uint32_t distance = 0;
    std::size_t orth_begin = 0, orth_end = 0, diag_begin = 0, diag_end = 0;
  };

  /// A queue over the workspace's two streams, which must be empty (DijkstraWorkspace::begin).
  TwoStepBucketQueue(Stream& orthogonal, Stream& diagonal) : streams_{&orthogonal, &diagonal} {}
  TwoStepBucketQueue(const TwoStepBucketQueue&) = delete;
  TwoStepBucketQueue& operator=(const TwoStepBucketQueue&) = delete;

  /// Queues the search's start cell at distance 0 (once, on an empty queue).
  void pushStart(std::uint32_t cell) {
    Stream& s = *streams_[0];
    s.reserve(1);
    s.cells[s.tail++] = cell;
    append(0, 0, 0);
  }
  /// True if no segment is listed.
  [[gnu::always_inline]] bool empty() const { return head_[0] == tail_[0] && head_[1] == tail_[1]; }
  /// Compacts each stream whose consumed entries are due to be dropped (see above). Call
  /// between levels: it moves entries, so cell pointers and entry offsets change.
  [[gnu::always_inline]] void compact() {
    compactStream(0);
    compactStream(1);
  }
  /// Removes the next level (the smaller head; the queue must not be empty) and returns its
  /// segments, which stay readable until compact().
  [[gnu::always_inline]] Level popLevel() {
    const std::uint32_t next_orth = head_[0] != tail_[0] ? ring(0, head_[0]).d : kUnreachedDistance;
    const std::uint32_t next_diag = head_[1] != tail_[1] ? ring(1, head_[1]).d : kUnreachedDistance;
    Level level;
    level.distance = std::min(next_orth, next_diag);
    if (next_orth == level.distance) popSegment(0, level.orth_begin, level.orth_end);
    if (next_diag == level.distance) popSegment(1, level.diag_begin, level.diag_end);
    return level;
  }
  /// Makes room for 'n' more entries in each stream (invalidates cells()).
  [[gnu::always_inline]] void reserve(std::size_t n) {
    streams_[0]->reserve(n);
    streams_[1]->reserve(n);
  }
  /// The entries of a stream; new cells go from index tail(kind) on, within the room reserved.
  std::uint32_t* cells(StepKind kind) { return streams_[index(kind)]->cells.data(); }
  /// One past the last entry written to a stream (and closed by closeLevel).
  std::size_t tail(StepKind kind) const { return streams_[index(kind)]->tail; }
  /// Ends the popped level: the entries written since it was popped, up to 'orth_tail' and
  /// 'diag_tail', become the segments at 'orth_distance' (level + O) and 'diag_distance'
  /// (level + D); an empty one is not listed.
  [[gnu::always_inline]] void closeLevel(std::size_t orth_tail, std::uint64_t orth_distance,
                                         std::size_t diag_tail, std::uint64_t diag_distance) {
    close(0, orth_tail, orth_distance);
    close(1, diag_tail, diag_distance);
  }
  /// Calls f(cells, begin, end, distance) for every listed segment (entries [begin, end) of
  /// 'cells', all queued at 'distance'; some may be stale).
  template <class F>
  void forEachSegment(F&& f) const {
    for (int s = 0; s < 2; ++s) {
      const std::uint32_t* cells = streams_[s]->cells.data();
      for (std::uint32_t k = head_[s]; k != tail_[s]; ++k)
        f(cells, ring(s, k).start, segmentEnd(s, k), ring(s, k).d);
    }
  }

 private:
  // A listed segment. Offsets are 32-bit: a stream never holds more than 8 entries per cell.
  struct Segment {
    std::uint32_t d;      // distance of the segment's cells
    std::uint32_t start;  // first entry of the segment in its stream
  };
  static int index(StepKind kind) { return static_cast<int>(kind); }
  Segment& ring(int s, std::uint32_t k) { return rings_[s][k % kRingLevels]; }
  const Segment& ring(int s, std::uint32_t k) const { return rings_[s][k % kRingLevels]; }
  // Segment k of stream s ends where the next one starts, the last one at the stream's tail.
  std::size_t segmentEnd(int s, std::uint32_t k) const {
    return k + 1 != tail_[s] ? ring(s, k + 1).start : streams_[s]->tail;
  }
  void append(int s, std::uint32_t d, std::size_t start) {
    assert(tail_[s] - head_[s] < kRingLevels);
    assert(head_[s] == tail_[s] || ring(s, tail_[s] - 1).d < d);
    ring(s, tail_[s]++) = {d, static_cast<std::uint32_t>(start)};
  }
  void popSegment(int s, std::size_t& begin, std::size_t& end) {
    begin = ring(s, head_[s]++).start;
    end = head_[s] != tail_[s] ? ring(s, head_[s]).start : streams_[s]->tail;
  }
  void close(int s, std::size_t new_tail, std::uint64_t d) {
    Stream& st = *streams_[s];
    const std::size_t start = st.tail;
    st.tail = new_tail;
    if (new_tail > start) append(s, static_cast<std::uint32_t>(d), start);
  }
  [[gnu::always_inline]] void compactStream(int s) {
    const Stream& st = *streams_[s];
    if (st.tail < kCompactAfter) return;
    const std::size_t first = head_[s] != tail_[s] ? ring(s, head_[s]).start : st.tail;
    if (first < kCompactAfter || first < st.tail - first) return;
    moveToFront(s, first);
  }
  // Drops the first 'first' entries of stream s (all consumed).
  [[gnu::noinline]] void moveToFront(int s, std::size_t first) {
    Stream& st = *streams_[s];
    std::copy(st.cells.begin() + static_cast<std::ptrdiff_t>(first),
              st.cells.begin() + static_cast<std::ptrdiff_t>(st.tail), st.cells.begin());
    st.tail -= first;
    for (std::uint32_t k = head_[s]; k != tail_[s]; ++k)
      ring(s, k).start -= static_cast<std::uint32_t>(first);
  }

  Stream* streams_[2];
  std::uint32_t head_[2] = {0, 0}, tail_[2] = {0, 0};  // ring positions, taken mod kRingLevels
  Segment rings_[2][kRingLevels];                      // not initialised: only [head, tail) is read
};

}  // namespace exsim
