"""ctypes binding of libgmss.so.1: loading, prototypes, status checking.

The library is found by its soname ``libgmss.so.1`` through the dynamic
loader (ldconfig's cache, LD_LIBRARY_PATH), or at the path given by the
environment variable ``GMSS_LIBRARY`` (a build tree's
``build/libgmss.so.1``).  Only the public C ABI of ``gmss.h`` is used.
"""

import ctypes
import os
from ctypes import (CFUNCTYPE, POINTER, Structure, c_char_p, c_double, c_int,
                    c_int32, c_int64, c_size_t, c_uint, c_void_p)

from .errors import error_for_status

SONAME = "libgmss.so.1"

c_int32_p = POINTER(c_int32)
c_int64_p = POINTER(c_int64)
c_double_p = POINTER(c_double)
c_size_t_p = POINTER(c_size_t)
c_char_pp = POINTER(c_char_p)

LOG_FN = CFUNCTYPE(None, c_void_p, c_int, c_char_p)
PROGRESS_FN = CFUNCTYPE(c_int, c_void_p, c_char_p, c_double)


class SrsSpec(Structure):
    """gmss_srs_spec (struct_size first; the library checks it)."""
    _fields_ = [("struct_size", c_size_t), ("type", c_int32),
                ("damping", c_double), ("fmin_hz", c_double),
                ("fmax_hz", c_double), ("npoints", c_int32),
                ("octave", c_int32), ("pad", c_int32), ("force", c_int32)]


_S = c_int  # gmss_status
_F = c_void_p  # gmss_file *
_SESS = c_void_p  # gmss_session *

# name: (restype, argtypes)
_PROTOTYPES = {
    "gmss_version": (c_uint, []),
    "gmss_version_string": (c_char_p, []),
    "gmss_status_name": (c_char_p, [c_int]),
    "gmss_last_error": (c_char_p, []),
    "gmss_session_create": (_S, [POINTER(c_void_p)]),
    "gmss_session_destroy": (None, [_SESS]),
    "gmss_session_set_param": (_S, [_SESS, c_int, c_int64]),
    "gmss_session_get_param": (_S, [_SESS, c_int, c_int64_p]),
    "gmss_session_set_log": (_S, [_SESS, LOG_FN, c_void_p]),
    "gmss_session_set_progress": (_S, [_SESS, PROGRESS_FN, c_void_p]),
    "gmss_file_read": (_S, [_SESS, c_char_p, POINTER(c_void_p)]),
    "gmss_file_destroy": (None, [_F]),
    "gmss_file_format": (_S, [_F, c_char_pp, c_char_pp, POINTER(c_int),
                              POINTER(c_int)]),
    "gmss_file_table_count": (_S, [_F, c_size_t_p]),
    "gmss_file_table": (_S, [_F, c_size_t, c_char_pp, c_int64_p, c_int64_p,
                             c_char_pp]),
    "gmss_file_notice_count": (_S, [_F, c_size_t_p]),
    "gmss_file_notice": (_S, [_F, c_size_t, c_char_pp]),
    "gmss_file_subcase_count": (_S, [_F, c_size_t_p]),
    "gmss_file_subcase_id": (_S, [_F, c_size_t, c_int32_p]),
    "gmss_modes_title": (_S, [_F, c_int32, c_char_pp]),
    "gmss_modes_count": (_S, [_F, c_int32, c_size_t_p]),
    "gmss_modes_get": (_S, [_F, c_int32, c_size_t, c_void_p, c_void_p,
                            c_void_p, c_void_p, c_void_p]),
    "gmss_points_count": (_S, [_F, c_int32, c_size_t_p]),
    "gmss_points_get": (_S, [_F, c_int32, c_size_t, c_void_p, c_void_p,
                             c_void_p]),
    "gmss_shape_get": (_S, [_F, c_int32, c_int32, c_int32, c_void_p]),
    "gmss_elemres_count": (_S, [_F, c_int32, c_size_t_p]),
    "gmss_elemres_info": (_S, [_F, c_int32, c_size_t, c_char_pp, c_char_pp,
                               c_int32_p, c_int32_p, c_int64_p]),
    "gmss_elemres_component": (_S, [_F, c_int32, c_size_t, c_int32,
                                    c_char_pp]),
    "gmss_grid_count": (_S, [_F, c_size_t_p]),
    "gmss_grid_get": (_S, [_F, c_size_t, c_int32_p, c_int32_p, c_int32_p,
                           c_void_p]),
    "gmss_gpwg_get": (_S, [_F, c_void_p, c_int32_p]),
    "gmss_matrix_count": (_S, [_F, c_size_t_p]),
    "gmss_matrix_info": (_S, [_F, c_size_t, c_char_pp, c_int32_p, c_int32_p,
                              c_int64_p, c_int32_p]),
    "gmss_matrix_csc": (_S, [_F, c_size_t, POINTER(c_int64_p),
                             POINTER(c_int32_p), POINTER(c_double_p)]),
    "gmss_series_count": (_S, [_F, c_size_t_p]),
    "gmss_series_get": (_S, [_F, c_size_t, c_char_pp, c_int32_p, c_int32_p,
                             POINTER(c_double_p)]),
    "gmss_series_column": (_S, [_F, c_size_t, c_int32, c_char_pp]),
    "gmss_sample_write": (_S, [_SESS, c_char_p]),
    "gmss_run_job": (_S, [_SESS, c_char_p, c_char_pp]),
    "gmss_demo": (_S, [_SESS, c_char_p, c_char_pp]),
    "gmss_convert": (_S, [_SESS, c_char_p, c_char_p, c_int]),
    "gmss_srs_csv": (_S, [_SESS, c_char_p, c_char_p, POINTER(SrsSpec)]),
    "gmss_resultset_count": (_S, [_F, c_size_t_p]),
    "gmss_resultset_info": (_S, [_F, c_size_t, c_int32_p, c_char_pp,
                                 c_char_pp, c_char_pp, c_size_t_p,
                                 c_size_t_p]),
    "gmss_resultset_grid": (_S, [_F, c_size_t, c_size_t, c_int32_p,
                                 c_size_t_p, POINTER(c_double_p)]),
    "gmss_resultset_elem": (_S, [_F, c_size_t, c_size_t, c_char_pp,
                                 c_char_pp, c_int32_p, c_int32_p, c_int64_p,
                                 POINTER(c_int32_p), POINTER(c_int32_p),
                                 POINTER(c_double_p)]),
    "gmss_resultset_elem_component": (_S, [_F, c_size_t, c_size_t, c_int32,
                                           c_char_pp]),
    # bulk getters (issue 18): caller buffers, sizes explicit
    "gmss_shapes_copy": (_S, [_F, c_int32, c_size_t, c_size_t, c_size_t,
                              c_void_p]),
    "gmss_shape_point_copy": (_S, [_F, c_int32, c_int32, c_size_t,
                                   c_void_p]),
    "gmss_elemres_copy": (_S, [_F, c_int32, c_size_t, c_size_t, c_void_p,
                               c_void_p, c_size_t, c_void_p]),
    "gmss_resultset_grid_copy": (_S, [_F, c_size_t, c_size_t, c_size_t,
                                      c_void_p, c_void_p, c_size_t,
                                      c_void_p]),
    "gmss_resultset_elem_copy": (_S, [_F, c_size_t, c_size_t, c_size_t,
                                      c_void_p, c_void_p, c_size_t,
                                      c_void_p]),
}


