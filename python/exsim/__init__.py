"""exsim: exploration strategies for a robot with a continuously rotating scanner.

The Python face of the exsim simulator (the C++ core does the work; the GIL is released
while runs step).

Maps and configuration
    maps(), load_map(), generate_map(), Map, config(), strategies()
Runs
    run() -> the dict ``exsim run`` prints; bench() -> the rows of runs.csv
Step-wise simulation
    Simulation: step(), run(), knowledge (a zero-copy numpy view), frontier_regions(),
    metrics, trajectory, result(); with strategy=None the caller drives (set_goal(),
    set_wheels())
Strategies written in Python
    subclass GoalSelector, implement choose(self, ctx) -> (i, j) or None, then
    register_strategy("mine", MySelector); ctx is a GoalContext
A Gymnasium-shaped environment
    ExplorationEnv: reset() -> (obs, info), step(action) -> (obs, reward, terminated,
    truncated, info), render() -> RGB array

Conventions (docs/conventions.md): a cell is (i, j), column i along x and row j along y,
row 0 at the bottom (lowest y); a map or knowledge array ``a`` is H x W and ``a[j, i]`` is
cell (i, j), so ``numpy.flipud(a)`` shows it the usual way up. Cell values: 0 unknown,
1 free, 2 occupied. Positions are in metres, angles in radians, times in simulated seconds.
Bad input raises InputError with the CLI's message.
"""

import csv as _csv
import json as _json
import math as _math
import os as _os
import tempfile as _tempfile

from . import _exsim
from ._exsim import FrontierRegion, GoalContext, InputError, Map, StrategyError

__version__ = _exsim.__version__

__all__ = [
    "__version__", "InputError", "StrategyError", "Map", "FrontierRegion", "GoalContext",
    "GoalSelector", "Simulation", "ExplorationEnv", "maps", "load_map", "generate_map",
    "config", "strategies", "run", "bench", "register_strategy",
    "UNKNOWN", "FREE", "OCCUPIED",
]

#: Cell values of truth and knowledge arrays.
UNKNOWN, FREE, OCCUPIED = 0, 1, 2

Map.__doc__ = """A map as the simulation sees it (from load_map() or generate_map()).

Attributes:
    truth: read-only H x W uint8 numpy view of the ground truth (1 free, 2 occupied),
        row 0 at the bottom as in the C++ grid: truth[j, i] is cell (i, j).
    resolution: cell side in m.
    origin: world (x, y) in m of the lower-left corner of cell (0, 0).
    size_m: (width, height) in m.
    shape: (H, W) in cells.
    name, source: as listed by maps() or given by the caller.
Methods: save(prefix) writes PREFIX.yaml + PREFIX.pgm (ROS map_server form);
world_to_cell(x, y) and cell_to_world(i, j).
A Map passed to run()/Simulation is used as loaded: the config's map.* settings apply only
to a map given by name or path.
"""


def _setting_value(v):
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, (list, tuple)):
        if v and all(isinstance(p, (list, tuple)) for p in v):
            return ";".join(",".join(_setting_value(c) for c in p) for p in v)
        return ",".join(_setting_value(c) for c in v)
    if isinstance(v, float):
        return repr(v)
    return str(v)


def _flatten(d, prefix=""):
    out = []
    for k, v in d.items():
        key = prefix + str(k)
        if isinstance(v, dict):
            out.extend(_flatten(v, key + "."))
        else:
            out.append((key, v))
    return out


def _settings(config=None, set=None, overrides=None):
    """(config file or "", list of "key=value") from the forms the API accepts."""
    file = ""
    sets = []
    if config is None:
        pass
    elif isinstance(config, (str, _os.PathLike)):
        file = _os.fspath(config)
    elif isinstance(config, dict):
        items = _flatten(config)
        # scanner.preset resets the scanner's other keys: it goes first.
        items.sort(key=lambda kv: kv[0] != "scanner.preset")
        sets.extend(f"{k}={_setting_value(v)}" for k, v in items)
    else:
        raise InputError(f"config {config!r}: expected a YAML file path or a dict of settings")
    if overrides:
        sets.extend(f"{k.replace('__', '.')}={_setting_value(v)}" for k, v in overrides.items())
    if set is not None:
        if isinstance(set, str):
            set = [set]
        for s in set:
            if "=" not in s:
                raise InputError(f"--set '{s}': expected key=value")
            sets.append(s)
    return file, sets


def _map_arg(map):
    return map if isinstance(map, Map) else _os.fspath(map)


