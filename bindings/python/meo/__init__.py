"""meo: iterative motion editing with natural language (Python surface over the C ABI).

    import meo
    with meo.load("clip.bvh") as clip:
        body = clip.retarget()          # canonical 22-joint body
        xyz = body.positions()          # numpy (frames, joints, 3), metres, Y up
        body.save("clip_canonical.bvh")

        session = meo.Session(clip)
        edit = session.run('''
    def edit():
        load_motion("motion_0")
        do_translate("right_foot", "up", when_joint("right_foot", "highest"))
        save_motion("motion_1")
    ''')
        edit.report["fidelity"]         # which checks passed
        edit.motion().save("kick_higher.bvh")   # on the clip's own rig
        session.edit("faster")          # plain language, offline
"""
import ctypes

import numpy as np

from . import _lib
from ._handles import MeoError, MotionHandle
from . import _handles
from . import _session

__all__ = ["Edit", "Motion", "MeoError", "Session", "load", "normalize_program", "set_log_callback", "version"]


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


class Edit:
    """The result of Session.run: the new motion's index on the session's stack and its report."""

    def __init__(self, session, index):
        self.session = session
        self.index = index
        self.report = session.report(index)

    @property
    def name(self):
        return f"motion_{self.index}"

    @property
    def passed(self):
        """True when every MEO's Fidelity-Auto check passed."""
        f = self.report["fidelity"]
        return f["passed"] == f["total"]

    def motion(self, on_source_rig=True):
        return self.session.motion(self.index, on_source_rig=on_source_rig)

    def __repr__(self):
        f = self.report["fidelity"]
        return f"<meo.Edit {self.name}: {f['passed']}/{f['total']} checks passed, G-MPJPE {self.report['g_mpjpe']:.3f} m>"


class Session:
    """An editing session on a motion (motion_0). Programs load any earlier motion and save the next
    one; a failed run raises MeoError and leaves the session unchanged. Not thread-safe.

    infiller: "auto" (default: the diffusion model when one loads, else the spline with a logged
    warning), "diffusion" (raises MeoError when the model cannot load) or "spline"; model_dir: the
    model folder (default: $MEO_MODEL_DIR, the installed one, the source tree's models/); steps: DDIM
    steps (0: the default)."""

    def __init__(self, motion, rig=None, rig_map=None, window=0.75, foot_cleanup=True, preserve_extrema=True,
                 infiller=None, model_dir=None, steps=0):
        self._h = _session.SessionHandle(motion._h, rig=rig, rig_map_path=rig_map, window=window,
                                         foot_cleanup=foot_cleanup, preserve_extrema=preserve_extrema,
                                         infiller=infiller, model_dir=model_dir, steps=steps)

    def close(self):
        self._h.close()

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()

    def __len__(self):
        return self._h.count()

    @property
    def next_name(self):
        return f"motion_{len(self)}"

    def _index(self, index):
        return index + len(self) if index < 0 else index

    def run(self, program, instruction=None):
        """Runs an MEO program (Python text or JSON) and returns an Edit."""
        return Edit(self, self._h.run(program, instruction))

    def edit(self, instruction, context=None, llm=None):
        """Edits from plain language: "kick higher", "faster", "no, the other leg", "undo".
        `context` describes the motion ("a person kicks with the right leg"). Offline by default (the
        rule translator); `llm={"base_url": ..., "model": ..., "api_key": ...}` uses an
        OpenAI-compatible endpoint (missing keys come from MEO_LLM_* variables). Raises MeoError,
        with one sentence naming what was not understood, and leaves the session unchanged."""
        return Edit(self, self._h.edit(instruction, context, llm))

    def motion(self, index=-1, on_source_rig=True):
        """Motion `index` (default the latest), on the source's own rig unless on_source_rig=False."""
        return Motion(self._h.motion(self._index(index), on_source_rig))

    def report(self, index=-1):
        """The edit report (a dict) of motion `index` >= 1."""
        return self._h.report(self._index(index))

    def program(self, index=-1):
        """The program (canonical Python) that made motion `index` >= 1."""
        return self._h.program(self._index(index))

    def set_playhead(self, frame):
        """The frame get_current_frame() returns."""
        self._h.set_playhead(frame)

    def query(self, joint, moment, is_verb=False, index=0):
        """The frame where `joint` reaches `moment` in motion `index`, as programs resolve it."""
        return self._h.query(self._index(index), joint, moment, is_verb)

    def contacts(self, foot, index=0):
        """Ground-contact runs of "left_foot" or "right_foot" as (first, last) frame pairs."""
        return self._h.contacts(self._index(index), foot)


def set_log_callback(fn):
    """fn(level, message) receives progress (LLM tries, retries) and warnings; None turns it off."""
    _session.set_log_callback(fn)


def normalize_program(text, as_json=False):
    """Parses and validates a program; returns it as canonical Python, or JSON with as_json=True."""
    return _session.normalize_program(text, as_json)
