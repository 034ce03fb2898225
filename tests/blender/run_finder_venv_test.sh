#!/bin/sh
# ctest blender_finder_venv: tests/blender/finder_venv_test.py inside Blender. Exit 77 (skipped)
# only when there is no Blender. Usage: run_finder_venv_test.sh <repo>  (MEO_LIBRARY from ctest)
repo=$1
blender=${MEO_BLENDER:-$(command -v blender)}
if [ -z "$blender" ] || [ ! -x "$blender" ]; then
  echo "blender not found (set MEO_BLENDER or put blender on PATH): skipped"
  exit 77
fi
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
env -u PYTHONPATH -u MEO_PYTHONPATH "$blender" -b --factory-startup --python-exit-code 1 \
  --python "$repo/tests/blender/finder_venv_test.py" -- \
  --addon "$repo/bindings/blender/meo_blender" --package "$repo/bindings/python/meo" --work "$work"
