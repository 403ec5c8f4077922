#include "grid/free_region.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <type_traits>

#include "grid/error.h"
#include "grid/large_vector.h"

namespace exsim {

namespace {

constexpr std::int32_t kNoSite = std::numeric_limits<std::int32_t>::max();

// Throws unless 'cells' is the size of a width x height grid ('what' names the function).
void checkMaskSize(int width, int height, std::size_t cells, const char* what) {
  if (width < 0 || height < 0 ||
      cells != static_cast<std::size_t>(width) * static_cast<std::size_t>(height))
    throw std::invalid_argument(std::string(what) + ": mask size does not match the grid");
}

// Lower envelope of parabolas (x - p)^2 + f[p] over p in [0, n), evaluated at x in [0, n).
// f < 0 marks "no site". All inputs are integers below 2^26, so the intersections are
// rationals with small denominators: IEEE division resolves every comparison exactly and the
// result does not depend on the machine.
void envelope1d(const std::vector<double>& f, int n, std::vector<int>& v, std::vector<double>& z,
                std::vector<double>& out) {
  const double inf = std::numeric_limits<double>::infinity();
  int k = -1;
  for (int q = 0; q < n; ++q) {
    if (f[q] < 0) continue;
    double s = -inf;
    while (k >= 0) {
      const int p = v[k];
      s = ((f[q] + static_cast<double>(q) * q) - (f[p] + static_cast<double>(p) * p)) /
          (2.0 * (q - p));
      if (s <= z[k]) {
        --k;
      } else {
        break;
      }
    }
    ++k;
    v[k] = q;
    z[k] = k == 0 ? -inf : s;
  }
  if (k < 0) {
    for (int x = 0; x < n; ++x) out[x] = -1;
    return;
  }
  z[k + 1] = inf;
  int j = 0;
  for (int x = 0; x < n; ++x) {
    while (z[j + 1] < x) ++j;
    const double d = x - v[j];
    out[x] = d * d + f[v[j]];
  }
}

// Components of a mask, found on horizontal runs of cells (union-find over runs that touch
// in neighbouring rows), which is much faster than a cell-by-cell flood on large maps.
struct RunComponents {
  using Run = MaskRun;
  std::vector<Run> runs;
  std::vector<std::int32_t> component;  // per run, 0..count-1
  std::vector<std::size_t> sizes;       // cells per component

  // The component with the most cells, the first such: components are numbered by their
  // first run, so that is the one whose first cell comes first in row-major order. Needs a
  // component.
  std::int32_t firstLargest() const {
    std::size_t best = 0;
    for (std::size_t c = 1; c < sizes.size(); ++c)
      if (sizes[c] > sizes[best]) best = c;
    return static_cast<std::int32_t>(best);
  }
  // The runs of component 'id', in order.
  std::vector<MaskRun> runsOf(std::int32_t id) const {
    std::vector<MaskRun> out;
    for (std::size_t r = 0; r < runs.size(); ++r)
      if (component[r] == id) out.push_back(runs[r]);
    return out;
  }

