#!/usr/bin/python3
"""bench_stages.py -- Python overhead per stage call (issue 18: goal
< 1 ms).  On the sample problem each stage runs through the package
(gmss.recover, gmss.accelerations, gmss.spectra, gmss.bound,
gmss.verify on the spacecraft from arrays and on the job's, whose 218
output rows carry labels); the time
spent inside the stage's C entry point (gmss_recover, ...) is measured in
the same call (the package's call hook wrapped), and the overhead is the
rest: argument checks and conversion, ctypes, the result's getters and its
numpy arrays.  Measuring both in the same call keeps the machine's load
out of the difference (two separate medians of a loaded 2-core machine
differed by more than the overhead).  Run from a build tree:

    GMSS_LIBRARY=build/libgmss.so.1 PYTHONPATH=python \
        /usr/bin/python3 bench/bench_stages.py [REPEATS]
"""
import logging
import os
import sys
import tempfile
import time

import gmss

logging.getLogger("gmss").setLevel(logging.ERROR)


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
        b = gmss.bound(acc, sc, opts, session=s)
        bj = gmss.bound(acc, gmss.Spacecraft.from_job(job, session=s), opts,
                        session=s)

        stage_c = {"gmss_recover", "gmss_accelerations", "gmss_srs",
                   "gmss_bound", "gmss_verify"}
        inside = [0.0]
        call0 = gmss.stages._call

        def timed_call(name, *args):
            if name not in stage_c:
                return call0(name, *args)
            t0 = time.perf_counter()
            try:
                return call0(name, *args)
            finally:
                inside[0] += time.perf_counter() - t0

        gmss.stages._call = timed_call
        rows = [("recover", lambda: gmss.recover(lv, opts, session=s)),
                ("accelerations",
                 lambda: gmss.accelerations(rec, ev, opts, session=s)),
                ("spectra", lambda: gmss.spectra(acc, sc, opts, session=s)),
                ("bound", lambda: gmss.bound(acc, sc, opts, session=s)),
                ("verify", lambda: gmss.verify(b, session=s)),
                ("verify (rows)", lambda: gmss.verify(bj, session=s))]
        print(f"# sample: C {ha['qdd'].shape[1]} composite modes, "
              f"{rec.omega.size} LV modes, {ha['qdd'].shape[0]} samples, "
              f"S {sc.arrays()['omega_s'].size}; medians of {n}")
        print(f"{'stage':<14} {'call ms':>9} {'in C ms':>9} "
              f"{'overhead ms':>12}")
        for name, fn in rows:
            tot, cin, over = [], [], []
            for _ in range(n):
                inside[0] = 0.0
                t0 = time.perf_counter()
                fn()
                t = time.perf_counter() - t0
                tot.append(t)
                cin.append(inside[0])
                over.append(t - inside[0])
            med = [sorted(x)[n // 2] for x in (tot, cin, over)]
            print(f"{name:<14} {1e3 * med[0]:9.3f} {1e3 * med[1]:9.3f} "
                  f"{1e3 * med[2]:12.3f}")
        gmss.stages._call = call0
        s.close()


if __name__ == "__main__":
    main()
