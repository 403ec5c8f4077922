#!/usr/bin/env bash
# Times `exsim reference` on every bundled map against `exsim run` (ssrg) from the same start:
# the tour must not cost more wall time than exploring the map does. Prints a markdown table.
# Usage: scripts/reference_times.sh [EXSIM] [SEED]
set -euo pipefail
exsim=${1:-build/release/bin/exsim}
seed=${2:-1}
now() { date +%s.%N; }
echo "| map | viewpoints | tour [m] | tour [s] | solver | reference wall [s] | run wall [s] | ratio | run exploration time [s] | CR path | CR time |"
echo "|---|---:|---:|---:|---|---:|---:|---:|---:|---:|---:|"
for map in $("$exsim" maps | awk 'NR > 1 {print $1}'); do
  t0=$(now)
  ref=$("$exsim" reference --map "$map" --seed "$seed" --json)
  t1=$(now)
  run=$("$exsim" run --map "$map" --strategy ssrg --seed "$seed")
  t2=$(now)
  /usr/bin/python3 - "$map" "$t0" "$t1" "$t2" "$ref" "$run" <<'PY'
import json, sys
m, t0, t1, t2, ref, run = sys.argv[1:]
r, x = json.loads(ref), json.loads(run)
rw, xw = float(t1) - float(t0), float(t2) - float(t1)
vp = r.get("viewpoint_count", len(r["viewpoints"]))
print(f"| {m} | {vp} | {r['tour_length_m']:.1f} | {r['tour_time_s']:.0f} | {r['cover_solver']} | "
      f"{rw:.2f} | {xw:.2f} | {rw / xw:.2f} | {x['exploration_time_s']:.0f} | "
      f"{x['path_length_m'] / r['tour_length_m']:.2f} | {x['exploration_time_s'] / r['tour_time_s']:.2f} |")
PY
done
