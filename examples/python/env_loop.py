#!/usr/bin/env python3
"""A step-wise loop with exsim.ExplorationEnv: a hand-written policy picks goal cells.

    PYTHONPATH=build/release/python /usr/bin/python3 examples/python/env_loop.py [--out FILE.ppm]

The policy takes, of the frontier regions in info, the largest among the three whose
centroid is nearest to the robot. Each step prints the goal, what became of it, the reward
(newly known free area in m^2) and the simulated time; --out writes the last render() as a
PPM image (no imaging library needed).
"""
import argparse
import math

import numpy as np

import exsim


def policy(obs, info):
    x, y, _ = obs["pose"]
    regions = sorted(info["frontier_regions"],
                     key=lambda r: math.hypot(r["centroid"][0] - x, r["centroid"][1] - y))[:3]
    if not regions:
        return tuple(obs["robot_cell"])
    return max(regions, key=lambda r: r["size"])["nearest_cell"]


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--map", default="simple")
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--out", default=None)
    a = ap.parse_args()
    env = exsim.ExplorationEnv(a.map, set=["map.resolution_m=0.05"], crop=None)
    obs, info = env.reset(seed=a.seed)
    total = 0.0
    for k in range(200):
        action = policy(obs, info)
        obs, reward, terminated, truncated, info = env.step(action)
        total += reward
        print(f"step {k:3d}: goal {tuple(int(c) for c in action)!s:<12} {info['goal_status']:<11}"
              f" reward {reward:6.2f} m^2  t = {info['time_s']:6.1f} s")
        if terminated or truncated:
            break
    print(f"{info['status']}: {total:.1f} m^2 newly known after the initial scan, in {info['time_s']:.1f} s, "
          f"path {info['path_length_m']:.1f} m, coverage {info['coverage']:.3f}")
    if a.out:
        img = env.render()
        with open(a.out, "wb") as fh:
            fh.write(b"P6 %d %d 255\n" % (img.shape[1], img.shape[0]))
            fh.write(np.ascontiguousarray(img).tobytes())
        print(f"wrote {a.out}")


if __name__ == "__main__":
    main()
