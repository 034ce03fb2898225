#!/usr/bin/env bash
# The fresh-venv pip test (issue 16, "Python package"): installs bindings/python into a new
# `python3 -m venv --system-site-packages` (Debian's numpy, no Python registry needed), then, from
# `/` and without PYTHONPATH, MEO_LIBRARY or MEO_MODEL_DIR: imports meo, checks that the bundled
# library and model are the ones used, runs a plain-language edit in memory (its report must say
# "infiller": "diffusion"), and runs the binding's tests against the installed package.
# Usage: pip_install_test.sh [BUILD_DIR]   (default $MEO_BUILD_DIR, else <repo>/build)
set -euo pipefail
repo=$(cd "$(dirname "$0")/../../.." && pwd)
build=$(cd "${1:-${MEO_BUILD_DIR:-$repo/build}}" && pwd)
mocap=${MEO_MOCAP_DIR:-$repo/../shared/data/mocap}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

/usr/bin/python3 -m venv --system-site-packages "$tmp/venv"
py="$tmp/venv/bin/python"
MEO_BUILD_DIR="$build" "$tmp/venv/bin/pip" install -q --no-deps --no-build-isolation "$repo/bindings/python"

clean=(env -u PYTHONPATH -u MEO_LIBRARY -u MEO_MODEL_DIR -u MEO_BUILD_DIR PYTHONDONTWRITEBYTECODE=1)
cd /
"${clean[@]}" MEO_MOCAP_DIR="$mocap" VENV="$tmp/venv" "$py" - <<'PY'
import os, pathlib, sys, time
t0 = time.perf_counter()
import meo
import_ms = (time.perf_counter() - t0) * 1000
venv = pathlib.Path(os.environ["VENV"]).resolve()
package = pathlib.Path(meo.__file__).resolve().parent
assert venv in package.parents, f"meo imported from {package}, not the venv {venv}"
lib = pathlib.Path(meo.library_path()).resolve()
assert lib == package / "lib" / "libmeo.so", f"loaded {lib}, not the bundled library"
models = package / "share" / "meo" / "models"
assert (models / "root.json").is_file() and (models / "body.pt").is_file(), f"no model bundled in {models}"
print(f"pip test: import meo {import_ms:.0f} ms from {package}; library {lib.name}; "
      f"modules {sorted(p.name for p in lib.parent.glob('libmeo_*.so'))}")
if meo._lib.has("meo_model_info_json"):
    with meo.Model.load() as model:
        folder = str(model.info.get("folder", model.info.get("dir", "")))
    assert pathlib.Path(folder).resolve() == models.resolve(), f"the default model is {folder}, not {models}"
    print(f"pip test: the default model is the bundled one ({folder})")
else:
    print("pip test: libmeo has no meo_model_info_json: the default model folder is not checked")
# A plain-language edit in memory: BVH bytes in, arrays in, BVH bytes out.
data = (pathlib.Path(os.environ["MEO_MOCAP_DIR"]) / "cmu-daz/martial/03.bvh").read_bytes()
if meo._lib.has("meo_motion_load_memory") and meo._lib.has("meo_motion_create"):
    with meo.Motion.from_bvh_bytes(data, name="03.bvh") as parsed:
        s = parsed.unit_scale
        clip = meo.Motion.from_arrays(parsed.names, parsed.parents, parsed.rest_offsets / s, parsed.local_rotations(),
                                      parsed.root_translations() / s, parsed.fps, unit_scale=s)
    how = "in memory"
else:
    path = pathlib.Path(os.environ["MEO_MOCAP_DIR"]) / "cmu-daz/martial/03.bvh"
    clip = meo.load(path)
    print("pip test: libmeo has no meo_motion_create/meo_motion_load_memory: the edit reads the file instead")
    how = "from the file"
t0 = time.perf_counter()
with clip, meo.Session(clip, infiller="diffusion") as session:
    edit = session.edit("kick higher", context="a person kicks with the left leg")
    ms = (time.perf_counter() - t0) * 1000
    infiller = edit.report.get("infiller")
    assert edit.passed, edit.report["fidelity"]
    assert infiller == "diffusion", f"infiller {infiller!r}, fallback {edit.report.get('infiller_fallback')!r}"
    with edit.motion() as out:
        size = len(out.to_bvh_bytes()) if meo._lib.has("meo_motion_save_memory") else 0
print(f"pip test: edit {how} ({ms:.0f} ms): infiller {infiller}; {size} bytes of BVH out")
PY
"${clean[@]}" MEO_MOCAP_DIR="$mocap" MEO_TEST_INSTALLED=1 \
  "$py" -m pytest -q -p no:cacheprovider "$repo/bindings/python/tests"
echo "pip install test: ok"
