#!/usr/bin/env python3
"""peer_check_meff.py — read the MEFFMASS matrices of an OP2 with pyNastran
(an independent reader) and print them, or compare them with an
expectation list.

Usage (pyNastran and cpylog on PYTHONPATH):

    PYTHONPATH=/tmp/pynastran:/tmp/cpylog /usr/bin/python3 \
        tests/peer_check_meff.py FILE.op2 [FILE.expect]

Without FILE.expect: prints, for every matrix of the file named MPFACS,
MEFMASS, RBMASSS, MEFWTS, EFMASSS or MEFF (NX), its shape, its first row
and its column sums (the facts tests/test_meff.c checks for the peer file
femap_exhaust/modal_example.op2), and the LAMA frequencies and generalized
masses.

With FILE.expect (written by tests/test_meff.c from the values it gave the
writer, not from the writer's output), one line per matrix:

    NAME NROW NCOL v(1,1) v(2,1) ... v(NROW,1) v(1,2) ...   (column-major)

each compared with pyNastran's reading (relative 1e-12: the writer writes
real double precision, type 2), and lines

    PARAM NAME VALUE

compared with pyNastran's PVT0 parameters (model.params).  Prints "PEER OK" at the end when
everything matched; exit status 1 otherwise.
"""
import sys

import numpy as np
from pyNastran.op2.op2 import read_op2

NAMES = ("MPFACS", "MEFMASS", "RBMASSS", "MEFWTS", "EFMASSS", "MEFF")
RTOL = 1e-12


def dense(mat):
    d = mat.data
    return np.asarray(d.toarray() if hasattr(d, "toarray") else d, dtype=float)


def check_param(model, name, want):
    """PARAM name of the PVT0 table (pyNastran's op2.params) against the
    expected value: an int, a float (relative 1e-6: float32 words) or a
    string."""
    if name not in model.params:
        print("MISSING PARAM %s (pyNastran read: %s)"
              % (name, sorted(model.params)))
        return False
    got = model.params[name].values[0]
    try:
        w = int(want)
        ok = isinstance(got, int) and got == w
    except ValueError:
        try:
            w = float(want)
            ok = isinstance(got, float) and abs(got - w) <= 1e-6 * abs(w)
        except ValueError:
            ok = got == want
    print("PARAM %s: pyNastran %r, expected %s%s"
          % (name, got, want, "" if ok else "  MISMATCH"))
    return ok


def main(argv):
    if len(argv) not in (2, 3):
        print(__doc__)
        return 2
    model = read_op2(argv[1], debug=None, build_dataframe=False)
    mats = {k: dense(v) for k, v in model.matrices.items()}
    if len(argv) == 2:
        np.set_printoptions(precision=7, linewidth=160)
        for name in NAMES:
            if name in mats:
                d = mats[name]
                print("%s %d x %d" % (name, d.shape[0], d.shape[1]))
                print("  row 1:", d[0])
                print("  column sums:", d.sum(axis=0))
        for name, p in model.params.items():
            print("PARAM %s %r" % (name, p.values))
        for title, ev in model.eigenvalues.items():
            print("LAMA %r cycles" % title, np.asarray(ev.cycles))
            print("LAMA generalized mass", np.asarray(ev.generalized_mass))
        return 0
    ok = True
    with open(argv[2]) as f:
        for line in f:
            w = line.split()
            if not w:
                continue
            if w[0] == "PARAM":
                ok &= check_param(model, w[1], w[2])
                continue
            name, nrow, ncol = w[0], int(w[1]), int(w[2])
            want = np.array([float(x) for x in w[3:]]).reshape(ncol, nrow).T
            if name not in mats:
                print("MISSING %s (pyNastran read: %s)" % (name, sorted(mats)))
                ok = False
                continue
            got = mats[name]
            if got.shape != want.shape:
                print("SHAPE %s: pyNastran %s, expected %s"
                      % (name, got.shape, want.shape))
                ok = False
                continue
            scale = max(np.abs(want).max(), 1e-300)
            err = np.abs(got - want).max() / scale
            print("%s %d x %d: largest difference %.3g of the largest entry"
                  % (name, nrow, ncol, err))
            ok &= bool(err <= RTOL)
    print("PEER OK" if ok else "PEER MISMATCH")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv))
