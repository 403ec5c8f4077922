#pragma once

#include "grid/cell.h"
#include "mapping/knowledge_map.h"
#include "planning/dijkstra_workspace.h"
#include "planning/frontier_search.h"
#include "planning/path_smoothing.h"
#include "render/image.h"

namespace exsim {

/// Colours of the planning view (the paper's Fig. 2 over the knowledge map).
namespace plan_colors {
inline constexpr Rgb kUnknown{150, 150, 150};
inline constexpr Rgb kFree{255, 255, 255};
/// Known free but not in the C-space (within the robot radius of an obstacle).
inline constexpr Rgb kFreeBlocked{222, 214, 232};
inline constexpr Rgb kOccupied{0, 0, 0};
inline constexpr Rgb kFrontier{0, 190, 0};
inline constexpr Rgb kValidFrontier{230, 0, 200};
/// Settled cells: near (dark) to far (light) red; iso-distance lines darker still.
inline constexpr Rgb kSettledNear{205, 20, 20};
inline constexpr Rgb kSettledFar{255, 175, 175};
inline constexpr Rgb kIsoLine{110, 0, 0};
inline constexpr Rgb kQueued{255, 215, 0};
inline constexpr Rgb kGridPath{20, 40, 255};
inline constexpr Rgb kSmoothPath{0, 150, 70};
inline constexpr Rgb kGoal{20, 40, 255};
inline constexpr Rgb kRobot{30, 90, 230};
inline constexpr Rgb kStart{255, 120, 0};
}  // namespace plan_colors

/// What and how to draw.
struct PlanDrawingOptions {
  /// Largest image side. [Limit: >= 16] [Units: px]
  int max_side = 1600;
  /// Margin around the known cells and the robot disc. [Units: m]
  double margin_m = 0.5;
  /// Largest zoom when the cropped area is small. [Units: px per cell]
  int max_zoom = 8;
  /// Spacing of the iso-distance lines over the settled cells; 0 = none. [Units: m]
  double iso_step_m = 0.5;
  /// The C-space used by the search (see FrontierSearchConfig::cross_thin_unknown).
  bool cross_thin_unknown = true;
};

/// Where the view's pixels lie: cells [x0, x1] x [y0, y1] are shown, each pixel covering
/// cells_per_pixel cells (< 1 when zoomed in); cell row y0 is at the image bottom.
struct PlanFrame {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  double cells_per_pixel = 1.0;
};

/// Draws the knowledge map cropped to its known cells with the search of 'ws' over it (the
/// paper's Fig. 2): settled cells red, shaded by distance with iso-lines, queued cells yellow,
/// frontiers green / valid ones magenta, then the grid path (blue), the smoothed path (green),
/// the goal (blue dot), the frontier cell that made it the goal (magenta ring), the robot
/// (blue circle of its radius with a heading line) and a relocated start (orange dot).
/// 'smoothed' may be null.
RgbImage drawPlanView(const KnowledgeMap& map, const DijkstraWorkspace& ws,
                      const FrontierSearchResult& result, const SmoothedPath* smoothed,
                      const Pose2& robot, const PlanDrawingOptions& options = {},
                      PlanFrame* frame = nullptr);

}  // namespace exsim
