"""The Blender add-on (bindings/blender/meo_blender) on real clips, inside Blender:

  blender -b --factory-startup --python tests/blender/addon_test.py -- --addons bindings/blender \
      --clip <mocap>/cmu-cc/007_01.bvh [--clip2 <mocap>/cmu-daz/martial/04.bvh]

(PYTHONPATH names bindings/python, MEO_LIBRARY the library, as ctest's python_binding test sets.)
Each clip becomes an armature built from meo's arrays with Blender-style bones (+Y along the bone,
random rolls, some aimed away from their child), armature data in Y-up centimetres under an object
rotated 90 degrees about X, yawed and scaled by 0.01, and an action keyed through Blender's own
matrices (not the add-on's formulas). The add-on's operator edits it; Blender's depsgraph-evaluated
bone heads (and leaf tails) must match meo's positions of the edited motion within 1 mm on every
frame. Also: bones meo did not change keep their keys bit for bit, a branch from motion_0, a clip
whose fps differs from the scene's (60 fps keys every 0.3996 frames in a 23.976 fps scene), and an
instruction that is not understood (the operator reports meo's message, no action is added)."""
import argparse
import math
import os
import sys
import time

import bpy
import addon_utils
import numpy as np
from mathutils import Matrix

argv = sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else []
ap = argparse.ArgumentParser()
ap.add_argument("--addons", required=True)
ap.add_argument("--clip", required=True)
ap.add_argument("--clip2", default="")
ap.add_argument("--meo-path", default="", help="folder of the meo package, set as the add-on preference "
                "(run without it on PYTHONPATH to test that the add-on finds it there)")
args = ap.parse_args(argv)

sys.path.insert(0, args.addons)
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import clip_armature  # noqa: E402
mod = addon_utils.enable("meo_blender", default_set=True, handle_error=None)
assert mod is not None, "the add-on did not enable"
from meo_blender import sessions  # noqa: E402

TOL = 1e-3  # metres
failures = []
results = []


def check(cond, what):
    print(("ok   " if cond else "FAIL ") + what, flush=True)
    if not cond:
        failures.append(what)


def to_meo(v):
    return np.array([v[0], v[2], -v[1]])


def build(clip_path, scene, step, rng, name):
    """An armature object + action in `scene` from a BVH read by meo (tests/blender/clip_armature.py)."""
    return clip_armature.build(meo, clip_path, scene, step, rng, name)


def evaluated(obj, scene, frames, joint_names, data_space=False):
    """Blender's world positions (Y-up metres) of bone heads, and leaf tails for "<bone>_End"
    (data_space: in the armature's own space, which build() made Y-up centimetres)."""
    out = np.empty((len(frames), len(joint_names), 3))
    unit = scene.unit_settings.scale_length
    for i, f in enumerate(frames):
        fl = math.floor(f + 1e-6)
        scene.frame_set(int(fl), subframe=max(0.0, float(f - fl)))
        dg = bpy.context.evaluated_depsgraph_get()
        ob = obj.evaluated_get(dg)
        M = Matrix.Scale(0.01, 4) if data_space else ob.matrix_world
        for j, n in enumerate(joint_names):
            if n in ob.pose.bones:
                v = M @ ob.pose.bones[n].head
            else:
                v = M @ ob.pose.bones[n[: -len("_End")]].tail
            out[i, j] = np.array(v) if data_space else to_meo(v) * unit
    return out


def key_frames(action):
    fc = action.fcurves[0]
    co = np.empty(2 * len(fc.keyframe_points))
    fc.keyframe_points.foreach_get("co", co)
    return co[0::2]


timings = []


def run_edit(obj, scene, instruction):
    obj.meo.instruction = instruction
    view_layer = scene.view_layers[0]
    t = time.perf_counter()
    try:
        with bpy.context.temp_override(scene=scene, view_layer=view_layer, active_object=obj, object=obj):
            return bpy.ops.meo.edit()
    finally:
        timings.append((obj.name, instruction, time.perf_counter() - t))


