#!/bin/sh
# ctest blender_addon_zip: builds the add-on zip from this build's libraries
# (bindings/blender/make_addon_zip.py), installs it into an empty Blender user folder and runs an
# edit with no environment pointing at meo (tests/blender/addon_zip_test.py). Exit 77 (skipped)
# only when there is no Blender. Usage: run_addon_zip_test.sh <repo> <lib dir> <mocap dir>
set -e
repo=$1 lib=$2 mocap=$3
blender=${MEO_BLENDER:-$(command -v blender)}
if [ -z "$blender" ] || [ ! -x "$blender" ]; then
  echo "blender not found (set MEO_BLENDER or put blender on PATH): skipped"
  exit 77
fi
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
/usr/bin/python3 "$repo/bindings/blender/make_addon_zip.py" "$repo" "$lib" "$work/meo_blender.zip"
mkdir "$work/user"
env -u PYTHONPATH -u MEO_LIBRARY -u MEO_PYTHONPATH -u MEO_MODEL_DIR BLENDER_USER_SCRIPTS="$work/user" \
  "$blender" -b --factory-startup --python-exit-code 1 --python "$repo/tests/blender/addon_zip_test.py" -- \
  --zip "$work/meo_blender.zip" --clip "$mocap/cmu-daz/salsa/10.bvh"
