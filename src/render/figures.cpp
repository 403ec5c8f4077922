#include "render/figures.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>

#include "grid/error.h"
#include "sim/simulation.h"

namespace exsim {

namespace fs = std::filesystem;

namespace {

std::string fmt1(const char* f, double a, double b) {
  char buf[128];
  std::snprintf(buf, sizeof buf, f, a, b);
  return buf;
}

std::string mapStem(const std::string& map) {
  return fs::path(map).stem().string();
}

bool isComplete(const RunResult& r) {
  return r.status == RunStatus::Complete || r.status == RunStatus::Finished;
}

// The strategies shown for map 'm': the spec's, then any other recorded there (operator).
std::vector<std::string> strategiesOnMap(const ExperimentResults& res, std::size_t m) {
  std::vector<std::string> out = res.spec.strategies;
  for (const auto& r : res.records) {
    if (r.run.map_index == m && std::find(out.begin(), out.end(), r.run.strategy) == out.end())
      out.push_back(r.run.strategy);
  }
  return out;
}

// Rows x columns for n subplots: at most three per row, as the paper's Figs. 9-10.
std::pair<int, int> gridFor(std::size_t n) {
  const int cols = static_cast<int>(std::min<std::size_t>(3, std::max<std::size_t>(1, n)));
  const int rows = static_cast<int>((std::max<std::size_t>(1, n) + cols - 1) / cols);
  return {rows, cols};
}

constexpr double kFontPx = 12.0;
constexpr double kTitleBandPx = 2.8 * kFontPx;  // plot.h's figure title band

// The first of 'titles' (longest first) that fits a figure 'width_px' wide: the bold title
// font is 1.5 x 12 px, about 11 px per character on average.
std::string fittingTitle(const std::vector<std::string>& titles, int width_px) {
  for (const auto& t : titles) {
    if (static_cast<double>(t.size()) * 11.0 + 20.0 <= width_px) return t;
  }
  return titles.back();
}

}  // namespace

PlotColor strategyColor(const std::vector<std::string>& strategies, const std::string& id) {
  if (id == "operator") return rgb8(90, 90, 90);
  const auto it = std::find(strategies.begin(), strategies.end(), id);
  const int i = it == strategies.end() ? static_cast<int>(strategies.size())
                                       : static_cast<int>(it - strategies.begin());
  return paletteColor(i);
}

std::vector<double> freeSpaceExtent(const World& world, double margin_m) {
  const TruthMap& t = world.truth;
  const GridGeometry& g = t.geometry();
  int x0 = g.width, y0 = g.height, x1 = -1, y1 = -1;
  for (int y = 0; y < g.height; ++y) {
    const std::size_t row = static_cast<std::size_t>(y) * static_cast<std::size_t>(g.width);
    for (int x = 0; x < g.width; ++x) {
      if (t[row + static_cast<std::size_t>(x)] != CellState::Free) continue;
      x0 = std::min(x0, x);
      x1 = std::max(x1, x);
      y0 = std::min(y0, y);
      y1 = std::max(y1, y);
    }
  }
  if (x1 < 0) return {g.origin_x, g.origin_y, g.origin_x + g.widthM(), g.origin_y + g.heightM()};
  const double r = g.resolution;
  return {std::max(g.origin_x, g.origin_x + x0 * r - margin_m),
          std::max(g.origin_y, g.origin_y + y0 * r - margin_m),
          std::min(g.origin_x + g.widthM(), g.origin_x + (x1 + 1) * r + margin_m),
          std::min(g.origin_y + g.heightM(), g.origin_y + (y1 + 1) * r + margin_m)};
}

std::shared_ptr<const RgbImage> truthBackground(const World& world, const std::vector<double>& view,
                                                int max_side, std::vector<double>* extent) {
  const GridGeometry& g = world.truth.geometry();
  // The cells inside the view, copied into a grid of their own.
  const Cell lo = g.toCell(view.at(0) + 1e-9, view.at(1) + 1e-9);
  const Cell hi = g.toCell(view.at(2) - 1e-9, view.at(3) - 1e-9);
  const int cx0 = std::clamp(lo.x, 0, std::max(0, g.width - 1));
  const int cy0 = std::clamp(lo.y, 0, std::max(0, g.height - 1));
  const int cx1 = std::clamp(hi.x, cx0, std::max(0, g.width - 1));
  const int cy1 = std::clamp(hi.y, cy0, std::max(0, g.height - 1));
  GridGeometry sg = g;
  sg.width = cx1 - cx0 + 1;
  sg.height = cy1 - cy0 + 1;
  sg.origin_x = g.origin_x + cx0 * g.resolution;
  sg.origin_y = g.origin_y + cy0 * g.resolution;
  Grid<CellState> sub(sg, CellState::Occupied);
  for (int y = 0; y < sg.height; ++y) {
    for (int x = 0; x < sg.width; ++x) sub.at({x, y}) = world.truth.at({cx0 + x, cy0 + y});
  }
  double cells_per_pixel = 1.0;
  RgbImage img = drawStateGrid(sub, std::max(1, max_side), &cells_per_pixel);
  // White free space and mid-grey obstacles: the coloured trajectories stay the strongest
  // ink even where obstacles are large (campus buildings, unknown space around a ROS map).
  for (int y = 0; y < img.height(); ++y) {
    for (int x = 0; x < img.width(); ++x) {
      Rgb& c = img.at(x, y);
      c = c.r == 0 ? Rgb{105, 105, 105} : c.r == 255 ? Rgb{255, 255, 255} : Rgb{200, 200, 200};
    }
  }
  if (extent) {
    // The last pixel column / row may cover cells past the view: the picture's extent is
    // its pixels times the cells per pixel.
    const double w = img.width() * cells_per_pixel * g.resolution;
    const double h = img.height() * cells_per_pixel * g.resolution;
    // drawStateGrid puts grid row 0 at the bottom: the picture grows up from the view.
    *extent = {sg.origin_x, sg.origin_y, sg.origin_x + w, sg.origin_y + h};
  }
  return std::make_shared<const RgbImage>(std::move(img));
}

Figure trajectoryFigure(const ExperimentResults& res, std::size_t m, const World& world,
                        const FigureOptions& options) {
  const std::string map = m < res.spec.maps.size() ? mapStem(res.spec.maps[m]) : world.name;
  // Panels: each strategy's run from the chosen start, then operator runs on this map.
  std::vector<std::pair<std::string, const ExperimentRecord*>> panels;
  for (const auto& s : res.spec.strategies) {
    const ExperimentRecord* found = nullptr;
    for (const auto& r : res.records) {
      if (r.run.map_index == m && r.run.strategy == s &&
          r.run.start_index == options.trajectory_start)
        found = &r;
    }
    panels.emplace_back(s, found);
  }
  for (const auto& r : res.records) {
    if (r.run.map_index == m && r.run.start_index < 0) panels.emplace_back(r.run.strategy, &r);
  }
  const GridGeometry& g = world.truth.geometry();
  // Show the free space and a little around it, not the unknown border of a ROS map.
  const std::vector<double> view =
      freeSpaceExtent(world, std::max(4 * g.resolution, 0.03 * std::max(g.widthM(), g.heightM())));
  const double view_w = view[2] - view[0], view_h = view[3] - view[1];
  const int pw = std::max(160, options.panel_width_px);
  // Plot area width ~ panel minus tick labels and the axis label; height follows the map.
  const double area_w = pw - 75.0;
  const double aspect = view_w > 0 ? view_h / view_w : 1.0;
  const double area_h = std::clamp(area_w * aspect, 100.0, 2.5 * pw);
  const int height = static_cast<int>(area_h + 75.0 + kTitleBandPx);
  Figure fig(static_cast<int>(pw * std::max<std::size_t>(1, panels.size())), height);
  fig.setFontSize(kFontPx);
  const std::string start = std::to_string(options.trajectory_start);
  fig.setTitle(fittingTitle(
      {"Trajectories on " + map + " from start " + start + " (circle: start, square: end)",
       "Trajectories on " + map + ", start " + start, map},
      fig.width()));
  std::vector<double> ext;
  // About two image pixels per screen pixel: enough for the PNG, small enough for the SVG.
  const auto bg =
      truthBackground(world, view, static_cast<int>(2 * std::max(area_w, area_h)), &ext);
  for (std::size_t k = 0; k < panels.size(); ++k) {
    Axes& ax = fig.subplot(1, static_cast<int>(panels.size()), static_cast<int>(k));
    const auto& [id, rec] = panels[k];
    ax.setGrid(false);
    ax.setEqualAspect(true);
    ax.setMargin(0.0);
    ax.setXLimits(view[0], view[2]);
    ax.setYLimits(view[1], view[3]);
    ax.setXLabel("x [m]");
    if (k == 0) ax.setYLabel("y [m]");
    ax.image(bg, ext[0], ext[1], ext[2], ext[3]);
    if (!rec) {
      ax.setTitle(id + ": not run");
      continue;
    }
    const RunResult& r = rec->result;
    std::string t =
        id + ": " + fmt1("%.1f m, %.0f s", r.metrics.path_length_m, r.metrics.exploration_time_s);
    if (!isComplete(r)) t += std::string(" (") + runStatusName(r.status) + ")";
    ax.setTitle(t);
    const PlotColor color = strategyColor(res.spec.strategies, id);
    std::vector<double> x, y;
    x.reserve(r.trajectory.size());
    y.reserve(r.trajectory.size());
    for (const auto& s : r.trajectory) {
      x.push_back(s.pose.x);
      y.push_back(s.pose.y);
    }
    LineStyle ls;
    ls.color = color;
    ls.width_px = 1.6;
    ax.line(x, y, ls);
    MarkerStyle start{rgb8(20, 150, 40), MarkerShape::Circle, 10.0, true, {}};
    ax.scatter({r.start.x}, {r.start.y}, start);
    if (!x.empty()) {
      MarkerStyle end{rgb8(200, 20, 20), MarkerShape::Square, 9.0, true, {}};
      ax.scatter({x.back()}, {y.back()}, end);
    }
  }
  return fig;
}

Figure barFigure(const ExperimentResults& res, BarMetric metric, const FigureOptions& options) {
  const std::size_t n = res.spec.maps.size();
  const auto [rows, cols] = gridFor(n);
  Figure fig(cols * options.subplot_width_px,
             static_cast<int>(rows * options.subplot_height_px + kTitleBandPx));
  fig.setFontSize(kFontPx);
  const bool len = metric == BarMetric::PathLength;
  const std::string what = len ? "Path length" : "Exploration time";
  fig.setTitle(fittingTitle(
      {what + " per strategy: mean ± standard deviation (dots: runs, crosses: not complete)",
       what + ": mean ± std (dots: runs, crosses: not complete)", what + ": mean ± std"},
      fig.width()));
  for (std::size_t m = 0; m < n; ++m) {
    Axes& ax = fig.subplot(rows, cols, static_cast<int>(m));
    const auto strategies = strategiesOnMap(res, m);
    std::size_t runs = 0;
    double top = 0.0;
    for (std::size_t k = 0; k < strategies.size(); ++k) {
      std::vector<double> v, done_x, done_y, cut_x, cut_y;
      for (const auto& r : res.records) {
        if (r.run.map_index != m || r.run.strategy != strategies[k]) continue;
        v.push_back(len ? r.result.metrics.path_length_m : r.result.metrics.exploration_time_s);
      }
      runs += v.size();
      if (v.empty()) continue;
      const Stats s = computeStats(v);
      top = std::max({top, s.mean + s.std, s.max});
      BarStyle bs;
      bs.width = 0.7;
      bs.fill.fill = strategyColor(res.spec.strategies, strategies[k]).withAlpha(0.85);
      bs.fill.edge = rgb8(40, 40, 40);
      bs.fill.edge_width_px = 0.8;
      ax.bars({static_cast<double>(k)}, {s.mean}, {s.std}, bs);
      // The runs themselves, spread across the bar so that equal values stay visible.
      std::size_t j = 0;
      for (const auto& r : res.records) {
        if (r.run.map_index != m || r.run.strategy != strategies[k]) continue;
        const double off =
            v.size() > 1 ? (static_cast<double>(j) / static_cast<double>(v.size() - 1) - 0.5) * 0.4
                         : 0.0;
        const double val =
            len ? r.result.metrics.path_length_m : r.result.metrics.exploration_time_s;
        (isComplete(r.result) ? done_x : cut_x).push_back(static_cast<double>(k) + off);
        (isComplete(r.result) ? done_y : cut_y).push_back(val);
        ++j;
      }
      ax.scatter(done_x, done_y, {rgb8(0, 0, 0, 0.6), MarkerShape::Circle, 5.0, true, {}});
      ax.scatter(cut_x, cut_y, {rgb8(0, 0, 0, 0.8), MarkerShape::Cross, 6.0, true, {}});
    }
    // From zero: a deviation reaching below it says "spread", not "negative length".
    ax.setYLimits(0.0, top > 0.0 ? 1.08 * top : 1.0);
    std::vector<double> pos;
    for (std::size_t k = 0; k < strategies.size(); ++k) pos.push_back(static_cast<double>(k));
    ax.setXTicks(pos, strategies);
    ax.setXLimits(-0.6, static_cast<double>(strategies.size()) - 0.4);
    ax.setTitle(mapStem(res.spec.maps[m]) + " (" + std::to_string(runs) + " runs)");
    ax.setYLabel(len ? "path length [m]" : "exploration time [s]");
  }
  return fig;
}

Figure coverageFigure(const ExperimentResults& res, const FigureOptions& options,
                      CoverageMetric metric) {
  const bool swept = metric == CoverageMetric::Swept;
  const std::size_t n = res.spec.maps.size();
  const auto [rows, cols] = gridFor(n);
  Figure fig(cols * options.subplot_width_px,
             static_cast<int>(rows * options.subplot_height_px + kTitleBandPx));
  fig.setFontSize(kFontPx);
  const std::string what = swept ? "Swept coverage" : "Coverage";
  fig.setTitle(fittingTitle({what + " over time: mean over the starts, band from min to max "
                                    "(an ended run keeps its final coverage)",
                             what + " over time: mean, band from min to max", what + " over time"},
                            fig.width()));
  for (std::size_t m = 0; m < n; ++m) {
    Axes& ax = fig.subplot(rows, cols, static_cast<int>(m));
    const auto strategies = strategiesOnMap(res, m);
    double t_end = 0.0, top = 100.0;
    for (const auto& r : res.records) {
      if (r.run.map_index != m || r.result.timeline.empty()) continue;
      t_end = std::max(t_end, r.result.timeline.back().t);
    }
    if (t_end <= 0.0) t_end = 1.0;
    // A common time grid; each run's coverage is interpolated onto it and held after its end.
    const int kSamples = 300;
    std::vector<double> grid(kSamples + 1);
    for (int i = 0; i <= kSamples; ++i) grid[i] = t_end * i / kSamples;
    for (std::size_t k = 0; k < strategies.size(); ++k) {
      std::vector<std::vector<double>> curves;
      for (const auto& r : res.records) {
        if (r.run.map_index != m || r.run.strategy != strategies[k]) continue;
        const auto& tl = r.result.timeline;
        if (tl.empty()) continue;
        std::vector<double> c(grid.size());
        std::size_t j = 0;
        for (std::size_t i = 0; i < grid.size(); ++i) {
          const double t = grid[i];
          while (j + 1 < tl.size() && tl[j + 1].t <= t) ++j;
          auto cov = [swept](const TimelineSample& x) {
            return swept ? x.swept_coverage : x.coverage;
          };
          double v;
          if (t <= tl.front().t) {
            v = tl.front().t > 0 ? cov(tl.front()) * t / tl.front().t : cov(tl.front());
          } else if (j + 1 >= tl.size()) {
            v = cov(tl.back());
          } else {
            const double a = (t - tl[j].t) / (tl[j + 1].t - tl[j].t);
            v = cov(tl[j]) + a * (cov(tl[j + 1]) - cov(tl[j]));
          }
          c[i] = 100.0 * v;
        }
        curves.push_back(std::move(c));
      }
      if (curves.empty()) continue;
      std::vector<double> mean(grid.size(), 0.0), lo(grid.size()), hi(grid.size());
      for (std::size_t i = 0; i < grid.size(); ++i) {
        lo[i] = std::numeric_limits<double>::infinity();
        hi[i] = -lo[i];
        for (const auto& c : curves) {
          mean[i] += c[i] / static_cast<double>(curves.size());
          lo[i] = std::min(lo[i], c[i]);
          hi[i] = std::max(hi[i], c[i]);
        }
        top = std::max(top, hi[i]);
      }
      const PlotColor color = strategyColor(res.spec.strategies, strategies[k]);
      FillStyle band;
      band.fill = color.withAlpha(0.12);
      ax.band(grid, lo, hi, band);
      LineStyle ls;
      ls.color = color;
      ls.width_px = 1.8;
      ls.label = strategies[k] + ", n = " + std::to_string(curves.size());
      ax.line(grid, mean, ls);
    }
    ax.setXLimits(0.0, t_end);
    ax.setYLimits(0.0, top * 1.04);
    ax.setLegend(LegendPosition::Best);
    ax.setTitle(mapStem(res.spec.maps[m]));
    ax.setXLabel("time [s]");
    ax.setYLabel(swept ? "swept coverage [%]" : "coverage [%]");
  }
  return fig;
}

namespace {

// Saves 'f' as out_dir/stem.png and/or .svg (options) and lists the files in 'written'
// (relative to 'relative_to' when given).
void saveFigure(const Figure& f, const std::string& out_dir, const std::string& stem,
                const FigureOptions& options, const std::string& relative_to,
                std::vector<std::string>& written) {
  for (const char* ext : {".png", ".svg"}) {
    if ((std::string(ext) == ".png" && !options.png) ||
        (std::string(ext) == ".svg" && !options.svg))
      continue;
    const fs::path p = fs::path(out_dir) / (stem + ext);
    f.save(p.string());
    written.push_back(relative_to.empty() ? p.string() : fs::relative(p, relative_to).string());
  }
}

// The figures of one model (one variant's view, or an experiment without variants).
std::vector<std::string> writeModelFigures(const ExperimentResults& res, const std::string& out_dir,
                                           const FigureOptions& options,
                                           const std::string& relative_to) {
  std::error_code ec;
  fs::create_directories(out_dir, ec);
  if (ec) throw InputError(out_dir + ": cannot create the figure directory: " + ec.message());
  std::vector<std::string> written;
  auto save = [&](const Figure& f, const std::string& stem) {
    saveFigure(f, out_dir, stem, options, relative_to, written);
  };
  for (std::size_t m = 0; m < res.spec.maps.size(); ++m) {
    const auto world = loadWorld(res.spec.maps[m], res.spec.config);
    save(trajectoryFigure(res, m, *world, options), "trajectories_" + mapStem(res.spec.maps[m]));
  }
  save(barFigure(res, BarMetric::PathLength, options), "path_length");
  save(barFigure(res, BarMetric::ExplorationTime, options), "exploration_time");
  save(coverageFigure(res, options), "coverage");
  // Runs written before swept coverage existed read it back as the cell coverage.
  bool has_swept = false;
  for (const auto& r : res.records) {
    for (const auto& x : r.result.timeline) has_swept = has_swept || x.swept_coverage != x.coverage;
  }
  if (has_swept) save(coverageFigure(res, options, CoverageMetric::Swept), "swept_coverage");
  return written;
}

// The variants side by side: per map, the strategies as groups and one bar per variant (mean
// ± standard deviation over the starts).
Figure variantBarFigure(const ExperimentResults& res, BarMetric metric,
                        const FigureOptions& options) {
  const std::size_t n = res.spec.maps.size();
  const auto [rows, cols] = gridFor(n);
  Figure fig(cols * options.subplot_width_px,
             static_cast<int>(rows * options.subplot_height_px + kTitleBandPx));
  fig.setFontSize(kFontPx);
  const bool len = metric == BarMetric::PathLength;
  const std::string what = len ? "Path length" : "Exploration time";
  fig.setTitle(fittingTitle({what + " per strategy and variant: mean ± standard deviation",
                             what + " per variant: mean ± std", what},
                            fig.width()));
  for (std::size_t m = 0; m < n; ++m) {
    Axes& ax = fig.subplot(rows, cols, static_cast<int>(m));
    std::vector<BarSeries> series;
    double top = 0.0;
    for (std::size_t v = 0; v < res.spec.variants.size(); ++v) {
      BarSeries bs;
      bs.label = res.spec.variants[v].name;
      for (const auto& s : res.spec.strategies) {
        std::vector<double> x;
        for (const auto& r : res.records) {
          if (r.run.map_index != m || r.run.strategy != s || r.run.start_index < 0 ||
              r.run.variant_index != v)
            continue;
          x.push_back(len ? r.result.metrics.path_length_m : r.result.metrics.exploration_time_s);
        }
        const Stats st = computeStats(x);
        bs.values.push_back(st.mean);
        bs.errors.push_back(st.std);
        top = std::max(top, st.mean + st.std);
      }
      series.push_back(std::move(bs));
    }
    groupedBars(ax, res.spec.strategies, series);
    ax.setYLimits(0.0, top > 0.0 ? 1.4 * top : 1.0);  // room for the legend
    ax.setLegend(LegendPosition::Best);
    ax.setTitle(mapStem(res.spec.maps[m]));
    ax.setYLabel(len ? "path length [m]" : "exploration time [s]");
  }
  return fig;
}

}  // namespace

std::vector<std::string> writeExperimentFigures(const ExperimentResults& res,
                                                const std::string& out_dir,
                                                const FigureOptions& options,
                                                const std::string& relative_to) {
  if (!res.spec.namedVariants()) return writeModelFigures(res, out_dir, options, relative_to);
  std::vector<std::string> written;
  for (std::size_t v = 0; v < res.spec.variants.size(); ++v) {
    const auto files = writeModelFigures(variantResults(res, v),
                                         (fs::path(out_dir) / res.spec.variants[v].name).string(),
                                         options, relative_to);
    written.insert(written.end(), files.begin(), files.end());
  }
  saveFigure(variantBarFigure(res, BarMetric::PathLength, options), out_dir, "variants_path_length",
             options, relative_to, written);
  saveFigure(variantBarFigure(res, BarMetric::ExplorationTime, options), out_dir,
             "variants_exploration_time", options, relative_to, written);
  return written;
}

}  // namespace exsim
