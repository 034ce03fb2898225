"""Operators meo.edit and meo.reset (docs/HOSTS.md, "Blender add-on")."""
import bpy

from . import convert, finder, sessions, writeback


def _selected(settings, action) -> int:
    """The list index of the motion being viewed: the active item when its action is assigned, else
    the item holding the assigned action, else -1 (the user assigned another action)."""
    items = settings.motions
    if 0 <= settings.active < len(items) and items[settings.active].action == action:
        return settings.active
    for i, item in enumerate(items):
        if item.action == action:
            return i
    return -1


class MEO_OT_edit(bpy.types.Operator):
    """Edit the armature's action with meo from the instruction: the result becomes a new action"""
    bl_idname = "meo.edit"
    bl_label = "Edit"
    bl_options = {"REGISTER", "UNDO"}

    @classmethod
    def poll(cls, context):
        obj = context.active_object
        return obj is not None and obj.type == "ARMATURE"

    def execute(self, context):
        try:
            return self._execute(context)
        except finder.MeoNotFound as e:
            self.report({"ERROR"}, str(e))
        except convert.ConvertError as e:
            self.report({"ERROR"}, "meo: " + str(e))
        except Exception as e:  # meo.MeoError (its message says what was not understood) and the rest
            meo = finder._meo
            if meo is not None and isinstance(e, meo.MeoError):
                self.report({"ERROR"}, "meo: " + str(e))
            else:
                self.report({"ERROR"}, "meo add-on: %s: %s" % (type(e).__name__, e))
        return {"CANCELLED"}

    def _execute(self, context):
        obj = context.active_object
        scene = context.scene
        settings = obj.meo
        instruction = settings.instruction.strip()
        if not instruction:
            self.report({"ERROR"}, "meo: type an instruction first (e.g. \"kick higher\")")
            return {"CANCELLED"}
        action = obj.animation_data.action if obj.animation_data else None
        if action is None:
            self.report({"ERROR"}, "meo: armature '%s' has no action to edit" % obj.name)
            return {"CANCELLED"}
        prefs = finder.preferences(context)
        meo = finder.get(prefs.meo_path if prefs else "", prefs.library if prefs else "")

        state = sessions.get(settings.session_id)
        if state is not None and state.clips[0].layout.bones != convert.bone_order(obj):
            state = None  # the bones changed since the session started: start again on this action
        k = _selected(settings, action) if state is not None else -1
        if state is None or k < 0 or not 0 <= settings.motions[k].index < len(state.clips):
            # A new session on the assigned action (first edit, another action, edited bones, or a
            # reloaded file); the list then starts again (the earlier actions stay in the file).
            sessions.drop(settings.session_id)
            clip = convert.Clip(obj, action, scene)
            rig = settings.rig.strip() or None
            rig_map = bpy.path.abspath(settings.rig_map) if settings.rig_map.strip() else None
            with clip.motion(meo) as motion:
                session = meo.Session(motion, rig=rig, rig_map=rig_map, infiller=settings.infiller)
            state = sessions.State(meo, session, clip, rig, rig_map, settings.infiller)
            settings.session_id = sessions.new_id()
            sessions.put(settings.session_id, state)
            settings.motions.clear()
            item = settings.motions.add()
            item.action, item.index, item.base = action, 0, -1
            settings["active"] = 0  # no update callback: the action is already assigned
            k = 0

        base_item = settings.motions[k]
        edit = sessions.edit_from(state, base_item.index, instruction, settings.context.strip() or None)
        root_name = settings.motions[0].action.name if settings.motions[0].action else action.name
        name = "%s_meo_%d" % (root_name, edit.index)
        with state.session.motion(edit.index) as m:
            new_action, changed, clip = writeback.write_action(base_item.action, state.clips[base_item.index], m, name,
                                                             scene)
        new_action.use_fake_user = True  # kept in the file while another motion is viewed
        state.clips.append(clip)  # clips[i] is motion_i's (a Blender undo may drop list items, not motions)
        item = settings.motions.add()
        item.action, item.instruction, item.index, item.base = new_action, instruction, edit.index, base_item.index
        settings.active = len(settings.motions) - 1  # assigns the new action
        f = edit.report.get("fidelity", {})
        self.report({"INFO"}, "meo: %s from motion_%d -> action '%s' (%d bones re-keyed; %s/%s checks passed)"
                    % (edit.name, base_item.index, new_action.name, len(changed), f.get("passed"), f.get("total")))
        # The feet (docs/MEO_LANGUAGE.md, "Plausibility"): a lost planted foot or one through the floor warns.
        p = edit.report.get("plausibility") or {}
        if p and not p.get("plausible", True):
            self.report({"WARNING"}, "meo: %s" % p.get("problem"))
        elif p.get("planted_frames"):
            self.report({"INFO"}, "meo: planted feet kept on %d of %d frames" % (p.get("planted_kept", 0),
                                                                                p.get("planted_frames", 0)))
        return {"FINISHED"}


class MEO_OT_reset(bpy.types.Operator):
    """Forget the meo session of this armature (its actions stay)"""
    bl_idname = "meo.reset"
    bl_label = "New session"

    def execute(self, context):
        obj = context.active_object
        if obj is None or obj.type != "ARMATURE":
            return {"CANCELLED"}
        sessions.drop(obj.meo.session_id)
        obj.meo.session_id = ""
        obj.meo.motions.clear()
        return {"FINISHED"}


classes = (MEO_OT_edit, MEO_OT_reset)


def register():
    for c in classes:
        bpy.utils.register_class(c)


def unregister():
    for c in reversed(classes):
        bpy.utils.unregister_class(c)
