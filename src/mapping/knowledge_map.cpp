#include "mapping/knowledge_map.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "grid/error.h"
#include "sensor/beam_walk.h"

namespace exsim {

void describeParameters(FrontierConfig& c, ParameterList& out) {
  out.push_back({"frontier.require_passable", &c.require_passable,
                 "a valid frontier cell has no known obstacle within the robot radius"});
  out.push_back({"frontier.min_unknown_block_m", &c.min_unknown_block_m,
                 "side B of the all-unknown square behind a valid frontier cell [m]; 0 = off", 0.0,
                 100.0});
  out.push_back({"frontier.exact_unknown_square", &c.exact_unknown_square,
                 "true: a B x B all-unknown square with the cell at a corner; false: one of the "
                 "3 x 3 aligned B-blocks around it (coarser)"});
}

KnowledgeMap::KnowledgeMap(const GridGeometry& geometry, const MappingConfig& config)
    : geometry_(geometry), config_(config) {
  if (geometry.width <= 0 || geometry.height <= 0 || !(geometry.resolution > 0.0)) {
    throw InputError("knowledge map: expected a grid with width, height and resolution > 0");
  }
  // Flat indices are stored as uint32 (and 0xFFFFFFFF is reserved).
  if (geometry.size() >= std::size_t{0xFFFFFFFFu}) {
    throw InputError("knowledge map: grid of " + std::to_string(geometry.size()) +
                     " cells is too large (at most 4294967294)");
  }
  if (!(config.robot_radius_m > 0.0) || !std::isfinite(config.robot_radius_m)) {
    throw InputError("robot.radius_m: expected a value > 0");
  }
  if (!(config.frontier.min_unknown_block_m >= 0.0)) {
    throw InputError("frontier.min_unknown_block_m: expected a value >= 0");
  }
  const std::size_t n = geometry.size();
  states_ = Grid<CellState>(geometry, CellState::Unknown);
  candidate_pos_.reset(geometry.width, geometry.height);
  near_obstacles_.assign((n + 63) / 64, 0);
  passage_.reset(geometry.width, geometry.height);

  const double rc = config.robot_radius_m / geometry.resolution;
  radius2_cells_ = static_cast<int>(std::floor(rc * rc + 1e-9));
  const int rmax = isqrtFloor(radius2_cells_);
  for (int dy = -rmax; dy <= rmax; ++dy) {
    disc_.push_back({dy, isqrtFloor(static_cast<long long>(radius2_cells_) - dy * dy)});
  }

  tiles_x_ = (geometry.width + (1 << kTileShift) - 1) >> kTileShift;
  tiles_y_ = (geometry.height + (1 << kTileShift) - 1) >> kTileShift;
  tile_known_.assign(static_cast<std::size_t>(tiles_x_) * static_cast<std::size_t>(tiles_y_), 0);

  if (config.frontier.min_unknown_block_m > 0.0) {
    square_ = std::max(1, static_cast<int>(std::lround(config.frontier.min_unknown_block_m /
                                                       geometry.resolution)));
    // For the exact rule the blocks are a prefilter: an interval of B cells always contains a
    // whole aligned interval of (B + 1) / 2 cells.
    block_ = config.frontier.exact_unknown_square ? (square_ + 1) / 2 : square_;
    blocks_x_ = (geometry.width + block_ - 1) / block_;
    blocks_y_ = (geometry.height + block_ - 1) / block_;
    block_unknown_.assign(static_cast<std::size_t>(blocks_x_) * blocks_y_, 0);
    // Cells outside the grid count as known, so a block cut by the border is never full.
    for (int by = 0; by < blocks_y_; ++by) {
      const int h = std::min(block_, geometry.height - by * block_);
      for (int bx = 0; bx < blocks_x_; ++bx) {
        const int w = std::min(block_, geometry.width - bx * block_);
        block_unknown_[static_cast<std::size_t>(by) * blocks_x_ + bx] =
            static_cast<std::uint32_t>(w * h);
      }
    }
    // Full blocks within two blocks of each block (see rejectedQuickly).
    full_near_.assign(block_unknown_.size(), 0);
    block_swept_.assign(block_unknown_.size(), 0);
    const std::uint32_t full_count = static_cast<std::uint32_t>(block_) * block_;
    for (int by = 0; by < blocks_y_; ++by)
      for (int bx = 0; bx < blocks_x_; ++bx)
        if (block_unknown_[static_cast<std::size_t>(by) * blocks_x_ + bx] == full_count)
          addFullNear(bx, by, 1);
    block_of_x_.resize(geometry.width);
    for (int x = 0; x < geometry.width; ++x)
      block_of_x_[x] = static_cast<std::uint32_t>(x / block_);
    block_row_of_y_.resize(geometry.height);
    for (int y = 0; y < geometry.height; ++y)
      block_row_of_y_[y] = static_cast<std::uint32_t>(y / block_);
    // Blocks [ceil(s / B), floor((s + square_) / B) - 1] lie wholly in [s, s + square_ - 1].
    auto spans = [this](int size, std::vector<BlockSpan>& out) {
      out.resize(static_cast<std::size_t>(std::max(0, size - square_ + 1)));
      for (std::size_t s = 0; s < out.size(); ++s) {
        const int lo = (static_cast<int>(s) + block_ - 1) / block_;
        const int hi = (static_cast<int>(s) + square_) / block_ - 1;
        out[s] = hi >= lo
                     ? BlockSpan{static_cast<std::uint32_t>(lo), static_cast<std::uint32_t>(hi)}
                     : BlockSpan{1u, 0u};
      }
    };
    spans(geometry.width, square_blocks_x_);
    spans(geometry.height, square_blocks_y_);
    single_block_spans_ = true;
    for (const auto* v : {&square_blocks_x_, &square_blocks_y_})
      for (const BlockSpan& sp : *v) single_block_spans_ = single_block_spans_ && sp.lo == sp.hi;
    // A block cut by the border is never full, so its cells are thin candidates from the start.
    const std::uint32_t full = static_cast<std::uint32_t>(block_) * block_;
    for (int by = 0; by < blocks_y_; ++by) {
      for (int bx = 0; bx < blocks_x_; ++bx) {
        if (block_unknown_[static_cast<std::size_t>(by) * blocks_x_ + bx] != full)
          openBlock(static_cast<std::uint32_t>(bx), static_cast<std::uint32_t>(by));
      }
    }
  }
}

void KnowledgeMap::openBlock(std::uint32_t bx, std::uint32_t by) {
  const int x0 = static_cast<int>(bx) * block_, y0 = static_cast<int>(by) * block_;
  const int x1 = std::min(geometry_.width, x0 + block_),
            y1 = std::min(geometry_.height, y0 + block_);
  const std::size_t w = static_cast<std::size_t>(geometry_.width);
  for (int y = y0; y < y1; ++y) {
    for (int x = x0; x < x1; ++x) {
      const std::size_t i = static_cast<std::size_t>(y) * w + static_cast<std::size_t>(x);
      if (states_[i] == CellState::Unknown && !obstacleWithinRadius(i))
        passage_[i] = PassageMap::withCrossable(static_cast<std::uint8_t>(
            (passage_[i] & (PassageMap::kFrontier | PassageMap::kRuleFailed)) |
            PassageMap::kThinCandidate));
    }
  }
  // The block no longer makes the squares around it fully unknown: the frontier cells that
  // may fail the rule now are those with a square holding it (exact rule: the square's
  // corner cell within [X0 + k - B, X0 + B - 1] along each axis, for block [X0, X0 + k)), or
  // with it among the 3 x 3 blocks around their own (aligned rule).
  if (config_.frontier.exact_unknown_square)
    rejectQuicklyIn(x0 + block_ - square_, x0 + square_ - 1, y0 + block_ - square_,
                    y0 + square_ - 1);
  else
    rejectQuicklyIn(x0 - block_, x0 + 2 * block_ - 1, y0 - block_, y0 + 2 * block_ - 1);
}

inline void KnowledgeMap::countKnownInBlock(int x, int y) {
  const std::uint32_t bx = block_of_x_[x], by = block_row_of_y_[y];
  const std::uint32_t b = by * blocks_x_ + bx;
  if (!block_swept_[b]) {
    block_swept_[b] = 1;
    swept_blocks_.push_back(b);
  }
  std::uint32_t& unknown = block_unknown_[b];
  if (unknown-- == static_cast<std::uint32_t>(block_) * block_) {
    addFullNear(static_cast<int>(bx), static_cast<int>(by), -1);
    openBlock(bx, by);
  }
}

void KnowledgeMap::addFullNear(int bx, int by, int delta) {
  for (int y = std::max(0, by - 2); y <= std::min(blocks_y_ - 1, by + 2); ++y)
    for (int x = std::max(0, bx - 2); x <= std::min(blocks_x_ - 1, bx + 2); ++x)
      full_near_[static_cast<std::size_t>(y) * blocks_x_ + x] = static_cast<std::uint8_t>(
          full_near_[static_cast<std::size_t>(y) * blocks_x_ + x] + delta);
}

std::uint8_t KnowledgeMap::recomputePassage(std::size_t index) const {
  // The rule-failed bit is a cache of isValidFrontier, kept as is.
  // Frontier membership from the states, not from the passage byte's own bit.
  const Cell c = geometry_.cellAt(index);
  const bool frontier = recomputeFrontier(c.x, c.y);
  std::uint8_t p = static_cast<std::uint8_t>((frontier ? PassageMap::kFrontier : 0) |
                                             (passage_[index] & PassageMap::kRuleFailed));
  if (recomputeTraversable(index))
    return PassageMap::withCrossable(static_cast<std::uint8_t>(p | PassageMap::kTraversable));
  if (states_[index] != CellState::Unknown || block_ == 0 || !recomputeNoObstacleNear(index))
    return PassageMap::withCrossable(p);
  const int b = block_;
  const bool swept = recountUnknownInBlock(c.x / b, c.y / b) < b * b;
  return PassageMap::withCrossable(
      static_cast<std::uint8_t>(swept ? p | PassageMap::kThinCandidate : p));
}

void KnowledgeMap::addFrontier(std::uint32_t i, int x, int y) {
  // A cell becomes a frontier cell once (when a neighbour becomes free). Most new frontier
  // cells are slivers beside a beam in swept space: they are rejected at once (as reject()
  // would right after adding them), so that the candidate counts stay near the valid
  // frontier.
  const bool rejected = rejectedQuickly(i, x, y);
  passage_[i] = PassageMap::withCrossable(static_cast<std::uint8_t>(
      passage_[i] | PassageMap::kFrontier | (rejected ? PassageMap::kRuleFailed : 0)));
  ++frontier_count_;
  if (!rejected) {
    passage_.addCandidate(x, y);
    candidate_pos_.add(x, y, static_cast<std::uint32_t>(candidates_.size()));
    candidates_.push_back(i);
  }
}

void FrontierPositions::reset(int width, int height) {
  tiles_x_ = static_cast<std::size_t>((width + kPageSide - 1) >> kPageShift);
  const std::size_t tiles =
      tiles_x_ * static_cast<std::size_t>((height + kPageSide - 1) >> kPageShift);
  pages_.assign(tiles, nullptr);
  counts_.assign(tiles, 0);
  slabs_.clear();
  free_.clear();
}

FrontierPositions& FrontierPositions::operator=(const FrontierPositions& o) {
  if (this == &o) return *this;
  tiles_x_ = o.tiles_x_;
  counts_ = o.counts_;
  pages_.assign(o.pages_.size(), nullptr);
  slabs_.clear();
  free_.clear();
  for (std::size_t t = 0; t < pages_.size(); ++t) {
    if (o.pages_[t] == nullptr) continue;
    pages_[t] = takePage();
    std::copy(o.pages_[t], o.pages_[t] + kPageCells, pages_[t]);
  }
  return *this;
}

std::uint32_t* FrontierPositions::takePage() {
  if (free_.empty()) {
    slabs_.push_back(std::make_unique<std::uint32_t[]>(kSlabPages * kPageCells));
    for (std::size_t k = kSlabPages; k-- > 0;)
      free_.push_back(slabs_.back().get() + k * kPageCells);
  }
  std::uint32_t* p = free_.back();
  free_.pop_back();
  return p;
}

void FrontierPositions::add(int x, int y, std::uint32_t pos) {
  const std::size_t t = tile(x, y);
  if (counts_[t]++ == 0) pages_[t] = takePage();
  pages_[t][offset(x, y)] = pos;
}

void FrontierPositions::remove(int x, int y) {
  const std::size_t t = tile(x, y);
  if (--counts_[t] == 0) {
    free_.push_back(pages_[t]);
    pages_[t] = nullptr;
  }
}

void KnowledgeMap::reject(std::size_t i, int x, int y) const {
  passage_[i] =
      PassageMap::withCrossable(static_cast<std::uint8_t>(passage_[i] | PassageMap::kRuleFailed));
  passage_.removeCandidate(x, y);
  unlistCandidate(static_cast<std::uint32_t>(i), x, y);
}

void KnowledgeMap::unlistCandidate(std::uint32_t i, int x, int y) const {
  // Swap with the last entry: O(1), and the vector stays dense.
  const std::uint32_t p = candidate_pos_.at(x, y);
  const std::uint32_t last = candidates_.back();
  candidates_[p] = last;
  if (last != i) {
    // Flat indices and the width fit 32 bits: a 32-bit division is the cheaper one.
    const std::uint32_t w = static_cast<std::uint32_t>(geometry_.width);
    const std::uint32_t ly = last / w;
    candidate_pos_.at(static_cast<int>(last - ly * w), static_cast<int>(ly)) = p;
  }
  candidates_.pop_back();
  candidate_pos_.remove(x, y);
}

bool KnowledgeMap::rejectedQuickly(std::size_t i, int x, int y) const {
  if (config_.frontier.require_passable && obstacleWithinRadius(i)) return true;
  if (block_ == 0) return false;
  // Every square the rule looks at lies within two blocks of the cell's block: with no full
  // block there, the cell fails (the common case: a sliver in swept space).
  if (full_near_[static_cast<std::size_t>(block_row_of_y_[y]) * blocks_x_ + block_of_x_[x]] == 0)
    return true;
  if (!config_.frontier.exact_unknown_square) return !blockTest(x, y);
  const int b = square_, w = geometry_.width, h = geometry_.height;
  if (single_block_spans_) {
    // Each square side holds exactly one whole block: the four squares hold at most four
    // blocks, one lookup each.
    const std::uint32_t full =
        static_cast<std::uint32_t>(block_) * static_cast<std::uint32_t>(block_);
    const bool right = x + b - 1 < w, left = x - b + 1 >= 0;
    const bool up = y + b - 1 < h, down = y - b + 1 >= 0;
    const std::uint32_t bx_r = right ? square_blocks_x_[static_cast<std::size_t>(x)].lo : 0;
    const std::uint32_t bx_l = left ? square_blocks_x_[static_cast<std::size_t>(x - b + 1)].lo : 0;
    auto fullIn = [&](std::uint32_t by) {
      const std::uint32_t* row = block_unknown_.data() + static_cast<std::size_t>(by) * blocks_x_;
      return (right && row[bx_r] == full) || (left && row[bx_l] == full);
    };
    if (up && fullIn(square_blocks_y_[static_cast<std::size_t>(y)].lo)) return false;
    if (down && fullIn(square_blocks_y_[static_cast<std::size_t>(y - b + 1)].lo)) return false;
    return true;
  }
  for (int q = 0; q < 4; ++q) {
    const int x_lo = (q & 1) ? x - b + 1 : x, y_lo = (q & 2) ? y - b + 1 : y;
    if (x_lo < 0 || y_lo < 0 || x_lo + b - 1 >= w || y_lo + b - 1 >= h) continue;
    if (anyFullBlockInSquare(x_lo, y_lo)) return false;
  }
  return true;
}

void KnowledgeMap::rejectQuicklyIn(int x0, int x1, int y0, int y1) {
  x0 = std::max(0, x0), y0 = std::max(0, y0);
  x1 = std::min(geometry_.width - 1, x1), y1 = std::min(geometry_.height - 1, y1);
  if (x0 > x1 || y0 > y1) return;
  const std::size_t w = static_cast<std::size_t>(geometry_.width);
  const int side = 1 << PassageMap::kBlockShift;
  // Only candidate blocks that still hold candidates are read cell by cell.
  for (int by = y0 >> PassageMap::kBlockShift; by <= y1 >> PassageMap::kBlockShift; ++by) {
    for (int bx = x0 >> PassageMap::kBlockShift; bx <= x1 >> PassageMap::kBlockShift; ++bx) {
      if (passage_.candidatesInBlock(bx, by) == 0) continue;
      const int ya = std::max(y0, by * side), yb = std::min(y1, by * side + side - 1);
      const int xa = std::max(x0, bx * side), xb = std::min(x1, bx * side + side - 1);
      for (int y = ya; y <= yb; ++y) {
        const std::uint8_t* row = passage_.data() + static_cast<std::size_t>(y) * w;
        for (int x = xa; x <= xb; ++x) {
          if (!PassageMap::isCandidate(row[x])) continue;
          const std::size_t i = static_cast<std::size_t>(y) * w + static_cast<std::size_t>(x);
          if (rejectedQuickly(i, x, y)) reject(i, x, y);
        }
      }
    }
  }
}

void KnowledgeMap::removeFrontier(std::uint32_t i, int x, int y) {
  if (!(passage_[i] & PassageMap::kRuleFailed)) {
    passage_.removeCandidate(x, y);
    unlistCandidate(i, x, y);
  }
  // The rule-failed bit only means something for frontier cells: both go.
  passage_[i] = PassageMap::withCrossable(
      static_cast<std::uint8_t>(passage_[i] & ~(PassageMap::kRuleFailed | PassageMap::kFrontier)));
  --frontier_count_;
  if (!square_pass_.empty()) square_pass_.erase(i);
}

inline void KnowledgeMap::setFreeState(std::size_t i, int x, int y) {
  states_[i] = CellState::Free;
  ++free_count_;
  countKnownInTile(x, y);
  // Free cells are never frontier cells: the frontier bits stay only until
  // fixFrontierAround removes the cell from the set, next.
  passage_[i] = PassageMap::withCrossable(
      static_cast<std::uint8_t>((obstacleWithinRadius(i) ? 0 : PassageMap::kTraversable) |
                                (passage_[i] & (PassageMap::kFrontier | PassageMap::kRuleFailed))));
  if (block_ > 0) countKnownInBlock(x, y);
}

inline void KnowledgeMap::fixFrontierAround(std::size_t i, int x, int y) {
  const CellState* s = states_.data().data();
  if (isFrontier(i)) removeFrontier(static_cast<std::uint32_t>(i), x, y);
  // A new free cell makes its unknown 4-neighbours frontier cells; nothing else changes.
  const std::size_t w = static_cast<std::size_t>(geometry_.width);
  auto touch = [&](std::size_t j, int jx, int jy) {
    if (s[j] == CellState::Unknown && !isFrontier(j)) {
      addFrontier(static_cast<std::uint32_t>(j), jx, jy);
    }
  };
  if (x > 0) touch(i - 1, x - 1, y);
  if (x + 1 < geometry_.width) touch(i + 1, x + 1, y);
  if (y > 0) touch(i - w, x, y - 1);
  if (y + 1 < geometry_.height) touch(i + w, x, y + 1);
}

void KnowledgeMap::flushFree() {
  // The per-cell arrays are touched a row apart along steep beams: cache misses dominate, so
  // fetch the lines a few cells ahead (the beam's cells are all known here). Two stages: the
  // per-cell lines kAhead cells ahead, then (once those are in cache) the frontier position
  // and the frontier vector slot a removal will write.
  constexpr std::size_t kAhead = 16;
  constexpr std::size_t kSlot = 6;
  const std::size_t n = pending_.size();
  if (newly_free_out_ != nullptr)
    for (const Pending& p : pending_) newly_free_out_->push_back(p.i);
  const std::size_t w = static_cast<std::size_t>(geometry_.width);
  const std::size_t size = passage_.size();
  const CellState* st = states_.data().data();
  const std::uint8_t* pa = passage_.data();
  for (std::size_t k = 0; k < n; ++k) {
    if (k + kAhead < n) {
      const Pending& q = pending_[k + kAhead];
      const std::size_t j = q.i;
      __builtin_prefetch(pa + j);
      if (const std::uint32_t* f = candidate_pos_.find(q.x, q.y)) __builtin_prefetch(f);
      if (j >= w) {
        __builtin_prefetch(pa + (j - w));
        __builtin_prefetch(st + (j - w));
      }
      if (j + w < size) {
        __builtin_prefetch(pa + (j + w));
        __builtin_prefetch(st + (j + w));
      }
    }
    if (k + kSlot < n) {
      const Pending& q = pending_[k + kSlot];
      if (PassageMap::isCandidate(passage_[q.i])) {
        const std::uint32_t p = candidate_pos_.at(q.x, q.y);
        if (p < candidates_.size()) __builtin_prefetch(&candidates_[p]);
      }
    }
    fixFrontierAround(pending_[k].i, pending_[k].x, pending_[k].y);
  }
  pending_.clear();
}

inline void KnowledgeMap::setOccupied(std::size_t i, int x, int y) {
  states_[i] = CellState::Occupied;
  ++occupied_count_;
  countKnownInTile(x, y);
  if (isFrontier(i)) removeFrontier(static_cast<std::uint32_t>(i), x, y);
  passage_[i] = 0;
  if (block_ > 0) countKnownInBlock(x, y);
  stampObstacle(x, y);
}

void KnowledgeMap::stampObstacle(int x, int y) {
  // Exact C-space: every cell within the disc has an obstacle nearby. Obstacles are never
  // removed, so a flag is enough, and the disc of the last stamped obstacle is flagged
  // throughout: when it is near (the next beam's hit on the same wall, a few cells on), only
  // the part of each row outside it is visited.
  const int w = geometry_.width;
  const int h = geometry_.height;
  const CellState* s = states_.data().data();
  const bool pass_rule = config_.frontier.require_passable;
  const int rmax = static_cast<int>(disc_.size() / 2);
  const bool near_last = last_stamp_.x >= 0 && std::abs(last_stamp_.x - x) <= rmax &&
                         std::abs(last_stamp_.y - y) <= rmax;
  bool blocked = false;
  // Most cells of a disc are flagged already (walls are seen again and again): the flag bits
  // give the others, in increasing x, a word of 64 cells at a time.
  std::uint64_t* bits = near_obstacles_.data();
  auto flag = [&](std::size_t off, const CellState* srow, std::uint8_t* prow, int yy, int x0,
                  int x1) {
    if (x0 > x1) return;
    const std::size_t f0 = off + static_cast<std::size_t>(x0),
                      f1 = off + static_cast<std::size_t>(x1);
    for (std::size_t wi = f0 >> 6; wi <= f1 >> 6; ++wi) {
      const std::size_t base = wi << 6;
      const unsigned lo = f0 > base ? static_cast<unsigned>(f0 - base) : 0u;
      const unsigned hi = f1 - base < 63 ? static_cast<unsigned>(f1 - base) : 63u;
      std::uint64_t todo = ~bits[wi] & (~std::uint64_t{0} << lo) & (~std::uint64_t{0} >> (63 - hi));
      bits[wi] |= todo;
      for (; todo != 0; todo &= todo - 1) {
        const int xx = static_cast<int>(base + static_cast<unsigned>(__builtin_ctzll(todo)) - off);
        // Only a cell with no obstacle near it yet can be traversable.
        blocked |= srow[xx] == CellState::Free;
        // A frontier cell with an obstacle this near fails the passable part of the rule.
        if (pass_rule && PassageMap::isCandidate(prow[xx]))
          reject(off + static_cast<std::size_t>(xx), xx, yy);
        // An obstacle within the radius: neither traversable nor thin any more.
        prow[xx] &= PassageMap::kFrontier | PassageMap::kRuleFailed;
      }
    }
  };
  for (const Span& sp : disc_) {
    const int yy = y + sp.dy;
    if (yy < 0 || yy >= h) continue;
    const int x0 = std::max(0, x - sp.half);
    const int x1 = std::min(w - 1, x + sp.half);
    const std::size_t off = static_cast<std::size_t>(yy) * static_cast<std::size_t>(w);
    const CellState* srow = s + off;
    std::uint8_t* prow = passage_.data() + off;
    const int ly = yy - last_stamp_.y;
    if (near_last && ly >= -rmax && ly <= rmax) {
      // This row of the last disc, [lx0, lx1], is flagged already.
      const int lh = disc_[static_cast<std::size_t>(ly + rmax)].half;
      const int lx0 = last_stamp_.x - lh, lx1 = last_stamp_.x + lh;
      flag(off, srow, prow, yy, x0, std::min(x1, lx0 - 1));
      flag(off, srow, prow, yy, std::max(x0, lx1 + 1), x1);
    } else {
      flag(off, srow, prow, yy, x0, x1);
    }
  }
  last_stamp_ = {x, y};
  if (blocked) ++blocked_version_;
}

bool KnowledgeMap::markFree(std::size_t index) {
  if (states_[index] != CellState::Unknown) return false;
  const Cell c = geometry_.cellAt(index);
  setFreeState(index, c.x, c.y);
  fixFrontierAround(index, c.x, c.y);
  return true;
}

bool KnowledgeMap::markOccupied(std::size_t index) {
  if (states_[index] != CellState::Unknown) return false;
  const Cell c = geometry_.cellAt(index);
  setOccupied(index, c.x, c.y);
  return true;
}

std::size_t KnowledgeMap::applyBeam(const BeamTrace& beam) {
  std::size_t changed = 0;
  const CellState* s = states_.data().data();
  const std::size_t w = static_cast<std::size_t>(geometry_.width);
  for (std::uint32_t i : beam.free_cells) {
    if (s[i] != CellState::Unknown) continue;
    const int x = static_cast<int>(i % w), y = static_cast<int>(i / w);
    setFreeState(i, x, y);
    pending_.push_back({i, x, y});
  }
  changed += pending_.size();
  flushFree();
  for (std::uint32_t i : beam.occupied_cells) changed += markOccupied(i) ? 1 : 0;
  return changed;
}

BeamResult KnowledgeMap::scanBeam(const TruthMap& truth, Vec2 origin, double angle,
                                  const ScannerConfig& config,
                                  std::vector<std::uint32_t>* newly_free) {
  BeamResult res;
  res.end = origin;
  newly_free_out_ = newly_free;
  struct Reset {
    std::vector<std::uint32_t>*& out;
    ~Reset() { out = nullptr; }
  } reset{newly_free_out_};
  if (config.divergence_rad > 0.0 || config.exit_diameter_m > 0.0) {
    traceDivergentBeam(truth, origin, angle, config, scratch_);
    res.visited = scratch_.free_cells.size() + scratch_.occupied_cells.size();
    res.changed = applyBeam(scratch_);
    res.end = scratch_.end;
    res.hit = scratch_.hit;
    return res;
  }
  const GridGeometry& g = geometry_;
  const Cell a = g.toCell(origin);
  if (!g.contains(a)) return res;
  const Cell b = beamEndCell(g, origin, angle, config.max_range_m);
  // Same min-range rule as traceBeam: centre nearer than min range -> not marked.
  const double min2 = config.min_range_m * config.min_range_m;
  const int near = config.min_range_m > 0.0
                       ? static_cast<int>(std::ceil(config.min_range_m / g.resolution + 0.5)) + 1
                       : 0;
  auto tooNear = [&](int x, int y) {
    const double cx = g.origin_x + (x + 0.5) * g.resolution - origin.x;
    const double cy = g.origin_y + (y + 0.5) * g.resolution - origin.y;
    return cx * cx + cy * cy < min2;
  };
  const CellState* t = truth.data().data();
  const CellState* s = states_.data().data();
  std::size_t changed = 0;
  constexpr std::size_t kNoHit = ~std::size_t{0};
  std::size_t hit_cell = kNoHit;
  // A cell not known free yet (rare once the scanner has turned here): out of line, so that
  // the steady-state test below stays inside the walk's loop.
  auto notFree = [&](std::size_t i, int x, int y, int step, CellState k) __attribute__((noinline)) {
    if (k == CellState::Occupied) return false;
    if (t[i] == CellState::Occupied) {
      if (!(step < near && tooNear(x, y))) hit_cell = i;
      return false;
    }
    if (!(step < near && tooNear(x, y))) {
      setFreeState(i, x, y);
      pending_.push_back({static_cast<std::uint32_t>(i), x, y});
    }
    return true;
  };
  // A steep beam meets a new cache line of every per-cell array at each cell, which no
  // hardware prefetcher follows: ask for the lines of the cell kAhead major steps on (its
  // minor coordinate rounded) in the three byte arrays a newly known cell reads (the obstacle
  // flags are bits, which stay in cache). Integer addresses, so a prefetch past an array's end
  // is harmless.
  constexpr int kAhead = 24;
  const int adx = std::abs(b.x - a.x), ady = std::abs(b.y - a.y);
  const std::ptrdiff_t ahead = [&] {
    const bool x_major = adx >= ady;
    const long long dmaj = x_major ? adx : ady, dmin = x_major ? ady : adx;
    if (dmaj == 0) return std::ptrdiff_t{0};
    const std::ptrdiff_t minor = static_cast<std::ptrdiff_t>((kAhead * dmin + dmaj / 2) / dmaj);
    const std::ptrdiff_t sx = b.x >= a.x ? 1 : -1, sy = b.y >= a.y ? g.width : -g.width;
    return x_major ? kAhead * sx + minor * sy : kAhead * sy + minor * sx;
  }();
  const auto pf = [ahead](const void* base, std::size_t i) {
    __builtin_prefetch(reinterpret_cast<const void*>(reinterpret_cast<std::uintptr_t>(base) + i +
                                                     static_cast<std::size_t>(ahead)));
  };
  const WalkResult r = walkGridLine(g, a, b, [&](std::size_t i, int x, int y, int step) {
    pf(s, i);
    pf(t, i);
    pf(passage_.data(), i);
    // Known cells were read from this same (static) truth, so they answer without reading it:
    // the steady state costs one byte load per cell.
    const CellState k = s[i];
#ifdef EXSIM_VALIDATE
    if (k != CellState::Unknown && k != t[i]) {
      throw std::logic_error(
          "knowledge map: scanBeam with a truth that disagrees with earlier beams");
    }
#endif
    return k == CellState::Free || notFree(i, x, y, step, k);
  });
  // Same order as applyBeam: free cells (states, then frontier), then the hit.
  changed += pending_.size();
  flushFree();
  if (hit_cell != kNoHit) {
    setOccupied(hit_cell, r.last.x, r.last.y);
    ++changed;
  }
  res.changed = changed;
  res.visited = static_cast<std::size_t>(r.steps);
  if (r.end == WalkEnd::Stopped) {
    res.hit = true;
    res.end = g.cellCenter(r.last);
  } else if (r.end == WalkEnd::Reached) {
    res.end = {origin.x + config.max_range_m * std::cos(angle),
               origin.y + config.max_range_m * std::sin(angle)};
  } else if (r.steps > 0) {
    res.end = g.cellCenter(r.last);
  }
  return res;
}

bool KnowledgeMap::blockTest(int x, int y) const {
  const int bx = static_cast<int>(block_of_x_[x]);
  const int by = static_cast<int>(block_row_of_y_[y]);
  const std::uint32_t full =
      static_cast<std::uint32_t>(block_) * static_cast<std::uint32_t>(block_);
  for (int yy = std::max(0, by - 1); yy <= std::min(blocks_y_ - 1, by + 1); ++yy) {
    for (int xx = std::max(0, bx - 1); xx <= std::min(blocks_x_ - 1, bx + 1); ++xx) {
      if (block_unknown_[static_cast<std::size_t>(yy) * blocks_x_ + xx] == full) return true;
    }
  }
  return false;
}

bool KnowledgeMap::anyFullBlockInSquare(int x_lo, int y_lo) const {
  const BlockSpan sx = square_blocks_x_[static_cast<std::size_t>(x_lo)];
  const BlockSpan sy = square_blocks_y_[static_cast<std::size_t>(y_lo)];
  const std::uint32_t full =
      static_cast<std::uint32_t>(block_) * static_cast<std::uint32_t>(block_);
  for (std::uint32_t by = sy.lo; by <= sy.hi; ++by) {
    const std::uint32_t* row = block_unknown_.data() + static_cast<std::size_t>(by) * blocks_x_;
    for (std::uint32_t bx = sx.lo; bx <= sx.hi; ++bx)
      if (row[bx] == full) return true;
  }
  return false;
}

bool KnowledgeMap::squareTest(int x, int y) const {
  const int b = square_;
  const int w = geometry_.width, h = geometry_.height;
  const CellState* s = states_.data().data();
  for (int q = 0; q < 4; ++q) {
    const int qx = (q & 1) ? -1 : 1;
    const int qy = (q & 2) ? -1 : 1;
    const int x_lo = qx > 0 ? x : x - b + 1, x_hi = x_lo + b - 1;
    const int y_lo = qy > 0 ? y : y - b + 1, y_hi = y_lo + b - 1;
    // Cells outside the grid count as known: the square must fit.
    if (x_lo < 0 || y_lo < 0 || x_hi >= w || y_hi >= h) continue;
    if (!anyFullBlockInSquare(x_lo, y_lo)) continue;
    // Rows nearest the frontier cell first: a sliver fails on its first rows.
    bool ok = true;
    for (int k = 0; k < b && ok; ++k) {
      const int yy = y + qy * k;
      const CellState* row = s + static_cast<std::size_t>(yy) * static_cast<std::size_t>(w);
      for (int xx = x_lo; xx <= x_hi; ++xx) {
        if (row[xx] != CellState::Unknown) {
          ok = false;
          break;
        }
      }
    }
    if (ok) {
      SquarePass& memo = square_pass_[static_cast<std::uint32_t>(y * w + x)];
      memo.bx0 = static_cast<std::uint16_t>(block_of_x_[x_lo]);
      memo.bx1 = static_cast<std::uint16_t>(block_of_x_[x_hi]);
      memo.by0 = static_cast<std::uint16_t>(block_row_of_y_[y_lo]);
      memo.by1 = static_cast<std::uint16_t>(block_row_of_y_[y_hi]);
      memo.unknown_total = unknownInBlocks(memo.bx0, memo.bx1, memo.by0, memo.by1);
      return true;
    }
  }
  return false;
}

std::uint32_t KnowledgeMap::unknownInBlocks(int bx0, int bx1, int by0, int by1) const {
  std::uint32_t total = 0;
  for (int by = by0; by <= by1; ++by)
    for (int bx = bx0; bx <= bx1; ++bx)
      total += block_unknown_[static_cast<std::size_t>(by) * blocks_x_ + bx];
  return total;
}

bool KnowledgeMap::isValidFrontier(std::size_t index) const {
  if (!isFrontier(index)) return false;
  if (passage_[index] & PassageMap::kRuleFailed) return false;
  // Both parts only turn false as cells become known, so a failure is final and cached (in
  // the passage byte, where the search reads it too).
  bool ok = !(config_.frontier.require_passable && obstacleWithinRadius(index));
  if (ok && block_ > 0) {
    if (config_.frontier.exact_unknown_square) {
      const auto memo = square_pass_.find(static_cast<std::uint32_t>(index));
      if (memo != square_pass_.end()) {
        const SquarePass& m = memo->second;
        if (unknownInBlocks(m.bx0, m.bx1, m.by0, m.by1) == m.unknown_total) return true;
        square_pass_.erase(memo);  // rescanned below; passes again only with a new total
      }
    }
    const Cell c = geometry_.cellAt(index);
    ok = config_.frontier.exact_unknown_square ? squareTest(c.x, c.y) : blockTest(c.x, c.y);
  }
  if (!ok) {
    const Cell c = geometry_.cellAt(index);
    reject(index, c.x, c.y);
  }
  return ok;
}

bool KnowledgeMap::anyValidFrontier(std::uint32_t* hint) const {
  if (passage_.candidateTotal() == 0) return false;  // valid cells are candidates
  if (hint != nullptr && *hint < passage_.size() && isValidFrontier(*hint)) return true;
  // A cell the rule rejects leaves the list (the last one takes its place): read the slot
  // again then.
  for (std::size_t k = 0; k < candidates_.size();) {
    const std::uint32_t i = candidates_[k];
    if (isValidFrontier(i)) {
      if (hint != nullptr) *hint = i;
      return true;
    }
    if (k < candidates_.size() && candidates_[k] == i) ++k;
  }
  return false;
}

std::uint64_t KnowledgeMap::knownInTiles(int tx0, int tx1, int ty0, int ty1) const {
  tx0 = std::max(tx0, 0), ty0 = std::max(ty0, 0);
  tx1 = std::min(tx1, tiles_x_ - 1), ty1 = std::min(ty1, tiles_y_ - 1);
  std::uint64_t n = 0;
  for (int ty = ty0; ty <= ty1; ++ty) {
    const std::uint32_t* row =
        tile_known_.data() + static_cast<std::size_t>(ty) * static_cast<std::size_t>(tiles_x_);
    for (int tx = tx0; tx <= tx1; ++tx) n += row[tx];
  }
  return n;
}

int KnowledgeMap::unknownInBlock(int bx, int by) const {
  if (block_ == 0 || bx < 0 || by < 0 || bx >= blocks_x_ || by >= blocks_y_) return 0;
  return static_cast<int>(block_unknown_[static_cast<std::size_t>(by) * blocks_x_ + bx]);
}

int KnowledgeMap::recountCandidatesInBlock(int bx, int by) const {
  const int side = 1 << PassageMap::kBlockShift;
  int n = 0;
  for (int y = by * side; y < std::min(geometry_.height, (by + 1) * side); ++y) {
    for (int x = bx * side; x < std::min(geometry_.width, (bx + 1) * side); ++x) {
      const std::size_t i = geometry_.index({x, y});
      n += isFrontier(i) && !(passage_[i] & PassageMap::kRuleFailed) ? 1 : 0;
    }
  }
  return n;
}

int KnowledgeMap::recountUnknownInBlock(int bx, int by) const {
  if (block_ == 0 || bx < 0 || by < 0 || bx >= blocks_x_ || by >= blocks_y_) return 0;
  int n = 0;
  for (int y = by * block_; y < std::min(geometry_.height, (by + 1) * block_); ++y) {
    for (int x = bx * block_; x < std::min(geometry_.width, (bx + 1) * block_); ++x) {
      n += states_.at({x, y}) == CellState::Unknown ? 1 : 0;
    }
  }
  return n;
}

Cell KnowledgeMap::nearestTraversable(Cell from, int max_radius_cells) const {
  // Rings of growing Chebyshev radius k; a ring at k holds no cell nearer than k, so stop once
  // k^2 exceeds the best squared distance found.
  long long best_d2 = std::numeric_limits<long long>::max();
  std::size_t best_i = 0;
  Cell best{-1, -1};
  const long long rmax2 = static_cast<long long>(max_radius_cells) * max_radius_cells;
  for (int k = 0; k <= max_radius_cells; ++k) {
    if (static_cast<long long>(k) * k > best_d2) break;
    for (int dy = -k; dy <= k; ++dy) {
      const bool edge_row = dy == -k || dy == k;
      for (int dx = -k; dx <= k; dx += edge_row ? 1 : 2 * k) {
        const Cell c{from.x + dx, from.y + dy};
        if (!geometry_.contains(c)) {
          if (k == 0) break;
          continue;
        }
        const long long d2 = static_cast<long long>(dx) * dx + static_cast<long long>(dy) * dy;
        if (d2 > rmax2) continue;
        const std::size_t i = geometry_.index(c);
        if (!isTraversable(i)) continue;
        if (d2 < best_d2 || (d2 == best_d2 && i < best_i)) {
          best_d2 = d2;
          best_i = i;
          best = c;
        }
        if (k == 0) break;
      }
    }
  }
  return best;
}

std::vector<std::uint32_t> KnowledgeMap::frontierCells() const {
  std::vector<std::uint32_t> out;
  out.reserve(frontier_count_);
  const std::uint8_t* p = passage_.data();
  for (std::size_t i = 0; i < passage_.size(); ++i)
    if (p[i] & PassageMap::kFrontier) out.push_back(static_cast<std::uint32_t>(i));
  return out;
}

std::vector<std::uint32_t> KnowledgeMap::recomputeFrontiers() const {
  std::vector<std::uint32_t> out;
  const int w = geometry_.width, h = geometry_.height;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      if (recomputeFrontier(x, y))
        out.push_back(static_cast<std::uint32_t>(geometry_.index({x, y})));
  return out;
}

bool KnowledgeMap::recomputeFrontier(int x, int y) const {
  const int w = geometry_.width, h = geometry_.height;
  auto isFree = [&](int xx, int yy) { return states_.at({xx, yy}) == CellState::Free; };
  return states_.at({x, y}) == CellState::Unknown &&
         ((x > 0 && isFree(x - 1, y)) || (x + 1 < w && isFree(x + 1, y)) ||
          (y > 0 && isFree(x, y - 1)) || (y + 1 < h && isFree(x, y + 1)));
}

bool KnowledgeMap::recomputeTraversable(std::size_t index) const {
  return states_[index] == CellState::Free && recomputeNoObstacleNear(index);
}

bool KnowledgeMap::recomputeNoObstacleNear(std::size_t index) const {
  const Cell c = geometry_.cellAt(index);
  const int r = isqrtFloor(radius2_cells_);
  for (int dy = -r; dy <= r; ++dy) {
    for (int dx = -r; dx <= r; ++dx) {
      if (dx * dx + dy * dy > radius2_cells_) continue;
      const Cell n{c.x + dx, c.y + dy};
      if (geometry_.contains(n) && states_.at(n) == CellState::Occupied) return false;
    }
  }
  return true;
}

}  // namespace exsim
