#!/usr/bin/env bash
# Runs every libFuzzer target of the fuzz preset for FUZZ_S seconds each (default 60), one
# after the other, over its seeds and regression inputs. New corpus entries accumulate in
# build/fuzz/corpus/<target>/, crashes in build/fuzz/artifacts/<target>/, logs in
# build/fuzz/logs/<target>.log. Prints one line per target: executions, coverage, features.
# Usage: scripts/fuzz.sh [SECONDS] [TARGET...]     (make fuzz FUZZ_S=300)
set -uo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
seconds=${1:-${FUZZ_S:-60}}
shift || true
targets=("$@")
if [ ${#targets[@]} -eq 0 ]; then
  targets=(ros_map pgm png houseexpo config_yaml set experiment input_script run_csv)
fi
# -max_len per target. The map targets' inputs are an image: past a few kilobytes a longer
# input only adds pixels (the same code, more slowly), so they stop at 8 KiB (the seeds'
# images are smaller, fuzz/make_seeds.sh). The others keep libFuzzer's guess (the largest seed).
max_len() {
  case $1 in
    ros_map | pgm) echo 8192 ;;
    *) echo 0 ;;
  esac
}
# EXSIM_FUZZ_BIN / EXSIM_FUZZ_WORK: the binaries and the work folder elsewhere (a campaign that
# outlives a clean build). FUZZ_RUNS=N: stop a target after N executions (or SECONDS).
bin=${EXSIM_FUZZ_BIN:-$root/build/fuzz/bin}
work=${EXSIM_FUZZ_WORK:-$root/build/fuzz}
runs=()
if [ -n "${FUZZ_RUNS:-}" ]; then runs=(-runs="$FUZZ_RUNS"); fi
bash "$root/fuzz/make_seeds.sh" "$work/seeds" >/dev/null
mkdir -p "$work/logs"
failed=()
printf '%-14s %12s %8s %8s %8s %s\n' target executions cov ft exec/s result
for t in "${targets[@]}"; do
  if [ ! -x "$bin/exsim_fuzz_$t" ]; then
    echo "fuzz.sh: $bin/exsim_fuzz_$t missing (cmake --build --preset fuzz)" >&2
    exit 2
  fi
  mkdir -p "$work/corpus/$t" "$work/artifacts/$t"
  "$bin/exsim_fuzz_$t" -max_total_time="$seconds" "${runs[@]}" -max_len="$(max_len "$t")" \
    -timeout=20 -rss_limit_mb=2048 -malloc_limit_mb=512 -print_final_stats=1 -artifact_prefix="$work/artifacts/$t/" \
    "$work/corpus/$t" "$work/seeds/$t" "$root/fuzz/regression/$t" >"$work/logs/$t.log" 2>&1
  rc=$?
  execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$work/logs/$t.log" | tail -1)
  rate=$(sed -n 's/^stat::average_exec_per_sec: *//p' "$work/logs/$t.log" | tail -1)
  last=$(grep -E '^#[0-9]+' "$work/logs/$t.log" | tail -1)
  cov=$(sed -n 's/.* cov: \([0-9]*\).*/\1/p' <<<"$last")
  ft=$(sed -n 's/.* ft: \([0-9]*\).*/\1/p' <<<"$last")
  result=ok
  if [ $rc -ne 0 ]; then
    result="FAILED (rc $rc, see $work/logs/$t.log and $work/artifacts/$t/)"
    failed+=("$t")
  fi
  printf '%-14s %12s %8s %8s %8s %s\n' "$t" "${execs:-?}" "${cov:-?}" "${ft:-?}" "${rate:-?}" \
    "$result"
done
if [ ${#failed[@]} -ne 0 ]; then
  echo "fuzz.sh: findings in ${failed[*]}: fix them and add the input to fuzz/regression/<target>/" >&2
  exit 1
fi
