#include "render/video.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <memory>
#include <vector>

#include "experiment/experiment.h"
#include "experiment/run_output.h"
#include "grid/bundled_maps.h"
#include "grid/error.h"
#include "grid/map_generators.h"
#include "render/cairo_draw.h"
#include "sim/simulation.h"
#include "strategy/strategy.h"

namespace exsim {

namespace fs = std::filesystem;

namespace {

std::string fmt(const char* f, ...) __attribute__((format(printf, 1, 2)));
std::string fmt(const char* f, ...) {
  char buf[512];
  va_list args;
  va_start(args, f);
  std::vsnprintf(buf, sizeof buf, f, args);
  va_end(args);
  return buf;
}

// Runs argv, returns its standard output (standard error discarded) and sets 'status'.
std::string capture(const std::vector<std::string>& argv, int* status) {
  int fd[2];
  if (pipe(fd) != 0) return {};
  const pid_t pid = fork();
  if (pid == 0) {
    dup2(fd[1], STDOUT_FILENO);
    const int devnull = open("/dev/null", O_WRONLY);
    if (devnull >= 0) dup2(devnull, STDERR_FILENO);
    close(fd[0]);
    close(fd[1]);
    std::vector<char*> args;
    for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    execv(args[0], args.data());
    _exit(127);
  }
  close(fd[1]);
  std::string out;
  char buf[4096];
  ssize_t n;
  while ((n = read(fd[0], buf, sizeof buf)) > 0) out.append(buf, static_cast<std::size_t>(n));
  close(fd[0]);
  int st = 0;
  waitpid(pid, &st, 0);
  if (status) *status = st;
  return out;
}

// The world the run saw: an explicit map, the map run.json names, or (for a bench run of a
// map file, whose run.json has only the file's stem) the matching map of the experiment.yaml
// two levels up (DIR/runs/<run>/).
std::shared_ptr<const World> replayWorld(const std::string& run_dir, const RunSpec& rs,
                                         const std::string& override_map) {
  if (!override_map.empty()) return loadWorld(override_map, rs.config);
  if (findBundledMap(rs.map) || parseGeneratedMapName(rs.map) || fs::exists(rs.map))
    return loadWorld(rs.map, rs.config);
  const fs::path experiment =
      fs::path(run_dir).lexically_normal().parent_path().parent_path() / "experiment.yaml";
  if (fs::exists(experiment)) {
    const ExperimentSpec spec = loadExperiment(experiment.string());
    for (const auto& m : spec.maps) {
      if (fs::path(m).stem().string() == rs.map) return loadWorld(m, rs.config);
    }
  }
  throw InputError(run_dir + "/run.json: map '" + rs.map +
                   "' is neither a bundled map nor a file here, and no experiment.yaml above "
                   "the run names it; pass the map file with --map");
}

// An ffmpeg child reading raw RGB frames on its standard input.
class FfmpegPipe {
 public:
  FfmpegPipe(const std::vector<std::string>& argv) {
    int fd[2];
    if (pipe(fd) != 0) throw InputError("cannot create a pipe to ffmpeg");
    pid_ = fork();
    if (pid_ < 0) throw InputError("cannot start ffmpeg");
    if (pid_ == 0) {
      dup2(fd[0], STDIN_FILENO);
      close(fd[0]);
      close(fd[1]);
      std::vector<char*> args;
      for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
      args.push_back(nullptr);
      execv(args[0], args.data());
      _exit(127);
    }
    close(fd[0]);
    fd_ = fd[1];
  }
  ~FfmpegPipe() { cancel(); }
  FfmpegPipe(const FfmpegPipe&) = delete;
  FfmpegPipe& operator=(const FfmpegPipe&) = delete;

  // False if ffmpeg stopped reading (it died or refused the stream).
  bool write(const std::vector<std::uint8_t>& data) {
    std::size_t done = 0;
    while (done < data.size()) {
      const ssize_t n = ::write(fd_, data.data() + done, data.size() - done);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) return false;
      done += static_cast<std::size_t>(n);
    }
    return true;
  }
  // Closes the stream and waits; true if ffmpeg exited with 0.
  bool finish() {
    if (fd_ >= 0) close(fd_);
    fd_ = -1;
    int st = 0;
    if (pid_ > 0) waitpid(pid_, &st, 0);
    pid_ = -1;
    return WIFEXITED(st) && WEXITSTATUS(st) == 0;
  }
  // Stops ffmpeg without waiting for the video.
  void cancel() {
    if (fd_ >= 0) close(fd_);
    fd_ = -1;
    if (pid_ > 0) {
      kill(pid_, SIGTERM);
      int st = 0;
      waitpid(pid_, &st, 0);
    }
    pid_ = -1;
  }

