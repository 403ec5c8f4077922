#include "planning/two_step_bucket_queue.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <set>
#include <vector>

#include "planning/dijkstra_workspace.h"

namespace exsim {
namespace {

constexpr std::uint64_t kOrth = kOrthogonalStepCost;
constexpr std::uint64_t kDiag = kDiagonalStepCost;

// A queued entry that names its level, its stream and its place in the segment.
std::uint32_t entry(std::uint64_t d, StepKind kind, std::uint32_t k) {
  return static_cast<std::uint32_t>(d * 256 + static_cast<std::uint64_t>(kind) * 128 + k);
}

// The queue driven as gridDijkstra() drives it, on a graph where every level queues 'fanout'
// entries in each stream (up to 'limit'): the levels come out in increasing order and are
// exactly the sums a kOrth + b kDiag up to the limit, each once; each level's segments hold the
// entries queued for it, in order, also after compactions; forEachSegment() lists what is left.
TEST(TwoStepBucketQueue, PopsEveryStepSumOnceInIncreasingOrder) {
  constexpr std::uint64_t kLimit = 60 * kOrth;
  constexpr std::uint32_t kFanout = 64;  // about 80,000 entries per stream: several compactions
  std::set<std::uint64_t> sums;
  for (std::uint64_t b = 0; b * kDiag <= kLimit; ++b)
    for (std::uint64_t a = 0; a * kOrth + b * kDiag <= kLimit; ++a)
      sums.insert(a * kOrth + b * kDiag);
  DijkstraWorkspace ws;
  ws.begin(1, 1);
  TwoStepBucketQueue q(ws.orthogonalStream(), ws.diagonalStream());
  q.pushStart(entry(0, StepKind::Orthogonal, 0));
  std::vector<std::uint64_t> popped;
  std::size_t pending = 1, max_pending = 0;
  while (!q.empty()) {
    q.compact();
    const TwoStepBucketQueue::Level lv = q.popLevel();
    const std::uint64_t d = lv.distance;
    ASSERT_TRUE(popped.empty() || d > popped.back()) << d;
    popped.push_back(d);
    // The segments hold what the levels d - kOrth and d - kDiag queued, in the order it was
    // written.
    const std::uint32_t expect_orth = d == 0 ? 1 : sums.count(d - kOrth) != 0 ? kFanout : 0;
    const std::uint32_t expect_diag = d >= kDiag && sums.count(d - kDiag) != 0 ? kFanout : 0;
    ASSERT_EQ(lv.orth_end - lv.orth_begin, expect_orth) << d;
    ASSERT_EQ(lv.diag_end - lv.diag_begin, expect_diag) << d;
    const std::uint32_t* orth = q.cells(StepKind::Orthogonal);
    const std::uint32_t* diag = q.cells(StepKind::Diagonal);
    for (std::uint32_t k = 0; k < expect_orth; ++k)
      ASSERT_EQ(orth[lv.orth_begin + k], entry(d, StepKind::Orthogonal, k)) << d;
    for (std::uint32_t k = 0; k < expect_diag; ++k)
      ASSERT_EQ(diag[lv.diag_begin + k], entry(d, StepKind::Diagonal, k)) << d;
    pending -= expect_orth + expect_diag;
    // Queue this level's children.
    q.reserve(kFanout);
    std::uint32_t* qo = q.cells(StepKind::Orthogonal);
    std::uint32_t* qd = q.cells(StepKind::Diagonal);
    std::size_t no = q.tail(StepKind::Orthogonal), nd = q.tail(StepKind::Diagonal);
    for (std::uint32_t k = 0; d + kOrth <= kLimit && k < kFanout; ++k)
      qo[no++] = entry(d + kOrth, StepKind::Orthogonal, k);
    for (std::uint32_t k = 0; d + kDiag <= kLimit && k < kFanout; ++k)
      qd[nd++] = entry(d + kDiag, StepKind::Diagonal, k);
    pending += (no - q.tail(StepKind::Orthogonal)) + (nd - q.tail(StepKind::Diagonal));
    q.closeLevel(no, d + kOrth, nd, d + kDiag);
    std::size_t listed = 0;
    q.forEachSegment(
        [&](const std::uint32_t* cells, std::size_t begin, std::size_t end, std::uint64_t level) {
          ASSERT_GT(level, d);
          ASSERT_LE(level, d + kDiag);
          for (std::size_t k = begin; k < end; ++k) ASSERT_EQ(cells[k] / 256, level);
          listed += end - begin;
        });
    ASSERT_EQ(listed, pending) << d;
    max_pending = std::max(max_pending, pending);
  }
  EXPECT_EQ(popped, std::vector<std::uint64_t>(sums.begin(), sums.end()));
  EXPECT_EQ(pending, 0u);
  // Compaction kept the streams near the live entries, far below the ~80,000 written to each.
  EXPECT_LT(ws.orthogonalStream().cells.size(), 4 * TwoStepBucketQueue::kCompactAfter);
  EXPECT_GT(max_pending, 0u);
}

}  // namespace
}  // namespace exsim
