#!/usr/bin/env bash
# The Khronos glTF validator on meo's glTF output (docs/FORMATS.md, "glTF 2.0"): one clip
# of each of the four rigs written as .gltf and .glb by `meo convert`, each validated; any error
# fails, warnings are reported. Skips (77) only when node or the validator package is absent.
# Usage: gltf_validator_test.sh MEO_CLI MOCAP_DIR NODE_MODULES
set -euo pipefail
cli=$1 mocap=$2 modules=$3
here=$(cd "$(dirname "$0")" && pwd)
command -v node >/dev/null || { echo "node not installed: skipped"; exit 77; }
[ -f "$modules/gltf-validator/package.json" ] || { echo "no $modules/gltf-validator: skipped"; exit 77; }
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
files=()
for clip in bandai-eval/dataset-1_bow_normal_001.bvh cmu-cc/001_01.bvh cmu-mb/01_01.bvh cmu-daz/standard.bvh; do
  name=$(basename "$(dirname "$clip")")_$(basename "$clip" .bvh)
  for ext in gltf glb; do
    "$cli" convert "$mocap/$clip" "$out/$name.$ext" >/dev/null
    files+=("$out/$name.$ext")
  done
done
node "$here/gltf_validate.js" "$modules" "${files[@]}"
echo "gltf validator: ok"
