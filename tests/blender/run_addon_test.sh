#!/bin/sh
# ctest blender_addon: runs tests/blender/addon_test.py inside Blender (docs/ARCHITECTURE.md,
# "Blender add-on"). Exit 77 (skipped) only when there is no Blender; any failure inside is 1.
# Usage: run_addon_test.sh <repo> <mocap dir>   (PYTHONPATH and MEO_LIBRARY come from ctest)
repo=$1
mocap=$2
blender=${MEO_BLENDER:-$(command -v blender)}
if [ -z "$blender" ] || [ ! -x "$blender" ]; then
  echo "blender not found (set MEO_BLENDER or put blender on PATH): skipped"
  exit 77
fi
exec "$blender" -b --factory-startup --python-exit-code 1 --python "$repo/tests/blender/addon_test.py" -- \
  --addons "$repo/bindings/blender" --clip "$mocap/cmu-cc/007_01.bvh" --clip2 "$mocap/cmu-daz/martial/04.bvh"
