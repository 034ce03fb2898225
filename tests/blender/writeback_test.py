"""The add-on writes back only what an edit changed (bindings/blender/meo_blender/writeback.py;
docs/HOSTS.md, "Blender add-on"), inside Blender:

  blender -b --factory-startup --python tests/blender/writeback_test.py -- --addons bindings/blender \
      --meo-path bindings/python --sparse <mocap>/bandai-eval/...walk....bvh --dense <mocap>/cmu-mb/131_01.bvh

Each clip is imported with Blender's own BVH importer (its bones, its Euler modes). The sparse case
keeps a key every 5 frames, Bezier with auto-clamped handles, as a hand-keyed action; the dense case
keeps the importer's key on every frame; the irregular case keys off one grid (the add-on then
samples every frame, and a changed bone may be re-keyed on them). "raise your right arm" is then run through the add-on's
operator. Checks: every bone whose F-curves changed in any way (keys, handles, interpolation) really
rotated by more than 1e-5 rad on some scene frame (or the root moved by more than 1e-6 m); the
bones of the left arm, both legs and the head keep their F-curves bit for bit; the right arm did
move; a rewritten bone of the sparse action keeps its key times and Bezier keys; and Blender's
evaluated joints match meo's edited motion within 1 mm on the clip's frames. Prints the number of
bones rewritten per case (run it with --addons pointing at an older add-on to compare)."""
import argparse
import math
import os
import re
import sys

import addon_utils
import bpy
import numpy as np
from mathutils import Euler, Quaternion

argv = sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else []
ap = argparse.ArgumentParser()
ap.add_argument("--addons", required=True)
ap.add_argument("--meo-path", required=True)
ap.add_argument("--sparse", action="append", default=[])
ap.add_argument("--dense", action="append", default=[])
ap.add_argument("--irregular", action="append", default=[], help="sparse keys off one grid (per-frame samples)")
ap.add_argument("--built", action="append", default=[],
                help="a clip as tests/blender/clip_armature.py builds it (odd rolls, Y-up cm data, rotated "
                     "object), sparse and dense")
ap.add_argument("--instruction", default="raise your right arm")
args = ap.parse_args(argv)

sys.path.insert(0, args.addons)
assert addon_utils.enable("meo_blender", default_set=True, handle_error=None) is not None, "the add-on did not enable"
bpy.context.preferences.addons["meo_blender"].preferences.meo_path = args.meo_path
from meo_blender import finder, sessions  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import clip_armature  # noqa: E402

ROT_TOL, LOC_TOL, POS_TOL = 1e-5, 1e-6, 1e-3
# Where the limbs start, across the rigs' naming (bandai, CMU MotionBuilder, CMU Daz, CC).
LIMBS = {"right arm": r"^(Shoulder_R|RightShoulder|rCollar|CC_Base_R_Clavicle)$",
         "left arm": r"^(Shoulder_L|LeftShoulder|lCollar|CC_Base_L_Clavicle)$",
         "right leg": r"^(UpperLeg_R|RHipJoint|rButtock|CC_Base_R_Thigh)$",
         "left leg": r"^(UpperLeg_L|LHipJoint|lButtock|CC_Base_L_Thigh)$",
         "head": r"^(Head|head|CC_Base_Head)$"}
failures = []
summary = []


def check(cond, what):
    print(("ok   " if cond else "FAIL ") + what, flush=True)
    if not cond:
        failures.append(what)


def subtree(obj, pattern):
    roots = [b for b in obj.data.bones if re.match(pattern, b.name)]
    if len(roots) != 1:
        return None
    return [roots[0].name] + [c.name for c in roots[0].children_recursive]


def snapshot(action):
    """Everything an F-curve holds, per (data path, index)."""
    out = {}
    for fc in action.fcurves:
        n = len(fc.keyframe_points)
        arrays = []
        for attr in ("co", "handle_left", "handle_right"):
            a = np.empty(2 * n)
            fc.keyframe_points.foreach_get(attr, a)
            arrays.append(a)
        kinds = [(k.interpolation, k.handle_left_type, k.handle_right_type, k.easing) for k in fc.keyframe_points]
        out[(fc.data_path, fc.array_index)] = (arrays, kinds, fc.extrapolation, len(fc.modifiers))
    return out


def same(a, b):
    return a[1:] == b[1:] and all(np.array_equal(x, y) for x, y in zip(a[0], b[0]))


def bone_of(path):
    m = re.match(r'pose\.bones\["(.*)"\]', path)
    return m.group(1) if m else None


