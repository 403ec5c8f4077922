#include "sim/world.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include "grid/error.h"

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

std::vector<float> squaredDistanceTransform(int width, int height,
                                            const std::vector<std::uint8_t>& is_site,
                                            bool border_is_site) {
  // Pad by one cell so the border can act as a site without special cases.
  const int pad = border_is_site ? 1 : 0;
  const int w = width + 2 * pad, h = height + 2 * pad;
  const double big = 1e30;
  std::vector<double> g(static_cast<std::size_t>(w) * h, big);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const int ix = x - pad, iy = y - pad;
      const bool inside = ix >= 0 && iy >= 0 && ix < width && iy < height;
      const bool site = inside ? is_site[static_cast<std::size_t>(iy) * width + ix] != 0 : true;
      g[static_cast<std::size_t>(y) * w + x] = site ? 0.0 : big;
    }
  }
  const int n = std::max(w, h);
  std::vector<double> f(n), d(n), z(n + 1);
  std::vector<int> v(n);
  for (int x = 0; x < w; ++x) {  // columns
    for (int y = 0; y < h; ++y) f[y] = g[static_cast<std::size_t>(y) * w + x];
    distanceTransform1d(f.data(), h, d.data(), v.data(), z.data());
    for (int y = 0; y < h; ++y) g[static_cast<std::size_t>(y) * w + x] = d[y];
  }
  for (int y = 0; y < h; ++y) {  // rows
    double* row = &g[static_cast<std::size_t>(y) * w];
    std::copy(row, row + w, f.begin());
    distanceTransform1d(f.data(), w, d.data(), v.data(), z.data());
    std::copy(d.begin(), d.begin() + w, row);
  }
  std::vector<float> out(static_cast<std::size_t>(width) * height);
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x)
      out[static_cast<std::size_t>(y) * width + x] =
          (float)g[static_cast<std::size_t>(y + pad) * w + x + pad];
  }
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
  world->component = Grid<std::int32_t>(g, -1);
  // 4-connected labelling: a diagonal between two wall cells is not a way through.
  std::vector<std::uint32_t> stack;
  std::int32_t label = 0;
  for (std::size_t i = 0; i < truth.size(); ++i) {
    if (truth[i] != CellState::Free || world->component[i] != -1) continue;
    std::size_t count = 0;
    stack.push_back(static_cast<std::uint32_t>(i));
    world->component[i] = label;
    while (!stack.empty()) {
      const std::uint32_t c = stack.back();
      stack.pop_back();
      ++count;
      const int x = static_cast<int>(c % static_cast<std::uint32_t>(g.width));
      const int y = static_cast<int>(c / static_cast<std::uint32_t>(g.width));
      const Cell nbr[4] = {{x + 1, y}, {x - 1, y}, {x, y + 1}, {x, y - 1}};
      for (const Cell& n : nbr) {
        if (!g.contains(n)) continue;
        const std::size_t j = g.index(n);
        if (truth[j] == CellState::Free && world->component[j] == -1) {
          world->component[j] = label;
          stack.push_back(static_cast<std::uint32_t>(j));
        }
      }
    }
    world->component_size.push_back(count);
    ++label;
  }
  std::vector<std::uint8_t> site(truth.size());
  for (std::size_t i = 0; i < truth.size(); ++i) site[i] = truth[i] == CellState::Occupied;
  const std::vector<float> d2 = squaredDistanceTransform(g.width, g.height, site, true);
  world->clearance = Grid<float>(g, 0.0f);
  for (std::size_t i = 0; i < d2.size(); ++i)
    world->clearance[i] = static_cast<float>(std::sqrt(d2[i]) * g.resolution);
  world->truth = std::move(truth);
  return world;
}

bool World::discSurelyClear(Vec2 center, double radius_m) const {
  const GridGeometry& g = truth.geometry();
  const Cell c = g.toCell(center.x, center.y);
  if (!g.contains(c)) return false;
  // A point of the cell is within res / sqrt 2 of its centre, and an occupied cell's square
  // (or one beyond the border) within res / sqrt 2 of that cell's centre: with clearance -
  // sqrt 2 res >= radius, no such square comes nearer than the radius, and an overlap needs
  // strictly nearer. The float clearance is trusted to 1 um.
  return clearance.at(c) - 1.4142135623730951 * g.resolution - 1e-6 >= radius_m;
}

const std::vector<std::uint32_t>& World::cachedStartCandidates(double radius_m) const {
  std::lock_guard<std::mutex> lock(cache_mutex_);
  auto it = candidates_.find(radius_m);
  if (it == candidates_.end())
    it = candidates_.emplace(radius_m, startCandidates(*this, radius_m)).first;
  return it->second;
}

std::shared_ptr<const ReachableObservable> World::cachedReachable(Cell start,
                                                                  double cspace_radius_m,
                                                                  double max_range_m) const {
  std::lock_guard<std::mutex> lock(cache_mutex_);
  const GridGeometry& g = truth.geometry();
  const std::size_t si = g.contains(start) ? g.index(start) : 0;
  for (const auto& r : reachable_) {
    if (r->cspace_radius_m == cspace_radius_m && r->max_range_m == max_range_m &&
        g.contains(start) && r->reachable[si])
      return r;
  }
  auto r = std::make_shared<const ReachableObservable>(
      computeReachableObservable(truth, start, cspace_radius_m, max_range_m, &clearance));
  // A start off C-space gets its own entry (its component may be found from another start).
  reachable_.push_back(r);
  return r;
}

std::vector<std::uint32_t> startCandidates(const World& world, double radius_m) {
  const GridGeometry& g = world.truth.geometry();
  std::vector<std::int32_t> region(world.truth.size(), -1);
  std::vector<std::size_t> sizes;
  std::vector<std::uint32_t> stack;
  auto ok = [&](std::size_t i) { return world.clearance[i] > radius_m; };
  for (std::size_t i = 0; i < region.size(); ++i) {
    if (!ok(i) || region[i] != -1) continue;
    const auto label = static_cast<std::int32_t>(sizes.size());
    std::size_t count = 0;
    region[i] = label;
    stack.push_back(static_cast<std::uint32_t>(i));
    while (!stack.empty()) {
      const std::uint32_t c = stack.back();
      stack.pop_back();
      ++count;
      const Cell cc = g.cellAt(c);
      for (int dy = -1; dy <= 1; ++dy) {
        for (int dx = -1; dx <= 1; ++dx) {
          const Cell n{cc.x + dx, cc.y + dy};
          if ((dx == 0 && dy == 0) || !g.contains(n)) continue;
          const std::size_t j = g.index(n);
          if (region[j] == -1 && ok(j)) {
            region[j] = label;
            stack.push_back(static_cast<std::uint32_t>(j));
          }
        }
      }
    }
    sizes.push_back(count);
  }
  std::vector<std::uint32_t> out;
  if (sizes.empty()) return out;
  const auto best =
      static_cast<std::int32_t>(std::max_element(sizes.begin(), sizes.end()) - sizes.begin());
  out.reserve(sizes[static_cast<std::size_t>(best)]);
  for (std::size_t i = 0; i < region.size(); ++i) {
    if (region[i] == best) out.push_back(static_cast<std::uint32_t>(i));
  }
  return out;
}

Pose2 drawStart(const World& world, const std::vector<std::uint32_t>& candidates,
                std::uint64_t seed) {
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
