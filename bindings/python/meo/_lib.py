"""Layer 1: a 1:1 ctypes mirror of include/meo/meo*.h. No behaviour beyond loading the library.

Which libmeo.so is loaded (the first that exists):
  1. $MEO_LIBRARY, a path to libmeo.so (an override, e.g. a development build);
  2. the copy bundled in this package, meo/lib/libmeo.so (what `pip install bindings/python` puts
     there, with the modules libmeo_*.so beside it and the model in meo/share/meo/models, so the
     library finds its model from its own location as in an install prefix);
  3. a build tree of the source checkout this file lives in (build*/lib, build*/capi);
  4. the system loader's libmeo.so.
The loaded library's meo_version() must equal the binding's version, else ImportError.
"""
import ctypes
import os
import pathlib
from typing import Callable, Dict, Iterator, List, Set, Tuple

from . import _errors
from ._version import __version__ as BINDING_VERSION

MEO_OK = 0
MEO_ERROR_INVALID_ARGUMENT = -1
MEO_ERROR_IO = -2
MEO_ERROR_PARSE = -3
MEO_ERROR_UNSUPPORTED = -4
MEO_ERROR_OUT_OF_RANGE = -5
MEO_ERROR_RIG = -6
MEO_ERROR_CANCELLED = -7
MEO_QUESTION = -8
MEO_ERROR_INTERNAL = -100

MEO_LOG_DEBUG = 0
MEO_LOG_INFO = 1
MEO_LOG_WARNING = 2
MEO_LOG_ERROR = 3

MEO_MOTION_LOAD_OPTIONS_VERSION = 2
MEO_SKELETON_DESC_VERSION = 1
MEO_RETARGET_OPTIONS_VERSION = 1
MEO_TRANSLATOR_OPTIONS_VERSION = 2
MEO_SESSION_OPTIONS_VERSION = 3
MEO_EDIT_OPTIONS_VERSION = 4
MEO_INBETWEEN_OPTIONS_VERSION = 1


class meo_motion_load_options(ctypes.Structure):
    # Version 2 of include/meo/meo_motion.h (version 1 ended after unit_scale).
    _fields_ = [
        ("version", ctypes.c_uint),
        ("fps_override", ctypes.c_double),
        ("unit_scale", ctypes.c_double),
        ("animation", ctypes.c_char_p),
        ("skin", ctypes.c_char_p),
        ("sample_fps", ctypes.c_double),
    ]


class meo_skeleton_desc(ctypes.Structure):
    _fields_ = [
        ("version", ctypes.c_uint),
        ("joint_count", ctypes.c_int32),
        ("names", ctypes.POINTER(ctypes.c_char_p)),
        ("parents", ctypes.POINTER(ctypes.c_int32)),
        ("rest_offsets", ctypes.POINTER(ctypes.c_double)),
        ("rest_rotations", ctypes.POINTER(ctypes.c_double)),
        ("unit_scale", ctypes.c_double),
    ]


class meo_retarget_options(ctypes.Structure):
    _fields_ = [
        ("version", ctypes.c_uint),
        ("rig", ctypes.c_char_p),
        ("rig_map_path", ctypes.c_char_p),
        ("ground", ctypes.c_int),
    ]


class meo_translator_options(ctypes.Structure):
    _fields_ = [
        ("version", ctypes.c_uint),
        ("kind", ctypes.c_char_p),
        ("llm_base_url", ctypes.c_char_p),
        ("llm_model", ctypes.c_char_p),
        ("llm_api_key", ctypes.c_char_p),
        ("llm_temperature", ctypes.c_double),
        ("llm_timeout_seconds", ctypes.c_double),
        ("llm_deadline_seconds", ctypes.c_double),
        # Version 2.
        ("llm_max_tries", ctypes.c_int),
        ("llm_max_tokens", ctypes.c_int),
        ("llm_seed", ctypes.c_int64),
        ("llm_structured", ctypes.c_char_p),
    ]


class meo_session_options(ctypes.Structure):
    _fields_ = [
        ("version", ctypes.c_uint),
        ("rig", ctypes.c_char_p),
        ("rig_map_path", ctypes.c_char_p),
        ("window_seconds", ctypes.c_double),
        ("foot_cleanup", ctypes.c_int),
        ("preserve_extrema", ctypes.c_int),
        ("infiller", ctypes.c_char_p),
        ("model_dir", ctypes.c_char_p),
        ("diffusion_steps", ctypes.c_int),
        ("model", ctypes.c_void_p),
        ("translator", ctypes.c_void_p),
    ]


