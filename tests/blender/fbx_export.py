"""Builds an armature and its action in Blender from a motion meo wrote, exports it as FBX and
writes the bone world positions Blender evaluates per frame (docs/FORMATS.md, "FBX").

    blender -b --factory-startup --python tests/blender/fbx_export.py -- \
        MOTION.json OUT.fbx POSITIONS.json [--up Y --forward -Z] [--scale-options FBX_SCALE_NONE]
        [--global-scale 1] [--scene-unit 1] [--leaf-bones] [--no-animation] [--nan-key]
        [--prefix mixamorig:]

MOTION.json (tests/core/io/fbx_blender_test.cpp writes it): {"fps", "names", "parents",
"frames": [{"positions": [[x, y, z] per joint], "rotations": [[x, y, z, w] per joint]}]}, world
positions in metres and world rotations in meo's axes (Y up, +Z the character's facing). The
armature is built in Blender's axes (Z up, the character facing -Y); --scene-unit sets the scene's
metres per Blender unit (0.01: a centimetre scene); --nan-key
keys the root's X location as NaN on frame 1 (a bad file for the reader's tests). POSITIONS.json: {"names", "fps", "frames":
[[[x, y, z] per bone] per frame]} in metres, meo's axes: what a reader of OUT.fbx must find.
"""
import json
import sys

import bpy
from mathutils import Matrix, Quaternion, Vector


def parse(argv):
    argv = argv[argv.index("--") + 1:] if "--" in argv else []
    if len(argv) < 3:
        raise SystemExit("usage: fbx_export.py -- MOTION.json OUT.fbx POSITIONS.json [options]")
    opts = {"motion": argv[0], "fbx": argv[1], "positions": argv[2], "up": "Y", "forward": "-Z",
            "scale_options": "FBX_SCALE_NONE", "global_scale": 1.0, "scene_unit": 1.0,
            "leaf_bones": False, "animation": True, "prefix": "", "nan_key": False}
    rest = argv[3:]
    i = 0
    while i < len(rest):
        a = rest[i]
        if a == "--leaf-bones":
            opts["leaf_bones"] = True
        elif a == "--no-animation":
            opts["animation"] = False
        elif a == "--nan-key":
            opts["nan_key"] = True
        elif a in ("--up", "--forward", "--scale-options", "--global-scale", "--scene-unit", "--prefix"):
            if i + 1 >= len(rest):
                raise SystemExit(a + " needs a value")
            key = a[2:].replace("-", "_")
            opts[key] = float(rest[i + 1]) if key in ("global_scale", "scene_unit") else rest[i + 1]
            i += 1
        else:
            raise SystemExit("unknown option " + a)
        i += 1
    return opts


# meo (Y up, facing +Z) to Blender (Z up, facing -Y): x stays, meo +Z is Blender -Y, meo Y is Blender Z.
C = Matrix(((1, 0, 0), (0, 0, -1), (0, 1, 0)))
C_INV = C.transposed()


def to_blender_vec(p, per_unit):
    return C @ Vector(p) / per_unit


def to_blender_rot(q):
    r = Quaternion((q[3], q[0], q[1], q[2])).to_matrix()
    return C @ r @ C_INV


