#include "sim/reachable.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>
#include <numeric>
#include <utility>

#include "grid/free_region.h"
#include "grid/large_vector.h"
#include "sensor/beam_walk.h"
#include "sim/world.h"

namespace exsim {

namespace {

ReachableObservable emptyResult(const TruthMap& truth, double radius, double range) {
  ReachableObservable r;
  r.cspace_radius_m = radius;
  r.max_range_m = range;
  r.reachable = BitMask(truth.size());
  r.observable = BitMask(truth.size());
  r.witness.assign(truth.size(), ReachableObservable::kNone);
  return r;
}

void finish(const TruthMap& truth, ReachableObservable& r) {
  r.reachable_cells = r.reachable.count();
  r.observable_cells = r.observable.count();
  const double res = truth.geometry().resolution;
  r.observable_area_m2 = static_cast<double>(r.observable_cells) * res * res;
}

}  // namespace

bool lineOfSight(const TruthMap& truth, Cell from, Cell to, double range_cells) {
  const double dx = to.x - from.x, dy = to.y - from.y;
  if (dx * dx + dy * dy > range_cells * range_cells) return false;
  const GridGeometry& g = truth.geometry();
  const WalkResult w = walkGridLine(
      g, from, to, [&](std::size_t i, int, int, int) { return truth[i] != CellState::Occupied; });
  return w.end == WalkEnd::Reached;
}

namespace {

// 1 where the knowledge map's rule holds on the truth: free, and no occupied centre within
// floor(rc^2) cells^2 (the outside of the grid is no obstacle): no site nearer than
// r2 + 1, exactly, by sitesWithin.
std::vector<std::uint8_t> cspaceMask(const TruthMap& truth, double cspace_radius_m) {
  const GridGeometry& g = truth.geometry();
  const double rc = cspace_radius_m / g.resolution;
  const auto r2 = static_cast<std::int64_t>(std::floor(rc * rc + 1e-9));
  std::vector<std::uint8_t> near =
      stateSitesWithin(truth, CellState::Occupied, false, false, r2 + 1);
  for (std::size_t i = 0; i < truth.size(); ++i) near[i] = truth[i] == CellState::Free && !near[i];
  return near;
}

std::vector<std::uint8_t> componentOf(const TruthMap& truth, Cell start, double cspace_radius_m) {
  const GridGeometry& g = truth.geometry();
  std::vector<std::uint8_t> out = largeVector<std::uint8_t>(truth.size(), 0);
  if (!g.contains(start)) return out;
  std::vector<std::uint8_t> ok = cspaceMask(truth, cspace_radius_m);
  const double rc = cspace_radius_m / g.resolution;
  const int w = g.width, h = g.height;
  auto in = [&](int x, int y) {
    return x >= 0 && y >= 0 && x < w && y < h && ok[static_cast<std::size_t>(y) * w + x];
  };
  // A start off C-space (a --start close to a wall) grows from the nearest C-space cell
  // within twice the radius, as planning starts from the nearest traversable cell.
  if (!in(start.x, start.y)) {
    const int reach = static_cast<int>(std::ceil(2.0 * rc));
    long best = -1;
    Cell seed = start;
    for (int dy = -reach; dy <= reach; ++dy) {
      for (int dx = -reach; dx <= reach; ++dx) {
        const long dd = static_cast<long>(dx) * dx + static_cast<long>(dy) * dy;
        if (dd > static_cast<long>(reach) * reach || !in(start.x + dx, start.y + dy)) continue;
        if (best < 0 || dd < best) {
          best = dd;
          seed = {start.x + dx, start.y + dy};
        }
      }
    }
    if (best < 0) return out;
    start = seed;
  }
  // 8-connected without corner cutting (as the planner's search) is 4-connected: a diagonal
  // step is allowed only when both cells beside it are in, and those two 4-steps make it.
  for (const MaskRun& r : componentRunsHolding(w, h, ok, false, g.index(start))) {
    std::uint8_t* row = out.data() + static_cast<std::size_t>(r.y) * static_cast<std::size_t>(w);
    std::fill(row + r.x0, row + r.x1, std::uint8_t{1});
  }
  return out;
}

}  // namespace

std::vector<std::uint8_t> reachableComponent(const TruthMap& truth, Cell start,
                                             double cspace_radius_m) {
  return componentOf(truth, start, cspace_radius_m);
}

namespace {

// Remembers, per cell, the witness whose line of sight to it was tried last (and failed, or
// the cell would be observable), so that the growth does not trace the same line again.
// Direct-mapped and lossy: a cell whose entry was taken by another is traced again, which
// gives the same answer, so the memo only saves work; it costs a fixed few MB instead of
// 4 bytes a cell.
class TriedMemo {
 public:
  explicit TriedMemo(std::size_t cells) {
    std::size_t n = 1024;
    while (n < cells / 8 && n < (std::size_t{1} << 20)) n <<= 1;
    slots_.assign(n, Slot{ReachableObservable::kNone, ReachableObservable::kNone});
    mask_ = n - 1;
  }
  // True if the line from 'w' to 'j' was tried already; else records that it is now.
  bool testAndSet(std::uint32_t j, std::uint32_t w) {
    Slot& s = slots_[(j * 0x9E3779B1u >> 7) & mask_];
    if (s.cell == j && s.witness == w) return true;
    s = {j, w};
    return false;
  }

