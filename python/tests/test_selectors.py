"""Goal selectors written in Python."""
import math

import numpy as np
import pytest

import exsim
from conftest import FAST
from test_api import strip_wall


class ClosestByPath(exsim.GoalSelector):
    """'closest' rewritten from ctx: the valid frontier cell with the smallest path distance."""

    def choose(self, ctx):
        best, best_d = None, math.inf
        for r in ctx.frontier_regions:
            for c in r.cells:
                d = ctx.path_distance(c, within_m=best_d)
                if d < best_d:
                    best, best_d = (int(c[0]), int(c[1])), d
        return best


class NearestEuclid(exsim.GoalSelector):
    """The built-in nearest-euclid, in Python: the same goals, so the same run."""

    def choose(self, ctx):
        best, best_d = None, math.inf
        for r in ctx.frontier_regions:
            d = ctx.euclidean_distance(r.nearest_cell)
            if d < best_d:
                best, best_d = r.nearest_cell, d
        return best


class ViaClosestFrontier(exsim.GoalSelector):
    def choose(self, ctx):
        cf = ctx.closest_frontier()
        return None if cf is None else (cf["goal"], cf["frontier"])


class Raising(exsim.GoalSelector):
    def choose(self, ctx):
        if ctx.time_s > 0:
            raise ZeroDivisionError("selector bug here")
        return None


class Outside(exsim.GoalSelector):
    def choose(self, ctx):
        return (-5, 10**6)


class Probe(exsim.GoalSelector):
    seen = {}

    def choose(self, ctx):
        k = ctx.knowledge
        cell = ctx.world_to_cell(*ctx.pose[:2])
        Probe.seen.update(
            pose=ctx.pose, time_s=ctx.time_s, shape=k.shape, writeable=k.flags.writeable,
            robot_cell=ctx.robot_cell, cell=cell, centre=ctx.cell_to_world(cell),
            gain=ctx.information_gain(cell), here=ctx.path_distance(cell),
            regions=len(ctx.frontier_regions), params=dict(self.params))
        Probe.seen["ctx"] = ctx
        return None


exsim.register_strategy("py-closest", ClosestByPath, stop_at_goal=True)
exsim.register_strategy("py-euclid", NearestEuclid, stop_at_goal=True)
exsim.register_strategy("py-bffpq", ViaClosestFrontier, stop_at_goal=True)
exsim.register_strategy("py-raise", Raising)
exsim.register_strategy("py-outside", Outside)
exsim.register_strategy("py-probe", Probe, params={"alpha": (2.0, 0.0, 10.0, "a number")})


def test_registered_strategies_are_listed():
    ids = [s["id"] for s in exsim.strategies()]
    assert {"py-closest", "py-euclid", "ssrg"} <= set(ids)


def test_context_offers_what_the_cpp_context_offers():
    exsim.run("simple", "py-probe", seed=1, set=FAST + ["strategy.py-probe.alpha=3"])
    s = Probe.seen
    assert s["writeable"] is False and len(s["shape"]) == 2
    assert s["cell"] == s["robot_cell"]
    assert s["time_s"] == pytest.approx(5.0, abs=0.1)  # after the initial scan
    assert s["gain"] >= 0 and s["here"] == pytest.approx(0.0, abs=0.2)
    assert s["regions"] > 0
    assert s["params"] == {"alpha": 3.0}
    with pytest.raises(RuntimeError):
        s["ctx"].pose  # only valid during choose()


def test_python_nearest_euclid_is_the_builtin():
    """The same goals as the C++ selector: the same run, every field."""
    for seed in (1, 2):
        py = exsim.run("simple", "py-euclid", seed=seed, set=FAST)
        cpp = exsim.run("simple", "nearest-euclid", seed=seed, set=FAST)
        py.pop("strategy"), cpp.pop("strategy")
        assert strip_wall(py) == strip_wall(cpp)


