"""meo: iterative motion editing with natural language (Python surface over the C ABI).

    import meo
    with meo.load("clip.bvh") as clip:
        body = clip.retarget()          # canonical 22-joint body
        xyz = body.positions()          # numpy (frames, joints, 3), metres, Y up
        body.save("clip_canonical.bvh")
"""
import ctypes

import numpy as np

from . import _lib
from ._handles import MeoError, MotionHandle
from . import _handles

__all__ = ["Motion", "MeoError", "load", "version"]


def version():
    """Version of the loaded libmeo.so."""
    return _lib.meo_version().decode()


class Motion:
    """An animation clip. Use as a context manager or call close() to free it early."""

    def __init__(self, handle):
        self._h = handle

    def close(self):
        self._h.close()

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()

    @property
    def frame_count(self):
        return _lib.meo_motion_frame_count(self._h.ptr)

    @property
    def fps(self):
        return _lib.meo_motion_fps(self._h.ptr)

    @property
    def duration(self):
        n = self.frame_count
        return (n - 1) / self.fps if n > 1 else 0.0

    @property
    def joint_names(self):
        ptr = self._h.ptr
        return [_lib.meo_motion_joint_name(ptr, i).decode() for i in range(_lib.meo_motion_joint_count(ptr))]

    @property
    def parents(self):
        ptr = self._h.ptr
        return [_lib.meo_motion_joint_parent(ptr, i) for i in range(_lib.meo_motion_joint_count(ptr))]

    @property
    def rig(self):
        """Rig name for a retargeted motion ("daz", ...), "" otherwise."""
        return _lib.meo_motion_rig_name(self._h.ptr).decode()

    def positions(self, start=0, stop=None):
        """World joint positions, metres: numpy array (frames, joints, 3) for frames [start, stop)."""
        stop = self.frame_count if stop is None else stop
        count = stop - start
        joints = _lib.meo_motion_joint_count(self._h.ptr)
        out = np.empty((max(count, 0), joints, 3), dtype=np.float64)
        _handles.check(
            _lib.meo_motion_joint_positions(
                out.ctypes.data_as(ctypes.POINTER(ctypes.c_double)), out.size, self._h.ptr, start, count
            )
        )
        return out

    def retarget(self, rig=None, rig_map=None, ground=True):
        """The motion on the canonical 22-joint body (SMPL topology, T-pose rest)."""
        return Motion(_handles.retarget(self._h, rig=rig, rig_map_path=rig_map, ground=ground))

    def save(self, path):
        """Writes BVH (same units and channel layout as read)."""
        _handles.check(_lib.meo_motion_save(self._h.ptr, str(path).encode()))

    def __repr__(self):
        return f"<meo.Motion {self.frame_count} frames at {self.fps:g} fps, {len(self.joint_names)} joints>"


def load(path, fps=None, unit_scale=None):
    """Loads a BVH file. `fps` overrides a wrong header frame rate; `unit_scale` is metres per unit."""
    return Motion(_handles.load(path, fps_override=fps or 0.0, unit_scale=unit_scale or 0.0))
