"""Reading NASTRAN result and matrix files into numpy arrays."""

import ctypes
from collections import namedtuple
from ctypes import byref, c_char_p, c_double, c_int, c_int32, c_int64, c_size_t

import numpy as np

from . import _lib
from ._lib import lib
from .session import Session

__all__ = ["File", "FileFormat", "Table", "ElementBlock", "GridResult",
           "ResultSet", "Series", "CSCMatrix", "read"]

try:  # optional: matrices as scipy.sparse when scipy is there
    import scipy.sparse as _sparse
except ImportError:  # pragma: no cover - Debian's python3-scipy absent
    _sparse = None

FileFormat = namedtuple("FileFormat",
                        "format variant big_endian word_bytes")
FileFormat.__doc__ = """What kind of file it was: format ("op2", "punch",
"hdf5", "op4", "csv"), variant ("MSC", "NX", "text", ...), big_endian (1,
0, -1 not applicable), word_bytes (4, 8, 0 not applicable)."""

Table = namedtuple("Table", "name offset size what")
Table.__doc__ = """Inventory entry: name, byte offset (-1 not meaningful),
size in bytes (-1 unknown), description."""

GridResult = namedtuple("GridResult", "quantity ids kinds values")
GridResult.__doc__ = """A grid quantity of a result set: quantity
("displacement", "velocity", "acceleration", "spc_force": the interface
force bounds), point ids and kinds
(int32 arrays, ascending ids), values float64 (npoint, 6) T1 T2 T3 R1 R2 R3
in each point's output system."""

Series = namedtuple("Series", "name columns data")
Series.__doc__ = """A numeric table (CSV time history): name, column names,
data float64 (nrow, ncol)."""

#: numpy dtypes of the tables File returns
MODE_DTYPE = np.dtype([("id", "i4"), ("eigenvalue", "f8"), ("radians", "f8"),
                       ("cycles", "f8"), ("genmass", "f8")])
POINT_DTYPE = np.dtype([("id", "i4"), ("kind", "i4"), ("cd", "i4")])
GRID_DTYPE = np.dtype([("id", "i4"), ("cp", "i4"), ("cd", "i4"),
                       ("x", "f8", (3,))])

QUANTITIES = {1: "displacement", 2: "velocity", 3: "acceleration",
              4: "spc_force"}
RESULT_KINDS = {1: "force", 2: "stress", 3: "strain"}
COMPONENTS = ("T1", "T2", "T3", "R1", "R2", "R3")


class ElementBlock:
    """An element-result block: per-mode element results of a mode set
    (values (nmode, nitem, ncomp)) or the bounds of a result set (values
    (nitem, ncomp); NaN for a component without a bound).

    Attributes: table, etype, kind ("force", "stress", "strain"),
    components (names, file order), eid and sub (int32 (nitem,): element
    id and sub-location of each row), values (float64).
    """

    __slots__ = ("table", "etype", "kind", "components", "eid", "sub",
                 "values")

    def __init__(self, table, etype, kind, components, eid, sub, values):
        self.table, self.etype, self.kind = table, etype, kind
        self.components, self.eid, self.sub = components, eid, sub
        self.values = values

    def __repr__(self):
        return (f"ElementBlock({self.table!r}, {self.etype!r}, {self.kind}, "
                f"{len(self.components)} components, values "
                f"{self.values.shape})")

    def column(self, name):
        """The values of component `name` (the last axis selected)."""
        return self.values[..., self.components.index(name)]


class ResultSet:
    """One result set (static subcase; a bound case of the files gmss
    writes): subcase, title, subtitle, label, grids (list of
    :class:`GridResult`), elements (list of :class:`ElementBlock`)."""

    __slots__ = ("subcase", "title", "subtitle", "label", "grids",
                 "elements")

    def __init__(self, subcase, title, subtitle, label, grids, elements):
        self.subcase, self.title, self.subtitle = subcase, title, subtitle
        self.label, self.grids, self.elements = label, grids, elements

    def grid(self, quantity):
        """The :class:`GridResult` of `quantity` ("displacement",
        "acceleration", ...); KeyError when the set has none."""
        for g in self.grids:
            if g.quantity == quantity:
                return g
        raise KeyError(f"result set {self.subcase} has no {quantity} "
                       f"(it has {', '.join(g.quantity for g in self.grids)})")

    def __repr__(self):
        return (f"ResultSet({self.subcase}, {self.title!r}, "
                f"{self.subtitle!r}, {len(self.grids)} grid quantities, "
                f"{len(self.elements)} element blocks)")


