"""The sidebar panel, View3D > Sidebar > meo (docs/HOSTS.md, "Blender add-on")."""
import bpy


class MEO_UL_motions(bpy.types.UIList):
    def draw_item(self, context, layout, data, item, icon, active_data, active_propname, index):
        label = "motion_%d" % item.index
        if item.instruction:
            label += ": " + item.instruction
        if item.base >= 0 and item.base != item.index - 1:
            label += "  (from motion_%d)" % item.base
        row = layout.row()
        row.label(text=label, icon="ACTION")
        row.label(text=item.action.name if item.action else "(action removed)")


class MEO_PT_panel(bpy.types.Panel):
    bl_label = "meo"
    bl_idname = "MEO_PT_panel"
    bl_space_type = "VIEW_3D"
    bl_region_type = "UI"
    bl_category = "meo"

    def draw(self, context):
        layout = self.layout
        obj = context.active_object
        if obj is None or obj.type != "ARMATURE":
            layout.label(text="Select an armature", icon="INFO")
            return
        ad = obj.animation_data
        layout.label(text="Action: " + (ad.action.name if ad and ad.action else "none"), icon="ACTION")
        settings = obj.meo
        layout.prop(settings, "instruction")
        layout.prop(settings, "context")
        layout.prop(settings, "rig")
        layout.prop(settings, "rig_map")
        layout.prop(settings, "infiller")
        layout.operator("meo.edit", icon="PLAY")
        if len(settings.motions):
            layout.label(text="Motions (select one to view it; an edit starts from the selected one)")
            layout.template_list("MEO_UL_motions", "", settings, "motions", settings, "active", rows=4)
            layout.operator("meo.reset", icon="X")


classes = (MEO_UL_motions, MEO_PT_panel)


def register():
    for c in classes:
        bpy.utils.register_class(c)


def unregister():
    for c in reversed(classes):
        bpy.utils.unregister_class(c)
