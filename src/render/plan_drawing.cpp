#include "render/plan_drawing.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace exsim {
namespace {

Rgb lerp(Rgb a, Rgb b, double t) {
  t = std::clamp(t, 0.0, 1.0);
  auto mix = [t](std::uint8_t u, std::uint8_t v) {
    return static_cast<std::uint8_t>(std::lround(u + (v - u) * t));
  };
  return {mix(a.r, b.r), mix(a.g, b.g), mix(a.b, b.b)};
}

// Maps world points to image pixels (fractional, y down).
struct Mapper {
  const GridGeometry* g;
  PlanFrame f;
  int height_px;
  double px(double wx) const {
    return ((wx - g->origin_x) / g->resolution - f.x0) / f.cells_per_pixel;
  }
  double py(double wy) const {
    return height_px - ((wy - g->origin_y) / g->resolution - f.y0) / f.cells_per_pixel;
  }
};

void disc(RgbImage& img, double cx, double cy, double r, Rgb c) {
  const int x0 = static_cast<int>(std::floor(cx - r)), x1 = static_cast<int>(std::ceil(cx + r));
  const int y0 = static_cast<int>(std::floor(cy - r)), y1 = static_cast<int>(std::ceil(cy + r));
  for (int y = y0; y <= y1; ++y)
    for (int x = x0; x <= x1; ++x) {
      const double dx = x + 0.5 - cx, dy = y + 0.5 - cy;
      if (dx * dx + dy * dy <= r * r) img.set(x, y, c);
    }
}

void ring(RgbImage& img, double cx, double cy, double r, double width, Rgb c) {
  const int x0 = static_cast<int>(std::floor(cx - r - width)),
            x1 = static_cast<int>(std::ceil(cx + r + width));
  const int y0 = static_cast<int>(std::floor(cy - r - width)),
            y1 = static_cast<int>(std::ceil(cy + r + width));
  for (int y = y0; y <= y1; ++y)
    for (int x = x0; x <= x1; ++x) {
      const double d = std::hypot(x + 0.5 - cx, y + 0.5 - cy);
      if (std::abs(d - r) <= 0.5 * width) img.set(x, y, c);
    }
}

// A thick segment as discs every half pixel.
void line(RgbImage& img, double ax, double ay, double bx, double by, double width, Rgb c) {
  const double len = std::hypot(bx - ax, by - ay);
  const int n = std::max(1, static_cast<int>(std::ceil(len * 2.0)));
  for (int k = 0; k <= n; ++k) {
    const double t = static_cast<double>(k) / n;
    disc(img, ax + (bx - ax) * t, ay + (by - ay) * t, 0.5 * width, c);
  }
}

}  // namespace

