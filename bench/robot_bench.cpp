// Cost of the robot's per-tick work: one control step, one drive step, one contact check.
#include <benchmark/benchmark.h>

#include <cmath>
#include <numbers>

#include "robot/contact.h"
#include "robot/corner_rounding.h"
#include "robot/diff_drive.h"
#include "robot/path_follower.h"

namespace exsim {
namespace {

ReferencePath benchPath() {
  // A 40-corner zig-zag: the follower's per-tick cost must not grow much with path size.
  std::vector<Vec2> pts;
  for (int i = 0; i <= 40; ++i) pts.push_back({2.0 * i, (i % 2) * 2.0});
  return roundPolylineCorners(pts, 0.5);
}

// One control tick plus one drive tick, following the path round and round.
void BM_FollowerTick(benchmark::State& state) {
  const ReferencePath path = benchPath();
  const RobotConfig robot;
  PathFollower follower(robot, {});
  DiffDrive drive(robot, {0, 0, 0});
  follower.setPath(path, drive.pose());
  for (auto _ : state) {
    const FollowCommand c = follower.step(drive.pose(), 1.0 / 72.0);
    drive.step(c.wheels, 1.0 / 72.0);
    if (c.finished) {
      drive.setPose({0, 0, 0});
      follower.setPath(path, drive.pose());
    }
    benchmark::DoNotOptimize(c);
  }
}
BENCHMARK(BM_FollowerTick);

// The law alone, for scale.
void BM_PathFollowingLaw(benchmark::State& state) {
  const ControllerConfig c;
  const RobotConfig r;
  double y = 0.1;
  for (auto _ : state) {
    const LawOutput o = pathFollowingLaw({0.05, y, 0.2}, 0.5, 0.5, c, r);
    benchmark::DoNotOptimize(o);
    y = -y;
  }
}
BENCHMARK(BM_PathFollowingLaw);

// The sim's per-tick contact test: a 0.35 m disc on a 1 cm grid (about 70 x 70 cells) in free
// space.
void BM_DiscContact(benchmark::State& state) {
  GridGeometry g;
  g.resolution = 0.01;
  g.width = 1000;
  g.height = 1000;
  TruthMap truth(g, CellState::Free);
  double x = 5.0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(discOverlapsOccupied(truth, {x, 5.0}, 0.35));
    x = x > 5.5 ? 5.0 : x + 0.007;
  }
}
BENCHMARK(BM_DiscContact);

}  // namespace
}  // namespace exsim
