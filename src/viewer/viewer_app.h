#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "sim/debug_draw.h"
#include "sim/sim_config.h"
#include "sim/world.h"
#include "viewer/input_script.h"
#include "viewer/operator_input.h"

namespace exsim {

/// What `exsim view` opens. Defaults give a 1280 x 800 window at real time.
struct ViewerOptions {
  /// The map, prepared (see loadWorld).
  std::shared_ptr<const World> world;
  SimConfig config;
  /// Strategy id from the default registry; a manual one ("operator") puts the viewer in
  /// operator mode: keyboard driving, knowledge map only.
  std::string strategy = "ssrg";
  /// The start pose, and the seed it came from (written to run.json when has_seed).
  Pose2 start;
  bool has_seed = false;
  std::uint64_t seed = 0;
  /// When the run ends, save it here like `exsim run --out` (empty = nothing saved).
  std::string out_dir;
  /// Write a PNG of the window here after exit_after_s simulated seconds, then quit.
  std::string screenshot_path;
  /// Quit after this much simulated time or when the run ends; < 0 = stay open until closed.
  /// [Units: s]
  double exit_after_s = -1.0;
  /// Simulation speed: 1 = real time; ignored when max_speed.
  double speed = 1.0;
  /// Run as many ticks per frame as the frame budget allows.
  bool max_speed = false;
  /// Nobody watches (a batch run with exit_after_s): frames are few and the simulation gets
  /// nearly all the time.
  bool unattended = false;
  /// Timed key events replayed in operator mode (in simulated time).
  std::vector<ScriptedKey> script;
  OperatorControlConfig control;
  /// The layers shown at the start; unset = the viewer's defaults for the mode. The operator
  /// never sees the ground truth.
  std::optional<DrawLayers> layers;
  /// If set, the view starts centred on (x, y) showing 'theta' metres across the map's
  /// shorter screen side (x, y, size packed as a pose; size > 0). [Units: m]
  std::optional<Pose2> focus;
  /// Window size. [Limit: >= 320 x 240] [Units: px]
  int width = 1280;
  int height = 800;
  /// Print a line of frame statistics to stderr on exit.
  bool print_stats = true;
};

/// Opens the window and runs the simulation until the window is closed (or exit_after_s);
/// returns the process exit code (0). Throws InputError if no window can be opened.
int runViewer(const ViewerOptions& options);

}  // namespace exsim
