#pragma once

#include <algorithm>
#include <concepts>
#include <cstddef>
#include <cstdint>
#include <type_traits>
#include <vector>

#include "grid/cell.h"
#include "planning/dijkstra_workspace.h"
#include "planning/two_step_bucket_queue.h"

namespace exsim {

// A search view is any type with:
//   int width() const; int height() const;
//   bool traversable(std::size_t index, int x, int y) const;  // robot centre may be in cell (x, y)
//   bool goal(std::size_t index) const;         // a valid frontier cell (never traversable)
// GridMask (planning/grid_mask.h) is the smallest one; KnowledgeMapView adapts a KnowledgeMap.

/// What gridDijkstra() found.
struct GridSearchOutcome {
  /// True if a goal cell was popped.
  bool found = false;
  /// The popped cell next to a goal (flat index), valid if found.
  std::uint32_t goal = 0;
  /// The goal (frontier) cell that made 'goal' a goal: its first goal 8-neighbour in
  /// kGridDirections order.
  std::uint32_t frontier = 0;
  /// Distance of 'goal' in scaled units (kStepCostPerCell per cell).
  std::uint32_t scaled_distance = 0;
  /// Cells popped with their final distance.
  std::size_t settled = 0;
  /// Cells with a tentative distance still in the queue when the search stopped.
  std::size_t queued = 0;
  /// True if some distance would have exceeded kMaxScaledDistance (those cells were skipped).
  bool distance_overflow = false;
  /// Cells a bounded view ruled out (popped, not expanded); 0 means the search was exhaustive.
  std::size_t beyond_bound = 0;
};

/// Division of 32-bit cell indices by a fixed grid width with one multiplication (the
/// search's row of a cell): m = ceil(2^(32 + l) / w) with 2^(l - 1) < w <= 2^l gives
/// floor(c m / 2^(32 + l)) = floor(c / w) for every 32-bit c (Granlund and Montgomery 1994).
/// m is kept shifted left by 32 - l (it still fits in 64 bits for w >= 2), so the quotient is
/// the high half of one 64 x 64-bit product, with no variable shift; width 1 adds c itself.
class RowOfIndex {
 public:
  explicit RowOfIndex(std::uint32_t width) {
    if (width <= 1) {
      identity_ = ~std::uint32_t{0};
      return;
    }
    const unsigned l = 32 - static_cast<unsigned>(__builtin_clz(width - 1));
    m_ = static_cast<std::uint64_t>(((Wide{1} << (32 + l)) + width - 1) / width) << (32 - l);
  }
  std::uint32_t operator()(std::uint32_t c) const {
    return static_cast<std::uint32_t>((Wide{c} * m_) >> 64) + (c & identity_);
  }

