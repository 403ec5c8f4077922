#include "sim/world.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <limits>
#include <random>

#include "grid/error.h"
#include "grid/free_region.h"
#include "grid/large_vector.h"

namespace exsim {

namespace {

// One dimension of the Felzenszwalb-Huttenlocher lower envelope of parabolas.
void distanceTransform1d(const double* f, int n, double* d, int* v, double* z) {
  const double inf = std::numeric_limits<double>::infinity();
  int k = 0;
  v[0] = 0;
  z[0] = -inf;
  z[1] = inf;
  auto intersect = [&](int q, int p) {
    return ((f[q] + double(q) * q) - (f[p] + double(p) * p)) / (2.0 * (q - p));
  };
  for (int q = 1; q < n; ++q) {
    double s = intersect(q, v[k]);
    while (s <= z[k]) {  // terminates: z[0] is -inf
      --k;
      s = intersect(q, v[k]);
    }
    ++k;
    v[k] = q;
    z[k] = s;
    z[k + 1] = inf;
  }
  k = 0;
  for (int q = 0; q < n; ++q) {
    while (z[k + 1] < q) ++k;
    const double dq = q - v[k];
    d[q] = dq * dq + f[v[k]];
  }
}

}  // namespace

namespace {

// The squared distance transform of squaredDistanceTransform, written into 'out' (one float
// per cell), with 'is_site(i)' telling the sites. The same values as the separable
// Felzenszwalb-Huttenlocher transform over a grid padded by one border cell, in one float
// per cell plus a row of scratch: the column pass is exact integer arithmetic (the distance
// to the nearest site above or below, which is what the 1D envelope of 0/infinity inputs
// gives), stored as the distance itself (below 2^24, exact in a float); the row pass runs
// the same 1D envelope in doubles over the same values as the padded grid's rows.
template <typename IsSite>
void squaredDistanceTransformInto(int width, int height, IsSite is_site, bool border_is_site,
                                  std::vector<float>& out) {
  const std::size_t n = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
  const float none = std::numeric_limits<float>::infinity();
  assignLarge(out, n, none);
  // Columns, upwards then downwards: the distance in cells to the nearest site of the column
  // (the border one cell beyond the grid, if it is a site).
  {
    std::vector<float> run(static_cast<std::size_t>(width), border_is_site ? 0.0f : none);
    for (int y = 0; y < height; ++y) {
      float* row = &out[static_cast<std::size_t>(y) * static_cast<std::size_t>(width)];
      for (int x = 0; x < width; ++x) {
        run[x] = is_site(static_cast<std::size_t>(y) * width + x) ? 0.0f : run[x] + 1.0f;
        row[x] = run[x];
      }
    }
    std::fill(run.begin(), run.end(), border_is_site ? 0.0f : none);
    for (int y = height - 1; y >= 0; --y) {
      float* row = &out[static_cast<std::size_t>(y) * static_cast<std::size_t>(width)];
      for (int x = 0; x < width; ++x) {
        run[x] = row[x] == 0.0f ? 0.0f : run[x] + 1.0f;
        row[x] = std::min(row[x], run[x]);
      }
    }
  }
  // Rows: the padded row is [border site] row [border site] when the border is a site.
  const int pad = border_is_site ? 1 : 0;
  const int w = width + 2 * pad;
  const double big = 1e30;  // a column with no site, as the padded transform had it
  std::vector<double> f(static_cast<std::size_t>(w)), d(static_cast<std::size_t>(w)),
      z(static_cast<std::size_t>(w) + 1);
  std::vector<int> v(static_cast<std::size_t>(w));
  for (int y = 0; y < height; ++y) {
    float* row = &out[static_cast<std::size_t>(y) * static_cast<std::size_t>(width)];
    if (pad) f[0] = f[static_cast<std::size_t>(w) - 1] = 0.0;
    for (int x = 0; x < width; ++x) {
      const double c = row[x];
      f[static_cast<std::size_t>(x + pad)] = c == static_cast<double>(none) ? big : c * c;
    }
    distanceTransform1d(f.data(), w, d.data(), v.data(), z.data());
    for (int x = 0; x < width; ++x)
      row[x] = static_cast<float>(d[static_cast<std::size_t>(x + pad)]);
  }
}

}  // namespace

std::vector<float> squaredDistanceTransform(int width, int height,
                                            const std::vector<std::uint8_t>& is_site,
                                            bool border_is_site) {
  std::vector<float> out;
  squaredDistanceTransformInto(
      width, height, [&](std::size_t i) { return is_site[i] != 0; }, border_is_site, out);
  return out;
}

std::shared_ptr<const World> World::prepare(std::string name, std::string source, TruthMap truth,
                                            double native_resolution_m) {
  auto world = std::make_shared<World>();
  world->native_resolution_m =
      native_resolution_m > 0.0 ? native_resolution_m : truth.geometry().resolution;
  world->name = std::move(name);
  world->source = std::move(source);
  const GridGeometry& g = truth.geometry();
  // The squared distances are whole numbers, exact in the float below 2^24.
  std::vector<float> d2;
  squaredDistanceTransformInto(
      g.width, g.height, [&](std::size_t i) { return truth[i] == CellState::Occupied; }, true, d2);
  // Whole-cell roots of the squared distances below saturation, from a table (no square
  // root per cell): root[n] = floor(sqrt(n)).
  constexpr std::uint32_t kSaturated = std::uint32_t{kClearanceMax} * kClearanceMax;
  std::vector<std::uint8_t> root(kSaturated);
  for (std::uint32_t k = 0, n = 0; n < kSaturated; ++n) {
    if ((k + 1) * (k + 1) <= n) ++k;
    root[n] = static_cast<std::uint8_t>(k);
  }
  std::vector<std::uint8_t> c = largeVector<std::uint8_t>(d2.size());
  for (std::size_t i = 0; i < d2.size(); ++i) {
    // The squared distances are whole numbers, exact in the float.
    c[i] = d2[i] >= static_cast<float>(kSaturated) ? kClearanceMax
                                                   : root[static_cast<std::uint32_t>(d2[i])];
  }
  d2 = {};
  world->clearance = Grid<std::uint8_t>(g, std::move(c));
  world->truth = std::move(truth);
  return world;
}

std::shared_ptr<const FreeComponent> World::cachedComponent(Cell cell) const {
  const GridGeometry& g = truth.geometry();
  if (!g.contains(cell) || truth.at(cell) != CellState::Free) return nullptr;
  const std::size_t ci = g.index(cell);
  std::lock_guard<std::mutex> lock(cache_mutex_);
  for (const auto& c : components_) {
    if (c->mask[ci]) return c;
  }
  auto c = std::make_shared<FreeComponent>();
  c->mask = BitMask(truth.size());
  // 4-connected: a diagonal between two wall cells is not a way through.
  std::vector<std::uint8_t> free = largeVector<std::uint8_t>(truth.size(), 0);
  for (std::size_t i = 0; i < truth.size(); ++i) free[i] = truth[i] == CellState::Free ? 1 : 0;
  std::size_t count = 0;
  for (const MaskRun& r : componentRunsHolding(g.width, g.height, free, false, ci)) {
    const std::size_t row = static_cast<std::size_t>(r.y) * static_cast<std::size_t>(g.width);
    for (int x = r.x0; x < r.x1; ++x) c->mask.set(row + static_cast<std::size_t>(x));
    count += static_cast<std::size_t>(r.x1 - r.x0);
  }
  c->size = count;
  components_.push_back(c);
  return c;
}

bool World::discSurelyClear(Vec2 center, double radius_m) const {
  const GridGeometry& g = truth.geometry();
  const Cell c = g.toCell(center.x, center.y);
  if (!g.contains(c)) return false;
  // A point of the cell is within res / sqrt 2 of its centre, and an occupied cell's square
  // (or one beyond the border) within res / sqrt 2 of that cell's centre: with clearance -
  // sqrt 2 res >= radius, no such square comes nearer than the radius, and an overlap needs
  // strictly nearer. The stored clearance is a lower bound (rounded down, saturated): false
  // then says nothing, as it may anyway; 1e-6 m covers the rounding of the products.
  return clearanceLowerBoundM(g.index(c)) - 1.4142135623730951 * g.resolution - 1e-6 >= radius_m;
}

float World::exactClearanceM(Cell cell) const {
  const GridGeometry& g = truth.geometry();
  // The nearest site: a cell just beyond the border, or an occupied cell within that and
  // (below saturation) within the stored clearance plus one cell.
  const std::int64_t bx = std::min(cell.x + 1, g.width - cell.x);
  const std::int64_t by = std::min(cell.y + 1, g.height - cell.y);
  std::int64_t best = std::min(bx * bx, by * by);
  const std::uint8_t k = clearance.at(cell);
  auto reach = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(best))));
  if (k < kClearanceMax) reach = std::min(reach, k + 1);
  for (int y = std::max(0, cell.y - reach); y <= std::min(g.height - 1, cell.y + reach); ++y) {
    for (int x = std::max(0, cell.x - reach); x <= std::min(g.width - 1, cell.x + reach); ++x) {
      if (truth.at({x, y}) != CellState::Occupied) continue;
      const std::int64_t dx = x - cell.x, dy = y - cell.y;
      best = std::min(best, dx * dx + dy * dy);
    }
  }
  return clearanceFromSquared(static_cast<double>(best));
}

