#!/usr/bin/env bash
# A Blender-exported .glb edited through `meo edit --template` (include/meo/core/gltf/
# gltf_writer.hpp): its first key time kept, its old animation gone with everything only it used,
# and the Khronos validator on the output: 0 errors, 0 warnings, no UNUSED_OBJECT.
# Skips (77) only when Blender, node or the validator package is absent.
# Usage: gltf_template_test.sh MEO_CLI MOCAP_DIR NODE_MODULES
set -euo pipefail
cli=$1 mocap=$2 modules=$3
here=$(cd "$(dirname "$0")" && pwd)
blender=${MEO_BLENDER:-$(command -v blender || true)}
[ -n "$blender" ] || { echo "blender not found: skipped"; exit 77; }
command -v node >/dev/null || { echo "node not installed: skipped"; exit 77; }
[ -f "$modules/gltf-validator/package.json" ] || { echo "no $modules/gltf-validator: skipped"; exit 77; }
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
clip=$mocap/cmu-mb/131_02.bvh
# The clip's unit as meo detects it (CMU MotionBuilder units, not centimetres).
unit=$("$cli" info "$clip" | sed -n 's/^units *\([0-9.e-]*\) m per file unit.*/\1/p')
"$blender" -b --factory-startup --python-exit-code 1 --python "$here/blender_export_glb.py" -- \
  "$clip" "$out/blender.glb" "$unit" >"$out/blender.log" 2>&1 || { cat "$out/blender.log"; exit 1; }
"$cli" edit "$out/blender.glb" "raise your right arm" -o "$out/edited.glb" --template "$out/blender.glb" >/dev/null
node "$here/gltf_template_check.js" "$modules" "$out/blender.glb" "$out/edited.glb"
echo "gltf template test: ok"
