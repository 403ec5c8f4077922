#include "grid/bundled_maps.h"

#include <gtest/gtest.h>
#include <stdlib.h>

#include <fstream>
#include <map>
#include <optional>
#include <sstream>

#include "grid/map_generators.h"
#include "grid/map_io.h"
#include "grid/map_test_util.h"

namespace exsim {
namespace {

const std::string kMapsDir = std::string(EXSIM_SOURCE_DIR) + "/maps";

// Sets or clears EXSIM_MAPS_DIR for the scope, restoring the previous value afterwards.
class ScopedMapsDir {
 public:
  explicit ScopedMapsDir(const std::optional<std::string>& value) {
    if (const char* old = std::getenv("EXSIM_MAPS_DIR")) old_ = old;
    if (value) {
      setenv("EXSIM_MAPS_DIR", value->c_str(), 1);
    } else {
      unsetenv("EXSIM_MAPS_DIR");
    }
  }
  ~ScopedMapsDir() {
    if (old_) {
      setenv("EXSIM_MAPS_DIR", old_->c_str(), 1);
    } else {
      unsetenv("EXSIM_MAPS_DIR");
    }
  }

 private:
  std::optional<std::string> old_;
};

// "key: value" lines of a flat YAML, read without yaml-cpp.
std::map<std::string, std::string> flatYaml(const std::string& path) {
  std::ifstream in(path);
  std::map<std::string, std::string> kv;
  std::string line;
  while (std::getline(in, line)) {
    const auto colon = line.find(':');
    if (colon == std::string::npos) continue;
    std::string value = line.substr(colon + 1);
    value.erase(0, value.find_first_not_of(' '));
    kv[line.substr(0, colon)] = value;
  }
  return kv;
}

struct RealMap {
  std::string name;
  int width, height;
  double resolution;
};

// Sizes as published in /work/shared/maps/README.md (and maps/NOTICE).
const std::vector<RealMap> kRealMaps = {
    {"aces-building", 1129, 1134, 0.05},  {"intel-lab", 888, 848, 0.05},
    {"lse-arena", 80, 60, 0.05},          {"mit-csail", 1597, 1208, 0.05},
    {"nav2-depot", 604, 307, 0.05},       {"nav2-empty-room", 200, 200, 0.1},
    {"nav2-warehouse", 1006, 1674, 0.03}, {"turtlebot3-world", 384, 384, 0.05},
    {"willow-garage", 1165, 945, 0.05},
};

TEST(BundledMaps, ListsTheFiveKindsThenTheRealMapsByName) {
  ScopedMapsDir env(std::nullopt);
  std::vector<std::string> names;
  for (const auto& m : bundledMaps()) names.push_back(m.name);
  std::vector<std::string> expected = {"simple", "office-empty", "office-cluttered", "campus-roads",
                                       "campus-buildings"};
  for (const auto& r : kRealMaps) expected.push_back(r.name);
  EXPECT_EQ(names, expected);
  const auto simple = findBundledMap("simple");
  ASSERT_TRUE(simple);
  EXPECT_EQ(simple->kind, "simple");
  EXPECT_EQ(simple->width_m, 10.0);
  EXPECT_EQ(simple->height_m, 8.0);
  EXPECT_EQ(simple->resolution_m, 0.01);
  EXPECT_EQ(simple->cells, 1000 * 800);
  EXPECT_EQ(simple->source, "generated: simple seed " + std::to_string(kBundledMapSeed));
  const auto depot = findBundledMap("nav2-depot");
  ASSERT_TRUE(depot);
  EXPECT_EQ(depot->kind, "ros");
  EXPECT_EQ(depot->cells, 604 * 307);
  EXPECT_NEAR(depot->width_m, 604 * 0.05, 1e-9);
  EXPECT_FALSE(findBundledMap("no-such-map"));
  EXPECT_FALSE(findBundledMap("../maps"));
}

TEST(BundledMaps, EachRealMapMatchesAnIndependentReadingOfItsPixels) {
  for (const auto& r : kRealMaps) {
    SCOPED_TRACE(r.name);
    const std::string yaml = kMapsDir + "/" + r.name + "/" + r.name + ".yaml";
    const RawMap m = loadRosMap(yaml);
    EXPECT_EQ(m.geometry.width, r.width);
    EXPECT_EQ(m.geometry.height, r.height);
    EXPECT_EQ(m.geometry.resolution, r.resolution);
    auto kv = flatYaml(yaml);
    ASSERT_EQ(kv["negate"], "0");
    const double occ_t = std::stod(kv["occupied_thresh"]);
    const double free_t = std::stod(kv["free_thresh"]);
    const auto pgm = test::readTestPgm(kMapsDir + "/" + r.name + "/" + kv["image"]);
    ASSERT_EQ(pgm.width, r.width);
    ASSERT_EQ(pgm.height, r.height);
    ASSERT_EQ(pgm.maxval, 255);
    ASSERT_EQ(pgm.pixels.size(), static_cast<std::size_t>(r.width) * r.height);
    std::size_t want[3] = {0, 0, 0}, got[3] = {0, 0, 0}, mismatches = 0;
    for (int row = 0; row < pgm.height; ++row) {
      for (int x = 0; x < pgm.width; ++x) {
        const int v = pgm.pixels[static_cast<std::size_t>(row) * pgm.width + x];
        const double occ = (255.0 - v) / 255.0;
        const CellState expect = occ > occ_t    ? CellState::Occupied
                                 : occ < free_t ? CellState::Free
                                                : CellState::Unknown;
        // Image row 0 is the top of the map.
        const CellState actual = m.cells.at({x, pgm.height - 1 - row});
        ++want[static_cast<int>(expect)];
        ++got[static_cast<int>(actual)];
        mismatches += expect != actual;
      }
    }
    EXPECT_EQ(mismatches, 0u);
    for (int s = 0; s < 3; ++s) EXPECT_EQ(got[s], want[s]) << "state " << s;
    if (r.name == "nav2-depot") {
      // free_thresh 0.25 makes the 205-gray pixels free: no unknown cells remain.
      std::size_t gray205 = 0;
      for (const auto v : pgm.pixels) gray205 += v == 205;
      EXPECT_GT(gray205, 8000u);
      EXPECT_EQ(got[static_cast<int>(CellState::Unknown)], 0u);
    }
  }
}

TEST(BundledMaps, LoadByNameGivesTheGeneratedOrRealMap) {
  ScopedMapsDir env(std::nullopt);
  const LoadedMap s = loadMap("simple");
  EXPECT_EQ(s.name, "simple");
  EXPECT_EQ(s.kind, "simple");
  EXPECT_EQ(s.truth, generateMap(MapKind::Simple, kBundledMapSeed));
  const LoadedMap depot = loadMap("nav2-depot");
  EXPECT_EQ(depot.kind, "ros");
  EXPECT_EQ(depot.truth.width(), 604);
  EXPECT_DOUBLE_EQ(depot.truth.geometry().origin_x, -7.14);
  EXPECT_DOUBLE_EQ(depot.truth.geometry().origin_y, -7.83);
  // Generated maps are drawn at the requested resolution, not resampled.
  MapLoadOptions opt;
  opt.resolution_m = 0.05;
  EXPECT_EQ(loadMap("simple", opt).truth.width(), 200);
}

TEST(BundledMaps, RealMapResampledBothWays) {
  ScopedMapsDir env(std::nullopt);
  const TruthMap base = loadMap("lse-arena").truth;  // 80 x 60 at 0.05
  MapLoadOptions opt;
  opt.resolution_m = 0.1;
  const TruthMap coarse = loadMap("lse-arena", opt).truth;
  ASSERT_EQ(coarse.width(), 40);
  ASSERT_EQ(coarse.height(), 30);
  for (int y = 0; y < 30; ++y) {
    for (int x = 0; x < 40; ++x) {
      bool any = false;
      for (int k = 0; k < 4; ++k)
        any = any || base.at({2 * x + k % 2, 2 * y + k / 2}) == CellState::Occupied;
      ASSERT_EQ(coarse.at({x, y}), any ? CellState::Occupied : CellState::Free) << x << "," << y;
    }
  }
  opt.resolution_m = 0.025;
  const TruthMap fine = loadMap("lse-arena", opt).truth;
  ASSERT_EQ(fine.width(), 160);
  ASSERT_EQ(fine.height(), 120);
  for (int y = 0; y < 120; ++y) {
    for (int x = 0; x < 160; ++x) ASSERT_EQ(fine.at({x, y}), base.at({x / 2, y / 2}));
  }
}

TEST(BundledMaps, TheMapsFolderComesFromTheEnvironment) {
  test::TempDir dir;
  std::filesystem::create_directory(dir.file("tiny-room"));
  std::filesystem::copy_file(std::string(EXSIM_TEST_DATA_DIR) + "/maps/tiny_room.pgm",
                             dir.file("tiny-room/tiny_room.pgm"));
  std::filesystem::copy_file(std::string(EXSIM_TEST_DATA_DIR) + "/maps/tiny_room.yaml",
                             dir.file("tiny-room/tiny-room.yaml"));
  std::filesystem::create_directory(dir.file("not-a-map"));
  ScopedMapsDir env(dir.file(""));
  const auto maps = bundledMaps();
  ASSERT_EQ(maps.size(), 6u);
  EXPECT_EQ(maps.back().name, "tiny-room");
  EXPECT_EQ(maps.back().cells, 24);
  const LoadedMap m = loadMap("tiny-room");
  EXPECT_EQ(m.truth.width(), 6);
  EXPECT_EQ(m.truth.height(), 4);
  EXPECT_DOUBLE_EQ(m.truth.geometry().origin_x, -0.3);
  // The 6 x 4 room: border occupied, 7 free pixels inside and one unknown (-> occupied).
  std::size_t free_cells = 0;
  for (std::size_t i = 0; i < m.truth.size(); ++i) free_cells += m.truth[i] == CellState::Free;
  EXPECT_EQ(free_cells, 7u);
  EXPECT_EQ(m.truth.at({3, 2}), CellState::Occupied);  // the 205 pixel, image row 1
  EXPECT_FALSE(findBundledMap("nav2-depot"));
}

}  // namespace
}  // namespace exsim
