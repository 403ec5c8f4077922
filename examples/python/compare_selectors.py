#!/usr/bin/env python3
"""Write a goal selector in Python and compare it with the built-in ssrg and info-gain.

    PYTHONPATH=build/release/python /usr/bin/python3 examples/python/compare_selectors.py

Runs bench() over three maps x a few random starts x three strategies (every strategy starts
from the same poses) and prints mean path length and exploration time per map and strategy.
With matplotlib installed (Debian: python3-matplotlib) it also writes a bar plot.
Options: --starts N, --jobs N, --out DIR, --resolution M (simulation cell side; default
0.05 m, which keeps the whole example around a minute on 2 cores; 0 = the maps' own 1 cm).
"""
import argparse
import math
import os
import statistics
import sys

import exsim


class LongFrontierNearby(exsim.GoalSelector):
    """Goes to the frontier region with the best ratio of path distance to frontier length:
    a long frontier (much unknown behind it) is worth a longer drive."""

    def choose(self, ctx):
        best, best_score = None, math.inf
        res = ctx.resolution
        for r in ctx.frontier_regions:
            d = ctx.path_distance(r.nearest_cell)
            if math.isinf(d):
                continue
            length_m = r.size * res
            score = (d + 1.0) / math.sqrt(length_m + res)
            if score < best_score:
                best, best_score = r.nearest_cell, score
        return best


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--starts", type=int, default=3)
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--out", default="results/python-compare")
    ap.add_argument("--resolution", type=float, default=0.05)
    a = ap.parse_args()

    # Stop and scan at each goal, keep going when the goal is explored en route (as ssrg).
    exsim.register_strategy("long-frontier", LongFrontierNearby, stop_at_goal=True,
                            description="Python example: path distance over frontier length")
    maps = ["simple", "office-empty", "office-cluttered"]
    strategies = ["long-frontier", "ssrg", "info-gain"]
    experiment = {"maps": maps, "starts": a.starts, "seed": 2010, "strategies": strategies}
    if a.resolution > 0:
        experiment["set"] = [f"map.resolution_m={a.resolution}"]
    rows = exsim.bench(experiment, jobs=a.jobs, out=a.out)

    cells = {}
    for r in rows:
        cells.setdefault((r["map"], r["strategy"]), []).append(r)
    print(f"{len(rows)} runs ({len(maps)} maps x {a.starts} starts x {len(strategies)} "
          f"strategies), results in {a.out}")
    print(f"{'map':<18}{'strategy':<15}{'complete':>9}{'path m':>10}{'time s':>10}{'coverage':>10}")
    for m in maps:
        for s in strategies:
            rs = cells[(m, s)]
            done = sum(r["status"] == "complete" for r in rs)
            print(f"{m:<18}{s:<15}{done:>6}/{len(rs):<2}"
                  f"{statistics.mean(r['path_length_m'] for r in rs):>10.1f}"
                  f"{statistics.mean(r['exploration_time_s'] for r in rs):>10.1f}"
                  f"{statistics.mean(r['coverage'] for r in rs):>10.3f}")

    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("matplotlib is not installed (Debian: apt-get install python3-matplotlib): "
              "no bar plot", file=sys.stderr)
        return
    fig, axes = plt.subplots(1, 2, figsize=(10, 4))
    width = 0.8 / len(strategies)
    for ax, key, label in ((axes[0], "path_length_m", "path length (m)"),
                           (axes[1], "exploration_time_s", "exploration time (s)")):
        for k, s in enumerate(strategies):
            ys = [statistics.mean(r[key] for r in cells[(m, s)]) for m in maps]
            ax.bar([i + k * width for i in range(len(maps))], ys, width, label=s)
        ax.set_xticks([i + width for i in range(len(maps))], maps)
        ax.set_ylabel(label)
    axes[0].legend()
    fig.tight_layout()
    path = os.path.join(a.out, "compare.png")
    fig.savefig(path)
    print(f"wrote {path}")


if __name__ == "__main__":
    main()
