"""The analysis as stages (gmss.h "the analysis as stages", doc/stages.md).

Objects built from numpy arrays (or read from a job file's deliveries) and
the stages the job runner runs, one at a time::

    import gmss
    lv = gmss.LVModes(omega_c, xi_c, phi_ic, omega_d, xi_d, m_di, M_iid)
    ev = gmss.History(qdd, dt, name="liftoff")          # qdd: (nt, C)
    sc = gmss.Spacecraft(omega_s, xi_s, m_si, M_ii)
    opts = gmss.Options(recovery={"lv_damping": 0.01},
                        bounds={"form": "paper,srs-coupled"})
    rec = gmss.recover(lv, opts)          # rec.omega, rec.xi, rec.psi
    acc = gmss.accelerations(rec, ev, opts)   # acc.qdd: (nt, L)
    v0 = gmss.spectra(acc, sc, opts)          # v0.table, v0.columns
    b = gmss.bound(acc, sc, opts)             # b.q_s: (ncase, S)
    v = gmss.verify(b)                        # v.peak_q, v.ratio ...

A spacecraft from arrays takes recovery rows (:meth:`Spacecraft.set_shapes`,
:meth:`Spacecraft.add_elements`) for member-load and grid bounds
(:attr:`Bounds.result_sets`) and their exact peaks (:class:`Verification`),
and truncation data (:meth:`Spacecraft.set_truncation`: phi_R, DTM_static,
LTM_static) for their truncation corrections; a Craig-Bampton spacecraft
comes from its matrices and OTMs (:meth:`Spacecraft.craig_bampton`).

Frequencies are circular (rad/s), matrices [6][6] row-major, arrays C
order float64.  The library copies every array it is given (so a numpy
array that is already float64 and C-contiguous is passed without a copy
on the Python side); results are copied once, straight into new numpy
arrays.  Errors raise :class:`gmss.GmssError` subclasses with gmss's
message.  The stages are the job runner's own functions: the numbers are
those ``gmss run`` gives for the same inputs.
"""

import ctypes
from ctypes import (POINTER, c_char_p, c_double, c_int, c_int32, c_int64,
                    c_size_t, c_uint, c_void_p)

import numpy as np

from . import _lib
from ._lib import check, lib, text
from .file import QUANTITIES, ElementBlock, GridResult, ResultSet

__all__ = ["Options", "LVModes", "History", "Spacecraft", "Recovery",
           "Accelerations", "Spectra", "Bounds", "Verification", "recover",
           "accelerations", "spectra", "bound", "verify"]

_S, _P = c_int, c_void_p
_PP = POINTER(c_void_p)
_SZ = POINTER(c_size_t)
_D = c_void_p  # double * (numpy data pointers)
_CS = POINTER(c_char_p)
_E_NOTFOUND = -8  # gmss.h GMSS_E_NOTFOUND

