"""An edited meo motion written back into a copy of the source action (docs/HOSTS.md,
"Blender add-on"; bindings/blender/README.md, "What is kept, what is assumed").

Only what the edit changed is rewritten:

- a bone whose rotation differs from the source's by at most ROTATION_TOL (radians, on every
  sample frame) keeps its F-curves untouched: keys, handles, interpolation, modifiers;
- the root's location is rewritten only when it moved by more than LOCATION_TOL (metres);
- a bone that did change keeps the source's key times, interpolation and handle types when its
  curves are keyed on the clip's sample frames and the curves through the new key values give the
  edit back within CURVE_TOL on every sample frame; only its channels that moved get new values;
- otherwise (a retimed edit, a bone keyed off the grid or not keyed, a curve that would not follow
  the edit) the bone is re-keyed on every sample frame with linear keys.
"""
from typing import List, Tuple

import numpy as np
from mathutils import Euler, Quaternion

from .convert import ROTATION_PATHS, Clip, ConvertError, _path, q_conj, q_mul, scene_fps

ROTATION_TOL = 1e-5   # radians: smaller rotation differences are not a change
LOCATION_TOL = 1e-6   # metres: smaller root moves are not a change
CHANNEL_TOL = 1e-6    # a channel whose new key values are this close to the old ones keeps its keys
CURVE_TOL = 1e-4      # channel units: how closely kept-time curves must give the edit back
LINEAR = 1            # Keyframe.interpolation enum value of 'LINEAR'
PROPS = {"QUATERNION": "rotation_quaternion", "AXIS_ANGLE": "rotation_axis_angle"}  # else rotation_euler


