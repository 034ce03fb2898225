"""Blender's own glTF export of a BVH clip, as a user's template would be (tests/host/
gltf_template_test.sh): the clip through Blender's BVH importer at its own unit (frame 1 first,
so the keys start one frame after 0, as Blender exports them), a mesh skinned to its root bone (a scene root, as glTF wants a skinned mesh),
written as GLB.
Usage: blender -b --factory-startup --python blender_export_glb.py -- IN.bvh OUT.glb METRES_PER_UNIT"""
import builtins
import sys

import bpy
from io_anim_bvh import import_bvh

# Blender 3.4's BVH importer opens with mode 'rU', which Python 3.11 refuses.
import_bvh.open = lambda f, mode="r", *a, **k: builtins.open(f, mode.replace("U", ""), *a, **k)
src, out, scale = sys.argv[sys.argv.index("--") + 1:][:3]
bpy.ops.wm.read_factory_settings(use_empty=True)
bpy.ops.import_anim.bvh(filepath=src, global_scale=float(scale), frame_start=1, use_fps_scale=False,
                        update_scene_fps=True, update_scene_duration=True)
arm = bpy.context.active_object
root = [b for b in arm.data.bones if b.parent is None][0].name
mesh = bpy.data.meshes.new("body")
mesh.from_pydata([(0, 0, 0), (0.1, 0, 0), (0, 0.1, 0), (0, 0, 0.1)], [], [(0, 1, 2), (0, 1, 3), (0, 2, 3), (1, 2, 3)])
body = bpy.data.objects.new("body", mesh)
bpy.context.scene.collection.objects.link(body)
group = body.vertex_groups.new(name=root)
group.add([0, 1, 2, 3], 1.0, "REPLACE")
body.modifiers.new("armature", "ARMATURE").object = arm
bpy.ops.export_scene.gltf(filepath=out, export_format="GLB", export_animations=True)
