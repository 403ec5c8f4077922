#!/usr/bin/env bash
# Assembles the fuzz targets' seed corpora in OUT/<target>/ from the repository's maps,
# configs and test data, plus the hand-made seeds in fuzz/seeds/<target>/. Idempotent.
set -euo pipefail
out=${1:?usage: make_seeds.sh OUT_DIR}
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
repo=$(dirname "$here")
targets=(ros_map pgm png houseexpo config_yaml set experiment input_script run_csv)
# Images larger than this (bytes) make slow seeds and exceed the map targets' -max_len (8192,
# scripts/fuzz.sh): their YAML gets a tiny image. A larger image covers no other code.
small=8000

for t in "${targets[@]}"; do
  mkdir -p "$out/$t"
  if [ -d "$here/seeds/$t" ]; then cp -f "$here/seeds/$t"/* "$out/$t/"; fi
done

# ROS maps: the YAML with 'image: img', a NUL byte, then the image (ros_map_fuzz.cpp).
for yaml in "$repo"/maps/*/*.yaml "$repo"/tests/data/maps/*.yaml; do
  image=$(sed -n 's/^image:[[:space:]]*//p' "$yaml" | tr -d '"'"'"'\r')
  image_path="$(dirname "$yaml")/$image"
  if [ ! -f "$image_path" ] || [ "$(stat -c %s "$image_path")" -gt "$small" ]; then
    image_path="$repo/tests/data/maps/tiny_room.pgm"
  fi
  { sed 's/^image:.*/image: img/' "$yaml"; printf '\0'; cat "$image_path"; } \
    > "$out/ros_map/repo_$(basename "$yaml" .yaml)"
done

# Images and HouseExpo maps as they are.
for img in "$repo"/maps/*/*.pgm "$repo"/tests/data/maps/*.pgm; do
  if [ "$(stat -c %s "$img")" -le "$small" ]; then cp -f "$img" "$out/pgm/repo_$(basename "$img")"; fi
done
for json in "$repo"/tests/data/maps/*.json; do cp -f "$json" "$out/houseexpo/repo_$(basename "$json")"; done

# Experiment files, which also hold config sections.
for yaml in "$repo"/configs/*.yaml; do
  cp -f "$yaml" "$out/experiment/repo_$(basename "$yaml")"
  cp -f "$yaml" "$out/config_yaml/repo_$(basename "$yaml")"
done
echo "make_seeds: seeds in $out"
