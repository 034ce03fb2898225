"""Layer 2: owning handles. A handle frees its C object on close() or when the `with` block ends."""
import ctypes

from . import _lib


class MeoError(RuntimeError):
    """A meo call failed; `status` is the meo_status code, the message says what and where."""

    def __init__(self, status, message):
        super().__init__(message)
        self.status = status


def check(status):
    if status != _lib.MEO_OK:
        message = _lib.meo_last_error_message().decode("utf-8", "replace")
        name = _lib.meo_status_name(status).decode()
        raise MeoError(status, f"{name}: {message}")


class MotionHandle:
    """Owns one meo_motion*."""

    def __init__(self, ptr):
        self._ptr = ptr

    @property
    def ptr(self):
        if self._ptr is None:
            raise ValueError("the motion is closed")
        return self._ptr

    def close(self):
        if self._ptr is not None:
            _lib.meo_motion_free(self._ptr)
            self._ptr = None

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()

    def __del__(self):
        try:
            self.close()
        except Exception:
            pass


def load(path, fps_override=0.0, unit_scale=0.0):
    opts = _lib.meo_motion_load_options()
    check(_lib.meo_motion_load_options_init(ctypes.byref(opts), _lib.MEO_MOTION_LOAD_OPTIONS_VERSION))
    opts.fps_override = fps_override
    opts.unit_scale = unit_scale
    out = _lib.motion_p()
    check(_lib.meo_motion_load(ctypes.byref(out), str(path).encode(), ctypes.byref(opts)))
    return MotionHandle(out)


def retarget(handle, rig=None, rig_map_path=None, ground=True):
    opts = _lib.meo_retarget_options()
    check(_lib.meo_retarget_options_init(ctypes.byref(opts), _lib.MEO_RETARGET_OPTIONS_VERSION))
    opts.rig = rig.encode() if rig else None
    opts.rig_map_path = str(rig_map_path).encode() if rig_map_path else None
    opts.ground = 1 if ground else 0
    out = _lib.motion_p()
    check(_lib.meo_motion_retarget(ctypes.byref(out), handle.ptr, ctypes.byref(opts)))
    return MotionHandle(out)
