// The experiment figures: map background (occupied wins, extents), and every figure file of
// a synthetic experiment decoded (PNG) or parsed (SVG) and checked for size and content.

#include "render/figures.h"

#include <gtest/gtest.h>
#include <stdlib.h>

#include <filesystem>
#include <set>
#include <string>

#include "render/figure_files.h"
#include "sim/simulation.h"
#include "support/temp_dir.h"

namespace exsim {
namespace {

namespace fs = std::filesystem;

// Each test's scratch directory.
struct FiguresTempDir : exsim_test::TempDir {
  FiguresTempDir() : exsim_test::TempDir("exsim_figures") {}
};

// A 10 x 6 world at 0.5 m (origin (-1, 2)): occupied except a free block at columns 2..5,
// rows 1..3, with one occupied cell (4, 2) inside it.
std::shared_ptr<const World> blockWorld() {
  GridGeometry g;
  g.resolution = 0.5;
  g.origin_x = -1.0;
  g.origin_y = 2.0;
  g.width = 10;
  g.height = 6;
  TruthMap t(g, CellState::Occupied);
  for (int y = 1; y <= 3; ++y) {
    for (int x = 2; x <= 5; ++x) t.at({x, y}) = CellState::Free;
  }
  t.at({4, 2}) = CellState::Occupied;
  return World::prepare("block", "test", std::move(t));
}

TEST(FigureBackground, FreeSpaceExtentHoldsEveryFreeCell) {
  const auto w = blockWorld();
  // Free cells span x in [-1 + 2*0.5, -1 + 6*0.5] = [0, 2], y in [2.5, 4].
  std::vector<double> e = freeSpaceExtent(*w, 0.0);
  ASSERT_EQ(e.size(), 4u);
  EXPECT_DOUBLE_EQ(e[0], 0.0);
  EXPECT_DOUBLE_EQ(e[1], 2.5);
  EXPECT_DOUBLE_EQ(e[2], 2.0);
  EXPECT_DOUBLE_EQ(e[3], 4.0);
  // A margin grows it, clipped to the grid [-1, 4] x [2, 5].
  e = freeSpaceExtent(*w, 1.25);
  EXPECT_DOUBLE_EQ(e[0], -1.0);
  EXPECT_DOUBLE_EQ(e[1], 2.0);
  EXPECT_DOUBLE_EQ(e[2], 3.25);
  EXPECT_DOUBLE_EQ(e[3], 5.0);
}

TEST(FigureBackground, OccupiedWinsWhenShrunk) {
  const auto w = blockWorld();
  // The view of the free block (4 x 3 cells) at one pixel per cell: the lone occupied cell
  // (4, 2) is pixel (2, 1) (row 0 at the top = grid row 3).
  std::vector<double> ext;
  auto img = truthBackground(*w, freeSpaceExtent(*w, 0.0), 100, &ext);
  ASSERT_EQ(img->width(), 4);
  ASSERT_EQ(img->height(), 3);
  EXPECT_EQ(img->at(2, 1), (Rgb{105, 105, 105}));
  EXPECT_EQ(img->at(0, 0), (Rgb{255, 255, 255}));
  EXPECT_EQ(img->at(3, 2), (Rgb{255, 255, 255}));
  EXPECT_DOUBLE_EQ(ext[0], 0.0);
  EXPECT_DOUBLE_EQ(ext[1], 2.5);
  EXPECT_DOUBLE_EQ(ext[2], 2.0);
  EXPECT_DOUBLE_EQ(ext[3], 4.0);
  // Two cells per pixel: 2 x 2 pixels; the pixel holding (4, 2) is occupied, the others
  // hold only free cells (row 3 and the free cells of columns 2..3 and 5 in rows 1..2).
  img = truthBackground(*w, freeSpaceExtent(*w, 0.0), 2, &ext);
  ASSERT_EQ(img->width(), 2);
  ASSERT_EQ(img->height(), 2);
  // Grid rows 1..2 are the bottom pixel row; columns 4..5 the right pixel column.
  EXPECT_EQ(img->at(1, 1), (Rgb{105, 105, 105}));
  EXPECT_EQ(img->at(0, 1), (Rgb{255, 255, 255}));
  EXPECT_EQ(img->at(0, 0), (Rgb{255, 255, 255}));
  // The picture covers 2 x 2 pixels of 2 cells: 2 m x 2 m from the view's corner.
  EXPECT_DOUBLE_EQ(ext[2] - ext[0], 2.0);
  EXPECT_DOUBLE_EQ(ext[3] - ext[1], 2.0);
}

// Two bundled maps x 3 starts x the four strategies, plus one operator run, with straight
// trajectories and linear coverage timelines.
ExperimentResults syntheticExperiment(const std::string& dir) {
  ExperimentResults res;
  res.dir = dir;
  res.spec.maps = {"lse-arena", "nav2-empty-room"};
  res.spec.starts = 3;
  res.spec.strategies = {"ssrg", "srg", "crs", "cr"};
  auto add = [&](std::size_t m, const std::string& id, int start, double len, double time,
                 Pose2 from, Pose2 to) {
    ExperimentRecord rec;
    rec.run.index = res.records.size();
    rec.run.map_index = m;
    rec.run.map = res.spec.maps[m];
    rec.run.strategy = id;
    rec.run.start_index = start;
    RunResult& r = rec.result;
    r.status = id == "cr" && start == 2 ? RunStatus::Timeout : RunStatus::Complete;
    r.start = from;
    r.metrics.path_length_m = len;
    r.metrics.exploration_time_s = time;
    for (int i = 0; i <= 20; ++i) {
      const double a = i / 20.0;
      TrajectorySample s;
      s.t = a * time;
      s.pose = {from.x + a * (to.x - from.x), from.y + a * (to.y - from.y), 0.0};
      r.trajectory.push_back(s);
      r.timeline.push_back({a * time, a * len, 0.0, 0.9 * a, 0, 0.95 * a});
    }
    res.records.push_back(rec);
    res.shapes.push_back({});
  };
  for (std::size_t m = 0; m < 2; ++m) {
    const Pose2 a = m == 0 ? Pose2{1.0, 1.0, 0} : Pose2{-5.0, -5.0, 0};
    const Pose2 b = m == 0 ? Pose2{3.0, 1.0, 0} : Pose2{5.0, -5.0, 0};
    for (int s = 0; s < 3; ++s) {
      int k = 0;
      for (const std::string id : {"ssrg", "srg", "crs", "cr"}) {
        add(m, id, s, 2.0 + k + s, 20.0 + 5 * k + s, a, b);
        ++k;
      }
    }
  }
  add(0, "operator", -1, 3.0, 40.0, {1.0, 2.0, 0}, {3.0, 2.0, 0});
  return res;
}

TEST(Figures, EveryFileDecodesWithItsSizeAndContent) {
  FiguresTempDir dir;
  const ExperimentResults res = syntheticExperiment(dir.path().string());
  const auto files =
      writeExperimentFigures(res, (dir.path() / "figures").string(), {}, dir.path().string());
  const std::set<std::string> got(files.begin(), files.end());
  const std::set<std::string> want = {"figures/trajectories_lse-arena.png",
                                      "figures/trajectories_lse-arena.svg",
                                      "figures/trajectories_nav2-empty-room.png",
                                      "figures/trajectories_nav2-empty-room.svg",
                                      "figures/path_length.png",
                                      "figures/path_length.svg",
                                      "figures/exploration_time.png",
                                      "figures/exploration_time.svg",
                                      "figures/coverage.png",
                                      "figures/coverage.svg",
                                      "figures/swept_coverage.png",
                                      "figures/swept_coverage.svg"};
  EXPECT_EQ(got, want);

  const FigureOptions o;
  // Two maps: one row of two subplots under the title band (2.8 x the 12 px font).
  const int grid_w = 2 * o.subplot_width_px;
  const int grid_h = o.subplot_height_px + static_cast<int>(2.8 * 12.0);
  for (const auto& f : want) {
    const std::string path = (dir.path() / f).string();
    if (fs::path(f).extension() == ".svg") {
      std::string root;
      EXPECT_EQ(test::checkXml(test::readFile(path), "svg", &root), "") << f;
      continue;
    }
    const test::DecodedPng png = test::decodePng(path);
    ASSERT_TRUE(png.ok) << f << ": " << png.error;
    EXPECT_GT(test::distinctColours(png), 20u) << f;  // not a single colour
    if (f.find("trajectories_") == std::string::npos) {
      EXPECT_EQ(png.width, grid_w) << f;
      EXPECT_EQ(png.height, grid_h) << f;
    }
  }

  // Trajectories: four strategy panels (plus the operator's on lse-arena) of 460 px.
  const auto lse = test::decodePng((dir.path() / "figures/trajectories_lse-arena.png").string());
  EXPECT_EQ(lse.width, 5 * o.panel_width_px);
  const auto room =
      test::decodePng((dir.path() / "figures/trajectories_nav2-empty-room.png").string());
  EXPECT_EQ(room.width, 4 * o.panel_width_px);
  // Each strategy's line in its own colour inside its own panel, walls in grey.
  for (int k = 0; k < 4; ++k) {
    const PlotColor c = strategyColor(res.spec.strategies, res.spec.strategies[k]);
    const int r = static_cast<int>(c.r * 255 + 0.5), g = static_cast<int>(c.g * 255 + 0.5),
              b = static_cast<int>(c.b * 255 + 0.5);
    const int x0 = k * o.panel_width_px, x1 = x0 + o.panel_width_px;
    EXPECT_GT(test::countNear(lse, r, g, b, 30, x0, 0, x1, lse.height), 20u) << k;
    // ... and not in the neighbouring panel (blue and orange: far from the markers' colours).
    if (k < 2) {
      const int nx0 = (k + 1) * o.panel_width_px;
      EXPECT_EQ(test::countNear(lse, r, g, b, 30, nx0, 0, nx0 + o.panel_width_px, lse.height), 0u)
          << k;
    }
  }
  EXPECT_GT(test::countNear(lse, 105, 105, 105, 2), 100u);

  // Bars: each strategy's colour at 85% over white fills its bar.
  const auto bars = test::decodePng((dir.path() / "figures/path_length.png").string());
  for (const auto& id : res.spec.strategies) {
    const PlotColor c = strategyColor(res.spec.strategies, id);
    auto blend = [](double v) { return static_cast<int>((0.85 * v + 0.15) * 255 + 0.5); };
    EXPECT_GT(test::countNear(bars, blend(c.r), blend(c.g), blend(c.b), 3), 200u) << id;
  }
  // The operator's bar (grey) on lse-arena, the left subplot only.
  // (Anti-aliased text has a few such greys everywhere; the bar has thousands.)
  const std::size_t left =
      test::countNear(bars, 115, 115, 115, 3, 0, 0, o.subplot_width_px, bars.height);
  const std::size_t right =
      test::countNear(bars, 115, 115, 115, 3, o.subplot_width_px, 0, bars.width, bars.height);
  EXPECT_GT(left, right + 1000);
}

TEST(Figures, ColoursAreStablePerStrategy) {
  const std::vector<std::string> ids = {"ssrg", "srg", "crs", "cr"};
  EXPECT_EQ(strategyColor(ids, "ssrg"), paletteColor(0));
  EXPECT_EQ(strategyColor(ids, "cr"), paletteColor(3));
  EXPECT_EQ(strategyColor(ids, "operator"), rgb8(90, 90, 90));
  EXPECT_EQ(strategyColor(ids, "mine"), paletteColor(4));
}

TEST(FigureFiles, XmlCheckerCatchesBrokenFiles) {
  EXPECT_EQ(test::checkXml("<?xml version=\"1.0\"?><svg a=\"x>y\"><g><path/></g></svg>", "svg"),
            "");
  EXPECT_NE(test::checkXml("<svg><g></svg>", "svg"), "");
  EXPECT_NE(test::checkXml("<svg><g>", "svg"), "");
  EXPECT_NE(test::checkXml("<html></html>", "svg"), "");
  EXPECT_NE(test::checkXml("<svg></svg><svg></svg>", "svg"), "");
}

}  // namespace
}  // namespace exsim
