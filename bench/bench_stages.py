#!/usr/bin/python3
"""bench_stages.py -- Python overhead per stage call (issue 18: goal
< 1 ms).  On the sample problem, each stage is timed through the package
(gmss.recover, gmss.accelerations, gmss.spectra, gmss.bound: argument
handling, the call, the result's arrays copied into numpy) and through a
bare ctypes call of the same C entry point with prepared handles (the
library's own time plus ctypes' call); the overhead is the difference of
the medians.  Run from a build tree:

    GMSS_LIBRARY=build/libgmss.so.1 PYTHONPATH=python \\
        /usr/bin/python3 bench/bench_stages.py [REPEATS]
"""
import ctypes
import logging
import os
import sys
import tempfile
import time

import gmss
from gmss._lib import lib

logging.getLogger("gmss").setLevel(logging.ERROR)


def median(fn, n):
    ts = []
    for _ in range(n):
        t0 = time.perf_counter()
        fn()
        ts.append(time.perf_counter() - t0)
    ts.sort()
    return ts[n // 2]


def main():
    n = int(sys.argv[1]) if len(sys.argv) > 1 else 15
    src = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..")
    with tempfile.TemporaryDirectory(prefix="gmss_bench_stages_") as d:
        s = gmss.Session(threads=1)
        gmss.sample_write(d, session=s)
        job = os.path.join(d, "sample.ini")
        with open(os.path.join(src, "samples", "sample.ini")) as fi, \
                open(job, "w") as fo:
            fo.write(fi.read())
        opts = gmss.Options(recovery={"lv_damping": 0.01})
        lv = gmss.LVModes(**gmss.LVModes.from_job(job, session=s).arrays())
        sc = gmss.Spacecraft(**gmss.Spacecraft.from_job(job,
                                                        session=s).arrays())
        ha = gmss.History.from_job(job, 0, session=s).arrays()
        ev = gmss.History(ha["qdd"], ha["dt"], qd=ha["qd"], q=ha["q"])
        rec = gmss.recover(lv, opts, session=s)
        acc = gmss.accelerations(rec, ev, opts, session=s)

        def raw(name, destroy, *args):
            h = ctypes.c_void_p()
            st = getattr(lib, name)(s.handle, *(a.handle for a in args),
                                    ctypes.byref(h))
            assert st == 0, gmss._lib.text(lib.gmss_last_error())
            getattr(lib, destroy)(h)

        rows = [
            ("recover", lambda: gmss.recover(lv, opts, session=s),
             lambda: raw("gmss_recover", "gmss_recovery_destroy", lv, opts)),
            ("accelerations",
             lambda: gmss.accelerations(rec, ev, opts, session=s),
             lambda: raw("gmss_accelerations", "gmss_accels_destroy", rec,
                         ev, opts)),
            ("spectra", lambda: gmss.spectra(acc, sc, opts, session=s),
             lambda: raw("gmss_srs", "gmss_spectra_destroy", acc, sc, opts)),
            ("bound", lambda: gmss.bound(acc, sc, opts, session=s),
             lambda: raw("gmss_bound", "gmss_bounds_destroy", acc, sc,
                         opts)),
        ]
        print(f"# sample: C {ha['qdd'].shape[1]} composite modes, "
              f"{rec.omega.size} LV modes, {ha['qdd'].shape[0]} samples, "
              f"S {sc.arrays()['omega_s'].size}; medians of {n}")
        print(f"{'stage':<14} {'package ms':>11} {'bare C ms':>10} "
              f"{'overhead ms':>12}")
        for name, pkg, bare in rows:
            a = median(pkg, n)
            b = median(bare, n)
            print(f"{name:<14} {1e3 * a:11.3f} {1e3 * b:10.3f} "
                  f"{1e3 * (a - b):12.3f}")
        s.close()


if __name__ == "__main__":
    main()
