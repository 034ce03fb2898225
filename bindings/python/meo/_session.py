"""Layer 2 for sessions: an owning handle and the string/array plumbing of meo_session.h."""
import ctypes
import json
from typing import Any, Callable, Dict, List, Optional, Tuple

from . import _lib
from ._errors import InvalidArgumentError
from ._handles import ModelHandle, MotionHandle, TranslatorHandle, check, set_llm_numbers, take_string

_SESSION_OPTIONS_VERSION = _lib.MEO_SESSION_OPTIONS_VERSION
_EDIT_OPTIONS_VERSION = _lib.MEO_EDIT_OPTIONS_VERSION
# The keys of Session.edit's `llm` dict.
_LLM_KEYS = {"base_url", "model", "api_key", "temperature", "timeout", "deadline", "tries", "max_tokens", "seed",
             "structured"}


def _take_string(ptr: ctypes.c_void_p) -> str:
    return take_string(ptr).decode("utf-8", "replace")


class SessionHandle:
    """Owns one meo_session*."""

    def __init__(self, motion_handle: MotionHandle, rig: Optional[str] = None, rig_map_path: Any = None,
                 window: float = 0.75, foot_cleanup: bool = True, preserve_extrema: bool = True,
                 infiller: Optional[str] = None, model_dir: Any = None, steps: int = 0,
                 model: Optional[ModelHandle] = None, translator: Optional[TranslatorHandle] = None) -> None:
        opts = _lib.meo_session_options()
        check(_lib.meo_session_options_init(ctypes.byref(opts), _SESSION_OPTIONS_VERSION))
        opts.rig = rig.encode() if rig else None
        opts.rig_map_path = str(rig_map_path).encode() if rig_map_path else None
        opts.window_seconds = float(window)
        opts.foot_cleanup = 1 if foot_cleanup else 0
        opts.preserve_extrema = 1 if preserve_extrema else 0
        opts.infiller = infiller.encode() if infiller else None
        opts.model_dir = str(model_dir).encode() if model_dir else None
        opts.diffusion_steps = int(steps)
        if model is not None:
            opts.model = model.ptr
        if translator is not None:
            opts.translator = translator.ptr
        out = _lib.session_p()
        check(_lib.meo_session_create(ctypes.byref(out), motion_handle.ptr, ctypes.byref(opts)))
        self._ptr: Optional[ctypes.c_void_p] = out

    @property
    def ptr(self) -> ctypes.c_void_p:
        if self._ptr is None:
            raise ValueError("the session is closed")
        return self._ptr

    def close(self) -> None:
        if self._ptr is not None:
            _lib.meo_session_free(self._ptr)
            self._ptr = None

    def __del__(self) -> None:
        try:
            self.close()
        except Exception:
            pass

    def count(self) -> int:
        return _lib.meo_session_motion_count(self.ptr)

    def run(self, program: str, instruction: Optional[str] = None) -> int:
        index = ctypes.c_int32(-1)
        check(_lib.meo_session_run(ctypes.byref(index), self.ptr, program.encode(),
                                   instruction.encode() if instruction else None))
        return index.value

    def edit(self, instruction: str, context: Optional[str], llm: Optional[Dict[str, Any]] = None,
             translator: Optional[TranslatorHandle] = None,
             cancel: Optional[Callable[[], Any]] = None, start: int = -1) -> int:
        """`llm`: None for the session's translator (the offline rules unless the session has one), or
        a dict with any of base_url, model, api_key, temperature (0 is sent as 0), timeout, deadline,
        tries, max_tokens, seed, structured ("schema", "grammar", "none"); the rest come from MEO_LLM_*
        environment variables, then the defaults. `translator`: a translator handle (replaces `llm`).
        `cancel`: polled while an LLM request runs; a true result stops it (CancelledError). An
        exception the callable raises also stops the request and is re-raised here. `start`: the
        motion the edit starts from, by index (-1: the latest; an earlier one branches)."""
        opts = _lib.meo_edit_options()
        check(_lib.meo_edit_options_init(ctypes.byref(opts), _EDIT_OPTIONS_VERSION))
        opts.from_ = start
        keep: List[bytes] = []  # the encoded strings must outlive the call
        # No named translator: the session's default one (the rules when it has none; meo_session.h).
        opts.translator = None
        if llm is not None:
            opts.translator = b"llm"
            for key, field in (("base_url", "llm_base_url"), ("model", "llm_model"), ("api_key", "llm_api_key")):
                if llm.get(key):
                    keep.append(str(llm[key]).encode())
                    setattr(opts, field, keep[-1])
            unknown = set(llm) - _LLM_KEYS
            if unknown:
                raise InvalidArgumentError(_lib.MEO_ERROR_INVALID_ARGUMENT,
                                           "llm: unknown setting(s) " + ", ".join(sorted(unknown)) +
                                           "; the settings are " + ", ".join(sorted(_LLM_KEYS)))
            set_llm_numbers(opts, llm.get("temperature"), llm.get("timeout"), llm.get("deadline"),
                            llm.get("tries"), llm.get("max_tokens"), llm.get("seed"))
            if llm.get("structured") is not None:
                keep.append(str(llm["structured"]).encode())
                opts.llm_structured = keep[-1]
        if translator is not None:
            opts.translator_handle = translator.ptr
        raised: List[BaseException] = []
        if cancel is not None:
            def poll(_user: Any) -> int:
                if raised:
                    return 1
                try:
                    return 1 if cancel() else 0
                except BaseException as e:  # cannot cross the C frames: stop, re-raise after the call
                    raised.append(e)
                    return 1
            # The ctypes callback must stay alive during the call: `callback` is a local until return.
            callback = _lib.cancel_fn(poll)
            opts.cancel = callback
        index = ctypes.c_int32(-1)
        status = _lib.meo_session_edit_text(ctypes.byref(index), self.ptr, instruction.encode(),
                                            context.encode() if context else None, ctypes.byref(opts))
        if raised:
            raise raised[0]
        check(status)
        return index.value

    def motion(self, index: int, on_source_rig: bool) -> MotionHandle:
        out = _lib.motion_p()
        check(_lib.meo_session_motion(ctypes.byref(out), self.ptr, index, 1 if on_source_rig else 0))
        return MotionHandle(out)

    def report(self, index: int) -> Dict[str, Any]:
        out = _lib.string_p()
        check(_lib.meo_session_report_json(ctypes.byref(out), self.ptr, index))
        return json.loads(_take_string(out))

    def program(self, index: int) -> str:
        out = _lib.string_p()
        check(_lib.meo_session_program(ctypes.byref(out), self.ptr, index))
        return _take_string(out)

    def set_playhead(self, frame: int) -> None:
        check(_lib.meo_session_set_playhead(self.ptr, int(frame)))

    def query(self, index: int, joint: str, moment: str, is_verb: bool) -> int:
        out = ctypes.c_int32(-1)
        check(_lib.meo_session_query(ctypes.byref(out), self.ptr, index, joint.encode(), moment.encode(),
                                     1 if is_verb else 0))
        return out.value

    def contacts(self, index: int, foot: str) -> List[Tuple[int, int]]:
        count = ctypes.c_int32(0)
        capacity = 256
        while True:
            buf = (ctypes.c_int32 * capacity)()
            status = _lib.meo_session_contacts(buf, capacity, ctypes.byref(count), self.ptr, index, foot.encode())
            if status == _lib.MEO_ERROR_OUT_OF_RANGE and 2 * count.value > capacity:
                capacity = 2 * count.value
                continue
            check(status)
            return [(buf[2 * i], buf[2 * i + 1]) for i in range(count.value)]

    def source_times(self, index: int) -> List[float]:
        count = ctypes.c_int32(0)
        status = _lib.meo_session_source_times(None, 0, ctypes.byref(count), self.ptr, index)
        if status != _lib.MEO_ERROR_OUT_OF_RANGE:
            check(status)
        buf = (ctypes.c_double * max(1, count.value))()
        check(_lib.meo_session_source_times(buf, count.value, ctypes.byref(count), self.ptr, index))
        return list(buf[: count.value])


def normalize_program(text: str, as_json: bool) -> str:
    out = _lib.string_p()
    check(_lib.meo_program_normalize(ctypes.byref(out), text.encode(), 1 if as_json else 0))
    return _take_string(out)


_log_callback = None  # the ctypes callback must stay alive while installed


def set_log_callback(fn: Optional[Callable[[int, str], None]]) -> None:
    """fn(level, message) receives meo's progress and warnings; None turns logging off."""
    global _log_callback
    if fn is None:
        _log_callback = None
        _lib.meo_set_log_callback(_lib.log_fn(), None)
        return
    _log_callback = _lib.log_fn(lambda level, message, _user: fn(level, message.decode("utf-8", "replace")))
    _lib.meo_set_log_callback(_log_callback, None)
