#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "cli/commands.h"
#include "cli/common.h"
#include "experiment/single_run.h"
#include "grid/error.h"
#include "strategy/operator_strategy.h"
#include "strategy/strategy.h"

#ifdef EXSIM_HAS_VIEWER
#include "viewer/input_script.h"
#include "viewer/layer_list.h"
#include "viewer/viewer_app.h"
#endif

namespace exsim::cli {

namespace {

struct ViewArgs {
  std::string map, strategy, start, config, out, screenshot, input_script, speed, layers, focus,
      area;
  std::uint64_t seed = 0;
  std::vector<std::string> sets;
  bool operator_mode = false;
  double exit_after_s = -1.0;
  int width = 1280, height = 800;
};

void view(const ViewArgs& a, bool explicit_start, bool explicit_speed) {
#ifndef EXSIM_HAS_VIEWER
  (void)a;
  (void)explicit_start;
  (void)explicit_speed;
  throw InputError(
      "the viewer was not built (it needs SDL2 and Dear ImGui at configure time: libsdl2-dev, "
      "libimgui-dev; and EXSIM_BUILD_VIEWER=ON)");
#else
  if (a.operator_mode && !a.strategy.empty() && a.strategy != kOperatorStrategyId)
    throw InputError("--operator and --strategy " + a.strategy + " contradict each other");
  const std::string strategy =
      a.operator_mode ? kOperatorStrategyId : (a.strategy.empty() ? "ssrg" : a.strategy);
  const bool manual = defaultStrategyRegistry().create(strategy)->manual();
  if (!a.input_script.empty() && !manual)
    throw InputError("--input-script drives the operator: add --operator");
  if (a.width < 320 || a.height < 240)
    throw InputError("--width/--height: expected a window of at least 320 x 240 pixels");
  double speed = 1.0;
  bool max_speed = false;
  if (explicit_speed) {
    if (a.speed == "max") {
      max_speed = true;
    } else {
      std::size_t used = 0;
      try {
        speed = std::stod(a.speed, &used);
      } catch (const std::exception&) {
        used = 0;
      }
      if (used != a.speed.size() || !std::isfinite(speed) || speed < 1.0 || speed > 1000.0)
        throw InputError("--speed '" + a.speed + "': expected a factor in [1, 1000] or 'max'");
    }
  } else {
    // Nobody watches a batch run: as fast as it goes.
    max_speed = a.exit_after_s >= 0.0;
  }
  ViewerOptions o;
  if (!a.layers.empty()) {
    o.layers = parseLayerList(a.layers);
    if (manual && o.layers->truth)
      throw InputError("--layers truth: the operator sees only the knowledge map");
  }
  if (!a.focus.empty()) {
    const std::string expected = "--focus '" + a.focus + "': expected X,Y,SIZE in metres, SIZE > 0";
    try {
      o.focus = parsePose(a.focus, "--focus");
    } catch (const InputError&) {
      throw InputError(expected);
    }
    if (!(o.focus->theta > 0.0)) throw InputError(expected);
  }
  o.script = a.input_script.empty() ? std::vector<ScriptedKey>{} : loadInputScript(a.input_script);
  std::vector<std::string> sets = a.sets;
  if (!a.area.empty()) sets.push_back("exploration.area=" + a.area);
  o.config = loadSimConfig(a.config, sets);
  o.world = loadWorld(a.map, o.config);
  if (explicit_start) {
    o.start = parsePose(a.start, "--start");
  } else {
    o.start = startForSeed(*o.world, o.config, a.seed);
    o.has_seed = true;
    o.seed = a.seed;
  }
  o.strategy = strategy;
  o.out_dir = a.out;
  o.screenshot_path = a.screenshot;
  o.exit_after_s = a.exit_after_s;
  o.speed = speed;
  o.max_speed = max_speed;
  o.unattended = a.exit_after_s >= 0.0 && !explicit_speed;
  o.width = a.width;
  o.height = a.height;
  const int code = runViewer(o);
  if (code != 0) throw InputError("the viewer failed");
#endif
}

}  // namespace

void addViewCommands(CLI::App& app) {
  auto args = std::make_shared<ViewArgs>();
  CLI::App* v = app.add_subcommand(
      "view", "Watch a strategy explore, or drive the robot yourself (--operator), in a window");
  v->add_option("--map", args->map,
                "Bundled map name or map file (ROS .yaml, .png/.pgm, HouseExpo .json)")
      ->required();
  auto* strategy =
      v->add_option("--strategy", args->strategy, "Strategy id (ssrg, srg, crs, cr; default ssrg)");
  auto* op = v->add_flag("--operator", args->operator_mode,
                         "Drive with the keyboard, seeing only the knowledge map (strategy "
                         "'operator'): arrows/WASD, Space stops, F or Enter finishes");
  op->excludes(strategy);
  auto* seed = v->add_option("--seed", args->seed,
                             "Random start: uniform over free cells the robot fits in (default 0)");
  auto* start = v->add_option("--start", args->start, "Explicit start pose X,Y,THETA (m, m, rad)");
  seed->excludes(start);
  v->add_option("--config", args->config, "YAML config file (see exsim config)");
  v->add_option("--set", args->sets, "Override one setting, key=value (repeatable)");
  v->add_option("--area", args->area, "Exploration area X0,Y0,X1,Y1 (m), as exsim run --area");
  v->add_option("--out", args->out,
                "When the run ends, write run.json, trajectory.csv, timeline.csv, events.csv here "
                "(as exsim run --out)");
  auto* exit_after = v->add_option("--exit-after", args->exit_after_s,
                                   "Quit after S simulated seconds, or when the run ends; runs "
                                   "as fast as possible unless --speed is given")
                         ->check(CLI::NonNegativeNumber);
  v->add_option("--screenshot", args->screenshot,
                "Write a PNG of the window when quitting after --exit-after")
      ->needs(exit_after);
  v->add_option("--input-script", args->input_script,
                "Replay timed key events (operator): lines 'TIME down|up KEY', TIME in "
                "simulated seconds");
  v->add_option("--layers", args->layers,
                "Layers shown at the start, comma separated: truth, knowledge, frontiers, valid, "
                "wave, grid-path, path, beam, trail, robot (or none)");
  v->add_option("--focus", args->focus,
                "Start the view centred on X,Y showing SIZE metres across (m, m, m); default: "
                "the whole map");
  auto* speed = v->add_option("--speed", args->speed,
                              "Simulation speed: a factor of real time in [1, 1000], or 'max'");
  v->add_option("--width", args->width, "Window width in pixels (default 1280)");
  v->add_option("--height", args->height, "Window height in pixels (default 800)");
  v->callback([args, start, speed] { view(*args, start->count() > 0, speed->count() > 0); });
}

}  // namespace exsim::cli
