#include "robot/path_following.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace exsim {

namespace {

double distance(Vec2 a, Vec2 b) {
  return std::hypot(a.x - b.x, a.y - b.y);
}

// The t in [lo, hi] of the point of 'seg' closest to 'p'. On a circle the squared distance is
// const - 2 r rho cos(phi - phi_p), so over an angular interval the minimum is either the
// unconstrained one (if it lies inside) or an end of the interval: checking those is exact.
double closestOnSegment(const PathSegment& seg, Vec2 p, double lo, double hi) {
  double best_t = lo;
  double best_d = distance(segmentAt(seg, lo).position, p);
  auto consider = [&](double t) {
    if (!(t >= lo && t <= hi)) return;
    const double d = distance(segmentAt(seg, t).position, p);
    if (d < best_d) {
      best_d = d;
      best_t = t;
    }
  };
  consider(hi);
  const double k = seg.curvature;
  if (std::abs(k) * std::max(seg.length, 1.0) < 1e-9) {
    consider((p.x - seg.start.x) * std::cos(seg.start_heading) +
             (p.y - seg.start.y) * std::sin(seg.start_heading));
    return best_t;
  }
  // Centre C = start + n / k; the angle of Q(t) - C is phi0 + k t.
  const Vec2 c{seg.start.x - std::sin(seg.start_heading) / k,
               seg.start.y + std::cos(seg.start_heading) / k};
  const double phi0 = std::atan2(seg.start.y - c.y, seg.start.x - c.x);
  const double phip = std::atan2(p.y - c.y, p.x - c.x);
  double turn = std::fmod((phip - phi0) * (k > 0 ? 1.0 : -1.0), 2.0 * std::numbers::pi);
  if (turn < 0.0) turn += 2.0 * std::numbers::pi;
  const double full = 2.0 * std::numbers::pi / std::abs(k);
  for (double t = turn / std::abs(k); t <= hi; t += full) consider(t);
  return best_t;
}

}  // namespace

PathFrame pathFrame(const ReferencePath& path, double s) {
  if (path.empty()) return {};
  if (s < 0.0) {
    const PathSample a = path.sample(0.0);
    return {{a.position.x + s * std::cos(a.heading), a.position.y + s * std::sin(a.heading)},
            a.heading,
            0.0};
  }
  const double len = path.length();
  if (s > len) {
    const PathSample b = path.sample(len);
    const double e = s - len;
    return {{b.position.x + e * std::cos(b.heading), b.position.y + e * std::sin(b.heading)},
            b.heading,
            0.0};
  }
  const PathSample q = path.sample(s);
  return {q.position, q.heading, q.curvature};
}

FrenetError frenetError(const ReferencePath& path, double s, const Pose2& pose) {
  const PathFrame f = pathFrame(path, s);
  const double dx = pose.x - f.origin.x;
  const double dy = pose.y - f.origin.y;
  const double c = std::cos(f.heading), sn = std::sin(f.heading);
  return {dx * c + dy * sn, -dx * sn + dy * c, wrapAngle(pose.theta - f.heading)};
}

double approachAngle(double y1, double u, const ControllerConfig& c) {
  const double sgn = u < 0.0 ? -1.0 : 1.0;
  return -sgn * c.theta_a * std::tanh(c.k_delta * y1);
}

double approachAngleSlope(double y1, double u, const ControllerConfig& c) {
  const double sgn = u < 0.0 ? -1.0 : 1.0;
  const double th = std::tanh(c.k_delta * y1);
  return -sgn * c.theta_a * c.k_delta * (1.0 - th * th);
}

double sineQuotient(double theta, double delta) {
  // sin a - sin b = 2 cos((a + b) / 2) sin((a - b) / 2): the quotient is cos(mean) * sinc(half
  // difference), exact everywhere and equal to cos(delta) at theta = delta.
  const double h = 0.5 * (theta - delta);
  const double sinc = std::abs(h) < 1e-4 ? 1.0 - h * h / 6.0 : std::sin(h) / h;
  return std::cos(0.5 * (theta + delta)) * sinc;
}

