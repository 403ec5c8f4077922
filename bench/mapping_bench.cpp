// Beam marking with frontier and C-space upkeep, against a bare Bresenham loop over the same
// beams. Map: 40 x 40 m at 1 cm (4000 x 4000 cells), a walled hall with scattered boxes;
// scanner: vz400 (1 deg, 30 m); robot radius 0.35 m.
#include <benchmark/benchmark.h>

#include <cstdint>
#include <memory>
#include <random>
#include <vector>

#include "bare_beam.h"
#include "mapping/knowledge_map.h"
#include "sensor/scanner.h"

namespace exsim {
namespace {

constexpr int kSide = 4000;

const TruthMap& hall() {
  static const TruthMap map = [] {
    GridGeometry g;
    g.resolution = 0.01;
    g.width = kSide;
    g.height = kSide;
    TruthMap t(g, CellState::Free);
    auto box = [&](int x0, int y0, int x1, int y1) {
      for (int y = std::max(0, y0); y <= std::min(kSide - 1, y1); ++y)
        for (int x = std::max(0, x0); x <= std::min(kSide - 1, x1); ++x)
          t.at({x, y}) = CellState::Occupied;
    };
    box(0, 0, kSide - 1, 9);
    box(0, kSide - 10, kSide - 1, kSide - 1);
    box(0, 0, 9, kSide - 1);
    box(kSide - 10, 0, kSide - 1, kSide - 1);
    std::mt19937_64 rng(2010);
    for (int i = 0; i < 160; ++i) {
      const int x = 100 + static_cast<int>(rng() % (kSide - 200));
      const int y = 100 + static_cast<int>(rng() % (kSide - 200));
      box(x, y, x + 20 + static_cast<int>(rng() % 130), y + 20 + static_cast<int>(rng() % 130));
    }
    return t;
  }();
  return map;
}

// Robot positions along a loop through the hall, one per revolution; all in free cells.
std::vector<Vec2> poses() {
  std::vector<Vec2> out;
  const TruthMap& t = hall();
  for (int i = 0; i < 16; ++i) {
    const double a = i * 0.3926990816987;
    Vec2 p{20.0 + 8.0 * std::cos(a), 20.0 + 8.0 * std::sin(a)};
    while (t.at(t.geometry().toCell(p)) == CellState::Occupied) p.x += 0.05;
    out.push_back(p);
  }
  return out;
}

ScannerConfig scanner() {
  return scannerPreset("vz400");
}

MappingConfig mapping() {
  return MappingConfig{};
}

// One revolution (360 beams) from 'p' into 'map'; returns cells visited and changed.
std::pair<std::size_t, std::size_t> revolution(KnowledgeMap& map, Vec2 p,
                                               const RotatingScanner& s) {
  std::size_t visited = 0, changed = 0;
  for (int k = 0; k < s.beamsPerRevolution(); ++k) {
    const BeamResult r = map.scanBeam(hall(), p, s.beamAngle(k), s.config());
    visited += r.visited;
    changed += r.changed;
  }
  return {visited, changed};
}

// The baseline: the same Bresenham lines, reading the truth and writing one byte per cell.
std::size_t bareRevolution(std::vector<std::uint8_t>& bytes, Vec2 p, const RotatingScanner& s) {
  std::size_t visited = 0;
  for (int k = 0; k < s.beamsPerRevolution(); ++k)
    visited += bareBeam(hall(), bytes, p, s.beamAngle(k), s.config().max_range_m);
  return visited;
}

// (a) Steady state: every pose already scanned twice, so beams mostly cross known cells.
void BM_MarkBeams_Steady(benchmark::State& state) {
  const RotatingScanner s(scanner());
  const auto ps = poses();
  KnowledgeMap map(hall().geometry(), mapping());
  for (int rep = 0; rep < 2; ++rep)
    for (Vec2 p : ps) revolution(map, p, s);
  std::size_t visited = 0, changed = 0, i = 0;
  for (auto _ : state) {
    const auto [v, c] = revolution(map, ps[i++ % ps.size()], s);
    visited += v;
    changed += c;
  }
  state.counters["cells"] =
      benchmark::Counter(static_cast<double>(visited), benchmark::Counter::kIsRate);
  state.counters["changed"] = static_cast<double>(changed);
}
BENCHMARK(BM_MarkBeams_Steady)->Unit(benchmark::kMillisecond);

// (a'') Steady state with new angles: each revolution starts a fraction of a step later, as
// when the scanner keeps turning while the robot drives, so beams keep finding a few cells.
std::pair<std::size_t, std::size_t> revolutionAt(KnowledgeMap& map, Vec2 p,
                                                 const RotatingScanner& s, double phase) {
  std::size_t visited = 0, changed = 0;
  for (int k = 0; k < s.beamsPerRevolution(); ++k) {
    const BeamResult r = map.scanBeam(hall(), p, phase + s.beamAngle(k), s.config());
    visited += r.visited;
    changed += r.changed;
  }
  return {visited, changed};
}

std::size_t bareRevolutionAt(std::vector<std::uint8_t>& bytes, Vec2 p, const RotatingScanner& s,
                             double phase) {
  std::size_t visited = 0;
  for (int k = 0; k < s.beamsPerRevolution(); ++k)
    visited += bareBeam(hall(), bytes, p, phase + s.beamAngle(k), s.config().max_range_m);
  return visited;
}

double phaseOf(std::size_t i) {
  return 0.0064 * static_cast<double>(i % 997) * 0.017453292519943295;
}

void BM_MarkBeams_NewAngles(benchmark::State& state) {
  const RotatingScanner s(scanner());
  const auto ps = poses();
  KnowledgeMap map(hall().geometry(), mapping());
  std::size_t i = 0;
  for (int rep = 0; rep < 2; ++rep)
    for (Vec2 p : ps) revolutionAt(map, p, s, phaseOf(i++));
  std::size_t visited = 0, changed = 0, n = 0;
  for (auto _ : state) {
    const auto [v, c] = revolutionAt(map, ps[i % ps.size()], s, phaseOf(i));
    ++i;
    ++n;
    visited += v;
    changed += c;
  }
  state.counters["cells"] =
      benchmark::Counter(static_cast<double>(visited), benchmark::Counter::kIsRate);
  state.counters["changed_per_rev"] = static_cast<double>(changed) / static_cast<double>(n);
}
BENCHMARK(BM_MarkBeams_NewAngles)->Unit(benchmark::kMillisecond);

void BM_BareBresenham_NewAngles(benchmark::State& state) {
  const RotatingScanner s(scanner());
  const auto ps = poses();
  std::vector<std::uint8_t> bytes(hall().size(), 0);
  std::size_t i = 0;
  for (int rep = 0; rep < 2; ++rep)
    for (Vec2 p : ps) bareRevolutionAt(bytes, p, s, phaseOf(i++));
  std::size_t visited = 0;
  for (auto _ : state) {
    visited += bareRevolutionAt(bytes, ps[i % ps.size()], s, phaseOf(i));
    ++i;
    benchmark::DoNotOptimize(bytes.data());
  }
  state.counters["cells"] =
      benchmark::Counter(static_cast<double>(visited), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_BareBresenham_NewAngles)->Unit(benchmark::kMillisecond);

// (b) The bare loop over the same beams (also warmed up).
void BM_BareBresenham_Steady(benchmark::State& state) {
  const RotatingScanner s(scanner());
  const auto ps = poses();
  std::vector<std::uint8_t> bytes(hall().size(), 0);
  for (Vec2 p : ps) bareRevolution(bytes, p, s);
  std::size_t visited = 0, i = 0;
  for (auto _ : state) {
    visited += bareRevolution(bytes, ps[i++ % ps.size()], s);
    benchmark::DoNotOptimize(bytes.data());
  }
  state.counters["cells"] =
      benchmark::Counter(static_cast<double>(visited), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_BareBresenham_Steady)->Unit(benchmark::kMillisecond);

// (a') The first revolution into a fresh map: almost every cell changes.
void BM_MarkBeams_FirstRevolution(benchmark::State& state) {
  const RotatingScanner s(scanner());
  const Vec2 p = poses()[0];
  std::size_t visited = 0, changed = 0;
  for (auto _ : state) {
    state.PauseTiming();
    auto map = std::make_unique<KnowledgeMap>(hall().geometry(), mapping());
    state.ResumeTiming();
    const auto [v, c] = revolution(*map, p, s);
    visited += v;
    changed += c;
    state.PauseTiming();
    map.reset();
    state.ResumeTiming();
  }
  state.counters["cells"] =
      benchmark::Counter(static_cast<double>(visited), benchmark::Counter::kIsRate);
  state.counters["changed_per_rev"] =
      benchmark::Counter(static_cast<double>(changed), benchmark::Counter::kAvgIterations);
}
BENCHMARK(BM_MarkBeams_FirstRevolution)->Unit(benchmark::kMillisecond)->Iterations(8);

// (a'') The same with the map's construction timed too: the frontier positions are paged, so
// what an array filled in the constructor paid up front, the pages pay during the revolution.
void BM_MarkBeams_FirstRevolutionWithConstruction(benchmark::State& state) {
  const RotatingScanner s(scanner());
  const Vec2 p = poses()[0];
  std::size_t visited = 0;
  for (auto _ : state) {
    auto map = std::make_unique<KnowledgeMap>(hall().geometry(), mapping());
    visited += revolution(*map, p, s).first;
    state.PauseTiming();
    map.reset();
    state.ResumeTiming();
  }
  state.counters["cells"] =
      benchmark::Counter(static_cast<double>(visited), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_MarkBeams_FirstRevolutionWithConstruction)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(8);

// (b') The bare loop into fresh bytes.
void BM_BareBresenham_FirstRevolution(benchmark::State& state) {
  const RotatingScanner s(scanner());
  const Vec2 p = poses()[0];
  std::size_t visited = 0;
  for (auto _ : state) {
    state.PauseTiming();
    std::vector<std::uint8_t> bytes(hall().size(), 0);
    state.ResumeTiming();
    visited += bareRevolution(bytes, p, s);
    benchmark::DoNotOptimize(bytes.data());
  }
  state.counters["cells"] =
      benchmark::Counter(static_cast<double>(visited), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_BareBresenham_FirstRevolution)->Unit(benchmark::kMillisecond)->Iterations(8);

// (c) Frontier + C-space upkeep per changed cell: the first revolution's traced beams applied
// to a fresh map (tracing excluded). Counter "ns_per_changed" is the time per changed cell.
void BM_UpdatePerChangedCell(benchmark::State& state) {
  const RotatingScanner s(scanner());
  const Vec2 p = poses()[0];
  std::vector<BeamTrace> traces(static_cast<std::size_t>(s.beamsPerRevolution()));
  for (int k = 0; k < s.beamsPerRevolution(); ++k)
    traceBeam(hall(), p, s.beamAngle(k), s.config(), traces[k]);
  std::size_t changed = 0, obstacles = 0;
  for (auto _ : state) {
    state.PauseTiming();
    auto map = std::make_unique<KnowledgeMap>(hall().geometry(), mapping());
    state.ResumeTiming();
    for (const BeamTrace& t : traces) changed += map->applyBeam(t);
    state.PauseTiming();
    obstacles += map->occupiedCount();
    map.reset();
    state.ResumeTiming();
  }
  state.counters["ns_per_changed"] =
      benchmark::Counter(static_cast<double>(changed) * 1e-9,
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.counters["obstacles_per_rev"] =
      benchmark::Counter(static_cast<double>(obstacles), benchmark::Counter::kAvgIterations);
}
BENCHMARK(BM_UpdatePerChangedCell)->Unit(benchmark::kMillisecond)->Iterations(8);

}  // namespace
}  // namespace exsim
