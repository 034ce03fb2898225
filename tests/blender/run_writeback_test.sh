#!/bin/sh
# ctest blender_writeback: tests/blender/writeback_test.py inside Blender (docs/HOSTS.md,
# "Blender add-on"). Exit 77 (skipped) only when there is no Blender; any failure inside is 1.
# Usage: run_writeback_test.sh <repo> <mocap dir> [<add-on folder>]  (MEO_LIBRARY comes from ctest)
repo=$1
mocap=$2
addons=${3:-$repo/bindings/blender}
blender=${MEO_BLENDER:-$(command -v blender)}
if [ -z "$blender" ] || [ ! -x "$blender" ]; then
  echo "blender not found (set MEO_BLENDER or put blender on PATH): skipped"
  exit 77
fi
exec env -u PYTHONPATH "$blender" -b --factory-startup --python-exit-code 1 --python "$repo/tests/blender/writeback_test.py" -- \
  --addons "$addons" --meo-path "$repo/bindings/python" \
  --sparse "$mocap/cmu-daz/martial/04.bvh" --sparse "$mocap/cmu-mb/131_02.bvh" \
  --irregular "$mocap/cmu-daz/salsa/10.bvh" \
  --dense "$mocap/cmu-mb/131_02.bvh" --dense "$mocap/cmu-daz/salsa/10.bvh" \
  --built "$mocap/cmu-cc/002_01.bvh"
