#!/usr/bin/env python3
"""recover_peer.py - the peer beside bench_recover: scipy.linalg.eig on the
same Appendix C pencils (Kt v = lambda Mt v, right eigenvectors: QZ,
scipy 1.10 calls dggev), and the standard problem (Mt^-1 Kt) v = lambda v
(lu_solve then dgeev, what gmss solves since issue 20), median times over
REPS runs, and how far
its real roots are from the LV roots gmss recovered.

usage: /usr/bin/python3 -I bench/recover_peer.py [DIR [REPS [SIZES]]]
(SIZES a comma list of N to run, default every pencil in DIR).  Prints the
median wall time and the median process CPU time (all threads); on a
loaded machine run it with OPENBLAS_NUM_THREADS=1, as bench_recover.
reads DIR/pencil_N.txt ("N C Sd L") and DIR/pencil_N.bin (raw little-endian
float64: Mt N*N column-major, Kt N*N, then the L recovered LV lambdas)
written by bench_recover.  Needs numpy and scipy (Debian python3-scipy).

Also printed, as the floor of any route through LAPACK's dense
nonsymmetric solver: the roots alone, eigvals(Mt^-1 Kt) (dgeev without
vectors), and the number of complex roots (a definite pencil, the only
kind a symmetric solver dsygvd / dsyevr can take, has none).  With
GMSS_PEER_NO_QZ=1 in the environment the QZ solve (~7 s a run at N = 1200)
is skipped and the LV roots are compared with the standard form's roots.
"""
import glob
import os
import statistics
import sys
import time

import numpy as np
import scipy
import scipy.linalg


def main():
    d = sys.argv[1] if len(sys.argv) > 1 else "/tmp"
    reps = int(sys.argv[2]) if len(sys.argv) > 2 else 3
    only = ({int(v) for v in sys.argv[3].split(",")} if len(sys.argv) > 3
            else None)
    metas = sorted(glob.glob(os.path.join(d, "pencil_*.txt")),
                   key=lambda p: int(p.rsplit("_", 1)[1].split(".")[0]))
    if not metas:
        sys.exit("no pencil_*.txt in %s: run bench_recover %s first" % (d, d))
    print("scipy %s, numpy %s" % (scipy.__version__, np.__version__))
    for meta in metas:
        n, c, sd, nl = (int(v) for v in open(meta).read().split())
        if only is not None and n not in only:
            continue
        raw = np.fromfile(meta[:-4] + ".bin", dtype="<f8")
        if raw.size != 2 * n * n + nl:
            sys.exit("%s: %d values, expected %d" % (meta, raw.size,
                                                     2 * n * n + nl))
        mt = raw[:n * n].reshape((n, n), order="F")
        kt = raw[n * n:2 * n * n].reshape((n, n), order="F")
        lam_lv = raw[2 * n * n:]
        no_qz = os.environ.get("GMSS_PEER_NO_QZ") == "1"
        times, cpu, stimes, scpu, rcpu = [], [], [], [], []
        for _ in range(reps):
            if not no_qz:
                t0, c0 = time.perf_counter(), time.process_time()
                w, v = scipy.linalg.eig(kt, mt)
                times.append(time.perf_counter() - t0)
                cpu.append(time.process_time() - c0)
            # the standard problem (Mt^-1 Kt) v = lambda v: LU solve, then
            # dgeev (the limit issue 20 names, and what gmss now solves)
            t0, c0 = time.perf_counter(), time.process_time()
            ws, vs = scipy.linalg.eig(
                scipy.linalg.lu_solve(scipy.linalg.lu_factor(mt), kt))
            stimes.append(time.perf_counter() - t0)
            scpu.append(time.process_time() - c0)
            # the roots alone (dgeev JOBVR = 'N'): what a dgeev route costs
            # before a single eigenvector
            a = scipy.linalg.lu_solve(scipy.linalg.lu_factor(mt), kt)
            c0 = time.process_time()
            wr = scipy.linalg.eigvals(a, overwrite_a=True)
            rcpu.append(time.process_time() - c0)
        if no_qz:
            w, v = ws, vs
        # every recovered LV root must be a root of the pencil: distance of
        # each to the nearest scipy root, relative to max(|lambda|, 1), and
        # in units of the first-order rounding bound of a root of a
        # symmetric pencil, eps (|Kt| + |lambda| |Mt|) / |g| (1-norms,
        # g = v^T Mt v / v^T v from scipy's vector): gmss (dggev3) and scipy
        # (dggev) are different QZ codes, so they agree to that bound, not
        # bit for bit
        fin = np.isfinite(w)
        wf, vf = w[fin], v[:, fin]
        nk, nm = np.linalg.norm(kt, 1), np.linalg.norm(mt, 1)
        eps = np.finfo(float).eps
        worst = worst_b = 0.0
        for lam in lam_lv:
            k = np.argmin(np.abs(wf - lam))
            x = vf[:, k].real
            g = abs(x @ (mt @ x)) / (x @ x)
            d = abs(wf[k] - lam)
            worst = max(worst, d / max(abs(lam), 1.0))
            worst_b = max(worst_b, d * g / (eps * (nk + abs(lam) * nm)))
        if no_qz:
            print("N %5d  C %5d  S_d %4d  (QZ skipped)  LV roots vs scipy "
                  "standard max rel diff %.1e (%.2f x rounding bound)"
                  % (n, c, sd, worst, worst_b))
        else:
            print("N %5d  C %5d  S_d %4d  scipy.linalg.eig median %.3f s "
                  "(min %.3f, %d runs)  cpu %.3f s  LV roots vs scipy max "
                  "rel diff %.1e (%.2f x rounding bound)"
                  % (n, c, sd, statistics.median(times), min(times), reps,
                     statistics.median(cpu), worst, worst_b))
        print("N %5d  scipy standard eig(lu_solve(Mt, Kt)) median %.3f s "
              "(min %.3f)  cpu %.3f s"
              % (n, statistics.median(stimes), min(stimes),
                 statistics.median(scpu)))
        print("N %5d  scipy eigvals(Mt^-1 Kt), roots only, cpu %.3f s;  "
              "%d complex roots of %d"
              % (n, statistics.median(rcpu), int(np.sum(wr.imag != 0)), n))


if __name__ == "__main__":
    main()