_PROTOTYPES = {
    "gmss_options_create": (_S, [_PP]),
    "gmss_options_destroy": (None, [_P]),
    "gmss_options_set": (_S, [_P, c_char_p, c_char_p, c_char_p]),
    "gmss_lvmodes_create": (_S, [c_size_t, _D, _D, _D, c_size_t, _D, _D, _D,
                                 _D, _D, c_char_p, _PP]),
    "gmss_lvmodes_from_job": (_S, [_P, c_char_p, _PP]),
    "gmss_lvmodes_destroy": (None, [_P]),
    "gmss_lvmodes_info": (_S, [_P, _SZ, _SZ, POINTER(c_int),
                               POINTER(c_uint)]),
    "gmss_lvmodes_copy": (_S, [_P, c_size_t, _D, _D, _D, c_size_t, _D, _D,
                               _D, _D, _D]),
    "gmss_history_create": (_S, [c_char_p, c_size_t, c_size_t, c_double, _D,
                                 _D, _D, _PP]),
    "gmss_history_from_job": (_S, [_P, c_char_p, c_size_t, _PP]),
    "gmss_history_destroy": (None, [_P]),
    "gmss_history_set_initial_state": (_S, [_P, c_char_p]),
    "gmss_history_info": (_S, [_P, _SZ, _SZ, POINTER(c_double), _CS]),
    "gmss_history_copy": (_S, [_P, c_size_t, _D, _D, _D]),
    "gmss_spacecraft_create": (_S, [c_size_t, _D, _D, _D, _D, _PP]),
    "gmss_spacecraft_from_job": (_S, [_P, c_char_p, _PP]),
    "gmss_spacecraft_destroy": (None, [_P]),
    "gmss_spacecraft_info": (_S, [_P, _SZ, POINTER(c_int)]),
    "gmss_spacecraft_copy": (_S, [_P, c_size_t, _D, _D, _D, _D]),
    "gmss_recover": (_S, [_P, _P, _P, _PP]),
    "gmss_recovery_destroy": (None, [_P]),
    "gmss_recovery_info": (_S, [_P, _SZ, _SZ, POINTER(c_double),
                                POINTER(c_double)]),
    "gmss_recovery_copy": (_S, [_P, c_size_t, _D, _D, _D]),
    "gmss_accelerations": (_S, [_P, _P, _P, _P, _PP]),
    "gmss_accels_destroy": (None, [_P]),
    "gmss_accels_info": (_S, [_P, _SZ, _SZ, POINTER(c_double),
                              POINTER(c_int)]),
    "gmss_accels_copy": (_S, [_P, c_size_t, _D]),
    "gmss_srs": (_S, [_P, _P, _P, _P, _PP]),
    "gmss_spectra_destroy": (None, [_P]),
    "gmss_spectra_info": (_S, [_P, _SZ, _SZ]),
    "gmss_spectra_column": (_S, [_P, c_size_t, _CS]),
    "gmss_spectra_copy": (_S, [_P, c_size_t, _D]),
    "gmss_bound": (_S, [_P, _P, _P, _P, _PP]),
    "gmss_bounds_destroy": (None, [_P]),
    "gmss_bounds_info": (_S, [_P, _SZ, _SZ, _SZ]),
    "gmss_bounds_case": (_S, [_P, c_size_t, _CS, _CS, _CS, _CS,
                              POINTER(c_double)]),
    "gmss_bounds_qs_copy": (_S, [_P, c_size_t, c_size_t, _D]),
    "gmss_bounds_iface_copy": (_S, [_P, c_size_t, _D, _D, _D]),
    "gmss_bounds_resultset": (_S, [_P, c_size_t, POINTER(c_int32), _SZ,
                                   _SZ]),
    "gmss_bounds_grid_info": (_S, [_P, c_size_t, c_size_t, POINTER(c_int32),
                                   _SZ]),
    "gmss_bounds_grid_copy": (_S, [_P, c_size_t, c_size_t, c_size_t, _D,
                                   c_size_t, _D]),
    "gmss_bounds_elem_info": (_S, [_P, c_size_t, c_size_t, _CS,
                                   POINTER(c_int32), POINTER(c_int64)]),
    "gmss_bounds_elem_component": (_S, [_P, c_size_t, c_size_t, c_int32,
                                        _CS]),
    "gmss_bounds_elem_copy": (_S, [_P, c_size_t, c_size_t, c_size_t, _D, _D,
                                   c_size_t, _D]),
    "gmss_verify": (_S, [_P, _P, _PP]),
    "gmss_verification_destroy": (None, [_P]),
    "gmss_verification_info": (_S, [_P, _SZ, _SZ, _SZ]),
    "gmss_verification_peaks_copy": (_S, [_P, c_size_t, _D, _D]),
    "gmss_verification_qs_ratio_copy": (_S, [_P, c_size_t, c_size_t, _D]),
    "gmss_verification_rows_copy": (_S, [_P, c_size_t, _D, _D, _D, _D]),
    "gmss_verification_row_label": (_S, [_P, c_size_t, _CS, _CS]),
    "gmss_verification_rows_case_copy": (_S, [_P, c_size_t, c_size_t, _D,
                                              _D]),
    "gmss_verification_floors_copy": (_S, [_P, c_size_t, c_size_t, _D,
                                           c_size_t, _D]),
    "gmss_spacecraft_set_shapes": (_S, [_P, c_size_t, _D, _D]),
    "gmss_spacecraft_add_elements": (_S, [_P, c_char_p, c_size_t, _CS,
                                          c_size_t, _D, _D, _D]),
    "gmss_spacecraft_rows_info": (_S, [_P, _SZ, _SZ]),
    "gmss_spacecraft_shapes_copy": (_S, [_P, c_size_t, _D, c_size_t, _D]),
    "gmss_spacecraft_elem_info": (_S, [_P, c_size_t, _CS, POINTER(c_int32),
                                       POINTER(c_int64)]),
    "gmss_spacecraft_elem_component": (_S, [_P, c_size_t, c_int32, _CS]),
    "gmss_spacecraft_elem_copy": (_S, [_P, c_size_t, c_size_t, _D, _D,
                                       c_size_t, _D]),
    # session 12: a Craig-Bampton spacecraft and truncation data from arrays
    "gmss_spacecraft_create_cb": (_S, [_P, _PP]),
    "gmss_spacecraft_set_truncation": (_S, [_P, c_char_p, _D, _D]),
    "gmss_spacecraft_set_ltm_static": (_S, [_P, c_size_t, _D]),
    "gmss_spacecraft_truncation_info": (_S, [_P, POINTER(c_int),
                                             POINTER(c_int), _SZ, _SZ]),
    "gmss_spacecraft_truncation_copy": (_S, [_P, c_size_t, _D, c_size_t,
                                             _D]),
    "gmss_spacecraft_ltm_static_copy": (_S, [_P, c_size_t, c_size_t, _D]),
}


class _CBSpec(ctypes.Structure):
    """gmss.h gmss_cb_spec (struct_size first; members in its order)."""

    _fields_ = [("struct_size", c_size_t), ("n", c_size_t),
                ("K", c_void_p), ("M", c_void_p), ("nb", c_size_t),
                ("bset", c_void_p), ("components", c_char_p),
                ("keep_modes", c_size_t), ("xi_s", c_void_p),
                ("zeta", c_double), ("ndisp", c_size_t),
                ("disp_otm", c_void_p), ("disp_grid", c_void_p),
                ("disp_comp", c_void_p), ("naccel", c_size_t),
                ("accel_otm", c_void_p), ("accel_grid", c_void_p),
                ("accel_comp", c_void_p), ("nforce", c_size_t),
                ("force_otm", c_void_p), ("force_eid", c_void_p),
                ("force_type", c_void_p), ("force_comp", c_void_p)]