 private:
  __extension__ typedef unsigned __int128 Wide;
  std::uint64_t m_ = 0;
  std::uint32_t identity_ = 0;  // all ones for width 1 (m_ = 0), else 0
};

/// The 8 grid directions in a fixed order: E, N, W, S, NE, NW, SW, SE.
struct GridDirection {
  int dx, dy;
};
inline constexpr GridDirection kGridDirections[8] = {{1, 0}, {0, 1},  {-1, 0},  {0, -1},
                                                     {1, 1}, {-1, 1}, {-1, -1}, {1, -1}};
/// For diagonal direction 4 + k: the indices of its two orthogonal components.
inline constexpr int kDiagonalComponents[4][2] = {{0, 1}, {2, 1}, {2, 3}, {0, 3}};

/// Dijkstra over the view's traversable cells from 'start' (which must be traversable):
/// 8-connected, kOrthogonalStepCost / kDiagonalStepCost per step, a diagonal step only if both
/// orthogonal neighbours are traversable (no corner cutting). A TwoStepBucketQueue keeps pops
/// O(1). It stops at the first popped cell that has an 8-neighbour goal cell; without goals it
/// settles the whole reachable component. The distance field stays in 'ws'.
template <class View>
GridSearchOutcome gridDijkstra(const View& view_in, std::uint32_t start, DijkstraWorkspace& ws) {
  // A small view is copied: its fields (map pointer, bounds, limit) then stay in registers,
  // where the loop's stores could otherwise force reloads through the reference.
  using Held = std::conditional_t<std::is_trivially_copyable_v<View> && sizeof(View) <= 64,
                                  const View, const View&>;
  Held view = view_in;
  const int w = view.width();
  const int h = view.height();
  ws.begin(w, h);
  GridSearchOutcome out;
  const std::ptrdiff_t stride = w;
  const std::ptrdiff_t offset[8] = {1,          stride,     -1,          -stride,
                                    stride + 1, stride - 1, -stride - 1, -stride + 1};
  // Hot state in locals: stores into the distance array may alias members of 'ws'.
  std::uint32_t* const dist = ws.distances();
  const RowOfIndex row_of(static_cast<std::uint32_t>(w));  // no division per cell
  std::size_t settled = 0;
  int x_lo = static_cast<int>(start % static_cast<std::uint32_t>(w)), x_hi = x_lo;
  int y_lo = static_cast<int>(start / static_cast<std::uint32_t>(w)), y_hi = y_lo;
  dist[start] = 0;
  auto finish = [&](std::size_t queued) {
    out.settled = settled;
    // Reached cells are neighbours of settled ones: the settled box grown by one holds them.
    ws.recordReached(std::max(0, x_lo - 1), std::min(w - 1, x_hi + 1), std::max(0, y_lo - 1),
                     std::min(h - 1, y_hi + 1));
    out.queued = queued;
    ws.setReached(settled + out.queued);
    return out;
  };
  // The queue's invariant and its compaction rule: planning/two_step_bucket_queue.h.
  TwoStepBucketQueue queue(ws.orthogonalStream(), ws.diagonalStream());
  queue.pushStart(start);
  // Views that can classify a whole interior neighbourhood at once (KnowledgeMapView).
  constexpr bool kHasMasks = requires(unsigned m) {
    view.neighbourMasks(start, offset, m, m);
  };
  // Views that bound the search (KnowledgeMapView with goal bounds).
  constexpr bool kHasBound = requires(std::uint64_t d) {
    view.beyondBound(x_lo, y_lo, d);
  };
  // Views that can tell an all-traversable neighbourhood at once (KnowledgeMapView).
  constexpr bool kHasOpen = requires(std::ptrdiff_t s) {
    { view.openAround(start, s) } -> std::convertible_to<bool>;
  };
  // The level being popped (see below), declared here for found().
  TwoStepBucketQueue::Level lv;
  std::uint64_t cur = 0, d_orth = 0, d_diag = 0;
  std::uint32_t* qo = nullptr;
  std::uint32_t* qd = nullptr;
  // Cell 'c', popped at the current level from segment 'part' (0: orthogonal, 1: diagonal) with
  // 'left' entries of it still unpopped, is next to goal cell 'frontier': the search ends. The live
  // entries still queued are counted (returned); those at this level are listed for mark().
  // Out of line, so that the loop's own state need not live in memory.
  auto found = [&](std::uint32_t c, std::uint32_t frontier, int part, std::size_t left,
                   std::size_t o_tail, std::size_t d_tail) __attribute__((noinline, cold)) {
    // What this level queued joins the listed segments.
    queue.closeLevel(o_tail, d_orth, d_tail, d_diag);
    out.found = true;
    out.goal = c;
    out.frontier = frontier;
    out.scaled_distance = static_cast<std::uint32_t>(cur);
    std::vector<std::uint32_t>& ties = ws.unpoppedAtStop();
    std::size_t queued = 0;
    auto scan = [&](const std::uint32_t* cells, std::size_t from, std::size_t to, std::uint64_t d) {
      for (std::size_t k = from; k < to; ++k) {
        if (dist[cells[k]] != d) continue;
        ++queued;
        if (d == cur) ties.push_back(cells[k]);
      }
    };
    if (part == 0) {
      scan(qo, lv.orth_begin, lv.orth_begin + left, cur);
      scan(qd, lv.diag_begin, lv.diag_end, cur);
    } else {
      scan(qd, lv.diag_begin, lv.diag_begin + left, cur);
    }
    queue.forEachSegment(scan);
    ws.stoppedAt(static_cast<std::uint32_t>(cur));
    return queued;
  };
  while (!queue.empty()) {
    queue.compact();
    lv = queue.popLevel();
    cur = lv.distance;
    d_orth = cur + kOrthogonalStepCost, d_diag = cur + kDiagonalStepCost;
    const bool orth_fits = d_orth <= kMaxScaledDistance, diag_fits = d_diag <= kMaxScaledDistance;
    const bool both_fit = orth_fits && diag_fits;
    // Each cell popped here queues at most 4 cells in each stream: room for all, once per
    // level (no reallocation while the level's own segments are read).
    queue.reserve(4 * ((lv.orth_end - lv.orth_begin) + (lv.diag_end - lv.diag_begin)));
    qo = queue.cells(StepKind::Orthogonal);
    qd = queue.cells(StepKind::Diagonal);
    // The tails live in registers for the level and are handed back at its end or at a goal.
    std::size_t no = queue.tail(StepKind::Orthogonal), nd = queue.tail(StepKind::Diagonal);
    // A level is popped last in first out, as one bucket holding its diagonal segment (filled
    // first, from level cur - D) and then its orthogonal one (from cur - O) would be.
    int part = 0;
    std::size_t left = lv.orth_end - lv.orth_begin;
    const std::uint32_t* pop = qo + lv.orth_begin;
    for (;;) {
      if (left == 0) {
        if (part == 1) break;
        part = 1;
        left = lv.diag_end - lv.diag_begin;
        pop = qd + lv.diag_begin;
        continue;
      }
      const std::uint32_t c = pop[--left];
      // A cell is queued again when its distance improves; the older entry is stale.
      if (dist[c] != cur) continue;

      const int y = static_cast<int>(row_of(c));
      const int x =
          static_cast<int>(c - static_cast<std::uint32_t>(y) * static_cast<std::uint32_t>(w));
      // A bounded search does not expand cells too far from every goal (they stay queued).
      if constexpr (kHasBound) {
        if (view.beyondBound(x, y, cur)) {
          ++out.beyond_bound;
          continue;
        }
      }
      ++settled;
      x_lo = std::min(x_lo, x), x_hi = std::max(x_hi, x);
      y_lo = std::min(y_lo, y), y_hi = std::max(y_hi, y);
      const bool interior = static_cast<unsigned>(x - 1) < static_cast<unsigned>(w - 2) &&
                            static_cast<unsigned>(y - 1) < static_cast<unsigned>(h - 2);
      // Branch-free relaxation of neighbours first..first+3 (bit k of 'allowed': may step
      // there): whether a neighbour improves is data-dependent and poorly predicted, so store
      // each candidate and keep it by advancing the count by 0 or 1. Interior cells have all
      // 8 neighbours on the grid, so every load is in bounds.
      auto relaxFour = [&](std::uint32_t* qc, std::size_t& count, int first, unsigned allowed,
                           std::uint64_t d) {
        const auto dd = static_cast<std::uint32_t>(d);
        for (int k = 0; k < 4; ++k) {
          const auto n =
              static_cast<std::uint32_t>(static_cast<std::ptrdiff_t>(c) + offset[first + k]);
          const std::uint32_t old = dist[n];
          const bool better = ((allowed >> k) & 1u) != 0 && dd < old;
          dist[n] = better ? dd : old;
          qc[count] = n;
          count += better ? 1 : 0;
        }
      };
      if constexpr (kHasOpen) {
        // Open space, the common case: all 8 neighbours traversable, none a goal.
        if (interior && both_fit && view.openAround(c, stride)) {
          relaxFour(qo, no, 0, 15u, d_orth);
          relaxFour(qd, nd, 4, 15u, d_diag);
          continue;
        }
      }
      unsigned trav = 0;  // bit k: neighbour k traversable
      if constexpr (kHasMasks) {
        if (interior) {
          unsigned goal = 0;
          view.neighbourMasks(c, offset, trav, goal);
          // Goal test first, so a goal cell's neighbours are not queued after it.
          if (goal) {
            return finish(found(c,
                                static_cast<std::uint32_t>(static_cast<std::ptrdiff_t>(c) +
                                                           offset[__builtin_ctz(goal)]),
                                part, left, no, nd));
          }
        }
      }
      if (!kHasMasks || !interior) {
        bool inside[8];
        for (int k = 0; k < 8; ++k) {
          inside[k] =
              interior || (x + kGridDirections[k].dx >= 0 && x + kGridDirections[k].dx < w &&
                           y + kGridDirections[k].dy >= 0 && y + kGridDirections[k].dy < h);
          if (inside[k] &&
              view.traversable(static_cast<std::size_t>(static_cast<std::ptrdiff_t>(c) + offset[k]),
                               x + kGridDirections[k].dx, y + kGridDirections[k].dy))
            trav |= 1u << k;
        }
        // Goal test first, so a goal cell's neighbours are not queued after it. Goal cells are
        // never traversable, so an all-traversable neighbourhood needs no test.
        for (int k = 0; k < 8 && trav != 0xFFu; ++k) {
          const auto n = static_cast<std::uint32_t>(static_cast<std::ptrdiff_t>(c) + offset[k]);
          if (inside[k] && !(trav >> k & 1u) && view.goal(n)) {
            return finish(found(c, n, part, left, no, nd));
          }
        }
      }
      // Settled neighbours have dist <= cur < the new distance, so the test skips them too.
      // A diagonal step needs both orthogonal components (no corner cutting).
      const unsigned o = trav & 15u;
      const unsigned corner_free = ((o & (o >> 1)) & 1u) | (((o >> 1) & (o >> 2)) & 1u) << 1 |
                                   (((o >> 2) & (o >> 3)) & 1u) << 2 | ((o & (o >> 3)) & 1u) << 3;
      const unsigned diag = (trav >> 4) & corner_free;
      if (interior && both_fit) {
        relaxFour(qo, no, 0, o, d_orth);
        relaxFour(qd, nd, 4, diag, d_diag);
        continue;
      }
      for (unsigned m = o; m; m &= m - 1) {
        const auto n =
            static_cast<std::uint32_t>(static_cast<std::ptrdiff_t>(c) + offset[__builtin_ctz(m)]);
        if (d_orth >= dist[n]) continue;
        if (!orth_fits) {
          out.distance_overflow = true;
          continue;
        }
        dist[n] = static_cast<std::uint32_t>(d_orth);
        qo[no++] = n;  // room reserved for the level
      }
      for (unsigned m = diag; m; m &= m - 1) {
        const auto n = static_cast<std::uint32_t>(static_cast<std::ptrdiff_t>(c) +
                                                  offset[4 + __builtin_ctz(m)]);
        if (d_diag >= dist[n]) continue;
        if (!diag_fits) {
          out.distance_overflow = true;
          continue;
        }
        dist[n] = static_cast<std::uint32_t>(d_diag);
        qd[nd++] = n;
      }
    }
    queue.closeLevel(no, d_orth, nd, d_diag);
  }
  return finish(0);
}

/// The paper's backward search: from 'goal' (settled in 'ws'), repeatedly steps to the settled
/// 8-neighbour n minimising distance(n) + step(n, c) over legal steps (no corner cutting),
/// ties to the smaller distance(n), then direction order, until distance 0. With exact integer
/// costs that neighbour is a true predecessor, so the path's length equals the goal distance.
/// Returns the cells from the source to 'goal'; empty if 'goal' is not settled.
template <class View>
std::vector<Cell> extractGridPath(const View& view, const DijkstraWorkspace& ws,
                                  std::uint32_t goal) {
  std::vector<Cell> path;
  if (goal >= ws.size() || !ws.settled(goal)) return path;
  const int w = ws.width();
  const int h = ws.height();
  std::uint32_t c = goal;
  path.push_back({static_cast<int>(c % static_cast<std::uint32_t>(w)),
                  static_cast<int>(c / static_cast<std::uint32_t>(w))});
  while (ws.scaledDistance(c) > 0) {
    const Cell cc = path.back();
    bool ok[8];
    std::uint32_t nb[8];
    for (int k = 0; k < 8; ++k) {
      const int nx = cc.x + kGridDirections[k].dx;
      const int ny = cc.y + kGridDirections[k].dy;
      ok[k] = nx >= 0 && ny >= 0 && nx < w && ny < h;
      nb[k] = ok[k] ? static_cast<std::uint32_t>(ny * w + nx) : 0;
      ok[k] = ok[k] && view.traversable(nb[k], nx, ny);
    }
    int best = -1;
    std::uint64_t best_total = 0;
    std::uint32_t best_d = 0;
    for (int k = 0; k < 8; ++k) {
      if (!ok[k] || !ws.settled(nb[k])) continue;
      if (k >= 4 && !(ok[kDiagonalComponents[k - 4][0]] && ok[kDiagonalComponents[k - 4][1]]))
        continue;
      const std::uint32_t d = ws.scaledDistance(nb[k]);
      const std::uint64_t total =
          std::uint64_t{d} + (k < 4 ? kOrthogonalStepCost : kDiagonalStepCost);
      if (best < 0 || total < best_total || (total == best_total && d < best_d)) {
        best = k;
        best_total = total;
        best_d = d;
      }
    }
    // Every settled cell but the source has a settled predecessor with a smaller distance.
    if (best < 0 || best_d >= ws.scaledDistance(c)) break;
    c = nb[best];
    path.push_back({cc.x + kGridDirections[best].dx, cc.y + kGridDirections[best].dy});
  }
  std::reverse(path.begin(), path.end());
  return path;
}

/// Length of a grid path: 1 per orthogonal and sqrt(2) per diagonal step (exact, unscaled).
/// [Units: cells]
inline double gridPathLengthCells(const std::vector<Cell>& path) {
  double len = 0.0;
  for (std::size_t i = 1; i < path.size(); ++i) {
    const bool diagonal = path[i].x != path[i - 1].x && path[i].y != path[i - 1].y;
    len += diagonal ? 1.4142135623730951 : 1.0;
  }
  return len;
}

}  // namespace exsim