class CSCMatrix:
    """A matrix in compressed sparse column form, when scipy is absent:
    shape, indptr (int64), indices (int32, 0-based rows), data (float64),
    name, form (NASTRAN form 1 square, 2 rectangular, 6 symmetric)."""

    def __init__(self, name, form, shape, indptr, indices, data):
        self.name, self.form, self.shape = name, form, shape
        self.indptr, self.indices, self.data = indptr, indices, data

    def toarray(self):
        """The dense (nrow, ncol) array."""
        a = np.zeros(self.shape)
        for j in range(self.shape[1]):
            lo, hi = self.indptr[j], self.indptr[j + 1]
            a[self.indices[lo:hi], j] = self.data[lo:hi]
        return a


def _ptr(a):
    return a.ctypes.data_as(ctypes.c_void_p)


def _copy_borrowed(ptr, n, ctype, dtype):
    """A numpy copy of n values at a borrowed pointer (n may be 0)."""
    if n == 0 or not ptr:
        return np.empty(0, dtype)
    return np.ctypeslib.as_array(ctypes.cast(ptr, ctypes.POINTER(ctype)),
                                 (n,)).astype(dtype, copy=True)


class File(_lib.Handle):
    """What one input file held: mode sets by subcase, element results,
    result sets, grids, matrices, time-history tables.

    ``File(path, session=None, **read_options)`` reads the file (OP2,
    punch, MSC-HDF5, OP4 or CSV, detected from the content).  Read options
    are the session's read parameters by name without the ``read_`` prefix:
    ``subcase`` (only this subcase), ``shapes``, ``elements``,
    ``matrices``, ``inventory`` (booleans); they are set on the session for
    this read only.  Without a session a private one is used (messages to
    the ``gmss`` logger).

    Arrays are returned as numpy arrays the package allocates; the bulk
    ones (:meth:`shapes`, element results, result sets) are written by the
    library straight into them (one copy, from the file object's memory).
    Every failure raises a :class:`gmss.GmssError` subclass carrying the
    library's message.  ``subcase=0`` in the methods means the first
    subcase of the file.
    """

    def __init__(self, path, session=None, **read_options):
        own = session is None
        s = Session() if own else session
        saved = {}
        try:
            for k, v in read_options.items():
                key = "read_" + k
                saved[key] = s.get_param(key)
                s.set_param(key, int(v))
            h = ctypes.c_void_p()
            s._call("gmss_file_read", s.handle, str(path).encode(), byref(h))
        finally:
            for k, v in saved.items():
                s.set_param(k, v)
            if own:
                s.close()
        self._h = h
        self.path = str(path)

    _DESTROY = "gmss_file_destroy"

    def _closed(self):
        return f"gmss: {self.path}: the file is closed"

    def _count(self, name, *args):
        n = c_size_t()
        _lib.call(name, self.handle, *args, byref(n))
        return n.value

    # -- what the file is
    @property
    def format(self):
        """:class:`FileFormat` of the file."""
        f, v = c_char_p(), c_char_p()
        be, wb = c_int(), c_int()
        _lib.call("gmss_file_format", self.handle, byref(f), byref(v),
                  byref(be), byref(wb))
        return FileFormat(_lib.text(f.value), _lib.text(v.value), be.value,
                          wb.value)

    @property
    def tables(self):
        """Inventory: list of :class:`Table`."""
        out = []
        for i in range(self._count("gmss_file_table_count")):
            n, w = c_char_p(), c_char_p()
            off, size = c_int64(), c_int64()
            _lib.call("gmss_file_table", self.handle, i, byref(n), byref(off),
                      byref(size), byref(w))
            out.append(Table(_lib.text(n.value), off.value, size.value,
                             _lib.text(w.value)))
        return out

    @property
    def notices(self):
        """Notices the reader recorded (list of str)."""
        out = []
        for i in range(self._count("gmss_file_notice_count")):
            t = c_char_p()
            _lib.call("gmss_file_notice", self.handle, i, byref(t))
            out.append(_lib.text(t.value))
        return out

    # -- mode sets
    @property
    def subcases(self):
        """Subcase ids holding modes, file order (list of int)."""
        out = []
        for i in range(self._count("gmss_file_subcase_count")):
            sid = c_int32()
            _lib.call("gmss_file_subcase_id", self.handle, i, byref(sid))
            out.append(sid.value)
        return out

    def title(self, subcase=0):
        """Title the file gives a subcase."""
        t = c_char_p()
        _lib.call("gmss_modes_title", self.handle, subcase, byref(t))
        return _lib.text(t.value)

    def nmodes(self, subcase=0):
        """Number of modes of a subcase."""
        return self._count("gmss_modes_count", subcase)

    def npoints(self, subcase=0):
        """Number of points carrying shapes in a subcase."""
        return self._count("gmss_points_count", subcase)

    def modes(self, subcase=0):
        """Mode table: structured array of dtype :data:`MODE_DTYPE` (id,
        eigenvalue (rad/s)^2, radians, cycles (Hz), genmass; NaN where the
        file carries no generalized mass), file order."""
        n = self.nmodes(subcase)
        cols = {k: np.empty(n, MODE_DTYPE[k]) for k in MODE_DTYPE.names}
        _lib.call("gmss_modes_get", self.handle, subcase, n,
                  *(_ptr(cols[k]) for k in MODE_DTYPE.names))
        out = np.empty(n, MODE_DTYPE)
        for k in MODE_DTYPE.names:
            out[k] = cols[k]
        return out

    def points(self, subcase=0):
        """Points of a subcase, ascending id: structured array of dtype
        :data:`POINT_DTYPE` (id; kind 1 grid, 2 scalar, 3 extra, 7 fluid;
        cd, -1 unknown).  The order of the point axis of :meth:`shapes`."""
        n = self.npoints(subcase)
        cols = {k: np.empty(n, np.int32) for k in POINT_DTYPE.names}
        _lib.call("gmss_points_get", self.handle, subcase, n,
                  *(_ptr(cols[k]) for k in POINT_DTYPE.names))
        out = np.empty(n, POINT_DTYPE)
        for k in POINT_DTYPE.names:
            out[k] = cols[k]
        return out

    def shapes(self, subcase=0, modes=None, out=None):
        """Mode shapes as float64 (nmode, npoint, 6): axis 0 the modes of
        :meth:`modes` (file order), axis 1 the points of :meth:`points`,
        axis 2 T1 T2 T3 R1 R2 R3 in each point's output system (scalar
        points: T1, the rest 0).  Values exactly as the file holds them.

        `modes` selects mode positions: a slice with step 1 (e.g.
        ``slice(0, 10)``) or an int (one mode: shape (npoint, 6)).  `out`,
        when given, is a C-contiguous float64 array of the result's shape
        to fill instead of a new one.  One call of the bulk getter
        gmss_shapes_copy writes straight into the array."""
        nmode = self.nmodes(subcase)
        npoint = self.npoints(subcase)
        squeeze = False
        if modes is None:
            first, count = 0, nmode
        elif isinstance(modes, slice):
            first, stop, step = modes.indices(nmode)
            if step != 1:
                raise ValueError("gmss: shapes(modes=...): a slice of step 1")
            count = max(0, stop - first)
        else:
            first, count, squeeze = int(modes), 1, True
            if first < 0:
                first += nmode
            if not 0 <= first < nmode:
                raise IndexError(f"gmss: {self.path}: mode position "
                                 f"{modes} out of range ({nmode} modes)")
        shape = (count, npoint, 6)
        if out is None:
            out = np.empty(shape, np.float64)
        elif (out.dtype != np.float64 or not out.flags.c_contiguous
              or out.size != count * npoint * 6 or not out.flags.writeable):
            raise ValueError(f"gmss: shapes(out=...): need a writeable "
                             f"C-contiguous float64 array of {shape}")
        _lib.call("gmss_shapes_copy", self.handle, subcase, first, count,
                  out.size, _ptr(out))
        if squeeze:
            return out.reshape(npoint, 6)
        return out if out.shape == shape else out.reshape(shape)

    def shape(self, mode_id, point_id, subcase=0):
        """One (mode id, point id) row as float64 (6,), by gmss_shape_get
        (one call per row: use :meth:`shapes` for many)."""
        out = np.empty(6)
        _lib.call("gmss_shape_get", self.handle, subcase, mode_id, point_id,
                  _ptr(out))
        return out

    def point_rows(self, point_id, subcase=0):
        """Every mode's row at point `point_id` (an interface grid's rows)
        as float64 (nmode, 6), by gmss_shape_point_copy."""
        out = np.empty((self.nmodes(subcase), 6))
        _lib.call("gmss_shape_point_copy", self.handle, subcase, point_id,
                  out.size, _ptr(out))
        return out

    def element_results(self, subcase=0):
        """Per-mode element results of a subcase: list of
        :class:`ElementBlock` with values (nmode, nitem, ncomp)."""
        nmode = self.nmodes(subcase)
        out = []
        for b in range(self._count("gmss_elemres_count", subcase)):
            t, e = c_char_p(), c_char_p()
            kind, ncomp, nitem = c_int32(), c_int32(), c_int64()
            _lib.call("gmss_elemres_info", self.handle, subcase, b, byref(t),
                      byref(e), byref(kind), byref(ncomp), byref(nitem))
            comps = []
            for c in range(ncomp.value):
                nm = c_char_p()
                _lib.call("gmss_elemres_component", self.handle, subcase, b,
                          c, byref(nm))
                comps.append(_lib.text(nm.value))
            ni = nitem.value
            eid = np.empty(ni, np.int32)
            sub = np.empty(ni, np.int32)
            val = np.empty((nmode, ni, ncomp.value))
            _lib.call("gmss_elemres_copy", self.handle, subcase, b, ni,
                      _ptr(eid), _ptr(sub), val.size, _ptr(val))
            out.append(ElementBlock(_lib.text(t.value), _lib.text(e.value),
                                    RESULT_KINDS.get(kind.value, kind.value),
                                    comps, eid, sub, val))
        return out

    # -- result sets
    @property
    def result_sets(self):
        """Result sets (static subcases; gmss's bound cases): list of
        :class:`ResultSet` with their arrays and labels."""
        out = []
        for i in range(self._count("gmss_resultset_count")):
            sc = c_int32()
            t, st, lb = c_char_p(), c_char_p(), c_char_p()
            ng, ne = c_size_t(), c_size_t()
            _lib.call("gmss_resultset_info", self.handle, i, byref(sc),
                      byref(t), byref(st), byref(lb), byref(ng), byref(ne))
            grids = []
            for g in range(ng.value):
                q, npt = c_int32(), c_size_t()
                _lib.call("gmss_resultset_grid", self.handle, i, g, byref(q),
                          byref(npt), None)
                n = npt.value
                ids = np.empty(n, np.int32)
                kinds = np.empty(n, np.int32)
                val = np.empty((n, 6))
                _lib.call("gmss_resultset_grid_copy", self.handle, i, g, n,
                          _ptr(ids), _ptr(kinds), val.size, _ptr(val))
                grids.append(GridResult(QUANTITIES.get(q.value, q.value),
                                        ids, kinds, val))
            elems = []
            for b in range(ne.value):
                tb, et = c_char_p(), c_char_p()
                kind, ncomp, nitem = c_int32(), c_int32(), c_int64()
                _lib.call("gmss_resultset_elem", self.handle, i, b, byref(tb),
                          byref(et), byref(kind), byref(ncomp), byref(nitem),
                          None, None, None)
                comps = []
                for c in range(ncomp.value):
                    nm = c_char_p()
                    _lib.call("gmss_resultset_elem_component", self.handle,
                              i, b, c, byref(nm))
                    comps.append(_lib.text(nm.value))
                ni = nitem.value
                eid = np.empty(ni, np.int32)
                sub = np.empty(ni, np.int32)
                val = np.empty((ni, ncomp.value))
                _lib.call("gmss_resultset_elem_copy", self.handle, i, b, ni,
                          _ptr(eid), _ptr(sub), val.size, _ptr(val))
                elems.append(ElementBlock(
                    _lib.text(tb.value), _lib.text(et.value),
                    RESULT_KINDS.get(kind.value, kind.value), comps, eid,
                    sub, val))
            out.append(ResultSet(sc.value, _lib.text(t.value),
                                 _lib.text(st.value), _lib.text(lb.value),
                                 grids, elems))
        return out

    # -- geometry, matrices, tables
    @property
    def grids(self):
        """Grid geometry: structured array of :data:`GRID_DTYPE` (id, cp,
        cd, x[3])."""
        n = self._count("gmss_grid_count")
        out = np.empty(n, GRID_DTYPE)
        gid, cp, cd = c_int32(), c_int32(), c_int32()
        x = np.empty(3)
        for i in range(n):
            _lib.call("gmss_grid_get", self.handle, i, byref(gid), byref(cp),
                      byref(cd), _ptr(x))
            out[i] = (gid.value, cp.value, cd.value, x)
        return out

    def gpwg(self):
        """Grid point weight generator output: (mo float64 (6, 6), reference
        point id), or None when the file has none."""
        mo = np.empty((6, 6))
        ref = c_int32()
        st = lib.gmss_gpwg_get(self.handle, _ptr(mo), byref(ref))
        if st == -8:  # GMSS_E_NOTFOUND: the file has none
            return None
        _lib.check(st, "gmss_gpwg_get")
        return mo, ref.value

    @property
    def matrix_names(self):
        """Names of the matrices, index order."""
        return [self._matrix_info(i)[0]
                for i in range(self._count("gmss_matrix_count"))]

    def _matrix_info(self, i):
        n = c_char_p()
        nr, nc, form = c_int32(), c_int32(), c_int32()
        nnz = c_int64()
        _lib.call("gmss_matrix_info", self.handle, i, byref(n), byref(nr),
                  byref(nc), byref(nnz), byref(form))
        return _lib.text(n.value), nr.value, nc.value, nnz.value, form.value

    def matrix(self, key):
        """Matrix `key` (name or index) as scipy.sparse.csc_matrix when
        scipy is importable, else :class:`CSCMatrix`.  The arrays are
        copies (the file's are borrowed)."""
        if isinstance(key, str):
            names = self.matrix_names
            if key not in names:
                raise KeyError(f"gmss: {self.path} has no matrix {key!r} "
                               f"(matrices: {', '.join(names) or 'none'})")
            key = names.index(key)
        name, nr, nc, nnz, form = self._matrix_info(key)
        cp = ctypes.POINTER(c_int64)()
        ri = ctypes.POINTER(c_int32)()
        va = ctypes.POINTER(c_double)()
        _lib.call("gmss_matrix_csc", self.handle, key, byref(cp), byref(ri),
                  byref(va))
        indptr = _copy_borrowed(cp, nc + 1, c_int64, np.int64)
        indices = _copy_borrowed(ri, nnz, c_int32, np.int32)
        data = _copy_borrowed(va, nnz, c_double, np.float64)
        if _sparse is not None:
            m = _sparse.csc_matrix((data, indices, indptr), shape=(nr, nc))
            m.name, m.form = name, form
            return m
        return CSCMatrix(name, form, (nr, nc), indptr, indices, data)

    @property
    def series(self):
        """Numeric tables (CSV time histories): list of :class:`Series`."""
        out = []
        for i in range(self._count("gmss_series_count")):
            n = c_char_p()
            nr, nc = c_int32(), c_int32()
            d = ctypes.POINTER(c_double)()
            _lib.call("gmss_series_get", self.handle, i, byref(n), byref(nr),
                      byref(nc), byref(d))
            cols = []
            for c in range(nc.value):
                cn = c_char_p()
                _lib.call("gmss_series_column", self.handle, i, c, byref(cn))
                cols.append(_lib.text(cn.value))
            data = _copy_borrowed(d, nr.value * nc.value, c_double,
                                  np.float64).reshape(nr.value, nc.value)
            out.append(Series(_lib.text(n.value), cols, data))
        return out

    def __repr__(self):
        f = self.format
        return (f"<gmss.File {self.path!r} {f.format} {f.variant}: "
                f"subcases {self.subcases}>")


def read(path, session=None, **read_options):
    """Read a file: the same as ``File(path, session, **read_options)``."""
    return File(path, session, **read_options)
