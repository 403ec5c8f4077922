#include "sensor/scanner.h"

#include <algorithm>
#include <cmath>

#include "grid/error.h"
#include "sensor/beam_walk.h"

namespace exsim {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;

// Squared distance from 'origin' to the centre of cell (x, y), in m^2.
inline double centreDist2(const GridGeometry& g, Vec2 origin, int x, int y) {
  const double cx = g.origin_x + (x + 0.5) * g.resolution - origin.x;
  const double cy = g.origin_y + (y + 0.5) * g.resolution - origin.y;
  return cx * cx + cy * cy;
}

// Major-axis steps after which every cell is certainly beyond min range: the origin lies at
// most half a cell (per axis) from its cell centre, so step i is at least (i - 0.5) cells away.
inline int nearSteps(const GridGeometry& g, double min_range_m) {
  if (min_range_m <= 0.0) return 0;
  return static_cast<int>(std::ceil(min_range_m / g.resolution + 0.5)) + 1;
}

}  // namespace

double ScannerConfig::beamRate() const {
  return (2.0 * kPi / step_rad) / period_s;
}

ScannerConfig scannerPreset(const std::string& name) {
  ScannerConfig c;
  if (name == "vz400") {
    c.preset = "vz400";
    return c;  // the defaults are the paper's VZ-400
  }
  if (name == "lms200") {
    c.preset = "lms200";
    // 2.5 s per virtual turn = 144 beam slots/s, of which the 181 inside the 180 degree field
    // fire: 72 beams/s on average, the same measurement budget as the VZ-400, and a full
    // front sweep every 2.5 s (the first 1.26 s of each turn).
    c.period_s = 2.5;
    c.step_rad = kDeg;
    c.fov_rad = kPi;
    c.min_range_m = 0.0;
    c.max_range_m = 30.0;
    c.start_phase_rad = -kPi / 2.0;
    // Spot 0.0005 + 5 * 0.0079 = 0.040 m at 5 m, as the paper quotes for the LMS-200.
    c.divergence_rad = 0.0079;
    c.exit_diameter_m = 0.0005;
    return c;
  }
  std::string all;
  for (const auto& n : scannerPresetNames()) all += (all.empty() ? "" : ", ") + n;
  throw InputError("unknown scanner preset '" + name + "', expected one of " + all);
}

std::vector<std::string> scannerPresetNames() {
  return {"vz400", "lms200"};
}

void describeParameters(ScannerConfig& c, ParameterList& out) {
  out.push_back({"scanner.period_s", &c.period_s, "time for one full 360 degree turn [s]", 1e-6});
  out.push_back({"scanner.step_rad", &c.step_rad,
                 "angle between successive beams [rad] (1 deg = 0.017453292519943295)", 1e-6,
                 2.0 * kPi});
  out.push_back({"scanner.fov_rad", &c.fov_rad,
                 "field of view centred on the heading [rad] (2 pi = all around, pi = 180 deg)",
                 1e-6, 2.0 * kPi});
  out.push_back({"scanner.min_range_m", &c.min_range_m,
                 "cells whose centre is nearer than this are not marked [m]", 0.0});
  out.push_back(
      {"scanner.max_range_m", &c.max_range_m, "beams end here if they hit nothing [m]", 1e-6, 1e6});
  out.push_back({"scanner.start_phase_rad", &c.start_phase_rad,
                 "angle of beam 0 relative to the heading [rad]", -2.0 * kPi, 2.0 * kPi});
  out.push_back({"scanner.divergence_rad", &c.divergence_rad,
                 "full-angle beam divergence [rad]; 0 = thin Bresenham beams", 0.0, 0.5});
  out.push_back({"scanner.exit_diameter_m", &c.exit_diameter_m,
                 "spot diameter at the exit window [m] (divergent beams)", 0.0, 1.0});
}

void validateScannerConfig(const ScannerConfig& c) {
  auto bad = [](const std::string& key, const std::string& what) {
    throw InputError("scanner." + key + ": " + what);
  };
  if (!(c.period_s > 0.0) || !std::isfinite(c.period_s)) bad("period_s", "expected a value > 0");
  if (!(c.step_rad > 0.0) || c.step_rad > 2.0 * kPi)
    bad("step_rad", "expected a value in (0, 2 pi]");
  if (!(c.fov_rad > 0.0) || c.fov_rad > 2.0 * kPi + 1e-12)
    bad("fov_rad", "expected a value in (0, 2 pi]");
  if (!(c.min_range_m >= 0.0)) bad("min_range_m", "expected a value >= 0");
  if (!(c.max_range_m > c.min_range_m) || !std::isfinite(c.max_range_m)) {
    bad("max_range_m", "expected a finite value > scanner.min_range_m");
  }
  if (!(c.divergence_rad >= 0.0)) bad("divergence_rad", "expected a value >= 0");
  if (!(c.exit_diameter_m >= 0.0)) bad("exit_diameter_m", "expected a value >= 0");
}