class meo_inbetween_options(ctypes.Structure):
    _fields_ = [
        ("version", ctypes.c_uint),
        ("from_seconds", ctypes.c_double),
        ("to_seconds", ctypes.c_double),
        ("keys", ctypes.POINTER(ctypes.c_double)),
        ("key_count", ctypes.c_size_t),
        ("infiller", ctypes.c_char_p),
        ("model", ctypes.c_void_p),
        ("model_dir", ctypes.c_char_p),
        ("diffusion_steps", ctypes.c_int32),
        ("rig", ctypes.c_char_p),
        ("rig_map_path", ctypes.c_char_p),
    ]


cancel_fn = ctypes.CFUNCTYPE(ctypes.c_int, ctypes.c_void_p)
log_fn = ctypes.CFUNCTYPE(None, ctypes.c_int, ctypes.c_char_p, ctypes.c_void_p)


class meo_edit_options(ctypes.Structure):
    _fields_ = [
        ("version", ctypes.c_uint),
        ("translator", ctypes.c_char_p),
        ("llm_base_url", ctypes.c_char_p),
        ("llm_model", ctypes.c_char_p),
        ("llm_api_key", ctypes.c_char_p),
        ("llm_temperature", ctypes.c_double),
        ("llm_timeout_seconds", ctypes.c_double),
        ("llm_deadline_seconds", ctypes.c_double),
        ("cancel", cancel_fn),
        ("cancel_user_data", ctypes.c_void_p),
        ("translator_handle", ctypes.c_void_p),
        # Version 3.
        ("llm_max_tries", ctypes.c_int),
        ("llm_max_tokens", ctypes.c_int),
        ("llm_seed", ctypes.c_int64),
        ("llm_structured", ctypes.c_char_p),
        # Version 4.
        ("from_", ctypes.c_int32),
    ]


motion_p = ctypes.c_void_p
session_p = ctypes.c_void_p
model_p = ctypes.c_void_p
translator_p = ctypes.c_void_p
# Strings meo allocates come back as raw pointers so they can be released with meo_string_free.
string_p = ctypes.c_void_p

PACKAGE_DIR = pathlib.Path(__file__).resolve().parent
BUNDLED_LIBRARY = PACKAGE_DIR / "lib" / "libmeo.so"


def _candidates() -> Iterator[Tuple[str, str]]:
    """(path, where it came from), in search order."""
    env = os.environ.get("MEO_LIBRARY")
    if env:
        yield env, "$MEO_LIBRARY"
        return
    if BUNDLED_LIBRARY.exists():
        yield str(BUNDLED_LIBRARY), "bundled"
        return
    for up in (PACKAGE_DIR.parents[2], PACKAGE_DIR.parents[1]):
        for sub in ("lib", "capi"):
            for build in sorted(up.glob(f"build*/{sub}/libmeo.so")):
                yield str(build), "source build tree"
    yield "libmeo.so", "system loader"


def _load() -> Tuple[ctypes.CDLL, str]:
    errors = []
    for path, origin in _candidates():
        try:
            return ctypes.CDLL(path), origin
        except OSError as e:
            errors.append(f"{path} ({origin}): {e}")
    raise ImportError("meo: cannot load libmeo.so (set MEO_LIBRARY to its path, or pip install the package "
                      "from a tree with a build): " + "; ".join(errors))


def check_version(found: str, expected: str, path: str) -> None:
    """ImportError unless the library's meo_version() is the one this binding was written for."""
    if found != expected:
        raise ImportError(f"meo: {path} is libmeo {found}, but this binding (meo {expected}) needs libmeo "
                          f"{expected}; install the matching library or set MEO_LIBRARY to it")


lib, LIBRARY_ORIGIN = _load()
LIBRARY_PATH: str = lib._name
try:
    _version_fn = lib.meo_version
except AttributeError:
    raise ImportError(f"meo: {LIBRARY_PATH} does not export meo_version(); it is not libmeo") from None
_version_fn.restype = ctypes.c_char_p
_version_fn.argtypes = []
check_version(_version_fn().decode(), BINDING_VERSION, LIBRARY_PATH)