const CellSet& World::cachedStartCandidates(double radius_m) const {
  std::lock_guard<std::mutex> lock(cache_mutex_);
  auto it = candidates_.find(radius_m);
  if (it == candidates_.end())
    it = candidates_.emplace(radius_m, startCandidates(*this, radius_m)).first;
  return it->second;
}

std::shared_ptr<const ReachableObservable> World::cachedReachable(Cell start,
                                                                  double cspace_radius_m,
                                                                  double max_range_m,
                                                                  bool with_witness) const {
  std::lock_guard<std::mutex> lock(cache_mutex_);
  const GridGeometry& g = truth.geometry();
  const std::size_t si = g.contains(start) ? g.index(start) : 0;
  std::shared_ptr<const ReachableObservable>* slot = nullptr;
  for (auto& r : reachable_) {
    if (r->cspace_radius_m == cspace_radius_m && r->max_range_m == max_range_m &&
        g.contains(start) && r->reachable[si]) {
      if (!with_witness || !r->witness.empty()) return r;
      slot = &r;  // the same sets, now with witnesses: replaces the entry
      break;
    }
  }
  auto r = std::make_shared<const ReachableObservable>(computeReachableObservable(
      truth, start, cspace_radius_m, max_range_m, &clearance, with_witness));
  // A start off C-space gets its own entry (its component may be found from another start).
  if (slot)
    *slot = r;
  else
    reachable_.push_back(r);
  return r;
}

