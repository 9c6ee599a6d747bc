"""gmss -- generalized modal shock spectra bounds from Python.

A ctypes binding of libgmss.so.1 (the library's stable C ABI, gmss.h):
read NASTRAN OP2 / punch / MSC-HDF5 / OP4 / CSV files into numpy arrays,
run the analysis chain (Appendix C recovery, shock spectra, bounds,
verification) from job files, and read the bound result sets back.

    import gmss
    gmss.demo("/tmp/d")                      # sample files + a run
    with gmss.File("/tmp/d/newsc_modes.op2") as f:
        modes = f.modes()                    # structured array
        phi = f.shapes()                     # (nmode, npoint, 6) float64
    summary = gmss.run_job("/tmp/d/sample.ini")
    for rs in gmss.File("/tmp/d/gmss_sample.op2").result_sets:
        print(rs.subtitle, rs.grid("acceleration").values.max())

The library is loaded by soname (libgmss.so.1) or from $GMSS_LIBRARY.
The analysis also runs stage by stage on numpy arrays (gmss.LVModes,
gmss.History, gmss.Spacecraft; gmss.recover, gmss.accelerations,
gmss.spectra, gmss.bound, gmss.verify: the job runner's own functions,
doc/stages.md).
Errors raise :class:`GmssError` subclasses carrying gmss's message.
See doc/python.md.
"""

from ._lib import lib as _clib, library_path, text as _text
from .errors import (ArgumentError, CancelledError, FormatError, GmssError,
                     GmssIOError, InternalError, LimitError, NoMemoryError,
                     NotFoundError, NumericError, StateError,
                     UnsupportedError)
from .session import LOG_NOTICE, PARAMS, Session, logger
from .file import (CSCMatrix, ElementBlock, File, FileFormat, GridResult,
                   ResultSet, Series, Table, read)
from .analysis import convert, demo, run_job, sample_write, srs
from .stages import (Accelerations, Bounds, History, LVModes, Options,
                     Recovery, Spacecraft, Spectra, Verification,
                     accelerations, bound, recover, spectra, verify)

__all__ = [
    "File", "read", "Session", "run_job", "demo", "convert", "srs",
    "sample_write", "version", "library_version", "GmssError",
    "ArgumentError", "GmssIOError", "FormatError", "UnsupportedError",
    "NoMemoryError", "LimitError", "NumericError", "NotFoundError",
    "StateError", "CancelledError", "InternalError", "FileFormat", "Table",
    "ElementBlock", "GridResult", "ResultSet", "Series", "CSCMatrix",
    "PARAMS", "LOG_NOTICE", "logger", "library_path",
    # the analysis as stages (issue 18; doc/stages.md)
    "Options", "LVModes", "History", "Spacecraft", "Recovery",
    "Accelerations", "Spectra", "Bounds", "Verification", "recover",
    "accelerations", "spectra", "bound", "verify",
]

#: Version of this package (the gmss release it was built with).
__version__ = "0.1.0"


def library_version():
    """Version string of the loaded libgmss (e.g. "0.1.0")."""
    return _text(_clib.gmss_version_string())


version = library_version
