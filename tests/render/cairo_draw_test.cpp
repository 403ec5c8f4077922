// The Cairo DebugDraw: raster placement (row 0 at the bottom), block shrinking with dark
// cells winning, the world-to-pixel transform, and drawn shapes at known pixels.

#include "render/cairo_draw.h"

#include <gtest/gtest.h>

namespace exsim {
namespace {

constexpr DebugColor kWhite{255, 255, 255, 255};
constexpr DebugColor kRed{255, 0, 0, 255};
constexpr DebugColor kBlue{0, 0, 255, 255};
constexpr DebugColor kBlack{10, 10, 10, 255};

TEST(ShrinkRaster, DarkWinsElseTheMean) {
  // 5 x 3 cells (row 0 at the bottom), blocks of 2: 3 x 2 output blocks, the last column and
  // row partial.
  std::vector<DebugColor> px(15, kWhite);
  px[1 * 5 + 1] = kBlack;                // cell (1, 1): block (0, 0)
  px[0 * 5 + 2] = {100, 100, 100, 255};  // cell (2, 0): block (1, 0), with three whites
  px[2 * 5 + 4] = kRed;                  // cell (4, 2): block (2, 1), alone in it
  int w = 0, h = 0;
  const auto out = shrinkRaster(px, 5, 3, 2, &w, &h);
  ASSERT_EQ(w, 3);
  ASSERT_EQ(h, 2);
  EXPECT_EQ(out[0].r, 10);  // dark wins over three whites
  // (100 + 3 * 255) / 4 = 216.25 -> 216
  EXPECT_EQ(out[1].r, 216);
  EXPECT_EQ(out[1].g, 216);
  EXPECT_EQ(out[2].r, 255);  // block (2, 0): cells (4, 0), (4, 1), white
  EXPECT_EQ(out[3 + 2].r, 255);
  EXPECT_EQ(out[3 + 2].g, 0);  // the red cell alone is its block's mean
  // Block 1 is the identity.
  const auto same = shrinkRaster(px, 5, 3, 1, &w, &h);
  EXPECT_EQ(w, 5);
  EXPECT_EQ(same[1 * 5 + 1].r, 10);
  EXPECT_EQ(same[2 * 5 + 4].g, 0);
}

TEST(CairoDraw, RasterRowZeroIsAtTheBottom) {
  // A 4 x 2 m world at 1 m per cell, 10 px per metre, in a 40 x 20 frame.
  GridGeometry g;
  g.resolution = 1.0;
  g.width = 4;
  g.height = 2;
  CairoDraw d(40, 20, {0, 0, 4, 2});
  EXPECT_DOUBLE_EQ(d.scale(), 10.0);
  EXPECT_DOUBLE_EQ(d.toPixel({0, 0}).x, 0.0);
  EXPECT_DOUBLE_EQ(d.toPixel({0, 0}).y, 20.0);
  EXPECT_DOUBLE_EQ(d.toPixel({4, 2}).x, 40.0);
  EXPECT_DOUBLE_EQ(d.toPixel({4, 2}).y, 0.0);
  std::vector<DebugColor> px(8, kWhite);
  px[0] = kRed;           // cell (0, 0): bottom left
  px[1 * 4 + 3] = kBlue;  // cell (3, 1): top right
  d.clear({0, 0, 0, 255});
  d.raster(g, px, 1);
  const RgbImage img = d.image();
  EXPECT_EQ(img.at(5, 15), (Rgb{255, 0, 0}));
  EXPECT_EQ(img.at(35, 5), (Rgb{0, 0, 255}));
  EXPECT_EQ(img.at(5, 5), (Rgb{255, 255, 255}));
  EXPECT_EQ(img.at(35, 15), (Rgb{255, 255, 255}));
  std::vector<std::uint8_t> rgb;
  d.copyRgb(rgb);
  ASSERT_EQ(rgb.size(), 40u * 20u * 3u);
  EXPECT_EQ(rgb[(15 * 40 + 5) * 3 + 0], 255);
  EXPECT_EQ(rgb[(15 * 40 + 5) * 3 + 2], 0);
}

TEST(CairoDraw, BigRastersShrinkWithWallsKept) {
  // 4 x 2 m at 0.1 m (40 x 20 cells) into 20 x 10 px: 0.5 px per cell, blocks of 2 cells.
  GridGeometry g;
  g.resolution = 0.1;
  g.width = 40;
  g.height = 20;
  std::vector<DebugColor> px(g.size(), kWhite);
  px[0] = kBlack;             // one wall cell in the bottom-left block
  px[19 * 40 + 39] = kBlack;  // and one in the top-right block
  CairoDraw d(20, 10, {0, 0, 4, 2});
  d.raster(g, px, 7);
  RgbImage img = d.image();
  EXPECT_EQ(img.at(0, 9), (Rgb{10, 10, 10}));
  EXPECT_EQ(img.at(19, 0), (Rgb{10, 10, 10}));
  EXPECT_EQ(img.at(10, 5), (Rgb{255, 255, 255}));
  // The same version is not converted again: changing the pixels alone changes nothing.
  px[0] = kWhite;
  d.raster(g, px, 7);
  EXPECT_EQ(d.image().at(0, 9), (Rgb{10, 10, 10}));
  d.raster(g, px, 8);
  EXPECT_EQ(d.image().at(0, 9), (Rgb{255, 255, 255}));
}

TEST(CairoDraw, ShapesLandWhereTheWorldSaysAndOverlayIsDrawn) {
  CairoDraw d(100, 50, {0, 0, 10, 5});  // 10 px per metre, no letterbox
  d.clear(kWhite);
  d.circle({2.0, 2.5}, 0.5, kRed, true);              // centre pixel (20, 25), radius 5 px
  d.polyline({{5.0, 1.0}, {9.0, 1.0}}, kBlue, 3.0f);  // row 40, columns 50..90
  d.points({{8.0, 4.0}}, kBlack, 4.0f);               // pixel (80, 10)
  const RgbImage img = d.image();
  EXPECT_EQ(img.at(20, 25), (Rgb{255, 0, 0}));
  EXPECT_EQ(img.at(20, 33), (Rgb{255, 255, 255}));  // outside the circle
  EXPECT_EQ(img.at(70, 40), (Rgb{0, 0, 255}));
  EXPECT_EQ(img.at(70, 45), (Rgb{255, 255, 255}));
  EXPECT_EQ(img.at(80, 10), (Rgb{10, 10, 10}));
  // Letterboxing: a 10 x 5 m view in a square frame is centred vertically.
  CairoDraw sq(100, 100, {0, 0, 10, 5});
  EXPECT_DOUBLE_EQ(sq.toPixel({0, 0}).y, 75.0);
  EXPECT_DOUBLE_EQ(sq.toPixel({0, 5}).y, 25.0);
  // The overlay box darkens the top-left corner with text.
  d.clear(kWhite);
  d.overlayText({"t = 1.0 s"}, 12.0);
  const RgbImage o = d.image();
  int dark = 0;
  for (int y = 0; y < 20; ++y) {
    for (int x = 0; x < 60; ++x) dark += o.at(x, y).r < 128;
  }
  EXPECT_GT(dark, 10);
}

}  // namespace
}  // namespace exsim
