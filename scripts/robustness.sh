#!/bin/bash
# The robustness suite of issue 20: maps at every resolution, robots and scanners of other
# sizes; every run must end complete with 0 contacts, or stuck with a stated reason, or be
# refused at the edge with a message (exit 2, e.g. no start pose fits).
#
#   scripts/robustness.sh [--quick] [--jobs N] [--exsim BIN] [--out DIR]
#
# Writes DIR/runs.tsv (one row per run) and DIR/robustness.md (the table), prints the summary
# and exits 1 if any run is neither complete-with-0-contacts nor explained. --quick runs the
# small subset the CTest robustness.quick runs (label robustness).
set -euo pipefail

here=$(cd "$(dirname "$0")/.." && pwd)
exsim="$here/build/release/bin/exsim"
out="$here/build/robustness"
jobs=2
quick=0
while [ $# -gt 0 ]; do
  case "$1" in
    --quick) quick=1 ;;
    --jobs) jobs=$2; shift ;;
    --exsim) exsim=$2; shift ;;
    --out) out=$2; shift ;;
    *) echo "robustness.sh: unknown argument '$1'" >&2; exit 2 ;;
  esac
  shift
done
mkdir -p "$out/maps" "$out/runs"
# Plain C numbers (the runs print with '.').
export LC_ALL=C

real_maps=(aces-building intel-lab lse-arena mit-csail nav2-depot nav2-empty-room nav2-warehouse
           turtlebot3-world willow-garage)
kinds=(simple office-empty office-cluttered campus-roads campus-buildings)
paper=(ssrg srg crs cr)

# Map files at other resolutions, as a user would bring them (exsim map convert / generate).
mkmap() {  # NAME SOURCE RESOLUTION [generate]
  local f="$out/maps/$1"
  [ -f "$f.yaml" ] && return 0
  if [ "${4:-}" = generate ]; then
    "$exsim" map generate "$2" --seed 1 --resolution "$3" --out "$f" >/dev/null
  else
    "$exsim" map convert "$2" --resolution "$3" --out "$f" >/dev/null
  fi
}

# One line per run: id, map argument, strategy, extra --set arguments (';'-separated).
plan="$out/plan.txt"
: >"$plan"
add() { echo "$1|$2|$3|${4:-}" >>"$plan"; }

if [ "$quick" = 1 ]; then
  # A few minutes on 2 cores: the coarse cases that used to end stuck, forced coarse cells,
  # the small and the large robot, the short scanner.
  mkmap nav2-depot@0.5 nav2-depot 0.5
  mkmap simple@0.25 simple 0.25
  for s in ssrg cr; do
    add "nav2-depot@0.5-file/$s" "$out/maps/nav2-depot@0.5.yaml" $s
    add "simple@0.25-file/$s" "$out/maps/simple@0.25.yaml" $s
    add "nav2-empty-room@0.5-forced/$s" nav2-empty-room $s "map.resolution_m=0.5"
  done
  add "lse-arena/r0.15/ssrg" lse-arena ssrg "robot.radius_m=0.15"
  add "nav2-depot/r0.6/crs" nav2-depot crs "robot.radius_m=0.6"
  add "turtlebot3-world/range5/srg" turtlebot3-world srg "scanner.max_range_m=5"
