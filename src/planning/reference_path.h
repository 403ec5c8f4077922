#pragma once

#include <vector>

#include "grid/cell.h"

namespace exsim {

/// A point of a reference path: position, tangent heading and signed curvature (left > 0).
struct PathSample {
  Vec2 position;
  /// Tangent direction. [Units: rad]
  double heading = 0.0;
  /// Signed curvature kappa_r(s). [Units: 1/m]
  double curvature = 0.0;
};

/// One piece of a reference path: a straight line or a circular arc.
struct PathSegment {
  /// Start point of the segment.
  Vec2 start;
  /// Heading at the start. [Units: rad]
  double start_heading = 0.0;
  /// Signed curvature, 0 for a line. [Units: 1/m]
  double curvature = 0.0;
  /// Arc length of the segment. [Units: m]
  double length = 0.0;
};

/// A continuous, arc-length parametrised path made of lines and arcs: the robot's reference.
class ReferencePath {
 public:
  ReferencePath() = default;

  /// Appends a straight line from the current end (or from 'from' if the path is empty) to 'to'.
  void lineTo(Vec2 from, Vec2 to);
  /// Appends an arc leaving the current end tangentially with 'curvature' for 'length' metres.
  void arc(double curvature, double length);
  /// Appends any segment; its start should meet the current end.
  void append(const PathSegment& segment);

  bool empty() const { return segments_.empty(); }
  /// Total arc length. [Units: m]
  double length() const { return total_length_; }
  const std::vector<PathSegment>& segments() const { return segments_; }

  /// The path at arc length 's' (clamped to [0, length()]).
  PathSample sample(double s) const;
  /// Start and end points.
  Vec2 front() const;
  Vec2 back() const;
  /// Largest |curvature| over all segments. [Units: 1/m]
  double maxCurvature() const;
  /// The arc length of the path point closest to 'p' (exhaustive over segments).
  double project(Vec2 p) const;
  /// Points every 'step' metres from start to end (end included).
  std::vector<Vec2> densify(double step) const;

 private:
  std::vector<PathSegment> segments_;
  std::vector<double> cumulative_;  // arc length at the start of each segment
  double total_length_ = 0.0;
};

/// End point and heading of a segment.
PathSample segmentEnd(const PathSegment& segment);
/// The point at distance 't' along a segment, 0 <= t <= length.
PathSample segmentAt(const PathSegment& segment, double t);

}  // namespace exsim
