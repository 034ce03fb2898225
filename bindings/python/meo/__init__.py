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

In memory (no files): meo.Motion.from_arrays(names, parents, rest_offsets, local_rotations,
root_translations, fps) and motion.local_rotations() / root_translations() / to_bvh_bytes();
meo.Motion.from_bvh_bytes(data). Many clips at once, on any concurrent.futures-like executor or a
dask cluster: meo.batch.apply(clips, instruction="faster", client=...). See bindings/python/README.md.
"""
import ctypes
import os
import json
from typing import Any, Callable, Dict, List, Optional, Sequence, Union

import numpy as np

from . import _lib
from ._errors import (CancelledError, InternalError, InvalidArgumentError, IoError, MeoError, OutOfRangeError,
                      ParseError, QuestionError, RigError, UnsupportedError)
from ._handles import MotionHandle
from ._version import __version__
from . import _handles
from . import _session

__all__ = ["CancelledError", "Edit", "InternalError", "InvalidArgumentError", "IoError", "MeoError", "Model",
           "Motion", "OutOfRangeError", "ParseError", "QuestionError", "RigError", "Session", "Translator", "UnsupportedError",
           "batch", "load", "normalize_program", "set_log_callback", "version"]

PathLike = Union[str, "os.PathLike[str]"]


def version() -> str:
    """Version of the loaded libmeo.so (checked against the binding's at import)."""
    return _lib.meo_version().decode()


def library_path() -> str:
    """Path of the loaded libmeo.so (bundled, $MEO_LIBRARY, a source build tree or the system's)."""
    return _lib.LIBRARY_PATH


class Motion:
    """An animation clip (immutable). Use as a context manager or call close() to free it early.

    Lengths read back are metres (multiply by 1 / unit_scale for the source's units); rotations are
    unit quaternions in (x, y, z, w) order, local to the parent joint (include/meo/meo_motion.h)."""

    def __init__(self, handle: MotionHandle) -> None:
        self._h = handle

    @classmethod
    def from_arrays(cls, names: Sequence[str], parents: Any, rest_offsets: Any, local_rotations: Any,
                    root_translations: Any, fps: float, unit_scale: float = 1.0,
                    rest_rotations: Any = None) -> "Motion":
        """A motion from a host's skeleton and clip: `names` (J), `parents` (J, -1 for the root, a
        parent before its children), `rest_offsets` (J, 3) from the parent, `local_rotations`
        (F, J, 4) unit quaternions x y z w, `root_translations` (F, 3), in units of `unit_scale`
        metres; optional `rest_rotations` (J, 4) for a bind pose with rotated joints (read back with
        local_rotations(rest_rotations=...)). Every array is copied. Bad input raises
        InvalidArgumentError naming the argument (and the frame/joint for values)."""
        return cls(_handles.create(names, parents, rest_offsets, local_rotations, root_translations, fps,
                                   unit_scale, rest_rotations))

    @classmethod
    def from_bvh_bytes(cls, data: bytes, name: Optional[str] = None, fps: Optional[float] = None,
                       unit_scale: Optional[float] = None) -> "Motion":
        """Parses BVH text from memory; `name` stands for the file name in error messages. (Bytes
        that start with the GLB magic "glTF" read as GLB, as in from_bytes.)"""
        return cls(_handles.load_memory(data, name, fps_override=fps or 0.0, unit_scale=unit_scale or 0.0))

    @classmethod
    def from_bytes(cls, data: bytes, name: Optional[str] = None, fps: Optional[float] = None,
                   unit_scale: Optional[float] = None, animation: Union[None, int, str] = None,
                   skin: Union[None, int, str] = None, sample_fps: Optional[float] = None) -> "Motion":
        """A motion from a file's bytes in memory (an engine's asset buffer): GLB when they start
        with the magic "glTF", glTF JSON when `name` ends in ".gltf" (buffers embedded as data:
        URIs; an external buffer raises ParseError naming it), otherwise BVH text. `name` stands for
        the file name in error messages. The options are those of meo.load() (which apply to which
        format is listed there)."""
        return cls(_handles.load_memory(data, name, fps_override=fps or 0.0, unit_scale=unit_scale or 0.0,
                                        animation=animation, skin=skin, sample_fps=sample_fps or 0.0))

    def to_bvh_bytes(self) -> bytes:
        """The motion as BVH text (what save() would write)."""
        return _handles.save_memory(self._h)

    def close(self) -> None:
        self._h.close()

    def __enter__(self) -> "Motion":
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()

    @property
    def frame_count(self) -> int:
        return _lib.meo_motion_frame_count(self._h.ptr)

    @property
    def fps(self) -> float:
        return _lib.meo_motion_fps(self._h.ptr)

    @property
    def duration(self) -> float:
        n = self.frame_count
        return (n - 1) / self.fps if n > 1 else 0.0

    @property
    def joint_names(self) -> List[str]:
        ptr = self._h.ptr
        return [_lib.meo_motion_joint_name(ptr, i).decode() for i in range(_lib.meo_motion_joint_count(ptr))]

    @property
    def names(self) -> List[str]:
        """Joint names (End Sites as "<parent>_End"); the same as joint_names."""
        return self.joint_names

    @property
    def parents(self) -> List[int]:
        ptr = self._h.ptr
        return [_lib.meo_motion_joint_parent(ptr, i) for i in range(_lib.meo_motion_joint_count(ptr))]

    @property
    def rest_offsets(self) -> np.ndarray:
        """(J, 3) offsets from the parent, metres."""
        return _handles.rest_offsets(self._h)

    @property
    def unit_scale(self) -> float:
        """Metres per unit of the source (the BVH file's or from_arrays')."""
        return _lib.meo_motion_unit_scale(self._h.ptr)

    @property
    def rig(self) -> str:
        """Rig name for a retargeted motion ("daz", ...), "" otherwise."""
        return _lib.meo_motion_rig_name(self._h.ptr).decode()

    def _range(self, start: int, stop: Optional[int]) -> "tuple[int, int]":
        stop = self.frame_count if stop is None else stop
        return start, stop - start

    def positions(self, start: int = 0, stop: Optional[int] = None) -> np.ndarray:
        """World joint positions, metres: numpy array (frames, joints, 3) for frames [start, stop)."""
        first, count = self._range(start, stop)
        joints = _lib.meo_motion_joint_count(self._h.ptr)
        out = np.empty((max(count, 0), joints, 3), dtype=np.float64)
        _handles.check(
            _lib.meo_motion_joint_positions(
                out.ctypes.data_as(ctypes.POINTER(ctypes.c_double)), out.size, self._h.ptr, first, count
            )
        )
        return out

    def local_rotations(self, rest_rotations: Any = None, start: int = 0, stop: Optional[int] = None) -> np.ndarray:
        """(frames, joints, 4) local rotations x y z w for frames [start, stop). With the
        `rest_rotations` given to from_arrays, the host's own values (rest^-1 * meo's rotation)."""
        first, count = self._range(start, stop)
        return _handles.local_rotations(self._h, first, count, rest_rotations)

    def root_translations(self, start: int = 0, stop: Optional[int] = None) -> np.ndarray:
        """(frames, 3) root positions, metres, for frames [start, stop)."""
        first, count = self._range(start, stop)
        return _handles.root_translations(self._h, first, count)

    def retarget(self, rig: Optional[str] = None, rig_map: Optional[PathLike] = None, ground: bool = True) -> "Motion":
        """The motion on the canonical 22-joint body (SMPL topology, T-pose rest)."""
        return Motion(_handles.retarget(self._h, rig=rig, rig_map_path=rig_map, ground=ground))

    def inbetween(self, from_s: float, to_s: float, keys: Sequence[float] = (), infiller: str = "auto",
                  model: Optional["Model"] = None, model_dir: Optional[PathLike] = None, steps: int = 0,
                  rig: Optional[str] = None, rig_map: Optional[PathLike] = None) -> "Motion":
        """A new motion with the frames strictly between `from_s` and `to_s` (seconds) regenerated;
        frames outside the gap and at each key (seconds, inside the gap) are kept exactly. `infiller`:
        "auto" (the spline, docs/C_API.md "In-betweening"), "diffusion" or "spline". Raises
        InvalidArgumentError for from_s >= to_s, a time outside the clip or a key outside the gap."""
        return Motion(_handles.inbetween(self._h, from_s, to_s, keys, infiller,
                                         model._h if model is not None else None, model_dir, steps, rig, rig_map))

    def save(self, path: PathLike) -> None:
        """Writes the format the extension names: .bvh (same units and channel layout as read),
        .gltf or .glb (glTF 2.0, metres, Y up)."""
        _handles.check(_lib.meo_motion_save(self._h.ptr, str(path).encode()))

    def __repr__(self) -> str:
        return f"<meo.Motion {self.frame_count} frames at {self.fps:g} fps, {len(self.joint_names)} joints>"


class Model:
    """A loaded diffusion infill model, shared read-only by any number of sessions (each keeps its own
    reference, so closing this handle early is fine)."""

    def __init__(self, handle: _handles.ModelHandle) -> None:
        self._h = handle

    @classmethod
    def load(cls, dir: Optional[PathLike] = None) -> "Model":
        """From a folder (root.pt/.json, body.pt/.json). None: $MEO_MODEL_DIR, else the model shipped
        with the library (share/meo/models beside its lib/; in the pip package, meo/share/meo/models)."""
        return cls(_handles.model_load(dir))

    @classmethod
    def from_bytes(cls, root_weights: bytes, root_json: str, body_weights: bytes, body_json: str) -> "Model":
        """From memory: the two weight files' bytes and their JSON sidecars' text."""
        return cls(_handles.model_load_memory(root_weights, root_json, body_weights, body_json))

    @property
    def info(self) -> Dict[str, Any]:
        """The model's description (folder, fps, frames, training steps, feature width)."""
        return _handles.model_info(self._h)

    def close(self) -> None:
        self._h.close()

    def __enter__(self) -> "Model":
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()


class Translator:
    """A plain-language translator configuration: Translator.rules() (offline) or Translator.llm(...)
    (an OpenAI-compatible endpoint). Immutable; share it between sessions."""

    def __init__(self, handle: _handles.TranslatorHandle) -> None:
        self._h = handle

    @classmethod
    def rules(cls) -> "Translator":
        return cls(_handles.translator_create("rules"))

    @classmethod
    def llm(cls, base_url: Optional[str] = None, model: Optional[str] = None, api_key: Optional[str] = None,
            temperature: Optional[float] = None, timeout: Optional[float] = None,
            deadline: Optional[float] = None, tries: Optional[int] = None, max_tokens: Optional[int] = None,
            seed: Optional[int] = None, structured: Optional[str] = None) -> "Translator":
        """Unset values come from MEO_LLM_BASE_URL, MEO_LLM_MODEL, MEO_LLM_API_KEY (or OPENAI_API_KEY)
        and the other MEO_LLM_* variables now, else the defaults (temperature 0.2, 60 s per request,
        180 s in all, 3 tries, no max_tokens or seed sent, structured "schema"). temperature=0 is sent
        as 0; structured is "schema" (response_format), "grammar" (a GBNF grammar, llama.cpp's
        server) or "none"."""
        return cls(_handles.translator_create("llm", base_url, model, api_key, temperature, timeout, deadline,
                                              tries, max_tokens, seed, structured))

    def close(self) -> None:
        self._h.close()

    def __enter__(self) -> "Translator":
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()


def load(path: PathLike, fps: Optional[float] = None, unit_scale: Optional[float] = None,
         animation: Union[None, int, str] = None, skin: Union[None, int, str] = None,
         sample_fps: Optional[float] = None) -> Motion:
    """Loads a motion file; the format follows the extension (.bvh, .gltf, .glb, .fbx).

    fps: BVH only: overrides a wrong header frame rate.
    unit_scale: metres per file unit; BVH (None detects it) and FBX (None: the file's unit); glTF is
        metres (only None or 1 are accepted).
    animation: glTF/FBX: which animation, by name or zero-based index (None: the first). A name or
        index the file lacks raises InvalidArgumentError listing the file's animations.
    skin: glTF only: which skin's joints form the skeleton, by name or index (None: the first).
    sample_fps: glTF/FBX: the frame rate keys are resampled to (None: detected from the file).

    An option given for a format it does not apply to (animation for a BVH, fps for a glTF) raises
    InvalidArgumentError rather than being ignored (include/meo/meo_motion.h)."""
    return Motion(_handles.load(path, fps_override=fps or 0.0, unit_scale=unit_scale or 0.0, animation=animation,
                                skin=skin, sample_fps=sample_fps or 0.0))


class Edit:
    """The result of Session.run / Session.edit: the new motion's index on the session's stack and its
    report (a dict: "infiller" names the infill that ran, "fidelity" the checks)."""

    def __init__(self, session: "Session", index: int) -> None:
        self.session = session
        self.index = index
        self.report: Dict[str, Any] = session.report(index)

    @property
    def name(self) -> str:
        return f"motion_{self.index}"

    @property
    def passed(self) -> bool:
        """True when every MEO's Fidelity-Auto check passed."""
        f = self.report["fidelity"]
        return bool(f["passed"] == f["total"])

    def motion(self, on_source_rig: bool = True) -> Motion:
        return self.session.motion(self.index, on_source_rig=on_source_rig)

    def __repr__(self) -> str:
        f = self.report["fidelity"]
        return f"<meo.Edit {self.name}: {f['passed']}/{f['total']} checks passed, G-MPJPE {self.report['g_mpjpe']:.3f} m>"


class Session:
    """An editing session on a motion (motion_0; meo copies it). Programs load any earlier motion and
    save the next one; a failed run raises MeoError and leaves the session unchanged. Not thread-safe
    (different sessions may run on different threads).

    infiller: "auto" (default: the spline, which the learned infill does not beat on gaps with the
    truth known, docs/BENCHMARKS.md "In-betweening"; the report's "infiller" says which ran), "diffusion" (raises MeoError when the
    model cannot load) or "spline"; model: a Model shared with other sessions (else model_dir: the
    model folder, default $MEO_MODEL_DIR, then the model shipped with the library); steps: DDIM steps
    (0: the default); translator: the default Translator of edit() (else the offline rules)."""

    def __init__(self, motion: Motion, rig: Optional[str] = None, rig_map: Optional[PathLike] = None,
                 window: float = 0.75, foot_cleanup: bool = True, preserve_extrema: bool = True,
                 infiller: Optional[str] = None, model_dir: Optional[PathLike] = None, steps: int = 0,
                 model: Optional[Model] = None, translator: Optional[Translator] = None) -> None:
        self._h = _session.SessionHandle(motion._h, rig=rig, rig_map_path=rig_map, window=window,
                                         foot_cleanup=foot_cleanup, preserve_extrema=preserve_extrema,
                                         infiller=infiller, model_dir=model_dir, steps=steps,
                                         model=model._h if model is not None else None,
                                         translator=translator._h if translator is not None else None)

    def close(self) -> None:
        self._h.close()

    def __enter__(self) -> "Session":
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()

    def __len__(self) -> int:
        return self._h.count()

    @property
    def next_name(self) -> str:
        return f"motion_{len(self)}"

    def _index(self, index: int) -> int:
        return index + len(self) if index < 0 else index

    def run(self, program: str, instruction: Optional[str] = None) -> Edit:
        """Runs an MEO program (Python text or JSON) and returns an Edit."""
        return Edit(self, self._h.run(program, instruction))

    def edit(self, instruction: str, context: Optional[str] = None, llm: Optional[Dict[str, Any]] = None,
             translator: Optional[Translator] = None, cancel: Optional[Callable[[], Any]] = None,
             start: Optional[int] = None) -> Edit:
        """Edits from plain language: "kick higher", "faster", "no, the other leg", "undo".
        `context` describes the motion ("a person kicks with the right leg"). Offline by default (the
        rule translator, or the session's translator); `translator` (a Translator) or
        `llm={"base_url": ..., "model": ..., "api_key": ...}` use an OpenAI-compatible endpoint
        (missing keys come from MEO_LLM_* variables). `cancel`: a callable polled while an LLM request
        runs (e.g. threading.Event().is_set); when it returns true the request stops and
        CancelledError is raised. A question from the model back to the user raises QuestionError
        (its `question`); anything else that fails raises a MeoError subclass, with one sentence
        naming what was not understood. Either way the session is unchanged. `start`: the motion
        the edit starts from (default the latest; negative counts from the end). An earlier motion
        branches: the instruction is read on that motion and its history, the result is the next
        motion, and every motion after it is kept."""
        return Edit(self, self._h.edit(instruction, context, llm,
                                       translator=translator._h if translator is not None else None,
                                       cancel=cancel, start=-1 if start is None else self._index(start)))

    def motion(self, index: int = -1, on_source_rig: bool = True) -> Motion:
        """Motion `index` (default the latest), on the source's own rig unless on_source_rig=False."""
        return Motion(self._h.motion(self._index(index), on_source_rig))

    def report(self, index: int = -1) -> Dict[str, Any]:
        """The edit report (a dict) of motion `index` >= 1."""
        return self._h.report(self._index(index))

    def program(self, index: int = -1) -> str:
        """The program (canonical Python) that made motion `index` >= 1."""
        return self._h.program(self._index(index))

    def set_playhead(self, frame: int) -> None:
        """The frame get_current_frame() returns."""
        self._h.set_playhead(frame)

    def query(self, joint: str, moment: str, is_verb: bool = False, index: int = 0) -> int:
        """The frame where `joint` reaches `moment` in motion `index`, as programs resolve it."""
        return self._h.query(self._index(index), joint, moment, is_verb)

    def contacts(self, foot: str, index: int = 0) -> List["tuple[int, int]"]:
        """Ground-contact runs of "left_foot" or "right_foot" as (first, last) frame pairs."""
        return self._h.contacts(self._index(index), foot)

    def source_times(self, index: int = -1) -> np.ndarray:
        """Per frame of motion `index`, the time in motion 0 (seconds) it shows: a retimed edit maps
        its frames back to the source's clock, through every edit it was made from."""
        return np.asarray(self._h.source_times(self._index(index)), dtype=np.float64)


def set_log_callback(fn: Optional[Callable[[int, str], None]]) -> None:
    """fn(level, message) receives progress (LLM tries, retries) and warnings; None turns it off."""
    _session.set_log_callback(fn)


def normalize_program(text: str, as_json: bool = False) -> str:
    """Parses and validates a program; returns it as canonical Python, or JSON with as_json=True."""
    return _session.normalize_program(text, as_json)


from . import batch  # noqa: E402  (uses the classes above)
