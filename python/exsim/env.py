"""ExplorationEnv: exploration as a Gymnasium-shaped environment (without depending on it)."""

import numpy as np

from . import InputError, Simulation, OCCUPIED


class ExplorationEnv:
    """Exploration of one map as an environment with Gymnasium's Env API (reset, step,
    render), without importing gymnasium.

    Args:
        map: a bundled map name, a map file, or a Map.
        config, set: settings as in exsim.run().
        action: "goal": an action is a goal cell (i, j), planned and followed until it is
            reached (after a stop-and-scan if stop_at_goal), given up, replanned (a blocked
            path or a contact), found unreachable, or max_step_s of simulated time has
            passed; then step() returns. "wheels": an action is (v_left, v_right) in m/s,
            clipped to +-robot.max_wheel_speed_mps, held for decision_period_s.
        crop: None for the whole knowledge map in obs["knowledge"], or a side in cells: a
            crop x crop window centred on the robot's cell (outside the map: OCCUPIED).
        decision_period_s: simulated time of one "wheels" step.
        max_step_s: at most this much simulated time per "goal" step.
        stop_at_goal: "goal" mode: stop and scan a full revolution at each reached goal.
        reward: "area" (default): the newly known free area in m^2 over the step, minus
            time_penalty per simulated second; or a callable f(info_before, info_after)
            -> float over the info dicts.
        record_trajectory: keep the trajectory (render() draws it as a trail).
        render_max_side: longer side of render()'s image in pixels.

    obs is a dict of numpy arrays: "knowledge" (uint8, 0 unknown, 1 free, 2 occupied, row 0
    at the bottom; a copy), "pose" (x, y, theta as float64), "robot_cell" (i, j as int64).
    info holds the run.json fields so far (see exsim.run), "frontier_regions" (a list of
    dicts with id, nearest_cell, centroid, size), "goal_status" (goal mode) and "time_s".
    terminated: the run ended complete (no valid frontier left) or stuck; truncated: it hit
    sim.time_limit_s.
    """

    metadata = {"render_modes": ["rgb_array"]}
    render_mode = "rgb_array"

    def __init__(self, map, config=None, action="goal", crop=None, set=None,
                 decision_period_s=0.25, max_step_s=120.0, stop_at_goal=True, reward="area",
                 time_penalty=0.0, record_trajectory=True, render_max_side=600):
        if action not in ("goal", "wheels"):
            raise InputError(f"action '{action}': expected \"goal\" or \"wheels\"")
        if crop is not None and (int(crop) != crop or crop < 1):
            raise InputError(f"crop {crop!r}: expected None or a positive number of cells")
        if not (reward == "area" or callable(reward)):
            raise InputError(f"reward {reward!r}: expected \"area\" or a callable")
        self._map, self._config, self._set = map, config, set
        self.action = action
        self.crop = None if crop is None else int(crop)
        self.decision_period_s = float(decision_period_s)
        self.max_step_s = float(max_step_s)
        self.stop_at_goal = bool(stop_at_goal)
        self.reward = reward
        self.time_penalty = float(time_penalty)
        self.record_trajectory = bool(record_trajectory)
        self.render_max_side = int(render_max_side)
        self.sim = None
        self._info = None

    def reset(self, seed=None, options=None):
        """Starts a new run and returns (obs, info) after the initial 360 degree scan.

        seed draws the start (as exsim.run's seed; None = 0); options may hold "start":
        (x, y, theta) instead.
        """
        options = options or {}
        start = options.get("start")
        self.sim = Simulation(self._map, None, None if start is not None else (seed or 0),
                              start, self._config, self._set, self.record_trajectory,
                              self.stop_at_goal)
        while self.sim.scanning and not self.sim.done:
            self.sim.step(1)
        self._info = self._make_info()
        return self._obs(), self._info

    def step(self, action):
        """Applies one action; returns (obs, reward, terminated, truncated, info)."""
        if self.sim is None:
            raise InputError("step() before reset()")
        if self.sim.done:
            raise InputError("step() after the episode ended: call reset()")
        before = self._info
        if self.action == "goal":
            cell = tuple(int(c) for c in np.asarray(action).reshape(-1)[:2])
            self.sim.set_goal_cell(cell)
            self.sim.step_goal(self.max_step_s)
        else:
            vm = self.sim.max_wheel_speed_mps
            v = np.clip(np.asarray(action, dtype=float).reshape(-1)[:2], -vm, vm)
            self.sim.set_wheels(float(v[0]), float(v[1]))
            self.sim.step(max(1, int(round(self.decision_period_s / self.sim.dt))))
        info = self._make_info()
        self._info = info
        if self.reward == "area":
            r = (info["explored_area_m2"] - before["explored_area_m2"]
                 - self.time_penalty * (info["time_s"] - before["time_s"]))
        else:
            r = float(self.reward(before, info))
        status = self.sim.status
        terminated = status in ("complete", "stuck", "finished")
        truncated = status == "timeout"
        return self._obs(), float(r), terminated, truncated, info

    def render(self):
        """An RGB array (H x W x 3 uint8) drawn through the same debug-draw path as the video."""
        if self.sim is None:
            raise InputError("render() before reset()")
        return self.sim.render(self.render_max_side)

    def close(self):
        """Drops the simulation."""
        self.sim = None

    def _make_info(self):
        info = self.sim.metrics
        info["time_s"] = self.sim.time_s
        info["goal_status"] = self.sim.goal_status
        info["frontier_regions"] = [
            {"id": r.id, "nearest_cell": r.nearest_cell, "centroid": r.centroid, "size": r.size}
            for r in self.sim.frontier_regions()
        ]
        return info

    def _obs(self):
        k = self.sim.knowledge
        x, y, th = self.sim.pose
        m = self.sim.map
        i, j = m.world_to_cell(x, y)
        if self.crop is None:
            view = k.copy()
        else:
            c = self.crop
            view = np.full((c, c), OCCUPIED, dtype=np.uint8)
            j0, i0 = j - c // 2, i - c // 2
            h, w = k.shape
            sj0, si0 = max(j0, 0), max(i0, 0)
            sj1, si1 = min(j0 + c, h), min(i0 + c, w)
            if sj1 > sj0 and si1 > si0:
                view[sj0 - j0:sj1 - j0, si0 - i0:si1 - i0] = k[sj0:sj1, si0:si1]
        return {"knowledge": view, "pose": np.array([x, y, th], dtype=np.float64),
                "robot_cell": np.array([i, j], dtype=np.int64)}
