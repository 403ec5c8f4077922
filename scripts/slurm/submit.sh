#!/usr/bin/env bash
# Submits a sharded exsim bench to Slurm: a job array of N tasks, each running one shard
# (bench.sbatch), and a job that waits for all of them (--dependency=afterok) to merge the
# shards into OUT and write OUT/report.md (merge.sbatch). Prints the two job ids.
#
#   scripts/slurm/submit.sh FILE OUT [--tasks N] [--resume] [--exsim PATH] [sbatch options...]
#
#   --tasks N     shards = array tasks (default 8); at most MaxArraySize - 1 (scontrol show
#                 config; 1001 by default), so a larger N is packed into that many tasks
#   --resume      resubmit after a failure: every task keeps its finished runs
#   --exsim PATH  the exsim binary the jobs run (default: exsim on PATH); must be visible
#                 from the compute nodes
# Any other option goes to both sbatch calls (--partition=..., --time=..., --cpus-per-task=N,
# --account=...). Shards go to OUT/shards/NNNN, logs to OUT/logs/; OUT must be on a file
# system the compute nodes share.
set -euo pipefail

usage() {
  sed -n '7,16p' "$0" | sed 's/^# \{0,1\}//' >&2
  exit 2
}
[ $# -ge 2 ] || usage
file=$1
out=$2
shift 2
tasks=8
resume=0
exsim=${EXSIM:-}
sbatch_opts=()
while [ $# -gt 0 ]; do
  case $1 in
    --tasks) tasks=${2:?--tasks needs a number}; shift 2 ;;
    --tasks=*) tasks=${1#--tasks=}; shift ;;
    --resume) resume=1; shift ;;
    --exsim) exsim=${2:?--exsim needs a path}; shift 2 ;;
    --exsim=*) exsim=${1#--exsim=}; shift ;;
    -h|--help) usage ;;
    *) sbatch_opts+=("$1"); shift ;;
  esac
done
case $tasks in
  ''|*[!0-9]*) echo "submit: --tasks '$tasks': expected a whole number >= 1" >&2; exit 2 ;;
esac
if [ "$tasks" -lt 1 ]; then echo "submit: --tasks must be >= 1" >&2; exit 2; fi
[ -f "$file" ] || { echo "submit: $file: no such experiment file" >&2; exit 2; }
if [ -z "$exsim" ]; then exsim=$(command -v exsim || true); fi
[ -x "$exsim" ] || { echo "submit: no exsim binary (put it on PATH or pass --exsim PATH)" >&2; exit 2; }

here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
file=$(realpath "$file")
exsim=$(realpath "$exsim")
mkdir -p "$out/shards" "$out/logs"
out=$(realpath "$out")

# Array indices run 0 .. MaxArraySize - 1.
max=$(scontrol show config 2>/dev/null | awk '$1 == "MaxArraySize" { print $3 }')
max=${max:-1001}
if [ "$tasks" -gt $((max - 1)) ]; then
  echo "submit: $tasks tasks exceed MaxArraySize $max; packing the runs into $((max - 1)) tasks" >&2
  tasks=$((max - 1))
fi

# The jobs find the binary, the shard count and --resume in their environment.
export EXSIM="$exsim" EXSIM_SHARDS="$tasks" EXSIM_RESUME="$resume"
array=$(sbatch --parsable --export=ALL --array="0-$((tasks - 1))" \
  --output="$out/logs/bench-%A_%a.out" "${sbatch_opts[@]}" "$here/bench.sbatch" "$file" "$out")
array=${array%%;*}
merge=$(sbatch --parsable --export=ALL --dependency="afterok:$array" \
  --output="$out/logs/merge-%j.out" "${sbatch_opts[@]}" "$here/merge.sbatch" "$out")
merge=${merge%%;*}
echo "bench array job $array ($tasks tasks), merge job $merge"
echo "$array $merge"
