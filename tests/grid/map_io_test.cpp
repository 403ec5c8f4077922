#include "grid/map_io.h"

#include <gtest/gtest.h>

#include <cmath>

#include "grid/map_test_util.h"
#include "grid/raster_image.h"

namespace exsim {
namespace {

using test::TempDir;
using test::writeFile;

constexpr CellState F = CellState::Free;
constexpr CellState O = CellState::Occupied;
constexpr CellState U = CellState::Unknown;

// The cells of a map row by row from the TOP (as one reads the image), for comparison with
// hand-written expectations.
std::vector<CellState> topDown(const Grid<CellState>& g) {
  std::vector<CellState> out;
  for (int y = g.height() - 1; y >= 0; --y) {
    for (int x = 0; x < g.width(); ++x) out.push_back(g.at({x, y}));
  }
  return out;
}

RawMap loadPgmWithYaml(const TempDir& dir, const std::string& pgm, const std::string& yaml) {
  writeFile(dir.file("m.pgm"), pgm);
  writeFile(dir.file("m.yaml"), yaml);
  return loadRosMap(dir.file("m.yaml"));
}

TEST(RosMap, TrinaryThresholdsAreStrictAndRowZeroIsTheTop) {
  TempDir dir;
  // occ = (255 - v) / 255: 0 -> 1, 89 -> 0.6510 (> 0.65), 90 -> 0.6471, 205 -> 0.19608
  // (not < 0.196), 206 -> 0.19216, 255 -> 0.
  const RawMap m = loadPgmWithYaml(dir, test::pgmBytes(3, 2, 255, {0, 89, 90, 205, 206, 255}),
                                   test::rosYaml("m.pgm"));
  EXPECT_EQ(m.geometry.width, 3);
  EXPECT_EQ(m.geometry.height, 2);
  EXPECT_EQ(m.geometry.resolution, 0.05);
  EXPECT_EQ(topDown(m.cells), (std::vector<CellState>{O, O, U, U, F, F}));
  // Image row 0 (the top) is grid row 1.
  EXPECT_EQ(m.cells.at({0, 1}), O);
  EXPECT_EQ(m.cells.at({0, 0}), U);
}

TEST(RosMap, ThresholdEqualityIsNeitherFreeNorOccupied) {
  TempDir dir;
  // maxval 1000: 350 gives occ exactly 0.65, 804 exactly 0.196; both stay unknown.
  const RawMap m = loadPgmWithYaml(dir, test::pgmBytes(4, 1, 1000, {349, 350, 804, 805}),
                                   test::rosYaml("m.pgm"));
  EXPECT_EQ(topDown(m.cells), (std::vector<CellState>{O, U, U, F}));
}

TEST(RosMap, NegateSwapsDarkAndLight) {
  TempDir dir;
  // negate: occ = v / 255: 0 -> 0 free, 49 -> 0.192 free, 50 -> 0.19608 unknown,
  // 165 -> 0.647 unknown, 166 -> 0.651 occupied, 255 occupied.
  const RawMap m = loadPgmWithYaml(dir, test::pgmBytes(6, 1, 255, {0, 49, 50, 165, 166, 255}),
                                   test::rosYaml("m.pgm", "", 0.65, 0.196, 1));
  EXPECT_EQ(topDown(m.cells), (std::vector<CellState>{F, F, U, U, O, O}));
}

TEST(RosMap, ScaleModeMakesInBetweenShadesAndTranslucentPixelsUnknown) {
  TempDir dir;
  // Gray + alpha PNG. Scale: any alpha below 255 is unknown; opaque pixels as trinary.
  test::writeTestPng(dir.file("m.png"), 4, 1, PNG_COLOR_TYPE_GRAY_ALPHA, 8,
                     {0, 255, 150, 255, 255, 255, 0, 254});
  writeFile(dir.file("m.yaml"), test::rosYaml("m.png", "mode: scale\n"));
  EXPECT_EQ(topDown(loadRosMap(dir.file("m.yaml")).cells), (std::vector<CellState>{O, U, F, U}));
  // The same image in trinary mode averages alpha in as a fourth channel (nav2):
  // (0,254): shade 254/1020 = 0.249, occ 0.751 -> occupied.
  writeFile(dir.file("t.yaml"), test::rosYaml("m.png", "mode: trinary\n"));
  EXPECT_EQ(topDown(loadRosMap(dir.file("t.yaml")).cells), (std::vector<CellState>{O, U, F, O}));
}

TEST(RosMap, RawModeReadsPercentagesLikeMapSaver) {
  TempDir dir;
  // Raw: the value is the occupancy percentage; <= rint(0.196 * 100) = 20 free,
  // >= rint(0.65 * 100) = 65 occupied, > 100 unknown. negate does not apply (nav2).
  const RawMap m =
      loadPgmWithYaml(dir, test::pgmBytes(8, 1, 255, {0, 20, 21, 64, 65, 100, 101, 255}),
                      test::rosYaml("m.pgm", "mode: raw\n", 0.65, 0.196, 1));
  EXPECT_EQ(topDown(m.cells), (std::vector<CellState>{F, F, U, U, O, O, U, U}));
}

TEST(RosMap, SixteenBitPgm) {
  TempDir dir;
  // 205 * 257 = 52685 is the 16-bit 205-gray (unknown); 52942 = 206 * 257 is free.
  const RawMap m = loadPgmWithYaml(dir, test::pgmBytes(2, 2, 65535, {0, 65535, 52685, 52942}),
                                   test::rosYaml("m.pgm"));
  EXPECT_EQ(topDown(m.cells), (std::vector<CellState>{O, F, U, F}));
}

TEST(RosMap, AsciiPgmWithComments) {
  TempDir dir;
  const RawMap m = loadPgmWithYaml(dir, "P2\n# a comment\n3 1 # inline\n255\n0 205\n254\n",
                                   test::rosYaml("m.pgm"));
  EXPECT_EQ(topDown(m.cells), (std::vector<CellState>{O, U, F}));
}

TEST(RosMap, PngColourTypesAndDepths) {
  TempDir dir;
  writeFile(dir.file("m.yaml"), test::rosYaml("m.png"));
  const auto load = [&] { return topDown(loadRosMap(dir.file("m.yaml")).cells); };
  // Gray 8: as the PGM case.
  test::writeTestPng(dir.file("m.png"), 3, 1, PNG_COLOR_TYPE_GRAY, 8, {0, 205, 254});
  EXPECT_EQ(load(), (std::vector<CellState>{O, U, F}));
  // Gray 16.
  test::writeTestPng(dir.file("m.png"), 3, 1, PNG_COLOR_TYPE_GRAY, 16, {0, 52685, 65535});
  EXPECT_EQ(load(), (std::vector<CellState>{O, U, F}));
  // RGB: shade is the channel mean. (255,0,0): 85 -> occ 0.667 occupied;
  // (0,255,255): 170 -> 0.333 unknown; (255,255,250): 253.3 -> 0.0065 free.
  test::writeTestPng(dir.file("m.png"), 3, 1, PNG_COLOR_TYPE_RGB, 8,
                     {255, 0, 0, 0, 255, 255, 255, 255, 250});
  EXPECT_EQ(load(), (std::vector<CellState>{O, U, F}));
  // RGBA (trinary, alpha averaged in): opaque white free; transparent white
  // (765/1020 = 0.75, occ 0.25) unknown; transparent black occupied.
  test::writeTestPng(dir.file("m.png"), 3, 1, PNG_COLOR_TYPE_RGBA, 8,
                     {255, 255, 255, 255, 255, 255, 255, 0, 0, 0, 0, 0});
  EXPECT_EQ(load(), (std::vector<CellState>{F, U, O}));
  // RGBA 16-bit.
  test::writeTestPng(dir.file("m.png"), 2, 1, PNG_COLOR_TYPE_RGBA, 16,
                     {65535, 65535, 65535, 65535, 0, 0, 0, 65535});
  EXPECT_EQ(load(), (std::vector<CellState>{F, O}));
}

TEST(RosMap, OriginImagePathAndYawAreRead) {
  TempDir dir;
  std::filesystem::create_directory(dir.file("img"));
  writeFile(dir.file("img/a.pgm"), test::pgmBytes(2, 1, 255, {0, 254}));
  writeFile(dir.file("m.yaml"),
            "image: img/a.pgm\nresolution: 0.025\norigin: [-1.5, 2.25, 0.5]\nnegate: false\n"
            "occupied_thresh: 0.65\nfree_thresh: 0.196\n");
  const RawMap m = loadRosMap(dir.file("m.yaml"));
  EXPECT_EQ(m.geometry.origin_x, -1.5);
  EXPECT_EQ(m.geometry.origin_y, 2.25);
  EXPECT_EQ(m.origin_yaw, 0.5);
  EXPECT_EQ(m.geometry.resolution, 0.025);
  // An absolute image path is used as is.
  writeFile(dir.file("abs.yaml"), "image: " + dir.file("img/a.pgm") +
                                      "\nresolution: 0.05\norigin: [0, 0, 0]\nnegate: 0\n"
                                      "occupied_thresh: 0.65\nfree_thresh: 0.196\n");
  EXPECT_EQ(topDown(loadRosMap(dir.file("abs.yaml")).cells), (std::vector<CellState>{O, F}));
}

TEST(RosMap, SaveThenLoadGivesTheSameMap) {
  TempDir dir;
  RawMap m;
  m.geometry.resolution = 0.05;
  m.geometry.origin_x = -1.25;
  m.geometry.origin_y = 3.5;
  m.geometry.width = 7;
  m.geometry.height = 5;
  m.origin_yaw = 0.3;
  m.cells = Grid<CellState>(m.geometry);
  for (std::size_t i = 0; i < m.cells.size(); ++i)
    m.cells[i] = static_cast<CellState>((i * 7 + i / 3) % 3);
  saveRosMap(dir.file("saved"), m);
  const RawMap back = loadRosMap(dir.file("saved.yaml"));
  EXPECT_EQ(back.geometry, m.geometry);
  EXPECT_EQ(back.origin_yaw, m.origin_yaw);
  EXPECT_EQ(back.cells, m.cells);
  // The image is trinary 254/0/205, top row first.
  const auto pgm = test::readTestPgm(dir.file("saved.pgm"));
  ASSERT_EQ(pgm.width, 7);
  ASSERT_EQ(pgm.height, 5);
  const CellState top_left = m.cells.at({0, 4});
  EXPECT_EQ(pgm.pixels[0], top_left == F ? 254 : top_left == O ? 0 : 205);
}

TEST(ImageMap, PlainImageUsesDefaultThresholdsAndTheGivenResolution) {
  TempDir dir;
  writeFile(dir.file("a.pgm"), test::pgmBytes(3, 1, 255, {0, 205, 254}));
  const RawMap m = loadImageMap(dir.file("a.pgm"), 0.1);
  EXPECT_EQ(m.geometry.resolution, 0.1);
  EXPECT_EQ(m.geometry.origin_x, 0.0);
  EXPECT_EQ(topDown(m.cells), (std::vector<CellState>{O, U, F}));
  // The signature, not the extension, picks the decoder.
  test::writeTestPng(dir.file("b.pgm"), 2, 1, PNG_COLOR_TYPE_GRAY, 8, {254, 0});
  EXPECT_EQ(topDown(loadImageMap(dir.file("b.pgm"), 0.1).cells), (std::vector<CellState>{F, O}));
}

TEST(Truth, UnknownCountsAsOccupiedUnlessAskedOtherwise) {
  RawMap m;
  m.geometry.width = 3;
  m.geometry.height = 1;
  m.cells = Grid<CellState>(m.geometry);
  m.cells[0] = F;
  m.cells[1] = U;
  m.cells[2] = O;
  EXPECT_EQ(toTruth(m, UnknownAs::Occupied).data(), (std::vector<CellState>{F, O, O}));
  EXPECT_EQ(toTruth(m, UnknownAs::Free).data(), (std::vector<CellState>{F, F, O}));
}

TruthMap truthFrom(int w, int h, double res, const std::vector<Cell>& occupied) {
  GridGeometry g;
  g.width = w;
  g.height = h;
  g.resolution = res;
  g.origin_x = 1.0;
  g.origin_y = -2.0;
  TruthMap t(g, F);
  for (const Cell c : occupied) t.at(c) = O;
  return t;
}

std::vector<Cell> occupiedCells(const TruthMap& t) {
  std::vector<Cell> out;
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (t[i] == O) out.push_back(t.geometry().cellAt(i));
  }
  return out;
}

TEST(Resample, CoarserMarksACellOccupiedIfAnySourceCellIs) {
  const TruthMap src = truthFrom(4, 4, 0.1, {{0, 0}, {3, 1}, {2, 3}});
  const TruthMap dst = resample(src, 0.2);
  EXPECT_EQ(dst.width(), 2);
  EXPECT_EQ(dst.height(), 2);
  EXPECT_EQ(dst.geometry().resolution, 0.2);
  EXPECT_EQ(dst.geometry().origin_x, 1.0);
  EXPECT_EQ(dst.geometry().origin_y, -2.0);
  EXPECT_EQ(occupiedCells(dst), (std::vector<Cell>{{0, 0}, {1, 0}, {1, 1}}));
}

TEST(Resample, FinerCopiesEachCell) {
  const TruthMap src = truthFrom(4, 4, 0.1, {{0, 0}, {3, 1}, {2, 3}});
  const TruthMap dst = resample(src, 0.05);
  EXPECT_EQ(dst.width(), 8);
  EXPECT_EQ(dst.height(), 8);
  EXPECT_EQ(occupiedCells(dst), (std::vector<Cell>{{0, 0},
                                                   {1, 0},
                                                   {0, 1},
                                                   {1, 1},
                                                   {6, 2},
                                                   {7, 2},
                                                   {6, 3},
                                                   {7, 3},
                                                   {4, 6},
                                                   {5, 6},
                                                   {4, 7},
                                                   {5, 7}}));
}

TEST(Resample, NonIntegerRatiosAndCellsPastTheEdge) {
  // 0.1 -> 0.15 on a 0.3 m square: cell 0 covers source 0-1, cell 1 covers source 1-2 on
  // each axis, so the occupied source cell (1, 0) shows in both bottom cells.
  const TruthMap a = resample(truthFrom(3, 3, 0.1, {{1, 0}}), 0.15);
  EXPECT_EQ(a.width(), 2);
  EXPECT_EQ(a.height(), 2);
  EXPECT_EQ(a.data(), (std::vector<CellState>{O, O, F, F}));
  // 0.1 -> 0.25 on 0.3 x 0.5 m: 2 x 2 cells; column 1 covers [0.25, 0.5) m, past the 0.3 m
  // edge, so it is occupied.
  const TruthMap b = resample(truthFrom(3, 5, 0.1, {}), 0.25);
  EXPECT_EQ(b.width(), 2);
  EXPECT_EQ(b.height(), 2);
  EXPECT_EQ(b.data(), (std::vector<CellState>{F, O, F, O}));
  // 0.05 -> 0.01 and back is the identity on a map with no partial cells.
  const TruthMap c = truthFrom(5, 3, 0.05, {{1, 1}, {4, 2}});
  const TruthMap fine = resample(c, 0.01);
  EXPECT_EQ(fine.width(), 25);
  EXPECT_EQ(fine.height(), 15);
  EXPECT_EQ(resample(fine, 0.05).data(), c.data());
}

TEST(HouseExpo, PolygonIsFreeAndEverythingElseOccupied) {
  // L-shaped flat: 4 x 2 m plus 2 x 1 m on top of its left half; area 10 m^2.
  const std::string path = std::string(EXSIM_TEST_DATA_DIR) + "/maps/houseexpo_l_flat.json";
  const RawMap m = loadHouseExpo(path, 0.1);
  // 5 cm margin rounds up to one 0.1 m cell on each side.
  EXPECT_EQ(m.geometry.width, 42);
  EXPECT_EQ(m.geometry.height, 32);
  EXPECT_NEAR(m.geometry.origin_x, -0.1, 1e-12);
  EXPECT_NEAR(m.geometry.origin_y, -0.1, 1e-12);
  std::size_t free_cells = 0;
  for (std::size_t i = 0; i < m.cells.size(); ++i) {
    EXPECT_NE(m.cells[i], U);
    free_cells += m.cells[i] == F;
  }
  EXPECT_EQ(free_cells, 1000u);  // 10 m^2 / 0.01 m^2
  EXPECT_EQ(m.cells.at({0, 0}), O);
  EXPECT_EQ(m.cells.at({1, 1}), F);    // centre (0.05, 0.05)
  EXPECT_EQ(m.cells.at({40, 20}), F);  // centre (3.95, 1.95)
  EXPECT_EQ(m.cells.at({21, 21}), O);  // centre (2.05, 2.05): outside the L
  EXPECT_EQ(m.cells.at({20, 30}), F);  // centre (1.95, 2.95)
  EXPECT_EQ(m.cells.at({20, 31}), O);  // the margin
  // Default rasterisation is 1 cm.
  EXPECT_EQ(loadHouseExpo(path, 0.0).geometry.resolution, 0.01);
}

TEST(LoadMap, DispatchesByExtensionAndResamples) {
  TempDir dir;
  writeFile(dir.file("a.pgm"), test::pgmBytes(4, 2, 255, {254, 254, 0, 254, 205, 254, 254, 254}));
  MapLoadOptions opt;
  opt.image_resolution_m = 0.1;
  const LoadedMap m = loadMap(dir.file("a.pgm"), opt);
  EXPECT_EQ(m.name, "a");
  EXPECT_EQ(m.kind, "image");
  EXPECT_EQ(m.truth.width(), 4);
  // Bottom row: 205 (unknown -> occupied), free, free, free; top row: free, free, 0, free.
  EXPECT_EQ(m.truth.data(), (std::vector<CellState>{O, F, F, F, F, F, O, F}));
  opt.unknown_as = UnknownAs::Free;
  EXPECT_EQ(loadMap(dir.file("a.pgm"), opt).truth.data(),
            (std::vector<CellState>{F, F, F, F, F, F, O, F}));
  opt.resolution_m = 0.2;
  const LoadedMap coarse = loadMap(dir.file("a.pgm"), opt);
  EXPECT_EQ(coarse.truth.width(), 2);
  EXPECT_EQ(coarse.truth.height(), 1);
  EXPECT_EQ(coarse.truth.data(), (std::vector<CellState>{F, O}));
  // YAML and JSON by extension, case-insensitively.
  writeFile(dir.file("r.YAML"), test::rosYaml("a.pgm"));
  EXPECT_EQ(loadMap(dir.file("r.YAML")).kind, "ros");
  const LoadedMap h = loadMap(std::string(EXSIM_TEST_DATA_DIR) + "/maps/houseexpo_l_flat.json",
                              MapLoadOptions{0.0, 0.1});
  EXPECT_EQ(h.kind, "houseexpo");
  EXPECT_EQ(h.truth.width(), 42);
}

TEST(RasterImage, SizeFromTheHeaderOnly) {
  TempDir dir;
  writeFile(dir.file("a.pgm"), test::pgmBytes(5, 3, 255, std::vector<unsigned>(15, 0)));
  test::writeTestPng(dir.file("b.png"), 6, 2, PNG_COLOR_TYPE_RGB, 8, std::vector<unsigned>(36, 9));
  EXPECT_EQ(readRasterSize(dir.file("a.pgm")).width, 5);
  EXPECT_EQ(readRasterSize(dir.file("a.pgm")).height, 3);
  EXPECT_EQ(readRasterSize(dir.file("b.png")).width, 6);
  EXPECT_EQ(readRasterSize(dir.file("b.png")).height, 2);
}

}  // namespace
}  // namespace exsim
