#!/usr/bin/env bash
# The job after a sharded bench (submit.sh submits it with --dependency=afterok on the array):
# merges OUT/shards/* into OUT and writes OUT/report.md.
#   sbatch --dependency=afterok:ARRAY_JOB merge.sbatch OUT
# EXSIM_REPORT_ARGS is added to `exsim report` (e.g. --no-figures: the report draws two
# figure files per map, which takes a while for a collection of thousands).
#SBATCH --job-name=exsim-merge
#SBATCH --cpus-per-task=1
set -euo pipefail

out=${1:?usage: merge.sbatch OUT}
exsim=${EXSIM:-exsim}
shards=()
for d in "$out"/shards/*/; do
  if [ -f "$d/shard.json" ]; then shards+=("${d%/}"); fi
done
if [ ${#shards[@]} -eq 0 ]; then
  echo "exsim-merge: no shard directories under $out/shards" >&2
  exit 2
fi
# The report draws the figures; the merge need not draw them first.
"$exsim" merge "$out" "${shards[@]}" --no-figures
# shellcheck disable=SC2086  # EXSIM_REPORT_ARGS is a list of words
"$exsim" report "$out" ${EXSIM_REPORT_ARGS:-}
