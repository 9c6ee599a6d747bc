"""Exceptions raised by the gmss package.

Every failing library call raises a :class:`GmssError` subclass chosen by
its ``gmss_status``; the exception's text is ``gmss_last_error()`` -- the
library's own message naming the file, table, record, offset or offending
value -- so nothing of the diagnosis is lost on the way into Python.
"""

__all__ = [
    "GmssError", "ArgumentError", "GmssIOError", "FormatError",
    "UnsupportedError", "NoMemoryError", "LimitError", "NumericError",
    "NotFoundError", "StateError", "CancelledError", "InternalError",
    "error_for_status",
]


class GmssError(Exception):
    """A gmss call failed.

    Attributes:
        status: the ``gmss_status`` number (negative).
        status_name: its constant name, e.g. ``"GMSS_E_FORMAT"``.
        message: ``gmss_last_error()`` at the time of the failure.
        function: the C function that failed (e.g. ``"gmss_file_read"``).
    """

    status = None
    status_name = "GMSS_E_UNKNOWN"

    def __init__(self, message, status=None, function=None):
        super().__init__(message)
        self.message = message
        if status is not None:
            self.status = status
        self.function = function

    def __str__(self):
        return f"{self.message} [{self.status_name}]"


class ArgumentError(GmssError, ValueError):
    """GMSS_E_ARG: invalid argument (NULL, index out of range, bad key or
    value, a buffer too small); nothing was done."""
    status, status_name = -1, "GMSS_E_ARG"


class GmssIOError(GmssError, OSError):
    """GMSS_E_IO: a file could not be opened, read or written."""
    status, status_name = -2, "GMSS_E_IO"

    def __init__(self, message, status=None, function=None):
        GmssError.__init__(self, message, status, function)


class FormatError(GmssError):
    """GMSS_E_FORMAT: input file malformed (the message names the record
    and offset)."""
    status, status_name = -3, "GMSS_E_FORMAT"


class UnsupportedError(GmssError):
    """GMSS_E_UNSUPPORTED: valid input using a feature gmss does not
    implement."""
    status, status_name = -4, "GMSS_E_UNSUPPORTED"


class NoMemoryError(GmssError, MemoryError):
    """GMSS_E_NOMEM: memory allocation failed."""
    status, status_name = -5, "GMSS_E_NOMEM"


class LimitError(GmssError):
    """GMSS_E_LIMIT: input exceeds a hard limit."""
    status, status_name = -6, "GMSS_E_LIMIT"


class NumericError(GmssError, ArithmeticError):
    """GMSS_E_NUMERIC: numerical failure (singular matrix, root count
    mismatch, non-convergence)."""
    status, status_name = -7, "GMSS_E_NUMERIC"


class NotFoundError(GmssError, LookupError):
    """GMSS_E_NOTFOUND: the subcase, mode, grid or matrix is not there."""
    status, status_name = -8, "GMSS_E_NOTFOUND"


class StateError(GmssError):
    """GMSS_E_STATE: call made in a state that does not allow it."""
    status, status_name = -9, "GMSS_E_STATE"


class CancelledError(GmssError):
    """GMSS_E_CANCELLED: the progress callback asked to stop."""
    status, status_name = -10, "GMSS_E_CANCELLED"


class InternalError(GmssError):
    """GMSS_E_INTERNAL: a bug in gmss; please report it."""
    status, status_name = -11, "GMSS_E_INTERNAL"


_BY_STATUS = {c.status: c for c in (
    ArgumentError, GmssIOError, FormatError, UnsupportedError,
    NoMemoryError, LimitError, NumericError, NotFoundError, StateError,
    CancelledError, InternalError)}


def error_for_status(status, message, function=None):
    """The exception instance for a gmss_status and its message."""
    cls = _BY_STATUS.get(status)
    if cls is None:
        err = GmssError(message, status, function)
        err.status_name = f"status {status}"
        return err
    return cls(message, status, function)