LawOutput pathFollowingLaw(const FrenetError& e, double kappa, double u, const ControllerConfig& c,
                           const RobotConfig& robot) {
  // Kinematics in the Frenet frame (derived from d/dt (Q - P) = u e(theta_m) - s_dot t with
  // dt/dt = kappa s_dot n, dn/dt = -kappa s_dot t):
  //   s1_dot = -s_dot (1 - kappa y1) + u cos theta     (5)
  //   y1_dot = -kappa s_dot s1 + u sin theta            (6)
  //   theta_dot = omega - kappa s_dot                    (7)
  // With V1 = (s1^2 + y1^2)/2 + (theta - delta)^2/(2 gamma):
  //   V1_dot = s1 (u cos theta - s_dot) + y1 u sin theta + (theta - delta)(theta_dot -
  //   delta_dot)/gamma
  // (the kappa terms cancel). s_dot = u cos theta + k1 s1 makes the first term -k1 s1^2; writing
  // y1 u sin theta = y1 u sin delta + y1 u (sin theta - sin delta), eq. (9) cancels the second
  // part and leaves -k2 (theta - delta)^2 / gamma. What remains, y1 u sin delta, is <= 0 because
  // delta = -sign(u) theta_a tanh(k_delta y1) has the sign opposite to y1 u and |delta| < pi/2.
  // So V1_dot = -k1 s1^2 + y1 u sin delta - k2 (theta - delta)^2 / gamma <= 0.
  // The gains enter as k1 |u| and k2 |u| (per metre travelled): every term of the closed loop
  // is then proportional to u, so a change of speed is a pure time scaling of the same track.
  const double au = std::abs(u);
  const double k1 = c.k1 * au;
  const double k2 = c.k2 * au;
  LawOutput out;
  out.delta = approachAngle(e.y1, u, c);
  const double s_dot = u * std::cos(e.theta) + k1 * e.s1;  // (10)
  // delta depends on y1 only (sign(u) is constant between stops), so delta_dot follows from
  // (6) with the s_dot just chosen; it is exact, not a finite difference.
  const double y1_dot = -kappa * s_dot * e.s1 + u * std::sin(e.theta);
  const double delta_dot = approachAngleSlope(e.y1, u, c) * y1_dot;
  const double diff = e.theta - out.delta;
  const double theta_dot =
      delta_dot - c.gamma * e.y1 * u * sineQuotient(e.theta, out.delta) - k2 * diff;  // (9)
  const double omega = theta_dot + kappa * s_dot;                                     // from (7)
  const double b = robot.half_axle_m;
  const double vr = u + b * omega;  // (11)
  const double vl = u - b * omega;
  // Indiveri et al. 2007: scaling u, omega and s_dot by one factor scales every state rate of
  // the time-invariant closed loop by it, i.e. only the clock changes: the track and V1_dot <= 0
  // are kept while both wheels respect V_m.
  const double m = std::max(std::abs(vr), std::abs(vl));
  out.lambda = m > robot.max_wheel_speed_mps ? robot.max_wheel_speed_mps / m : 1.0;
  out.wheels = {vl * out.lambda, vr * out.lambda};
  out.s_dot = s_dot * out.lambda;
  out.omega = omega * out.lambda;
  out.theta_dot = theta_dot * out.lambda;
  return out;
}

double lyapunovV1(const FrenetError& e, double u, const ControllerConfig& c) {
  const double d = e.theta - approachAngle(e.y1, u, c);
  return 0.5 * (e.s1 * e.s1 + e.y1 * e.y1) + d * d / (2.0 * c.gamma);
}

double endSpeed(double cruise_speed_mps, double remaining_m, const ControllerConfig& c) {
  if (c.end_slowdown_m <= 0.0 || remaining_m >= c.end_slowdown_m) return cruise_speed_mps;
  // sqrt gives a constant deceleration u^2 / (2 D) down to the floor.
  const double f = std::sqrt(std::max(0.0, remaining_m) / c.end_slowdown_m);
  return cruise_speed_mps * std::max(f, c.end_min_speed_ratio);
}

double projectNear(const ReferencePath& path, Vec2 p, double s_lo, double s_hi) {
  if (path.empty()) return 0.0;
  s_lo = std::clamp(s_lo, 0.0, path.length());
  s_hi = std::clamp(s_hi, s_lo, path.length());
  double best_s = s_lo;
  double best_d = std::numeric_limits<double>::infinity();
  double start = 0.0;
  for (const PathSegment& seg : path.segments()) {
    const double end = start + seg.length;
    if (end >= s_lo && start <= s_hi) {
      const double lo = std::max(0.0, s_lo - start);
      const double hi = std::min(seg.length, s_hi - start);
      const double t = closestOnSegment(seg, p, lo, hi);
      const double d = distance(segmentAt(seg, t).position, p);
      if (d < best_d) {
        best_d = d;
        best_s = start + t;
      }
    }
    if (start > s_hi) break;
    start = end;
  }
  return best_s;
}

double projectFirst(const ReferencePath& path, Vec2 p, double slack_m) {
  if (path.empty()) return 0.0;
  const auto& segs = path.segments();
  std::vector<double> ts(segs.size()), ds(segs.size());
  double dmin = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < segs.size(); ++i) {
    ts[i] = closestOnSegment(segs[i], p, 0.0, segs[i].length);
    ds[i] = distance(segmentAt(segs[i], ts[i]).position, p);
    dmin = std::min(dmin, ds[i]);
  }
  const double limit = dmin + std::max(0.0, slack_m);
  double start = 0.0;
  for (std::size_t i = 0; i < segs.size(); ++i) {
    if (distance(segs[i].start, p) <= limit) return start;
    if (ds[i] <= limit) return start + ts[i];
    start += segs[i].length;
  }
  return path.length();
}

double signedOffset(const ReferencePath& path, double s, Vec2 p) {
  const PathFrame f = pathFrame(path, s);
  return -(p.x - f.origin.x) * std::sin(f.heading) + (p.y - f.origin.y) * std::cos(f.heading);
}

}  // namespace exsim
