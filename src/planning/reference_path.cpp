#include "planning/reference_path.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace exsim {

PathSample segmentAt(const PathSegment& seg, double t) {
  const double k = seg.curvature;
  const double h0 = seg.start_heading;
  PathSample out;
  out.heading = h0 + k * t;
  out.curvature = k;
  // Below this the arc is numerically a line; the series avoids 0/0.
  if (std::abs(k * t) < 1e-9) {
    out.position = {seg.start.x + t * std::cos(h0), seg.start.y + t * std::sin(h0)};
  } else {
    out.position = {seg.start.x + (std::sin(h0 + k * t) - std::sin(h0)) / k,
                    seg.start.y - (std::cos(h0 + k * t) - std::cos(h0)) / k};
  }
  return out;
}

PathSample segmentEnd(const PathSegment& seg) {
  return segmentAt(seg, seg.length);
}

void ReferencePath::append(const PathSegment& segment) {
  cumulative_.push_back(total_length_);
  segments_.push_back(segment);
  total_length_ += segment.length;
}

void ReferencePath::lineTo(Vec2 from, Vec2 to) {
  const Vec2 start = empty() ? from : back();
  const double dx = to.x - start.x;
  const double dy = to.y - start.y;
  const double len = std::hypot(dx, dy);
  if (len <= 0.0) return;
  append({start, std::atan2(dy, dx), 0.0, len});
}

void ReferencePath::arc(double curvature, double length) {
  if (empty() || length <= 0.0) return;
  const PathSample end = segmentEnd(segments_.back());
  append({end.position, end.heading, curvature, length});
}

PathSample ReferencePath::sample(double s) const {
  if (segments_.empty()) return {};
  s = std::clamp(s, 0.0, total_length_);
  const auto it = std::upper_bound(cumulative_.begin(), cumulative_.end(), s);
  const std::size_t i =
      it == cumulative_.begin() ? 0 : static_cast<std::size_t>(it - cumulative_.begin()) - 1;
  return segmentAt(segments_[i], std::min(s - cumulative_[i], segments_[i].length));
}

Vec2 ReferencePath::front() const {
  return empty() ? Vec2{} : segments_.front().start;
}
Vec2 ReferencePath::back() const {
  return empty() ? Vec2{} : segmentEnd(segments_.back()).position;
}

double ReferencePath::maxCurvature() const {
  double m = 0.0;
  for (const auto& s : segments_) m = std::max(m, std::abs(s.curvature));
  return m;
}

double ReferencePath::project(Vec2 p) const {
  double best_s = 0.0;
  double best_d = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < segments_.size(); ++i) {
    const PathSegment& seg = segments_[i];
    double t = 0.0;
    if (std::abs(seg.curvature) < 1e-12) {
      const double c = std::cos(seg.start_heading), sn = std::sin(seg.start_heading);
      t = std::clamp((p.x - seg.start.x) * c + (p.y - seg.start.y) * sn, 0.0, seg.length);
    } else {
      // Closest point on the circle, then clamped to the arc's angular extent.
      const double r = 1.0 / seg.curvature;
      const Vec2 center{seg.start.x - r * std::sin(seg.start_heading),
                        seg.start.y + r * std::cos(seg.start_heading)};
      const double a0 = std::atan2(seg.start.y - center.y, seg.start.x - center.x);
      const double ap = std::atan2(p.y - center.y, p.x - center.x);
      double da = std::remainder(ap - a0, 2.0 * M_PI);
      if (seg.curvature < 0 && da > 0) da -= 2.0 * M_PI;
      if (seg.curvature > 0 && da < 0) da += 2.0 * M_PI;
      t = std::clamp(std::abs(da) * std::abs(r), 0.0, seg.length);
      // The far side of the circle may be closer to the start than the clamped end.
      const PathSample a = segmentAt(seg, t), b = segmentAt(seg, 0.0);
      if (std::hypot(b.position.x - p.x, b.position.y - p.y) <
          std::hypot(a.position.x - p.x, a.position.y - p.y))
        t = 0.0;
    }
    const PathSample q = segmentAt(seg, t);
    const double d = std::hypot(q.position.x - p.x, q.position.y - p.y);
    if (d < best_d) {
      best_d = d;
      best_s = cumulative_[i] + t;
    }
  }
  return best_s;
}

std::vector<Vec2> ReferencePath::densify(double step) const {
  std::vector<Vec2> pts;
  if (empty() || step <= 0.0) return pts;
  const int n = static_cast<int>(std::ceil(total_length_ / step));
  pts.reserve(static_cast<std::size_t>(n) + 1);
  for (int i = 0; i <= n; ++i) pts.push_back(sample(std::min(total_length_, i * step)).position);
  return pts;
}

}  // namespace exsim
