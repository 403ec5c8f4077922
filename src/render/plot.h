#pragma once

#include <memory>
#include <string>
#include <variant>
#include <vector>

#include "render/image.h"

namespace exsim {

// A small 2D plotting helper on Cairo for exsim's figures: a Figure holds Axes (a grid of
// subplots or free rectangles); each Axes takes line series, scatter points, filled bands and
// polygons, bars with error bars, reference lines and text, then picks its limits and "nice"
// ticks itself. Figure::save writes PNG, SVG or PDF by the file's extension, atomically.
// Sizes are in pixels (points for SVG/PDF); data are in the axes' units.

/// A colour with components in [0, 1].
struct PlotColor {
  double r = 0.0, g = 0.0, b = 0.0, a = 1.0;
  /// The same colour with alpha 'alpha'.
  PlotColor withAlpha(double alpha) const { return {r, g, b, alpha}; }
  friend bool operator==(const PlotColor&, const PlotColor&) = default;
};

/// The i-th colour of a ten-colour qualitative palette (cycles).
PlotColor paletteColor(int i);
/// Colour from 8-bit components.
PlotColor rgb8(int r, int g, int b, double alpha = 1.0);

/// How a line series is stroked.
struct LineStyle {
  PlotColor color = {0.12, 0.47, 0.71};
  /// Line width. [Units: px]
  double width_px = 1.5;
  /// Dash pattern (on, off, ...); empty = solid. [Units: px]
  std::vector<double> dash = {};
  /// Legend entry; empty = not in the legend.
  std::string label = {};
};

/// Marker shapes for scatter series.
enum class MarkerShape { Circle, Square, Triangle, Cross, Plus };

/// How scatter points are drawn.
struct MarkerStyle {
  PlotColor color = {0.12, 0.47, 0.71};
  MarkerShape shape = MarkerShape::Circle;
  /// Marker diameter. [Units: px]
  double size_px = 6.0;
  /// Filled or outlined.
  bool filled = true;
  std::string label = {};
};

/// How bands, polygons and bars are filled.
struct FillStyle {
  PlotColor fill = {0.12, 0.47, 0.71, 0.25};
  /// Outline colour; used when edge_width_px > 0.
  PlotColor edge = {0.0, 0.0, 0.0};
  /// Outline width, 0 = none. [Units: px]
  double edge_width_px = 0.0;
  std::string label = {};
};

/// How a bar series is drawn.
struct BarStyle {
  FillStyle fill = {{0.12, 0.47, 0.71, 1.0}, {0.0, 0.0, 0.0}, 0.8, {}};
  /// Bar width. [Units: x data]
  double width = 0.8;
  PlotColor error_color = {0.0, 0.0, 0.0};
  /// Error bar line width and cap width. [Units: px]
  double error_width_px = 1.2;
  double cap_px = 6.0;
};

/// Where an axes places its legend; Best picks the inside corner that covers the least data.
enum class LegendPosition {
  None,
  Best,
  UpperRight,
  UpperLeft,
  LowerRight,
  LowerLeft,
  OutsideRight
};

/// One series of a grouped bar chart.
struct BarSeries {
  std::string label;
  /// One value per category.
  std::vector<double> values;
  /// One error (e.g. standard deviation) per category, or empty.
  std::vector<double> errors = {};
};

/// One plotting area with its own data limits, ticks, labels and legend.
class Axes {
 public:
  void setTitle(std::string title) { title_ = std::move(title); }
  void setXLabel(std::string label) { xlabel_ = std::move(label); }
  void setYLabel(std::string label) { ylabel_ = std::move(label); }
  /// Fixes the x range instead of fitting the data.
  void setXLimits(double lo, double hi);
  void setYLimits(double lo, double hi);
  /// Same scale on both axes (maps, trajectories): the ranges grow to fill the area.
  void setEqualAspect(bool on) { equal_aspect_ = on; }
  /// Light grid lines at the ticks (on by default).
  void setGrid(bool on) { grid_ = on; }
  /// Explicit ticks (e.g. categories); labels empty = formatted numbers.
  void setXTicks(std::vector<double> positions, std::vector<std::string> labels = {});
  void setYTicks(std::vector<double> positions, std::vector<std::string> labels = {});
  void setLegend(LegendPosition position) { legend_ = position; }
  /// Fraction of the data range added on each side when fitting. Default 0.04.
  void setMargin(double fraction) { margin_ = fraction; }

