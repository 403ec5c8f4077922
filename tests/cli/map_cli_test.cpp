// End-to-end tests of `exsim maps`, `exsim map generate` and `exsim map show`.

#include <gtest/gtest.h>
#include <stdlib.h>
#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "cli/cli_runner.h"
#include "grid/bundled_maps.h"
#include "grid/map_generators.h"
#include "grid/map_io.h"
#include "grid/raster_image.h"

namespace exsim {
namespace {

namespace fs = std::filesystem;

using exsim_cli_test::CliRun;
using exsim_cli_test::exsim;
using exsim_cli_test::q;
using exsim_cli_test::readFile;
using exsim_cli_test::TempDir;
using exsim_cli_test::writeFile;

TEST(MapCli, MapsListsEveryBundledMapInATable) {
  TempDir dir;
  const CliRun r = exsim(dir, "maps");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("NAME"), std::string::npos);
  EXPECT_NE(r.out.find("RESOLUTION"), std::string::npos);
  for (const auto& m : bundledMaps()) {
    EXPECT_NE(r.out.find(m.name), std::string::npos) << m.name;
    EXPECT_NE(r.out.find(std::to_string(m.cells)), std::string::npos) << m.name;
  }
  // Aligned: the KIND column starts at the same offset on every line.
  std::vector<std::size_t> offsets;
  std::size_t start = 0;
  while (start < r.out.size()) {
    const std::size_t end = r.out.find('\n', start);
    const std::string line = r.out.substr(start, end - start);
    const std::size_t sp = line.find("  ");
    offsets.push_back(line.find_first_not_of(' ', sp));
    start = end + 1;
  }
  ASSERT_GE(offsets.size(), 6u);
  for (const auto o : offsets) EXPECT_EQ(o, offsets[0]);
}

TEST(MapCli, GenerateWritesARosMapThatLoadsBackCellForCell) {
  TempDir dir;
  const CliRun r =
      exsim(dir, "map generate simple --seed 3 --resolution 0.05 --out " + q(dir.file("s")));
  ASSERT_EQ(r.code, 0) << r.err;
  ASSERT_TRUE(fs::exists(dir.file("s.pgm")));
  const RawMap back = loadRosMap(dir.file("s.yaml"));
  const TruthMap want = generateMap(MapKind::Simple, 3, 0.05);
  EXPECT_EQ(back.geometry, want.geometry());
  EXPECT_EQ(toTruth(back, UnknownAs::Occupied), want);
}

TEST(MapCli, ShowRendersTheGroundTruthToPng) {
  TempDir dir;
  const CliRun r = exsim(dir, "map show simple --resolution 0.05 --out " + q(dir.file("s.png")));
  ASSERT_EQ(r.code, 0) << r.err;
  const RasterImage img = readRasterImage(dir.file("s.png"), 1u << 20);
  EXPECT_EQ(img.width, 200);
  EXPECT_EQ(img.height, 160);
  ASSERT_EQ(img.channels, 3);
  // The outer wall is black.
  EXPECT_EQ(img.sample(0, 0, 0), 0);
  EXPECT_EQ(img.sample(199, 159, 0), 0);
  // --max-side scales a large map down.
  const CliRun big =
      exsim(dir, "map show campus-roads --max-side 300 --out " + q(dir.file("c.png")));
  ASSERT_EQ(big.code, 0) << big.err;
  EXPECT_EQ(readRasterSize(dir.file("c.png")).width, 300);
  EXPECT_EQ(readRasterSize(dir.file("c.png")).height, 200);
}

TEST(MapCli, ShowHonoursUnknownAsAndImageResolution) {
  TempDir dir;
  const std::string yaml = std::string(EXSIM_TEST_DATA_DIR) + "/maps/tiny_room.yaml";
  // Image pixel (3, 1) of tiny_room is 205-gray: unknown.
  ASSERT_EQ(exsim(dir, "map show " + q(yaml) + " --out " + q(dir.file("a.png"))).code, 0);
  EXPECT_EQ(readRasterImage(dir.file("a.png"), 100).sample(3, 1, 0), 0);
  ASSERT_EQ(
      exsim(dir, "map show " + q(yaml) + " --unknown-as free --out " + q(dir.file("b.png"))).code,
      0);
  EXPECT_EQ(readRasterImage(dir.file("b.png"), 100).sample(3, 1, 0), 255);
  // A plain image at 0.1 m, resampled to 0.2 m: 6 x 4 -> 3 x 2.
  const std::string pgm = std::string(EXSIM_TEST_DATA_DIR) + "/maps/tiny_room.pgm";
  const CliRun r =
      exsim(dir, "map show " + q(pgm) + " --image-resolution 0.1 --resolution 0.2 --out " +
                     q(dir.file("c.png")));
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(readRasterSize(dir.file("c.png")).width, 3);
  EXPECT_EQ(readRasterSize(dir.file("c.png")).height, 2);
}

TEST(MapCli, BadMapFilesExitWithCodeTwoAndNameTheFile) {
  TempDir dir;
  const std::string fields =
      "resolution: 0.05\norigin: [0, 0, 0]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n";
  writeFile(dir.file("good.pgm"), std::string("P5\n2 1\n255\n") + '\0' + '\xfe');
  struct Case {
    std::string file, content, extra_args;
  };
  const std::vector<Case> cases = {
      {"missing.yaml", "", ""},
      {"syntax.yaml", "image: good.pgm\nresolution: 0.05\norigin: [0, 0, 0]]\n", ""},
      {"nokey.yaml", "image: good.pgm\nresolution: 0.05\n", ""},
      {"badres.yaml", "image: good.pgm\n" + fields + "mode: ternary\n", ""},
      {"noimage.yaml", "image: gone.pgm\n" + fields, ""},
      {"truncated.pgm", "P5\n4 4\n255\nabc", "--image-resolution 0.05"},
      {"zero.pgm", "P5\n0 0\n255\n", "--image-resolution 0.05"},
      {"huge.pgm", "P5\n100000 100000\n255\n", "--image-resolution 0.05"},
      {"corrupt.png", std::string("\x89PNG\r\n\x1a\n", 8) + "garbage garbage",
       "--image-resolution 0.05"},
      {"junk.png", "not an image", "--image-resolution 0.05"},
      {"nores.pgm", std::string("P5\n2 1\n255\n") + '\0' + '\xfe', ""},
      {"two.json", R"({"verts": [[0, 0], [1, 0]]})", ""},
      {"noverts.json", R"({"bbox": {"min": [0, 0], "max": [1, 1]}})", ""},
      {"map.txt", "hello", ""},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.file);
    const std::string path = dir.file(c.file);
    if (c.file != "missing.yaml") writeFile(path, c.content);
    const CliRun r =
        exsim(dir, "map show " + q(path) + " " + c.extra_args + " --out " + q(dir.file("x.png")));
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("exsim: error: "), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(path), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(dir.file("x.png")));
  }
}

