#include "render/plot.h"

#include <gtest/gtest.h>

#include <unistd.h>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "grid/error.h"

namespace exsim {
namespace {

namespace fs = std::filesystem;

TEST(NiceTicks, OneTwoFiveSteps) {
  EXPECT_EQ(niceTicks(0.0, 10.0, 5), (std::vector<double>{0, 2, 4, 6, 8, 10}));
  EXPECT_EQ(niceTicks(0.0, 1.0, 4), (std::vector<double>{0, 0.25, 0.5, 0.75, 1.0}));
  EXPECT_EQ(niceTicks(-1.05, 1.05, 5), (std::vector<double>{-1.0, -0.5, 0.0, 0.5, 1.0}));
  const auto t = niceTicks(3.2, 1234.0, 6);  // step 250
  ASSERT_EQ(t.size(), 4u);
  EXPECT_DOUBLE_EQ(t.front(), 250.0);
  EXPECT_DOUBLE_EQ(t.back(), 1000.0);
  EXPECT_EQ(niceTicks(2.0, 2.0), (std::vector<double>{2.0}));
  EXPECT_TRUE(niceTicks(0.0, NAN).empty());
  for (double v : niceTicks(-0.3, 0.3, 6)) EXPECT_FALSE(std::signbit(v) && v == 0.0);  // no "-0"
}

TEST(NiceTicks, LabelsHaveJustEnoughDecimals) {
  EXPECT_EQ(formatTick(0.25, 0.25), "0.25");
  EXPECT_EQ(formatTick(2.0, 0.5), "2.0");
  EXPECT_EQ(formatTick(1000.0, 500.0), "1000");
  EXPECT_EQ(formatTick(-1e-17, 0.1), "0.0");
  EXPECT_EQ(formatTick(3e6, 1e6), "3e+06");
}

int countColor(const RgbImage& img, Rgb c, int* x0 = nullptr, int* x1 = nullptr, int* y0 = nullptr,
               int* y1 = nullptr) {
  int n = 0, ax = img.width(), bx = -1, ay = img.height(), by = -1;
  for (int y = 0; y < img.height(); ++y) {
    for (int x = 0; x < img.width(); ++x) {
      const Rgb p = img.at(x, y);
      if (std::abs(p.r - c.r) < 8 && std::abs(p.g - c.g) < 8 && std::abs(p.b - c.b) < 8) {
        ++n;
        ax = std::min(ax, x), bx = std::max(bx, x), ay = std::min(ay, y), by = std::max(by, y);
      }
    }
  }
  if (x0) *x0 = ax, *x1 = bx, *y0 = ay, *y1 = by;
  return n;
}

TEST(Figure, EqualAspectKeepsCirclesRound) {
  Figure fig(800, 400);
  Axes& ax = fig.subplot(1, 1, 0);
  ax.setEqualAspect(true);
  ax.circle(0.0, 0.0, 1.0, {rgb8(255, 0, 0), {}, 0.0});
  ax.line({-5.0, 5.0}, {0.0, 0.0}, {rgb8(0, 0, 255, 0.0), 1.0});  // widens the x range only
  const RgbImage img = fig.toImage();
  int x0, x1, y0, y1;
  ASSERT_GT(countColor(img, {255, 0, 0}, &x0, &x1, &y0, &y1), 100);
  EXPECT_NEAR(x1 - x0, y1 - y0, 2);
  // Without equal aspect the same circle is stretched to the wide axes.
  Figure g(800, 400);
  Axes& b = g.subplot(1, 1, 0);
  b.circle(0.0, 0.0, 1.0, {rgb8(255, 0, 0), {}, 0.0});
  b.setXLimits(-5, 5);
  b.setYLimits(-1.1, 1.1);
  countColor(g.toImage(), {255, 0, 0}, &x0, &x1, &y0, &y1);
  EXPECT_LT(x1 - x0, y1 - y0);
}

TEST(Figure, FixedLimitsPlaceDataWhereExpected) {
  // A bar from 0 to 10 on [0, 10] fills the plot area's full height; one to 5, the lower half.
  Figure fig(400, 400);
  Axes& ax = fig.subplot(1, 1, 0);
  ax.setXLimits(0, 4);
  ax.setYLimits(0, 10);
  BarStyle red;
  red.fill = {rgb8(255, 0, 0), {}, 0.0};
  BarStyle green;
  green.fill = {rgb8(0, 200, 0), {}, 0.0};
  ax.bars({1.0}, {10.0}, {}, red);
  ax.bars({3.0}, {5.0}, {}, green);
  const RgbImage img = fig.toImage();
  int rx0, rx1, ry0, ry1, gx0, gx1, gy0, gy1;
  ASSERT_GT(countColor(img, {255, 0, 0}, &rx0, &rx1, &ry0, &ry1), 100);
  ASSERT_GT(countColor(img, {0, 200, 0}, &gx0, &gx1, &gy0, &gy1), 100);
  EXPECT_NEAR(ry1, gy1, 1);                      // same baseline
  EXPECT_NEAR(gy1 - gy0, 0.5 * (ry1 - ry0), 2);  // half the height
  EXPECT_NEAR(rx1 - rx0, gx1 - gx0, 1);          // same width
  // Centres 2 units apart, bars 0.8 units wide: 2.5 bar widths.
  EXPECT_NEAR(0.5 * ((gx0 + gx1) - (rx0 + rx1)) / (gx1 - gx0 + 1), 2.5, 0.05);
}

TEST(Figure, GroupedBarsLegendAndFormats) {
  Figure fig(640, 420);
  fig.setTitle("Path length per map");
  Axes& ax = fig.subplot(1, 1, 0);
  ax.setYLabel("path length [m]");
  groupedBars(ax, {"simple", "office"}, {{"ssrg", {10, 20}, {1, 2}}, {"cr", {12, 25}, {2, 3}}});
  ax.band({0, 1}, {1, 2}, {3, 4}, {rgb8(0, 0, 0, 0.1), {}, 0.0, "band"});
  ax.scatter({0.5}, {5}, {rgb8(10, 10, 10), MarkerShape::Triangle, 8, true, "point"});
  const RgbImage img = fig.toImage();
  const PlotColor c0 = paletteColor(0), c1 = paletteColor(1);
  auto px = [](const PlotColor& c) {
    return Rgb{static_cast<std::uint8_t>(std::lround(c.r * 255)),
               static_cast<std::uint8_t>(std::lround(c.g * 255)),
               static_cast<std::uint8_t>(std::lround(c.b * 255))};
  };
  EXPECT_GT(countColor(img, px(c0)), 500);
  EXPECT_GT(countColor(img, px(c1)), 500);

  const fs::path d = fs::temp_directory_path() / ("exsim_plot_test_" + std::to_string(::getpid()));
  fs::create_directories(d);
  fig.save((d / "f.png").string());
  fig.save((d / "f.svg").string());
  fig.save((d / "f.pdf").string());
  std::ifstream png(d / "f.png", std::ios::binary);
  std::string sig(8, '\0');
  png.read(sig.data(), 8);
  EXPECT_EQ(sig.substr(1, 3), "PNG");
  // IHDR width and height, big-endian at bytes 16..23.
  unsigned char ihdr[16];
  png.read(reinterpret_cast<char*>(ihdr), 16);
  EXPECT_EQ((ihdr[8] << 24) | (ihdr[9] << 16) | (ihdr[10] << 8) | ihdr[11], 640);
  EXPECT_EQ((ihdr[12] << 24) | (ihdr[13] << 16) | (ihdr[14] << 8) | ihdr[15], 420);
  std::ifstream svg(d / "f.svg");
  std::string text((std::istreambuf_iterator<char>(svg)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("<svg"), std::string::npos);
  std::ifstream pdf(d / "f.pdf", std::ios::binary);
  std::string head(4, '\0');
  pdf.read(head.data(), 4);
  EXPECT_EQ(head, "%PDF");
  for (const char* f : {"f.png.tmp", "f.svg.tmp", "f.pdf.tmp"}) EXPECT_FALSE(fs::exists(d / f));
  // Failures are InputErrors and leave nothing behind.
  EXPECT_THROW(fig.save((d / "f.gif").string()), InputError);
  EXPECT_THROW(fig.save((d / "missing" / "f.png").string()), InputError);
  EXPECT_THROW(fig.save((d / "missing" / "f.svg").string()), InputError);
  EXPECT_FALSE(fs::exists(d / "missing"));
  fs::remove_all(d);
}

TEST(Figure, NanBreaksALineAndEmptyAxesDraw) {
  Figure fig(300, 200);
  Axes& ax = fig.subplot(1, 2, 0);
  ax.line({0, 1, NAN, 2, 3}, {0, 1, NAN, 1, 0}, {rgb8(255, 0, 0), 2.0});
  fig.subplot(1, 2, 1);  // nothing in it
  EXPECT_GT(countColor(fig.toImage(), {255, 0, 0}), 20);
  const std::vector<double> lim = ax.limits();
  EXPECT_LT(lim[0], 0.0);
  EXPECT_GT(lim[1], 3.0);
}

}  // namespace
}  // namespace exsim
