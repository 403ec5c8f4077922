// exsim._exsim: the C++ side of the Python package. The package (python/exsim/__init__.py)
// wraps these functions with Python signatures and docstrings; the Simulation class and the
// selector plumbing live here because they hold C++ state.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <chrono>
#include <cmath>
#include <cstring>
#include <memory>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "experiment/experiment.h"
#include "experiment/run_output.h"
#include "experiment/single_run.h"
#include "grid/bundled_maps.h"
#include "grid/error.h"
#include "grid/map_generators.h"
#include "grid/map_io.h"
#include "py_context.h"
#include "py_selector.h"
#include "render/snapshot.h"
#include "robot/diff_drive.h"
#include "sim/goal_context.h"
#include "sim/sim_config.h"
#include "sim/simulation.h"

namespace exsim::py {

namespace {

/// A loaded or generated map (exsim.Map): the world runs share read-only.
struct PyMap {
  std::shared_ptr<const World> world;
};

SimConfig makeConfig(const std::string& file, const std::vector<std::string>& sets) {
  SimConfig config;
  if (!file.empty()) loadConfigFile(config, file);
  applySettings(config, sets);
  config.validate();
  return config;
}

pyb::object typedValue(const Parameter& p) {
  // A number set by a word ("auto") reads back as the word, as in exsim config.
  if (const auto* d = std::get_if<double*>(&p.target)) {
    for (const auto& [word, v] : p.keywords)
      if (**d == v) return pyb::str(word);
  }
  return std::visit(
      [](auto* v) -> pyb::object { return pyb::cast(*v); }, p.target);
}

std::shared_ptr<const World> worldOf(pyb::handle map, const SimConfig& config) {
  if (pyb::isinstance<PyMap>(map)) return map.cast<const PyMap&>().world;
  return loadWorld(pyb::str(map).cast<std::string>(), config);
}

Pose2 poseOf(pyb::handle start) {
  std::vector<double> v;
  try {
    v = start.cast<std::vector<double>>();
  } catch (const pyb::cast_error&) {
  }
  if (v.size() != 3 || !std::isfinite(v[0]) || !std::isfinite(v[1]) || !std::isfinite(v[2]))
    throw InputError("start " + pyb::repr(start).cast<std::string>() +
                     ": expected (x, y, theta) as three numbers (m, m, rad)");
  return {v[0], v[1], v[2]};
}

// The start the CLI would use: explicit, or drawn from the seed (default 0).
Pose2 startOf(const World& world, const SimConfig& config, pyb::handle start,
              std::uint64_t seed) {
  if (!start.is_none()) return poseOf(start);
  return startForSeed(world, config, seed);
}

void rejectManual(const std::string& id, const SimConfig& config) {
  if (makeStrategy(id, config)->manual())
    throw InputError("strategy '" + id +
                     "' is driven by hand: use exsim.Simulation(map, strategy=None) and "
                     "set_wheels() or set_goal()");
}

pyb::object jsonLoads(const std::string& text) {
  return pyb::module_::import("json").attr("loads")(text);
}

pyb::array_t<double> trajectoryArray(const std::vector<TrajectorySample>& t) {
  pyb::array_t<double> a({static_cast<pyb::ssize_t>(t.size()), pyb::ssize_t{7}});
  auto v = a.mutable_unchecked<2>();
  for (std::size_t k = 0; k < t.size(); ++k) {
    const auto i = static_cast<pyb::ssize_t>(k);
    v(i, 0) = t[k].t;
    v(i, 1) = t[k].pose.x;
    v(i, 2) = t[k].pose.y;
    v(i, 3) = t[k].pose.theta;
    v(i, 4) = t[k].v_left;
    v(i, 5) = t[k].v_right;
    v(i, 6) = static_cast<double>(static_cast<int>(t[k].mode));
  }
  return a;
}

// Steps 'sim' while 'more' says so, with the GIL released; every few thousand ticks it takes
// the GIL back to let Ctrl-C (or any pending signal handler) interrupt the run.
template <class More>
void stepReleased(Simulation& sim, More more) {
  pyb::gil_scoped_release release;
  for (std::int64_t k = 1; more() && sim.step(); ++k) {
    if ((k & 4095) == 0) {
      pyb::gil_scoped_acquire gil;
      if (PyErr_CheckSignals() != 0) throw pyb::error_already_set();
    }
  }
}

/// exsim.Simulation's C++ half.
class PySim {
 public:
  PySim(pyb::handle map, pyb::object strategy, pyb::object seed, pyb::handle start,
        const std::string& config_file, const std::vector<std::string>& sets,
        bool record_trajectory, bool stop_at_goal) {
    config_ = makeConfig(config_file, sets);
    std::unique_ptr<Strategy> s;
    if (strategy.is_none()) {
      auto c = std::make_unique<CallerStrategy>(config_.search, stop_at_goal);
      caller_ = c.get();
      s = std::move(c);
    } else {
      const std::string id = strategy.cast<std::string>();
      rejectManual(id, config_);
      s = makeStrategy(id, config_);
    }
    world_ = worldOf(map, config_);
    has_seed_ = start.is_none();
    seed_ = seed.is_none() ? 0 : seed.cast<std::uint64_t>();
    const Pose2 pose = startOf(*world_, config_, start, seed_);
    RecordOptions record;
    record.trajectory = record_trajectory;
    sim_ = std::make_unique<Simulation>(world_, config_, std::move(s), pose, record);
  }