def maps():
    """The bundled maps, as ``exsim maps`` lists them: a list of dicts with name, kind,
    width_m, height_m, resolution_m, cells and source."""
    return _exsim.maps()


def load_map(name_or_path, resolution="auto", unknown_as="occupied"):
    """Loads a bundled map (by name, see maps()) or a map file (ROS .yaml, .png/.pgm,
    HouseExpo .json) as a Map, at the resolution ``exsim run`` would simulate it.

    Args:
        resolution: the simulation resolution, as map.resolution_m (docs/resolution.md):
            "auto" (the default, as the CLI's; None means the same) keeps the map's own
            cells unless they are coarser than min(0.05 m, robot radius / 3) for the
            default robot, and then splits each into k x k equal cells (a 0.1 m map loads
            at 0.05 m); "native" (or 0) keeps the map's own cells; a number resamples to
            that cell side in m (finer copies cells, coarser marks a cell occupied if any
            cell it covers is).
        unknown_as: what unknown input pixels become, "occupied" or "free".
    Raises InputError (the CLI's message) for an unknown map or a bad value.
    """
    return _exsim.load_map(_os.fspath(name_or_path), _resolution_text(resolution), unknown_as)


def _resolution_text(resolution):
    """map.resolution_m as the CLI reads it: "auto", "native" or a number (exactly)."""
    if resolution is None:
        return "auto"
    if isinstance(resolution, str):
        return resolution
    if isinstance(resolution, bool):
        raise InputError(f"resolution {resolution!r}: expected \"auto\", \"native\" or a number (m)")
    return repr(float(resolution))


def generate_map(kind, seed, resolution=None):
    """Generates a map of one of the paper's kinds ("simple", "office-empty",
    "office-cluttered", "campus-roads", "campus-buildings") from 'seed': the same seed gives
    the same map on every machine (as ``exsim map generate``). 'resolution' in m, None for
    the kind's default. Returns a Map named "KIND-seedN"."""
    return _exsim.generate_map(kind, int(seed), float(resolution or 0.0))


def config(overrides=None, *, file=None, set=None, **kwargs):
    """The effective configuration, as ``exsim config`` prints it, as a flat dict
    {"robot.max_wheel_speed_mps": 1.0, ...} of typed values.

    Settings come from (in order) the YAML 'file', the dict 'overrides' (flat dotted keys or
    nested sections), keyword overrides (``robot__radius_m=0.3`` for robot.radius_m) and
    'set' (a list of "key=value" strings, as --set). Validated as the CLI does: a bad key or
    value raises InputError naming it. The dict (or any part of it) can be passed back as
    the ``config=`` argument of run(), Simulation and ExplorationEnv.
    """
    f, sets = _settings(file, None, None)
    if overrides is not None:
        if not isinstance(overrides, dict):
            raise InputError(f"config overrides {overrides!r}: expected a dict")
        sets += _settings(overrides)[1]
    sets += _settings(None, set, kwargs)[1]
    return _exsim.config(f, sets)


def config_docs():
    """{key: one-line documentation} for every settable key."""
    return _exsim.config_docs()


def strategies():
    """The registered strategies (built-in and registered from Python): a list of dicts with
    id, description, selector, stop_at_goal, replan_when_goal_explored, manual."""
    return _exsim.strategies()


def run(map, strategy, seed=None, start=None, config=None, set=None, out=None):
    """One exploration run, as ``exsim run``; returns the dict it prints (same keys, same
    values for the same inputs but the wall-clock fields wall_s, planning_wall_s and
    real_time_factor).

    Args:
        map: a bundled map name, a map file path, or a Map.
        strategy: a strategy id (see strategies(); Python ones after register_strategy()).
        seed: random start (uniform over cells the robot fits in, as --seed; default 0).
        start: explicit start (x, y, theta) in m, m, rad (excludes seed).
        config: a YAML config file path or a dict of settings (see config()).
        set: a list of "key=value" overrides applied after 'config'.
        out: a directory to write run.json, trajectory.csv, timeline.csv, events.csv.
    The GIL is released while the run steps (a Python selector takes it per decision).
    Raises InputError for bad input, StrategyError when a Python selector fails.
    """
    if seed is not None and start is not None:
        raise InputError("--seed excludes --start")
    f, sets = _settings(config, set)
    return _exsim.run(_map_arg(map), strategy, seed, start, f, sets,
                      "" if out is None else _os.fspath(out))


def _typed(v):
    for t in (int, float):
        try:
            return t(v)
        except ValueError:
            pass
    return v