RgbImage drawPlanView(const KnowledgeMap& map, const DijkstraWorkspace& ws,
                      const FrontierSearchResult& result, const SmoothedPath* smoothed,
                      const Pose2& robot, const PlanDrawingOptions& options, PlanFrame* frame_out) {
  const GridGeometry& g = map.geometry();
  const int w = g.width, h = g.height;
  const bool have_search = ws.width() == w && ws.height() == h;

  // Crop: the known cells, the robot disc and the search, plus a margin.
  int x0 = w, x1 = -1, y0 = h, y1 = -1;
  auto grow = [&](int x, int y) {
    x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y), y1 = std::max(y1, y);
  };
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      if (map.states().at({x, y}) != CellState::Unknown) grow(x, y);
  const Cell rc = g.toCell(robot.x, robot.y);
  const int rr = static_cast<int>(std::ceil(map.config().robot_radius_m / g.resolution));
  grow(rc.x - rr, rc.y - rr);
  grow(rc.x + rr, rc.y + rr);
  const int margin = static_cast<int>(std::ceil(options.margin_m / g.resolution));
  PlanFrame f;
  f.x0 = std::clamp(x0 - margin, 0, std::max(0, w - 1));
  f.x1 = std::clamp(x1 + margin, f.x0, std::max(0, w - 1));
  f.y0 = std::clamp(y0 - margin, 0, std::max(0, h - 1));
  f.y1 = std::clamp(y1 + margin, f.y0, std::max(0, h - 1));
  const int cw = f.x1 - f.x0 + 1, ch = f.y1 - f.y0 + 1;
  const int side = std::max(cw, ch);
  const int max_side = std::max(16, options.max_side);
  if (side > max_side) {
    f.cells_per_pixel = static_cast<double>(side) / max_side;
  } else {
    const int zoom = std::clamp(max_side / std::max(1, side), 1, std::max(1, options.max_zoom));
    f.cells_per_pixel = 1.0 / zoom;
  }
  const int W = std::max(1, static_cast<int>(std::ceil(cw / f.cells_per_pixel - 1e-9)));
  const int H = std::max(1, static_cast<int>(std::ceil(ch / f.cells_per_pixel - 1e-9)));
  RgbImage img(W, H, plan_colors::kUnknown);
  std::vector<std::uint8_t> rank(static_cast<std::size_t>(W) * H, 0);

  // Distance shading scale: the goal distance, else the farthest settled cell.
  double d_max = 0.0;
  if (have_search) {
    if (result.found) {
      d_max = result.distance_m;
    } else {
      for (int y = f.y0; y <= f.y1; ++y)
        for (int x = f.x0; x <= f.x1; ++x) {
          const std::size_t i = g.index({x, y});
          if (ws.settled(i)) d_max = std::max(d_max, ws.distanceCells(i) * g.resolution);
        }
    }
  }
  auto band = [&](std::size_t i) {
    return static_cast<long>(std::floor(ws.distanceCells(i) * g.resolution / options.iso_step_m));
  };
  auto settledAt = [&](int x, int y) { return g.contains({x, y}) && ws.settled(g.index({x, y})); };

  for (int y = f.y0; y <= f.y1; ++y) {
    for (int x = f.x0; x <= f.x1; ++x) {
      const std::size_t i = g.index({x, y});
      const CellState s = map.state(i);
      std::uint8_t r = 0;
      Rgb c = plan_colors::kUnknown;
      const SearchMark m = have_search ? ws.mark(i) : SearchMark::Untouched;
      // When one pixel covers several cells the most telling wins.
      if (s == CellState::Occupied) {
        r = 7, c = plan_colors::kOccupied;
      } else if (map.isValidFrontier(i)) {
        r = 6, c = plan_colors::kValidFrontier;
      } else if (m == SearchMark::Queued) {
        r = 5, c = plan_colors::kQueued;
      } else if (m == SearchMark::Settled) {
        r = 4;
        const double d = ws.distanceCells(i) * g.resolution;
        c = lerp(plan_colors::kSettledNear, plan_colors::kSettledFar, d_max > 0 ? d / d_max : 0.0);
        if (options.iso_step_m > 0) {
          const long b = band(i);
          for (const Cell n : {Cell{x + 1, y}, Cell{x - 1, y}, Cell{x, y + 1}, Cell{x, y - 1}}) {
            if (settledAt(n.x, n.y) && band(g.index(n)) < b) {
              c = plan_colors::kIsoLine;
              break;
            }
          }
        }
      } else if (map.isFrontier(i)) {
        r = 3, c = plan_colors::kFrontier;
      } else if (s == CellState::Free) {
        const bool cspace = plannerTraversable(map, i, options.cross_thin_unknown);
        r = cspace ? 1 : 2, c = cspace ? plan_colors::kFree : plan_colors::kFreeBlocked;
      }
      if (r == 0) continue;
      const double cpp = f.cells_per_pixel;
      const int px0 = static_cast<int>(std::floor((x - f.x0) / cpp));
      const int px1 =
          std::min(W - 1, std::max(px0, static_cast<int>(std::ceil((x + 1 - f.x0) / cpp)) - 1));
      const int pb0 = static_cast<int>(std::floor((y - f.y0) / cpp));
      const int pb1 =
          std::min(H - 1, std::max(pb0, static_cast<int>(std::ceil((y + 1 - f.y0) / cpp)) - 1));
      for (int pb = pb0; pb <= pb1; ++pb) {
        const int py = H - 1 - pb;
        for (int px = px0; px <= px1; ++px) {
          std::uint8_t& best = rank[static_cast<std::size_t>(py) * W + px];
          if (r > best) {
            best = r;
            img.at(px, py) = c;
          }
        }
      }
    }
  }

  const Mapper mp{&g, f, H};
  const double unit = std::max(1.0, 1.0 / f.cells_per_pixel);  // one cell in pixels, at least 1
  // Robot disc outline and heading.
  const double rpx = map.config().robot_radius_m / g.resolution / f.cells_per_pixel;
  ring(img, mp.px(robot.x), mp.py(robot.y), rpx, std::max(1.5, 0.3 * unit), plan_colors::kRobot);
  line(img, mp.px(robot.x), mp.py(robot.y),
       mp.px(robot.x + std::cos(robot.theta) * map.config().robot_radius_m),
       mp.py(robot.y + std::sin(robot.theta) * map.config().robot_radius_m),
       std::max(1.5, 0.3 * unit), plan_colors::kRobot);
  if (result.found) {
    for (std::size_t k = 1; k < result.path.size(); ++k) {
      const Vec2 a = g.cellCenter(result.path[k - 1]), b = g.cellCenter(result.path[k]);
      line(img, mp.px(a.x), mp.py(a.y), mp.px(b.x), mp.py(b.y), std::max(1.0, 0.35 * unit),
           plan_colors::kGridPath);
    }
    if (smoothed && !smoothed->path.empty()) {
      const std::vector<Vec2> pts =
          smoothed->path.densify(0.5 * g.resolution * std::max(1.0, f.cells_per_pixel));
      for (std::size_t k = 1; k < pts.size(); ++k)
        line(img, mp.px(pts[k - 1].x), mp.py(pts[k - 1].y), mp.px(pts[k].x), mp.py(pts[k].y),
             std::max(2.0, 0.5 * unit), plan_colors::kSmoothPath);
    }
    const Vec2 fc = g.cellCenter(result.frontier);
    ring(img, mp.px(fc.x), mp.py(fc.y), std::max(5.0, 1.2 * unit), 2.0,
         plan_colors::kValidFrontier);
    const Vec2 gc = g.cellCenter(result.goal);
    disc(img, mp.px(gc.x), mp.py(gc.y), std::max(4.5, 0.9 * unit), Rgb{255, 255, 255});
    disc(img, mp.px(gc.x), mp.py(gc.y), std::max(3.5, 0.7 * unit), plan_colors::kGoal);
  }
  if (result.start_relocated) {
    const Vec2 sc = g.cellCenter(result.start);
    disc(img, mp.px(sc.x), mp.py(sc.y), std::max(3.0, 0.6 * unit), plan_colors::kStart);
  }
  if (frame_out) *frame_out = f;
  return img;
}

}  // namespace exsim
