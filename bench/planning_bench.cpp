// Closest-frontier search (BFFPQ) on a large 1 cm map: the dial bucket-queue Dijkstra against
// a plain std::priority_queue<double> Dijkstra on the same grid, both settling the whole
// reachable component (or stopping at one far frontier). Compare the settled_per_s counters:
//   exsim_bench --benchmark_filter=Planning --benchmark_repetitions=5
#include <benchmark/benchmark.h>

#include <cstdint>
#include <random>

#include "mapping/knowledge_map.h"
#include "planning/frontier_search.h"
#include "planning/grid_dijkstra.h"
#include "planning/grid_mask.h"
#include "planning/path_smoothing.h"
#include "planning/reference_dijkstra.h"

namespace exsim {
namespace {

constexpr int kSide = 4000;  // 40 m x 40 m at 1 cm

// All free except scattered square obstacles (about 3 % of the cells), seeded.
const GridMask& largeMask() {
  static const GridMask mask = [] {
    GridMask m(kSide, kSide);
    std::mt19937_64 rng(42);
    for (int k = 0; k < 12000; ++k) {
      const int x0 = static_cast<int>(rng() % kSide), y0 = static_cast<int>(rng() % kSide);
      const int s = 3 + static_cast<int>(rng() % 30);
      for (int y = y0; y < std::min(kSide, y0 + s); ++y)
        for (int x = x0; x < std::min(kSide, x0 + s); ++x) m.setTraversable({x, y}, false);
    }
    // Keep the start area open so the start is not walled in.
    for (int y = kSide / 2 - 50; y < kSide / 2 + 50; ++y)
      for (int x = kSide / 2 - 50; x < kSide / 2 + 50; ++x) m.setTraversable({x, y}, true);
    return m;
  }();
  return mask;
}

// The same map with one frontier cell near a far corner.
const GridMask& largeMaskWithFarFrontier() {
  static const GridMask mask = [] {
    GridMask m = largeMask();
    m.setGoal({kSide - 3, kSide - 3});
    for (int y = kSide - 5; y < kSide; ++y)
      for (int x = kSide - 5; x < kSide; ++x)
        if (!(x == kSide - 3 && y == kSide - 3)) m.setTraversable({x, y}, true);
    return m;
  }();
  return mask;
}

const Cell kStart{kSide / 2, kSide / 2};

void BM_PlanningBucketDijkstraFull(benchmark::State& state) {
  const GridMask& m = largeMask();
  DijkstraWorkspace ws;
  std::size_t settled = 0;
  for (auto _ : state) {
    const GridSearchOutcome o = gridDijkstra(m, static_cast<std::uint32_t>(m.index(kStart)), ws);
    settled += o.settled;
    benchmark::DoNotOptimize(o);
  }
  state.counters["settled_per_s"] =
      benchmark::Counter(static_cast<double>(settled), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_PlanningBucketDijkstraFull)->Unit(benchmark::kMillisecond)->Iterations(2);

void BM_PlanningReferenceDijkstraFull(benchmark::State& state) {
  const GridMask& m = largeMask();
  std::size_t settled = 0;
  for (auto _ : state) {
    const ReferenceDijkstraResult r = referenceDijkstra(m, kStart);
    settled += r.settled;
    benchmark::DoNotOptimize(r.distance_cells.data());
  }
  state.counters["settled_per_s"] =
      benchmark::Counter(static_cast<double>(settled), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_PlanningReferenceDijkstraFull)->Unit(benchmark::kMillisecond)->Iterations(2);

// BFFPQ proper: start relocation, the search until the far frontier, and the backward path.
void BM_PlanningClosestGoalFarFrontier(benchmark::State& state) {
  const GridMask& m = largeMaskWithFarFrontier();
  DijkstraWorkspace ws;
  std::size_t settled = 0;
  for (auto _ : state) {
    const FrontierSearchResult r = closestGoal(m, kStart, 70, 0.01, ws);
    if (!r.found) state.SkipWithError("no frontier found");
    settled += r.cells_settled;
    benchmark::DoNotOptimize(r.path.data());
  }
  state.counters["settled_per_s"] =
      benchmark::Counter(static_cast<double>(settled), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_PlanningClosestGoalFarFrontier)->Unit(benchmark::kMillisecond)->Iterations(2);

// The same through a KnowledgeMap (C-space with the default 0.35 m robot, valid-frontier rule).
const KnowledgeMap& largeKnowledgeMap() {
  static const KnowledgeMap map = [] {
    GridGeometry g;
    g.resolution = 0.01;
    g.width = kSide;
    g.height = kSide;
    KnowledgeMap km(g, MappingConfig{});
    const GridMask& m = largeMask();
    // Known free everywhere but a 0.5 m unknown square in the far corner; obstacles of the mask
    // thinned to every 50th so the 0.35 m C-space stays connected.
    for (int y = 0; y < kSide; ++y)
      for (int x = 0; x < kSide; ++x) {
        if (x >= kSide - 50 && y >= kSide - 50) continue;
        const std::size_t i = g.index({x, y});
        const bool obstacle = !m.traversable(i) && (x % 50 == 0) && (y % 50 == 0);
        if (obstacle)
          km.markOccupied(i);
        else
          km.markFree(i);
      }
    return km;
  }();
  return map;
}

void BM_PlanningClosestFrontierKnowledgeMap(benchmark::State& state) {
  const KnowledgeMap& km = largeKnowledgeMap();
  DijkstraWorkspace ws;
  std::size_t settled = 0;
  for (auto _ : state) {
    const FrontierSearchResult r = closestFrontier(km, kStart, ws);
    if (!r.found) state.SkipWithError("no frontier found");
    settled += r.cells_settled;
    benchmark::DoNotOptimize(r.path.data());
  }
  state.counters["settled_per_s"] =
      benchmark::Counter(static_cast<double>(settled), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_PlanningClosestFrontierKnowledgeMap)->Unit(benchmark::kMillisecond)->Iterations(2);

// Smoothing the far-frontier grid path (line of sight + corner arcs).
void BM_PlanningSmoothPath(benchmark::State& state) {
  const GridMask& m = largeMaskWithFarFrontier();
  DijkstraWorkspace ws;
  const FrontierSearchResult r = closestGoal(m, kStart, 70, 0.01, ws);
  GridGeometry g;
  g.resolution = 0.01;
  g.width = kSide;
  g.height = kSide;
  const CellPredicate t = [&m](Cell c) { return m.traversable(m.index(c)); };
  for (auto _ : state) {
    const SmoothedPath s = smoothPath(r.path, g, t);
    benchmark::DoNotOptimize(s.path.length());
  }
  state.counters["path_cells"] = static_cast<double>(r.path.size());
}
BENCHMARK(BM_PlanningSmoothPath)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace exsim