def bench(experiment, jobs=None, out=None, resume=False):
    """An experiment (maps x random starts x strategies), as ``exsim bench``; returns the
    rows of runs.csv as a list of dicts (numbers as int/float).

    Args:
        experiment: an experiment YAML file, or a dict of the same keys (maps, starts, seed,
            strategies, and any config section or 'set' list).
        jobs: worker threads (None: all cores). Results are identical for any jobs.
        out: the output directory (runs/, runs.csv, summary.csv); None = a new temporary
            directory. The figures are not drawn: ``exsim report`` / ``exsim bench`` do.
        resume: skip runs whose run.json exists in 'out'.
    Python selectors run in parallel with the C++ simulation of the other runs but one at a
    time (each choose() call holds the GIL).
    """
    out = _tempfile.mkdtemp(prefix="exsim-bench-") if out is None else _os.fspath(out)
    _os.makedirs(out, exist_ok=True)
    if isinstance(experiment, dict):
        path = _os.path.join(out, "experiment.yaml")
        with open(path, "w") as fh:  # JSON is YAML
            _json.dump(experiment, fh, indent=1)
    else:
        path = _os.fspath(experiment)
    _exsim.bench(path, out, int(jobs or 0), bool(resume))
    with open(_os.path.join(out, "runs.csv"), newline="") as fh:
        return [{k: _typed(v) for k, v in row.items()} for row in _csv.DictReader(fh)]


class GoalSelector:
    """Base class of goal selectors written in Python.

    Implement ``choose(self, ctx)``: called once per decision (when the strategy's timing
    asks for a new goal) with a GoalContext; return the cell (i, j) to go to, or
    ``((i, j), (fi, fj))`` (where to stand, and the frontier cell it looks into), or None
    when no goal is left (the run then makes its final scan and ends complete). A
    frontier cell is a fine goal: the simulation plans to the first cell reached that is the
    target or one of its 8-neighbours. One instance per run (it may keep state); the
    strategy's numbers (register_strategy(params=...)) are in ``self.params``.
    """

    params = {}

    def choose(self, ctx):
        """Returns the next goal cell (i, j), or None. See the class docstring."""
        raise NotImplementedError("a GoalSelector implements choose(self, ctx)")


def register_strategy(id, selector_class, stop_at_goal=True, replan_when_goal_explored=False,
                      description=None, params=None):
    """Registers strategy 'id': goals from 'selector_class' (a GoalSelector subclass, or any
    callable returning an object with choose(ctx)) under the paper's two timing switches.

    Args:
        stop_at_goal: stop and scan a full revolution at each goal (else replan at once).
        replan_when_goal_explored: replan when the goal's frontier is explored en route.
        params: {key: default} or {key: (default, min, max, doc)}: numbers settable as
            strategy.<id>.<key> (config/set), given to each instance as self.params.
    The id then works in run(), Simulation, bench() and their results. Registering the
    same id again replaces the class (same timing and params only).
    """
    specs = []
    for key, spec in (params or {}).items():
        if isinstance(spec, (tuple, list)):
            default, lo, hi = (float(x) for x in spec[:3])
            doc = spec[3] if len(spec) > 3 else key
        else:
            default, lo, hi, doc = float(spec), -_math.inf, _math.inf, key
        specs.append((key, doc, default, lo, hi))

    def factory(values, cls=selector_class):
        obj = cls()
        obj.params = dict(values)
        return obj

    name = getattr(selector_class, "__name__", str(selector_class))
    _exsim.register_selector(id, description or f"Python selector {name}", "python:" + name,
                             bool(stop_at_goal), bool(replan_when_goal_explored), specs, factory)


_MODES = ("stopped", "driving", "turning")


