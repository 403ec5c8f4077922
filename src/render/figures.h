#pragma once

#include <memory>
#include <string>
#include <vector>

#include "experiment/report.h"
#include "render/image.h"
#include "render/plot.h"
#include "sim/world.h"

namespace exsim {

// The experiment's figures (paper Figs. 6-10, SPEC 9), drawn with plot.h from results read
// once (readExperimentResults): trajectories per map, path length and time bars, coverage
// over time.

/// Sizes and formats of the figures.
struct FigureOptions {
  /// Start index whose trajectories are drawn (one panel per strategy). [Limit: >= 0]
  int trajectory_start = 0;
  /// Width of one trajectory panel. [Units: px]
  int panel_width_px = 460;
  /// Width and height of one subplot of the bar and coverage figures. [Units: px]
  int subplot_width_px = 440;
  int subplot_height_px = 320;
  /// Formats written: PNG and/or SVG.
  bool png = true;
  bool svg = true;
};

/// The colour of a strategy in every figure: the palette colour of its index in
/// 'strategies', grey for "operator".
PlotColor strategyColor(const std::vector<std::string>& strategies, const std::string& id);

/// The world rectangle {x0, y0, x1, y1} holding every free cell of the ground truth, grown
/// by 'margin_m' on each side and clipped to the grid: what a map figure needs to show.
std::vector<double> freeSpaceExtent(const World& world, double margin_m);

/// The ground truth inside 'view' ({x0, y0, x1, y1}, e.g. freeSpaceExtent) as a picture at
/// most 'max_side' pixels on its longer side: free cells white, occupied grey, several cells
/// per pixel shown occupied if any is ("occupied wins", so thin walls stay). 'extent' gets
/// the world rectangle the picture covers (whole cells, so slightly more than 'view').
std::shared_ptr<const RgbImage> truthBackground(const World& world, const std::vector<double>& view,
                                                int max_side,
                                                std::vector<double>* extent = nullptr);

/// Paper Figs. 6-8: the trajectories of start options.trajectory_start on map 'map_index',
/// one panel per strategy (and the operator's runs on that map), over the ground truth.
Figure trajectoryFigure(const ExperimentResults& results, std::size_t map_index, const World& world,
                        const FigureOptions& options = {});

/// What a bar figure shows.
enum class BarMetric { PathLength, ExplorationTime };

/// Paper Figs. 9-10: mean +- standard deviation per strategy (operator included), one
/// subplot per map, with each run as a dot.
Figure barFigure(const ExperimentResults& results, BarMetric metric,
                 const FigureOptions& options = {});

/// Which coverage a coverage figure shows.
enum class CoverageMetric {
  /// Known free cells over the free cells of the start's component (SPEC 8).
  Cells,
  /// The same counted by swept blocks (RunMetrics::swept_coverage): the robot's scale.
  Swept,
};

/// Coverage over time per strategy: the mean over the starts with a min-max band (a finished
/// run keeps its final coverage), one subplot per map.
Figure coverageFigure(const ExperimentResults& results, const FigureOptions& options = {},
                      CoverageMetric metric = CoverageMetric::Cells);

/// Writes every figure into 'out_dir' (created) as PNG and/or SVG: trajectories_<map>,
/// path_length, exploration_time, coverage, swept_coverage (when the runs recorded it). Returns the
/// files written, relative to 'relative_to' when given (else as written).
std::vector<std::string> writeExperimentFigures(const ExperimentResults& results,
                                                const std::string& out_dir,
                                                const FigureOptions& options = {},
                                                const std::string& relative_to = "");

}  // namespace exsim