else
  # A. Every bundled real map, the four paper strategies: the file as it is (auto), resampled
  #    to a 0.02 m file and a 0.25 m file (auto), and forced to 0.25 m simulation cells.
  for m in "${real_maps[@]}"; do
    mkmap "$m@0.02" "$m" 0.02
    mkmap "$m@0.25" "$m" 0.25
    for s in "${paper[@]}"; do
      add "$m/$s" "$m" $s
      add "$m@0.02-file/$s" "$out/maps/$m@0.02.yaml" $s
      add "$m@0.25-file/$s" "$out/maps/$m@0.25.yaml" $s
      add "$m@0.25-forced/$s" "$m" $s "map.resolution_m=0.25"
    done
  done
  # B. The generated kinds at 0.01, 0.05, 0.1 m (drawn at that resolution) and a 0.25 m file
  #    (the 0.1 m map converted), ssrg and cr. Not campus-* at 0.01 m: 150 M cells (several
  #    GB a run); campus at 0.05 m is the bundled resolution.
  for k in "${kinds[@]}"; do
    for r in 0.01 0.05 0.1; do
      case "$k@$r" in campus-*@0.01) continue ;; esac
      mkmap "$k@$r" "$k" $r generate
    done
    mkmap "$k@0.25" "$out/maps/$k@0.1.yaml" 0.25
    for r in 0.01 0.05 0.1 0.25; do
      [ -f "$out/maps/$k@$r.yaml" ] || continue
      for s in ssrg cr; do add "$k@$r-file/$s" "$out/maps/$k@$r.yaml" $s; done
    done
  done
  # C. Robot radius 0.15 and 0.6 m, scanner range 5 m (30 m is the default of A and B), on
  #    one map of each family (small arena, office, real SLAM office, outdoor coarse file),
  #    the four strategies: the cross product with every resolution would be ~1000 runs.
  mkmap campus-roads@0.5 campus-roads 0.5
  #    The 150 x 100 m campus with a 5 m scanner takes longer than the default hour: 4 h.
  for m in turtlebot3-world office-cluttered willow-garage "$out/maps/campus-roads@0.5.yaml"; do
    name=$(basename "$m" .yaml)
    long=""
    case "$name" in campus-*) long=";sim.time_limit_s=14400" ;; esac
    for s in "${paper[@]}"; do
      add "$name/r0.15/$s" "$m" $s "robot.radius_m=0.15"
      add "$name/r0.6/$s" "$m" $s "robot.radius_m=0.6"
      add "$name/range5/$s" "$m" $s "scanner.max_range_m=5$long"
      add "$name/r0.6+range5/$s" "$m" $s "robot.radius_m=0.6;scanner.max_range_m=5$long"
    done
  done
fi

runone() {  # LINE
  local id map strat sets
  IFS='|' read -r id map strat sets <<<"$1"
  local args=(run --map "$map" --strategy "$strat" --seed 1)
  if [ -n "$sets" ]; then
    IFS=';' read -r -a kv <<<"$sets"
    for s in "${kv[@]}"; do args+=(--set "$s"); done
  fi
  local f="$out/runs/${id//\//__}"
  local rc=0
  "$exsim" "${args[@]}" >"$f.json" 2>"$f.err" || rc=$?
  # One row file per run: parallel workers writing rows to one shared stream can interleave.
  /usr/bin/python3 - "$id" "$rc" "$f.json" "$f.err" "$sets" >"$f.row" <<'EOF'
import json, sys
rid, rc, jf, ef, sets = sys.argv[1:]
err = open(ef).read().strip().replace("\t", " ").replace("\n", " / ")
try:
    j = json.load(open(jf))
except Exception:
    j = None
if j is None:
    print("\t".join([rid, sets, "refused" if rc == "2" else "error", "", "", "", "", "", err]))
else:
    print("\t".join([rid, sets, j["status"], "%.3f" % j["coverage"], str(j["contacts"]),
                     str(j["holds"]), "%.0f" % j["exploration_time_s"], "%.1f" % j["wall_s"],
                     (j.get("stuck_reason", "") or err).replace("\t", " ")]))
EOF
}
export -f runone
export exsim out

start=$(date +%s)
rm -f "$out"/runs/*.row
tr '\n' '\0' <"$plan" | xargs -0 -P "$jobs" -I{} bash -c 'runone "$@"' _ {}
cat "$out"/runs/*.row | sort >"$out/runs.tsv"
elapsed=$(($(date +%s) - start))

/usr/bin/python3 - "$out/runs.tsv" "$out/robustness.md" "$elapsed" "$quick" <<'EOF'
import sys
rows = [l.rstrip("\n").split("\t") for l in open(sys.argv[1]) if l.strip()]
bad = []
n = {"complete": 0, "explained": 0}
contacts = 0
for r in rows:
    rid, sets, status, cov, con, holds, t, wall, note = r
    contacts += int(con or 0)
    if status == "complete" and con == "0":
        n["complete"] += 1
    elif (status == "stuck" and note) or status == "refused":
        n["explained"] += 1
    else:
        bad.append(r)
with open(sys.argv[2], "w") as f:
    f.write("| run | settings | status | coverage | contacts | holds | sim time (s) | wall (s) | reason / note |\n")
    f.write("|---|---|---|---|---|---|---|---|---|\n")
    for r in rows:
        f.write("| " + " | ".join(c.replace("|", "/") for c in r) + " |\n")
summary = ("%d runs in %s s: %d complete with 0 contacts, %d stuck or refused with a reason, "
           "%d neither; %d contacts in all" % (len(rows), sys.argv[3], n["complete"],
                                               n["explained"], len(bad), contacts))
print(summary)
for r in bad:
    print("NOT OK: " + " | ".join(r))
sys.exit(1 if bad else 0)
EOF