  // Writes 'value' into 'out' for every cell of the runs whose component satisfies 'pick'.
  template <typename Pick>
  void paint(int width, std::vector<std::uint8_t>& out, Pick pick) const {
    for (std::size_t r = 0; r < runs.size(); ++r) {
      if (!pick(component[r])) continue;
      const auto& run = runs[r];
      std::fill(out.begin() +
                    static_cast<std::ptrdiff_t>(static_cast<std::size_t>(run.y) * width + run.x0),
                out.begin() +
                    static_cast<std::ptrdiff_t>(static_cast<std::size_t>(run.y) * width + run.x1),
                std::uint8_t{1});
    }
  }
};

RunComponents labelRuns(int w, int h, const std::vector<std::uint8_t>& mask, bool eight) {
  RunComponents rc;
  std::vector<std::int32_t> parent;
  const auto find = [&](std::int32_t a) {
    while (parent[a] != a) a = parent[a] = parent[parent[a]];
    return a;
  };
  std::size_t prev_begin = 0, prev_end = 0;
  for (int y = 0; y < h; ++y) {
    const std::size_t row = static_cast<std::size_t>(y) * w;
    const std::size_t cur_begin = rc.runs.size();
    for (int x = 0; x < w;) {
      if (!mask[row + x]) {
        ++x;
        continue;
      }
      int x1 = x;
      while (x1 < w && mask[row + x1]) ++x1;
      rc.runs.push_back({y, x, x1});
      parent.push_back(static_cast<std::int32_t>(parent.size()));
      x = x1;
    }
    const std::size_t cur_end = rc.runs.size();
    // Two-pointer sweep: runs of this row against runs of the previous row.
    const int reach = eight ? 1 : 0;
    std::size_t p = prev_begin;
    for (std::size_t c = cur_begin; c < cur_end; ++c) {
      const auto& cr = rc.runs[c];
      while (p < prev_end && rc.runs[p].x1 + reach <= cr.x0) ++p;
      for (std::size_t q = p; q < prev_end && rc.runs[q].x0 < cr.x1 + reach; ++q) {
        const std::int32_t a = find(static_cast<std::int32_t>(q));
        const std::int32_t b = find(static_cast<std::int32_t>(c));
        if (a != b) parent[std::max(a, b)] = std::min(a, b);
      }
    }
    prev_begin = cur_begin;
    prev_end = cur_end;
  }
  // Components numbered in order of their first run (bottom row first, then left to right).
  rc.component.assign(rc.runs.size(), -1);
  std::vector<std::int32_t> id_of_root(rc.runs.size(), -1);
  for (std::size_t r = 0; r < rc.runs.size(); ++r) {
    const std::int32_t root = find(static_cast<std::int32_t>(r));
    if (id_of_root[root] < 0) {
      id_of_root[root] = static_cast<std::int32_t>(rc.sizes.size());
      rc.sizes.push_back(0);
    }
    rc.component[r] = id_of_root[root];
    rc.sizes[id_of_root[root]] += static_cast<std::size_t>(rc.runs[r].x1 - rc.runs[r].x0);
  }
  return rc;
}

}  // namespace

std::vector<std::int32_t> squaredDistanceToSites(int width, int height,
                                                 const std::vector<std::uint8_t>& is_site,
                                                 bool outside_is_site) {
  checkMaskSize(width, height, is_site.size(), "squaredDistanceToSites");
  const std::size_t n = is_site.size();
  // One array: the column pass writes its distances into the result, the row pass replaces
  // each row by its envelope (a row's values are copied out first).
  std::vector<std::int32_t> result = largeVector<std::int32_t>(n, kNoSite);
  if (n == 0) return result;
  // Pass 1, per column: distance to the nearest site in the same column (-1 = none), swept
  // a whole row at a time so that memory is read in order.
  std::int32_t* g = result.data();
  const std::int32_t none = -1;
  for (int y = 0; y < height; ++y) {
    const std::size_t row = static_cast<std::size_t>(y) * width;
    for (int x = 0; x < width; ++x) {
      const std::size_t i = row + x;
      if (is_site[i]) {
        g[i] = 0;
      } else if (y > 0 && g[i - width] >= 0) {
        g[i] = g[i - width] + 1;
      } else {
        g[i] = (y == 0 && outside_is_site) ? 1 : none;
      }
    }
  }
  for (int y = height - 1; y >= 0; --y) {
    const std::size_t row = static_cast<std::size_t>(y) * width;
    for (int x = 0; x < width; ++x) {
      const std::size_t i = row + x;
      std::int32_t below = none;
      if (y + 1 < height) {
        if (g[i + width] >= 0) below = g[i + width] + 1;
      } else if (outside_is_site) {
        below = 1;
      }
      if (below >= 0 && (g[i] < 0 || below < g[i])) g[i] = below;
    }
  }
  // Pass 2, per row: lower envelope over the row, with the outside as two extra sites at
  // x = -1 and x = width when asked.
  const int m = width + 2;
  std::vector<double> f(m), out(m), z(m + 1);
  std::vector<int> v(m);
  for (int y = 0; y < height; ++y) {
    std::int32_t* row = g + static_cast<std::size_t>(y) * width;
    f[0] = outside_is_site ? 0.0 : -1.0;
    f[m - 1] = f[0];
    for (int x = 0; x < width; ++x) {
      const std::int32_t gv = row[x];
      f[x + 1] = gv < 0 ? -1.0 : static_cast<double>(gv) * gv;
    }
    envelope1d(f, m, v, z, out);
    for (int x = 0; x < width; ++x) {
      const double d = out[x + 1];
      row[x] = d < 0 ? kNoSite : static_cast<std::int32_t>(d);
    }
  }
  return result;
}

namespace {

// sitesWithin for sites 'is_site(i)', with the capped vertical distances stored as T (one
// byte a cell for the usual radii: the array is the pass's memory traffic). The loops are
// written for the vectoriser: 32-bit arithmetic, no branch on the data.
template <typename T, typename IsSite>
std::vector<std::uint8_t> sitesWithinAs(int width, int height, IsSite is_site, bool outside_is_site,
                                        std::int64_t cap, const std::vector<std::int64_t>& half) {
  const std::size_t n = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
  const std::size_t w = static_cast<std::size_t>(width);
  // Pass 1, per column: the vertical distance to the nearest site, capped (rows in order).
  const auto capped = static_cast<std::uint32_t>(cap);
  const std::uint32_t edge = outside_is_site ? 1u : capped;  // from the row beyond the grid
  std::vector<T> g = largeVector<T>(n, static_cast<T>(capped));
  for (int y = 0; y < height; ++y) {
    T* row = g.data() + static_cast<std::size_t>(y) * w;
    const T* up = y > 0 ? row - w : nullptr;
    const std::size_t base = static_cast<std::size_t>(y) * w;
    for (std::size_t x = 0; x < w; ++x) {
      const std::uint32_t from = up ? std::min<std::uint32_t>(up[x] + 1u, capped) : edge;
      row[x] = static_cast<T>(is_site(base + x) ? 0u : from);
    }
  }
  for (int y = height - 1; y >= 0; --y) {
    T* row = g.data() + static_cast<std::size_t>(y) * w;
    const T* down = y + 1 < height ? row + w : nullptr;
    for (std::size_t x = 0; x < w; ++x) {
      const std::uint32_t from = down ? std::min<std::uint32_t>(down[x] + 1u, capped) : edge;
      row[x] = static_cast<T>(std::min<std::uint32_t>(row[x], from));
    }
  }
  // Pass 2, per row: cell x is near if some column x' blocks it, x' - half <= x <= x' + half:
  // the largest right end of the columns up to x, and the smallest left end from x on. The
  // outside columns -1 and width are sites at distance 0 when asked. A column that blocks
  // nothing gets a half-width so negative that it never sets an end. The result reuses the
  // distances' rows when T is a byte (each row is read before it is written).
  constexpr std::int32_t kNoBlock = -(std::int32_t{1} << 30);
  std::vector<std::int32_t> half32(half.size());
  for (std::size_t k = 0; k < half.size(); ++k)
    half32[k] = half[k] >= 0 ? static_cast<std::int32_t>(half[k]) : kNoBlock;
  std::vector<std::uint8_t> near;
  if constexpr (!std::is_same_v<T, std::uint8_t>) near = largeVector<std::uint8_t>(n, 0);
  const std::int32_t h0 = outside_is_site ? half32[0] : kNoBlock;
  std::vector<std::int32_t> left_end(w + 1);
  for (int y = 0; y < height; ++y) {
    const std::size_t row = static_cast<std::size_t>(y) * w;
    const T* gr = g.data() + row;
    std::int32_t lo = width - h0;
    for (int x = width - 1; x >= 0; --x) {
      lo = std::min(lo, x - half32[gr[x]]);
      left_end[static_cast<std::size_t>(x)] = lo;
    }
    std::uint8_t* out;
    if constexpr (std::is_same_v<T, std::uint8_t>)
      out = g.data() + row;
    else
      out = near.data() + row;
    std::int32_t hi = -1 + h0;
    for (int x = 0; x < width; ++x) {
      hi = std::max(hi, x + half32[gr[x]]);
      out[x] = hi >= x || left_end[static_cast<std::size_t>(x)] <= x;
    }
  }
  if constexpr (std::is_same_v<T, std::uint8_t>)
    return g;
  else
    return near;
}

template <typename IsSite>
std::vector<std::uint8_t> sitesWithinOf(int width, int height, IsSite is_site, bool outside_is_site,
                                        std::int64_t r2) {
  const std::size_t n = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
  if (n == 0 || r2 <= 0) return largeVector<std::uint8_t>(n, 0);
  // A vertical distance g blocks only while g^2 < r2; 'cap' stands for every larger one (and
  // for no site in the column), and no distance within the grid exceeds height + 1.
  std::int64_t cap = 0;
  while (cap * cap < r2 && cap <= height + 1) ++cap;
  // The half-width each vertical distance blocks along its row: the largest t with
  // t^2 + g^2 < r2 (0 <= t), so that the cells x' - t .. x' + t have the site nearer than
  // the radius; -1 for the cap.
  std::vector<std::int64_t> half(static_cast<std::size_t>(cap) + 1, -1);
  for (std::int64_t g = 0; g < cap; ++g) {
    std::int64_t t = static_cast<std::int64_t>(std::sqrt(static_cast<double>(r2 - g * g)));
    while (t > 0 && t * t + g * g >= r2) --t;
    while ((t + 1) * (t + 1) + g * g < r2) ++t;
    half[static_cast<std::size_t>(g)] = t;
  }
  if (cap <= 0xFF)
    return sitesWithinAs<std::uint8_t>(width, height, is_site, outside_is_site, cap, half);
  if (cap <= 0xFFFF)
    return sitesWithinAs<std::uint16_t>(width, height, is_site, outside_is_site, cap, half);
  return sitesWithinAs<std::uint32_t>(width, height, is_site, outside_is_site, cap, half);
}

}  // namespace

std::vector<std::uint8_t> sitesWithin(int width, int height,
                                      const std::vector<std::uint8_t>& is_site,
                                      bool outside_is_site, std::int64_t r2) {
  checkMaskSize(width, height, is_site.size(), "sitesWithin");
  return sitesWithinOf(
      width, height, [&](std::size_t i) { return is_site[i] != 0; }, outside_is_site, r2);
}

std::vector<std::uint8_t> stateSitesWithin(const TruthMap& map, CellState site, bool all_but,
                                           bool outside_is_site, std::int64_t r2) {
  return sitesWithinOf(
      map.width(), map.height(), [&](std::size_t i) { return (map[i] == site) != all_but; },
      outside_is_site, r2);
}

std::int64_t robotFitThresholdCells2(double radius_m, double resolution_m) {
  if (!(radius_m > 0) || !std::isfinite(radius_m) || !(resolution_m > 0) ||
      !std::isfinite(resolution_m)) {
    throw InputError("robot radius and grid resolution must be finite and > 0");
  }
  const double rc = radius_m / resolution_m;
  return static_cast<std::int64_t>(std::ceil(rc * rc - 1e-6));
}

std::vector<std::uint8_t> robotFitMask(const TruthMap& map, double radius_m) {
  const std::int64_t r2 = robotFitThresholdCells2(radius_m, map.geometry().resolution);
  // The sites are the cells that are not free.
  std::vector<std::uint8_t> fit = stateSitesWithin(map, CellState::Free, true, true, r2);
  for (std::size_t i = 0; i < map.size(); ++i) fit[i] = map[i] == CellState::Free && !fit[i];
  return fit;
}

std::vector<MaskRun> largestComponentRuns(int width, int height,
                                          const std::vector<std::uint8_t>& mask, bool eight) {
  checkMaskSize(width, height, mask.size(), "largestComponentRuns");
  const RunComponents rc = labelRuns(width, height, mask, eight);
  if (rc.sizes.empty()) return {};
  return rc.runsOf(rc.firstLargest());
}

std::vector<MaskRun> componentRunsHolding(int width, int height,
                                          const std::vector<std::uint8_t>& mask, bool eight,
                                          std::size_t cell) {
  checkMaskSize(width, height, mask.size(), "componentRunsHolding");
  if (cell >= mask.size() || !mask[cell]) return {};
  const RunComponents rc = labelRuns(width, height, mask, eight);
  const int cy = static_cast<int>(cell / static_cast<std::size_t>(width));
  const int cx = static_cast<int>(cell % static_cast<std::size_t>(width));
  std::int32_t id = -1;
  for (std::size_t r = 0; r < rc.runs.size() && id < 0; ++r)
    if (rc.runs[r].y == cy && rc.runs[r].x0 <= cx && cx < rc.runs[r].x1) id = rc.component[r];
  return rc.runsOf(id);
}

int countRobotRegions(const TruthMap& map, double radius_m) {
  return static_cast<int>(
      labelRuns(map.width(), map.height(), robotFitMask(map, radius_m), true).sizes.size());
}

std::size_t keepMainFreeRegion(TruthMap& map, double robot_radius_m) {
  const int w = map.width(), h = map.height();
  const std::int64_t r2 = robotFitThresholdCells2(robot_radius_m, map.geometry().resolution);
  std::size_t filled = 0;
  std::vector<std::uint8_t> main_mask = largeVector<std::uint8_t>(map.size(), 0);
  bool have_main = false;
  // Each round removes at least one robot-fitting cell, so this ends.
  for (;;) {
    const RunComponents rc = labelRuns(w, h, robotFitMask(map, robot_radius_m), true);
    if (rc.sizes.empty()) break;
    const std::int32_t main = rc.firstLargest();
    std::fill(main_mask.begin(), main_mask.end(), std::uint8_t{0});
    rc.paint(w, main_mask, [&](std::int32_t c) { return c == main; });
    have_main = true;
    if (rc.sizes.size() == 1) break;
    // Fill the other pockets: every cell a robot centred in them could touch, except the
    // cells a robot in the main region touches, so the main region keeps its clearance.
    std::vector<std::uint8_t> other = largeVector<std::uint8_t>(map.size(), 0);
    rc.paint(w, other, [&](std::int32_t c) { return c != main; });
    const auto near_main = sitesWithin(w, h, main_mask, false, r2);
    const auto near_other = sitesWithin(w, h, other, false, r2);
    // The cells filled outside the pockets are at least the radius from every main cell, so
    // only a pocket cell nearer than that can take clearance from the main region. Without
    // one, the robot fits exactly the main region now (filling makes no cell fit), and the
    // next round would find it alone: done without it.
    bool main_kept = true;
    for (std::size_t i = 0; i < map.size(); ++i) {
      if (map[i] != CellState::Free) continue;
      if (other[i] || (near_other[i] && !near_main[i])) {
        if (other[i] && near_main[i]) main_kept = false;
        map[i] = CellState::Occupied;
        ++filled;
      }
    }
    if (main_kept) break;
  }
  // Keep the 4-connected free components holding the main region (there is one: the main
  // region is 8-connected and the cells beside a diagonal step are free), or, when nothing
  // fits the robot, the largest free component.
  std::vector<std::uint8_t> free_mask = largeVector<std::uint8_t>(map.size());
  for (std::size_t i = 0; i < map.size(); ++i) free_mask[i] = map[i] == CellState::Free;
  const RunComponents fc = labelRuns(w, h, free_mask, false);
  std::vector<std::uint8_t> keep(fc.sizes.size(), 0);
  if (have_main) {
    for (std::size_t r = 0; r < fc.runs.size(); ++r) {
      const auto& run = fc.runs[r];
      const std::size_t row = static_cast<std::size_t>(run.y) * w;
      for (int x = run.x0; x < run.x1 && !keep[fc.component[r]]; ++x) {
        if (main_mask[row + x]) keep[fc.component[r]] = 1;
      }
    }
  } else if (!fc.sizes.empty()) {
    keep[static_cast<std::size_t>(fc.firstLargest())] = 1;
  }
  for (std::size_t r = 0; r < fc.runs.size(); ++r) {
    if (keep[fc.component[r]]) continue;
    const auto& run = fc.runs[r];
    const std::size_t row = static_cast<std::size_t>(run.y) * w;
    for (int x = run.x0; x < run.x1; ++x) map[row + x] = CellState::Occupied;
    filled += static_cast<std::size_t>(run.x1 - run.x0);
  }
  return filled;
}

}  // namespace exsim
