#!/usr/bin/env python3
"""The issue's two speed checks (a benchmark, not a test):

1. A selector written in Python, called once per decision, against the same selector in C++:
   NearestEuclid below makes the same goals as the built-in nearest-euclid, so both runs are
   identical and only the selector's cost differs.
2. exsim.run() against the CLI (exsim run), the same run.

    PYTHONPATH=build/release/python /usr/bin/python3 python/benchmarks/speed.py [--reps 5]

Runs are interleaved and repeated; the medians of the ratios are printed. 'sim wall' is the
run's own wall_s (time spent in the simulation's steps, the Python selector included);
'cpu' is the CPU time of the whole call (for Python the process's over the call, all
threads: world preparation uses several; for the CLI the child process's), which a machine shared with other jobs
disturbs much less than wall time. The selector comparison runs on a Map loaded once; the
CLI comparison loads the map by name in both.

Measured on a shared 2-core machine (office-cluttered at 1 cm, seeds 1-2, 2-3 reps each):
Python/C++ selector median 1.01-1.05 (sim wall and CPU); exsim.run/CLI sim wall median
0.94-1.05 across three sessions (the same library loop; the spread is the machine's load).
"""
import argparse
import json
import math
import os
import resource
import statistics
import subprocess
import time

import exsim


class NearestEuclid(exsim.GoalSelector):
    def choose(self, ctx):
        best, best_d = None, math.inf
        for r in ctx.frontier_regions:
            d = ctx.euclidean_distance(r.nearest_cell)
            if d < best_d:
                best, best_d = r.nearest_cell, d
        return best


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--map", default="office-cluttered")
    ap.add_argument("--reps", type=int, default=5)
    ap.add_argument("--seeds", default="1,2")
    ap.add_argument("--cli", default=os.path.join(os.path.dirname(exsim.__file__), "..", "..",
                                                  "bin", "exsim"))
    a = ap.parse_args()
    exsim.register_strategy("py-nearest-euclid", NearestEuclid, stop_at_goal=True)
    world = exsim.load_map(a.map)
    sel, call = [], []

    def child_cpu():
        u = resource.getrusage(resource.RUSAGE_CHILDREN)
        return u.ru_utime + u.ru_stime

    for seed in (int(s) for s in a.seeds.split(",")):
        for rep in range(a.reps):
            t0 = time.process_time()
            py = exsim.run(world, "py-nearest-euclid", seed=seed)
            t1 = time.process_time()
            cpp = exsim.run(world, "nearest-euclid", seed=seed)
            t2 = time.process_time()
            assert py["path_length_m"] == cpp["path_length_m"], "not the same run"
            sel.append((py["wall_s"] / cpp["wall_s"], (t1 - t0) / (t2 - t1)))

            c0 = child_cpu()
            r = subprocess.run([a.cli, "run", "--map", a.map, "--strategy", "ssrg", "--seed",
                                str(seed)], capture_output=True, text=True, check=True)
            cpu_cli = child_cpu() - c0
            c = json.loads(r.stdout)
            t0 = time.process_time()
            p = exsim.run(a.map, "ssrg", seed=seed)
            cpu_py = time.process_time() - t0
            assert p["path_length_m"] == c["path_length_m"]
            call.append((p["wall_s"] / c["wall_s"], cpu_py / cpu_cli))
            print(f"seed {seed} rep {rep}: python/C++ selector: sim wall {sel[-1][0]:.3f}, "
                  f"cpu {sel[-1][1]:.3f} ({py['replans']} decisions); exsim.run/CLI: sim wall "
                  f"{call[-1][0]:.3f}, cpu {call[-1][1]:.3f}", flush=True)
    med = statistics.median
    print(f"median python/C++ selector (nearest-euclid, {a.map}): sim wall "
          f"{med(s for s, _ in sel):.3f}, cpu {med(t for _, t in sel):.3f}")
    print(f"median exsim.run/CLI (ssrg, {a.map}): sim wall "
          f"{med(s for s, _ in call):.3f}, cpu {med(t for _, t in call):.3f}")


if __name__ == "__main__":
    main()
