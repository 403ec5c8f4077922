#!/usr/bin/env bash
# One task of a sharded exsim bench on a Slurm job array (submit.sh submits it):
#   sbatch --array=0-(N-1) bench.sbatch FILE OUT
# Task I runs `exsim bench FILE --shard I/N --jobs $SLURM_CPUS_PER_TASK --out OUT/shards/I`.
# N is EXSIM_SHARDS when set (so that a resubmission of some tasks keeps the partition),
# else SLURM_ARRAY_TASK_COUNT. EXSIM names the binary (default: exsim on PATH);
# EXSIM_RESUME=1 adds --resume (finished runs of the shard are kept).
#SBATCH --job-name=exsim-bench
#SBATCH --cpus-per-task=1
set -euo pipefail

file=${1:?usage: bench.sbatch FILE OUT}
out=${2:?usage: bench.sbatch FILE OUT}
exsim=${EXSIM:-exsim}
shards=${EXSIM_SHARDS:-${SLURM_ARRAY_TASK_COUNT:?not running as a job array task}}
task=${SLURM_ARRAY_TASK_ID:?not running as a job array task}
dir="$out/shards/$(printf '%04d' "$task")"

args=(bench "$file" --shard "$task/$shards" --jobs "${SLURM_CPUS_PER_TASK:-1}" --out "$dir")
if [ "${EXSIM_RESUME:-0}" = 1 ]; then args+=(--resume); fi
echo "exsim-bench: task $task of $shards on $(hostname): $exsim ${args[*]}"
exec "$exsim" "${args[@]}"