for _name, (_res, _args) in _PROTOTYPES.items():
    _fn = getattr(lib, _name)  # AttributeError: a library older than this
    _fn.restype = _res
    _fn.argtypes = _args


def _call(name, *args):
    check(getattr(lib, name)(*args), name)


def _arr(x, shape, what):
    """x as a C-contiguous float64 array of `shape` (no copy when it is one
    already); its data pointer for the library, which copies it."""
    a = np.ascontiguousarray(x, dtype=np.float64)
    if a.shape != tuple(shape):
        raise ValueError(f"gmss: {what} has shape {a.shape}, expected "
                         f"{tuple(shape)}")
    return a


def _ptr(a):
    return None if a is None else a.ctypes.data_as(c_void_p)


def _i32(x, n, what):
    """x as a C-contiguous int32 array of n entries."""
    a = np.ascontiguousarray(x, dtype=np.int32)
    if a.shape != (n,):
        raise ValueError(f"gmss: {what} has shape {a.shape}, expected "
                         f"({n},)")
    return a


def _session_handle(session):
    return None if session is None else session.handle


class _Object(_lib.Handle):
    """A stage object: its handle in self._h, released on close / del."""

    def __init__(self):
        self._h = c_void_p()


class Options(_Object):
    """The job file's [recovery], [srs] and [bounds] keys (doc/job-file.md),
    same names, values, defaults and checks: ``Options(recovery={"m0":
    "dummy", "lv_damping": 0.01}, bounds={"form": "paper"})``.  Values are
    converted with str(); lists and tuples are joined with ','."""

    _DESTROY = "gmss_options_destroy"

    def __init__(self, recovery=None, srs=None, bounds=None):
        super().__init__()
        _call("gmss_options_create", ctypes.byref(self._h))
        for sec, kv in (("recovery", recovery), ("srs", srs),
                        ("bounds", bounds)):
            for k, v in (kv or {}).items():
                self.set(sec, k, v)

    def set(self, section, key, value):
        """Set one key ("bounds", "combine_lv", "rss,qs+rss"); raises with
        the job parser's message on a bad key or value (nothing changes)."""
        if isinstance(value, (list, tuple)):
            value = ",".join(str(v) for v in value)
        _call("gmss_options_set", self.handle, section.encode(),
              key.encode(), str(value).encode())
        return self


class LVModes(_Object):
    """An LV mode set: composite modes omega_c (C,) rad/s, xi_c (C,),
    interface rows phi_ic (C, 6); dummy modes omega_d (Sd,), xi_d (Sd,),
    m_di (Sd, 6) and rigid mass M_iid (6, 6); M0 (6, 6) or None (the
    [recovery] m0 option decides: dummy = M_iid by default); components as
    the job's interface_components ("123456")."""

    _DESTROY = "gmss_lvmodes_destroy"

    def __init__(self, omega_c, xi_c, phi_ic, omega_d, xi_d, m_di, M_iid,
                 M0=None, components=None, _handle=None):
        super().__init__()
        if _handle is not None:
            self._h = _handle
            return
        C = np.size(omega_c)
        Sd = np.size(omega_d)
        a = [_arr(omega_c, (C,), "omega_c"), _arr(xi_c, (C,), "xi_c"),
             _arr(phi_ic, (C, 6), "phi_ic"), _arr(omega_d, (Sd,), "omega_d"),
             _arr(xi_d, (Sd,), "xi_d"), _arr(m_di, (Sd, 6), "m_di"),
             _arr(M_iid, (6, 6), "M_iid"),
             None if M0 is None else _arr(M0, (6, 6), "M0")]
        _call("gmss_lvmodes_create", C, _ptr(a[0]), _ptr(a[1]), _ptr(a[2]),
              Sd, _ptr(a[3]), _ptr(a[4]), _ptr(a[5]), _ptr(a[6]),
              _ptr(a[7]), None if components is None else
              str(components).encode(), ctypes.byref(self._h))

    @classmethod
    def from_job(cls, job_path, session=None):
        """The LV mode set a job file delivers (the runner's readers)."""
        h = c_void_p()
        _call("gmss_lvmodes_from_job", _session_handle(session),
              str(job_path).encode(), ctypes.byref(h))
        return cls(None, None, None, None, None, None, None, _handle=h)

    def arrays(self):
        """dict of the arrays (the layout of the constructor); M0 None when
        the set holds none."""
        C, Sd, m0 = c_size_t(), c_size_t(), c_int()
        _call("gmss_lvmodes_info", self.handle, ctypes.byref(C),
              ctypes.byref(Sd), ctypes.byref(m0), None)
        C, Sd = C.value, Sd.value
        out = {"omega_c": np.empty(C), "xi_c": np.empty(C),
               "phi_ic": np.empty((C, 6)), "omega_d": np.empty(Sd),
               "xi_d": np.empty(Sd), "m_di": np.empty((Sd, 6)),
               "M_iid": np.empty((6, 6)), "M0": np.empty((6, 6))}
        _call("gmss_lvmodes_copy", self.handle, 6 * C,
              *(_ptr(out[k]) for k in ("omega_c", "xi_c", "phi_ic")),
              6 * Sd, *(_ptr(out[k]) for k in ("omega_d", "xi_d", "m_di",
                                               "M_iid", "M0")))
        if not m0.value:
            out["M0"] = None
        return out


