// Every kind of bad map input gives one InputError naming the file and what was expected.

#include <gtest/gtest.h>
#include <zlib.h>

#include "grid/map_io.h"
#include "grid/map_test_util.h"
#include "grid/raster_image.h"

namespace exsim {
namespace {

using test::expectInputError;
using test::TempDir;
using test::writeFile;

const std::string kGoodPgm = test::pgmBytes(2, 2, 255, {0, 254, 254, 205});

// A map folder with a good image and the given YAML text.
struct YamlCase {
  TempDir dir;
  std::string yaml;
  explicit YamlCase(const std::string& text) : yaml(dir.file("bad.yaml")) {
    writeFile(dir.file("m.pgm"), kGoodPgm);
    writeFile(yaml, text);
  }
};

const std::string kFields =
    "resolution: 0.05\norigin: [0.0, 0.0, 0.0]\nnegate: 0\noccupied_thresh: 0.65\n"
    "free_thresh: 0.196\n";

TEST(MapErrors, MissingYamlFile) {
  TempDir dir;
  const std::string path = dir.file("nope.yaml");
  expectInputError([&] { loadRosMap(path); }, {path, "cannot open"});
  expectInputError([&] { loadMap(path); }, {path, "cannot open"});
}

TEST(MapErrors, MissingImageFile) {
  YamlCase c("image: gone.pgm\n" + kFields);
  expectInputError([&] { loadRosMap(c.yaml); }, {c.yaml, "gone.pgm", "cannot open"});
}

TEST(MapErrors, UnreadableImage) {
  YamlCase c("image: junk.pgm\n" + kFields);
  writeFile(c.dir.file("junk.pgm"), "hello, I am not an image");
  expectInputError([&] { loadRosMap(c.yaml); }, {c.yaml, "junk.pgm", "unrecognised image format"});
  writeFile(c.dir.file("junk.pgm"), "");
  expectInputError([&] { loadRosMap(c.yaml); }, {"junk.pgm", "empty"});
  // A colour PPM is not a grayscale PGM.
  writeFile(c.dir.file("junk.pgm"), "P6\n1 1\n255\nabc");
  expectInputError([&] { loadRosMap(c.yaml); }, {"junk.pgm", "P2 or P5"});
}

TEST(MapErrors, YamlSyntaxErrorNamesItsLine) {
  YamlCase c("image: m.pgm\nresolution: 0.05\norigin: [0, 0, 0]]\nnegate: 0\n");
  expectInputError([&] { loadRosMap(c.yaml); }, {c.yaml + ":3:", "YAML parse error"});
}

TEST(MapErrors, YamlNotAMapping) {
  YamlCase c("- just\n- a list\n");
  expectInputError([&] { loadRosMap(c.yaml); }, {c.yaml, "mapping"});
}

TEST(MapErrors, EachMissingKeyIsNamed) {
  const std::vector<std::string> keys = {"image",  "resolution",      "origin",
                                         "negate", "occupied_thresh", "free_thresh"};
  const std::vector<std::string> lines = {"image: m.pgm",          "resolution: 0.05",
                                          "origin: [0, 0, 0]",     "negate: 0",
                                          "occupied_thresh: 0.65", "free_thresh: 0.196"};
  for (std::size_t skip = 0; skip < keys.size(); ++skip) {
    std::string text;
    for (std::size_t i = 0; i < lines.size(); ++i) {
      if (i != skip) text += lines[i] + "\n";
    }
    YamlCase c(text);
    expectInputError([&] { loadRosMap(c.yaml); }, {c.yaml, "missing key '" + keys[skip] + "'"});
  }
}

TEST(MapErrors, MistypedKeys) {
  {
    YamlCase c(
        "image: m.pgm\nresolution: abc\norigin: [0, 0, 0]\nnegate: 0\n"
        "occupied_thresh: 0.65\nfree_thresh: 0.196\n");
    expectInputError([&] { loadRosMap(c.yaml); },
                     {c.yaml + ":2", "'resolution'", "expected a number", "'abc'"});
  }
  {
    YamlCase c(
        "image: m.pgm\nresolution: 0.05\norigin: [0, 0]\nnegate: 0\n"
        "occupied_thresh: 0.65\nfree_thresh: 0.196\n");
    expectInputError([&] { loadRosMap(c.yaml); }, {c.yaml, "'origin'", "3 numbers", "2 elements"});
  }
  {
    YamlCase c(
        "image: m.pgm\nresolution: 0.05\norigin: [0, x, 0]\nnegate: 0\n"
        "occupied_thresh: 0.65\nfree_thresh: 0.196\n");
    expectInputError([&] { loadRosMap(c.yaml); }, {c.yaml, "'origin[1]'", "expected a number"});
  }
  {
    YamlCase c("image: m.pgm\n" + std::string("resolution: 0.05\norigin: [0, 0, 0]\nnegate: 2\n") +
               "occupied_thresh: 0.65\nfree_thresh: 0.196\n");
    expectInputError([&] { loadRosMap(c.yaml); },
                     {c.yaml + ":4", "'negate'", "0, 1, true or false"});
  }
  {
    YamlCase c("image: [m.pgm]\n" + kFields);
    expectInputError([&] { loadRosMap(c.yaml); }, {c.yaml, "'image'", "file name"});
  }
  {
    YamlCase c("image: m.pgm\n" + kFields + "occupied_thresh_typo: 1\nmode: [raw]\n");
    expectInputError([&] { loadRosMap(c.yaml); }, {c.yaml, "'mode'"});
  }
}

TEST(MapErrors, BadResolution) {
  for (const std::string v : {"0", "-0.05", ".nan", ".inf"}) {
    YamlCase c("image: m.pgm\nresolution: " + v +
               "\norigin: [0, 0, 0]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n");
    expectInputError([&] { loadRosMap(c.yaml); }, {c.yaml + ":2", "'resolution'", "> 0"});
  }
}

TEST(MapErrors, BadThresholds) {
  const auto yaml = [](const std::string& occ, const std::string& fr) {
    return "image: m.pgm\nresolution: 0.05\norigin: [0, 0, 0]\nnegate: 0\noccupied_thresh: " + occ +
           "\nfree_thresh: " + fr + "\n";
  };
  {
    YamlCase c(yaml("1.5", "0.196"));
    expectInputError([&] { loadRosMap(c.yaml); }, {c.yaml + ":5", "'occupied_thresh'", "[0, 1]"});
  }
  {
    YamlCase c(yaml("0.65", "-0.1"));
    expectInputError([&] { loadRosMap(c.yaml); }, {c.yaml + ":6", "'free_thresh'", "[0, 1]"});
  }
  {
    YamlCase c(yaml("0.65", "0.7"));
    expectInputError([&] { loadRosMap(c.yaml); },
                     {c.yaml, "'free_thresh'", "below 'occupied_thresh'"});
  }
  {
    YamlCase c(yaml("0.5", "0.5"));
    expectInputError([&] { loadRosMap(c.yaml); },
                     {c.yaml, "'free_thresh'", "below 'occupied_thresh'"});
  }
}

TEST(MapErrors, BadMode) {
  YamlCase c("image: m.pgm\n" + kFields + "mode: ternary\n");
  expectInputError([&] { loadRosMap(c.yaml); },
                   {c.yaml + ":7", "'mode'", "trinary, scale or raw", "'ternary'"});
}

TEST(MapErrors, TruncatedPgm) {
  TempDir dir;
  const std::string p = dir.file("t.pgm");
  writeFile(p, "P5\n4 4\n255\n0123456789");
  expectInputError([&] { loadImageMap(p, 0.05); }, {p, "truncated", "16 bytes"});
  writeFile(p, "P5\n4 4\n");
  expectInputError([&] { loadImageMap(p, 0.05); }, {p, "truncated PGM header"});
  writeFile(p, "P2\n3 2\n255\n0 1 2 3 4");
  expectInputError([&] { loadImageMap(p, 0.05); }, {p, "truncated"});
  // 16-bit samples need two bytes each.
  writeFile(p, "P5\n2 1\n65535\n\x01\x02\x03");
  expectInputError([&] { loadImageMap(p, 0.05); }, {p, "truncated", "4 bytes"});
}

TEST(MapErrors, OversizedPgm) {
  TempDir dir;
  const std::string p = dir.file("big.pgm");
  // The header claims 10^10 pixels: refused before anything is allocated.
  writeFile(p, "P5\n100000 100000\n255\n\x01");
  expectInputError([&] { loadImageMap(p, 0.05); }, {p, "cell limit", "max_cells"});
  // More pixel data than the header promises.
  writeFile(p, test::pgmBytes(2, 1, 255, {1, 2}) + "xyz");
  expectInputError([&] { loadImageMap(p, 0.05); }, {p, "3 unexpected bytes"});
  // A sample above maxval.
  writeFile(p, test::pgmBytes(2, 1, 100, {1, 200}));
  expectInputError([&] { loadImageMap(p, 0.05); }, {p, "pixel (1, 0)", "above maxval 100"});
  // Header fields.
  writeFile(p, "P5\n2 1\n70000\nab");
  expectInputError([&] { loadImageMap(p, 0.05); }, {p, "maxval"});
  writeFile(p, "P5\n2 x\n255\nab");
  expectInputError([&] { loadImageMap(p, 0.05); }, {p, "height"});
  writeFile(p, "P2\n2 1\n255\n1 a\n");
  expectInputError([&] { loadImageMap(p, 0.05); }, {p, "pixel value"});
}

TEST(MapErrors, ZeroSizedImage) {
  TempDir dir;
  const std::string p = dir.file("zero.pgm");
  writeFile(p, "P5\n0 0\n255\n");
  expectInputError([&] { loadImageMap(p, 0.05); }, {p, "0 x 0"});
  writeFile(p, "P5\n5 0\n255\n");
  expectInputError([&] { loadImageMap(p, 0.05); }, {p, "5 x 0"});
}

// A PNG of a signature, an IHDR chunk (with a correct CRC), a token IDAT and IEND.
std::string pngHeaderOnly(std::uint32_t w, std::uint32_t h) {
  const auto be32 = [](std::uint32_t v) {
    std::string s(4, '\0');
    for (int i = 0; i < 4; ++i) s[i] = static_cast<char>((v >> (24 - 8 * i)) & 0xff);
    return s;
  };
  const auto chunk = [&](const std::string& type, const std::string& data) {
    const std::string body = type + data;
    const auto crc = static_cast<std::uint32_t>(
        crc32(0, reinterpret_cast<const Bytef*>(body.data()), static_cast<uInt>(body.size())));
    return be32(static_cast<std::uint32_t>(data.size())) + body + be32(crc);
  };
  const std::string ihdr = be32(w) + be32(h) + std::string("\x08\x00\x00\x00\x00", 5);
  return std::string("\x89PNG\r\n\x1a\n", 8) + chunk("IHDR", ihdr) + chunk("IDAT", "xx") +
         chunk("IEND", "");
}

TEST(MapErrors, CorruptPng) {
  TempDir dir;
  const std::string p = dir.file("c.png");
  // Signature, then garbage.
  writeFile(p, std::string("\x89PNG\r\n\x1a\n", 8) + "this is not a chunk stream at all");
  expectInputError([&] { loadImageMap(p, 0.05); }, {p, "cannot read PNG"});
  // A good PNG cut in half.
  test::writeTestPng(p, 40, 40, PNG_COLOR_TYPE_RGB, 8, std::vector<unsigned>(40 * 40 * 3, 77));
  const std::string whole = test::readFile(p);
  writeFile(p, whole.substr(0, whole.size() / 2));
  expectInputError([&] { loadImageMap(p, 0.05); }, {p, "cannot read PNG"});
  // A flipped byte in the IHDR breaks its CRC.
  std::string flipped = whole;
  flipped[20] = static_cast<char>(flipped[20] ^ 0x40);
  writeFile(p, flipped);
  expectInputError([&] { loadImageMap(p, 0.05); }, {p, "cannot read PNG"});
  // A header claiming 10^10 pixels is refused before the pixels are allocated.
  writeFile(p, pngHeaderOnly(100000, 100000));
  expectInputError([&] { loadImageMap(p, 0.05); }, {p, "cell limit"});
  // Within the cell limit, but 10^8 pixels cannot come out of a 59-byte file: refused
  // before the 100 MB of rows are allocated (a fuzzing finding).
  writeFile(p, pngHeaderOnly(10000, 10000));
  expectInputError([&] { loadImageMap(p, 0.05); },
                   {p, "promises 10000 x 10000 pixels", "more than a 59-byte file can hold"});
  // Neither may a device posing as an image (it would be read without end).
  expectInputError([&] { loadImageMap("/dev/zero", 0.05); }, {"/dev/zero", "not a regular file"});
}

TEST(MapErrors, MapLargerThanTheCellLimit) {
  TempDir dir;
  writeFile(dir.file("m.pgm"), test::pgmBytes(10, 10, 255, std::vector<unsigned>(100, 254)));
  writeFile(dir.file("m.yaml"), test::rosYaml("m.pgm"));
  MapLoadOptions opt;
  opt.max_cells = 99;
  expectInputError([&] { loadMap(dir.file("m.yaml"), opt); }, {"m.pgm", "cell limit", "max_cells"});
  // Up-sampling 0.05 -> 0.001 would need 250000 cells: checked before resampling.
  opt.max_cells = 100000;
  opt.resolution_m = 0.001;
  expectInputError([&] { loadMap(dir.file("m.yaml"), opt); },
                   {"m.yaml", "250000 cells", "cell limit"});
  // Generated maps check the limit before drawing.
  opt.resolution_m = 0.0;
  expectInputError([&] { loadMap("office-empty", opt); }, {"office-empty", "cell limit"});
  // HouseExpo checks its raster size before allocating it.
  MapLoadOptions hx;
  hx.image_resolution_m = 0.001;
  hx.max_cells = 1000;
  const std::string json = std::string(EXSIM_TEST_DATA_DIR) + "/maps/houseexpo_l_flat.json";
  expectInputError([&] { loadMap(json, hx); }, {json, "cell limit"});
}

TEST(MapErrors, BadLoadOptions) {
  MapLoadOptions opt;
  opt.resolution_m = -1;
  expectInputError([&] { loadMap("simple", opt); }, {"resolution_m"});
  opt.resolution_m = std::nan("");
  expectInputError([&] { loadMap("simple", opt); }, {"resolution_m"});
}

TEST(MapErrors, HouseExpo) {
  TempDir dir;
  const std::string p = dir.file("h.json");
  writeFile(p, R"({"verts": [[0, 0], [1, 0]]})");
  expectInputError([&] { loadHouseExpo(p, 0.05); }, {p, "'verts'", "at least 3", "2 points"});
  writeFile(p, R"({"bbox": {"min": [0, 0], "max": [1, 1]}})");
  expectInputError([&] { loadHouseExpo(p, 0.05); }, {p, "missing 'verts'"});
  writeFile(p, R"({"verts": [[0, 0], [1, 0], ["a", 1]]})");
  expectInputError([&] { loadHouseExpo(p, 0.05); }, {p, "'verts[2]'", "[x, y]"});
  writeFile(p, R"({"verts": [[0, 0], [1, 0], [1, 1]], "bbox": {"min": [0, 0]}})");
  expectInputError([&] { loadHouseExpo(p, 0.05); }, {p, "'bbox'"});
  writeFile(p, "{\"verts\": [[0, 0],\n  [1, 0] [1, 1]]}");
  expectInputError([&] { loadHouseExpo(p, 0.05); }, {p, "JSON parse error", "line 2"});
  // A number beyond a double is a parse error too, not an escaping exception (fuzzing).
  writeFile(p, R"({"verts": [[0, 0], [1, 0], [0, 1e3300]]})");
  expectInputError([&] { loadHouseExpo(p, 0.05); }, {p, "JSON parse error", "1e3300"});
  expectInputError([&] { loadHouseExpo(dir.file("none.json"), 0.05); },
                   {"none.json", "cannot open"});
}

TEST(MapErrors, UnknownFileKindAndMissingImageResolution) {
  TempDir dir;
  writeFile(dir.file("m.txt"), "hello");
  expectInputError([&] { loadMap(dir.file("m.txt")); },
                   {dir.file("m.txt"), "not a bundled map", ".yaml"});
  expectInputError([&] { loadMap("no-such-map"); }, {"no-such-map", "not a bundled map", "simple"});
  writeFile(dir.file("m.pgm"), kGoodPgm);
  expectInputError([&] { loadMap(dir.file("m.pgm")); }, {dir.file("m.pgm"), "--image-resolution"});
  expectInputError([&] { loadImageMap(dir.file("m.pgm"), 0.0); },
                   {dir.file("m.pgm"), "resolution"});
  expectInputError([&] { loadImageMap(dir.file("m.pgm"), std::nan("")); },
                   {dir.file("m.pgm"), "resolution"});
}

}  // namespace
}  // namespace exsim
