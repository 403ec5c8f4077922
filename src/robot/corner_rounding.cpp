#include "robot/corner_rounding.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace exsim {

ReferencePath roundPolylineCorners(const std::vector<Vec2>& input, double radius_m) {
  std::vector<Vec2> p;
  for (const Vec2& q : input) {
    if (p.empty() || std::hypot(q.x - p.back().x, q.y - p.back().y) > 1e-9) p.push_back(q);
  }
  ReferencePath path;
  if (p.size() < 2) return path;
  const std::size_t n = p.size();
  std::vector<double> leg(n - 1), heading(n - 1);
  for (std::size_t j = 0; j + 1 < n; ++j) {
    leg[j] = std::hypot(p[j + 1].x - p[j].x, p[j + 1].y - p[j].y);
    heading[j] = std::atan2(p[j + 1].y - p[j].y, p[j + 1].x - p[j].x);
  }
  // Turn angle and wanted tangent length d = r tan(|turn| / 2) at every interior vertex.
  std::vector<double> turn(n, 0.0), want(n, 0.0);
  for (std::size_t i = 1; i + 1 < n; ++i) {
    turn[i] = wrapAngle(heading[i] - heading[i - 1]);
    const double a = std::abs(turn[i]);
    if (radius_m > 0.0 && a > 1e-9 && a < std::numbers::pi - 1e-6)
      want[i] = radius_m * std::tan(0.5 * a);
  }
  // A leg shared by two corners is split in proportion to what each wants.
  std::vector<double> d(n, 0.0);
  for (std::size_t i = 1; i + 1 < n; ++i) {
    if (want[i] <= 0.0) continue;
    auto share = [&](std::size_t j, double other) {
      const double sum = want[i] + other;
      return sum > leg[j] ? leg[j] * want[i] / sum : want[i];
    };
    d[i] = std::min(share(i - 1, want[i - 1]), share(i, want[i + 1]));
  }
  auto addLine = [&](Vec2 to) {
    const Vec2 from = path.empty() ? p.front() : path.back();
    if (std::hypot(to.x - from.x, to.y - from.y) > 1e-9) path.lineTo(from, to);
  };
  for (std::size_t i = 1; i + 1 < n; ++i) {
    if (d[i] <= 0.0) {
      addLine(p[i]);
      continue;
    }
    const double a = std::abs(turn[i]);
    const double r = d[i] / std::tan(0.5 * a);
    addLine({p[i].x - d[i] * std::cos(heading[i - 1]), p[i].y - d[i] * std::sin(heading[i - 1])});
    const Vec2 start = path.empty() ? p.front() : path.back();
    path.append({start, heading[i - 1], (turn[i] > 0 ? 1.0 : -1.0) / r, r * a});
  }
  addLine(p.back());
  return path;
}

}  // namespace exsim