def compare(label, obj, scene, index):
    st = sessions.get(obj.meo.session_id)
    with st.session.motion(index) as m:
        want = m.positions()
        names = m.joint_names
    action = obj.animation_data.action
    frames = st.clips[index].frames
    got = evaluated(obj, scene, frames, names)
    err = float(np.linalg.norm(got - want, axis=2).max())
    results.append((label, err, len(frames), len(names)))
    check(err < TOL, "%s: max |Blender - meo| = %.3g mm over %d frames x %d joints (action %s)"
          % (label, err * 1000, len(frames), len(names), action.name))
    return err


def curves(action, bone):
    out = {}
    for fc in action.fcurves:
        if fc.data_path.startswith('pose.bones["%s"]' % bone):
            co = np.empty(2 * len(fc.keyframe_points))
            fc.keyframe_points.foreach_get("co", co)
            out[(fc.data_path, fc.array_index)] = co
    return out


def source_check(label, obj, m, scene, step):
    names = [n for n in m.joint_names if n in obj.pose.bones]
    idx = [m.joint_names.index(n) for n in names]
    frames = 1.0 + step * np.arange(m.frame_count)
    got = evaluated(obj, scene, frames, names, data_space=True)
    err = float(np.linalg.norm(got - m.positions()[:, idx], axis=2).max())
    results.append((label + " source (test's own keying)", err, len(frames), len(names)))
    check(err < TOL, "%s: the built action reproduces the BVH: %.3g mm" % (label, err * 1000))


def tiny_armature(scene):
    """Three bones a, b, c with two keys: no rig meo knows."""
    arm = bpy.data.armatures.new("tiny")
    obj = bpy.data.objects.new("tiny", arm)
    scene.collection.objects.link(obj)
    scene.view_layers[0].objects.active = obj
    with bpy.context.temp_override(scene=scene, active_object=obj, object=obj):
        bpy.ops.object.mode_set(mode="EDIT")
        prev = None
        for i, n in enumerate("abc"):
            eb = arm.edit_bones.new(n)
            eb.head, eb.tail, eb.parent = (0, 0, i), (0, 0, i + 1), prev
            prev = eb
        bpy.ops.object.mode_set(mode="OBJECT")
    obj.animation_data_create()
    obj.animation_data.action = bpy.data.actions.new("tiny_action")
    for n in "abc":
        obj.pose.bones[n].keyframe_insert("rotation_quaternion", frame=1)
        obj.pose.bones[n].rotation_quaternion = (0.9, 0.1, 0.2, 0.1)
        obj.pose.bones[n].keyframe_insert("rotation_quaternion", frame=10)
    return obj


def refusal(obj, scene, instruction):
    try:  # an operator's ERROR report raises RuntimeError when bpy.ops runs it from a script
        return str(run_edit(obj, scene, instruction))
    except RuntimeError as e:
        return str(e).strip()


rng = np.random.default_rng(12)
scene = bpy.context.scene

# --- finding meo: not importable, then through the add-on preference; a failed edit's message ---
if args.meo_path:
    import importlib.util
    check(importlib.util.find_spec("meo") is None, "meo is not importable as is in this Blender")
    tiny = tiny_armature(scene)
    msg = refusal(tiny, scene, "raise your right hand")
    check("meo Python package not found" in msg, "without the package the operator says so: " + msg[:160])
    bpy.context.preferences.addons["meo_blender"].preferences.meo_path = args.meo_path
    msg = refusal(tiny, scene, "raise your right hand")
    check("MEO_ERROR" in msg and len(tiny.meo.motions) == 0,
          "with the preference set meo is found; a skeleton it cannot map is refused with meo's message: " + msg[:200])
    tiny.pose.bones["b"].location = (0.0, 0.3, 0.0)
    tiny.pose.bones["b"].keyframe_insert("location", frame=5)
    msg = refusal(tiny, scene, "raise your right hand")
    check("bone 'b' has a location" in msg, "a moved non-root bone is refused, naming it: " + msg[:120])
    scene.collection.objects.unlink(tiny)
