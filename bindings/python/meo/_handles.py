"""Layer 2: owning handles. A handle frees its C object on close() or when the `with` block ends.

Array plumbing for meo_motion.h's in-memory functions lives here too: numpy arrays in and out, every
buffer passed with its length so the library checks it (include/meo/meo_motion.h, "In-memory motions").
"""
import ctypes
import json
from typing import Any, Callable, Optional, Sequence, Union

import numpy as np

from . import _arrays, _lib
from ._errors import InvalidArgumentError, MeoError, error_for

__all__ = ["MeoError", "check", "Handle", "MotionHandle", "ModelHandle", "TranslatorHandle"]

_double_p = ctypes.POINTER(ctypes.c_double)
_int32_p = ctypes.POINTER(ctypes.c_int32)


def check(status: int) -> None:
    """Raises the MeoError subclass of `status` with the library's message; nothing for MEO_OK."""
    if status != _lib.MEO_OK:
        message = _lib.meo_last_error_message().decode("utf-8", "replace")
        name = _lib.meo_status_name(status).decode()
        raise error_for(status, f"{name}: {message}")


def take_string(ptr: ctypes.c_void_p, size: Optional[int] = None) -> bytes:
    """Copies a string or buffer meo allocated and releases it with meo_string_free."""
    try:
        if not ptr.value:
            return b""
        return ctypes.string_at(ptr.value, size) if size is not None else ctypes.string_at(ptr.value)
    finally:
        _lib.meo_string_free(ptr)


class Handle:
    """Owns one C object released by `free`."""

    _what = "object"

    def __init__(self, ptr: ctypes.c_void_p, free: Callable[[Any], None]) -> None:
        self._ptr: Optional[ctypes.c_void_p] = ptr
        self._free = free

    @property
    def ptr(self) -> ctypes.c_void_p:
        if self._ptr is None:
            raise ValueError(f"the {self._what} is closed")
        return self._ptr

    def close(self) -> None:
        if self._ptr is not None:
            self._free(self._ptr)
            self._ptr = None

    def __enter__(self) -> "Handle":
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()

    def __del__(self) -> None:
        try:
            self.close()
        except Exception:
            pass


class MotionHandle(Handle):
    """Owns one meo_motion*."""

    _what = "motion"

    def __init__(self, ptr: ctypes.c_void_p) -> None:
        super().__init__(ptr, _lib.meo_motion_free)


class ModelHandle(Handle):
    """Owns one reference to a meo_model* (sessions keep their own)."""

    _what = "model"

    def __init__(self, ptr: ctypes.c_void_p) -> None:
        super().__init__(ptr, _lib.meo_model_free)


class TranslatorHandle(Handle):
    """Owns one reference to a meo_translator* (sessions keep their own)."""

    _what = "translator"

    def __init__(self, ptr: ctypes.c_void_p) -> None:
        super().__init__(ptr, _lib.meo_translator_free)


def _selector(value: Union[None, int, str], what: str) -> Optional[bytes]:
    """An animation or skin by name or zero-based index, as the C ABI takes it (text)."""
    if value is None:
        return None
    if isinstance(value, bool) or not isinstance(value, (int, str)):
        raise TypeError(f"{what} must be a name (str) or a zero-based index (int), not {type(value).__name__}")
    if isinstance(value, int):
        if value < 0:
            raise ValueError(f"{what} index must be zero or more, not {value}")
        value = str(value)
    if "\0" in value:
        raise ValueError(f"{what} must not contain a NUL character")
    return value.encode()


def _load_options(fps_override: float, unit_scale: float, animation: Union[None, int, str] = None,
                  skin: Union[None, int, str] = None, sample_fps: float = 0.0) -> _lib.meo_motion_load_options:
    opts = _lib.meo_motion_load_options()
    check(_lib.meo_motion_load_options_init(ctypes.byref(opts), _lib.MEO_MOTION_LOAD_OPTIONS_VERSION))
    opts.fps_override = fps_override
    opts.unit_scale = unit_scale
    # ctypes keeps the bytes objects alive as long as the struct.
    opts.animation = _selector(animation, "animation")
    opts.skin = _selector(skin, "skin")
    opts.sample_fps = sample_fps
    return opts