def rotation_angle(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Angles (radians) between unit quaternions a and b (x y z w), any leading shape."""
    d = q_mul(q_conj(a), b)
    return 2.0 * np.arctan2(np.linalg.norm(d[..., :3], axis=-1), np.abs(d[..., 3]))


def _co(fc) -> np.ndarray:
    co = np.empty(2 * len(fc.keyframe_points))
    fc.keyframe_points.foreach_get("co", co)
    return co


def _write_curves(action, bone: str, prop: str, frames: np.ndarray, values: np.ndarray) -> None:
    path = _path(bone, prop)
    for i in range(values.shape[1]):
        fc = action.fcurves.new(path, index=i, action_group=bone)
        fc.keyframe_points.add(len(frames))
        co = np.empty(2 * len(frames))
        co[0::2] = frames
        co[1::2] = values[:, i]
        fc.keyframe_points.foreach_set("co", co)
        fc.keyframe_points.foreach_set("interpolation", [LINEAR] * len(frames))
        fc.update()


def _remove_curves(action, bone: str, props) -> None:
    paths = {_path(bone, p) for p in props}
    for fc in [fc for fc in action.fcurves if fc.data_path in paths]:
        action.fcurves.remove(fc)


def _source_curves(action, bone: str, prop: str, count: int, frames: np.ndarray):
    """The bone's `count` curves of `prop` and, per curve, the sample index of each key; None when
    a channel has no curve or a key lies off the sample frames."""
    out = []
    path = _path(bone, prop)
    for i in range(count):
        fc = action.fcurves.find(path, index=i)
        if fc is None or len(fc.keyframe_points) == 0 or fc.modifiers:
            return None
        t = _co(fc)[0::2]
        idx = np.clip(np.searchsorted(frames, t - 1e-4), 0, len(frames) - 1)
        if np.abs(frames[idx] - t).max() > 1e-4:
            return None
        out.append((fc, idx))
    return out


def _values_near(mode: str, q: np.ndarray, src: np.ndarray) -> Tuple[str, np.ndarray]:
    """(F, 4) x y z w rotations as channel values of `mode`, each frame's the closest to the
    source's values `src` on that frame (same quaternion hemisphere, compatible Euler angles)."""
    if mode == "QUATERNION":
        wxyz = q[:, [3, 0, 1, 2]].copy()
        flip = (wxyz * src).sum(axis=1) < 0
        wxyz[flip] = -wxyz[flip]
        return "rotation_quaternion", wxyz
    if mode == "AXIS_ANGLE":
        out = np.empty((len(q), 4))
        for f in range(len(q)):
            axis, angle = Quaternion((q[f, 3], q[f, 0], q[f, 1], q[f, 2])).to_axis_angle()
            out[f] = [angle, axis.x, axis.y, axis.z]
        return "rotation_axis_angle", out
    out = np.empty((len(q), 3))
    for f in range(len(q)):
        out[f] = Quaternion((q[f, 3], q[f, 0], q[f, 1], q[f, 2])).to_euler(mode, Euler(src[f], mode))[:]
    return "rotation_euler", out


def _rekey_in_place(curves, frames: np.ndarray, values: np.ndarray) -> bool:
    """New values on the source's keys (handles shifted with their key; automatic handles are
    recomputed by Blender). False when the curves would not give `values` back on every frame
    (the caller then re-keys the bone)."""
    for i, (fc, idx) in enumerate(curves):
        co = _co(fc)
        new = values[idx, i]
        delta = new - co[1::2]
        if np.abs(delta).max() <= CHANNEL_TOL:
            continue  # this channel did not move: its keys stay as they were
        co[1::2] = new
        fc.keyframe_points.foreach_set("co", co)
        for side in ("handle_left", "handle_right"):
            h = np.empty(2 * len(fc.keyframe_points))
            fc.keyframe_points.foreach_get(side, h)
            h[1::2] += delta
            fc.keyframe_points.foreach_set(side, h)
        fc.update()
    for i, (fc, _) in enumerate(curves):
        got = np.array([fc.evaluate(f) for f in frames])
        if np.abs(got - values[:, i]).max() > CURVE_TOL:
            return False
    return True


def _rekey(action, bone: str, prop: str, count: int, frames: np.ndarray, values: np.ndarray,
           keep_times: bool, remove_props) -> str:
    """Writes one property's values; returns how ("kept times" or "re-keyed")."""
    if keep_times:
        curves = _source_curves(action, bone, prop, count, frames)
        if curves is not None and _rekey_in_place(curves, frames, values):
            return "kept times"
    _remove_curves(action, bone, remove_props)
    _write_curves(action, bone, prop, frames, values)
    return "re-keyed"


def _source_channels(action, obj_bone_default, bone: str, prop: str, count: int, frames: np.ndarray):
    """(F, count) the source's channel values on the sample frames (the pose's where unkeyed)."""
    out = np.empty((len(frames), count))
    path = _path(bone, prop)
    for i in range(count):
        fc = action.fcurves.find(path, index=i)
        out[:, i] = [fc.evaluate(f) for f in frames] if fc is not None else obj_bone_default[i]
    return out


def write_action(base_action, base: Clip, motion, name: str, scene):
    """A new action `name`: a copy of `base_action` in which only what meo changed is rewritten
    (see the module's docstring), on the base's grid (first key, step scene fps / motion fps).
    Returns (action, changed bone names, the new action's Clip); `action["meo_rewrite"]` records,
    per changed bone, "kept times" or "re-keyed"."""
    layout = base.layout
    rotations = motion.local_rotations()
    root = motion.root_translations()
    if motion.joint_names != layout.names:
        raise ConvertError("meo returned a motion on another skeleton (%d joints for the armature's %d)"
                           % (len(motion.joint_names), len(layout.names)))
    keys = layout.keys_from_meo(rotations)
    frames = base.frames[0] + (scene_fps(scene) / motion.fps) * np.arange(motion.frame_count)
    same_timing = motion.frame_count == len(base.frames) and abs(motion.fps - base.fps) < 1e-9
    if same_timing:
        frames = base.frames
    action = base_action.copy()
    action.name = name
    changed: List[str] = []
    how = {}
    for j, bone in enumerate(layout.bones):
        if same_timing and rotation_angle(keys[:, j], base.keys[:, j]).max() <= ROTATION_TOL:
            keys[:, j] = base.keys[:, j]  # not a change: the base's F-curves stay
            continue
        changed.append(bone)
        mode = layout.modes[bone]
        if same_timing:
            count = 3 if len(mode) == 3 else 4
            prop = PROPS.get(mode, "rotation_euler")
            src = _source_channels(action, _rest_default(mode), bone, prop, count, frames)
            prop, values = _values_near(mode, keys[:, j], src)
        else:
            src0 = base.keys[0, j]
            prop, values = _first_near(mode, keys[:, j], src0)
        how[bone] = _rekey(action, bone, prop, values.shape[1], frames, values, same_timing, ROTATION_PATHS)
    location = layout.location_from_root(root)
    root_bone = layout.bones[0]
    if same_timing and np.abs(root - base.root).max() <= LOCATION_TOL:
        location, root = base.location, base.root
    else:
        r = _rekey(action, root_bone, "location", 3, frames, location, same_timing, ("location",))
        if root_bone not in changed:
            changed.append(root_bone)
        how[root_bone] = r if how.get(root_bone, r) == r else "re-keyed"
    action["meo_rewrite"] = how
    return action, changed, Clip.written(layout, frames, motion.fps, keys, location, root)


def _rest_default(mode: str) -> List[float]:
    """An unkeyed channel's value at rest (the pose's own value is read by convert on reading)."""
    if mode == "QUATERNION":
        return [1.0, 0.0, 0.0, 0.0]
    return [0.0, 0.0, 1.0, 0.0] if mode == "AXIS_ANGLE" else [0.0, 0.0, 0.0]


def _first_near(mode: str, q: np.ndarray, first_xyzw: np.ndarray) -> Tuple[str, np.ndarray]:
    """Values for a retimed bone: continuous, starting on the base's first key's hemisphere."""
    if mode == "QUATERNION":
        wxyz = q[:, [3, 0, 1, 2]].copy()
        ref = first_xyzw[[3, 0, 1, 2]]
        for f in range(len(wxyz)):
            if np.dot(wxyz[f], ref) < 0:
                wxyz[f] = -wxyz[f]
            ref = wxyz[f]
        return "rotation_quaternion", wxyz
    if mode == "AXIS_ANGLE":
        return _values_near(mode, q, None)
    out = np.empty((len(q), 3))
    prev = Quaternion(first_xyzw[[3, 0, 1, 2]]).to_euler(mode)
    for f in range(len(q)):
        e = Quaternion((q[f, 3], q[f, 0], q[f, 1], q[f, 2])).to_euler(mode, prev)
        out[f] = e[:]
        prev = e
    return "rotation_euler", out