 private:
  struct Slot {
    std::uint32_t cell, witness;
  };
  std::vector<Slot> slots_;
  std::size_t mask_ = 0;
};

// A cell (its coordinates and index) with the cell of R that the growth carries to it.
struct Carried {
  int x, y;
  std::uint32_t index, source;
  // The source's coordinates and clearance (0 without clearances), carried along so that no
  // entry looks them up again.
  int sx, sy;
  std::uint32_t source_clearance;
};

// One bit per cell.
class BitPlane {
 public:
  explicit BitPlane(std::size_t n) : words_(largeVector<std::uint64_t>((n + 63) / 64, 0)) {}
  bool get(std::size_t i) const { return (words_[i >> 6] >> (i & 63)) & 1u; }
  void set(std::size_t i) { words_[i >> 6] |= std::uint64_t{1} << (i & 63); }

 private:
  std::vector<std::uint64_t> words_;
};

}  // namespace

ReachableObservable computeReachableObservable(const TruthMap& truth, Cell start,
                                               double cspace_radius_m, double max_range_m,
                                               const Grid<std::uint8_t>* clearance,
                                               bool keep_witness) {
  ReachableObservable r;
  r.cspace_radius_m = cspace_radius_m;
  r.max_range_m = max_range_m;
  const GridGeometry& g = truth.geometry();
  // Bytes while growing (the loops below read them cell by cell), bits in the result.
  std::vector<std::uint8_t> reach = componentOf(truth, start, cspace_radius_m);
  std::vector<std::uint8_t> obs;  // R is part of it
  obs.reserve(reach.size());
  adviseHugePages(obs.data(), reach.size());
  obs.assign(reach.begin(), reach.end());
  auto done = [&] {
    r.reachable = BitMask(reach);
    reach = {};
    r.observable = BitMask(obs);
    obs = {};
    finish(truth, r);
  };
  if (keep_witness) r.witness.assign(truth.size(), ReachableObservable::kNone);
  const double range = max_range_m / g.resolution;
  bool any = false;
  for (std::size_t i = 0; i < truth.size(); ++i) {
    if (!reach[i]) continue;
    any = true;
    if (keep_witness) r.witness[i] = static_cast<std::uint32_t>(i);
  }
  if (!any) {
    done();
    return r;
  }
  const int w = g.width, h = g.height;
  // lineOfSight(from, to), first by the clearances when given: every cell of the Bresenham
  // line has its centre within half a cell of the segment, so within |to - from| + 1/2 of
  // either end; when no occupied centre is that close to one end, the line is clear. The
  // stored clearance k (whole cells) is a lower bound, and k > |to - from| + 1 is
  // (k - 1)^2 > |to - from|^2 in integers.
  auto clearanceOf = [&](std::size_t i) -> std::uint32_t {
    return clearance ? (*clearance)[i] : 0u;
  };
  const double range2 = range * range;
  auto visible = [&](Cell from, std::uint32_t from_clearance, Cell to, std::size_t to_i) {
    const std::int64_t dx = to.x - from.x, dy = to.y - from.y;
    const std::int64_t dd = dx * dx + dy * dy;
    if (static_cast<double>(dd) > range2) return false;
    const std::int64_t k = std::max(from_clearance, clearanceOf(to_i));
    if (k > 1 && (k - 1) * (k - 1) > dd) return true;
    return lineOfSight(truth, from, to, range);
  };
  // The cells accepted outside R, each with its witness, first in first out; a deque frees
  // the entries taken as it goes.
  struct Accepted {
    std::uint32_t index, witness;
  };
  std::deque<Accepted> queue;
  // Step 1 accepts cells a layer at a time into 'layer_accepted'; step 2 straight into the
  // queue.
  std::vector<Accepted> layer_accepted, last_layer_accepted;
  bool in_step_1 = true;
  auto accept = [&](std::size_t j, std::uint32_t wit) {
    obs[j] = 1;
    if (keep_witness) r.witness[j] = wit;
    const Accepted entry{static_cast<std::uint32_t>(j), wit};
    if (in_step_1)
      layer_accepted.push_back(entry);
    else
      queue.push_back(entry);
  };
  // Step 2 does nothing for a cell whose 8-neighbours are all observable or not free, and
  // observable cells only ever grow: such cells need not wait in the queue. Most of the band
  // is such once the next layer is done, so step 1 queues only the rest, in the order
  // accepted (the queue held one entry per accepted cell: 8 bytes each, most of the
  // computation's memory).
  auto queueUnfinished = [&](const std::vector<Accepted>& cells) {
    for (const Accepted& a : cells) {
      const Cell c = g.cellAt(a.index);
      bool open = false;
      for (int dy = -1; dy <= 1 && !open; ++dy) {
        for (int dx = -1; dx <= 1 && !open; ++dx) {
          const Cell n{c.x + dx, c.y + dy};
          if (!g.contains(n)) continue;
          const std::size_t j = g.index(n);
          open = !obs[j] && truth[j] == CellState::Free;
        }
      }
      if (open) queue.push_back(a);
    }
  };
  // 1. Every free cell outside R is tried from a near cell of R: the one a breadth-first
  //    growth from R (8-connected, over free cells) carries to it. Along a wall that is about
  //    the foot of the perpendicular, which sees it. A cell any line of sight reaches is
  //    8-connected to R by that line's cells, so the growth reaches it.
  {
    BitPlane visited(truth.size());  // R and the cells the growth has carried a source to
    std::vector<Carried> layer, next;
    auto inside = [&](int x, int y) { return x >= 0 && y >= 0 && x < w && y < h; };
    // The seeds: R's cells with an 8-neighbour outside R.
    for (int y = 0; y < h; ++y) {
      const std::uint8_t* row = &reach[static_cast<std::size_t>(y) * w];
      const std::uint8_t* up = y + 1 < h ? row + w : nullptr;
      const std::uint8_t* down = y > 0 ? row - w : nullptr;
      for (int x = 0; x < w; ++x) {
        if (!row[x]) continue;
        const std::size_t i = static_cast<std::size_t>(y) * w + x;
        visited.set(i);
        const int x0 = std::max(0, x - 1), x1 = std::min(w - 1, x + 1);
        bool edge = false;
        for (int xx = x0; xx <= x1 && !edge; ++xx)
          edge = !row[xx] || (up && !up[xx]) || (down && !down[xx]);
        if (edge)
          layer.push_back({x, y, static_cast<std::uint32_t>(i), static_cast<std::uint32_t>(i), x, y,
                           clearanceOf(i)});
      }
    }
    // The band outside R is about the C-space radius deep; deeper cells (behind openings) are
    // left to step 2, which grows from the cells seen.
    const int depth = static_cast<int>(std::ceil(2.0 * cspace_radius_m / g.resolution)) + 2;
    for (int d = 0; d < depth && !layer.empty(); ++d) {
      next.clear();
      for (const Carried& c : layer) {
        for (int dy = -1; dy <= 1; ++dy) {
          for (int dx = -1; dx <= 1; ++dx) {
            const int nx = c.x + dx, ny = c.y + dy;
            if (!inside(nx, ny)) continue;
            const std::size_t j = static_cast<std::size_t>(ny) * w + nx;
            if (visited.get(j) || truth[j] != CellState::Free) continue;
            visited.set(j);
            next.push_back(
                {nx, ny, static_cast<std::uint32_t>(j), c.source, c.sx, c.sy, c.source_clearance});
            if (visible({c.sx, c.sy}, c.source_clearance, {nx, ny}, j)) accept(j, c.source);
          }
        }
      }
      layer.swap(next);
      // The layer before this one has all its neighbours visited now.
      queueUnfinished(last_layer_accepted);
      last_layer_accepted.swap(layer_accepted);
      layer_accepted.clear();
    }
    queueUnfinished(last_layer_accepted);
    queueUnfinished(layer_accepted);
    last_layer_accepted = {};
    layer_accepted = {};
    in_step_1 = false;
  }
  // 2. The rest (corners, cells behind openings) is grown from seen neighbours: a cell n next
  //    to a cell c seen from w is tried from w (once per distinct w), then from the first cell
  //    of R met going from n through c and on (once per direction): through an opening this
  //    finds the viewpoints at the edge of the cone, which the nearest cells of R are not.
  TriedMemo tried(truth.size());
  BitPlane tried_dirs(truth.size());
  const int far = static_cast<int>(std::ceil(range)) + 1;
  // The 32 primitive steps (gcd 1) of at most 3 cells per axis, by angle.
  std::vector<std::pair<int, int>> dirs;
  for (int dy = -3; dy <= 3; ++dy)
    for (int dx = -3; dx <= 3; ++dx)
      if (std::gcd(std::abs(dx), std::abs(dy)) == 1) dirs.emplace_back(dx, dy);
  std::sort(dirs.begin(), dirs.end(), [](auto a, auto b) {
    return std::atan2(a.second, a.first) < std::atan2(b.second, b.first);
  });
  auto walkToReachable = [&](Cell n, int first_dx, int first_dy) {
    for (int k = -1; k < static_cast<int>(dirs.size()); ++k) {
      const int dx = k < 0 ? first_dx : dirs[static_cast<std::size_t>(k)].first;
      const int dy = k < 0 ? first_dy : dirs[static_cast<std::size_t>(k)].second;
      if (k >= 0 && dx == first_dx && dy == first_dy) continue;
      std::uint32_t found = ReachableObservable::kNone;
      const int steps = far / std::max(std::abs(dx), std::abs(dy)) + 1;
      walkGridLine(g, n, {n.x + dx * steps, n.y + dy * steps},
                   [&](std::size_t i, int x, int y, int) {
                     if (truth[i] == CellState::Occupied) return false;
                     const double ex = x - n.x, ey = y - n.y;
                     if (ex * ex + ey * ey > range * range) return false;
                     if (reach[i]) {
                       found = static_cast<std::uint32_t>(i);
                       return false;
                     }
                     return true;
                   });
      if (found != ReachableObservable::kNone &&
          visible(g.cellAt(found), clearanceOf(found), n, g.index(n)))
        return found;
    }
    return ReachableObservable::kNone;
  };
  while (!queue.empty()) {
    const Accepted c = queue.front();
    queue.pop_front();
    const std::uint32_t wit = c.witness;
    const Cell cc = g.cellAt(c.index);
    const Cell wc = g.cellAt(wit);
    const std::uint32_t wit_clearance = clearanceOf(wit);
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        if (dx == 0 && dy == 0) continue;
        const Cell n{cc.x + dx, cc.y + dy};
        if (!g.contains(n)) continue;
        const std::size_t j = g.index(n);
        if (obs[j] || truth[j] != CellState::Free) continue;
        if (!tried.testAndSet(static_cast<std::uint32_t>(j), wit)) {
          if (visible(wc, wit_clearance, n, j)) {
            accept(j, wit);
            continue;
          }
        }
        // Then, once per cell, walks from n to the first cell of R in 24 directions (the
        // primitive steps up to 3 cells), the one through c first.
        if (tried_dirs.get(j)) continue;
        tried_dirs.set(j);
        const std::uint32_t found = walkToReachable(n, -dx, -dy);
        if (found != ReachableObservable::kNone) accept(j, found);
      }
    }
  }
  done();
  return r;
}

ReachableObservable bruteForceReachableObservable(const TruthMap& truth, Cell start,
                                                  double cspace_radius_m, double max_range_m) {
  ReachableObservable r = emptyResult(truth, cspace_radius_m, max_range_m);
  const GridGeometry& g = truth.geometry();
  r.reachable = BitMask(reachableComponent(truth, start, cspace_radius_m));
  const double range = max_range_m / g.resolution;
  std::vector<std::uint32_t> sources;
  for (std::size_t i = 0; i < truth.size(); ++i)
    if (r.reachable[i]) sources.push_back(static_cast<std::uint32_t>(i));
  for (std::size_t i = 0; i < truth.size(); ++i) {
    if (truth[i] != CellState::Free) continue;
    const Cell c = g.cellAt(i);
    for (const std::uint32_t s : sources) {
      if (lineOfSight(truth, g.cellAt(s), c, range)) {
        r.observable.set(i);
        r.witness[i] = s;
        break;
      }
    }
  }
  finish(truth, r);
  return r;
}

}  // namespace exsim