 private:
  int fd_ = -1;
  pid_t pid_ = -1;
};

// SIGPIPE would kill the process when ffmpeg exits early; a failed write is reported instead.
struct IgnoreSigpipe {
  struct sigaction old {};
  IgnoreSigpipe() {
    struct sigaction sa {};
    sa.sa_handler = SIG_IGN;
    sigaction(SIGPIPE, &sa, &old);
  }
  ~IgnoreSigpipe() { sigaction(SIGPIPE, &old, nullptr); }
};

}  // namespace

std::size_t videoFrameCount(double duration_s, const VideoOptions& o) {
  const double dt = o.speed / o.fps;
  return static_cast<std::size_t>(std::floor(std::max(0.0, duration_s) / dt + 1e-9)) + 2;
}

void videoFrameSize(double width_m, double height_m, int size_px, int* width, int* height) {
  const double w = std::max(1e-9, width_m), h = std::max(1e-9, height_m);
  const double s = size_px / std::max(w, h);
  // yuv420p needs even sides.
  *width = std::max(16, static_cast<int>(std::floor(w * s / 2.0)) * 2);
  *height = std::max(16, static_cast<int>(std::floor(h * s / 2.0)) * 2);
}

std::string findProgram(const std::string& program) {
  auto executable = [](const fs::path& p) {
    struct stat st {};
    return stat(p.c_str(), &st) == 0 && S_ISREG(st.st_mode) && access(p.c_str(), X_OK) == 0;
  };
  if (program.find('/') != std::string::npos) return executable(program) ? program : "";
  const char* path = std::getenv("PATH");
  if (!path) return "";
  std::string dirs = path;
  std::size_t start = 0;
  while (start <= dirs.size()) {
    const std::size_t end = std::min(dirs.find(':', start), dirs.size());
    const std::string dir = dirs.substr(start, end - start);
    const fs::path candidate = fs::path(dir.empty() ? "." : dir) / program;
    if (executable(candidate)) return candidate.string();
    start = end + 1;
  }
  return "";
}