class Simulation:
    """One exploration run, stepped from Python.

    Args:
        map: a bundled map name, a map file, or a Map.
        strategy: a strategy id; None = the caller drives with set_goal() / set_wheels().
        seed, start, config, set: as in run().
        record_trajectory: record every tick's pose (trajectory, render's trail).
        stop_at_goal: with strategy=None, stop and scan on reaching a goal set by the caller.

    Every run starts with a stationary 360 degree scan (5 s with the default scanner). One
    tick is one beam period (dt, 1/72 s by default).
    """

    def __init__(self, map, strategy=None, seed=None, start=None, config=None, set=None,
                 record_trajectory=True, stop_at_goal=True):
        if seed is not None and start is not None:
            raise InputError("--seed excludes --start")
        f, sets = _settings(config, set)
        self._sim = _exsim.Simulation(_map_arg(map), strategy, seed, start, f, sets,
                                      bool(record_trajectory), bool(stop_at_goal))

    def step(self, n=1):
        """Advances n ticks (fewer if the run ends); returns True while the run goes on."""
        return self._sim.step(int(n))

    def run(self, until_s=None):
        """Steps until the run ends, or until simulated time until_s; returns self.status."""
        self._sim.run(until_s)
        return self._sim.status

    @property
    def done(self):
        """True once the run has ended."""
        return self._sim.done

    @property
    def status(self):
        """"running", "complete", "timeout", "stuck" or "finished" (caller ended it)."""
        return self._sim.status

    @property
    def time_s(self):
        """Simulated time in s."""
        return self._sim.time_s

    @property
    def dt(self):
        """The tick (one beam period) in s."""
        return self._sim.dt

    @property
    def pose(self):
        """The robot's pose (x, y, theta): m, m, rad."""
        return self._sim.pose

    @property
    def scanning(self):
        """True while a stationary full scan is under way."""
        return self._sim.scanning

    @property
    def knowledge(self):
        """The knowledge map: a zero-copy, read-only H x W uint8 numpy view (it changes as
        the run steps, without fetching it again). 0 unknown, 1 free, 2 occupied; row 0 at
        the bottom, knowledge[j, i] is cell (i, j). Copy it (.copy()) to keep a snapshot."""
        return self._sim.knowledge

    @property
    def resolution(self):
        """Cell side in m."""
        return self._sim.resolution

    @property
    def map(self):
        """The Map being explored."""
        return self._sim.map

    def frontier_regions(self):
        """The valid frontier regions that may be goals now (list of FrontierRegion)."""
        return self._sim.frontier_regions()

    @property
    def metrics(self):
        """The run.json fields so far (the dict run() returns, for the run until now)."""
        return self._sim.metrics

    def result(self):
        """The run's dict (as run() returns); final once done."""
        return self._sim.metrics

    @property
    def trajectory(self):
        """N x 7 float array, one row per tick: t, x, y, theta, v_left, v_right, mode
        (0 stopped, 1 driving, 2 turning). Empty with record_trajectory=False."""
        return self._sim.trajectory

    @property
    def goal(self):
        """The cell (i, j) the robot is planning to, or None."""
        return self._sim.goal

    def save(self, out):
        """Writes run.json, trajectory.csv, timeline.csv, events.csv into directory 'out'."""
        self._sim.save(_os.fspath(out))

    def render(self, max_side=800, truth=False):
        """An RGB image (H x W x 3 uint8, row 0 at the top) of the knowledge map, frontiers,
        path, trail and robot, drawn through the debug-draw path of the video and
        snapshots; the longer side is at most max_side pixels."""
        return self._sim.render(int(max_side), bool(truth))

    # The caller drives (strategy=None).

    def set_goal(self, x, y):
        """Goes to world point (x, y) in m: planned and followed as a strategy's goal (the
        motion guard, replanning on blocked paths, giving up after no progress). Takes effect
        at the next decision (after a running scan). See goal_status."""
        self._sim.set_goal(float(x), float(y))

    def set_goal_cell(self, cell):
        """As set_goal(), for cell (i, j)."""
        self._sim.set_goal_cell(tuple(int(c) for c in cell))

    def set_wheels(self, v_left, v_right):
        """Drives with these wheel speeds in m/s from the next tick on, until changed (each
        within +-robot.max_wheel_speed_mps, else InputError; the acceleration bound applies).
        The motion guard does not act on the caller's wheels; a contact stops the robot. The
        run ends "finished" once no valid frontier is left."""
        self._sim.set_wheels(float(v_left), float(v_right))

    @property
    def goal_status(self):
        """What became of the caller's last goal: "none", "pending" (set, not planned yet),
        "following", "reached" (after the stop-and-scan if stop_at_goal), "replanned"
        (a blocked path or contact made a new plan to it; still followed), "abandoned"
        (given up: no progress) or "unreachable" (no path; nothing planned)."""
        return self._sim.goal_status

    def step_goal(self, max_s=None):
        """Steps until goal_status is no longer "pending" or "following" (or max_s of
        simulated time, or the run ends); returns True while the run goes on."""
        ticks = 1 << 62 if max_s is None else max(1, int(round(max_s / self.dt)))
        return self._sim.step_goal(ticks)

    @property
    def max_wheel_speed_mps(self):
        """The wheel speed bound robot.max_wheel_speed_mps in m/s."""
        return self._sim.max_wheel_speed_mps

    @property
    def free_cells(self):
        """Known free cells."""
        return self._sim.free_cells


from .env import ExplorationEnv  # noqa: E402  (uses Simulation)