class History(_Object):
    """One event: composite modal accelerations qdd (nt, C) at step dt
    (row k = time k dt), optionally qd and q of the same shape (both or
    neither); initial_state "auto" (default), "rest" or "first-sample"."""

    _DESTROY = "gmss_history_destroy"

    def __init__(self, qdd, dt, qd=None, q=None, name="event",
                 initial_state=None, _handle=None):
        super().__init__()
        if _handle is None:
            a = np.ascontiguousarray(qdd, dtype=np.float64)
            if a.ndim != 2:
                raise ValueError(f"gmss: qdd must be (nt, C), not {a.shape}")
            b = None if qd is None else _arr(qd, a.shape, "qd")
            c = None if q is None else _arr(q, a.shape, "q")
            _call("gmss_history_create", str(name).encode(), a.shape[0],
                  a.shape[1], float(dt), _ptr(a), _ptr(b), _ptr(c),
                  ctypes.byref(self._h))
        else:
            self._h = _handle
        if initial_state is not None:
            _call("gmss_history_set_initial_state", self.handle,
                  initial_state.encode())

    @classmethod
    def from_job(cls, job_path, event=0, session=None):
        """Event `event` (0-based) of a job file (the runner's readers)."""
        h = c_void_p()
        _call("gmss_history_from_job", _session_handle(session),
              str(job_path).encode(), int(event), ctypes.byref(h))
        return cls(None, None, _handle=h)

    def info(self):
        """(nt, C, dt, name)."""
        nt, C, dt, nm = c_size_t(), c_size_t(), c_double(), c_char_p()
        _call("gmss_history_info", self.handle, ctypes.byref(nt),
              ctypes.byref(C), ctypes.byref(dt), ctypes.byref(nm))
        return nt.value, C.value, dt.value, text(nm.value)

    def arrays(self):
        """dict qdd, qd, q (nt, C) (qd, q None when not held), dt, name."""
        nt, C, dt, name = self.info()
        out = {"qdd": np.empty((nt, C)), "dt": dt, "name": name}
        _call("gmss_history_copy", self.handle, nt * C, _ptr(out["qdd"]),
              None, None)
        for k in ("qd", "q"):
            a = np.empty((nt, C))
            args = [None, _ptr(a), None] if k == "qd" else [None, None,
                                                            _ptr(a)]
            st = lib.gmss_history_copy(self.handle, nt * C, *args)
            out[k] = a if st == 0 else None
        return out


