"""Exceptions: one class per meo_status (include/meo/meo_common.h), all under MeoError."""
from typing import Dict, Type


class MeoError(RuntimeError):
    """A meo call failed; `status` is the meo_status code, the message says what and where."""

    status: int = -100

    def __init__(self, status: int, message: str) -> None:
        super().__init__(message)
        self.status = status

    def __reduce__(self):  # type: ignore[override]
        # Picklable (meo.batch sends errors back from worker processes): rebuild with both arguments.
        return (self.__class__, (self.status, str(self)))


class InvalidArgumentError(MeoError, ValueError):
    """MEO_ERROR_INVALID_ARGUMENT: a missing or out-of-domain value (the message names it)."""


class IoError(MeoError):
    """MEO_ERROR_IO: a file cannot be opened, read or written; an endpoint failed."""


class ParseError(MeoError):
    """MEO_ERROR_PARSE: malformed content (the message names the file or buffer and the line)."""


class UnsupportedError(MeoError):
    """MEO_ERROR_UNSUPPORTED: valid but not supported (another format version, a missing module)."""


class OutOfRangeError(MeoError, IndexError):
    """MEO_ERROR_OUT_OF_RANGE: a frame or joint index outside the motion, a buffer too small."""


class RigError(MeoError):
    """MEO_ERROR_RIG: the skeleton cannot be mapped to the canonical body."""


class CancelledError(MeoError):
    """MEO_ERROR_CANCELLED: the `cancel` callable asked to stop."""


class QuestionError(MeoError):
    """MEO_QUESTION: the translator asks the user a question (`question`); nothing was changed.

    Answer it with a clearer instruction (``session.edit("the left hand", ...)``)."""

    @property
    def question(self) -> str:
        return str(self)


class InternalError(MeoError):
    """MEO_ERROR_INTERNAL: a bug in meo; please report it."""


# meo_status value -> exception class (the values are pinned in meo_common.h).
BY_STATUS: Dict[int, Type[MeoError]] = {
    -1: InvalidArgumentError,
    -2: IoError,
    -3: ParseError,
    -4: UnsupportedError,
    -5: OutOfRangeError,
    -6: RigError,
    -7: CancelledError,
    -8: QuestionError,
    -100: InternalError,
}


def error_for(status: int, message: str) -> MeoError:
    """The exception for `status` (MeoError itself for a code this binding does not know)."""
    return BY_STATUS.get(status, MeoError)(status, message)