import meo  # noqa: E402  (PYTHONPATH, or the folder the add-on put on sys.path)
scene.render.fps, scene.render.fps_base = 60, 1.0

# --- case 1: 60 fps clip, 60 fps scene, two edits, kept bones, branch, a refused instruction -------
obj, clip = build(args.clip, scene, 1.0, rng, "cc")
source = obj.animation_data.action
source_check("cc 007_01", obj, clip, scene, 1.0)
check(run_edit(obj, scene, "kick higher") == {"FINISHED"}, "meo.edit 'kick higher' finished")
st = sessions.get(obj.meo.session_id)
check(obj.animation_data.action.name == "cc_action_meo_1", "the edit is a new action: " + obj.animation_data.action.name)
compare("cc 007_01 'kick higher' (motion_1)", obj, scene, 1)
with st.session.motion(0) as a, st.session.motion(1) as b:
    moved = float(np.linalg.norm(a.positions() - b.positions(), axis=2).max())
check(moved > 0.05, "the kick edit moved a joint by %.0f mm (the comparison is not of two copies)" % (moved * 1000))
kick_action = obj.animation_data.action
rekeyed = [b.name for b in obj.data.bones if curves(kick_action, b.name).keys() != curves(source, b.name).keys()
           or any(not np.array_equal(v, curves(source, b.name)[k]) for k, v in curves(kick_action, b.name).items())]
euler = [n for n in rekeyed if obj.pose.bones[n].rotation_mode != "QUATERNION"]
check(euler and all(any(k[0].endswith("rotation_euler") for k in curves(kick_action, n)) for n in euler),
      "re-keyed Euler bones stay Euler (%s)" % euler[:4])
check(run_edit(obj, scene, "raise your right hand") == {"FINISHED"}, "meo.edit 'raise your right hand' finished")
compare("cc 007_01 'raise your right hand' (motion_2, from motion_1)", obj, scene, 2)
hand_action = obj.animation_data.action
kept = [b.name for b in obj.data.bones if curves(hand_action, b.name).keys() == curves(kick_action, b.name).keys()
        and all(np.array_equal(curves(hand_action, b.name)[k], curves(kick_action, b.name)[k])
                for k in curves(kick_action, b.name))]
left_leg = [b.name for b in obj.data.bones if "_L_" in b.name and ("Foot" in b.name or "Toe" in b.name)]
check(left_leg and all(n in kept for n in left_leg),
      "%d bones keep their keys bit for bit in motion_2 (left foot and toes among them: %s)" % (len(kept), left_leg[:3]))
check(len(kept) < len(obj.data.bones), "and some bones were re-keyed (%d of %d)" % (len(obj.data.bones) - len(kept), len(obj.data.bones)))
# Branch: view motion_0, edit from it.
obj.meo.active = 0
check(obj.animation_data.action == source, "selecting motion_0 assigns the source action")
compare("cc 007_01 motion_0 (the add-on's reading of the source action)", obj, scene, 0)
check(run_edit(obj, scene, "raise your right hand") == {"FINISHED"}, "meo.edit from motion_0 finished")
check(st.session.report(3)["load"] == "motion_0", "motion_3 loads motion_0 (a branch): " + st.session.report(3)["load"])
compare("cc 007_01 'raise your right hand' (motion_3, branch from motion_0)", obj, scene, 3)
with st.session.motion(0) as m0, meo.Session(m0) as fresh:
    fresh.edit("raise your right hand")
    with fresh.motion(1) as a, st.session.motion(3) as b:
        d = float(np.abs(a.positions() - b.positions()).max())
check(d < 1e-9, "the branch equals the same edit in a fresh session on motion_0 (%.3g m)" % d)
# The add-on branches as the package does (Session.edit(start=k), no program text rewritten): the
# same three notes in a package session on the add-on's motion_0 give motion_3 byte for byte.
with st.session.motion(0) as m0, meo.Session(m0, rig=st.rig, rig_map=st.rig_map, infiller=st.infiller) as same:
    same.edit("kick higher")
    same.edit("raise your right hand")
    same.edit("raise your right hand", start=0)
    with same.motion(3) as a, st.session.motion(3) as b:
        ours, theirs = a.to_bvh_bytes(), b.to_bvh_bytes()
