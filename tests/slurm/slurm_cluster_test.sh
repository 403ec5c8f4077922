#!/usr/bin/env bash
# Sharded benches through a real Slurm: starts a throwaway single-node cluster (munged,
# slurmctld, slurmd; scripts/slurm/local-cluster.sh) in a temporary directory, submits a small
# experiment with scripts/slurm/submit.sh, waits for the merge, and compares the merged
# runs.csv (wall-time columns aside) with a local `exsim bench` of the same file. Then the
# fault: one array task cancelled midway leaves the merge unstarted, `exsim merge` on the
# shards names the missing runs and exits 2, and a resubmission with --resume merges to the
# same runs.csv. Stops exactly the daemons it started, by PID, however it ends.
#
#   slurm_cluster_test.sh EXSIM_BIN SOURCE_DIR
# Exit 77 (skipped) when slurmctld is not installed.
set -euo pipefail

exsim=${1:?usage: slurm_cluster_test.sh EXSIM_BIN SOURCE_DIR}
src=${2:?usage: slurm_cluster_test.sh EXSIM_BIN SOURCE_DIR}
# The daemons live in sbin, which a user's PATH may lack.
PATH="$PATH:/usr/sbin:/sbin"
if ! command -v slurmctld >/dev/null 2>&1; then
  echo "SKIP: slurmctld is not installed (scripts/install-deps.sh installs slurm-wlm and munge)"
  exit 77
fi
for tool in slurmd munged sbatch scontrol scancel squeue sinfo; do
  command -v "$tool" >/dev/null || { echo "FAIL: slurmctld is installed but $tool is not"; exit 1; }
done

# shellcheck source=../../scripts/slurm/local-cluster.sh
source "$src/scripts/slurm/local-cluster.sh"
tmp=$(mktemp -d "${TMPDIR:-/tmp}/exsim-slurm-test.XXXXXX")
status=1
finish() {
  exsim_cluster_stop "$tmp"
  if [ "$status" -ne 0 ]; then
    echo "--- logs (kept in $tmp) ---"
    for f in "$tmp"/log/slurmctld.log "$tmp"/log/slurmd.log "$tmp"/out*/logs/*; do
      [ -f "$f" ] && { echo "== $f"; tail -n 20 "$f"; }
    done
  else
    rm -rf "$tmp"
  fi
}
trap 'finish' EXIT
trap 'exit 1' INT TERM
fail() { echo "FAIL: $*"; exit 1; }
t0=$SECONDS
step() { echo "[$((SECONDS - t0)) s] $*"; }

step "starting a single-node cluster in $tmp"
exsim_cluster_start "$tmp" 2 || fail "the cluster did not start"

# Four office maps at 4 cm: each shard runs for a few seconds, long enough to be cancelled.
cat >"$tmp/exp.yaml" <<YAML
maps:
  - lse-arena
  - {files: "$src/maps/houseexpo/exsim-he-00[12].json"}
  - {generate: office-cluttered, seeds: [1, 4]}
starts: 1
seed: 4
strategies: [ssrg, srg, crs, cr]
map:
  resolution_m: 0.04
YAML

# runs.csv without the wall-time columns (planning_wall_s, wall_s).
strip() {
  awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) if ($i != "planning_wall_s" && $i != "wall_s") keep[i] = 1 }
           { line = ""; for (i = 1; i <= NF; i++) if (i in keep) line = line $i ","; print line }' "$1"
}
job_state() { scontrol show job "$1" 2>/dev/null | sed -n 's/.*JobState=\([A-Z_]*\).*/\1/p' | sort -u | tr '\n' ' '; }
wait_job() {  # wait_job ID SECONDS: until every task of job ID has ended; prints the states
  local deadline=$((SECONDS + $2)) s
  while :; do
    s=$(job_state "$1")
    case $s in *PENDING*|*RUNNING*|*CONFIGURING*|*COMPLETING*|'') ;; *) echo "$s"; return 0 ;; esac
    [ "$SECONDS" -ge "$deadline" ] && { echo "$s"; return 1; }
    sleep 0.5
  done
}