void traceBeam(const TruthMap& truth, Vec2 origin, double angle, const ScannerConfig& config,
               BeamTrace& out) {
  out.clear();
  out.end = origin;
  const GridGeometry& g = truth.geometry();
  const Cell a = g.toCell(origin);
  if (!g.contains(a)) return;
  const Cell b = beamEndCell(g, origin, angle, config.max_range_m);
  const int near = nearSteps(g, config.min_range_m);
  const double min2 = config.min_range_m * config.min_range_m;
  const CellState* t = truth.data().data();
  const WalkResult r = walkGridLine(g, a, b, [&](std::size_t i, int x, int y, int step) {
    const bool too_near = step < near && centreDist2(g, origin, x, y) < min2;
    if (t[i] == CellState::Occupied) {
      if (!too_near) out.occupied_cells.push_back(static_cast<std::uint32_t>(i));
      return false;
    }
    if (!too_near) out.free_cells.push_back(static_cast<std::uint32_t>(i));
    return true;
  });
  if (r.end == WalkEnd::Stopped) {
    out.hit = true;
    out.end = g.cellCenter(r.last);
  } else if (r.end == WalkEnd::Reached) {
    out.end = {origin.x + config.max_range_m * std::cos(angle),
               origin.y + config.max_range_m * std::sin(angle)};
  } else {
    out.end = r.steps > 0 ? g.cellCenter(r.last) : origin;
  }
}