check(ours == theirs, "the add-on's branch is the package's Session.edit(start=0), byte for byte (%d bytes; %d)"
      % (len(theirs), len(ours)))
n_actions = len(bpy.data.actions)
refused = refusal(obj, scene, "make it purple")
check("did not understand" in str(refused) and len(bpy.data.actions) == n_actions and len(st.session) == 4,
      "an instruction meo does not understand is refused with meo's message; no action added (%s)" % refused)

# --- case 2: the same clip in a 23.976 fps scene (keys every 0.3996 frames) -----------------------
scene2 = bpy.data.scenes.new("fps")
scene2.render.fps, scene2.render.fps_base = 24, 1.001
step = (24 / 1.001) / 60.0
obj2, clip2 = build(args.clip, scene2, step, rng, "cc24")
source_check("cc 007_01 at 23.976 fps", obj2, clip2, scene2, step)
check(run_edit(obj2, scene2, "kick higher") == {"FINISHED"}, "meo.edit 'kick higher' in the 23.976 fps scene finished")
st2 = sessions.get(obj2.meo.session_id)
with st2.session.motion(0) as m0:
    check(m0.fps == 60.0 and m0.frame_count == clip2.frame_count, "the clip reads as %g fps, %d frames" % (m0.fps, m0.frame_count))
kf = key_frames(obj2.animation_data.action)
check(abs(kf[1] - kf[0] - step) < 1e-4 and abs(kf[0] - 1.0) < 1e-6, "the edit is keyed on the clip's grid (step %.4f)" % (kf[1] - kf[0]))
compare("cc 007_01 at 23.976 fps 'kick higher'", obj2, scene2, 1)
check(run_edit(obj2, scene2, "faster") == {"FINISHED"}, "meo.edit 'faster' in the 23.976 fps scene finished")
compare("cc 007_01 at 23.976 fps 'faster' (fewer frames)", obj2, scene2, 2)

# --- case 3: a second rig, its 120 fps clip in a 24 fps scene (keys every 0.2 frames) ------------
if args.clip2:
    scene3 = bpy.data.scenes.new("rig2")
    scene3.render.fps, scene3.render.fps_base = 24, 1.0
    step3 = 24.0 / meo.load(args.clip2).fps
    obj3, clip3 = build(args.clip2, scene3, step3, rng, "rig2")
    source_check("daz martial/04 (120 fps, 24 fps scene)", obj3, clip3, scene3, step3)
    check(run_edit(obj3, scene3, "kick higher") == {"FINISHED"}, "meo.edit 'kick higher' on the second rig finished")
    compare("daz martial/04 (120 fps, 24 fps scene) 'kick higher'", obj3, scene3, 1)
    check(run_edit(obj3, scene3, "raise your right hand") == {"FINISHED"}, "meo.edit 'raise your right hand' on the second rig finished")
    compare("daz martial/04 (120 fps, 24 fps scene) 'raise your right hand'", obj3, scene3, 2)

check(hasattr(bpy.types, "MEO_PT_panel") and hasattr(bpy.types, "MEO_UL_motions")
      and bpy.types.MEO_PT_panel.bl_category == "meo", "the sidebar panel and the motion list are registered")
print("\nmeo.edit wall time (conversion, meo, keying):")
for name, instruction, seconds in timings:
    print("  %-8s %-24s %.2f s" % (name, instruction, seconds))
print("\nmax position error per case:")
for label, err, frames, joints in results:
    print("  %-70s %.4f mm  (%d frames x %d joints)" % (label, err * 1000, frames, joints))
if failures:
    print("%d FAILED" % len(failures))
    sys.exit(1)
print("all passed")
sys.exit(0)
