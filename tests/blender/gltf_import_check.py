# Blender's own glTF importer reading meo's .glb (docs/FORMATS.md, "glTF 2.0"): every
# bone's head in world space (armature matrix_world @ pose_bone.head), evaluated on the frames
# meo sampled, against meo's forward-kinematics positions within 1 mm.
# With a third argument, the scene is then exported again by Blender's glTF exporter to that path
# (for meo to read back: tests/host/blender_gltf_test.sh).
# Usage: blender -b --factory-startup --python gltf_import_check.py -- FILE.glb EXPECTED.json [OUT.glb]
# (EXPECTED.json from tests/host/gltf_fk_dump.cpp). Exit 0 within tolerance, 1 otherwise.
import json
import sys

import bpy
from mathutils import Vector

TOLERANCE_M = 1e-3


def main():
    args = sys.argv[sys.argv.index("--") + 1:]
    glb, expected_path = args[:2]
    with open(expected_path) as f:
        expected = json.load(f)
    fps = expected["fps"]
    scene = bpy.context.scene
    # The importer lays keys at time * scene fps: with the scene at the motion's own rate every
    # meo frame is a whole Blender frame (no interpolation between keys).
    if abs(fps - round(fps)) > 1e-9:
        print("meo: the motion's rate %g is not whole; Blender frames would fall between keys" % fps)
        return 1
    scene.render.fps = int(round(fps))
    scene.render.fps_base = 1.0
    for obj in list(bpy.data.objects):
        bpy.data.objects.remove(obj, do_unlink=True)
    # Bone heads are node positions whatever bone orientation heuristic is used.
    bpy.ops.import_scene.gltf(filepath=glb, bone_heuristic="BLENDER", guess_original_bind_pose=False)
    arms = [o for o in scene.objects if o.type == "ARMATURE"]
    if len(arms) != 1:
        print("meo: expected one armature, Blender made %d" % len(arms))
        return 1
    arm = arms[0]
    action = arm.animation_data.action if arm.animation_data else None
    if action is None:
        print("meo: the armature has no action")
        return 1
    first = min(k.co[0] for fc in action.fcurves for k in fc.keyframe_points)
    names = expected["joints"]
    # glTF Y up -> Blender Z up: (x, y, z) -> (x, -z, y).
    index = {n: i for i, n in enumerate(names)}
    missing = [n for n in names if n not in arm.pose.bones]
    if len(missing) > 0:
        print("meo: bones Blender does not have (renamed?): %s" % ", ".join(missing[:10]))
        return 1
    worst, where = 0.0, ""
    for k, f in enumerate(expected["sampled"]):
        scene.frame_set(int(round(first)) + f)
        for name in names:
            pb = arm.pose.bones[name]
            got = arm.matrix_world @ pb.head
            x, y, z = expected["positions"][k][index[name]]
            err = (got - Vector((x, -z, y))).length
            if err > worst:
                worst, where = err, "frame %d joint %s" % (f, name)
    print("meo: Blender import of %s: %d joints x %d frames, max head error %.4f mm (%s)"
          % (glb, len(names), len(expected["sampled"]), worst * 1e3, where))
    if worst > TOLERANCE_M:
        return 1
    if len(args) > 2:
        bpy.ops.export_scene.gltf(filepath=args[2], export_format="GLB", export_animations=True)
    return 0


sys.exit(main())
