#!/bin/sh
# ctest blender_addon: runs tests/blender/addon_test.py inside Blender (docs/HOSTS.md,
# "Blender add-on"). Exit 77 (skipped) only when there is no Blender; any failure inside is 1.
# Usage: run_addon_test.sh <repo> <mocap dir>   (PYTHONPATH and MEO_LIBRARY come from ctest)
repo=$1
mocap=$2
blender=${MEO_BLENDER:-$(command -v blender)}
if [ -z "$blender" ] || [ ! -x "$blender" ]; then
  echo "blender not found (set MEO_BLENDER or put blender on PATH): skipped"
  exit 77
fi
# The meo package is not on Blender's path: the test checks the add-on's error, then sets the add-on
# preference to bindings/python (where PYTHONPATH pointed).
meo_path=${PYTHONPATH%%:*}
exec env -u PYTHONPATH "$blender" -b --factory-startup --python-exit-code 1 --python "$repo/tests/blender/addon_test.py" -- \
  --addons "$repo/bindings/blender" --meo-path "$meo_path" \
  --clip "$mocap/cmu-cc/007_01.bvh" --clip2 "$mocap/cmu-daz/martial/04.bvh"
