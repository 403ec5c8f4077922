// The run video: frame size and count rules, and a real replay through ffmpeg read back
// with ffprobe; a tampered recording and a missing ffmpeg fail with clear errors.

#include "render/video.h"

#include <gtest/gtest.h>
#include <stdlib.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "experiment/experiment.h"
#include "experiment/run_output.h"
#include "experiment/single_run.h"
#include "grid/error.h"
#include "render/figure_files.h"
#include "support/temp_dir.h"

namespace exsim {
namespace {

namespace fs = std::filesystem;

// Each test's scratch directory.
struct VideoTempDir : exsim_test::TempDir {
  VideoTempDir() : exsim_test::TempDir("exsim_video") {}
};

TEST(VideoRules, FrameSizeIsEvenWithTheLongerSideGiven) {
  int w = 0, h = 0;
  videoFrameSize(4.0, 3.0, 720, &w, &h);
  EXPECT_EQ(w, 720);
  EXPECT_EQ(h, 540);
  videoFrameSize(10.0, 8.0, 101, &w, &h);  // 101 x 80.8 -> 100 x 80
  EXPECT_EQ(w, 100);
  EXPECT_EQ(h, 80);
  videoFrameSize(3.0, 30.0, 200, &w, &h);  // tall: 20 x 200
  EXPECT_EQ(w, 20);
  EXPECT_EQ(h, 200);
}

TEST(VideoRules, OneFrameEverySpeedOverFpsSecondsPlusTheEnd) {
  VideoOptions o;
  o.fps = 10;
  o.speed = 5;  // a frame every 0.5 simulated seconds
  EXPECT_EQ(videoFrameCount(0.0, o), 2u);
  EXPECT_EQ(videoFrameCount(0.49, o), 2u);
  EXPECT_EQ(videoFrameCount(0.5, o), 3u);
  EXPECT_EQ(videoFrameCount(10.0, o), 22u);
}

TEST(VideoRules, FindsProgramsOnPath) {
  EXPECT_FALSE(findProgram("sh").empty());
  EXPECT_TRUE(findProgram("exsim-no-such-program-xyz").empty());
  EXPECT_EQ(findProgram("/bin/sh"), "/bin/sh");
}

// A short recorded run on the small bundled arena.
std::string recordRun(const fs::path& dir) {
  auto world = loadWorld("lse-arena", MapOptions{});
  SimConfig config;
  const std::uint64_t seed = 5;
  const Pose2 start = startForSeed(*world, config, seed);
  RecordOptions rec;
  rec.trajectory_decimation = 9;  // as a bench records
  RunResult r = runExploration(world, config, "cr", start, rec);
  r.seed = seed;
  r.has_seed = true;
  const std::string run = (dir / "run").string();
  writeRunDirectory(run, r, config);
  return run;
}

std::string ffprobeFrames(const std::string& file) {
  const std::string cmd =
      "ffprobe -v error -count_frames -select_streams v:0 -show_entries "
      "stream=nb_read_frames,width,height -of csv=p=0 '" +
      file + "' 2>&1";
  std::string out;
  if (FILE* p = popen(cmd.c_str(), "r")) {
    char buf[256];
    while (std::fgets(buf, sizeof buf, p)) out += buf;
    pclose(p);
  }
  return out;
}

TEST(Video, ReplayEncodesTheExpectedFrames) {
  if (findProgram("ffmpeg").empty() || findProgram("ffprobe").empty())
    GTEST_SKIP() << "ffmpeg/ffprobe not installed (scripts/install-deps.sh installs them)";
  VideoTempDir dir;
  const std::string run = recordRun(dir.path());
  const RunResult recorded = readRunResult(run, false);
  VideoOptions o;
  o.fps = 10;
  o.speed = 5;
  o.size_px = 160;
  const std::string out = (dir.path() / "clip.mp4").string();
  const VideoResult r = renderRunVideo(run, out, o);
  EXPECT_DOUBLE_EQ(r.path_length_m, recorded.metrics.path_length_m);
  // lse-arena is 4 x 3 m: 160 x 120 frames.
  EXPECT_EQ(r.width, 160);
  EXPECT_EQ(r.height, 120);
  const std::size_t expected =
      static_cast<std::size_t>(std::floor(recorded.metrics.exploration_time_s / 0.5 + 1e-9)) + 2;
  EXPECT_EQ(r.frames, expected);
  const std::string probe = ffprobeFrames(out);
  EXPECT_EQ(probe, "160,120," + std::to_string(expected) + "\n");
  // Nothing but the video is left beside it.
  for (const auto& e : fs::directory_iterator(dir.path()))
    EXPECT_EQ(e.path().filename().string().find(".tmp"), std::string::npos) << e.path();
}

TEST(Video, TamperedRecordingFailsLoudlyAndLeavesNoFile) {
  if (findProgram("ffmpeg").empty()) GTEST_SKIP() << "ffmpeg not installed";
  VideoTempDir dir;
  const std::string run = recordRun(dir.path());
  // Claim a path one millimetre longer than the run drove.
  std::string json = test::readFile(run + "/run.json");
  const std::string key = "\"path_length_m\": ";
  const std::size_t at = json.find(key);
  ASSERT_NE(at, std::string::npos);
  const std::size_t end = json.find_first_of(",\n", at + key.size());
  const double len = std::stod(json.substr(at + key.size(), end - at - key.size()));
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.17g", len + 1e-3);
  json.replace(at + key.size(), end - at - key.size(), buf);
  std::ofstream(run + "/run.json") << json;
  const std::string out = (dir.path() / "clip.mp4").string();
  VideoOptions o;
  o.size_px = 96;
  o.speed = 50;
  try {
    renderRunVideo(run, out, o);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("does not reproduce the recorded run"), std::string::npos)
        << e.what();
  }
  EXPECT_FALSE(fs::exists(out));
  for (const auto& e : fs::directory_iterator(dir.path()))
    EXPECT_EQ(e.path().filename().string().find(".tmp"), std::string::npos) << e.path();
}

TEST(Video, MissingFfmpegAndBadOptionsAreInputErrors) {
  VideoTempDir dir;
  const std::string run = recordRun(dir.path());
  VideoOptions o;
  o.ffmpeg = "exsim-no-such-ffmpeg";
  try {
    renderRunVideo(run, (dir.path() / "x.mp4").string(), o);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("not found on PATH"), std::string::npos) << e.what();
  }
  VideoOptions bad;
  bad.fps = 0;
  EXPECT_THROW(renderRunVideo(run, (dir.path() / "x.mp4").string(), bad), InputError);
  bad = {};
  bad.size_px = 10;
  EXPECT_THROW(renderRunVideo(run, (dir.path() / "x.mp4").string(), bad), InputError);
  EXPECT_THROW(renderRunVideo((dir.path() / "nope").string(), (dir.path() / "x.mp4").string()),
               InputError);
}

}  // namespace
}  // namespace exsim
