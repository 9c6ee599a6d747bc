"""Sessions: settings, the log callback (to Python logging) and progress."""

import ctypes
import logging

from . import _lib
from ._lib import lib

__all__ = ["Session", "PARAMS", "LOG_NOTICE", "logger"]

#: gmss_param keys by the names the keyword arguments use.
PARAMS = {
    "threads": 1,            # GMSS_PARAM_THREADS (0 = all cores)
    "log_level": 2,          # GMSS_PARAM_LOG_LEVEL (1 error .. 5 debug)
    "verify": 3,             # GMSS_PARAM_VERIFY
    "run_stop": 4,           # GMSS_PARAM_RUN_STOP
    "sample_variant": 5,     # GMSS_PARAM_SAMPLE_VARIANT
    "read_subcase": 100,     # GMSS_PARAM_READ_SUBCASE
    "read_shapes": 101,
    "read_elements": 102,
    "read_matrices": 103,
    "read_inventory": 104,
}

#: logging level of gmss's GMSS_LOG_NOTICE (between INFO and WARNING).
LOG_NOTICE = 25
logging.addLevelName(LOG_NOTICE, "NOTICE")

# gmss_log_level -> logging level
_LEVELS = {1: logging.ERROR, 2: logging.WARNING, 3: LOG_NOTICE,
           4: logging.INFO, 5: logging.DEBUG}

#: The logger gmss's messages go to by default.
logger = logging.getLogger("gmss")

#: Values of GMSS_PARAM_RUN_STOP by name.
RUN_STOP = {"all": 0, "recovery": 1, "bounds": 2, "srs": 3}
#: Values of GMSS_PARAM_SAMPLE_VARIANT by name (gmss demo --variant).
SAMPLE_VARIANTS = {"default": 0, "heavy": 1, "tuned": 2, "cutoff": 3,
                   "offset": 4, "inertia": 5, "resonant": 6, "truncated": 7,
                   "multipoint": 8}  # gmss.h GMSS_PARAM_SAMPLE_VARIANT


class Session(_lib.Handle):
    """A gmss session: parameters, log and progress callbacks.

    Keyword arguments set parameters by name (see :data:`PARAMS`), e.g.
    ``Session(threads=2, log_level=4)``.  The library's messages go to
    ``logger`` (default: the ``gmss`` logger) at the matching logging level
    (gmss NOTICE is :data:`LOG_NOTICE`, 25).  ``progress``, when given, is
    called as ``progress(stage, fraction)``; a true return value cancels the
    running call, which then raises :class:`gmss.CancelledError`.  An
    exception raised inside ``progress`` cancels the call too and is
    re-raised from it.

    A session must not be used by two threads at once; separate sessions
    may run concurrently (ctypes releases the GIL during every call).
    """

    def __init__(self, logger=None, progress=None, **params):
        h = ctypes.c_void_p()
        _lib.call("gmss_session_create", ctypes.byref(h))
        self._h = h
        self._summary = None
        self._pending = None
        self.logger = logger if logger is not None else globals()["logger"]
        # the callbacks stay referenced by the session (ctypes would free
        # them otherwise while the library still holds the pointers)
        self._log_cb = _lib.LOG_FN(self._on_log)
        _lib.call("gmss_session_set_log", self._h, self._log_cb, None)
        self._progress_cb = None
        self._progress = None
        if progress is not None:
            self.progress = progress
        for k, v in params.items():
            self.set_param(k, v)

    # -- lifetime
    # close() destroys the session (files read through it stay valid)
    _DESTROY = "gmss_session_destroy"

    def _closed(self):
        return "gmss: the session is closed"

    # -- parameters
    @staticmethod
    def _key(key):
        if isinstance(key, str):
            try:
                return PARAMS[key]
            except KeyError:
                raise KeyError(f"gmss: unknown parameter {key!r} (known: "
                               f"{', '.join(PARAMS)})") from None
        return int(key)

    def set_param(self, key, value):
        """Set parameter `key` (a name of :data:`PARAMS` or a gmss_param
        number) to the integer `value`; named values of run_stop
        ('all', 'recovery', 'bounds', 'srs') and sample_variant ('heavy',
        ...) and booleans are accepted.  Out-of-range values raise
        :class:`gmss.ArgumentError` with the library's message."""
        if key == "run_stop" and isinstance(value, str):
            value = RUN_STOP[value]
        elif key == "sample_variant" and isinstance(value, str):
            value = SAMPLE_VARIANTS[value]
        _lib.call("gmss_session_set_param", self.handle, self._key(key),
                  int(value))

    def get_param(self, key):
        """Current value of parameter `key` (int)."""
        v = ctypes.c_int64()
        _lib.call("gmss_session_get_param", self.handle, self._key(key),
                  ctypes.byref(v))
        return v.value

    def params(self):
        """Every parameter as a dict name -> value."""
        return {k: self.get_param(k) for k in PARAMS}

    # -- callbacks
    def _on_log(self, user, level, msg):
        try:
            self.logger.log(_LEVELS.get(level, logging.INFO), "%s",
                            _lib.text(msg))
        except Exception:  # never let an exception cross the C frame
            pass

    def _on_progress(self, user, stage, fraction):
        try:
            return 1 if self._progress(_lib.text(stage), fraction) else 0
        except BaseException as exc:  # re-raised by the call
            self._pending = exc
            return 1

    @property
    def progress(self):
        """The progress callable (or None)."""
        return self._progress

    @progress.setter
    def progress(self, fn):
        if fn is None:
            _lib.call("gmss_session_set_progress", self.handle,
                      _lib.PROGRESS_FN(), None)
            self._progress_cb = None
        else:
            cb = _lib.PROGRESS_FN(self._on_progress)
            _lib.call("gmss_session_set_progress", self.handle, cb, None)
            self._progress_cb = cb
        self._progress = fn

    def _call(self, name, *args):
        """Call `name`; an exception from the progress callback wins."""
        self._pending = None
        st = getattr(lib, name)(*args)
        pending, self._pending = self._pending, None
        if pending is not None:
            raise pending
        _lib.check(st, name)