def rotations(obj, action, frames):
    """(F, bones, 4) x y z w local rotations of every bone from the action's curves."""
    out = {}
    for pb in obj.pose.bones:
        mode = pb.rotation_mode
        prop = {"QUATERNION": "rotation_quaternion", "AXIS_ANGLE": "rotation_axis_angle"}.get(mode, "rotation_euler")
        count = 3 if prop == "rotation_euler" else 4
        path = 'pose.bones["%s"].%s' % (pb.name, prop)
        vals = np.empty((len(frames), count))
        for i in range(count):
            fc = action.fcurves.find(path, index=i)
            vals[:, i] = [fc.evaluate(f) for f in frames] if fc else list(getattr(pb, prop))[i]
        q = np.empty((len(frames), 4))
        for f, v in enumerate(vals):
            if mode == "QUATERNION":
                qq = Quaternion(v).normalized()
            elif mode == "AXIS_ANGLE":
                qq = Quaternion(v[1:], v[0])
            else:
                qq = Euler(v, mode).to_quaternion()
            q[f] = [qq.x, qq.y, qq.z, qq.w]
        out[pb.name] = q
    return out


def angle(a, b):
    """Radians between unit quaternions (x y z w): 0 for equal ones, accurate near 0."""
    aw, bw = a[..., 3:], b[..., 3:]
    v = aw * b[..., :3] - bw * a[..., :3] - np.cross(a[..., :3], b[..., :3])
    w = (a * b).sum(axis=-1)
    return 2.0 * np.arctan2(np.linalg.norm(v, axis=-1), np.abs(w))


def location(action, bone, frames):
    path = 'pose.bones["%s"].location' % bone
    fcs = [action.fcurves.find(path, index=i) for i in range(3)]
    return np.array([[fc.evaluate(f) if fc else 0.0 for fc in fcs] for f in frames])


def sparsify(action, every, irregular=False):
    """Keeps keys on frames 1, 1+every, ... (irregular: also those 3 past a multiple of 7, so the
    keys lie off one grid), Bezier with auto-clamped handles."""
    curves = []
    for fc in action.fcurves:
        co = np.empty(2 * len(fc.keyframe_points))
        fc.keyframe_points.foreach_get("co", co)
        curves.append((fc.data_path, fc.array_index, fc.group.name if fc.group else "", co))
    for fc in list(action.fcurves):
        action.fcurves.remove(fc)
    for path, index, group, co in curves:
        t, v = co[0::2], co[1::2]
        k = np.round(t - t[0])
        keep = (k % every == 0) | ((k % 7 == 3) if irregular else False)
        new = action.fcurves.new(path, index=index, action_group=group)
        new.keyframe_points.add(int(keep.sum()))
        c = np.empty(2 * int(keep.sum()))
        c[0::2], c[1::2] = t[keep], v[keep]
        new.keyframe_points.foreach_set("co", c)
        for k in new.keyframe_points:
            k.interpolation = "BEZIER"
            k.handle_left_type = k.handle_right_type = "AUTO_CLAMPED"
        new.update()


def evaluated(obj, scene, frames, names):
    out = np.empty((len(frames), len(names), 3))
    for i, f in enumerate(frames):
        fl = math.floor(f + 1e-6)
        scene.frame_set(int(fl), subframe=max(0.0, float(f - fl)))
        ob = obj.evaluated_get(bpy.context.evaluated_depsgraph_get())
        M = ob.matrix_world
        for j, n in enumerate(names):
            v = M @ (ob.pose.bones[n].head if n in ob.pose.bones else ob.pose.bones[n[:-len("_End")]].tail)
            out[i, j] = (v[0], v[2], -v[1])
    return out * scene.unit_settings.scale_length


def _bvh_importer_on_python_311():
    """Blender 3.4's BVH importer opens files with mode 'rU', which Python 3.11 (Debian's Blender)
    refuses: its module's open() is given the mode without the 'U'."""
    import builtins
    from io_anim_bvh import import_bvh
    import_bvh.open = lambda file, mode="r", *a, **k: builtins.open(file, mode.replace("U", ""), *a, **k)


