#include "planning/path_smoothing.h"

#include <algorithm>
#include <cmath>

#include "planning/frontier_search.h"

namespace exsim {
namespace {

// Lines shorter than this are dropped: they only carry a meaningless heading. [m]
constexpr double kMinLineLength = 1e-9;
// Turns smaller than this are straight on. [rad]
constexpr double kStraightAngle = 1e-9;

double norm(Vec2 v) {
  return std::hypot(v.x, v.y);
}
Vec2 sub(Vec2 a, Vec2 b) {
  return {a.x - b.x, a.y - b.y};
}

// Appends a line from the path's end (or 'from') to 'to', unless it is negligibly short.
void addLine(ReferencePath& path, Vec2 from, Vec2 to) {
  const Vec2 start = path.empty() ? from : path.back();
  if (norm(sub(to, start)) < kMinLineLength) return;
  path.lineTo(start, to);
}

// Drops repeated points and the middle of straight-on triples.
std::vector<Vec2> simplify(const std::vector<Vec2>& in) {
  std::vector<Vec2> out;
  for (const Vec2& p : in) {
    if (!out.empty() && norm(sub(p, out.back())) < kMinLineLength) continue;
    if (out.size() >= 2) {
      const Vec2 a = sub(out.back(), out[out.size() - 2]);
      const Vec2 b = sub(p, out.back());
      const double turn = std::atan2(a.x * b.y - a.y * b.x, a.x * b.x + a.y * b.y);
      if (std::abs(turn) < kStraightAngle)
        out.back() = p;
      else
        out.push_back(p);
    } else {
      out.push_back(p);
    }
  }
  return out;
}

}  // namespace

void describeParameters(SmoothingConfig& config, ParameterList& out) {
  out.push_back({"smoothing.min_turn_radius_m", &config.min_turn_radius_m,
                 "Smallest corner arc radius of the reference path (half axle) [m]", 1e-6});
  out.push_back({"smoothing.preferred_turn_radius_m", &config.preferred_turn_radius_m,
                 "Corner arc radius tried first [m]", 1e-6});
  out.push_back({"smoothing.radius_shrink_factor", &config.radius_shrink_factor,
                 "Factor applied to the radius on each retry, in (0, 1)", 0.01, 0.99});
  out.push_back(
      {"smoothing.shorten", &config.shorten, "Shorten the grid path by line of sight first"});
}

namespace {

template <class Traversable>
bool pieceInCSpaceImpl(const PathSegment& piece, const GridGeometry& g,
                       const Traversable& traversable) {
  // Pieces of arc length <= res/4: every point of one lies within half its length of its
  // midpoint, so the cells meeting that square are all the cells the piece can touch.
  const double res = g.resolution;
  const int n = std::max(1, static_cast<int>(std::ceil(piece.length / (0.25 * res))));
  const double half = piece.length / (2.0 * n) + 1e-9 * res;
  const double inv_res = 1.0 / res;
  int last[4] = {1, 0, 1, 0};  // empty range: nothing checked yet
  // A line's direction once, not per sample (the same arithmetic as segmentAt's).
  const bool line = piece.curvature == 0.0;
  const double cos_h = line ? std::cos(piece.start_heading) : 0.0;
  const double sin_h = line ? std::sin(piece.start_heading) : 0.0;
  // From the far end back: a probe of the line-of-sight search fails beyond the part that
  // an earlier, shorter probe found clear, so it fails sooner this way (the answer is the
  // same in any order).
  const double step = piece.length / n;
  const double lo_x = g.origin_x + half, hi_x = g.origin_x - half;
  const double lo_y = g.origin_y + half, hi_y = g.origin_y - half;
  for (int k = n - 1; k >= 0; --k) {
    const double t = (k + 0.5) * step;
    const Vec2 m = line ? Vec2{piece.start.x + t * cos_h, piece.start.y + t * sin_h}
                        : segmentAt(piece, t).position;
    const int x0 = static_cast<int>(std::floor((m.x - lo_x) * inv_res));
    const int x1 = static_cast<int>(std::floor((m.x - hi_x) * inv_res));
    const int y0 = static_cast<int>(std::floor((m.y - lo_y) * inv_res));
    const int y1 = static_cast<int>(std::floor((m.y - hi_y) * inv_res));
    if (x0 == last[0] && x1 == last[1] && y0 == last[2] && y1 == last[3]) continue;
    for (int y = y0; y <= y1; ++y) {
      const bool row_checked = y >= last[2] && y <= last[3];
      for (int x = x0; x <= x1; ++x) {
        if (row_checked && x >= last[0] && x <= last[1]) continue;  // in the last box
        const Cell c{x, y};
        if (!g.contains(c) || !traversable(c)) return false;
      }
    }
    last[0] = x0, last[1] = x1, last[2] = y0, last[3] = y1;
  }
  return true;
}

// A superset of the cells pieceInCSpaceImpl reads for the line a -> b: those meeting the
// segment grown by kGrow cells in x and y (its sampling boxes reach res/8 + 1e-9 res from the
// segment; the rest is a margin for rounding). Rows are walked from b back to a, where a
// probe of the line-of-sight search usually fails. Much cheaper than the sampling: a few
// operations per row and one test per cell.
template <class Traversable>
bool segmentSurelyInCSpaceImpl(Vec2 a, Vec2 b, const GridGeometry& g,
                               const Traversable& traversable) {
  constexpr double kGrow = 0.125 + 1e-3;  // [cells]
  const double inv = 1.0 / g.resolution;
  const double ax = (a.x - g.origin_x) * inv, ay = (a.y - g.origin_y) * inv;
  const double bx = (b.x - g.origin_x) * inv, by = (b.y - g.origin_y) * inv;
  if (!(std::isfinite(ax) && std::isfinite(ay) && std::isfinite(bx) && std::isfinite(by)))
    return false;
  const double y_min = std::floor(std::min(ay, by) - kGrow);
  const double y_max = std::floor(std::max(ay, by) + kGrow);
  if (y_min < 0.0 || y_max >= g.height) return false;
  // A segment this close to horizontal takes its whole x extent in every row (1 or 2 rows),
  // so the row clipping below is never ill-conditioned.
  const bool flat = std::abs(by - ay) < 1e-3;
  const int y0 = static_cast<int>(y_min), y1 = static_cast<int>(y_max);
  const int step = by >= ay ? -1 : 1;
  for (int y = by >= ay ? y1 : y0;; y += step) {
    double xa = std::min(ax, bx), xb = std::max(ax, bx);
    if (!flat) {
      // The part of the segment within [y - kGrow, y + 1 + kGrow].
      double s0 = (y - kGrow - ay) / (by - ay), s1 = (y + 1 + kGrow - ay) / (by - ay);
      if (s0 > s1) std::swap(s0, s1);
      s0 = std::max(s0, 0.0), s1 = std::min(s1, 1.0);
      const double x0 = ax + s0 * (bx - ax), x1 = ax + s1 * (bx - ax);
      xa = std::min(x0, x1), xb = std::max(x0, x1);
    }
    const double x_lo = std::floor(xa - kGrow), x_hi = std::floor(xb + kGrow);
    if (x_lo < 0.0 || x_hi >= g.width) return false;
    for (int x = static_cast<int>(x_lo); x <= static_cast<int>(x_hi); ++x)
      if (!traversable(Cell{x, y})) return false;
    if (y == (by >= ay ? y0 : y1)) break;
  }
  return true;
}

template <class Traversable>
bool segmentInCSpaceImpl(Vec2 a, Vec2 b, const GridGeometry& geometry,
                         const Traversable& traversable) {
  // The quick superset test decides most visible segments; the sampling decides the rest.
  if (segmentSurelyInCSpaceImpl(a, b, geometry, traversable)) return true;
  const Vec2 d = sub(b, a);
  return pieceInCSpaceImpl({a, std::atan2(d.y, d.x), 0.0, norm(d)}, geometry, traversable);
}

template <class Traversable>
std::vector<Vec2> shortenPathImpl(const std::vector<Cell>& grid_path, const GridGeometry& g,
                                  const Traversable& traversable) {
  std::vector<Vec2> pts;
  pts.reserve(grid_path.size());
  for (const Cell& c : grid_path) pts.push_back(g.cellCenter(c));
  if (pts.size() <= 2) return pts;
  std::vector<Vec2> out{pts.front()};
  const std::size_t last = pts.size() - 1;
  auto visible = [&](std::size_t a, std::size_t b) {
    return segmentInCSpaceImpl(pts[a], pts[b], g, traversable);
  };
  std::size_t a = 0;
  while (a < last) {
    // The next grid cell is always reachable (a legal grid step passes the thick check), so
    // 'lo' starts there. Visibility along the path is not monotone; probing doubles the jump
    // while visible, then bisects the last gap: O(log n) checks per kept point.
    std::size_t lo = a + 1;
    std::size_t hi = last + 1;  // first index known not visible (or past the end)
    for (std::size_t jump = 2;; jump *= 2) {
      const std::size_t c = std::min(a + jump, last);
      if (c <= lo) break;
      if (visible(a, c)) {
        lo = c;
        if (c == last) break;
      } else {
        hi = c;
        break;
      }
    }
    while (hi - lo > 1 && lo < last) {
      const std::size_t mid = lo + (hi - lo) / 2;
      if (visible(a, mid))
        lo = mid;
      else
        hi = mid;
    }
    out.push_back(pts[lo]);
    a = lo;
  }
  // The probing can stop short of the farthest visible point near clutter; drop every kept
  // point whose neighbours see each other, until none can go.
  for (bool changed = true; changed && out.size() > 2;) {
    changed = false;
    for (std::size_t i = 1; i + 1 < out.size(); ++i) {
      if (segmentInCSpaceImpl(out[i - 1], out[i + 1], g, traversable)) {
        out.erase(out.begin() + static_cast<std::ptrdiff_t>(i));
        changed = true;
      }
    }
  }
  return out;
}

template <class Traversable>
SmoothedPath roundCornersImpl(const std::vector<Vec2>& polyline, const GridGeometry& g,
                              const Traversable& traversable, const SmoothingConfig& config) {
  SmoothedPath out;
  const std::vector<Vec2> p = simplify(polyline);
  out.polyline = p;
  if (p.size() < 2) return out;
  const double r_min = config.min_turn_radius_m;
  const double r_pref = std::max(config.preferred_turn_radius_m, r_min);
  const double shrink = std::clamp(config.radius_shrink_factor, 0.01, 0.99);
  const std::size_t m = p.size() - 1;
  double used_in = 0.0;  // length of the incoming segment already used by the previous arc
  for (std::size_t i = 1; i < m; ++i) {
    const Vec2 a = sub(p[i], p[i - 1]);
    const Vec2 b = sub(p[i + 1], p[i]);
    const double l1 = norm(a), l2 = norm(b);
    const Vec2 d1{a.x / l1, a.y / l1}, d2{b.x / l2, b.y / l2};
    const double turn = std::atan2(d1.x * d2.y - d1.y * d2.x, d1.x * d2.x + d1.y * d2.y);
    const double tan_half = std::tan(0.5 * std::abs(turn));
    // A segment between two corners gives each at most half; end segments give all.
    const double avail = std::min(l1 - used_in, i + 1 == m ? l2 : 0.5 * l2);
    const double r_fit = std::min(r_pref, avail / tan_half);
    double chosen = 0.0;
    PathSegment arc;
    for (double r = r_fit; r >= r_min * (1.0 - 1e-12);
         r = (r > r_min && r * shrink < r_min) ? r_min : r * shrink) {
      const double t = r * tan_half;
      arc = {{p[i].x - d1.x * t, p[i].y - d1.y * t},
             std::atan2(d1.y, d1.x),
             (turn > 0 ? 1.0 : -1.0) / r,
             r * std::abs(turn)};
      if (pieceInCSpaceImpl(arc, g, traversable)) {
        chosen = r;
        break;
      }
      if (r == r_min) break;
    }
    if (chosen > 0.0) {
      addLine(out.path, p[i - 1], arc.start);
      out.path.append(arc);
      ++out.arcs;
      if (chosen < r_pref * (1.0 - 1e-12)) ++out.reduced_arcs;
      used_in = chosen * tan_half;
    } else {
      // No arc fits (U-turn, tight corner, too short segments): keep the polyline corner.
      addLine(out.path, p[i - 1], p[i]);
      ++out.sharp_corners;
      used_in = 0.0;
    }
  }
  addLine(out.path, p[m - 1], p[m]);
  return out;
}

template <class Traversable>
SmoothedPath smoothPathImpl(const std::vector<Cell>& grid_path, const GridGeometry& g,
                            const Traversable& traversable, const SmoothingConfig& config) {
  std::vector<Vec2> pts;
  if (config.shorten) {
    pts = shortenPathImpl(grid_path, g, traversable);
  } else {
    for (const Cell& c : grid_path) pts.push_back(g.cellCenter(c));
  }
  return roundCornersImpl(pts, g, traversable, config);
}

}  // namespace

bool pieceInCSpace(const PathSegment& piece, const GridGeometry& g,
                   const CellPredicate& traversable) {
  return pieceInCSpaceImpl(piece, g, traversable);
}

bool segmentInCSpace(Vec2 a, Vec2 b, const GridGeometry& geometry,
                     const CellPredicate& traversable) {
  return segmentInCSpaceImpl(a, b, geometry, traversable);
}

bool segmentSurelyInCSpace(Vec2 a, Vec2 b, const GridGeometry& geometry,
                           const CellPredicate& traversable) {
  return segmentSurelyInCSpaceImpl(a, b, geometry, traversable);
}

std::vector<Vec2> shortenPath(const std::vector<Cell>& grid_path, const GridGeometry& g,
                              const CellPredicate& traversable) {
  return shortenPathImpl(grid_path, g, traversable);
}

SmoothedPath roundCorners(const std::vector<Vec2>& polyline, const GridGeometry& g,
                          const CellPredicate& traversable, const SmoothingConfig& config) {
  return roundCornersImpl(polyline, g, traversable, config);
}

SmoothedPath smoothPath(const std::vector<Cell>& grid_path, const GridGeometry& g,
                        const CellPredicate& traversable, const SmoothingConfig& config) {
  return smoothPathImpl(grid_path, g, traversable, config);
}

SmoothedPath smoothPath(const std::vector<Cell>& grid_path, const KnowledgeMap& map,
                        bool cross_thin_unknown, const SmoothingConfig& config) {
  const GridGeometry& g = map.geometry();
  // The planner's C-space test called directly (inlined), not through a std::function.
  const auto traversable = [&map, &g, cross_thin_unknown](Cell c) {
    return plannerTraversable(map, g.index(c), cross_thin_unknown);
  };
  return smoothPathImpl(grid_path, g, traversable, config);
}

}  // namespace exsim
