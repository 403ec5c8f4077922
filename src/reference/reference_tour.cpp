#include "reference/reference_tour.h"

#include <glpk.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <numeric>
#include <queue>
#include <thread>

#include "grid/error.h"
#include "reference/lemon_tsp.h"
#include "sensor/beam_walk.h"
#include "sensor/scanner.h"
#include "sim/reachable.h"

namespace exsim {

namespace {

constexpr std::uint32_t kNone = 0xFFFFFFFFu;

// A coarse copy: cell (x, y) covers cells [kx, kx + k) x [ky, ky + k), occupied if any is.
TruthMap coarsen(const TruthMap& t, int k) {
  const GridGeometry& g = t.geometry();
  GridGeometry c = g;
  c.resolution = g.resolution * k;
  c.width = (g.width + k - 1) / k;
  c.height = (g.height + k - 1) / k;
  TruthMap out(c, CellState::Free);
  for (int y = 0; y < g.height; ++y) {
    for (int x = 0; x < g.width; ++x) {
      if (t.at({x, y}) != CellState::Free) out.at({x / k, y / k}) = CellState::Occupied;
    }
  }
  return out;
}

// One ray from 'from' at 'angle': calls mark(index) for every cell up to and excluding the
// first occupied one, within the range; returns the distance reached. [Units: cells]
template <class Mark>
double castRay(const TruthMap& truth, Cell from, double angle, double range, Mark& mark) {
  const GridGeometry& g = truth.geometry();
  const Cell end{from.x + static_cast<int>(std::lround(range * std::cos(angle))),
                 from.y + static_cast<int>(std::lround(range * std::sin(angle)))};
  const double r2 = range * range;
  double reached2 = 0.0;  // squared: one square root per ray, not per cell
  walkGridLine(g, from, end, [&](std::size_t i, int x, int y, int) {
    if (truth[i] == CellState::Occupied) return false;
    const double dx = x - from.x, dy = y - from.y;
    const double d2 = dx * dx + dy * dy;
    if (d2 > r2) return false;
    mark(i);
    reached2 = d2;
    return true;
  });
  return std::sqrt(reached2);
}

// Fans rays between angles a and b (reaches ra, rb) until neighbouring rays are at most half
// a cell apart at the longer one's end.
template <class Mark>
void fan(const TruthMap& truth, Cell from, double range, double a, double ra, double b, double rb,
         Mark& mark, int depth, double gap) {
  if (depth > 24 || std::max(ra, rb) * (b - a) <= gap) return;
  const double m = 0.5 * (a + b);
  const double rm = castRay(truth, from, m, range, mark);
  fan(truth, from, range, a, ra, m, rm, mark, depth + 1, gap);
  fan(truth, from, range, m, rm, b, rb, mark, depth + 1, gap);
}

// 'gap': the largest distance between neighbouring rays' ends. [Units: cells]
template <class Mark>
void scan360(const TruthMap& truth, Cell from, double range, Mark& mark, double gap = 0.5) {
  if (!truth.geometry().contains(from) || truth.at(from) == CellState::Occupied) return;
  constexpr int kBase = 256;
  std::vector<double> reach(kBase + 1);
  const double step = 2.0 * M_PI / kBase;
  for (int i = 0; i < kBase; ++i) reach[i] = castRay(truth, from, i * step, range, mark);
  reach[kBase] = reach[0];
  for (int i = 0; i < kBase; ++i)
    fan(truth, from, range, i * step, reach[i], (i + 1) * step, reach[i + 1], mark, 0, gap);
}

// Dijkstra over R (8-connected, no corner cutting) with integer steps 70 and 99 (99/70 is
// sqrt 2 to 5e-5, above it, so lengths are never underestimated), by a circular bucket queue.
class RDistance {
 public:
  static constexpr std::uint32_t kStraight = 70, kDiagonal = 99;
  RDistance(const GridGeometry& g, const BitMask& r) : g_(g), r_(r) {
    dist_.assign(r.size(), kInf);
    parent_.assign(r.size(), 255);
  }
  // Distances from 'source', final for every cell of 'targets' (and every cell nearer): it
  // ends once all of them are settled (empty: every cell). A settled cell's distance is the
  // one the whole search gives it.
  void runUntilSettled(std::uint32_t source, const std::vector<std::uint32_t>& targets) {
    for (const std::uint32_t i : touched_) {
      dist_[i] = kInf;
      parent_[i] = 255;
    }
    touched_.clear();
    if (wanted_.size() != dist_.size()) wanted_.assign(dist_.size(), 0);
    std::size_t left = 0;
    for (const std::uint32_t t : targets) {
      if (!wanted_[t]) ++left;
      wanted_[t] = 1;
    }
    struct Unmark {  // the marks go whichever way the search ends
      std::vector<std::uint8_t>& wanted;
      const std::vector<std::uint32_t>& targets;
      ~Unmark() {
        for (const std::uint32_t t : targets) wanted[t] = 0;
      }
    } unmark{wanted_, targets};
    std::vector<std::vector<std::uint32_t>> buckets(kDiagonal + 1);
    dist_[source] = 0;
    touched_.push_back(source);
    buckets[0].push_back(source);
    std::size_t pending = 1;
    static const int dx[8] = {1, -1, 0, 0, 1, 1, -1, -1};
    static const int dy[8] = {0, 0, 1, -1, 1, -1, 1, -1};
    for (std::uint64_t d = 0; pending > 0; ++d) {
      auto& bucket = buckets[d % buckets.size()];
      for (std::size_t k = 0; k < bucket.size(); ++k) {
        const std::uint32_t c = bucket[k];
        --pending;
        if (dist_[c] != d) continue;  // a stale entry
        if (wanted_[c] && --left == 0) return;
        const int cx = static_cast<int>(c % static_cast<std::uint32_t>(g_.width));
        const int cy = static_cast<int>(c / static_cast<std::uint32_t>(g_.width));
        for (int n = 0; n < 8; ++n) {
          const int nx = cx + dx[n], ny = cy + dy[n];
          if (!in(nx, ny)) continue;
          if (n >= 4 && (!in(cx + dx[n], cy) || !in(cx, cy + dy[n]))) continue;
          const std::uint32_t j = static_cast<std::uint32_t>(ny) * g_.width + nx;
          const std::uint64_t nd = d + (n < 4 ? kStraight : kDiagonal);
          if (nd >= dist_[j]) continue;
          if (dist_[j] == kInf) touched_.push_back(j);
          dist_[j] = nd;
          parent_[j] = static_cast<std::uint8_t>(n);
          buckets[nd % buckets.size()].push_back(j);
          ++pending;
        }
      }
      bucket.clear();
    }
  }
  // Length in metres to 'cell' from the last source; infinity if not reached.
  double metres(std::uint32_t cell) const {
    return dist_[cell] == kInf ? std::numeric_limits<double>::infinity()
                               : static_cast<double>(dist_[cell]) / kStraight * g_.resolution;
  }
  // The cells from the last source to 'cell' (needs the search to have settled it).
  std::vector<std::uint32_t> pathTo(std::uint32_t cell) const {
    static const int dx[8] = {1, -1, 0, 0, 1, 1, -1, -1};
    static const int dy[8] = {0, 0, 1, -1, 1, -1, 1, -1};
    std::vector<std::uint32_t> out;
    if (dist_[cell] == kInf) return out;
    while (true) {
      out.push_back(cell);
      const std::uint8_t p = parent_[cell];
      if (p == 255) break;
      const int x = static_cast<int>(cell % static_cast<std::uint32_t>(g_.width)) - dx[p];
      const int y = static_cast<int>(cell / static_cast<std::uint32_t>(g_.width)) - dy[p];
      cell = static_cast<std::uint32_t>(y) * g_.width + x;
    }
    std::reverse(out.begin(), out.end());
    return out;
  }