  bool step(long long n) {
    long long k = 0;
    return stepWhile([&] { return k++ < n; });
  }

  bool runUntil(std::optional<double> until_s) {
    return stepWhile([&] { return !until_s || sim_->time() + 1e-12 < *until_s; });
  }

  // Steps until the caller's goal is no longer pending or followed, or at most 'max_ticks'.
  bool stepGoal(long long max_ticks) {
    needCaller("step_goal");
    long long k = 0;
    return stepWhile([&] {
      const CallerGoalStatus s = caller_->goalStatus();
      return k++ < max_ticks && (k == 1 || s == CallerGoalStatus::Pending ||
                                 s == CallerGoalStatus::Following);
    });
  }

  template <class More>
  bool stepWhile(More more) {
    check();
    try {
      stepReleased(*sim_, more);
    } catch (const pyb::error_already_set&) {
      throw;  // interrupted between ticks: the simulation is whole, it may go on
    } catch (...) {
      failed_ = true;
      throw;
    }
    afterSteps();
    return !done();
  }

  bool done() const { return sim_->status() != RunStatus::Running; }
  std::string status() const { return runStatusName(sim_->status()); }
  double time() const { return sim_->time(); }
  pyb::tuple pose() const {
    const Pose2 p = sim_->pose();
    return pyb::make_tuple(p.x, p.y, p.theta);
  }
  bool scanning() const { return sim_->scanning(); }
  std::size_t freeCount() const { return sim_->knowledge().freeCount(); }

  pyb::array knowledge(pyb::object self) const {
    const GridGeometry& g = sim_->knowledge().geometry();
    const auto* data = reinterpret_cast<const std::uint8_t*>(sim_->knowledge().states().data().data());
    pyb::array_t<std::uint8_t> a({static_cast<pyb::ssize_t>(g.height),
                                  static_cast<pyb::ssize_t>(g.width)},
                                 {static_cast<pyb::ssize_t>(g.width), pyb::ssize_t{1}}, data, self);
    a.attr("setflags")(pyb::arg("write") = false);
    return a;
  }

  pyb::list frontierRegions() const {
    const Pose2 p = sim_->pose();
    const auto& allowed = sim_->goalAllowed();
    return makeRegions(
        allowedFrontierRegions(sim_->knowledge(), {p.x, p.y}, allowed.empty() ? nullptr : &allowed),
        sim_->knowledge().geometry().width);
  }