class Spacecraft(_Object):
    """A modal spacecraft: omega_s (S,) rad/s, xi_s (S,), m_si (S, 6),
    M_ii (6, 6).  From a job (:meth:`from_job`) it also holds its shapes,
    element results and LTM."""

    _DESTROY = "gmss_spacecraft_destroy"

    def __init__(self, omega_s, xi_s, m_si, M_ii, _handle=None):
        super().__init__()
        if _handle is not None:
            self._h = _handle
            return
        S = np.size(omega_s)
        a = [_arr(omega_s, (S,), "omega_s"), _arr(xi_s, (S,), "xi_s"),
             _arr(m_si, (S, 6), "m_si"), _arr(M_ii, (6, 6), "M_ii")]
        _call("gmss_spacecraft_create", S, *(_ptr(x) for x in a),
              ctypes.byref(self._h))

    @classmethod
    def from_job(cls, job_path, session=None):
        """The new spacecraft a job file delivers."""
        h = c_void_p()
        _call("gmss_spacecraft_from_job", _session_handle(session),
              str(job_path).encode(), ctypes.byref(h))
        return cls(None, None, None, None, _handle=h)

    def arrays(self):
        """dict omega_s, xi_s, m_si, M_ii."""
        S, sh = c_size_t(), c_int()
        _call("gmss_spacecraft_info", self.handle, ctypes.byref(S),
              ctypes.byref(sh))
        S = S.value
        out = {"omega_s": np.empty(S), "xi_s": np.empty(S),
               "m_si": np.empty((S, 6)), "M_ii": np.empty((6, 6))}
        _call("gmss_spacecraft_copy", self.handle, 6 * S,
              *(_ptr(out[k]) for k in ("omega_s", "xi_s", "m_si", "M_ii")))
        return out

    def _S(self):
        S = c_size_t()
        _call("gmss_spacecraft_info", self.handle, ctypes.byref(S), None)
        return S.value

    def set_shapes(self, grid, shapes):
        """Recovery rows of a spacecraft from arrays: the mode shapes at
        unit modal mass (the normalisation of m_si) at grid ids `grid`
        (npoint,) ascending, shapes (S, npoint, 6) T1..R3.  Before any
        stage uses the spacecraft; gives grid bounds and their exact
        peaks."""
        g = np.ascontiguousarray(grid, dtype=np.int32).ravel()
        a = _arr(shapes, (self._S(), g.size, 6), "shapes")
        _call("gmss_spacecraft_set_shapes", self.handle, g.size, _ptr(g),
              _ptr(a))
        return self

    def add_elements(self, etype, components, eid, values, sub=None):
        """One element block: element type ("CBAR"), component names, ids
        eid (nitem,), sub-locations sub (nitem,) or None (all 0) and the
        modal forces at unit modal mass values (S, nitem, ncomp).  Gives
        member-load bounds and their exact peaks."""
        comps = [str(c).encode() for c in components]
        e = np.ascontiguousarray(eid, dtype=np.int32).ravel()
        sb = None if sub is None else _i32(sub, e.size, "sub")
        a = _arr(values, (self._S(), e.size, len(comps)), "values")
        names = (c_char_p * max(len(comps), 1))(*comps)
        _call("gmss_spacecraft_add_elements", self.handle,
              str(etype).encode(), len(comps), names, e.size, _ptr(e),
              _ptr(sb), _ptr(a))
        return self

    @classmethod
    def craig_bampton(cls, K, M, bset, disp_otm, disp_grid, disp_comp,
                      force_otm=None, force_eid=None, force_type=None,
                      force_comp=None, accel_otm=None, accel_grid=None,
                      accel_comp=None, keep_modes=0, xi_s=None, zeta=0.0,
                      components=None):
        """A Craig-Bampton spacecraft from arrays (gmss_spacecraft_create_cb;
        doc/craig-bampton.md): what a job's spacecraft_cb_k / _m / _bset and
        spacecraft_otm_* give, computed by the job's own CB route, so equal
        arrays give the job's numbers bitwise.

        K, M (n, n): the CB stiffness and mass (KAA / MAA); bset: the 6
        0-based rows of the b-set, the interface grid's T1..R3 in order
        (numpy / pyYeti indexing); disp_otm (p, n) the
        displacement OTM (MUG1 / pyYeti DTM) with disp_grid (p,) and
        disp_comp (p,) (1..6, 0 for a scalar point); force_otm (pf, n) the
        element force OTM (MEF1 / pyYeti LTM) with force_eid (pf,),
        force_type (pf strings, "CBAR") and force_comp (pf strings,
        "BM1A"); accel_otm (pa, n) an acceleration OTM (pyYeti ATM) with
        accel_grid / accel_comp.  keep_modes: the N lowest CB modes kept
        as modes (0 all; every mode is in LTM_static / DTM_static);
        xi_s: the kept modes' damping (S,) or None for zeta on every mode;
        components: the interface components ("123456", None all).  The
        spacecraft has its shapes, element blocks, phi_R and truncation
        data (:meth:`rows`, :meth:`truncation`)."""
        Ka = np.ascontiguousarray(K, dtype=np.float64)
        n = Ka.shape[0] if Ka.ndim == 2 else -1
        Ka = _arr(Ka, (n, n), "K")
        Ma = _arr(M, (n, n), "M")
        b = np.ascontiguousarray(bset, dtype=np.int32).ravel()
        keep = []  # every array the spec points to lives until the call
        sp = _CBSpec()
        sp.struct_size = ctypes.sizeof(_CBSpec)
        sp.n = n
        sp.K, sp.M = _ptr(Ka), _ptr(Ma)
        sp.nb, sp.bset = b.size, _ptr(b)
        sp.components = None if components is None else \
            str(components).encode()
        sp.keep_modes = int(keep_modes)
        nq = n - b.size
        S = keep_modes if 0 < keep_modes < nq else nq
        if xi_s is not None:
            x = _arr(xi_s, (S,), "xi_s")
            keep.append(x)
            sp.xi_s = _ptr(x)
        sp.zeta = float(zeta)

        def otm(v, what):
            a = np.ascontiguousarray(v, dtype=np.float64)
            if a.ndim != 2 or a.shape[1] != n:
                raise ValueError(f"gmss: {what} has shape {a.shape}, "
                                 f"expected (rows, {n})")
            keep.append(a)
            return a

        d = otm(disp_otm, "disp_otm")
        dg = _i32(disp_grid, d.shape[0], "disp_grid")
        dc = _i32(disp_comp, d.shape[0], "disp_comp")
        keep += [dg, dc]
        sp.ndisp, sp.disp_otm = d.shape[0], _ptr(d)
        sp.disp_grid, sp.disp_comp = _ptr(dg), _ptr(dc)
        if accel_otm is not None:
            a = otm(accel_otm, "accel_otm")
            ag = _i32(accel_grid, a.shape[0], "accel_grid")
            ac = _i32(accel_comp, a.shape[0], "accel_comp")
            keep += [ag, ac]
            sp.naccel, sp.accel_otm = a.shape[0], _ptr(a)
            sp.accel_grid, sp.accel_comp = _ptr(ag), _ptr(ac)
        if force_otm is not None:
            f = otm(force_otm, "force_otm")
            pf = f.shape[0]
            fe = _i32(force_eid, pf, "force_eid")
            ft = [str(t).encode() for t in force_type]
            fc = [str(c).encode() for c in force_comp]
            if len(ft) != pf or len(fc) != pf:
                raise ValueError(f"gmss: force_type / force_comp need {pf} "
                                 f"entries, got {len(ft)} / {len(fc)}")
            tp = (c_char_p * max(pf, 1))(*ft)
            cp = (c_char_p * max(pf, 1))(*fc)
            keep += [fe, tp, cp]
            sp.nforce, sp.force_otm = pf, _ptr(f)
            sp.force_eid = _ptr(fe)
            sp.force_type = ctypes.cast(tp, c_void_p)
            sp.force_comp = ctypes.cast(cp, c_void_p)
        h = c_void_p()
        _call("gmss_spacecraft_create_cb", ctypes.byref(sp), ctypes.byref(h))
        return cls(None, None, None, None, _handle=h)

    def set_truncation(self, phi_R=None, dtm_static=None, ltm_static=None,
                       components=None):
        """Truncation data of a spacecraft from arrays (method §1.4, §8),
        after :meth:`set_shapes` (and :meth:`add_elements` for LTM_static):
        with them, [bounds] truncation = on (the default) corrects its
        member-load and grid bounds as a job's spacecraft with an LTM run
        and geometry is.  phi_R (npoint, 6, 6): the rigid-body motion of
        each point for unit interface motions; dtm_static (npoint, 6, ni):
        the static displacements under unit interface accelerations;
        ltm_static: a list, per element block, of (ni, nitem, ncomp)
        arrays or None (that block uncorrected); components: the
        interface components of the arrays ("123456", None all; ni their
        number)."""
        np_, ne = c_size_t(), c_size_t()
        _call("gmss_spacecraft_rows_info", self.handle, ctypes.byref(np_),
              ctypes.byref(ne))
        ni = 6 if components is None else len(str(components))
        pr = None if phi_R is None else _arr(phi_R, (np_.value, 6, 6),
                                             "phi_R")
        dt = None if dtm_static is None else _arr(
            dtm_static, (np_.value, 6, ni), "dtm_static")
        _call("gmss_spacecraft_set_truncation", self.handle,
              None if components is None else str(components).encode(),
              _ptr(pr), _ptr(dt))
        blocks = self.rows()["elements"] if ltm_static is not None else []
        for b, v in enumerate(ltm_static or []):
            if v is None:
                continue
            if b >= len(blocks):
                raise ValueError(f"gmss: ltm_static has {len(ltm_static)} "
                                 f"blocks, the spacecraft {len(blocks)}")
            eb = blocks[b]
            a = _arr(v, (ni, len(eb.eid), len(eb.components)),
                     f"ltm_static[{b}]")
            _call("gmss_spacecraft_set_ltm_static", self.handle, b, _ptr(a))
        return self

    def truncation(self):
        """The truncation data a spacecraft holds (from arrays, a job or a
        CB model): dict phi_R (npoint, 6, 6) or None, dtm_static
        (npoint, 6, ni) or None, ltm_static (a list per element block of
        (ni, nitem, ncomp) or None) and ni."""
        hp, hd, nl, ni = c_int(), c_int(), c_size_t(), c_size_t()
        _call("gmss_spacecraft_truncation_info", self.handle,
              ctypes.byref(hp), ctypes.byref(hd), ctypes.byref(nl),
              ctypes.byref(ni))
        rows = self.rows()
        npt = 0 if rows["grid"] is None else rows["grid"].size
        ni = ni.value
        out = {"phi_R": None, "dtm_static": None, "ltm_static": [],
               "ni": ni}
        if hp.value:
            out["phi_R"] = np.empty((npt, 6, 6))
        if hd.value:
            out["dtm_static"] = np.empty((npt, 6, ni))
        if hp.value or hd.value:
            pr, dt = out["phi_R"], out["dtm_static"]
            _call("gmss_spacecraft_truncation_copy", self.handle,
                  0 if pr is None else pr.size, _ptr(pr),
                  0 if dt is None else dt.size, _ptr(dt))
        for b, eb in enumerate(rows["elements"]):
            a = np.empty((ni, len(eb.eid), len(eb.components)))
            st = lib.gmss_spacecraft_ltm_static_copy(self.handle, b, a.size,
                                                     _ptr(a))
            if st not in (0, _E_NOTFOUND):
                check(st, "gmss_spacecraft_ltm_static_copy")
            out["ltm_static"].append(a if st == 0 else None)
        return out

    def rows(self):
        """The recovery rows (from a job: its modes file's, at unit modal
        mass): dict grid (npoint,) and shapes (S, npoint, 6) (None without
        shapes) and elements, a list of :class:`gmss.ElementBlock` (values
        (S, nitem, ncomp))."""
        S = self._S()
        np_, ne = c_size_t(), c_size_t()
        _call("gmss_spacecraft_rows_info", self.handle, ctypes.byref(np_),
              ctypes.byref(ne))
        out = {"grid": None, "shapes": None, "elements": []}
        if np_.value:
            g = np.empty(np_.value, dtype=np.int32)
            sh = np.empty((S, np_.value, 6))
            _call("gmss_spacecraft_shapes_copy", self.handle, g.size, _ptr(g),
                  sh.size, _ptr(sh))
            out["grid"], out["shapes"] = g, sh
        for b in range(ne.value):
            et, nc, ni = c_char_p(), c_int32(), c_int64()
            _call("gmss_spacecraft_elem_info", self.handle, b,
                  ctypes.byref(et), ctypes.byref(nc), ctypes.byref(ni))
            comps = []
            for c in range(nc.value):
                nm = c_char_p()
                _call("gmss_spacecraft_elem_component", self.handle, b, c,
                      ctypes.byref(nm))
                comps.append(text(nm.value))
            eid = np.empty(ni.value, dtype=np.int32)
            sub = np.empty(ni.value, dtype=np.int32)
            v = np.empty((S, ni.value, nc.value))
            _call("gmss_spacecraft_elem_copy", self.handle, b, eid.size,
                  _ptr(eid), _ptr(sub), v.size, _ptr(v))
            out["elements"].append(ElementBlock(None, text(et.value), "force",
                                                comps, eid, sub, v))
        return out