def _load():
    path = os.environ.get("GMSS_LIBRARY") or SONAME
    try:
        lib = ctypes.CDLL(path)
    except OSError as exc:
        raise ImportError(
            f"gmss: cannot load {path} ({exc}); install gmss (meson install "
            "puts libgmss.so.1 where the loader finds it, then run ldconfig) "
            "or set GMSS_LIBRARY to the library's path") from None
    missing = []
    for name, (res, args) in _PROTOTYPES.items():
        try:
            fn = getattr(lib, name)
        except AttributeError:
            missing.append(name)
            continue
        fn.restype = res
        fn.argtypes = args
    if missing:
        raise ImportError(f"gmss: {path} lacks {', '.join(missing)}: the "
                          "library is older than this package")
    return lib, path


lib, library_path = _load()


def text(b):
    """A borrowed C string as str ('' for NULL)."""
    return b.decode("utf-8", "replace") if b else ""


def check(status, function):
    """Raise the GmssError subclass of a failing status, with
    gmss_last_error() as its message."""
    if status != 0:
        raise error_for_status(status, text(lib.gmss_last_error()), function)


def call(name, *args):
    """Call gmss function `name` and raise on failure."""
    check(getattr(lib, name)(*args), name)


class Handle:
    """An owned gmss handle (a gmss_file or gmss_session pointer in
    self._h): close(), the context manager and the `handle` property, the
    same for every kind.  A subclass names its destroy function in
    _DESTROY and says what is closed in _closed()."""

    _DESTROY = None

    def _closed(self):
        return "gmss: the handle is closed"

    def close(self):
        """Release the handle (arrays already returned stay valid)."""
        if getattr(self, "_h", None) and self._h.value:
            getattr(lib, self._DESTROY)(self._h)
            self._h = ctypes.c_void_p()

    def __del__(self):
        self.close()

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()

    @property
    def handle(self):
        """The gmss pointer (ctypes.c_void_p)."""
        if not self._h.value:
            raise ValueError(self._closed())
        return self._h