VideoResult renderRunVideo(const std::string& run_dir, const std::string& out_path,
                           const VideoOptions& options) {
  if (!(options.fps > 0.0) || !std::isfinite(options.fps))
    throw InputError(fmt("--fps: expected a number > 0, got %g", options.fps));
  if (!(options.speed > 0.0) || !std::isfinite(options.speed))
    throw InputError(fmt("--speed: expected a number > 0, got %g", options.speed));
  if (options.size_px < 64 || options.size_px > 8192)
    throw InputError(fmt("--size: expected 64 to 8192 pixels, got %d", options.size_px));
  const std::string ffmpeg = findProgram(options.ffmpeg);
  if (ffmpeg.empty()) {
    throw InputError("'" + options.ffmpeg +
                     "' was not found on PATH: install ffmpeg (scripts/install-deps.sh) to "
                     "render videos");
  }
  const RunSpec rs = readRunSpec(run_dir);
  const RunResult recorded = readRunResult(run_dir, true);
  if (!defaultStrategyRegistry().contains(rs.strategy))
    throw InputError(run_dir + "/run.json: unknown strategy '" + rs.strategy + "'");
  auto strategy = makeStrategy(rs.strategy, rs.config);
  if (strategy->manual()) {
    throw InputError(run_dir + "/run.json: strategy '" + rs.strategy +
                     "' is driven by hand and cannot be replayed");
  }
  const auto world = replayWorld(run_dir, rs, options.map);
  const GridGeometry& g = world->truth.geometry();

  VideoResult res;
  videoFrameSize(g.widthM(), g.heightM(), options.size_px, &res.width, &res.height);
  res.recorded_path_length_m = recorded.metrics.path_length_m;

  int status = 0;
  const std::string encoders = capture({ffmpeg, "-hide_banner", "-encoders"}, &status);
  res.codec = encoders.find(" libx264 ") != std::string::npos ? "libx264" : "mpeg4";

  const fs::path out(out_path);
  if (out.has_parent_path()) {
    std::error_code ec;
    fs::create_directories(out.parent_path(), ec);
  }
  const std::string tmp = out_path + ".tmp." + std::to_string(getpid());
  std::vector<std::string> argv = {ffmpeg,
                                   "-hide_banner",
                                   "-loglevel",
                                   "error",
                                   "-y",
                                   "-f",
                                   "rawvideo",
                                   "-pix_fmt",
                                   "rgb24",
                                   "-s",
                                   fmt("%dx%d", res.width, res.height),
                                   "-r",
                                   fmt("%.6g", options.fps),
                                   "-i",
                                   "-",
                                   "-c:v",
                                   res.codec,
                                   "-pix_fmt",
                                   "yuv420p"};
  if (res.codec == "mpeg4") {
    argv.insert(argv.end(), {"-q:v", "3"});
  } else {
    argv.insert(argv.end(), {"-preset", "veryfast", "-crf", "23"});
  }
  argv.insert(argv.end(), {"-f", "mp4", tmp});

  Simulation sim(world, rs.config, std::move(strategy), rs.start, RecordOptions{false, 1});
  CairoDraw draw(res.width, res.height,
                 {g.origin_x, g.origin_y, g.origin_x + g.widthM(), g.origin_y + g.heightM()});

  IgnoreSigpipe no_sigpipe;
  FfmpegPipe pipe(argv);
  auto fail = [&](const std::string& why) {
    pipe.cancel();
    std::error_code ec;
    fs::remove(tmp, ec);
    throw InputError(why);
  };

  const double font_px = std::max(11.0, res.height / 40.0);
  const double frame_dt = options.speed / options.fps;
  const double trail_step_m = 0.5 / draw.scale();  // half a pixel
  std::vector<Vec2> trail{{rs.start.x, rs.start.y}};
  std::vector<DebugColor> raster;
  std::vector<std::uint8_t> rgb;
  std::size_t timeline_i = 0;
  std::uint64_t version = 0;
  const std::string map_name = fs::path(rs.map).stem().string();

  auto frame = [&] {
    draw.clear({150, 150, 150});
    drawSimulation(sim, options.layers, draw, raster, true, ++version, trail);
    // The recorded timeline gives the coverage as the run reported it.
    const auto& tl = recorded.timeline;
    while (timeline_i + 1 < tl.size() && tl[timeline_i + 1].t <= sim.time() + 1e-9) ++timeline_i;
    const double coverage = tl.empty() ? 0.0 : tl[timeline_i].coverage;
    const double swept = tl.empty() ? 0.0 : tl[timeline_i].swept_coverage;
    const char* mode = sim.status() != RunStatus::Running ? runStatusName(sim.status())
                       : sim.scanning()                   ? "scanning"
                                                          : robotModeName(sim.mode());
    draw.overlayText(
        {rs.strategy + " on " + map_name,
         fmt("t = %.1f s   path = %.2f m", sim.time(), sim.metrics().path_length_m),
         fmt("coverage = %.1f %% (swept %.1f %%)   %s", 100.0 * coverage, 100.0 * swept, mode)},
        font_px);
    draw.copyRgb(rgb);
    if (!pipe.write(rgb)) fail("ffmpeg stopped reading frames (see its message above)");
    ++res.frames;
  };

  try {
    frame();
    for (;;) {
      const bool more = sim.step();
      const Pose2 p = sim.pose();
      if (std::hypot(p.x - trail.back().x, p.y - trail.back().y) >= trail_step_m)
        trail.push_back({p.x, p.y});
      while (sim.time() + 1e-9 >= static_cast<double>(res.frames) * frame_dt) frame();
      if (!more) break;
    }
    trail.push_back({sim.pose().x, sim.pose().y});
    frame();  // the end state
  } catch (...) {
    pipe.cancel();
    std::error_code ec;
    fs::remove(tmp, ec);
    throw;
  }

  res.path_length_m = sim.metrics().path_length_m;
  res.exploration_time_s = sim.metrics().exploration_time_s;
  if (std::abs(res.path_length_m - recorded.metrics.path_length_m) > 1e-9 ||
      std::abs(res.exploration_time_s - recorded.metrics.exploration_time_s) > 1e-9) {
    fail(
        fmt("%s: the replay does not reproduce the recorded run: path length %.12f m against "
            "%.12f m recorded, time %.6f s against %.6f s (was it recorded by another version "
            "of exsim or with another map?)",
            run_dir.c_str(), res.path_length_m, recorded.metrics.path_length_m,
            res.exploration_time_s, recorded.metrics.exploration_time_s));
  }
  if (!pipe.finish()) {
    std::error_code ec;
    fs::remove(tmp, ec);
    throw InputError(out_path + ": ffmpeg failed to encode the video (see its message above)");
  }
  std::error_code ec;
  fs::rename(tmp, out, ec);
  if (ec) {
    fs::remove(tmp, ec);
    throw InputError(out_path + ": cannot rename the temporary video into place");
  }
  return res;
}

}  // namespace exsim