class Recovery(_Object):
    """Appendix C result: omega (L,) rad/s, xi (L,), psi (L, 6) the
    interface shapes [C-11], nroot, ortho_mass, ortho_stiff."""

    _DESTROY = "gmss_recovery_destroy"

    def __init__(self, handle):
        super().__init__()
        self._h = handle
        L, nr, om, os_ = c_size_t(), c_size_t(), c_double(), c_double()
        _call("gmss_recovery_info", handle, ctypes.byref(L),
              ctypes.byref(nr), ctypes.byref(om), ctypes.byref(os_))
        L = L.value
        self.nroot, self.ortho_mass, self.ortho_stiff = (nr.value, om.value,
                                                         os_.value)
        self.omega, self.xi, self.psi = (np.empty(L), np.empty(L),
                                         np.empty((L, 6)))
        _call("gmss_recovery_copy", handle, 6 * L, _ptr(self.omega),
              _ptr(self.xi), _ptr(self.psi))

    @property
    def freq_hz(self):
        """omega / 2 pi."""
        return self.omega / (2 * np.pi)


class Accelerations(_Object):
    """Modal accelerations of the recovered modes: qdd (nt, L), dt, start
    (0 rest, 1 quasi-static initial state)."""

    _DESTROY = "gmss_accels_destroy"

    def __init__(self, handle):
        super().__init__()
        self._h = handle
        nt, L, dt, st = c_size_t(), c_size_t(), c_double(), c_int()
        _call("gmss_accels_info", handle, ctypes.byref(nt), ctypes.byref(L),
              ctypes.byref(dt), ctypes.byref(st))
        self.dt, self.start = dt.value, st.value
        self.qdd = np.empty((nt.value, L.value))
        _call("gmss_accels_copy", handle, self.qdd.size, _ptr(self.qdd))


