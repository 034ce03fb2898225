#!/usr/bin/env bash
# Blender 3.x's glTF importer on meo's GLB output, one clip per rig (tests/blender/gltf_import_check.py),
# then meo reading Blender's own glTF export of the same scene (bone rest rotations, an armature
# node) against the original, both within 1 mm.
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
      -- "$out/$name.glb" "$out/$name.json" "$out/${name}_blender.glb" 2>&1); then
    echo "$log" | tail -n 25
    echo "blender check failed for $clip"
    exit 1
  fi
  echo "$log" | grep "^meo:"
  "$dump" --compare "$out/$name.glb" "$out/${name}_blender.glb" || { echo "meo reading Blender's export of $clip failed"; exit 1; }
done
echo "blender gltf import: ok"
