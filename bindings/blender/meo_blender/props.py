"""Properties: the motion list on the armature object, the panel's text fields and the add-on
preferences (docs/HOSTS.md, "Blender add-on")."""
import bpy


def _select_motion(self, context):
    """Selecting a motion in the list shows it: its action is assigned to the armature."""
    obj = self.id_data
    if 0 <= self.active < len(self.motions):
        action = self.motions[self.active].action
        if action is not None:
            if obj.animation_data is None:
                obj.animation_data_create()
            obj.animation_data.action = action


class MeoMotionItem(bpy.types.PropertyGroup):
    action: bpy.props.PointerProperty(type=bpy.types.Action, name="Action")
    instruction: bpy.props.StringProperty(name="Instruction", description="The edit that made this motion")
    index: bpy.props.IntProperty(name="Index", description="The motion's index in the meo session (motion_<index>)")
    base: bpy.props.IntProperty(name="From", description="The motion this one was edited from", default=-1)


class MeoObjectSettings(bpy.types.PropertyGroup):
    instruction: bpy.props.StringProperty(name="Instruction", default="",
                                          description='What to change, in plain language ("kick higher")')
    context: bpy.props.StringProperty(name="Context", default="",
                                      description='What the motion is ("a person kicks with the right leg"); optional')
    rig: bpy.props.StringProperty(name="Rig", default="",
                                  description="meo rig name (cmu, daz, bandai, cc...); empty: detected from bone names")
    rig_map: bpy.props.StringProperty(name="Rig map", default="", subtype="FILE_PATH",
                                      description="A JSON rig map for bone names meo does not know (docs/RIGS.md)")
    infiller: bpy.props.EnumProperty(
        name="Infill", default="auto",
        items=[("auto", "Auto", "meo's default: the spline, which the learned infill does not beat (docs/BENCHMARKS.md)"),
               ("diffusion", "Diffusion", "The learned infill; an error when the model cannot load"),
               ("spline", "Spline", "The spline infill (fast, no model)")],
        description="How meo fills in the frames around an edit (docs/DIFFUSION.md); read when a session starts")
    motions: bpy.props.CollectionProperty(type=MeoMotionItem)
    active: bpy.props.IntProperty(name="Motion", default=0, update=_select_motion)
    session_id: bpy.props.StringProperty(name="Session", default="", options={"HIDDEN"})


class MeoPreferences(bpy.types.AddonPreferences):
    bl_idname = __package__

    meo_path: bpy.props.StringProperty(
        name="meo package folder", subtype="DIR_PATH", default="",
        description="Folder holding the meo Python package (e.g. <meo>/bindings/python); used when "
                    "'import meo' fails, before $MEO_PYTHONPATH")
    library: bpy.props.StringProperty(
        name="libmeo.so", subtype="FILE_PATH", default="",
        description="The meo library, when the package does not find it ($MEO_LIBRARY wins)")

    def draw(self, context):
        self.layout.prop(self, "meo_path")
        self.layout.prop(self, "library")


classes = (MeoMotionItem, MeoObjectSettings, MeoPreferences)


def register():
    for c in classes:
        bpy.utils.register_class(c)
    bpy.types.Object.meo = bpy.props.PointerProperty(type=MeoObjectSettings)


def unregister():
    del bpy.types.Object.meo
    for c in reversed(classes):
        bpy.utils.unregister_class(c)
