"""Layer 1: a 1:1 ctypes mirror of include/meo/meo*.h. No behaviour beyond loading the library.

The library is found through MEO_LIBRARY (a path to libmeo.so), else next to this package's
build tree, else by the system loader.
"""
import ctypes
import os
import pathlib

MEO_OK = 0
MEO_ERROR_INVALID_ARGUMENT = -1
MEO_ERROR_IO = -2
MEO_ERROR_PARSE = -3
MEO_ERROR_UNSUPPORTED = -4
MEO_ERROR_OUT_OF_RANGE = -5
MEO_ERROR_RIG = -6
MEO_ERROR_INTERNAL = -100

MEO_MOTION_LOAD_OPTIONS_VERSION = 1
MEO_RETARGET_OPTIONS_VERSION = 1
MEO_SESSION_OPTIONS_VERSION = 2
MEO_EDIT_OPTIONS_VERSION = 1

# The C ABI version this binding was written for.
BINDING_VERSION = "0.1.0"


class meo_motion_load_options(ctypes.Structure):
    _fields_ = [("version", ctypes.c_uint), ("fps_override", ctypes.c_double), ("unit_scale", ctypes.c_double)]


class meo_retarget_options(ctypes.Structure):
    _fields_ = [
        ("version", ctypes.c_uint),
        ("rig", ctypes.c_char_p),
        ("rig_map_path", ctypes.c_char_p),
        ("ground", ctypes.c_int),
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
    ]


motion_p = ctypes.c_void_p
session_p = ctypes.c_void_p
# Strings meo allocates come back as raw pointers so they can be released with meo_string_free.
string_p = ctypes.c_void_p


def _candidates():
    env = os.environ.get("MEO_LIBRARY")
    if env:
        yield env
        return
    here = pathlib.Path(__file__).resolve().parent
    for up in (here.parents[2], here.parents[1]):
        for build in sorted(up.glob("build*/capi/libmeo.so")):
            yield str(build)
    yield "libmeo.so"


def _load():
    errors = []
    for path in _candidates():
        try:
            return ctypes.CDLL(path)
        except OSError as e:
            errors.append(f"{path}: {e}")
    raise OSError("meo: cannot load libmeo.so (set MEO_LIBRARY to its path): " + "; ".join(errors))


lib = _load()

# name -> (restype, argtypes). Every exported meo_* function must appear here (a test checks).
PROTOTYPES = {
    "meo_version": (ctypes.c_char_p, []),
    "meo_version_number": (ctypes.c_int, []),
    "meo_last_error_message": (ctypes.c_char_p, []),
    "meo_status_name": (ctypes.c_char_p, [ctypes.c_int]),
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
    "meo_retarget_options_init": (ctypes.c_int, [ctypes.POINTER(meo_retarget_options), ctypes.c_uint]),
    "meo_motion_retarget": (
        ctypes.c_int,
        [ctypes.POINTER(motion_p), motion_p, ctypes.POINTER(meo_retarget_options)],
    ),
    "meo_motion_rig_name": (ctypes.c_char_p, [motion_p]),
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
    "meo_set_log_callback": (None, [log_fn, ctypes.c_void_p]),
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
    "meo_program_normalize": (ctypes.c_int, [ctypes.POINTER(string_p), ctypes.c_char_p, ctypes.c_int]),
    "meo_string_free": (None, [string_p]),
    # Model and translator handles (meo_model.h); opaque pointers here.
    "meo_model_load": (ctypes.c_int, [ctypes.POINTER(ctypes.c_void_p), ctypes.c_char_p]),
    "meo_model_load_memory": (
        ctypes.c_int,
        [
            ctypes.POINTER(ctypes.c_void_p),
            ctypes.c_void_p,
            ctypes.c_size_t,
            ctypes.c_char_p,
            ctypes.c_void_p,
            ctypes.c_size_t,
            ctypes.c_char_p,
        ],
    ),
    "meo_model_free": (None, [ctypes.c_void_p]),
    "meo_model_info_json": (ctypes.c_int, [ctypes.POINTER(string_p), ctypes.c_void_p]),
    "meo_translator_options_init": (ctypes.c_int, [ctypes.c_void_p, ctypes.c_uint]),
    "meo_translator_create": (ctypes.c_int, [ctypes.POINTER(ctypes.c_void_p), ctypes.c_void_p]),
    "meo_translator_free": (None, [ctypes.c_void_p]),
}

for _name, (_res, _args) in PROTOTYPES.items():
    _fn = getattr(lib, _name)
    _fn.restype = _res
    _fn.argtypes = _args
    globals()[_name] = _fn