def run_case(label, path, every, irregular=False, built=False):
    scene = bpy.data.scenes.new(label)
    bpy.context.window.scene = scene
    meo = finder.get(args.meo_path)
    if built:
        scene.render.fps, scene.render.fps_base = round(meo.load(path).fps), 1.0
        obj, _ = clip_armature.build(meo, path, scene, 1.0, np.random.default_rng(25), label.replace(" ", "_"))
    else:
        # At the file's own unit (meo's detection: CMU MotionBuilder clips are not centimetres), so
        # the armature is a body of human size in metres.
        bpy.ops.import_anim.bvh(filepath=path, global_scale=meo.load(path).unit_scale, frame_start=1,
                                use_fps_scale=False, update_scene_fps=True, update_scene_duration=True)
        obj = bpy.context.active_object
    source = obj.animation_data.action
    if every > 1:
        sparsify(source, every, irregular)
    before = snapshot(source)
    obj.meo.instruction = args.instruction
    try:
        with bpy.context.temp_override(scene=scene, active_object=obj, object=obj):
            result = bpy.ops.meo.edit()
    except RuntimeError as e:
        check(False, "%s: meo.edit failed: %s" % (label, e))
        return
    check(result == {"FINISHED"}, "%s: meo.edit '%s' finished" % (label, args.instruction))
    edited = obj.animation_data.action
    after = snapshot(edited)
    rewritten = sorted({bone_of(k[0]) for k in set(before) | set(after)
                        if k not in before or k not in after or not same(before[k], after[k])} - {None})
    start, end = source.frame_range
    frames = np.arange(math.floor(start), math.ceil(end) + 1, dtype=float)
    r0, r1 = rotations(obj, source, frames), rotations(obj, edited, frames)
    moved = {b: float(angle(r0[b], r1[b]).max()) for b in r0}
    root = obj.data.bones[0].name if obj.data.bones[0].parent is None else [b for b in obj.data.bones if b.parent is None][0].name
    root_moved = float(np.abs(location(source, root, frames) - location(edited, root, frames)).max()
                       * obj.matrix_world.to_scale()[0])  # metres
    no_change = [b for b in rewritten if moved[b] <= ROT_TOL and not (b == root and root_moved > LOC_TOL)]
    summary.append((label, len(rewritten), len(obj.pose.bones), len(no_change)))
    print("%s: %d of %d bones rewritten: %s" % (label, len(rewritten), len(obj.pose.bones),
                                                ", ".join("%s (%.2g rad)" % (b, moved[b]) for b in rewritten)))
    print("%s: how: %s" % (label, dict(edited.get("meo_rewrite", {}))))
    check(not no_change, "%s: no bone rewritten without a real change (%s)"
          % (label, ", ".join("%s %.2g rad" % (b, moved[b]) for b in no_change) or "none"))
    arm = subtree(obj, LIMBS["right arm"])
    check(arm is not None and max(moved[b] for b in arm) > 0.2,
          "%s: the right arm moved (%.2f rad at most)" % (label, max(moved[b] for b in arm) if arm else 0.0))
    for limb in ("left arm", "right leg", "left leg", "head"):
        bones = subtree(obj, LIMBS[limb])
        touched = [b for b in bones or [] if b in rewritten]
        check(bones is not None and not touched and max(moved[b] for b in bones) == 0.0,
              "%s: the %s (%d bones) keeps its F-curves bit for bit%s" % (label, limb, len(bones or []),
                                                                          (": " + ", ".join(touched)) if touched else ""))
    if every > 1 and not irregular:
        kept = all(np.array_equal(after[k][0][0][0::2], before[k][0][0][0::2]) and
                   all(kind[0] == "BEZIER" for kind in after[k][1])
                   for k in after if bone_of(k[0]) in rewritten and k in before)
        check(kept, "%s: rewritten bones keep the source's key times and Bezier keys" % label)
    st = sessions.get(obj.meo.session_id)
    with st.session.motion(1) as m:
        want, names = m.positions(), m.joint_names
    clip_frames = st.clips[1].frames
    err = float(np.linalg.norm(evaluated(obj, scene, clip_frames, names) - want, axis=2).max())
    check(err < POS_TOL, "%s: Blender's joints match meo's edit within 1 mm (%.3g mm over %d frames)"
          % (label, err * 1000, len(clip_frames)))


_bvh_importer_on_python_311()
for p in args.sparse:
    run_case("sparse " + p.split("/")[-1], p, 5)
for p in args.irregular:
    run_case("irregular " + p.split("/")[-1], p, 5, irregular=True)
for p in args.dense:
    run_case("dense " + p.split("/")[-1], p, 1)
for p in args.built:
    run_case("built sparse " + p.split("/")[-1], p, 5, built=True)
    run_case("built dense " + p.split("/")[-1], p, 1, built=True)
print("\nbones rewritten per case (rewritten / bones, of them without a real change):")
for label, n, total, bad in summary:
    print("  %-50s %3d / %3d  %d" % (label, n, total, bad))
if failures:
    print("%d FAILED" % len(failures))
    sys.exit(1)
print("writeback: all passed")
sys.exit(0)
