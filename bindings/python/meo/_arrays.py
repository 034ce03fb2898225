"""Joint names and parents checked before they reach meo_motion_create (include/meo/meo_motion.h),
which takes NUL-terminated char* names and int32 parents: a name with a NUL would be cut there, a
parent past 32 bits would wrap (2**40 became 0) and a fraction would be truncated. Each is refused
instead, naming the argument and the index; nothing is created."""
import numbers
from typing import Any, List

import numpy as np

from . import _lib
from ._errors import error_for

_INT32 = np.iinfo(np.int32)


def _invalid(message: str) -> Exception:
    return error_for(_lib.MEO_ERROR_INVALID_ARGUMENT, f"MEO_ERROR_INVALID_ARGUMENT: {message}")


def joint_names(names: Any) -> List[bytes]:
    """UTF-8 bytes of each name. TypeError: `names` is one string, or a name is not a str;
    InvalidArgumentError (a ValueError): a name holds a NUL or cannot be encoded."""
    if isinstance(names, (str, bytes, bytearray)):
        raise TypeError(f"from_arrays: names is one {type(names).__name__}; give a sequence of one str per joint")
    try:
        items = list(names)
    except TypeError:
        raise TypeError(f"from_arrays: names is of type {type(names).__name__}, not a sequence of str") from None
    out = []
    for i, name in enumerate(items):
        if not isinstance(name, str):
            raise TypeError(f"from_arrays: names[{i}] is {type(name).__name__} {name!r}, not a str")
        if "\0" in name:
            raise _invalid(f"names[{i}] ({name!r}) contains a NUL character at position {name.index(chr(0))}")
        try:
            out.append(name.encode("utf-8"))
        except UnicodeEncodeError as e:
            raise _invalid(f"names[{i}] ({name!r}) is not valid text ({e.reason} at position {e.start})") from None
    return out


def _first(bad: np.ndarray) -> int:
    return int(np.flatnonzero(bad)[0])


def _from_objects(items: List[Any]) -> np.ndarray:
    """Parents given as Python objects (mixed types, ints past 64 bits, bools, strs)."""
    for i, p in enumerate(items):
        if not isinstance(p, numbers.Integral) or isinstance(p, (bool, np.bool_)):
            raise _invalid(f"parents[{i}] is {type(p).__name__} {p!r}, not a joint index")
        if not _INT32.min <= int(p) <= _INT32.max:
            raise _invalid(f"parents[{i}] = {int(p)} is not a joint index (past the 32-bit range)")
    return np.array([int(p) for p in items], dtype=np.int32)


def joint_parents(parents: Any) -> np.ndarray:
    """A C-contiguous int32 copy of `parents`, one whole number per joint. InvalidArgumentError
    naming the index: a value that is not a whole number (a fraction, NaN, a bool, a str) or one
    outside the 32-bit range (the library then checks -1 and 0 <= parent < j)."""
    try:
        a = np.asarray(parents)
    except (TypeError, ValueError) as e:
        raise _invalid(f"parents: {e}") from None
    if a.ndim != 1:
        raise _invalid(f"parents has shape {a.shape}; give one parent index per joint (shape (J,))")
    if a.dtype.kind not in "iuf":
        return _from_objects(list(a) if isinstance(parents, np.ndarray) else list(parents))
    if a.dtype.kind == "f":
        bad = ~np.isfinite(a) | (a != np.trunc(np.where(np.isfinite(a), a, 0)))
        if bad.any():
            i = _first(bad)
            raise _invalid(f"parents[{i}] = {float(a[i])!r} is not a whole number (a joint index)")
    if a.size:
        wide = (a < _INT32.min) | (a > _INT32.max)
        if wide.any():
            i = _first(wide)
            raise _invalid(f"parents[{i}] = {int(a[i])} is not a joint index (past the 32-bit range)")
    return np.ascontiguousarray(a, dtype=np.int32)