# name -> (restype, argtypes). Every exported meo_* function must appear here (a test checks).
PROTOTYPES: Dict[str, Tuple[object, List[object]]] = {
    # meo_common.h
    "meo_version": (ctypes.c_char_p, []),
    "meo_version_number": (ctypes.c_int, []),
    "meo_last_error_message": (ctypes.c_char_p, []),
    "meo_status_name": (ctypes.c_char_p, [ctypes.c_int]),
    "meo_string_free": (None, [string_p]),
    "meo_set_log_callback": (None, [log_fn, ctypes.c_void_p]),
    # meo_motion.h
    "meo_motion_load_options_init": (ctypes.c_int, [ctypes.POINTER(meo_motion_load_options), ctypes.c_uint]),
    "meo_motion_load": (
        ctypes.c_int,
        [ctypes.POINTER(motion_p), ctypes.c_char_p, ctypes.POINTER(meo_motion_load_options)],
    ),
    "meo_motion_save": (ctypes.c_int, [motion_p, ctypes.c_char_p]),
    "meo_motion_free": (None, [motion_p]),
    "meo_motion_frame_count": (ctypes.c_int32, [motion_p]),
    "meo_motion_fps": (ctypes.c_double, [motion_p]),
    "meo_motion_joint_count": (ctypes.c_int32, [motion_p]),
    "meo_motion_joint_name": (ctypes.c_char_p, [motion_p, ctypes.c_int32]),
    "meo_motion_joint_parent": (ctypes.c_int32, [motion_p, ctypes.c_int32]),
    "meo_motion_joint_positions": (
        ctypes.c_int,
        [ctypes.POINTER(ctypes.c_double), ctypes.c_size_t, motion_p, ctypes.c_int32, ctypes.c_int32],
    ),
    "meo_motion_create": (
        ctypes.c_int,
        [ctypes.POINTER(motion_p), ctypes.POINTER(meo_skeleton_desc), ctypes.c_double, ctypes.c_int32,
         ctypes.POINTER(ctypes.c_double), ctypes.c_size_t, ctypes.POINTER(ctypes.c_double), ctypes.c_size_t],
    ),
    "meo_motion_unit_scale": (ctypes.c_double, [motion_p]),
    "meo_motion_parents": (ctypes.c_int, [ctypes.POINTER(ctypes.c_int32), ctypes.c_size_t, motion_p]),
    "meo_motion_rest_offsets": (ctypes.c_int, [ctypes.POINTER(ctypes.c_double), ctypes.c_size_t, motion_p]),
    "meo_motion_local_rotations": (
        ctypes.c_int,
        [ctypes.POINTER(ctypes.c_double), ctypes.c_size_t, motion_p, ctypes.c_int32, ctypes.c_int32,
         ctypes.POINTER(ctypes.c_double)],
    ),
    "meo_motion_root_translations": (
        ctypes.c_int,
        [ctypes.POINTER(ctypes.c_double), ctypes.c_size_t, motion_p, ctypes.c_int32, ctypes.c_int32],
    ),
    "meo_motion_load_memory": (
        ctypes.c_int,
        [ctypes.POINTER(motion_p), ctypes.c_void_p, ctypes.c_size_t, ctypes.c_char_p,
         ctypes.POINTER(meo_motion_load_options)],
    ),
    "meo_motion_save_memory": (ctypes.c_int, [ctypes.POINTER(string_p), ctypes.POINTER(ctypes.c_size_t), motion_p]),
    "meo_retarget_options_init": (ctypes.c_int, [ctypes.POINTER(meo_retarget_options), ctypes.c_uint]),
    "meo_motion_retarget": (
        ctypes.c_int,
        [ctypes.POINTER(motion_p), motion_p, ctypes.POINTER(meo_retarget_options)],
    ),
    "meo_motion_rig_name": (ctypes.c_char_p, [motion_p]),
    # meo_inbetween.h
    "meo_inbetween_options_init": (ctypes.c_int, [ctypes.POINTER(meo_inbetween_options), ctypes.c_uint]),
    "meo_motion_inbetween": (
        ctypes.c_int,
        [ctypes.POINTER(motion_p), motion_p, ctypes.POINTER(meo_inbetween_options)],
    ),
    # meo_model.h
    "meo_model_load": (ctypes.c_int, [ctypes.POINTER(model_p), ctypes.c_char_p]),
    "meo_model_load_memory": (
        ctypes.c_int,
        [ctypes.POINTER(model_p), ctypes.c_void_p, ctypes.c_size_t, ctypes.c_char_p, ctypes.c_void_p,
         ctypes.c_size_t, ctypes.c_char_p],
    ),
    "meo_model_free": (None, [model_p]),
    "meo_model_info_json": (ctypes.c_int, [ctypes.POINTER(string_p), model_p]),
    "meo_translator_options_init": (ctypes.c_int, [ctypes.POINTER(meo_translator_options), ctypes.c_uint]),
    "meo_translator_create": (ctypes.c_int, [ctypes.POINTER(translator_p), ctypes.POINTER(meo_translator_options)]),
    "meo_translator_free": (None, [translator_p]),
    # meo_session.h
    "meo_session_options_init": (ctypes.c_int, [ctypes.POINTER(meo_session_options), ctypes.c_uint]),
    "meo_session_create": (
        ctypes.c_int,
        [ctypes.POINTER(session_p), motion_p, ctypes.POINTER(meo_session_options)],
    ),
    "meo_session_free": (None, [session_p]),
    "meo_session_motion_count": (ctypes.c_int32, [session_p]),
    "meo_session_set_playhead": (ctypes.c_int, [session_p, ctypes.c_int32]),
    "meo_session_run": (
        ctypes.c_int,
        [ctypes.POINTER(ctypes.c_int32), session_p, ctypes.c_char_p, ctypes.c_char_p],
    ),
    "meo_edit_options_init": (ctypes.c_int, [ctypes.POINTER(meo_edit_options), ctypes.c_uint]),
    "meo_session_edit_text": (
        ctypes.c_int,
        [ctypes.POINTER(ctypes.c_int32), session_p, ctypes.c_char_p, ctypes.c_char_p, ctypes.POINTER(meo_edit_options)],
    ),
    "meo_session_motion": (ctypes.c_int, [ctypes.POINTER(motion_p), session_p, ctypes.c_int32, ctypes.c_int]),
    "meo_session_report_json": (ctypes.c_int, [ctypes.POINTER(string_p), session_p, ctypes.c_int32]),
    "meo_session_program": (ctypes.c_int, [ctypes.POINTER(string_p), session_p, ctypes.c_int32]),
    "meo_session_query": (
        ctypes.c_int,
        [ctypes.POINTER(ctypes.c_int32), session_p, ctypes.c_int32, ctypes.c_char_p, ctypes.c_char_p, ctypes.c_int],
    ),
    "meo_session_contacts": (
        ctypes.c_int,
        [
            ctypes.POINTER(ctypes.c_int32),
            ctypes.c_size_t,
            ctypes.POINTER(ctypes.c_int32),
            session_p,
            ctypes.c_int32,
            ctypes.c_char_p,
        ],
    ),
    "meo_session_source_times": (
        ctypes.c_int,
        [ctypes.POINTER(ctypes.c_double), ctypes.c_size_t, ctypes.POINTER(ctypes.c_int32), session_p, ctypes.c_int32],
    ),
    "meo_program_normalize": (ctypes.c_int, [ctypes.POINTER(string_p), ctypes.c_char_p, ctypes.c_int]),
    # Limits (meo_limits.h).
    "meo_limit_get": (ctypes.c_int, [ctypes.POINTER(ctypes.c_double), ctypes.c_char_p]),
    "meo_limit_set": (ctypes.c_int, [ctypes.c_char_p, ctypes.c_double]),
}

# Functions of the headers this library does not export (a libmeo older than the headers): calling
# one raises UnsupportedError naming it, instead of failing at import.
MISSING: Set[str] = set()


def _missing(name: str) -> Callable[..., int]:
    def call(*_args: object) -> int:
        raise _errors.UnsupportedError(
            MEO_ERROR_UNSUPPORTED, f"MEO_ERROR_UNSUPPORTED: {LIBRARY_PATH} does not export {name}() "
            f"(a libmeo older than the binding's headers)")
    call.__name__ = name
    return call


def has(name: str) -> bool:
    """True when the loaded library exports C function `name`."""
    return name in PROTOTYPES and name not in MISSING


for _name, (_res, _args) in PROTOTYPES.items():
    try:
        _fn = getattr(lib, _name)
    except AttributeError:
        MISSING.add(_name)
        globals()[_name] = _missing(_name)
        continue
    _fn.restype = _res
    _fn.argtypes = _args
    globals()[_name] = _fn
