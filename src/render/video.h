#pragma once

#include <cstddef>
#include <string>

#include "sim/debug_draw.h"

namespace exsim {

/// How a run is turned into a video.
struct VideoOptions {
  /// Frames per second of the video. [Limit: > 0]
  double fps = 30.0;
  /// Simulated seconds per video second. [Limit: > 0]
  double speed = 10.0;
  /// Longer side of the frame (rounded down to even). [Limit: >= 64] [Units: px]
  int size_px = 720;
  /// Map to load instead of the one run.json names (needed for a map file that is not
  /// beside an experiment.yaml naming it); empty = from run.json.
  std::string map;
  /// The ffmpeg program (looked up on PATH when it has no slash).
  std::string ffmpeg = "ffmpeg";
  /// What each frame shows.
  DrawLayers layers = {};
};

/// What renderRunVideo did.
struct VideoResult {
  /// Frames written and their size. [Units: px]
  std::size_t frames = 0;
  int width = 0, height = 0;
  /// The encoder used: "libx264", or "mpeg4" where ffmpeg lacks libx264.
  std::string codec;
  /// The replay's and the recording's path length and time. [Units: m, s]
  double path_length_m = 0.0, recorded_path_length_m = 0.0;
  double exploration_time_s = 0.0;
};

/// Frames a run of 'duration_s' simulated seconds gets: one every speed / fps simulated
/// seconds from 0 through the end (floor(duration * fps / speed) + 1), then the final state.
std::size_t videoFrameCount(double duration_s, const VideoOptions& options);

/// The frame size for a world of width_m x height_m: the longer side options.size_px, both even.
void videoFrameSize(double width_m, double height_m, int size_px, int* width, int* height);

/// The full path of 'program' if it is executable (a path) or found on PATH; empty if not.
std::string findProgram(const std::string& program);

/// Replays the run in 'run_dir' (run.json: map, strategy, start, config) with the same
/// strategy, and pipes one frame (knowledge map, frontiers, beam, path, trail, robot, a text
/// overlay) every speed / fps simulated seconds into ffmpeg, writing 'out_path' (a temporary
/// name, renamed when complete). Throws InputError (exit 2) when ffmpeg is not on PATH, the
/// run directory or options are bad, or the replay does not reproduce the recorded path
/// length (within 1e-9 m) and time.
VideoResult renderRunVideo(const std::string& run_dir, const std::string& out_path,
                           const VideoOptions& options = {});

}  // namespace exsim