def load(path: Any, fps_override: float = 0.0, unit_scale: float = 0.0, animation: Union[None, int, str] = None,
         skin: Union[None, int, str] = None, sample_fps: float = 0.0) -> MotionHandle:
    opts = _load_options(fps_override, unit_scale, animation, skin, sample_fps)
    out = _lib.motion_p()
    check(_lib.meo_motion_load(ctypes.byref(out), str(path).encode(), ctypes.byref(opts)))
    return MotionHandle(out)


def load_memory(data: bytes, name: Optional[str], fps_override: float = 0.0, unit_scale: float = 0.0,
                animation: Union[None, int, str] = None, skin: Union[None, int, str] = None,
                sample_fps: float = 0.0) -> MotionHandle:
    buf = bytes(data)
    opts = _load_options(fps_override, unit_scale, animation, skin, sample_fps)
    out = _lib.motion_p()
    check(_lib.meo_motion_load_memory(ctypes.byref(out), buf, len(buf), name.encode() if name else None,
                                      ctypes.byref(opts)))
    return MotionHandle(out)


def save_memory(handle: MotionHandle) -> bytes:
    out = _lib.string_p()
    size = ctypes.c_size_t(0)
    check(_lib.meo_motion_save_memory(ctypes.byref(out), ctypes.byref(size), handle.ptr))
    return take_string(out, size.value)


def retarget(handle: MotionHandle, rig: Optional[str] = None, rig_map_path: Any = None, ground: bool = True) -> MotionHandle:
    opts = _lib.meo_retarget_options()
    check(_lib.meo_retarget_options_init(ctypes.byref(opts), _lib.MEO_RETARGET_OPTIONS_VERSION))
    opts.rig = rig.encode() if rig else None
    opts.rig_map_path = str(rig_map_path).encode() if rig_map_path else None
    opts.ground = 1 if ground else 0
    out = _lib.motion_p()
    check(_lib.meo_motion_retarget(ctypes.byref(out), handle.ptr, ctypes.byref(opts)))
    return MotionHandle(out)


def inbetween(handle: MotionHandle, from_s: float, to_s: float, keys: Any = (), infiller: str = "auto",
              model: Any = None, model_dir: Any = None, steps: int = 0, rig: Optional[str] = None,
              rig_map_path: Any = None) -> MotionHandle:
    opts = _lib.meo_inbetween_options()
    check(_lib.meo_inbetween_options_init(ctypes.byref(opts), _lib.MEO_INBETWEEN_OPTIONS_VERSION))
    key_list = [float(k) for k in keys]
    key_array = (ctypes.c_double * max(1, len(key_list)))(*key_list)
    opts.from_seconds = float(from_s)
    opts.to_seconds = float(to_s)
    opts.keys = ctypes.cast(key_array, ctypes.POINTER(ctypes.c_double)) if key_list else None
    opts.key_count = len(key_list)
    opts.infiller = infiller.encode() if infiller else None
    opts.model = model.ptr if model is not None else None
    opts.model_dir = str(model_dir).encode() if model_dir else None
    opts.diffusion_steps = int(steps)
    opts.rig = rig.encode() if rig else None
    opts.rig_map_path = str(rig_map_path).encode() if rig_map_path else None
    out = _lib.motion_p()
    check(_lib.meo_motion_inbetween(ctypes.byref(out), handle.ptr, ctypes.byref(opts)))
    return MotionHandle(out)