def main():
    o = parse(sys.argv)
    with open(o["motion"]) as f:
        m = json.load(f)
    names = [o["prefix"] + n for n in m["names"]]
    parents = m["parents"]
    frames = m["frames"]
    n = len(names)
    unit = o["scene_unit"]  # metres per Blender unit

    bpy.ops.wm.read_factory_settings(use_empty=True)
    scene = bpy.context.scene
    scene.unit_settings.system = "METRIC"
    scene.unit_settings.scale_length = unit
    fps = m["fps"]
    scene.render.fps = int(round(fps))
    scene.render.fps_base = scene.render.fps / fps
    scene.frame_start = 0
    scene.frame_end = len(frames) - 1

    arm_data = bpy.data.armatures.new("Armature")
    arm = bpy.data.objects.new("Armature", arm_data)
    scene.collection.objects.link(arm)
    bpy.context.view_layer.objects.active = arm
    arm.select_set(True)

    # Rest: frame 0's positions with identity rotations would not be meo's rest; the rest pose is
    # the one the JSON gives as "rest" (world positions, all rotations identity).
    rest = [to_blender_vec(p, unit) for p in m["rest"]]
    children = [[] for _ in range(n)]
    for j, p in enumerate(parents):
        if p >= 0:
            children[p].append(j)
    min_len = 0.02 / unit
    bpy.ops.object.mode_set(mode="EDIT")
    ebones = []
    for j in range(n):
        eb = arm_data.edit_bones.new(names[j])
        eb.head = rest[j]
        d = Vector((0, 0, 0))
        if children[j]:
            d = sum((rest[c] - rest[j] for c in children[j]), Vector((0, 0, 0))) / len(children[j])
        if d.length < min_len and parents[j] >= 0:
            d = rest[j] - rest[parents[j]]
        if d.length < 1e-9:
            d = Vector((0, 0, 1))
        eb.tail = rest[j] + d.normalized() * max(d.length, min_len)
        eb.roll = 0.0
        if parents[j] >= 0:
            eb.parent = ebones[parents[j]]
            eb.use_connect = False
        ebones.append(eb)
    bpy.ops.object.mode_set(mode="POSE")

    bones = arm.data.bones
    rest_m = [bones[names[j]].matrix_local.copy() for j in range(n)]
    pbones = [arm.pose.bones[names[j]] for j in range(n)]
    for pb in pbones:
        pb.rotation_mode = "QUATERNION"

    if o["animation"]:
        prev = [None] * n
        for f, fr in enumerate(frames):
            pose = []
            for j in range(n):
                r = to_blender_rot(fr["rotations"][j]) @ rest_m[j].to_3x3()
                pm = r.to_4x4()
                pm.translation = to_blender_vec(fr["positions"][j], unit)
                pose.append(pm)
            for j in range(n):
                p = parents[j]
                if p < 0:
                    basis = rest_m[j].inverted() @ pose[j]
                else:
                    basis = rest_m[j].inverted() @ rest_m[p] @ pose[p].inverted() @ pose[j]
                loc, rot, _ = basis.decompose()
                if prev[j] is not None and prev[j].dot(rot) < 0:
                    rot.negate()
                prev[j] = rot
                if o["nan_key"] and f == 1 and j == 0:
                    loc.x = float("nan")
                pbones[j].location = loc
                pbones[j].rotation_quaternion = rot
                pbones[j].keyframe_insert("location", frame=f)
                pbones[j].keyframe_insert("rotation_quaternion", frame=f)
        if arm.animation_data and arm.animation_data.action:
            arm.animation_data.action.name = "meo_clip"
    bpy.ops.object.mode_set(mode="OBJECT")

    bpy.ops.export_scene.fbx(
        filepath=o["fbx"], object_types={"ARMATURE"}, use_selection=False,
        apply_unit_scale=True, apply_scale_options=o["scale_options"], global_scale=o["global_scale"],
        axis_up=o["up"], axis_forward=o["forward"], add_leaf_bones=o["leaf_bones"],
        bake_anim=o["animation"], bake_anim_use_all_bones=True, bake_anim_use_nla_strips=False,
        bake_anim_use_all_actions=False, bake_anim_force_startend_keying=True, bake_anim_step=1.0,
        bake_anim_simplify_factor=0.0)

    out = {"names": names, "fps": fps, "frames": []}
    count = len(frames) if o["animation"] else 1
    for f in range(count):
        scene.frame_set(f)
        mw = arm.matrix_world
        row = []
        for j in range(n):
            b = mw @ arm.pose.bones[names[j]].head * unit
            p = C_INV @ b
            row.append([p.x, p.y, p.z])
        out["frames"].append(row)
    with open(o["positions"], "w") as f:
        json.dump(out, f)
    print("fbx_export: wrote %s (%d bones, %d frames)" % (o["fbx"], n, count))


main()
