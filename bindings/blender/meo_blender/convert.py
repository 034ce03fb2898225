"""Blender armature + action <-> meo arrays (docs/HOSTS.md, "Blender add-on").

meo's skeleton is Y up, metres, each joint's rest frame aligned with the world (BVH style: offsets
are world vectors at rest, a local rotation turns the joint from its rest orientation;
docs/CONVENTIONS.md). A Blender bone has its own rest orientation (bone.matrix_local: +Y along the
bone, any roll) and its keys rotate it in that frame. With G_j the bone's rest orientation seen in
meo's world (A @ rest rotation, A = Z-up->Y-up @ the object's rotation), the two are related by a
change of basis:

    meo local rotation  R_j = G_j  q_j  G_j^-1          q_j = the bone's key (rotation_* channels)
    meo rest offset     o_j = s * A (head_j - head_parent)   (armature rest heads; s = metres/unit)
    meo root position   p   = C (M_obj @ (head_root + Rrest_root @ location_key)) * scale_length

so meo's rest pose is the armature's rest pose (meo then uses it as the reference pose when it is a
T-pose, else frame 0) and every world position meo computes is the one Blender evaluates, in Y-up
metres. Leaf bones get a channel-less "<bone>_End" joint at their tail (meo's End Site naming).

Timing: an action has no frame rate of its own. Scene time is the truth: frame f plays at
f * fps_base / fps seconds. The clip's samples are the action's keys when they lie on a uniform
grid (step d scene frames, e.g. 0.4 for a 60 fps clip imported into a 24 fps scene), else one per
scene frame over the keyed range; the clip's rate is scene fps / d (snapped to a whole number
within 0.01, as meo's BVH reader does). An edit is written back on the same grid.
"""
import math
from typing import List, Optional, Tuple

import numpy as np
from mathutils import Euler, Quaternion

# Blender Z up, -Y forward -> meo Y up, +Z forward: (x, y, z) -> (x, z, -y), -90 degrees about X.
Z_UP_TO_Y_UP = Quaternion((1.0, 0.0, 0.0), -math.pi / 2)

ROTATION_PATHS = ("rotation_quaternion", "rotation_euler", "rotation_axis_angle")


class ConvertError(ValueError):
    """The armature or action cannot be handed to meo (the message names the bone or setting)."""


# --- quaternions (numpy, x y z w like meo) --------------------------------------------------------