def _doubles(value: Any, what: str) -> np.ndarray:
    """A C-contiguous float64 copy-or-view of `value` (the library checks lengths and values)."""
    try:
        return np.ascontiguousarray(value, dtype=np.float64)
    except (TypeError, ValueError) as e:
        raise error_for(_lib.MEO_ERROR_INVALID_ARGUMENT, f"MEO_ERROR_INVALID_ARGUMENT: {what}: {e}") from None


def create(names: Sequence[str], parents: Any, rest_offsets: Any, local_rotations: Any, root_translations: Any,
           fps: float, unit_scale: float, rest_rotations: Any) -> MotionHandle:
    """meo_motion_create from array-likes; shapes are checked by the library (lengths in elements)."""
    encoded = _arrays.joint_names(names)
    count = len(encoded)
    names_c = (ctypes.c_char_p * max(count, 1))(*encoded)
    parents_a = _arrays.joint_parents(parents)
    offsets = _doubles(rest_offsets, "rest_offsets")
    rotations = _doubles(local_rotations, "local_rotations")
    translations = _doubles(root_translations, "root_translations")
    rest = None if rest_rotations is None else _doubles(rest_rotations, "rest_rotations")
    if parents_a.size != count:
        raise error_for(_lib.MEO_ERROR_INVALID_ARGUMENT,
                        f"MEO_ERROR_INVALID_ARGUMENT: parents: {parents_a.size} values for {count} names")
    if offsets.size != 3 * count:
        raise error_for(_lib.MEO_ERROR_INVALID_ARGUMENT,
                        f"MEO_ERROR_INVALID_ARGUMENT: rest_offsets: {offsets.size} values, {count} joints need "
                        f"{3 * count} (shape ({count}, 3))")
    if rest is not None and rest.size != 4 * count:
        raise error_for(_lib.MEO_ERROR_INVALID_ARGUMENT,
                        f"MEO_ERROR_INVALID_ARGUMENT: rest_rotations: {rest.size} values, {count} joints need "
                        f"{4 * count} (shape ({count}, 4), x y z w)")
    # The frame count comes from the rotations' shape (F, J, 4); a flat array counts whole frames and
    # the library rejects a length that is not frames * joints * 4.
    if rotations.ndim == 3:
        frames = rotations.shape[0]
    else:
        frames = rotations.size // (4 * count) if count else 0
    desc = _lib.meo_skeleton_desc()
    desc.version = _lib.MEO_SKELETON_DESC_VERSION
    desc.joint_count = count
    desc.names = names_c
    desc.parents = parents_a.ctypes.data_as(_int32_p)
    desc.rest_offsets = offsets.ctypes.data_as(_double_p)
    desc.rest_rotations = rest.ctypes.data_as(_double_p) if rest is not None else None
    desc.unit_scale = float(unit_scale)
    out = _lib.motion_p()
    check(_lib.meo_motion_create(ctypes.byref(out), ctypes.byref(desc), float(fps), int(frames),
                                 rotations.ctypes.data_as(_double_p), rotations.size,
                                 translations.ctypes.data_as(_double_p), translations.size))
    return MotionHandle(out)


def parents(handle: MotionHandle) -> np.ndarray:
    joints = _lib.meo_motion_joint_count(handle.ptr)
    out = np.empty(joints, dtype=np.int32)
    check(_lib.meo_motion_parents(out.ctypes.data_as(_int32_p), out.size, handle.ptr))
    return out


def rest_offsets(handle: MotionHandle) -> np.ndarray:
    joints = _lib.meo_motion_joint_count(handle.ptr)
    out = np.empty((joints, 3), dtype=np.float64)
    check(_lib.meo_motion_rest_offsets(out.ctypes.data_as(_double_p), out.size, handle.ptr))
    return out