step "local bench"
"$exsim" bench "$tmp/exp.yaml" --out "$tmp/local" --jobs 2 --no-figures >/dev/null 2>&1 ||
  fail "the local bench failed"
runs=$(($(wc -l <"$tmp/local/runs.csv") - 1))
[ "$runs" -eq 28 ] || fail "the local bench wrote $runs runs, expected 28"

step "submit.sh, 2 tasks"
ids=$("$src/scripts/slurm/submit.sh" "$tmp/exp.yaml" "$tmp/out1" --tasks 2 --exsim "$exsim" | tail -n 1)
read -r array merge <<<"$ids"
[ -n "$merge" ] || fail "submit.sh printed no job ids"
state=$(wait_job "$merge" 60) || fail "the merge job did not end in 60 s (state $state)"
[ "$state" = "COMPLETED " ] || fail "merge job $merge ended $state"
[ "$(job_state "$array")" = "COMPLETED " ] || fail "array job $array: $(job_state "$array")"
cmp -s <(strip "$tmp/local/runs.csv") <(strip "$tmp/out1/runs.csv") ||
  fail "runs.csv through Slurm differs from the local bench: $(diff <(strip "$tmp/local/runs.csv") <(strip "$tmp/out1/runs.csv") | head -5)"
[ -f "$tmp/out1/report.md" ] || fail "the merge job wrote no report.md"
grep -q "Runs found: 28 of 28" "$tmp/out1/report.md" || fail "report.md does not count 28 runs"

step "fault: cancel array task 1 once its first run is done"
ids=$("$src/scripts/slurm/submit.sh" "$tmp/exp.yaml" "$tmp/out2" --tasks 2 --exsim "$exsim" | tail -n 1)
read -r array merge <<<"$ids"
deadline=$((SECONDS + 60))
until compgen -G "$tmp/out2/shards/0001/runs/*/run.json" >/dev/null; do
  [ "$SECONDS" -lt "$deadline" ] || fail "task 1 wrote no run in 60 s"
  sleep 0.05
done
scancel "${array}_1"
state=$(wait_job "${array}_1" 30) || fail "task 1 did not end after scancel"
case $state in *CANCELLED*) ;; *) fail "task 1 finished ($state) before it could be cancelled" ;; esac
wait_job "${array}_0" 60 >/dev/null || fail "task 0 did not end"
# afterok can never be met now: the merge job stays pending; cancel it as a user would.
case $(job_state "$merge") in *PENDING*) ;; *) fail "merge job $merge ran: $(job_state "$merge")" ;; esac
scancel "$merge"
set +e
"$exsim" merge "$tmp/out2/check" "$tmp/out2"/shards/* --no-figures >/dev/null 2>"$tmp/merge.err"
code=$?
set -e
[ "$code" -eq 2 ] || fail "exsim merge of an incomplete set exited $code, expected 2"
# Exactly the runs of task 1 without a run.json are named.
named=0
for name in $(grep -o '"[^"]*__[^"]*"' "$tmp/out2/shards/0001/shard.json" | tr -d '"'); do
  if [ -f "$tmp/out2/shards/0001/runs/$name/run.json" ]; then
    ! grep -qx "    $name" "$tmp/merge.err" || fail "merge named $name, which is done"
  else
    grep -qx "    $name" "$tmp/merge.err" || fail "merge did not name $name: $(cat "$tmp/merge.err")"
    named=$((named + 1))
  fi
done
[ "$named" -gt 0 ] || fail "task 1 had finished all its runs before it was cancelled"
[ "$(grep -c '^    ' "$tmp/merge.err")" -eq "$named" ] || fail "merge named other runs too"

step "resubmit with --resume"
ids=$("$src/scripts/slurm/submit.sh" "$tmp/exp.yaml" "$tmp/out2" --tasks 2 --resume --exsim "$exsim" | tail -n 1)
read -r array merge <<<"$ids"
state=$(wait_job "$merge" 60) || fail "the resumed merge job did not end in 60 s"
[ "$state" = "COMPLETED " ] || fail "resumed merge job ended $state"
cmp -s <(strip "$tmp/local/runs.csv") <(strip "$tmp/out2/runs.csv") ||
  fail "the resumed runs.csv differs from the local bench"

step "PASS"
status=0