def test_python_closest_frontier_is_ssrg():
    """Returning ctx.closest_frontier()'s goal is the paper's selector: the same run as ssrg."""
    py = exsim.run("simple", "py-bffpq", seed=3, set=FAST)
    cpp = exsim.run("simple", "ssrg", seed=3, set=FAST)
    for k in ("path_length_m", "exploration_time_s", "status", "stops", "coverage"):
        assert py[k] == cpp[k], k


def test_closest_by_path_distance_matches_ssrg():
    """'closest' rebuilt from ctx.path_distance over the region cells.

    BFFPQ (ssrg's selector) takes the first goal cell its Dijkstra pops: a traversable cell
    next to a valid frontier cell, by its own distance. The Python selector takes the frontier
    cell with the smallest path distance (its nearest traversable neighbour's distance plus
    that one step), and the simulation plans to the first neighbour of it popped. The two
    can differ on ties and by that last step (1 or sqrt 2 cells), so goals may differ by a
    cell. What must match: the first goal within one cell, and over the whole run the same
    status and path length and exploration time within 2 % (measured: identical runs on
    these seeds at 5 cm; at 1 cm within 0.8 % on seeds 1-5).
    """
    for seed in (1, 2, 5):
        a = exsim.Simulation("simple", "py-closest", seed=seed, set=FAST)
        b = exsim.Simulation("simple", "ssrg", seed=seed, set=FAST)
        for s in (a, b):
            while s.goal is None and not s.done:
                s.step(1)
        ga, gb = a.goal, b.goal
        assert max(abs(ga[0] - gb[0]), abs(ga[1] - gb[1])) <= 1, (seed, ga, gb)
        ra, rb = a.run(), b.run()
        assert ra == rb == "complete"
        ma, mb = a.result(), b.result()
        assert ma["path_length_m"] == pytest.approx(mb["path_length_m"], rel=0.02), seed
        assert ma["exploration_time_s"] == pytest.approx(mb["exploration_time_s"], rel=0.02), seed


def test_raising_selector_gives_a_clean_error():
    with pytest.raises(exsim.StrategyError) as e:
        exsim.run("simple", "py-raise", seed=1, set=FAST)
    msg = str(e.value)
    assert "ZeroDivisionError: selector bug here" in msg
    assert "Traceback" in msg and "test_selectors.py" in msg
    sim = exsim.Simulation("simple", "py-raise", seed=1, set=FAST)
    with pytest.raises(exsim.StrategyError):
        sim.run()
    with pytest.raises(RuntimeError):
        sim.step()  # the run has ended with the error
    # And the process goes on fine.
    assert exsim.run("simple", "ssrg", seed=1, set=FAST)["status"] == "complete"


def test_goal_outside_the_map_is_an_error():
    with pytest.raises(exsim.StrategyError, match="outside the map"):
        exsim.run("simple", "py-outside", seed=1, set=FAST)


def test_python_selector_in_bench_with_jobs(tmp_path):
    exp = {"maps": ["simple"], "starts": 2, "seed": 3, "strategies": ["py-euclid", "nearest-euclid"],
           "set": FAST}
    rows = exsim.bench(exp, jobs=2, out=tmp_path)
    by = {}
    for r in rows:
        by.setdefault(r["start"] if "start" in r else r["start_index"], {})[r["strategy"]] = r
    for runs in by.values():
        assert runs["py-euclid"]["path_length_m"] == runs["nearest-euclid"]["path_length_m"]


def test_raising_selector_in_bench(tmp_path):
    with pytest.raises(exsim.StrategyError):
        exsim.bench({"maps": ["simple"], "starts": 2, "seed": 3, "strategies": ["py-raise"],
                     "set": FAST}, jobs=2, out=tmp_path)


def test_reregistering():
    exsim.register_strategy("py-euclid", NearestEuclid, stop_at_goal=True)  # same settings: ok
    with pytest.raises(exsim.InputError):
        exsim.register_strategy("py-euclid", NearestEuclid, stop_at_goal=False)
    with pytest.raises(exsim.InputError):
        exsim.register_strategy("ssrg", NearestEuclid)