class Spectra(_Object):
    """The v0 table of gmss srs: table (L, ncol), columns (names)."""

    _DESTROY = "gmss_spectra_destroy"

    def __init__(self, handle):
        super().__init__()
        self._h = handle
        nr, nc = c_size_t(), c_size_t()
        _call("gmss_spectra_info", handle, ctypes.byref(nr), ctypes.byref(nc))
        self.columns = []
        for j in range(nc.value):
            nm = c_char_p()
            _call("gmss_spectra_column", handle, j, ctypes.byref(nm))
            self.columns.append(text(nm.value))
        self.table = np.empty((nr.value, nc.value))
        _call("gmss_spectra_copy", handle, self.table.size, _ptr(self.table))

    def __getitem__(self, name):
        """A column by name, e.g. spectra["v0"]."""
        return self.table[:, self.columns.index(name)]


class Bounds(_Object):
    """Bounds of one event: q_s (ncase, S), cases (dicts form, lv, sc,
    tuning, alpha), iface (ncase, 3, 6): interface force bound, modal
    part, residual-mass part."""

    _DESTROY = "gmss_bounds_destroy"

    def __init__(self, handle):
        super().__init__()
        self._h = handle
        nc, S, L = c_size_t(), c_size_t(), c_size_t()
        _call("gmss_bounds_info", handle, ctypes.byref(nc), ctypes.byref(S),
              ctypes.byref(L))
        n, S = nc.value, S.value
        self.q_s = np.empty((n, S))
        self.iface = np.full((n, 3, 6), np.nan)
        self.cases = []
        for k in range(n):
            s = [c_char_p() for _ in range(4)]
            a = c_double()
            _call("gmss_bounds_case", handle, k, *(ctypes.byref(x) for x in s),
                  ctypes.byref(a))
            self.cases.append({"form": text(s[0].value),
                               "lv": text(s[1].value),
                               "sc": text(s[2].value),
                               "tuning": text(s[3].value), "alpha": a.value})
            row = self.q_s[k]
            _call("gmss_bounds_qs_copy", handle, k, S, _ptr(row))
            f = self.iface[k]
            lib.gmss_bounds_iface_copy(handle, k, _ptr(f[0]), _ptr(f[1]),
                                       _ptr(f[2]))

    @property
    def result_sets(self):
        """The member-load and grid bounds of every case, as the job writes
        them (one :class:`gmss.ResultSet` a case: subcase, grids
        :class:`gmss.GridResult` with values (npoint, 6), elements
        :class:`gmss.ElementBlock` with values (nitem, ncomp), NaN where a
        component has no bound).  Empty for a spacecraft from arrays
        without recovery rows.  Point kinds, titles and element tables are
        not held by the stage (None / "")."""
        out = []
        for k in range(len(self.cases)):
            sc, ng, ne = c_int32(), c_size_t(), c_size_t()
            _call("gmss_bounds_resultset", self.handle, k, ctypes.byref(sc),
                  ctypes.byref(ng), ctypes.byref(ne))
            grids, elems = [], []
            for g in range(ng.value):
                q, n = c_int32(), c_size_t()
                _call("gmss_bounds_grid_info", self.handle, k, g,
                      ctypes.byref(q), ctypes.byref(n))
                ids = np.empty(n.value, dtype=np.int32)
                v = np.empty((n.value, 6))
                _call("gmss_bounds_grid_copy", self.handle, k, g, ids.size,
                      _ptr(ids), v.size, _ptr(v))
                grids.append(GridResult(QUANTITIES.get(q.value, q.value),
                                        ids, None, v))
            for b in range(ne.value):
                et, nc, ni = c_char_p(), c_int32(), c_int64()
                _call("gmss_bounds_elem_info", self.handle, k, b,
                      ctypes.byref(et), ctypes.byref(nc), ctypes.byref(ni))
                comps = []
                for c in range(nc.value):
                    nm = c_char_p()
                    _call("gmss_bounds_elem_component", self.handle, k, b, c,
                          ctypes.byref(nm))
                    comps.append(text(nm.value))
                eid = np.empty(ni.value, dtype=np.int32)
                sub = np.empty(ni.value, dtype=np.int32)
                v = np.empty((ni.value, nc.value))
                _call("gmss_bounds_elem_copy", self.handle, k, b, eid.size,
                      _ptr(eid), _ptr(sub), v.size, _ptr(v))
                elems.append(ElementBlock(None, text(et.value), None, comps,
                                          eid, sub, v))
            out.append(ResultSet(sc.value, "", "", "", grids, elems))
        return out