TEST(MapCli, BadArgumentsExitWithCodeTwo) {
  TempDir dir;
  CliRun r = exsim(dir, "map generate office --seed 1 --out " + q(dir.file("p")));
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("office"), std::string::npos) << r.err;
  r = exsim(dir, "map generate simple --seed 1 --resolution 0.5 --out " + q(dir.file("p")));
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("resolution"), std::string::npos) << r.err;
  r = exsim(dir, "map generate simple --out " + q(dir.file("p")));
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("--seed"), std::string::npos) << r.err;
  r = exsim(dir, "map show simple --unknown-as maybe --out " + q(dir.file("x.png")));
  EXPECT_EQ(r.code, 2);
  r = exsim(dir, "map show simple --resolution -1 --out " + q(dir.file("x.png")));
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("resolution"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir.file("p.yaml")));
}

TEST(MapCli, HelpWorksOnEachCommand) {
  TempDir dir;
  for (const std::string cmd :
       {"maps --help", "map --help", "map generate --help", "map show --help"}) {
    SCOPED_TRACE(cmd);
    const CliRun r = exsim(dir, cmd);
    EXPECT_EQ(r.code, 0);
    EXPECT_NE(r.out.find("Usage"), std::string::npos) << r.out;
  }
}

}  // namespace
}  // namespace exsim

namespace exsim {
namespace {

using exsim_cli_test::CliRun;
using exsim_cli_test::exsim;
using exsim_cli_test::q;
using exsim_cli_test::TempDir;

// `exsim map convert` writes a coarse copy of a map; `exsim run` on it under the default
// map.resolution_m: auto simulates it at 5 cm and says so on stderr; forced coarse cells that
// leave no start are refused with exit 2 and a reason.
TEST(MapCli, ConvertWritesACoarseMapThatRunsUnderAuto) {
  TempDir dir;
  const CliRun c =
      exsim(dir, "map convert nav2-depot --resolution 0.5 --out " + q(dir.file("depot")));
  ASSERT_EQ(c.code, 0) << c.err;
  const RawMap raw = loadRosMap(dir.file("depot.yaml"));
  EXPECT_EQ(raw.geometry.resolution, 0.5);
  EXPECT_EQ(raw.geometry.width, 61);
  const CliRun r = exsim(dir, "run --map " + q(dir.file("depot.yaml")) + " --strategy cr --seed 1");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("0.5 m cells simulated at 0.05 m (map.resolution_m: auto)"),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.out.find("\"status\": \"complete\""), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\"contacts\": 0"), std::string::npos) << r.out;
  const CliRun bad = exsim(dir, "run --map lse-arena --strategy ssrg --set map.resolution_m=0.25");
  EXPECT_EQ(bad.code, 2);
  EXPECT_NE(bad.err.find("no free cell has room for the robot"), std::string::npos) << bad.err;
  EXPECT_NE(bad.err.find("at 0.25 m cells"), std::string::npos) << bad.err;
}

}  // namespace
}  // namespace exsim
