#!/usr/bin/env bash
# Installs every Debian package exsim's build, tests and main job need. Idempotent: it runs
# apt-get only when something is missing, and then runs 'apt-get update' once first.
set -euo pipefail

packages=(
  build-essential cmake make pkg-config git
  libcli11-dev libyaml-cpp-dev nlohmann-json3-dev libpng-dev libcairo2-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  libglpk-dev liblemon-dev
  ffmpeg libsdl2-dev libimgui-dev xvfb xauth
  clang-format clang-tidy clang libclang-rt-14-dev
  slurm-wlm munge
  pybind11-dev python3-pybind11 python3-dev python3-numpy python3-pytest
)
# Optional, not installed here: python3-matplotlib draws the bar plot of
# examples/python/compare_selectors.py (the example says so when it is missing).

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi

sudo=""
if [ "$(id -u)" -ne 0 ]; then sudo="sudo"; fi
echo "install-deps: installing ${missing[*]}"
$sudo apt-get update -qq
DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