// The footprint model: the central Bresenham line from the robot's cell to the max-range cell,
// plus parallel "lanes" shifted by whole cells along the minor axis. At major step i (range
// d_i = i * res / cos(alpha), alpha = angle to the major axis) the footprint is
// w(d) = exit_diameter + d * divergence wide across the beam, i.e. w / cos(alpha) along the
// minor axis; lane l fires at step i if its cell overlaps that strip, |l| < hw_i + 1/2 with
// hw_i = w / (2 res cos(alpha)). Each lane stops at its own first obstacle; a lane that opens
// up outside an already blocked lane starts blocked, because the rays that would reach it pass
// through the blocked lane first (the shadow of an obstacle widens with the beam).
void traceDivergentBeam(const TruthMap& truth, Vec2 origin, double angle,
                        const ScannerConfig& config, BeamTrace& out) {
  if (config.divergence_rad <= 0.0 && config.exit_diameter_m <= 0.0) {
    traceBeam(truth, origin, angle, config, out);
    return;
  }
  out.clear();
  out.end = origin;
  const GridGeometry& g = truth.geometry();
  const Cell a = g.toCell(origin);
  if (!g.contains(a)) return;
  const Cell b = beamEndCell(g, origin, angle, config.max_range_m);
  const int dx = b.x - a.x, dy = b.y - a.y;
  const bool x_major = std::abs(dx) >= std::abs(dy);
  const int sx = dx >= 0 ? 1 : -1, sy = dy >= 0 ? 1 : -1;
  const long long dmaj = x_major ? std::abs(dx) : std::abs(dy);
  const long long dmin = x_major ? std::abs(dy) : std::abs(dx);
  const double cos_a = dmaj == 0 ? 1.0 : dmaj / std::hypot(double(dmaj), double(dmin));
  const double res = g.resolution;
  auto halfWidthCells = [&](long long i) {
    const double d = i * res / cos_a;
    return (config.exit_diameter_m + d * config.divergence_rad) / (2.0 * res * cos_a);
  };
  const int lanes = static_cast<int>(std::ceil(halfWidthCells(dmaj) + 0.5));
  // State per lane l in [-lanes, lanes]: 0 = not yet open, 1 = open, 2 = blocked.
  std::vector<std::uint8_t> lane(2 * lanes + 1, 0);
  const int near = nearSteps(g, config.min_range_m);
  const double min2 = config.min_range_m * config.min_range_m;
  const CellState* t = truth.data().data();
  int maj = x_major ? a.x : a.y;
  int mn = x_major ? a.y : a.x;
  const int maj_hi = x_major ? g.width : g.height;
  long long e = 2 * dmin - dmaj;
  bool first_hit_set = false;
  bool central_done = false;
  Cell central_last = a;
  for (long long i = 0; i <= dmaj; ++i) {
    if (maj < 0 || maj >= maj_hi) break;
    const double hw = halfWidthCells(i);
    int alive = 0;
    // Centre lane first, then outwards on both sides, so that a lane sees its inner
    // neighbour's state at this step.
    for (int k = 0; k <= lanes; ++k) {
      for (int side = (k == 0 ? 1 : -1); side <= 1; side += 2) {
        const int l = k * side;
        std::uint8_t& st = lane[l + lanes];
        if (st == 0) {
          if (k > hw + 0.5 - 1e-12 && k != 0) continue;
          st = (k > 0 && lane[l - side + lanes] == 2) ? 2 : 1;
        }
        if (st == 2) continue;
        const int cmin = mn + l;
        const int cx = x_major ? maj : cmin;
        const int cy = x_major ? cmin : maj;
        if (!g.contains({cx, cy})) {
          st = 2;  // a lane leaving the grid stops at the border
          if (l == 0) central_done = true;
          continue;
        }
        ++alive;
        const std::size_t idx = g.index({cx, cy});
        const bool too_near = i < near && centreDist2(g, origin, cx, cy) < min2;
        if (t[idx] == CellState::Occupied) {
          st = 2;
          if (!too_near) out.occupied_cells.push_back(static_cast<std::uint32_t>(idx));
          if (!first_hit_set) {
            first_hit_set = true;
            out.hit = true;
            out.end = g.cellCenter({cx, cy});
          }
          if (l == 0) central_done = true;
        } else {
          if (!too_near) out.free_cells.push_back(static_cast<std::uint32_t>(idx));
          if (l == 0) central_last = {cx, cy};
        }
      }
    }
    if (alive == 0 && i > 0) break;
    if (e > 0) {
      mn += x_major ? sy : sx;
      e -= 2 * dmaj;
    }
    e += 2 * dmin;
    maj += x_major ? sx : sy;
  }
  if (!out.hit) {
    const bool reached = !central_done && central_last == b;
    out.end = reached ? Vec2{origin.x + config.max_range_m * std::cos(angle),
                             origin.y + config.max_range_m * std::sin(angle)}
                      : g.cellCenter(central_last);
  }
}

RotatingScanner::RotatingScanner(const ScannerConfig& config) : config_(config) {
  validateScannerConfig(config_);
}

int RotatingScanner::beamsPerRevolution() const {
  return static_cast<int>(std::llround(2.0 * kPi / config_.step_rad));
}

double RotatingScanner::beamAngle(std::int64_t k) const {
  const int n = beamsPerRevolution();
  // When the step divides the turn, reduce k first so that late beams carry no rounding drift.
  if (n > 0 && std::abs(n * config_.step_rad - 2.0 * kPi) < 1e-9) {
    std::int64_t m = k % n;
    if (m < 0) m += n;
    return wrapAngle(config_.start_phase_rad + static_cast<double>(m) * config_.step_rad);
  }
  return wrapAngle(config_.start_phase_rad +
                   std::fmod(static_cast<double>(k) * config_.step_rad, 2.0 * kPi));
}

double RotatingScanner::beamTime(std::int64_t k) const {
  return static_cast<double>(k) / config_.beamRate();
}

bool RotatingScanner::fires(std::int64_t k) const {
  if (config_.fov_rad >= 2.0 * kPi - 1e-12) return true;
  return std::abs(beamAngle(k)) <= 0.5 * config_.fov_rad + 1e-9;
}

bool RotatingScanner::fire(std::int64_t k, const TruthMap& truth, const Pose2& pose,
                           BeamTrace& out) const {
  out.clear();
  out.end = {pose.x, pose.y};
  if (!fires(k)) return false;
  const double angle = pose.theta + beamAngle(k);
  if (config_.divergence_rad > 0.0 || config_.exit_diameter_m > 0.0) {
    traceDivergentBeam(truth, {pose.x, pose.y}, angle, config_, out);
  } else {
    traceBeam(truth, {pose.x, pose.y}, angle, config_, out);
  }
  return true;
}

}  // namespace exsim
