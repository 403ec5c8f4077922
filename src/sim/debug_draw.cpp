#include "sim/debug_draw.h"

#include <cmath>

#include "sim/simulation.h"

namespace exsim {

namespace {

constexpr DebugColor kUnknown{150, 150, 150, 255};
constexpr DebugColor kFree{255, 255, 255, 255};
constexpr DebugColor kOccupied{20, 20, 20, 255};
constexpr DebugColor kTruthFree{205, 215, 225, 255};
constexpr DebugColor kTruthOccupied{95, 95, 110, 255};
constexpr DebugColor kFrontier{40, 190, 60, 255};
constexpr DebugColor kValidFrontier{230, 40, 200, 255};
constexpr DebugColor kSettled{240, 110, 100, 255};
constexpr DebugColor kQueued{250, 220, 80, 255};

}  // namespace

void composeMapRaster(const Simulation& sim, const DrawLayers& layers,
                      std::vector<DebugColor>& pixels) {
  const KnowledgeMap& k = sim.knowledge();
  const TruthMap& truth = sim.world().truth;
  const std::size_t n = truth.size();
  pixels.resize(n);
  const DijkstraWorkspace& search = sim.lastSearch();
  const bool wave = layers.distance_wave && search.size() == n;
  for (std::size_t i = 0; i < n; ++i) {
    const CellState s = k.state(i);
    DebugColor c = s == CellState::Free ? kFree : s == CellState::Occupied ? kOccupied : kUnknown;
    if (s == CellState::Unknown && layers.truth)
      c = truth[i] == CellState::Free ? kTruthFree : kTruthOccupied;
    if (!layers.knowledge && layers.truth) c = truth[i] == CellState::Free ? kFree : kOccupied;
    if (wave && s == CellState::Free) {
      const SearchMark st = search.mark(i);
      if (st == SearchMark::Settled) c = kSettled;
      if (st == SearchMark::Queued) c = kQueued;
    }
    if ((layers.frontiers || layers.valid_frontiers) && k.isFrontier(i)) {
      const bool valid = k.isValidFrontier(i);
      if (valid && layers.valid_frontiers) {
        c = kValidFrontier;
      } else if (layers.frontiers) {
        c = kFrontier;
      }
    }
    pixels[i] = c;
  }
}

void drawSimulation(const Simulation& sim, const DrawLayers& layers, DebugDraw& draw,
                    std::vector<DebugColor>& raster_cache, bool recompose,
                    std::uint64_t raster_version, const std::vector<Vec2>& trail) {
  const GridGeometry& g = sim.knowledge().geometry();
  if (recompose || raster_cache.empty()) composeMapRaster(sim, layers, raster_cache);
  draw.raster(g, raster_cache, raster_version);
  if (layers.grid_path && !sim.gridPath().empty()) {
    std::vector<Vec2> pts;
    for (const Cell& c : sim.gridPath()) pts.push_back(g.cellCenter(c));
    draw.polyline(pts, {240, 140, 0, 255}, 1.5f);
  }
  if (layers.path && !sim.path().empty())
    draw.polyline(sim.path().densify(0.05), {30, 90, 230, 255}, 2.5f);
  if (auto goal = sim.goal()) draw.circle(g.cellCenter(*goal), 0.08, {30, 90, 230, 255}, true);
  if (layers.trail && trail.size() > 1) draw.polyline(trail, {220, 30, 30, 255}, 2.0f);
  const Pose2 p = sim.pose();
  if (auto end = sim.lastBeamEnd(); layers.beam && end) {
    draw.polyline({{p.x, p.y}, *end}, {255, 160, 0, 255}, 1.5f);
  }
  if (layers.robot) {
    const double r = sim.config().robot.radius_m;
    draw.circle({p.x, p.y}, r, {0, 110, 200, 110}, true);
    draw.circle({p.x, p.y}, r, {0, 60, 160, 255}, false);
    draw.polyline({{p.x, p.y}, {p.x + r * std::cos(p.theta), p.y + r * std::sin(p.theta)}},
                  {0, 40, 120, 255}, 2.0f);
  }
}

}  // namespace exsim
