#include "sensor/scanner.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <vector>

#include "grid/error.h"

namespace exsim {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;

TruthMap openMap(int w, int h, double res = 0.01) {
  GridGeometry g;
  g.resolution = res;
  g.width = w;
  g.height = h;
  return TruthMap(g, CellState::Free);
}

ScannerConfig thin(double max_range_m) {
  ScannerConfig c;
  c.max_range_m = max_range_m;
  return c;
}

std::vector<Cell> cellsOf(const TruthMap& t, const std::vector<std::uint32_t>& v) {
  std::vector<Cell> out;
  for (auto i : v) out.push_back(t.geometry().cellAt(i));
  return out;
}

TEST(TraceBeam, StopsAtTheFirstOccupiedCell) {
  TruthMap t = openMap(50, 20);
  t.at({20, 5}) = CellState::Occupied;
  t.at({25, 5}) = CellState::Occupied;
  BeamTrace b;
  traceBeam(t, t.geometry().cellCenter({5, 5}), 0.0, thin(30.0), b);
  std::vector<Cell> expected;
  for (int x = 5; x < 20; ++x) expected.push_back({x, 5});
  EXPECT_EQ(cellsOf(t, b.free_cells), expected);  // the robot's own cell first
  EXPECT_EQ(cellsOf(t, b.occupied_cells), (std::vector<Cell>{{20, 5}}));
  EXPECT_TRUE(b.hit);
  EXPECT_NEAR(b.end.x, 0.205, 1e-12);
  EXPECT_NEAR(b.end.y, 0.055, 1e-12);
}

TEST(TraceBeam, EndsAtMaxRange) {
  const TruthMap t = openMap(50, 50);
  BeamTrace b;
  // From the centre of (10,10) along (5,2)*1cm: the end point is the centre of (15,12).
  const Vec2 o = t.geometry().cellCenter({10, 10});
  traceBeam(t, o, std::atan2(2.0, 5.0), thin(std::sqrt(29.0) * 0.01), b);
  EXPECT_EQ(cellsOf(t, b.free_cells),
            (std::vector<Cell>{{10, 10}, {11, 10}, {12, 11}, {13, 11}, {14, 12}, {15, 12}}));
  EXPECT_TRUE(b.occupied_cells.empty());
  EXPECT_FALSE(b.hit);
  EXPECT_NEAR(b.end.x, 0.155, 1e-12);
  EXPECT_NEAR(b.end.y, 0.125, 1e-12);
}

TEST(TraceBeam, StopsAtTheGridBorder) {
  const TruthMap t = openMap(30, 10);
  BeamTrace b;
  traceBeam(t, t.geometry().cellCenter({25, 3}), 0.0, thin(30.0), b);
  EXPECT_EQ(b.free_cells.size(), 5u);  // x = 25..29
  EXPECT_EQ(t.geometry().cellAt(b.free_cells.back()), (Cell{29, 3}));
  EXPECT_FALSE(b.hit);
  EXPECT_NEAR(b.end.x, 0.295, 1e-12);
  // Straight down to row 0.
  traceBeam(t, t.geometry().cellCenter({4, 3}), -kPi / 2, thin(30.0), b);
  EXPECT_EQ(cellsOf(t, b.free_cells), (std::vector<Cell>{{4, 3}, {4, 2}, {4, 1}, {4, 0}}));
  // From outside the grid: nothing.
  traceBeam(t, {-0.5, 0.05}, 0.0, thin(30.0), b);
  EXPECT_TRUE(b.free_cells.empty());
  EXPECT_FALSE(b.hit);
}

TEST(TraceBeam, MinRangeSkipsNearCellsButStillBlocks) {
  TruthMap t = openMap(60, 10);
  const Vec2 o = t.geometry().cellCenter({10, 5});
  ScannerConfig c = thin(0.2);
  c.min_range_m = 0.032;  // cell centres 0.00 .. 0.03 m away are too near
  BeamTrace b;
  traceBeam(t, o, 0.0, c, b);
  ASSERT_FALSE(b.free_cells.empty());
  EXPECT_EQ(t.geometry().cellAt(b.free_cells.front()), (Cell{14, 5}));
  EXPECT_EQ(t.geometry().cellAt(b.free_cells.back()), (Cell{30, 5}));
  EXPECT_EQ(b.free_cells.size(), 17u);
  // An obstacle inside the min range blocks the beam but is not measured.
  t.at({12, 5}) = CellState::Occupied;
  traceBeam(t, o, 0.0, c, b);
  EXPECT_TRUE(b.free_cells.empty());
  EXPECT_TRUE(b.occupied_cells.empty());
  EXPECT_TRUE(b.hit);
}

TEST(TraceBeam, NoDriftOverManyBeams) {
  // Beam k from the same origin always gives the same cells: the end cell is computed once in
  // floating point, the rest is integer stepping.
  const TruthMap t = openMap(400, 400);
  RotatingScanner s(thin(1.5));
  BeamTrace a, b;
  for (int k = 0; k < 360; ++k) {
    s.fire(k, t, {2.0, 2.0, 0.0}, a);
    s.fire(k + 360 * 1000, t, {2.0, 2.0, 0.0}, b);
    ASSERT_EQ(a.free_cells, b.free_cells) << k;
  }
}

TEST(RotatingScanner, Vz400BeamTimesAndAngles) {
  const RotatingScanner s(scannerPreset("vz400"));
  EXPECT_DOUBLE_EQ(s.config().beamRate(), 72.0);
  EXPECT_EQ(s.beamsPerRevolution(), 360);
  EXPECT_DOUBLE_EQ(s.beamPeriod(), 1.0 / 72.0);
  EXPECT_DOUBLE_EQ(s.beamTime(72), 1.0);
  EXPECT_DOUBLE_EQ(s.beamTime(360), 5.0);
  EXPECT_DOUBLE_EQ(s.beamAngle(0), 0.0);
  EXPECT_DOUBLE_EQ(s.beamAngle(90), kPi / 2);
  EXPECT_DOUBLE_EQ(s.beamAngle(180), kPi);  // (-pi, pi]
  EXPECT_DOUBLE_EQ(s.beamAngle(181), -179 * kDeg);
  EXPECT_EQ(s.beamAngle(360), 0.0);  // 72 * 5 = 360 beams: one full turn, exactly
  EXPECT_DOUBLE_EQ(s.beamAngle(360 * 100000 + 1), kDeg);
  for (int k = 0; k < 360; ++k) EXPECT_TRUE(s.fires(k));
}

TEST(RotatingScanner, FireUsesPoseHeading) {
  TruthMap t = openMap(100, 100);
  const RotatingScanner s(thin(0.2));
  BeamTrace b;
  // Beam 90 is at +90 deg relative to the heading; heading +90 deg: the beam points to -x.
  ASSERT_TRUE(s.fire(90, t, {0.505, 0.505, kPi / 2}, b));
  EXPECT_EQ(t.geometry().cellAt(b.free_cells.back()), (Cell{30, 50}));
}

TEST(RotatingScanner, Lms200FiresOnlyInsideItsFieldOfView) {
  const RotatingScanner s(scannerPreset("lms200"));
  EXPECT_DOUBLE_EQ(s.config().beamRate(), 144.0);
  EXPECT_EQ(s.beamsPerRevolution(), 360);
  int fired = 0;
  for (int k = 0; k < 360; ++k) {
    const bool f = s.fires(k);
    fired += f;
    EXPECT_EQ(f, k <= 180) << k;  // beam 0 at -90 deg, beam 180 at +90 deg
    if (f) {
      EXPECT_LE(std::abs(s.beamAngle(k)), kPi / 2 + 1e-12);
    }
  }
  EXPECT_EQ(fired, 181);
  EXPECT_DOUBLE_EQ(s.beamAngle(0), -kPi / 2);
  EXPECT_DOUBLE_EQ(s.beamAngle(180), kPi / 2);
  TruthMap t = openMap(100, 100);
  BeamTrace b;
  b.free_cells.push_back(7);
  EXPECT_FALSE(s.fire(270, t, {0.5, 0.5, 0.0}, b));
  EXPECT_TRUE(b.free_cells.empty());
  EXPECT_TRUE(s.fire(360 + 90, t, {0.5, 0.5, 0.0}, b));
  EXPECT_FALSE(b.free_cells.empty());
}

TEST(ScannerPreset, NamesAndErrors) {
  for (const auto& n : scannerPresetNames()) EXPECT_EQ(scannerPreset(n).preset, n);
  EXPECT_THROW(scannerPreset("vz-400"), InputError);
  const ScannerConfig lms = scannerPreset("lms200");
  // Spot at 5 m: 4 cm.
  EXPECT_NEAR(lms.exit_diameter_m + 5.0 * lms.divergence_rad, 0.04, 1e-9);
  ScannerConfig bad;
  bad.max_range_m = 0.0;
  EXPECT_THROW(RotatingScanner{bad}, InputError);
}

TEST(ScannerParameters, KeysSetTheFields) {
  ScannerConfig c;
  ParameterList params;
  describeParameters(c, params);
  for (const char* k : {"scanner.period_s", "scanner.step_rad", "scanner.fov_rad",
                        "scanner.min_range_m", "scanner.max_range_m", "scanner.start_phase_rad",
                        "scanner.divergence_rad", "scanner.exit_diameter_m"}) {
    EXPECT_NE(findParameter(params, k), nullptr) << k;
  }
  setParameter(params, "scanner.period_s", "2.5");
  setParameter(params, "scanner.max_range_m", "12");
  EXPECT_DOUBLE_EQ(c.period_s, 2.5);
  EXPECT_DOUBLE_EQ(c.max_range_m, 12.0);
  EXPECT_THROW(setParameter(params, "scanner.period_s", "0"), InputError);
  EXPECT_THROW(setParameter(params, "scanner.divergence_rad", "-1"), InputError);
}

// Width (cells) of a footprint in column x of a beam along +x.
int columnWidth(const TruthMap& t, const BeamTrace& b, int x) {
  int n = 0;
  for (auto i : b.free_cells) n += t.geometry().cellAt(i).x == x ? 1 : 0;
  return n;
}

TEST(DivergentBeam, EqualsThinBeamWithoutDivergence) {
  TruthMap t = openMap(200, 200);
  t.at({150, 120}) = CellState::Occupied;
  ScannerConfig c = thin(3.0);
  BeamTrace a, b;
  for (double ang = 0.0; ang < 2 * kPi; ang += 0.1) {
    traceBeam(t, {1.003, 1.007}, ang, c, a);
    traceDivergentBeam(t, {1.003, 1.007}, ang, c, b);
    EXPECT_EQ(a.free_cells, b.free_cells);
    EXPECT_EQ(a.occupied_cells, b.occupied_cells);
  }
}

TEST(DivergentBeam, FootprintCoversMoreCellsAndGrowsWithRange) {
  const TruthMap t = openMap(2200, 60);
  const ScannerConfig lms = scannerPreset("lms200");
  ScannerConfig c = lms;
  c.max_range_m = 20.0;
  BeamTrace div, th;
  const Vec2 o = t.geometry().cellCenter({10, 30});
  traceDivergentBeam(t, o, 0.0, c, div);
  traceBeam(t, o, 0.0, thin(20.0), th);
  EXPECT_GT(div.free_cells.size(), 3 * th.free_cells.size());
  // 0.5 m: spot 4.5 mm, one cell. 5 m: 4 cm strip centred on a cell centre overlaps 5 cells.
  EXPECT_EQ(columnWidth(t, div, 10 + 50), 1);
  EXPECT_EQ(columnWidth(t, div, 10 + 500), 5);
  int prev = 0;
  for (int x = 10; x <= 2000; x += 50) {
    const int w = columnWidth(t, div, x);
    EXPECT_GE(w, prev);
    prev = w;
  }
  EXPECT_GE(prev, 15);  // 20 m: ~16 cm spot
  std::set<std::uint32_t> unique(div.free_cells.begin(), div.free_cells.end());
  EXPECT_EQ(unique.size(), div.free_cells.size());
}

TEST(DivergentBeam, EachSubRayStopsAtItsOwnObstacleAndShadowsWiden) {
  TruthMap t = openMap(700, 60);
  const Vec2 o = t.geometry().cellCenter({10, 30});
  ScannerConfig c = scannerPreset("lms200");
  c.max_range_m = 6.0;
  // At 2 m the footprint is 3 cells wide (rows 29..31): block the centre and upper lanes.
  t.at({210, 30}) = CellState::Occupied;
  t.at({210, 31}) = CellState::Occupied;
  BeamTrace b;
  traceDivergentBeam(t, o, 0.0, c, b);
  std::set<std::uint32_t> f(b.free_cells.begin(), b.free_cells.end());
  auto isFree = [&](int x, int y) {
    return f.count(static_cast<std::uint32_t>(t.geometry().index({x, y}))) > 0;
  };
  EXPECT_TRUE(b.hit);
  EXPECT_EQ(b.occupied_cells.size(), 2u);
  EXPECT_FALSE(isFree(300, 30));  // behind the obstacle
  EXPECT_FALSE(isFree(300, 31));
  EXPECT_TRUE(isFree(300, 29));  // the lower lane goes on
  // Lane +2 opens beyond ~3.7 m, outside the blocked lane +1: it starts in the shadow.
  EXPECT_FALSE(isFree(500, 32));
  EXPECT_TRUE(isFree(500, 28));
}

}  // namespace
}  // namespace exsim
