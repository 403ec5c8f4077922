"""Maps, config, run and bench: the CLI's behaviour from Python."""
import json
import math

import numpy as np
import pytest

import exsim
from conftest import FAST

WALL = {"wall_s", "planning_wall_s", "real_time_factor", "prep_wall_s"}


def strip_wall(d):
    return {k: v for k, v in d.items() if k not in WALL}


def assert_cli_message(msg, stderr):
    """The CLI prints 'exsim: error: MESSAGE'. A list of known strategies also names those
    registered from Python in this process, after the CLI's."""
    cli_msg = stderr.strip().removeprefix("exsim: error: ")
    assert msg == cli_msg or msg.startswith(cli_msg + ", "), (msg, cli_msg)


def test_version_matches_cli(cli):
    assert cli("--version").stdout.strip() == "exsim " + exsim.__version__


def test_maps_lists_bundled_maps(cli):
    names = [m["name"] for m in exsim.maps()]
    assert "simple" in names and "office-cluttered" in names
    table = cli("maps").stdout
    for n in names:
        assert n in table


def test_load_map_truth_is_readonly_uint8(simple_coarse):
    m = simple_coarse
    t = m.truth
    assert t.dtype == np.uint8 and t.shape == m.shape
    assert m.resolution == pytest.approx(0.05)
    assert m.size_m == pytest.approx((t.shape[1] * 0.05, t.shape[0] * 0.05))
    assert set(np.unique(t)) <= {exsim.FREE, exsim.OCCUPIED}
    assert not t.flags.writeable
    with pytest.raises(ValueError):
        t[0, 0] = 0
    # Row 0 is at the bottom: the border row is a wall, the cell at (x, y) is truth[j, i].
    i, j = m.world_to_cell(5.0, 4.0)
    assert t[j, i] == exsim.FREE


def test_generate_map_is_deterministic():
    a = exsim.generate_map("simple", 3, resolution=0.05)
    b = exsim.generate_map("simple", 3, resolution=0.05)
    assert np.array_equal(a.truth, b.truth)
    assert a.name == "simple-seed3"


def test_config_matches_cli_and_validates(cli):
    c = exsim.config(robot__radius_m=0.3)
    assert c["robot.radius_m"] == pytest.approx(0.3)
    assert exsim.config({"robot": {"radius_m": 0.3}}) == c
    assert exsim.config(set=["robot.radius_m=0.3"]) == c
    yaml_text = cli("config", "--set", "robot.radius_m=0.3").stdout
    assert "radius_m: 0.3" in yaml_text
    with pytest.raises(exsim.InputError) as e:
        exsim.config(set=["robot.nope=1"])
    r = cli("config", "--set", "robot.nope=1", check=False)
    assert r.returncode == 2
    assert_cli_message(str(e.value), r.stderr)
    assert "robot.nope" in str(e.value)


def test_bad_inputs_raise_input_error_with_cli_message(cli):
    cases = [
        (dict(map="no-such-map", strategy="ssrg"), ["--map", "no-such-map", "--strategy", "ssrg"]),
        (dict(map="simple", strategy="nope"), ["--map", "simple", "--strategy", "nope"]),
        (dict(map="simple", strategy="ssrg", set=["sim.time_limit_s=-1"]),
         ["--map", "simple", "--strategy", "ssrg", "--set", "sim.time_limit_s=-1"]),
    ]
    for kwargs, argv in cases:
        with pytest.raises(exsim.InputError) as e:
            exsim.run(**kwargs)
        r = cli("run", *argv, check=False)
        assert r.returncode == 2
        assert_cli_message(str(e.value), r.stderr)


def test_run_equals_cli_json(cli):
    py = exsim.run("simple", "ssrg", seed=4, set=FAST)
    out = cli("run", "--map", "simple", "--strategy", "ssrg", "--seed", "4",
              "--set", FAST[0]).stdout
    c = json.loads(out)
    assert list(py.keys()) == list(c.keys())
    assert strip_wall(py) == strip_wall(c)
    assert py["status"] == "complete"


def test_run_with_start_and_out(tmp_path, cli):
    py = exsim.run("simple", "cr", start=(2.0, 2.0, 0.5), set=FAST, out=tmp_path)
    c = json.loads(cli("run", "--map", "simple", "--strategy", "cr", "--start", "2,2,0.5",
                       "--set", FAST[0]).stdout)
    assert strip_wall(py) == strip_wall(c)
    assert (tmp_path / "run.json").exists() and (tmp_path / "trajectory.csv").exists()


def test_run_accepts_a_map_object(simple_coarse):
    a = exsim.run(simple_coarse, "srg", seed=1)
    b = exsim.run("simple", "srg", seed=1, set=FAST)
    assert strip_wall(a) == strip_wall(b)


def test_bench_rows(tmp_path):
    rows = exsim.bench({"maps": ["simple"], "starts": 2, "seed": 7, "strategies": ["ssrg", "cr"],
                        "set": FAST}, jobs=2, out=tmp_path)
    assert len(rows) == 4
    assert {r["strategy"] for r in rows} == {"ssrg", "cr"}
    assert all(r["status"] == "complete" for r in rows)
    assert (tmp_path / "summary.csv").exists()


def test_help_is_not_empty():
    import pydoc
    for obj in (exsim, exsim.run, exsim.Simulation, exsim.GoalSelector, exsim.GoalContext,
                exsim.ExplorationEnv, exsim.Map, exsim.FrontierRegion, exsim.config,
                exsim.register_strategy, exsim.bench):
        text = pydoc.render_doc(obj, renderer=pydoc.plaintext)
        assert len(text) > 200, obj
    assert "row 0" in exsim.Map.__doc__ and "bottom" in exsim.Map.__doc__


def test_run_releases_the_gil():
    """While exsim.run steps in one thread, Python code runs in another."""
    import threading
    import time

    done = threading.Event()
    result = {}

    def work():
        result["r"] = exsim.run("simple", "ssrg", seed=1)  # 1 cm: a few tenths of a second
        done.set()

    t = threading.Thread(target=work)
    ticks = 0
    t.start()
    while not done.is_set():
        ticks += 1
        time.sleep(0.001)
    t.join()
    assert result["r"]["status"] == "complete"
    assert ticks >= 20, ticks


def test_load_map_resolution_is_auto_by_default_as_in_the_cli(cli):
    # The CLI's default map.resolution_m is auto; load_map's default is the same.
    assert "resolution_m: auto" in cli("config").stdout
    # nav2-empty-room is a 0.1 m map: auto splits each cell into 2 x 2 of 0.05 m.
    native = exsim.load_map("nav2-empty-room", resolution="native")
    assert native.resolution == pytest.approx(0.1)
    auto = exsim.load_map("nav2-empty-room")
    assert auto.resolution == pytest.approx(0.05)
    assert auto.shape == (2 * native.shape[0], 2 * native.shape[1])
    assert np.array_equal(auto.truth[::2, ::2], native.truth)
    assert np.array_equal(auto.truth[1::2, 1::2], native.truth)
    for same in ("auto", None):
        assert np.array_equal(exsim.load_map("nav2-empty-room", resolution=same).truth, auto.truth)
    assert exsim.load_map("nav2-empty-room", resolution=0).resolution == pytest.approx(0.1)
    # A map already fine enough is left as it is; a number still resamples.
    assert exsim.load_map("simple").resolution == pytest.approx(0.01)
    assert exsim.load_map("nav2-empty-room", resolution=0.025).resolution == pytest.approx(0.025)
    with pytest.raises(exsim.InputError, match="map.resolution_m"):
        exsim.load_map("nav2-empty-room", resolution="fine")
