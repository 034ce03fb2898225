"""meo for Blender: edit an armature's action from plain language ("kick higher") with the meo
library (docs/HOSTS.md, "Blender add-on"; bindings/blender/README.md)."""

bl_info = {
    "name": "meo: motion editing from plain language",
    "author": "meo",
    "version": (0, 1, 0),
    "blender": (3, 4, 0),
    "location": "View3D > Sidebar > meo",
    "description": "Edit the active armature's action with an instruction; each edit is a new action",
    "category": "Animation",
}

if "bpy" in locals():  # script reload
    import importlib
    for _m in (convert, finder, sessions, props, operators, ui):  # noqa: F821
        importlib.reload(_m)
else:
    from . import convert, finder, sessions, props, operators, ui  # noqa: F401

import bpy  # noqa: E402,F401  (its presence in locals() marks a reload, above)


def register():
    props.register()
    operators.register()
    ui.register()


def unregister():
    ui.unregister()
    operators.unregister()
    props.unregister()
    sessions.clear()
