"""The add-on zip (bindings/blender/make_addon_zip.py) installed with Blender's own add-on
install, then enabled, runs an edit with nothing else: no PYTHONPATH, MEO_LIBRARY, MEO_PYTHONPATH or
preference; meo and libmeo.so come from the installed add-on's folder.

  BLENDER_USER_SCRIPTS=DIR blender -b --factory-startup --python tests/blender/addon_zip_test.py -- \
      --zip meo_blender.zip --clip <mocap>/cmu-daz/salsa/10.bvh"""
import argparse
import builtins
import os
import sys

import addon_utils
import bpy

argv = sys.argv[sys.argv.index("--") + 1:]
ap = argparse.ArgumentParser()
ap.add_argument("--zip", required=True)
ap.add_argument("--clip", required=True)
args = ap.parse_args(argv)
user = os.path.realpath(os.environ["BLENDER_USER_SCRIPTS"])
failures = []


def check(cond, what):
    print(("ok   " if cond else "FAIL ") + what, flush=True)
    if not cond:
        failures.append(what)


for var in ("PYTHONPATH", "MEO_LIBRARY", "MEO_PYTHONPATH", "MEO_MODEL_DIR"):
    check(var not in os.environ, "%s is not set" % var)
bpy.ops.preferences.addon_install(filepath=args.zip)
check(addon_utils.enable("meo_blender", default_set=True, handle_error=None) is not None, "the installed add-on enables")
import meo_blender  # noqa: E402
from meo_blender import finder, sessions  # noqa: E402

check(os.path.realpath(meo_blender.__file__).startswith(user), "the add-on runs from the install: " + meo_blender.__file__)

# Blender 3.4's BVH importer opens with mode 'rU', which Python 3.11 refuses.
from io_anim_bvh import import_bvh  # noqa: E402
import_bvh.open = lambda f, mode="r", *a, **k: builtins.open(f, mode.replace("U", ""), *a, **k)
bpy.ops.import_anim.bvh(filepath=args.clip, global_scale=0.01, frame_start=1, use_fps_scale=False,
                        update_scene_fps=True, update_scene_duration=True)
obj = bpy.context.active_object
obj.meo.instruction = "raise your right arm"
try:
    result = bpy.ops.meo.edit()
except RuntimeError as e:
    result = str(e)
check(result == {"FINISHED"}, "meo.edit 'raise your right arm' finished: %s" % result)
meo = finder._meo
if meo is not None:
    check(os.path.realpath(meo.__file__).startswith(user), "meo imported from the add-on: " + meo.__file__)
    check(os.path.realpath(meo.library_path()).startswith(user), "libmeo.so from the add-on: " + meo.library_path())
    st = sessions.get(obj.meo.session_id)
    check(st is not None and len(st.session) == 2, "the session holds the source and the edit")
    check(obj.animation_data.action.name.endswith("_meo_1"), "the edit is assigned: " + obj.animation_data.action.name)
print("addon zip test: ok" if not failures else "addon zip test: %d FAILED" % len(failures))
sys.exit(1 if failures else 0)