def q_mul(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    ax, ay, az, aw = np.moveaxis(a, -1, 0)
    bx, by, bz, bw = np.moveaxis(b, -1, 0)
    return np.stack([aw * bx + ax * bw + ay * bz - az * by,
                     aw * by - ax * bz + ay * bw + az * bx,
                     aw * bz + ax * by - ay * bx + az * bw,
                     aw * bw - ax * bx - ay * by - az * bz], axis=-1)


def q_conj(a: np.ndarray) -> np.ndarray:
    return a * np.array([-1.0, -1.0, -1.0, 1.0])


def xyzw(q: Quaternion) -> np.ndarray:
    return np.array([q.x, q.y, q.z, q.w])


def _path(bone: str, prop: str) -> str:
    return 'pose.bones["%s"].%s' % (bone.replace("\\", "\\\\").replace('"', '\\"'), prop)


# --- the skeleton ---------------------------------------------------------------------------------

def _depth_first(root) -> List:
    order: List = []
    stack = [root]
    while stack:  # depth first, children in Blender's order
        b = stack.pop()
        order.append(b)
        stack.extend(reversed(b.children))
    return order


def bone_order(obj) -> List[str]:
    """The bone names in the order Layout gives them (empty when there is not exactly one root)."""
    roots = [b for b in obj.data.bones if b.parent is None]
    return [b.name for b in _depth_first(roots[0])] if len(roots) == 1 else []


class Layout:
    """The armature's skeleton as meo sees it: joint order (parents first), rest offsets (metres,
    Y up), and per bone the rest orientation G in meo's world."""

    def __init__(self, obj, scene) -> None:
        if obj is None or obj.type != "ARMATURE":
            raise ConvertError("the active object is not an armature")
        loc, rot, sca = obj.matrix_world.decompose()
        if obj.matrix_world.to_3x3().determinant() <= 0 or max(sca) - min(sca) > 1e-5 * max(sca):
            raise ConvertError("armature object '%s' has a non-uniform or negative scale %s; meo needs a "
                               "uniform positive scale (apply the scale first)" % (obj.name, tuple(round(v, 6) for v in sca)))
        unit = scene.unit_settings.scale_length or 1.0
        self.scale = float(sum(sca) / 3.0) * unit          # metres per armature unit
        self.unit = unit                                   # metres per world unit
        self.A = Z_UP_TO_Y_UP @ rot                        # armature axes -> meo world axes
        self.origin = np.array(Z_UP_TO_Y_UP @ loc) * unit  # armature origin in meo world, metres
        bones = obj.data.bones
        roots = [b for b in bones if b.parent is None]
        if len(roots) != 1:
            raise ConvertError("armature '%s' has %d root bones (%s); meo needs one root (parent the others to it)"
                               % (obj.name, len(roots), ", ".join(b.name for b in roots[:6])))
        order = _depth_first(roots[0])
        for b in order:
            pb = obj.pose.bones[b.name]
            if not b.use_inherit_rotation:
                raise ConvertError("bone '%s' does not inherit its parent's rotation; meo's joints always do" % b.name)
            if pb.rotation_mode not in ("QUATERNION", "AXIS_ANGLE") and len(pb.rotation_mode) != 3:
                raise ConvertError("bone '%s': rotation mode %s is not supported" % (b.name, pb.rotation_mode))
        self.bones = [b.name for b in order]
        self.modes = {b.name: obj.pose.bones[b.name].rotation_mode for b in order}
        names = list(self.bones)
        parents: List[int] = []
        offsets: List[np.ndarray] = []
        G: List[np.ndarray] = []
        index = {b.name: i for i, b in enumerate(order)}
        A3 = self.A.to_matrix()
        for b in order:
            if b.parent is None:
                parents.append(-1)
                offsets.append(np.array(A3 @ b.head_local) * self.scale + self.origin)
            else:
                parents.append(index[b.parent.name])
                offsets.append(np.array(A3 @ (b.head_local - b.parent.head_local)) * self.scale)
            G.append(xyzw((self.A @ b.matrix_local.to_quaternion()).normalized()))
        self.root_rest = order[0].matrix_local.to_quaternion()
        self.root_head = order[0].head_local.copy()
        taken = set(names)
        for b in order:  # tails of leaf bones: channel-less End Site joints
            end = b.name + "_End"
            if not b.children and end not in taken:
                names.append(end)
                parents.append(index[b.name])
                offsets.append(np.array(A3 @ (b.tail_local - b.head_local)) * self.scale)
                G.append(np.array([0.0, 0.0, 0.0, 1.0]))
                taken.add(end)
        self.names = names
        self.parents = np.array(parents, dtype=np.int32)
        self.offsets = np.array(offsets)
        self.G = np.array(G)
        self.bone_count = len(self.bones)

    def meo_from_keys(self, q: np.ndarray) -> np.ndarray:
        """(F, bones, 4) bone keys -> (F, joints, 4) meo local rotations (End joints identity)."""
        F = q.shape[0]
        out = np.zeros((F, len(self.names), 4))
        out[..., 3] = 1.0
        G = self.G[: self.bone_count]
        out[:, : self.bone_count] = q_mul(q_mul(G, q), q_conj(G))
        return out

    def keys_from_meo(self, r: np.ndarray) -> np.ndarray:
        G = self.G[: self.bone_count]
        return q_mul(q_mul(q_conj(G), r[:, : self.bone_count]), G)

    def root_from_location(self, loc: np.ndarray) -> np.ndarray:
        """(F, 3) root location keys (bone space, armature units) -> meo root positions, metres."""
        R = np.array(self.root_rest.to_matrix())
        A3 = np.array(self.A.to_matrix())
        head = np.array(self.root_head)[None, :] + loc @ R.T
        return head @ A3.T * self.scale + self.origin[None, :]

    def location_from_root(self, p: np.ndarray) -> np.ndarray:
        R = np.array(self.root_rest.to_matrix())
        A3 = np.array(self.A.to_matrix())
        head = (p - self.origin[None, :]) @ A3 / self.scale
        return (head - np.array(self.root_head)[None, :]) @ R


# --- timing ---------------------------------------------------------------------------------------

def scene_fps(scene) -> float:
    return scene.render.fps / (scene.render.fps_base or 1.0)


def sample_frames(action, scene) -> Tuple[np.ndarray, float]:
    """The action's sample frames and the clip's frame rate (see the module's docstring)."""
    keys = []
    for fc in action.fcurves:
        if fc.data_path.startswith("pose.bones[") and len(fc.keyframe_points):
            co = np.empty(2 * len(fc.keyframe_points))
            fc.keyframe_points.foreach_get("co", co)
            keys.append(co[0::2])
    if not keys:
        raise ConvertError("action '%s' has no bone keys" % action.name)
    times = np.unique(np.round(np.concatenate(keys), 4))
    start, end = float(times[0]), float(times[-1])
    if len(times) < 2:
        raise ConvertError("action '%s' has keys on one frame only; meo needs a clip" % action.name)
    step = (end - start) / (len(times) - 1)
    grid = start + step * np.arange(len(times))
    if np.abs(grid - times).max() > max(1e-3, 0.02 * step):
        step = 1.0  # keys off a uniform grid (hand keyed): one sample per scene frame
        grid = np.arange(math.ceil(start - 1e-6), math.floor(end + 1e-6) + 1, dtype=float)
    fps = scene_fps(scene) / step
    if abs(fps - round(fps)) < 0.01:
        fps = float(round(fps))
    return grid, fps


# --- reading an action ----------------------------------------------------------------------------

def _channel(action, obj, bone: str, prop: str, count: int, frames: np.ndarray) -> np.ndarray:
    """(F, count) values of one bone property: its F-curves where keyed, else the pose's value."""
    static = list(getattr(obj.pose.bones[bone], prop))
    out = np.empty((len(frames), count))
    path = _path(bone, prop)
    for i in range(count):
        fc = action.fcurves.find(path, index=i)
        out[:, i] = [fc.evaluate(f) for f in frames] if fc is not None else static[i]
    return out


def bone_keys(action, obj, layout: Layout, frames: np.ndarray) -> np.ndarray:
    """(F, bones, 4) the bones' rotations (x y z w, unit) from the action, any rotation mode."""
    out = np.empty((len(frames), layout.bone_count, 4))
    for j, bone in enumerate(layout.bones):
        mode = layout.modes[bone]
        if mode == "QUATERNION":
            wxyz = _channel(action, obj, bone, "rotation_quaternion", 4, frames)
            n = np.linalg.norm(wxyz, axis=1)
            if (n < 1e-9).any():
                raise ConvertError("bone '%s' has a zero quaternion key" % bone)
            out[:, j] = wxyz[:, [1, 2, 3, 0]] / n[:, None]
        elif mode == "AXIS_ANGLE":
            aa = _channel(action, obj, bone, "rotation_axis_angle", 4, frames)
            for f in range(len(frames)):
                out[f, j] = xyzw(Quaternion(aa[f, 1:], aa[f, 0]).normalized())
        else:
            e = _channel(action, obj, bone, "rotation_euler", 3, frames)
            for f in range(len(frames)):
                out[f, j] = xyzw(Euler(e[f], mode).to_quaternion())
    return out


def check_unsupported_channels(action, obj, layout: Layout, frames: np.ndarray) -> None:
    """meo moves the root and rotates joints: a moved non-root bone or a scaled bone would make
    Blender's pose differ from meo's, so they are refused (naming the bone)."""
    for j, bone in enumerate(layout.bones):
        if j > 0:
            loc = _channel(action, obj, bone, "location", 3, frames)
            if np.abs(loc).max() > 1e-6:
                raise ConvertError("bone '%s' has a location (%.4g units); meo moves only the root bone '%s'"
                                   % (bone, np.abs(loc).max(), layout.bones[0]))
        sc = _channel(action, obj, bone, "scale", 3, frames)
        if np.abs(sc - 1.0).max() > 1e-6:
            raise ConvertError("bone '%s' is scaled (%s); meo's joints have no scale" % (bone, tuple(sc[0])))


class Clip:
    """An action read as meo arrays."""

    def __init__(self, obj, action, scene, layout: Optional[Layout] = None) -> None:
        self.layout = layout or Layout(obj, scene)
        self.frames, self.fps = sample_frames(action, scene)
        check_unsupported_channels(action, obj, self.layout, self.frames)
        self.keys = bone_keys(action, obj, self.layout, self.frames)
        self.location = _channel(action, obj, self.layout.bones[0], "location", 3, self.frames)
        self.rotations = self.layout.meo_from_keys(self.keys)
        self.root = self.layout.root_from_location(self.location)

    @classmethod
    def written(cls, layout: Layout, frames: np.ndarray, fps: float, keys: np.ndarray, location: np.ndarray,
                root: np.ndarray) -> "Clip":
        """The clip of an action writeback.write_action made (no need to read its F-curves back)."""
        self = cls.__new__(cls)
        self.layout, self.frames, self.fps, self.keys, self.location, self.root = layout, frames, fps, keys, location, root
        self.rotations = layout.meo_from_keys(keys)
        return self

    def motion(self, meo):
        return meo.Motion.from_arrays(self.layout.names, self.layout.parents, self.layout.offsets, self.rotations,
                                      self.root, self.fps)
