"""Blender's glTF importer reading a .glb meo wrote, then Blender's FBX exporter writing the scene
(docs/FORMATS.md, "FBX"): the path a user takes from meo's glTF to an FBX.

    blender -b --factory-startup --python-exit-code 1 --python tests/blender/gltf_to_fbx.py -- \
        IN.glb OUT.fbx FPS

FPS is the clip's frame rate: the scene runs at it so that every glTF key lands on a whole Blender
frame and the exporter bakes one FBX key per clip frame (no simplification). Prints the armature's
bone names and frame range for the log.
"""
import sys

import bpy


def main():
    args = sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else []
    if len(args) != 3:
        raise SystemExit("usage: gltf_to_fbx.py -- IN.glb OUT.fbx FPS")
    glb, fbx, fps = args[0], args[1], float(args[2])
    if abs(fps - round(fps)) > 1e-9:
        raise SystemExit("gltf_to_fbx: the clip's rate %g is not whole; Blender frames would fall between keys" % fps)
    bpy.ops.wm.read_factory_settings(use_empty=True)
    scene = bpy.context.scene
    scene.render.fps = int(round(fps))
    scene.render.fps_base = 1.0
    # Bone heads are the glTF nodes' positions whatever orientation heuristic is chosen; BLENDER
    # (Blender's default) points bones at their children, as a user's import would.
    bpy.ops.import_scene.gltf(filepath=glb, bone_heuristic="BLENDER", guess_original_bind_pose=False)
    arms = [o for o in scene.objects if o.type == "ARMATURE"]
    if len(arms) != 1:
        raise SystemExit("gltf_to_fbx: expected one armature, Blender made %d" % len(arms))
    arm = arms[0]
    action = arm.animation_data.action if arm.animation_data else None
    if action is None:
        raise SystemExit("gltf_to_fbx: the armature has no action")
    first, last = action.frame_range
    scene.frame_start = int(round(first))
    scene.frame_end = int(round(last))
    bpy.ops.export_scene.fbx(
        filepath=fbx, object_types={"ARMATURE"}, use_selection=False, apply_unit_scale=True,
        apply_scale_options="FBX_SCALE_NONE", axis_up="Y", axis_forward="-Z", add_leaf_bones=False,
        bake_anim=True, bake_anim_use_all_bones=True, bake_anim_use_nla_strips=False,
        bake_anim_use_all_actions=False, bake_anim_force_startend_keying=True, bake_anim_step=1.0,
        bake_anim_simplify_factor=0.0)
    print("gltf_to_fbx: %s -> %s, armature %s, %d bones, frames %d..%d at %d fps" % (
        glb, fbx, arm.name, len(arm.data.bones), scene.frame_start, scene.frame_end, scene.render.fps))
    print("gltf_to_fbx: bones " + " ".join(b.name for b in arm.data.bones))


main()
