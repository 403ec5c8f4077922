// `exsim view` end to end in a virtual X server (xvfb-run): a screenshot of a strategy's run,
// and a scripted operator run saved like `exsim run --out`.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "grid/raster_image.h"

namespace {

namespace fs = std::filesystem;

struct Result {
  int code = -1;
  std::string out;
};

// Runs `exsim ARGS` in a fresh 1280x800 virtual screen; stderr joins stdout. In a sanitizer
// build, leak detection is off for the viewer process: SDL's D-Bus link and the Mesa driver
// leave a few bytes behind at exit (outside exsim's code, whose memory is all RAII).
Result runViewer(const std::string& args) {
  const char* asan = std::getenv("ASAN_OPTIONS");
  const std::string env = std::string("ASAN_OPTIONS='") + (asan ? asan : "") + ":detect_leaks=0' ";
  const std::string cmd =
      env + EXSIM_XVFB_RUN + " -a -s \"-screen 0 1280x800x24\" " + EXSIM_BIN + " " + args + " 2>&1";
  Result r;
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return r;
  std::array<char, 4096> buf;
  std::size_t n;
  while ((n = fread(buf.data(), 1, buf.size(), p)) > 0) r.out.append(buf.data(), n);
  const int status = pclose(p);
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

fs::path scratchDir(const std::string& name) {
  const fs::path d =
      fs::temp_directory_path() / ("exsim_view_xvfb_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

// Rows of a CSV file with a header, as maps from column name to text.
std::vector<std::map<std::string, std::string>> readCsv(const fs::path& f) {
  std::ifstream in(f);
  std::string line;
  std::vector<std::string> header;
  std::vector<std::map<std::string, std::string>> rows;
  auto split = [](const std::string& s) {
    std::vector<std::string> out;
    std::stringstream ss(s);
    std::string cell;
    while (std::getline(ss, cell, ',')) out.push_back(cell);
    return out;
  };
  if (std::getline(in, line)) header = split(line);
  while (std::getline(in, line)) {
    const auto cells = split(line);
    std::map<std::string, std::string> row;
    for (std::size_t i = 0; i < header.size() && i < cells.size(); ++i) row[header[i]] = cells[i];
    rows.push_back(row);
  }
  return rows;
}

TEST(ViewWindow, ScreenshotHasTheWindowSizeAndShowsTheMap) {
  const fs::path d = scratchDir("shot");
  const fs::path png = d / "shot.png";
  const Result r = runViewer(
      "view --map simple --strategy ssrg --seed 0 --width 800 --height 600 "
      "--exit-after 12 --screenshot '" +
      png.string() + "'");
  ASSERT_EQ(r.code, 0) << r.out;
  ASSERT_TRUE(fs::exists(png)) << r.out;
  const exsim::RasterImage img = exsim::readPng(png.string(), 10'000'000);
  EXPECT_EQ(img.width, 800);
  EXPECT_EQ(img.height, 600);
  ASSERT_GE(img.channels, 3);
  // More than one colour overall, and in the map area left of the side panel too (so the map
  // raster was drawn, not only the panel on a blank background).
  std::set<std::uint32_t> all, map_area;
  for (int y = 0; y < img.height; ++y) {
    for (int x = 0; x < img.width; ++x) {
      const std::uint32_t c = static_cast<std::uint32_t>(img.sample(x, y, 0)) << 16 |
                              static_cast<std::uint32_t>(img.sample(x, y, 1)) << 8 |
                              static_cast<std::uint32_t>(img.sample(x, y, 2));
      all.insert(c);
      if (x < 400) map_area.insert(c);
    }
  }
  EXPECT_GT(all.size(), 1u);
  EXPECT_GT(map_area.size(), 2u);
}

TEST(ViewWindow, ScriptedOperatorRunIsSavedLikeExsimRun) {
  const fs::path d = scratchDir("operator");
  const fs::path script = d / "keys.txt";
  // The initial revolution takes 5 s; then forward 3 s, on the spot left 1.5 s, forward
  // 1.5 s, and finish.
  std::ofstream(script) << "5.0 down Up\n8.0 up Up\n8.0 down Left\n9.5 up Left\n"
                           "9.5 down W\n11.0 up W\n12.0 down F\n";
  const fs::path out = d / "run";
  const Result r = runViewer("view --map simple --operator --seed 0 --input-script '" +
                             script.string() + "' --out '" + out.string() + "' --exit-after 60");
  ASSERT_EQ(r.code, 0) << r.out;
  ASSERT_TRUE(fs::exists(out / "run.json")) << r.out;
  std::ifstream jf(out / "run.json");
  const nlohmann::json j = nlohmann::json::parse(jf);
  EXPECT_EQ(j["strategy"], "operator");
  EXPECT_EQ(j["status"], "finished");
  EXPECT_EQ(j["map"], "simple");
  EXPECT_NEAR(j["exploration_time_s"].get<double>(), 12.0, 2.0 / 72.0);
  const double path = j["path_length_m"].get<double>();
  EXPECT_GT(path, 0.0);
  // At most 4.5 s of driving at the 0.5 m/s cruise speed (less if a wall was touched).
  EXPECT_LE(path, 4.5 * 0.5 + 1e-6);

  // Explored area: more at the end than when the initial revolution finished.
  const auto timeline = readCsv(out / "timeline.csv");
  double after_scan = -1.0;
  for (const auto& row : timeline) {
    if (std::stod(row.at("t")) <= 5.0 + 1e-9) after_scan = std::stod(row.at("explored_area_m2"));
  }
  ASSERT_GT(after_scan, 0.0);
  EXPECT_GT(j["explored_area_m2"].get<double>(), after_scan);

  // Wheels within +-V_m (1 m/s) on every tick; straight while Up was held, on the spot while
  // Left was: v_r - v_l = 2 b omega = 2 * 0.25 * 1.5.
  const auto traj = readCsv(out / "trajectory.csv");
  ASSERT_GT(traj.size(), 12u * 72u - 10u);
  int straight = 0, turning = 0;
  for (const auto& row : traj) {
    const double t = std::stod(row.at("t"));
    const double vl = std::stod(row.at("v_l")), vr = std::stod(row.at("v_r"));
    EXPECT_LE(std::abs(vl), 1.0 + 1e-9) << "t=" << t;
    EXPECT_LE(std::abs(vr), 1.0 + 1e-9) << "t=" << t;
    if (t < 5.0 - 1e-6) {
      EXPECT_EQ(vl, 0.0) << "t=" << t;
      EXPECT_EQ(vr, 0.0) << "t=" << t;
    }
    if (j["contacts"].get<int>() > 0) continue;
    if (t > 5.05 && t < 7.95) {
      EXPECT_NEAR(vl, 0.5, 1e-9) << "t=" << t;
      EXPECT_NEAR(vr, 0.5, 1e-9) << "t=" << t;
      ++straight;
    }
    if (t > 8.05 && t < 9.45) {
      EXPECT_NEAR(vr - vl, 0.75, 1e-9) << "t=" << t;
      EXPECT_NEAR(vr + vl, 0.0, 1e-9) << "t=" << t;
      ++turning;
    }
  }
  if (j["contacts"].get<int>() == 0) {
    EXPECT_GT(straight, 200);
    EXPECT_GT(turning, 90);
  }
}

}  // namespace