  /// A polyline through (x[i], y[i]); a NaN breaks the line.
  void line(std::vector<double> x, std::vector<double> y, const LineStyle& style = {});
  /// Markers at (x[i], y[i]).
  void scatter(std::vector<double> x, std::vector<double> y, const MarkerStyle& style = {});
  /// The region between y_lo and y_hi over x (e.g. mean +- deviation).
  void band(std::vector<double> x, std::vector<double> y_lo, std::vector<double> y_hi,
            const FillStyle& style = {});
  /// A closed polygon (e.g. a robot outline), filled and/or outlined.
  void polygon(std::vector<double> x, std::vector<double> y, const FillStyle& style = {});
  /// A circle in data units (drawn as a polygon, so it is round only with equal aspect).
  void circle(double cx, double cy, double radius, const FillStyle& style = {});
  /// Bars of 'heights' centred at 'x' from 0, with symmetric 'errors' (empty = none).
  void bars(std::vector<double> x, std::vector<double> heights, std::vector<double> errors = {},
            const BarStyle& style = {});
  /// A horizontal / vertical reference line across the axes.
  void hline(double y, const LineStyle& style = {});
  void vline(double x, const LineStyle& style = {});
  /// Text anchored at its lower-left corner at data point (x, y).
  void text(double x, double y, std::string text, PlotColor color = {}, double size_px = 0.0);
  /// An RGB image (row 0 at the top) stretched over the data rectangle [x0, x1] x [y0, y1]
  /// (e.g. a map under trajectories); sharp pixels when enlarged, filtered when shrunk.
  void image(std::shared_ptr<const RgbImage> image, double x0, double y0, double x1, double y1);

  /// The data limits the axes will draw (fitted or fixed): {x_lo, x_hi, y_lo, y_hi}, before
  /// the equal-aspect growth.
  std::vector<double> limits() const;

 private:
  friend class Figure;
  friend struct AxesPainter;
  struct Line {
    std::vector<double> x, y;
    LineStyle style;
  };
  struct Scatter {
    std::vector<double> x, y;
    MarkerStyle style;
  };
  struct Band {
    std::vector<double> x, lo, hi;
    FillStyle style;
  };
  struct Polygon {
    std::vector<double> x, y;
    FillStyle style;
  };
  struct Bars {
    std::vector<double> x, h, err;
    BarStyle style;
  };
  struct RefLine {
    bool horizontal;
    double v;
    LineStyle style;
  };
  struct Text {
    double x, y;
    std::string text;
    PlotColor color;
    double size_px;
  };
  struct Image {
    std::shared_ptr<const RgbImage> image;
    double x0, y0, x1, y1;
  };
  using Item = std::variant<Line, Scatter, Band, Polygon, Bars, RefLine, Text, Image>;

  std::vector<Item> items_;
  std::string title_, xlabel_, ylabel_;
  bool fixed_x_ = false, fixed_y_ = false;
  double x_lo_ = 0, x_hi_ = 1, y_lo_ = 0, y_hi_ = 1;
  bool equal_aspect_ = false;
  bool grid_ = true;
  std::vector<double> xticks_, yticks_;
  std::vector<std::string> xtick_labels_, ytick_labels_;
  LegendPosition legend_ = LegendPosition::None;
  double margin_ = 0.04;
  // Placement in the figure, as fractions of its size: left, top, width, height.
  double fx_ = 0, fy_ = 0, fw_ = 1, fh_ = 1;
};

/// Draws one bar series per entry side by side within each category, with the category names
/// as x tick labels and a legend entry per series.
void groupedBars(Axes& axes, const std::vector<std::string>& categories,
                 const std::vector<BarSeries>& series, double group_width = 0.8);

/// A figure: a canvas of axes, with an optional title.
class Figure {
 public:
  /// A canvas of width x height. [Units: px]
  Figure(int width_px, int height_px);
  ~Figure();
  Figure(Figure&&) noexcept;
  Figure& operator=(Figure&&) noexcept;

  /// The axes at cell 'index' (row-major, from 0) of a rows x cols grid, spanning row_span
  /// rows and col_span columns.
  Axes& subplot(int rows, int cols, int index, int row_span = 1, int col_span = 1);
  /// Axes in a free rectangle: left, top, width, height as fractions of the figure.
  Axes& addAxes(double left, double top, double width, double height);
  void setTitle(std::string title) { title_ = std::move(title); }
  /// Base font size of tick labels; labels and titles scale from it. [Units: px]
  void setFontSize(double px) { font_px_ = px; }
  int width() const { return width_; }
  int height() const { return height_; }

  /// Writes the figure; the format follows the extension (.png, .svg, .pdf). The file appears
  /// only when complete (temporary file, then rename). Throws InputError on failure.
  void save(const std::string& path) const;
  void savePng(const std::string& path) const;
  void saveSvg(const std::string& path) const;
  void savePdf(const std::string& path) const;
  /// Renders the figure into an RGB raster of width() x height() (e.g. a video frame).
  RgbImage toImage() const;

 private:
  void draw(void* cairo_context) const;
  int width_, height_;
  std::string title_;
  double font_px_ = 12.0;
  std::vector<std::unique_ptr<Axes>> axes_;
};

/// "Nice" tick positions (1, 2, 2.5 or 5 times a power of ten) covering [lo, hi], about
/// 'target' of them, all inside [lo, hi].
std::vector<double> niceTicks(double lo, double hi, int target = 6);
/// A tick label with just enough decimals for ticks 'step' apart ("0.25", "1e+06").
std::string formatTick(double value, double step);

}  // namespace exsim