CellSet::CellSet(std::size_t cells)
    : cells_(cells), words_(largeVector<std::uint64_t>((cells + 63) / 64, 0)) {}

void CellSet::finish() {
  before_.assign((words_.size() + kWordsPerCount - 1) / kWordsPerCount, 0);
  std::size_t n = 0;
  for (std::size_t k = 0; k < words_.size(); ++k) {
    if (k % kWordsPerCount == 0) before_[k / kWordsPerCount] = static_cast<std::uint32_t>(n);
    n += static_cast<std::size_t>(std::popcount(words_[k]));
  }
  size_ = n;
}

std::uint32_t CellSet::operator[](std::size_t k) const {
  // The last group with fewer than k + 1 cells before it holds the k-th.
  const auto it = std::upper_bound(before_.begin(), before_.end(), static_cast<std::uint32_t>(k));
  std::size_t word = static_cast<std::size_t>(it - before_.begin() - 1) * kWordsPerCount;
  std::size_t left = k - before_[word / kWordsPerCount];
  for (;; ++word) {
    const auto c = static_cast<std::size_t>(std::popcount(words_[word]));
    if (left < c) break;
    left -= c;
  }
  std::uint64_t bits = words_[word];
  for (; left > 0; --left) bits &= bits - 1;  // drops the lowest set bits
  return static_cast<std::uint32_t>(word * 64 + static_cast<std::size_t>(std::countr_zero(bits)));
}

void CellSet::Iterator::skip() {
  while (i_ < set_->cells_) {
    const std::uint64_t rest = set_->words_[i_ >> 6] >> (i_ & 63);
    if (rest != 0) {
      i_ += static_cast<std::size_t>(std::countr_zero(rest));
      return;
    }
    i_ = (i_ | 63) + 1;
  }
  i_ = set_->cells_;
}

CellSet startCandidates(const World& world, double radius_m) {
  const GridGeometry& g = world.truth.geometry();
  const std::size_t n = world.truth.size();
  // clearance > radius, as the float clearance says it (exactClearanceM): the clearance
  // grows with the squared distance, so that is a squared distance of at least 'need', and
  // a cell passes when no site lies nearer (sitesWithin, exact at any radius).
  std::uint64_t lo = 0;  // the first passing value in [lo, hi]
  std::uint64_t hi = static_cast<std::uint64_t>(
      std::ceil(std::pow(std::max(radius_m, 0.0) / g.resolution + 2.0, 2.0)));
  while (lo < hi) {
    const std::uint64_t mid = (lo + hi) / 2;
    if (world.clearanceFromSquared(static_cast<double>(mid)) > radius_m)
      hi = mid;
    else
      lo = mid + 1;
  }
  const auto need = static_cast<std::int64_t>(lo);
  // The largest 8-connected region of the cells that pass (the first largest by its first
  // cell), by union-find over runs of them.
  std::vector<std::uint8_t> pass =
      stateSitesWithin(world.truth, CellState::Occupied, false, true, need);
  for (std::size_t i = 0; i < n; ++i) pass[i] = pass[i] ? 0 : 1;
  const std::vector<MaskRun> runs = largestComponentRuns(g.width, g.height, pass, true);
  pass = {};
  CellSet out(n);
  for (const MaskRun& r : runs) {
    const std::size_t row = static_cast<std::size_t>(r.y) * static_cast<std::size_t>(g.width);
    for (int x = r.x0; x < r.x1; ++x) out.insert(row + static_cast<std::size_t>(x));
  }
  out.finish();
  return out;
}

Pose2 drawStart(const World& world, const CellSet& candidates, std::uint64_t seed) {
  if (candidates.empty()) {
    throw InputError("map '" + world.name +
                     "': no free cell has room for the robot, cannot place a start");
  }
  // Raw engine output only: std distributions differ between standard libraries.
  std::mt19937_64 rng(seed);
  const std::uint64_t n = candidates.size();
  const std::uint64_t limit =
      std::numeric_limits<std::uint64_t>::max() - std::numeric_limits<std::uint64_t>::max() % n;
  std::uint64_t r = rng();
  while (r >= limit) r = rng();
  const Vec2 p =
      world.truth.geometry().cellCenter(world.truth.geometry().cellAt(candidates[r % n]));
  const double u = static_cast<double>(rng() >> 11) * 0x1.0p-53;
  return {p.x, p.y, wrapAngle((2.0 * u - 1.0) * M_PI)};
}

}  // namespace exsim