#: kinds of the output rows of a :class:`Verification` (GMSS_ITEM_*)
ITEM_KINDS = {1: "member", 2: "displacement", 3: "acceleration",
              4: "interface_force"}


class Verification(_Object):
    """The exact coupled transient of a bound's inputs (`gmss verify`'s
    peaks, bit for bit): peak_q (S,) max |q_s(t)|, iface_accel (6,) the
    interface acceleration peaks T1..R3 (0 outside the interface), qs_ratio
    (ncase, S) Q_s / peak (NaN for a mode at rest); the output rows
    (members, grid displacements and accelerations, interface force):
    kind (nrow,) names ("member", ...), id, sub (int32), etype and
    component (names), peak (nrow,); bound and ratio (ncase, nrow) (NaN
    where a case has no bound or the peak is 0); by_response_floor
    (ncase, nrow) and by_massive_floor (ncase, S) bool: the bounds set by
    the response floor or the massive-mode floor, whose ratio is >= 1 by
    construction (the floors integrate the same coupled transient; the
    others are the rule's own bound, the independent check;
    doc/verification.md)."""

    _DESTROY = "gmss_verification_destroy"

    def __init__(self, handle):
        super().__init__()
        self._h = handle
        S, nr, nc = c_size_t(), c_size_t(), c_size_t()
        _call("gmss_verification_info", handle, ctypes.byref(S),
              ctypes.byref(nr), ctypes.byref(nc))
        S, nr, nc = S.value, nr.value, nc.value
        self.peak_q, self.iface_accel = np.empty(S), np.empty(6)
        _call("gmss_verification_peaks_copy", handle, S, _ptr(self.peak_q),
              _ptr(self.iface_accel))
        self.qs_ratio = np.empty((nc, S))
        for k in range(nc):
            _call("gmss_verification_qs_ratio_copy", handle, k, S,
                  _ptr(self.qs_ratio[k]))
        kind = np.empty(nr, dtype=np.int32)
        self.id = np.empty(nr, dtype=np.int32)
        self.sub = np.empty(nr, dtype=np.int32)
        self.peak = np.empty(nr)
        _call("gmss_verification_rows_copy", handle, nr, _ptr(kind),
              _ptr(self.id), _ptr(self.sub), _ptr(self.peak))
        self.kind = [ITEM_KINDS.get(int(x), int(x)) for x in kind]
        self.etype, self.component = [], []
        for j in range(nr):
            et, cn = c_char_p(), c_char_p()
            _call("gmss_verification_row_label", handle, j, ctypes.byref(et),
                  ctypes.byref(cn))
            self.etype.append(text(et.value))
            self.component.append(text(cn.value))
        self.bound, self.ratio = np.empty((nc, nr)), np.empty((nc, nr))
        for k in range(nc):
            _call("gmss_verification_rows_case_copy", handle, k, nr,
                  _ptr(self.bound[k]), _ptr(self.ratio[k]))
        fr = np.zeros((nc, nr), dtype=np.int32)
        fm = np.zeros((nc, S), dtype=np.int32)
        for k in range(nc):
            _call("gmss_verification_floors_copy", handle, k, nr,
                  _ptr(fr[k]), S, _ptr(fm[k]))
        self.by_response_floor = fr.astype(bool)
        self.by_massive_floor = fm.astype(bool)


def _stage(name, cls, session, *args):
    h = c_void_p()
    _call(name, _session_handle(session),
          *(None if a is None else a.handle for a in args), ctypes.byref(h))
    return cls(h)


def recover(lv, options=None, session=None):
    """Appendix C recovery of the LV + M0 modes (:class:`Recovery`)."""
    return _stage("gmss_recover", Recovery, session, lv, options)


def accelerations(recovery, history, options=None, session=None):
    """Modal accelerations of the recovered modes for one event
    (:class:`Accelerations`)."""
    return _stage("gmss_accelerations", Accelerations, session, recovery,
                  history, options)


def spectra(accels, spacecraft, options=None, session=None):
    """v0 of every LV mode from its shock spectrum (:class:`Spectra`)."""
    return _stage("gmss_srs", Spectra, session, accels, spacecraft, options)


def bound(accels, spacecraft, options=None, session=None):
    """Bounds of the spacecraft's modal responses per case
    (:class:`Bounds`)."""
    return _stage("gmss_bound", Bounds, session, accels, spacecraft, options)


def verify(bounds, session=None):
    """The exact coupled transient of the bound's own inputs (its
    accelerations, spacecraft and options) against its bounds
    (:class:`Verification`; method §9, `gmss verify`)."""
    return _stage("gmss_verify", Verification, session, bounds)