  RunResult resultNow() const {
    RunResult r = sim_->result();
    r.has_seed = has_seed_;
    r.seed = seed_;
    if (sim_->status() == RunStatus::Running) {
      // The simulation fills these at the end; so far: the area known now, the coverage of
      // the last timeline sample (one per sim.timeline_period_s).
      const double res = world_->truth.geometry().resolution;
      r.metrics.explored_area_m2 = static_cast<double>(sim_->knowledge().freeCount()) * res * res;
      if (!r.timeline.empty()) {
        r.metrics.coverage = r.timeline.back().coverage;
        r.metrics.swept_coverage = r.timeline.back().swept_coverage;
        r.metrics.coverage_reachable = r.timeline.back().coverage_reachable;
      }
      r.metrics.swept_coverage_reachable = sim_->sweptCoverageReachable();
    }
    return r;
  }
  pyb::object metrics() const { return jsonLoads(runResultJson(resultNow(), nullptr, -1)); }
  pyb::array_t<double> trajectory() const { return trajectoryArray(sim_->result().trajectory); }
  void save(const std::string& dir) const { writeRunDirectory(dir, resultNow(), config_); }

  pyb::array render(int max_side, bool truth) const {
    DrawLayers layers;
    layers.truth = truth;
    std::vector<Vec2> trail;
    for (const auto& s : sim_->result().trajectory) trail.push_back({s.pose.x, s.pose.y});
    const RgbImage img = snapshotImage(*sim_, layers, trail, max_side);
    pyb::array_t<std::uint8_t> a({static_cast<pyb::ssize_t>(img.height()),
                                  static_cast<pyb::ssize_t>(img.width()), pyb::ssize_t{3}});
    std::memcpy(a.mutable_data(), img.pixels().data(), img.pixels().size() * sizeof(Rgb));
    return a;
  }

  void setGoalCell(pyb::handle cell) {
    check();
    needCaller("set_goal");
    const GridGeometry& g = world_->truth.geometry();
    std::vector<long long> v;
    try {
      v = cell.cast<std::vector<long long>>();
    } catch (const pyb::cast_error&) {
    }
    if (v.size() != 2)
      throw InputError("goal " + pyb::repr(cell).cast<std::string>() +
                       ": expected a cell (i, j), two integers");
    const Cell c{static_cast<int>(v[0]), static_cast<int>(v[1])};
    if (!g.contains(c))
      throw InputError("goal cell (" + std::to_string(v[0]) + ", " + std::to_string(v[1]) +
                       ") lies outside the map (" + std::to_string(g.width) + " x " +
                       std::to_string(g.height) + " cells)");
    caller_->setGoal(c);
  }

  void setGoal(double x, double y) {
    const GridGeometry& g = world_->truth.geometry();
    const Cell c = g.toCell(x, y);
    if (!g.contains(c))
      throw InputError("goal (" + std::to_string(x) + ", " + std::to_string(y) +
                       ") lies outside the map, which covers x in [" +
                       std::to_string(g.origin_x) + ", " + std::to_string(g.origin_x + g.widthM()) +
                       "), y in [" + std::to_string(g.origin_y) + ", " +
                       std::to_string(g.origin_y + g.heightM()) + ") m");
    setGoalCell(pyb::make_tuple(c.x, c.y));
  }

  void setWheels(double left, double right) {
    check();
    needCaller("set_wheels");
    const double vm = config_.robot.max_wheel_speed_mps;
    if (!std::isfinite(left) || !std::isfinite(right) || std::abs(left) > vm + 1e-12 ||
        std::abs(right) > vm + 1e-12)
      throw InputError("set_wheels(" + std::to_string(left) + ", " + std::to_string(right) +
                       "): each wheel speed must lie within +-robot.max_wheel_speed_mps = " +
                       std::to_string(vm) + " m/s");
    caller_->setWheelMode(true);
    const double b = config_.robot.half_axle_m;
    sim_->setManualCommand(0.5 * (left + right), (right - left) / (2.0 * b));
  }