def local_rotations(handle: MotionHandle, first: int, count: int, rest_rotations: Any) -> np.ndarray:
    joints = _lib.meo_motion_joint_count(handle.ptr)
    rest = None if rest_rotations is None else _doubles(rest_rotations, "rest_rotations")
    if rest is not None and rest.size != 4 * joints:
        raise error_for(_lib.MEO_ERROR_INVALID_ARGUMENT,
                        f"MEO_ERROR_INVALID_ARGUMENT: rest_rotations: {rest.size} values, the motion's {joints} "
                        f"joints need {4 * joints}")
    out = np.empty((max(count, 0), joints, 4), dtype=np.float64)
    check(_lib.meo_motion_local_rotations(out.ctypes.data_as(_double_p), out.size, handle.ptr, first, count,
                                          rest.ctypes.data_as(_double_p) if rest is not None else None))
    return out


def root_translations(handle: MotionHandle, first: int, count: int) -> np.ndarray:
    out = np.empty((max(count, 0), 3), dtype=np.float64)
    check(_lib.meo_motion_root_translations(out.ctypes.data_as(_double_p), out.size, handle.ptr, first, count))
    return out


def model_load(directory: Any) -> ModelHandle:
    out = _lib.model_p()
    check(_lib.meo_model_load(ctypes.byref(out), str(directory).encode() if directory else None))
    return ModelHandle(out)


def model_load_memory(root_weights: bytes, root_json: str, body_weights: bytes, body_json: str) -> ModelHandle:
    rw, bw = bytes(root_weights), bytes(body_weights)
    out = _lib.model_p()
    check(_lib.meo_model_load_memory(ctypes.byref(out), rw, len(rw), root_json.encode(), bw, len(bw),
                                     body_json.encode()))
    return ModelHandle(out)


def model_info(handle: ModelHandle) -> Any:
    out = _lib.string_p()
    check(_lib.meo_model_info_json(ctypes.byref(out), handle.ptr))
    return json.loads(take_string(out).decode("utf-8", "replace"))


def set_llm_numbers(opts: Any, temperature: Optional[float], timeout: Optional[float], deadline: Optional[float],
                    tries: Optional[int], max_tokens: Optional[int], seed: Optional[int]) -> None:
    """The llm_* numbers of a meo_translator_options (version 2) or meo_edit_options (version 3) that
    are given; None keeps the field's default (the environment's MEO_LLM_* value, else meo's)."""
    if temperature is not None:
        opts.llm_temperature = float(temperature)  # 0 is sent as 0
    if timeout is not None:
        opts.llm_timeout_seconds = float(timeout)
    if deadline is not None:
        opts.llm_deadline_seconds = float(deadline)
    if tries is not None:
        opts.llm_max_tries = int(tries)
    if max_tokens is not None:
        opts.llm_max_tokens = int(max_tokens)
    if seed is not None:
        seed = int(seed)
        if not 0 <= seed < 2**63:
            raise InvalidArgumentError(f"llm seed must be between 0 and 2**63 - 1, got {seed}")
        opts.llm_seed = seed


def translator_create(kind: str, base_url: Optional[str] = None, model: Optional[str] = None,
                      api_key: Optional[str] = None, temperature: Optional[float] = None,
                      timeout: Optional[float] = None, deadline: Optional[float] = None,
                      tries: Optional[int] = None, max_tokens: Optional[int] = None, seed: Optional[int] = None,
                      structured: Optional[str] = None) -> TranslatorHandle:
    opts = _lib.meo_translator_options()
    check(_lib.meo_translator_options_init(ctypes.byref(opts), _lib.MEO_TRANSLATOR_OPTIONS_VERSION))
    keep = [kind.encode()]  # the encoded strings must outlive the call (meo copies them)
    opts.kind = keep[0]
    for value, field in ((base_url, "llm_base_url"), (model, "llm_model"), (api_key, "llm_api_key"),
                         (structured, "llm_structured")):
        if value:
            keep.append(str(value).encode())
            setattr(opts, field, keep[-1])
    set_llm_numbers(opts, temperature, timeout, deadline, tries, max_tokens, seed)
    out = _lib.translator_p()
    check(_lib.meo_translator_create(ctypes.byref(out), ctypes.byref(opts)))
    return TranslatorHandle(out)
