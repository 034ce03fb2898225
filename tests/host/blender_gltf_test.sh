#!/usr/bin/env bash
# Blender 3.x's glTF importer on meo's GLB output, one clip per rig (tests/blender/gltf_import_check.py).
# Skips (77) only when blender is absent. Usage: blender_gltf_test.sh FK_DUMP MOCAP_DIR SOURCE_DIR
set -euo pipefail
dump=$1 mocap=$2 src=$3
command -v blender >/dev/null || { echo "blender not installed: skipped"; exit 77; }
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
for clip in bandai-eval/dataset-1_bow_normal_001.bvh cmu-cc/002_01.bvh cmu-mb/01_01.bvh cmu-daz/standard.bvh; do
  name=$(basename "$(dirname "$clip")")_$(basename "$clip" .bvh)
  "$dump" "$mocap/$clip" "$out/$name.glb" "$out/$name.json"
  if ! log=$(blender -b --factory-startup --python-exit-code 1 --python "$src/tests/blender/gltf_import_check.py" \
      -- "$out/$name.glb" "$out/$name.json" 2>&1); then
    echo "$log" | tail -n 25
    echo "blender check failed for $clip"
    exit 1
  fi
  echo "$log" | grep "^meo:"
done
echo "blender gltf import: ok"
