#!/usr/bin/env bash
# Cost per explored cell against map size (issue 19, "Scale"): one strategy from a few seeded
# starts on simple, office-empty and office-cluttered (1 cm), campus-roads (5 cm) and, unless
# --no-1cm-campus, campus-roads at 1 cm (150 M cells, ~2 GB, several minutes), one run at a
# time. Writes OUT/scale.csv (one row per run: cells explored, wall, CPU, peak RSS), OUT/scale.md
# (medians per case) and OUT/cpu-per-cell.svg (scripts/plot-scale.py). The figure is CPU time
# (user + sys of the process, preparation included): on a shared machine wall time also counts
# the other processes, CPU time does not.
# Usage: scripts/scale.sh [--out DIR] [--seeds N] [--strategy ID] [--exsim BIN] [--no-1cm-campus]
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
out=$root/docs/results/scale
seeds=3
strategy=ssrg
exsim=$root/build/release/bin/exsim
campus_1cm=1
while [ $# -gt 0 ]; do
  case $1 in
    --out) out=$2; shift 2 ;;
    --seeds) seeds=$2; shift 2 ;;
    --strategy) strategy=$2; shift 2 ;;
    --exsim) exsim=$2; shift 2 ;;
    --no-1cm-campus) campus_1cm=0; shift ;;
    *) echo "scale.sh: unknown argument '$1' (see the header of $0)" >&2; exit 2 ;;
  esac
done
[ -x "$exsim" ] || { echo "scale.sh: $exsim missing (make build-cli)" >&2; exit 2; }
mkdir -p "$out"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
# case name | map | resolution (m) | seeds
cases=("simple 1cm|simple|0.01|$seeds" "office-empty 1cm|office-empty|0.01|$seeds"
       "office-cluttered 1cm|office-cluttered|0.01|$seeds" "campus-roads 5cm|campus-roads|0.05|$seeds")
if [ "$campus_1cm" = 1 ]; then cases+=("campus-roads 1cm|campus-roads|0.01|1"); fi
"$exsim" maps >"$work/maps.txt"  # sizes in metres: the cells of the simulated grid
csv=$work/scale.csv
echo "case,map,seed,resolution_m,map_cells,explored_area_m2,explored_cells,exploration_time_s,wall_s,prep_wall_s,cpu_s,real_time_factor,peak_rss_mb,us_per_explored_cell,cpu_us_per_explored_cell" >"$csv"
for c in "${cases[@]}"; do
  IFS='|' read -r name map res n <<<"$c"
  for ((s = 1; s <= n; s++)); do
    dir=$work/run
    rm -rf "$dir"
    args=(run --map "$map" --strategy "$strategy" --seed "$s" --out "$dir"
          --set "map.resolution_m=$res")
    /usr/bin/time -f "%M %U %S" -o "$work/rss" "$exsim" "${args[@]}" >"$work/stdout.json"
    /usr/bin/python3 - "$dir/run.json" "$work/stdout.json" "$work/rss" "$name" "$map" "$s" \
      "$work/maps.txt" >>"$csv" <<'EOF'
import json, sys
run = json.load(open(sys.argv[1]))
run.update(json.load(open(sys.argv[2])))  # the wall-clock fields (prep_wall_s) are printed only
rss_kb, user_s, sys_s = open(sys.argv[3]).read().split()[-3:]
rss_kb, cpu = int(rss_kb), float(user_s) + float(sys_s)
res = float(run["config"]["map.resolution_m"])
cells = run["explored_area_m2"] / (res * res)
row = next(l.split() for l in open(sys.argv[7]) if l.split()[0] == sys.argv[5])
map_cells = round(float(row[2]) * float(row[4]) / (res * res))  # NAME KIND W x H ...
wall = run["wall_s"] + run["prep_wall_s"]
print(",".join(str(v) for v in [
    sys.argv[4], sys.argv[5], sys.argv[6], res, map_cells, run["explored_area_m2"], round(cells),
    run["exploration_time_s"], run["wall_s"], run["prep_wall_s"], round(cpu, 2),
    run["real_time_factor"], round(rss_kb / 1024, 1), round(1e6 * wall / cells, 4),
    round(1e6 * cpu / cells, 4)]))
EOF
    echo "scale.sh: $name seed $s done" >&2
  done
done
mv "$csv" "$out/scale.csv"
/usr/bin/python3 "$root/scripts/plot-scale.py" "$out/scale.csv" "$out/cpu-per-cell.svg" \
  >"$out/scale.md.tmp"
mv "$out/scale.md.tmp" "$out/scale.md"
cat "$out/scale.md"
