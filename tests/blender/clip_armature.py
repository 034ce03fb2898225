"""An armature and action built from a BVH clip read by meo, with Blender-style bones meo would
never pick (tests/blender/addon_test.py and writeback_test.py): +Y along the bone, random rolls,
some aimed away from their child; armature data in Y-up centimetres under an object rotated 90
degrees about X, yawed and scaled by 0.01; keys made through Blender's own matrices (not the
add-on's formulas), linear, every `step` scene frames from frame 1, a mix of quaternion and Euler
rotation modes."""
import math

import bpy
import numpy as np
from mathutils import Euler, Matrix, Quaternion, Vector


def build(meo, clip_path, scene, step, rng, name):
    """An armature object + action in `scene` from a BVH read by `meo`; keys every `step` frames."""
    m = meo.load(clip_path)
    names, parents = m.joint_names, m.parents
    children = [[] for _ in names]
    for j, p in enumerate(parents):
        if p >= 0:
            children[p].append(j)
    pos = m.positions()
    rest = np.zeros((len(names), 3))
    offsets = m.rest_offsets
    for j, p in enumerate(parents):
        rest[j] = offsets[j] + (rest[p] if p >= 0 else 0)
    bone_joints = [j for j in range(len(names)) if not (names[j].endswith("_End") and not children[j])]
    arm = bpy.data.armatures.new(name)
    obj = bpy.data.objects.new(name, arm)
    scene.collection.objects.link(obj)
    # Data in Y-up centimetres; the object turns it Z-up (+90 about X), yaws it and scales to metres.
    obj.rotation_euler = Euler((math.pi / 2, 0.0, 0.6), "XYZ")
    obj.scale = (0.01, 0.01, 0.01)
    obj.location = (1.5, -2.0, 0.25)
    bpy.context.window_manager  # noqa: B018
    view_layer = scene.view_layers[0]
    view_layer.objects.active = obj
    with bpy.context.temp_override(scene=scene, view_layer=view_layer, active_object=obj, object=obj):
        bpy.ops.object.mode_set(mode="EDIT")
        ebs = {}
        for j in bone_joints:
            eb = arm.edit_bones.new(names[j])
            head = Vector(rest[j] / 0.01)
            kids = [c for c in children[j] if np.linalg.norm(rest[c] - rest[j]) > 1e-4]
            if kids and rng.random() > 0.3:
                tail = Vector(rest[kids[0]] / 0.01)
            else:  # aimed anywhere: a rest orientation meo would never pick
                d = rng.normal(size=3)
                tail = head + Vector(d / np.linalg.norm(d) * 5.0)
            eb.head, eb.tail = head, tail
            eb.roll = float(rng.uniform(-math.pi, math.pi))
            if parents[j] >= 0:
                eb.parent = ebs[names[parents[j]]]
            ebs[names[j]] = eb
        bpy.ops.object.mode_set(mode="OBJECT")
    bpy.context.view_layer.update()
    M = obj.matrix_world.copy()
    Minv = M.inverted()
    Ro = M.to_quaternion()
    modes = {}
    for i, j in enumerate(bone_joints):
        pb = obj.pose.bones[names[j]]
        pb.rotation_mode = "QUATERNION" if i % 5 else ("YXZ" if i % 10 else "ZXY")
        modes[names[j]] = pb.rotation_mode
    # meo world rotations (a BVH rest frame is the world's): product of the local rotations.
    local = m.local_rotations()
    F = m.frame_count
    world = np.zeros_like(local)
    for j, p in enumerate(parents):
        if p < 0:
            world[:, j] = local[:, j]
        else:
            a, b = world[:, p], local[:, j]
            ax, ay, az, aw = a.T
            bx, by, bz, bw = b.T
            world[:, j] = np.stack([aw * bx + ax * bw + ay * bz - az * by, aw * by - ax * bz + ay * bw + az * bx,
                                    aw * bz + ax * by - ay * bx + az * bw, aw * bw - ax * bx - ay * by - az * bz], 1)
    action = bpy.data.actions.new(name + "_action")
    obj.animation_data_create()
    obj.animation_data.action = action
    frames = 1.0 + step * np.arange(F)
    values = {}
    rest_world = {n: M @ obj.data.bones[n].matrix_local for n in (names[j] for j in bone_joints)}
    prev_euler = {}
    for f in range(F):
        P = {}
        for j in bone_joints:
            n = names[j]
            rs = rest_world[n].to_3x3()
            # The clip in the armature's data space (Y-up cm), carried into the world by the object.
            delta = Ro @ Quaternion((world[f, j][3], *world[f, j][:3])) @ Ro.inverted()
            Mw = Matrix.Translation(M @ Vector(pos[f, j] / 0.01)) @ (delta.to_matrix() @ rs).to_4x4()
            P[n] = Minv @ Mw
            b = obj.data.bones[n]
            if b.parent is None:
                L = b.matrix_local.inverted() @ P[n]
            else:
                L = (P[b.parent.name] @ b.parent.matrix_local.inverted() @ b.matrix_local).inverted() @ P[n]
            q = L.to_quaternion()
            vals = values.setdefault(n, {"q": [], "loc": []})
            if modes[n] == "QUATERNION":
                if vals["q"] and np.dot(vals["q"][-1], q[:]) < 0:
                    q = -q
                vals["q"].append(list(q[:]))
            else:
                e = q.to_euler(modes[n], prev_euler[n]) if n in prev_euler else q.to_euler(modes[n])
                prev_euler[n] = e
                vals["q"].append(list(e[:]))
            if b.parent is None:
                vals["loc"].append(list(L.translation))
    for n, vals in values.items():
        prop = "rotation_quaternion" if modes[n] == "QUATERNION" else "rotation_euler"
        series = [(prop, np.array(vals["q"]))]
        if vals["loc"]:
            series.append(("location", np.array(vals["loc"])))
        for prop, arr in series:
            for i in range(arr.shape[1]):
                fc = action.fcurves.new('pose.bones["%s"].%s' % (n, prop), index=i, action_group=n)
                fc.keyframe_points.add(F)
                co = np.empty(2 * F)
                co[0::2], co[1::2] = frames, arr[:, i]
                fc.keyframe_points.foreach_set("co", co)
                fc.keyframe_points.foreach_set("interpolation", [1] * F)
                fc.update()
    return obj, m
