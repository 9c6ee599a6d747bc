"""The analysis chain: sample, demo, run a job, convert, shock spectra."""

import ctypes
import json
import os

from . import _lib
from .session import RUN_STOP, Session

__all__ = ["sample_write", "demo", "run_job", "convert", "srs", "SRS_TYPES"]

#: gmss_srs_type values by name (gmss srs --type).
SRS_TYPES = {"pseudo": 0, "abs": 1, "rel": 2}


def _session(session, **params):
    """(session, owned): the caller's, or a private one."""
    if session is None:
        return Session(**params), True
    for k, v in params.items():
        session.set_param(k, v)
    return session, False


def _summary(p):
    return json.loads(_lib.text(p.value)) if p.value else None


def _run(name, session, path, params):
    s, own = _session(session, **params)
    summary = ctypes.c_char_p()
    try:
        try:
            s._call(name, s.handle, os.fsencode(path), ctypes.byref(summary))
        except Exception as exc:
            # the summary is set when the chain fails part way too
            exc.summary = _summary(summary)
            raise
        return _summary(summary)
    finally:
        if own:
            s.close()


def sample_write(directory, session=None, variant=None):
    """Write the built-in sample problem's files into the existing
    `directory` (samples/README.md).  `variant` is a name of
    :data:`gmss.session.SAMPLE_VARIANTS` or its number."""
    params = {} if variant is None else {"sample_variant": variant}
    s, own = _session(session, **params)
    try:
        s._call("gmss_sample_write", s.handle, os.fsencode(directory))
    finally:
        if own:
            s.close()


def demo(directory, session=None, variant=None):
    """Write the sample problem and its job (sample.ini) into the existing
    `directory`, run it with the exact-transient verification, and return
    the JSON summary as a dict (the 'reference' and 'ratio_to_transient'
    entries compare with the sample's direct solution)."""
    params = {} if variant is None else {"sample_variant": variant}
    return _run("gmss_demo", session, directory, params)


def run_job(job_path, session=None, verify=None, stop=None):
    """Run the INI job file `job_path` (doc/job-file.md) and return the
    JSON summary as a dict.  `verify` (bool) adds the exact coupled
    transient; `stop` is how far the chain goes: 'all' (default),
    'recovery', 'bounds' or 'srs' (gmss recover / bound / srs).  These set
    the session's parameters (they stay set on a session passed in).  A
    failure raises a :class:`gmss.GmssError` subclass whose ``summary``
    attribute holds the partial summary (or None)."""
    params = {}
    if verify is not None:
        params["verify"] = int(bool(verify))
    if stop is not None:
        params["run_stop"] = RUN_STOP[stop] if isinstance(stop, str) else stop
    return _run("gmss_run_job", session, job_path, params)


def convert(src, dst, force=False, session=None):
    """Convert the mode sets (or, for a file of bounds, the result sets) of
    `src` into `dst`, whose extension names the format (.op2, .h5/.hdf5,
    .pch/.punch).  An existing `dst` is replaced only with force."""
    s, own = _session(session)
    try:
        s._call("gmss_convert", s.handle, os.fsencode(src), os.fsencode(dst),
                int(bool(force)))
    finally:
        if own:
            s.close()


def srs(src, dst, type="pseudo", damping=None, q=None, fmin=1.0,
        fmax=1000.0, npoints=0, octave=12, pad=False, force=False,
        session=None):
    """Shock response spectra of every column of the time-history CSV
    `src`, written to the CSV `dst` (gmss_srs_csv, doc/srs.md).

    type: 'pseudo', 'abs' or 'rel'; damping (critical ratio) or q
    (Q = 1/(2 damping)), default Q = 10; frequencies fmin..fmax Hz, either
    `npoints` log-spaced (npoints > 0) or 1/`octave` octave (npoints 0);
    pad: one period of fmin of zeros after the record.  Returns `dst`
    read back as a :class:`gmss.File`'s first series (frequency column
    first)."""
    if damping is None:
        damping = 0.5 / q if q is not None else 0.05
    elif q is not None:
        raise ValueError("gmss.srs: give damping or q, not both")
    spec = _lib.SrsSpec()
    spec.struct_size = ctypes.sizeof(_lib.SrsSpec)
    try:
        spec.type = SRS_TYPES[type] if isinstance(type, str) else int(type)
    except KeyError:
        raise ValueError(f"gmss.srs: type {type!r} is not one of "
                         f"{', '.join(SRS_TYPES)}") from None
    spec.damping = float(damping)
    spec.fmin_hz, spec.fmax_hz = float(fmin), float(fmax)
    spec.npoints, spec.octave = int(npoints), int(octave)
    spec.pad, spec.force = int(bool(pad)), int(bool(force))
    s, own = _session(session)
    try:
        s._call("gmss_srs_csv", s.handle, os.fsencode(src), os.fsencode(dst),
                ctypes.byref(spec))
    finally:
        if own:
            s.close()
    from .file import File
    with File(dst) as f:
        return f.series[0]
