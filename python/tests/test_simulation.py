"""Step-wise simulation: the knowledge view, metrics, the caller driving."""
import math

import numpy as np
import pytest

import exsim
from conftest import FAST
from test_api import strip_wall


def test_knowledge_is_zero_copy_and_readonly():
    sim = exsim.Simulation("simple", "ssrg", seed=2, set=FAST)
    k = sim.knowledge
    assert k.dtype == np.uint8 and not k.flags.writeable
    before = int(np.count_nonzero(k))
    sim.step(72)
    assert int(np.count_nonzero(k)) > before  # the same array, changed by step()
    with pytest.raises(ValueError):
        k[0, 0] = 1


def test_stepwise_equals_run():
    sim = exsim.Simulation("simple", "crs", seed=3, set=FAST)
    assert not sim.done and sim.status == "running"
    sim.step(10)
    assert sim.time_s == pytest.approx(10 * sim.dt)
    assert sim.run(until_s=20.0) == "running"
    assert sim.time_s == pytest.approx(20.0, abs=sim.dt)
    mid = sim.metrics
    assert mid["status"] == "running" and mid["explored_area_m2"] > 0
    assert sim.run() == "complete"
    assert strip_wall(sim.result()) == strip_wall(exsim.run("simple", "crs", seed=3, set=FAST))
    t = sim.trajectory
    assert t.shape[1] == 7 and t.shape[0] > 100
    assert t[-1, 0] == pytest.approx(sim.time_s - sim.dt)
    x, y, th = sim.pose
    assert (t[-1, 1], t[-1, 2]) == pytest.approx((x, y))


def test_frontier_regions_and_render():
    sim = exsim.Simulation("simple", "ssrg", seed=1, set=FAST)
    sim.step(360)  # the initial scan
    regions = sim.frontier_regions()
    assert regions
    r = regions[0]
    assert r.size == len(r.cells) and r.cells.shape == (r.size, 2)
    assert tuple(r.nearest_cell) in {tuple(c) for c in r.cells}
    img = sim.render(max_side=300)
    assert img.dtype == np.uint8 and img.ndim == 3 and img.shape[2] == 3
    assert max(img.shape[:2]) <= 300


def test_caller_set_goal():
    sim = exsim.Simulation("simple", None, seed=1, set=FAST)
    sim.step(360)
    assert sim.goal_status == "none"
    r = max(sim.frontier_regions(), key=lambda r: r.size)
    x, y = r.centroid
    i, j = r.nearest_cell
    sim.set_goal(*sim.map.cell_to_world(i, j))
    assert sim.goal_status == "pending"
    sim.step_goal(max_s=120)
    assert sim.goal_status in ("reached", "replanned", "abandoned")
    m = sim.metrics
    assert m["strategy"] == "caller" and m["path_length_m"] > 0


def test_caller_unreachable_goal_is_reported():
    sim = exsim.Simulation("simple", None, seed=1, set=FAST)
    sim.step(360)
    sim.set_goal_cell((0, 0))  # the border wall
    sim.step_goal(max_s=5)
    assert sim.goal_status == "unreachable"
    assert not sim.done


def test_caller_set_wheels():
    sim = exsim.Simulation("simple", None, seed=1, set=FAST)
    x0, y0, th0 = sim.pose
    sim.set_wheels(0.2, 0.3)
    sim.step(72)
    x1, y1, th1 = sim.pose
    assert math.hypot(x1 - x0, y1 - y0) > 0.1
    assert th1 != pytest.approx(th0)
    with pytest.raises(exsim.InputError):
        sim.set_wheels(5.0, 0.0)


def test_caller_methods_need_strategy_none():
    sim = exsim.Simulation("simple", "ssrg", seed=1, set=FAST)
    with pytest.raises(exsim.InputError):
        sim.set_wheels(0.1, 0.1)


def test_bad_start_raises():
    with pytest.raises(exsim.InputError):
        exsim.Simulation("simple", "ssrg", start=(0.0, 0.0, 0.0))
    with pytest.raises(exsim.InputError):
        exsim.Simulation("simple", "ssrg", start=(1.0, 2.0))
