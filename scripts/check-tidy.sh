#!/usr/bin/env bash
# clang-tidy with the checks of .clang-tidy over every source file under src/, in parallel,
# from BUILD_DIR/compile_commands.json; fails on any finding. Usage: check-tidy.sh BUILD_DIR [JOBS]
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${1:?usage: check-tidy.sh BUILD_DIR [JOBS]}
jobs=${2:-2}
log=$(mktemp)
trap 'rm -f "$log"' EXIT
# run-clang-tidy takes regexes of files; only our sources, not the third-party back ends. A
# unity build (the asan preset) lists its batches, build/.../Unity/unity_N_cxx.cxx, which
# include our .cpp files: one parse for several files (a third of the CPU time), with the
# same findings, since HeaderFilterRegex covers the included sources; that they are included
# is the unity build's doing, so bugprone-suspicious-include is off here.
unity="^(?!.*exsim_imgui_sdl).*/src/(.*/)?CMakeFiles/.*/Unity/unity_[0-9]+_cxx\.cxx$"
if ! run-clang-tidy -quiet -p "$build" -j "$jobs" -checks=-bugprone-suspicious-include \
  "$root/src/.*\.cpp$" "$unity" >"$log" 2>&1; then
  grep -E "warning:|error:" "$log" | sort -u || cat "$log"
  echo "check-tidy: clang-tidy failed (findings above)" >&2
  exit 1
fi
if grep -qE "(warning|error):" "$log"; then
  grep -E "(warning|error):" "$log" | sort -u
  echo "check-tidy: clang-tidy findings (above)" >&2
  exit 1
fi
echo "check-tidy: no findings"
