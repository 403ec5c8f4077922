"""ExplorationEnv: the reset/step contract."""
import numpy as np
import pytest

import exsim
from conftest import FAST


def check_obs(obs, shape=None):
    assert set(obs) >= {"knowledge", "pose"}
    assert obs["knowledge"].dtype == np.uint8 and obs["knowledge"].ndim == 2
    if shape:
        assert obs["knowledge"].shape == shape
    assert obs["pose"].shape == (3,)


def test_goal_env_contract():
    env = exsim.ExplorationEnv("simple", set=FAST)
    obs, info = env.reset(seed=1)
    a0 = info["explored_area_m2"]
    check_obs(obs)
    assert info["frontier_regions"] and {"nearest_cell", "centroid", "size"} <= set(
        info["frontier_regions"][0])
    assert info["status"] == "running"
    total, steps = 0.0, 0
    terminated = truncated = False
    while not (terminated or truncated) and steps < 100:
        regions = info["frontier_regions"]
        action = regions[0]["nearest_cell"] if regions else obs["robot_cell"]
        obs, reward, terminated, truncated, info = env.step(action)
        check_obs(obs)
        assert isinstance(reward, float) and reward >= 0
        total += reward
        steps += 1
    assert terminated and info["status"] == "complete"
    assert total == pytest.approx(info["explored_area_m2"] - a0)
    assert total > 10
    with pytest.raises(exsim.InputError):
        env.step((1, 1))
    img = env.render()
    assert img.ndim == 3 and img.shape[2] == 3


def test_reward_is_newly_known_free_area():
    env = exsim.ExplorationEnv("simple", set=FAST)
    obs, info = env.reset(seed=2)
    a0 = info["explored_area_m2"]
    obs, r, term, trunc, info = env.step(info["frontier_regions"][0]["nearest_cell"])
    assert r == pytest.approx(info["explored_area_m2"] - a0)
    assert r == pytest.approx(np.count_nonzero(obs["knowledge"] == exsim.FREE) * 0.05 ** 2
                              - a0, abs=1e-6)


def test_reset_is_reproducible():
    env = exsim.ExplorationEnv("simple", set=FAST)
    o1, _ = env.reset(seed=5)
    o2, _ = env.reset(seed=5)
    assert np.array_equal(o1["knowledge"], o2["knowledge"])
    assert np.array_equal(o1["pose"], o2["pose"])


def test_wheels_env_and_crop():
    env = exsim.ExplorationEnv("simple", action="wheels", crop=41, set=FAST,
                               decision_period_s=0.5)
    obs, info = env.reset(seed=1)
    check_obs(obs, (41, 41))
    t0 = info["time_s"]
    obs, r, term, trunc, info = env.step((0.3, 0.3))
    assert info["time_s"] == pytest.approx(t0 + 0.5, abs=0.02)
    obs, r, term, trunc, info = env.step((10.0, -10.0))  # clipped to the wheel bounds
    check_obs(obs, (41, 41))


def test_bad_env_arguments():
    with pytest.raises(exsim.InputError):
        exsim.ExplorationEnv("simple", action="teleport")
    env = exsim.ExplorationEnv("simple", set=FAST)
    with pytest.raises(exsim.InputError):
        env.step((1, 1))