  std::string goalStatus() const {
    return caller_ == nullptr ? "none" : callerGoalStatusName(caller_->goalStatus());
  }
  pyb::object goal() const {
    if (const auto g = sim_->goal()) return pyb::make_tuple(g->x, g->y);
    return pyb::none();
  }
  const SimConfig& config() const { return config_; }
  const Simulation& sim() const { return *sim_; }
  PyMap map() const { return {world_}; }

 private:
  void check() const {
    if (failed_)
      throw std::runtime_error("this simulation ended with an error (raised before); make a new one");
  }
  void needCaller(const char* what) const {
    if (caller_ == nullptr)
      throw InputError(std::string(what) + "(): only a simulation made with strategy=None is "
                       "driven by the caller");
  }
  // A caller driving the wheels is done when no valid frontier is left (as a strategy's run
  // completes): the simulation's manual path never ends by itself.
  void afterSteps() {
    if (caller_ != nullptr && caller_->wheelMode() && !done() &&
        !sim_->knowledge().anyValidFrontier()) {
      sim_->finishManual();
      sim_->step();
    }
  }

  SimConfig config_;
  std::shared_ptr<const World> world_;
  std::unique_ptr<Simulation> sim_;
  CallerStrategy* caller_ = nullptr;
  bool has_seed_ = true;
  std::uint64_t seed_ = 0;
  bool failed_ = false;
};

pyb::dict mapInfo(const BundledMapInfo& m) {
  pyb::dict d;
  d["name"] = m.name;
  d["kind"] = m.kind;
  d["width_m"] = m.width_m;
  d["height_m"] = m.height_m;
  d["resolution_m"] = m.resolution_m;
  d["cells"] = m.cells;
  d["source"] = m.source;
  return d;
}

}  // namespace

}  // namespace exsim::py

