#pragma once

#include <vector>

#include "grid/cell.h"
#include "mapping/frontier_regions.h"
#include "mapping/knowledge_map.h"
#include "render/image.h"

namespace exsim {

/// Colours of the knowledge view (the paper's Fig. 3 plus valid frontiers and the robot).
namespace view_colors {
inline constexpr Rgb kUnknown{150, 150, 150};
inline constexpr Rgb kFree{255, 255, 255};
inline constexpr Rgb kOccupied{0, 0, 0};
inline constexpr Rgb kFrontier{0, 190, 0};
inline constexpr Rgb kValidFrontier{230, 0, 200};
inline constexpr Rgb kBeam{255, 170, 120};
inline constexpr Rgb kBeamEnd{220, 0, 0};
inline constexpr Rgb kRobot{30, 90, 230};
}  // namespace view_colors

/// What to draw over the knowledge map.
struct KnowledgeOverlay {
  /// Robot pose and disc radius. [Units: m, rad]
  Pose2 robot;
  double robot_radius_m = 0.35;
  /// End points of the beams fired (hit or max range). [Units: m]
  std::vector<Vec2> beam_ends;
  /// Draw every n-th beam as a line from the robot; 0 = none.
  int beam_line_every = 30;
};

/// How the view is framed.
struct KnowledgeViewOptions {
  /// Largest image side. [Limit: >= 16] [Units: px]
  int max_side = 1600;
  /// Margin around the known cells and the robot disc. [Units: m]
  double margin_m = 0.5;
  /// Largest zoom when the cropped area is small. [Units: px per cell]
  int max_zoom = 8;
};

/// Where a view's pixels lie: cell (x0, y0) is the lower-left of the crop, each pixel covers
/// cells_per_pixel cells (< 1 when zoomed in).
struct ViewFrame {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  double cells_per_pixel = 1.0;
};

/// Draws the knowledge map cropped to its known cells: unknown grey, free white, occupied
/// black, frontier green, valid frontier regions magenta, beams and their end points red,
/// the robot a blue disc with a heading line. When one pixel covers several cells the most
/// telling wins (valid frontier > frontier > occupied > free > unknown).
RgbImage drawKnowledgeView(const KnowledgeMap& map, const std::vector<FrontierRegion>& regions,
                           const KnowledgeOverlay& overlay, const KnowledgeViewOptions& options,
                           ViewFrame* frame = nullptr);

}  // namespace exsim