 private:
  static constexpr std::uint64_t kInf = std::numeric_limits<std::uint64_t>::max();
  bool in(int x, int y) const {
    return x >= 0 && y >= 0 && x < g_.width && y < g_.height &&
           r_[static_cast<std::size_t>(y) * g_.width + x];
  }
  const GridGeometry& g_;
  const BitMask& r_;
  std::vector<std::uint64_t> dist_;
  std::vector<std::uint8_t> parent_;
  std::vector<std::uint32_t> touched_;
  std::vector<std::uint8_t> wanted_;  // the cells runUntilSettled waits for
};

// Lazy greedy set cover: repeatedly the candidate covering most uncovered targets (ties: the
// lower index). 'forced' is taken first.
std::vector<std::size_t> greedyCover(const std::vector<std::vector<std::uint32_t>>& sets,
                                     std::size_t n_targets, std::size_t forced) {
  std::vector<std::uint8_t> covered(n_targets, 0);
  std::vector<std::size_t> chosen{forced};
  std::size_t left = n_targets;
  for (const std::uint32_t t : sets[forced]) {
    if (!covered[t]) --left;
    covered[t] = 1;
  }
  using Entry = std::pair<std::size_t, std::size_t>;  // gain, -index via comparator
  auto cmp = [](const Entry& a, const Entry& b) {
    return a.first != b.first ? a.first < b.first : a.second > b.second;
  };
  std::priority_queue<Entry, std::vector<Entry>, decltype(cmp)> heap(cmp);
  for (std::size_t c = 0; c < sets.size(); ++c)
    if (c != forced) heap.push({sets[c].size(), c});
  while (left > 0 && !heap.empty()) {
    auto [gain, c] = heap.top();
    heap.pop();
    std::size_t now = 0;
    for (const std::uint32_t t : sets[c]) now += !covered[t];
    if (now == 0) continue;
    if (!heap.empty() && now < heap.top().first) {
      heap.push({now, c});
      continue;
    }
    chosen.push_back(c);
    for (const std::uint32_t t : sets[c]) {
      if (!covered[t]) --left;
      covered[t] = 1;
    }
  }
  return chosen;
}

struct IlpResult {
  bool ran = false;
  bool optimal = false;
  std::vector<std::size_t> chosen;
  double lower_bound = 0.0;
};

struct IlpCallbackData {
  const std::vector<double>* heuristic = nullptr;  // 1-based column values
  bool heuristic_given = false;
  long calls = 0;
  long call_budget = 0;
  long weight = 1;  // work per callback: the rows of the problem (an LP re-solve's size)
};

void ilpCallback(glp_tree* tree, void* info) {
  auto* d = static_cast<IlpCallbackData*>(info);
  // A work budget, not a clock, so the result is the same on every machine.
  d->calls += d->weight;
  if (d->calls > d->call_budget) {
    glp_ios_terminate(tree);
    return;
  }
  if (glp_ios_reason(tree) == GLP_IHEUR && !d->heuristic_given) {
    d->heuristic_given = true;
    glp_ios_heur_sol(tree, d->heuristic->data());
  }
}

// Minimum set cover by GLPK's branch and bound: min sum x_c, each row >= 1, x binary, x_forced
// = 1; rows with the same candidates are one row. Starts from the greedy cover.
IlpResult ilpCover(const std::vector<std::vector<std::uint32_t>>& sets, std::size_t n_targets,
                   std::size_t forced, const std::vector<std::size_t>& greedy,
                   const ReferenceOptions& options) {
  IlpResult res;
  // Per target, its candidates; targets seen by the forced one need no row.
  std::vector<std::vector<std::uint32_t>> by_target(n_targets);
  std::vector<std::uint8_t> done(n_targets, 0);
  for (const std::uint32_t t : sets[forced]) done[t] = 1;
  for (std::size_t c = 0; c < sets.size(); ++c)
    for (const std::uint32_t t : sets[c])
      if (!done[t]) by_target[t].push_back(static_cast<std::uint32_t>(c));
  std::vector<std::vector<std::uint32_t>> rows;
  {
    std::vector<std::uint32_t> order;
    for (std::uint32_t t = 0; t < n_targets; ++t)
      if (!done[t] && !by_target[t].empty()) order.push_back(t);
    std::sort(order.begin(), order.end(),
              [&](std::uint32_t a, std::uint32_t b) { return by_target[a] < by_target[b]; });
    for (std::size_t k = 0; k < order.size(); ++k) {
      if (k > 0 && by_target[order[k]] == by_target[order[k - 1]]) continue;
      rows.push_back(by_target[order[k]]);
    }
  }
  std::size_t nnz = 0;
  for (const auto& r : rows) nnz += r.size();
  if (std::getenv("EXSIM_REFERENCE_DEBUG"))
    std::fprintf(stderr, "reference: ILP %zu columns, %zu rows, %zu nonzeros\n", sets.size(),
                 rows.size(), nnz);
  if (sets.size() > options.ilp_max_candidates) return res;
  const int ncols = static_cast<int>(sets.size());
  std::vector<double> heuristic(static_cast<std::size_t>(ncols) + 1, 0.0);
  for (const std::size_t c : greedy) heuristic[c + 1] = 1.0;
  // Row generation: solve with the rows hardest to cover (fewest candidates), add the rows
  // the solution leaves uncovered, repeat. Each problem relaxes the full one, so its bound
  // bounds the full optimum; a solution covering every row is optimal for the full problem.
  std::vector<std::size_t> by_size(rows.size());
  std::iota(by_size.begin(), by_size.end(), std::size_t{0});
  std::stable_sort(by_size.begin(), by_size.end(),
                   [&](std::size_t a, std::size_t b) { return rows[a].size() < rows[b].size(); });
  std::vector<std::uint8_t> active(rows.size(), 0);
  std::vector<std::size_t> act;
  for (std::size_t k = 0; k < by_size.size() && (k < 300 || rows[by_size[k]].size() <= 3); ++k) {
    active[by_size[k]] = 1;
    act.push_back(by_size[k]);
  }
  long budget = options.ilp_work_limit;
  // GLPK keeps an environment per thread until glp_free_env(): free it when the cover is
  // done, or every bench worker thread leaks it (LeakSanitizer).
  struct GlpkEnvironment {
    ~GlpkEnvironment() { glp_free_env(); }
  } environment;
  glp_term_out(GLP_OFF);
  for (int round = 0; round < 40; ++round) {
    // Past this many rows a round's branch and bound costs more than the bound it improves.
    if (act.size() > options.ilp_max_rows) break;
    glp_prob* lp = glp_create_prob();
    glp_set_obj_dir(lp, GLP_MIN);
    glp_add_cols(lp, ncols);
    for (int c = 1; c <= ncols; ++c) {
      glp_set_col_kind(lp, c, GLP_BV);
      glp_set_obj_coef(lp, c, 1.0);
      if (static_cast<std::size_t>(c - 1) == forced) glp_set_col_bnds(lp, c, GLP_FX, 1.0, 1.0);
    }
    std::vector<int> ia{0}, ja{0};
    std::vector<double> ar{0.0};
    if (!act.empty()) glp_add_rows(lp, static_cast<int>(act.size()));
    for (std::size_t r = 0; r < act.size(); ++r) {
      glp_set_row_bnds(lp, static_cast<int>(r + 1), GLP_LO, 1.0, 0.0);
      for (const std::uint32_t c : rows[act[r]]) {
        ia.push_back(static_cast<int>(r + 1));
        ja.push_back(static_cast<int>(c + 1));
        ar.push_back(1.0);
      }
    }
    glp_load_matrix(lp, static_cast<int>(ia.size() - 1), ia.data(), ja.data(), ar.data());
    IlpCallbackData data;
    data.heuristic = &heuristic;
    data.call_budget = budget;
    data.weight = static_cast<long>(act.size()) + 1;
    glp_iocp parm;
    glp_init_iocp(&parm);
    parm.presolve = GLP_ON;
    parm.br_tech = GLP_BR_PCH;
    // The objective is a whole number: a gap below 1 viewpoint proves the incumbent optimal.
    parm.mip_gap = 0.99 / static_cast<double>(greedy.size() + 1);
    parm.cb_func = ilpCallback;
    parm.cb_info = &data;
    parm.tm_lim = static_cast<int>(options.ilp_time_limit_s * 1000.0);  // a safety net only
    parm.msg_lev = GLP_MSG_OFF;
    const int rc = glp_intopt(lp, &parm);
    const int status = glp_mip_status(lp);
    budget -= data.calls;
    const bool solved = rc == 0 && status == GLP_OPT;
    std::vector<std::uint8_t> x(sets.size(), 0);
    if (status == GLP_OPT || status == GLP_FEAS)
      for (int c = 1; c <= ncols; ++c)
        x[static_cast<std::size_t>(c - 1)] = glp_mip_col_val(lp, c) > 0.5;
    double bound = 0.0;
    if (solved) {
      bound = glp_mip_obj_val(lp);
    } else {
      glp_smcp sp;
      glp_init_smcp(&sp);
      sp.msg_lev = GLP_MSG_OFF;
      sp.presolve = GLP_ON;
      if (glp_simplex(lp, &sp) == 0 && glp_get_status(lp) == GLP_OPT)
        bound = std::ceil(glp_get_obj_val(lp) - 1e-6);
    }
    glp_delete_prob(lp);
    res.ran = true;
    res.lower_bound = std::max(res.lower_bound, bound);
    if (std::getenv("EXSIM_REFERENCE_DEBUG"))
      std::fprintf(stderr, "reference: ILP round %d: %zu rows, rc %d, status %d, bound %.0f\n",
                   round, act.size(), rc, status, bound);
    if (status != GLP_OPT && status != GLP_FEAS) break;
    std::size_t violated = 0;
    for (std::size_t r = 0; r < rows.size(); ++r) {
      bool ok = false;
      for (const std::uint32_t c : rows[r]) {
        if (x[c]) {
          ok = true;
          break;
        }
      }
      if (ok) continue;
      ++violated;
    }
    // The hardest uncovered rows join, at most 1000 a round (smaller problems solve faster).
    std::size_t added = 0;
    for (std::size_t k = 0; k < by_size.size() && added < 1000 && violated > 0; ++k) {
      const std::size_t r = by_size[k];
      if (active[r]) continue;
      bool ok = false;
      for (const std::uint32_t c : rows[r]) {
        if (x[c]) {
          ok = true;
          break;
        }
      }
      if (ok) continue;
      active[r] = 1;
      act.push_back(r);
      ++added;
    }
    if (violated == 0) {
      res.chosen.clear();
      for (std::size_t c = 0; c < x.size(); ++c)
        if (x[c]) res.chosen.push_back(c);
      res.optimal = solved;
      if (solved) res.lower_bound = static_cast<double>(res.chosen.size());
      return res;
    }
    if (!solved || budget <= 0) break;
  }
  // No cover of every row within the budget: the bound stands, the greedy cover is used.
  res.chosen.clear();
  return res;
}

struct OpenTour {
  std::vector<std::size_t> order;  // indices into the node list, order[0] = 0 (the start)
  double length = 0.0;
  std::string solver;
};

// The shortest open path from node 0 through all nodes the LEMON heuristics find: a dummy
// node joined to the start at cost 0 and to every other node at the largest distance makes
// the closed tour an open path from the start.
OpenTour openTour(const std::vector<std::vector<double>>& d) {
  const std::size_t n = d.size();
  OpenTour best;
  if (n <= 2) {
    for (std::size_t i = 0; i < n; ++i) best.order.push_back(i);
    best.length = n == 2 ? d[0][1] : 0.0;
    best.solver = "trivial";
    return best;
  }
  double far = 0.0;
  for (const auto& row : d)
    for (const double v : row) far = std::max(far, v);
  std::vector<std::vector<double>> cost(n + 1, std::vector<double>(n + 1, 0.0));
  for (std::size_t a = 0; a <= n; ++a) {
    for (std::size_t b = 0; b <= n; ++b) {
      if (a == b) continue;
      if (a == n || b == n) {
        cost[a][b] = (a == 0 || b == 0) ? 0.0 : far;
      } else {
        cost[a][b] = d[a][b];
      }
    }
  }
  for (const detail::TspCycle& cycle : detail::lemonTspCycles(cost)) {
    const std::vector<int>& ids = cycle.nodes;
    const std::size_t m = ids.size();
    const std::size_t s =
        static_cast<std::size_t>(std::find(ids.begin(), ids.end(), 0) - ids.begin());
    // Both directions around the cycle from the start, the dummy left out.
    for (const bool forward : {true, false}) {
      std::vector<std::size_t> order;
      for (std::size_t k = 0; k < m; ++k) {
        const std::size_t at = forward ? (s + k) % m : (s + m - k) % m;
        if (static_cast<std::size_t>(ids[at]) != n)
          order.push_back(static_cast<std::size_t>(ids[at]));
      }
      double len = 0.0;
      for (std::size_t k = 1; k < order.size(); ++k) len += d[order[k - 1]][order[k]];
      if (best.order.empty() || len < best.length - 1e-9) {
        best.order = order;
        best.length = len;
        best.solver = cycle.name;
      }
    }
  }
  // Or-opt on the open path: move a run of 1-3 nodes (either way round) to another gap while
  // that shortens it, first improvement, by the change in length alone.
  std::vector<std::size_t>& o = best.order;
  auto dd = [&](std::size_t a, std::size_t b) { return d[o[a]][o[b]]; };
  bool improved = true;
  for (int round = 0; improved && round < 200; ++round) {
    improved = false;
    const std::size_t m = o.size();
    for (std::size_t seg = 1; seg <= 3 && !improved; ++seg) {
      for (std::size_t i = 1; i + seg <= m && !improved; ++i) {
        const std::size_t j = i + seg - 1;  // the run is o[i..j]
        const bool tail = j + 1 == m;
        // Taking the run out joins o[i-1] to o[j+1].
        const double out =
            dd(i - 1, i) + (tail ? 0.0 : dd(j, j + 1)) - (tail ? 0.0 : dd(i - 1, j + 1));
        // Into the gap after o[k] (k outside the run and not i-1), or at the end.
        for (std::size_t k = 0; k < m && !improved; ++k) {
          if (k + 1 >= i && k <= j) continue;  // k = i-1 .. j: the same place
          const bool end = k + 1 == m;
          for (const bool rev : {false, true}) {
            const std::size_t first = rev ? j : i, last = rev ? i : j;
            const double in = d[o[k]][o[first]] + (end ? 0.0 : d[o[last]][o[k + 1]]) -
                              (end ? 0.0 : d[o[k]][o[k + 1]]);
            if (in - out < -1e-9) {
              std::vector<std::size_t> piece(o.begin() + static_cast<long>(i),
                                             o.begin() + static_cast<long>(j + 1));
              if (rev) std::reverse(piece.begin(), piece.end());
              std::vector<std::size_t> rest;
              rest.reserve(m);
              for (std::size_t q = 0; q < m; ++q) {
                if (q >= i && q <= j) continue;
                rest.push_back(o[q]);
                if (q == k) rest.insert(rest.end(), piece.begin(), piece.end());
              }
              o = rest;
              improved = true;
              break;
            }
          }
        }
      }
    }
  }
  best.length = 0.0;
  for (std::size_t k = 1; k < o.size(); ++k) best.length += d[o[k - 1]][o[k]];
  if (best.solver.find("or-opt") == std::string::npos) best.solver += ", or-opt";
  return best;
}

}  // namespace

double referenceBlockM(const SimConfig& config) {
  const double b = config.frontier.min_unknown_block_m;
  return config.frontier.exact_unknown_square ? 0.5 * b : b;
}

std::size_t markScanVisible(const TruthMap& truth, Cell from, double range_cells,
                            std::vector<std::uint8_t>& seen) {
  seen.resize(truth.size(), 0);
  std::size_t added = 0;
  auto mark = [&](std::size_t i) {
    added += !seen[i];
    seen[i] = 1;
  };
  scan360(truth, from, range_cells, mark);
  return added;
}

ReferenceTour computeReferenceTour(const World& world, const SimConfig& config, Pose2 start,
                                   const ReferenceOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  ReferenceTour out;
  out.start = start;
  const GridGeometry& fine = world.truth.geometry();
  const Cell start_fine = fine.toCell(start.x, start.y);
  if (!fine.contains(start_fine) || world.truth.at(start_fine) != CellState::Free) {
    char buf[128];
    std::snprintf(buf, sizeof buf, "start (%.3f, %.3f) is not in a free cell of the map", start.x,
                  start.y);
    throw InputError(buf);
  }
  const double radius = config.mapping().robot_radius_m;
  const double range_m = config.scanner.max_range_m;
  // 1. The working grid and what R sees on it.
  const int k = static_cast<int>(std::ceil(
      std::sqrt(static_cast<double>(world.truth.size()) / double(options.max_work_cells))));
  TruthMap coarse;
  std::shared_ptr<const ReachableObservable> ro_shared;
  ReachableObservable ro_local;
  const ReachableObservable* ro = nullptr;
  if (k <= 1) {
    ro_shared = world.cachedReachable(start_fine, radius, range_m, /*with_witness=*/true);
    ro = ro_shared.get();
  } else {
    coarse = coarsen(world.truth, k);
    const Cell sc = coarse.geometry().toCell(start.x, start.y);
    ro_local = computeReachableObservable(coarse, sc, radius, range_m);
    ro = &ro_local;
  }
  const TruthMap& truth = k <= 1 ? world.truth : coarse;
  const GridGeometry& g = truth.geometry();
  out.work_resolution_m = g.resolution;
  out.observable_area_m2 = ro->observable_area_m2;
  const double range = range_m / g.resolution;
  if (ro->reachable_cells == 0) {
    throw InputError("the start has no room for the robot (no reachable C-space cell near it)");
  }
  // The start on the working grid: the nearest cell of R to it.
  std::uint32_t start_cell = static_cast<std::uint32_t>(g.index(g.toCell(start.x, start.y)));
  if (!ro->reachable[start_cell]) {
    double best = std::numeric_limits<double>::infinity();
    const Cell s = g.cellAt(start_cell);
    for (std::size_t i = 0; i < truth.size(); ++i) {
      if (!ro->reachable[i]) continue;
      const Cell c = g.cellAt(i);
      const double d = std::hypot(c.x - s.x, c.y - s.y);
      if (d < best) {
        best = d;
        start_cell = static_cast<std::uint32_t>(i);
      }
    }
  }
  // 2. Targets: the observable cells, on a sub-lattice when there are many; or, with
  //    target_block_m, the blocks of that side holding an observable cell (one seen cell
  //    sees the block: the scale at which exploration ends, like swept_coverage).
  const int stride =
      std::max(1, static_cast<int>(std::ceil(std::sqrt(static_cast<double>(ro->observable_cells) /
                                                       double(options.max_targets)))));
  const int block =
      options.target_block_m > 0.0
          ? std::max(stride, static_cast<int>(std::lround(options.target_block_m / g.resolution)))
          : 1;
  std::vector<std::uint32_t> target_of(truth.size(), kNone);
  std::vector<std::uint32_t> targets;  // a representative observable cell per target
  if (block > 1) {
    const int bw = (g.width + block - 1) / block;
    std::vector<std::uint32_t> block_target(
        static_cast<std::size_t>(bw) * static_cast<std::size_t>((g.height + block - 1) / block),
        kNone);
    for (std::size_t i = 0; i < truth.size(); ++i) {
      if (!ro->observable[i]) continue;
      const Cell c = g.cellAt(i);
      std::uint32_t& t = block_target[static_cast<std::size_t>(c.y / block) * bw + c.x / block];
      if (t == kNone) {
        t = static_cast<std::uint32_t>(targets.size());
        targets.push_back(static_cast<std::uint32_t>(i));
      }
      target_of[i] = t;
    }
  } else {
    for (std::size_t i = 0; i < truth.size(); ++i) {
      if (!ro->observable[i]) continue;
      const Cell c = g.cellAt(i);
      if (c.x % stride != 0 || c.y % stride != 0) continue;
      target_of[i] = static_cast<std::uint32_t>(targets.size());
      targets.push_back(static_cast<std::uint32_t>(i));
    }
  }
  out.target_block_m = block > 1 ? block * g.resolution : 0.0;
  out.target_stride = stride;
  out.targets = targets.size();
  // 3. Candidates: the start, then R on a lattice.
  const int spacing =
      std::max({1,
                static_cast<int>(std::ceil(std::sqrt(static_cast<double>(ro->reachable_cells) /
                                                     double(options.max_candidates)))),
                static_cast<int>(std::lround(options.min_candidate_spacing_m / g.resolution))});
  std::vector<std::uint32_t> cand{start_cell};
  for (std::size_t i = 0; i < truth.size(); ++i) {
    if (!ro->reachable[i] || i == start_cell) continue;
    const Cell c = g.cellAt(i);
    if (c.x % spacing == spacing / 2 && c.y % spacing == spacing / 2)
      cand.push_back(static_cast<std::uint32_t>(i));
  }
  const double ray_gap = std::max(0.5, 0.5 * block);  // [Units: cells]
  // The targets 'cell' sees, sorted; 'id' is unique among the calls sharing 'stamp'.
  auto visibility = [&](std::uint32_t cell, std::uint32_t id, std::vector<std::uint32_t>& stamp) {
    std::vector<std::uint32_t> seen;
    auto mark = [&](std::size_t i) {
      const std::uint32_t t = target_of[i];
      if (t == kNone || stamp[t] == id) return;
      stamp[t] = id;
      seen.push_back(t);
    };
    // Rays half a target apart at their ends: half a cell for cell targets, half a block for
    // blocks (a ray through any cell of a block sees it). A target they miss is repaired below.
    scan360(truth, g.cellAt(cell), range, mark, ray_gap);
    std::sort(seen.begin(), seen.end());
    return seen;
  };
  // Each candidate's set on its own: the same sets for any number of threads.
  std::vector<std::vector<std::uint32_t>> sets(cand.size());
  {
    const unsigned threads = std::clamp<unsigned>(
        options.threads > 0 ? static_cast<unsigned>(options.threads)
                            : std::max(1u, std::thread::hardware_concurrency()),
        1u, static_cast<unsigned>(std::max<std::size_t>(1, cand.size())));
    std::atomic<std::size_t> next{0};
    auto work = [&] {
      std::vector<std::uint32_t> stamp(targets.size(), kNone);
      for (std::size_t k = next++; k < cand.size(); k = next++)
        sets[k] = visibility(cand[k], static_cast<std::uint32_t>(k), stamp);
    };
    std::vector<std::thread> pool;
    for (unsigned i = 1; i < threads; ++i) pool.emplace_back(work);
    work();
    for (auto& t : pool) t.join();
  }
  std::vector<std::uint32_t> stamp(targets.size(), kNone);  // for the repairs below
  // 4. Every target gets a candidate that sees it: one not seen by the lattice adds its
  //    witness (which sees it by a checked line of sight, even if no ray of the fan met it).
  {
    std::vector<std::uint8_t> covered(targets.size(), 0);
    for (const auto& s : sets)
      for (const std::uint32_t t : s) covered[t] = 1;
    for (std::uint32_t t = 0; t < targets.size(); ++t) {
      if (covered[t]) continue;
      const std::uint32_t w = ro->witness[targets[t]];
      if (w == kNone) {
        ++out.unseen_targets;
        continue;
      }
      auto it = std::find(cand.begin(), cand.end(), w);
      std::size_t ci;
      if (it == cand.end()) {
        cand.push_back(w);
        sets.push_back(visibility(w, static_cast<std::uint32_t>(sets.size()), stamp));
        ci = sets.size() - 1;
        for (const std::uint32_t u : sets[ci]) covered[u] = 1;
      } else {
        ci = static_cast<std::size_t>(it - cand.begin());
      }
      if (!std::binary_search(sets[ci].begin(), sets[ci].end(), t)) {
        sets[ci].insert(std::upper_bound(sets[ci].begin(), sets[ci].end(), t), t);
      }
      covered[t] = 1;
    }
  }
  out.candidates = cand.size();
  auto lap = [&](const char* what) {
    if (std::getenv("EXSIM_REFERENCE_DEBUG"))
      std::fprintf(stderr, "reference: %s at %.2f s\n", what,
                   std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  };
  lap("visibility");
  // 5. The covers.
  const std::vector<std::size_t> greedy = greedyCover(sets, targets.size(), 0);
  out.greedy_viewpoints = greedy.size();
  IlpResult ilp;
  if (options.use_ilp) ilp = ilpCover(sets, targets.size(), 0, greedy, options);
  lap("covers");
  const bool ilp_cover_found = ilp.ran && !ilp.chosen.empty();
  if (ilp.ran) {
    if (ilp_cover_found) out.ilp_viewpoints = ilp.chosen.size();
    out.ilp_lower_bound = ilp.lower_bound;
  }
  // 6. Tours over path distances for each cover; the shorter is kept.
  std::vector<std::size_t> nodes_union = greedy;
  if (ilp_cover_found) nodes_union.insert(nodes_union.end(), ilp.chosen.begin(), ilp.chosen.end());
  std::sort(nodes_union.begin(), nodes_union.end());
  nodes_union.erase(std::unique(nodes_union.begin(), nodes_union.end()), nodes_union.end());
  RDistance dist(g, ro->reachable);
  std::vector<std::vector<double>> du(nodes_union.size(),
                                      std::vector<double>(nodes_union.size(), 0.0));
  // The steps are symmetric, so the distances are, exactly: from each node only those to
  // the nodes after it, each search ending once they are settled.
  std::vector<std::uint32_t> later;
  for (std::size_t a = 0; a < nodes_union.size(); ++a) {
    later.clear();
    for (std::size_t b = a + 1; b < nodes_union.size(); ++b) later.push_back(cand[nodes_union[b]]);
    if (later.empty()) break;
    dist.runUntilSettled(cand[nodes_union[a]], later);
    for (std::size_t b = a + 1; b < nodes_union.size(); ++b)
      du[a][b] = du[b][a] = dist.metres(cand[nodes_union[b]]);
  }
  lap("distances");
  auto tourOf = [&](const std::vector<std::size_t>& cover, std::vector<std::size_t>& ids) {
    // cover[0] is the start (index 0 of the candidates).
    ids.clear();
    for (const std::size_t c : cover)
      ids.push_back(static_cast<std::size_t>(
          std::lower_bound(nodes_union.begin(), nodes_union.end(), c) - nodes_union.begin()));
    std::vector<std::vector<double>> d(ids.size(), std::vector<double>(ids.size()));
    for (std::size_t a = 0; a < ids.size(); ++a)
      for (std::size_t b = 0; b < ids.size(); ++b) d[a][b] = du[ids[a]][ids[b]];
    return openTour(d);
  };
  std::vector<std::size_t> ids_greedy, ids_ilp;
  OpenTour tour = tourOf(greedy, ids_greedy);
  std::vector<std::size_t> cover = greedy;
  out.cover_solver = "greedy";
  if (ilp.ran && !ilp_cover_found) out.cover_solver = "greedy (glpk-ilp: bound only)";
  if (ilp_cover_found) {
    std::vector<std::size_t> ilp_cover = ilp.chosen;
    // The start first, as greedy has it.
    auto it = std::find(ilp_cover.begin(), ilp_cover.end(), std::size_t{0});
    if (it != ilp_cover.end()) std::iter_swap(ilp_cover.begin(), it);
    OpenTour t = tourOf(ilp_cover, ids_ilp);
    const char* name = ilp.optimal ? "glpk-ilp (optimal)" : "glpk-ilp (work limit)";
    // The cover minimises viewpoints, the tour its length: keep the shorter tour of the two.
    if (t.length <= tour.length + 1e-9) {
      tour = t;
      cover = ilp_cover;
      out.cover_solver = name;
    } else {
      out.cover_solver = std::string("greedy (a shorter tour than ") + name + ")";
    }
  }
  if (ilp.ran) {
    const double used = static_cast<double>(cover.size());
    out.cover_gap = used > 0 ? std::max(0.0, (used - ilp.lower_bound) / used) : 0.0;
  }
  lap("tours");
  out.tsp_solver = tour.solver;
  out.tour_length_m = tour.length;
  // 7. The viewpoints in order and the driven path.
  for (const std::size_t o : tour.order) {
    const std::uint32_t cell = cand[cover[o]];
    out.viewpoints.push_back(g.cellCenter(g.cellAt(cell)));
  }
  for (std::size_t k2 = 1; k2 < tour.order.size(); ++k2) {
    const std::uint32_t a = cand[cover[tour.order[k2 - 1]]];
    const std::uint32_t b = cand[cover[tour.order[k2]]];
    dist.runUntilSettled(a, {b});
    for (const std::uint32_t c : dist.pathTo(b)) out.path.push_back(g.cellCenter(g.cellAt(c)));
  }
  const RotatingScanner scanner(config.scanner);
  const double scan_s = scanner.beamsPerRevolution() * scanner.beamPeriod();
  out.tour_time_s = out.tour_length_m / config.robot.cruise_speed_mps +
                    static_cast<double>(out.viewpoints.size()) * scan_s;
  out.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

}  // namespace exsim