PYBIND11_MODULE(_exsim, m) {
  using namespace exsim;
  using namespace exsim::py;
  m.doc() = "The C++ core of the exsim Python package (use 'import exsim').";
  m.attr("__version__") = EXSIM_VERSION;

  pyb::register_exception<InputError>(m, "InputError", PyExc_ValueError);
  m.attr("InputError").attr("__doc__") =
      "Bad user input (a map, a config key or value, an argument): the message is the CLI's.";
  pyb::register_exception<SelectorError>(m, "StrategyError", PyExc_RuntimeError);
  m.attr("StrategyError").attr("__doc__") =
      "A goal selector written in Python raised (the message carries its traceback) or "
      "returned something that is not a cell: the run ended.";

  bindContext(m);

  m.def("maps", [] {
    pyb::list out;
    for (const auto& info : bundledMaps()) out.append(mapInfo(info));
    return out;
  });

  pyb::class_<PyMap>(m, "Map")
      .def_property_readonly("name", [](const PyMap& p) { return p.world->name; },
                             "The name runs report (bundled name, file stem, or KIND-seedN).")
      .def_property_readonly("source", [](const PyMap& p) { return p.world->source; },
                             "Where the map came from.")
      .def_property_readonly("resolution",
                             [](const PyMap& p) { return p.world->truth.geometry().resolution; },
                             "Cell side in m.")
      .def_property_readonly("origin",
                             [](const PyMap& p) {
                               const auto& g = p.world->truth.geometry();
                               return pyb::make_tuple(g.origin_x, g.origin_y);
                             },
                             "World (x, y) in m of the lower-left corner of cell (0, 0).")
      .def_property_readonly("size_m",
                             [](const PyMap& p) {
                               const auto& g = p.world->truth.geometry();
                               return pyb::make_tuple(g.widthM(), g.heightM());
                             },
                             "(width, height) in m.")
      .def_property_readonly("shape",
                             [](const PyMap& p) {
                               const auto& g = p.world->truth.geometry();
                               return pyb::make_tuple(g.height, g.width);
                             },
                             "(H, W): rows and columns of the truth array.")
      .def_property_readonly("truth",
                             [](pyb::object self) {
                               const PyMap& p = self.cast<const PyMap&>();
                               const auto& g = p.world->truth.geometry();
                               const auto* data = reinterpret_cast<const std::uint8_t*>(
                                   p.world->truth.data().data());
                               pyb::array_t<std::uint8_t> a(
                                   {static_cast<pyb::ssize_t>(g.height),
                                    static_cast<pyb::ssize_t>(g.width)},
                                   {static_cast<pyb::ssize_t>(g.width), pyb::ssize_t{1}}, data,
                                   self);
                               a.attr("setflags")(pyb::arg("write") = false);
                               return a;
                             },
                             "Read-only H x W uint8 view of the ground truth: 1 free, 2 occupied. "
                             "Row 0 is at the bottom (lowest y), as in the C++ grid: truth[j, i] "
                             "is cell (i, j); numpy.flipud() shows it the usual way up.")
      .def("save",
           [](const PyMap& p, const std::string& prefix) {
             RawMap raw;
             raw.cells = p.world->truth;
             raw.geometry = raw.cells.geometry();
             saveRosMap(prefix, raw);
           },
           pyb::arg("prefix"), "Writes PREFIX.yaml + PREFIX.pgm (ROS map_server form).")
      .def("world_to_cell",
           [](const PyMap& p, double x, double y) {
             const Cell c = p.world->truth.geometry().toCell(x, y);
             return pyb::make_tuple(c.x, c.y);
           },
           pyb::arg("x"), pyb::arg("y"), "The cell (i, j) holding world point (x, y) in m.")
      .def(
          "cell_to_world",
          [](const PyMap& p, int i, int j) {
            const Vec2 c = p.world->truth.geometry().cellCenter({i, j});
            return pyb::make_tuple(c.x, c.y);
          },
          pyb::arg("i"), pyb::arg("j"), "The centre (x, y) in m of cell (i, j).");

  // 'resolution' is map.resolution_m's text: auto, native or a number, as the CLI reads it.
  m.def("load_map", [](const std::string& name, const std::string& resolution,
                       const std::string& unknown_as) {
    SimConfig config;
    applySetting(config, "map.resolution_m", resolution);
    applySetting(config, "map.unknown_as", unknown_as);
    return PyMap{loadWorld(name, config)};
  });

  m.def("generate_map", [](const std::string& kind, std::uint64_t seed, double resolution_m) {
    const MapKind k = parseMapKind(kind);
    TruthMap truth = generateMap(k, seed, resolution_m);
    return PyMap{World::prepare(kind + "-seed" + std::to_string(seed),
                                "generated: " + kind + " seed " + std::to_string(seed),
                                std::move(truth))};
  });

  m.def("config", [](const std::string& file, const std::vector<std::string>& sets) {
    SimConfig config = makeConfig(file, sets);
    pyb::dict d;
    d["scanner.preset"] = config.scanner.preset;
    for (const Parameter& p : describeParameters(config)) d[pyb::str(p.key)] = typedValue(p);
    return d;
  });
  m.def("config_docs", [] {
    SimConfig config;
    pyb::dict d;
    for (const Parameter& p : describeParameters(config)) d[pyb::str(p.key)] = p.doc;
    return d;
  });
  m.def("config_yaml", [](const std::string& file, const std::vector<std::string>& sets) {
    return configToYaml(makeConfig(file, sets));
  });

  m.def("strategies", [] {
    pyb::list out;
    const auto& reg = defaultStrategyRegistry();
    for (const auto& id : reg.ids()) {
      const StrategyInfo& info = reg.info(id);
      pyb::dict d;
      d["id"] = id;
      d["description"] = info.description;
      d["selector"] = info.selector;
      d["stop_at_goal"] = info.timing.stop_at_goal;
      d["replan_when_goal_explored"] = info.timing.replan_when_goal_explored;
      d["manual"] = info.manual;
      out.append(d);
    }
    return out;
  });

  m.def("run", [](pyb::handle map, const std::string& strategy, pyb::object seed, pyb::handle start,
                  const std::string& config_file, const std::vector<std::string>& sets,
                  const std::string& out) {
    // The same steps, in the same order, as exsim run (src/cli/cmd_run.cpp).
    SimConfig config = makeConfig(config_file, sets);
    rejectManual(strategy, config);
    const auto prep_start = std::chrono::steady_clock::now();
    auto world = worldOf(map, config);
    const std::uint64_t s = seed.is_none() ? 0 : seed.cast<std::uint64_t>();
    const Pose2 pose = startOf(*world, config, start, s);
    RecordOptions record;
    record.trajectory = !out.empty();
    Simulation sim(world, config, makeStrategy(strategy, config), pose, record);
    const double prep_wall_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - prep_start).count();
    stepReleased(sim, [] { return true; });
    RunResult result = sim.result();
    result.has_seed = start.is_none();
    result.seed = s;
    if (!out.empty()) writeRunDirectory(out, result, config);
    pyb::object d = jsonLoads(runResultJson(result, nullptr, -1));
    d["prep_wall_s"] = prep_wall_s;  // as exsim run prints it
    return d;
  });

  m.def("bench", [](const std::string& path, const std::string& out, int jobs, bool resume) {
    const ExperimentSpec spec = loadExperiment(path);
    BenchOptions options;
    options.jobs = jobs;
    options.resume = resume;
    std::string table;
    {
      pyb::gil_scoped_release release;
      const auto records = runExperiment(spec, out, options);
      table = summaryTable(summarize(spec, records));
    }
    return table;
  });

  m.def("register_selector", [](const std::string& id, const std::string& description,
                                const std::string& selector_name, bool stop_at_goal,
                                bool replan_when_goal_explored, pyb::list params,
                                pyb::object factory) {
    std::vector<StrategyParamSpec> specs;
    for (pyb::handle h : params) {
      auto t = h.cast<pyb::tuple>();
      StrategyParamSpec s;
      s.key = t[0].cast<std::string>();
      s.doc = t[1].cast<std::string>();
      s.default_value = t[2].cast<double>();
      s.min = t[3].cast<double>();
      s.max = t[4].cast<double>();
      specs.push_back(s);
    }
    registerPythonStrategy(id, description, selector_name,
                           TimingPolicy{stop_at_goal, replan_when_goal_explored}, specs,
                           std::move(factory));
  });

  pyb::class_<PySim>(m, "Simulation", "The C++ half of exsim.Simulation (use that).")
      .def(pyb::init<pyb::handle, pyb::object, pyb::object, pyb::handle, const std::string&,
                     const std::vector<std::string>&, bool, bool>())
      .def("step", &PySim::step)
      .def("run", &PySim::runUntil)
      .def("step_goal", &PySim::stepGoal)
      .def_property_readonly("done", &PySim::done)
      .def_property_readonly("status", &PySim::status)
      .def_property_readonly("time_s", &PySim::time)
      .def_property_readonly("pose", &PySim::pose)
      .def_property_readonly("scanning", &PySim::scanning)
      .def_property_readonly("free_cells", &PySim::freeCount)
      .def_property_readonly("dt", [](const PySim& s) {
        return 1.0 / s.config().scanner.beamRate();
      })
      .def_property_readonly("knowledge",
                             [](pyb::object self) { return self.cast<const PySim&>().knowledge(self); })
      .def("frontier_regions", &PySim::frontierRegions)
      .def_property_readonly("metrics", &PySim::metrics)
      .def_property_readonly("trajectory", &PySim::trajectory)
      .def("save", &PySim::save)
      .def("render", &PySim::render)
      .def("set_goal", &PySim::setGoal)
      .def("set_goal_cell", &PySim::setGoalCell)
      .def("set_wheels", &PySim::setWheels)
      .def_property_readonly("goal_status", &PySim::goalStatus)
      .def_property_readonly("goal", &PySim::goal)
      .def_property_readonly("map", &PySim::map)
      .def_property_readonly("max_wheel_speed_mps",
                             [](const PySim& s) { return s.config().robot.max_wheel_speed_mps; })
      .def_property_readonly("resolution", [](const PySim& s) {
        return s.sim().knowledge().geometry().resolution;
      });
}
