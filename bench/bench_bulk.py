#!/usr/bin/python3
"""bench_bulk.py [FILE.op2] -- the bulk shape getter into numpy (issue 18).

    GMSS_LIBRARY=build/libgmss.so.1 PYTHONPATH=python \\
    [GMSS_PYNASTRAN_PATH=/tmp/pynastran:/tmp/cpylog] \\
    /usr/bin/python3 bench/bench_bulk.py [FILE.op2]

Without FILE, writes the generated OP2 (50 000 grids x 300 modes, 32-bit,
480 MB) with build/bench_bulk (the tests' fixture writer) into a mkdtemp
directory under /tmp and deletes it afterwards.  Prints medians of 5 runs:

  read        gmss.File(FILE, elements=False, matrices=False)
  shapes      File.shapes(): one gmss_shapes_copy into a new numpy array
              (its first touch of memory included); the first run apart
  shapes_out  File.shapes(out=a) into an array already touched
  percall     File.shape(mode, grid) per (mode, grid) pair through the
              package, and the raw ctypes gmss_shape_get, over a sample
              of pairs, extrapolated to all of them
  stage       Python overhead per stage call: gmss.run_job() of a job that
              fails at once against the raw ctypes call of the same
  C           build/bench_bulk time FILE (the same through the C ABI)
  pyNastran   bench/op2_peer.py FILE 3 when GMSS_PYNASTRAN_PATH is set
              (read_op2 of the eigenvectors into numpy)

and the load average before and after.  GB/s counts 1e9 bytes of the
float64 array delivered.  Figures go to doc/python.md.
"""
import ctypes
import os
import shutil
import statistics
import subprocess
import sys
import tempfile
import time

import numpy as np

import gmss
from gmss import _lib

HERE = os.path.dirname(os.path.abspath(__file__))
RUNS = 5


def median_time(fn, runs=RUNS):
    ts = []
    for _ in range(runs):
        t0 = time.perf_counter()
        fn()
        ts.append(time.perf_counter() - t0)
    return statistics.median(ts), ts


def build_dir():
    lib = os.environ.get("GMSS_LIBRARY", "")
    return os.path.dirname(os.path.abspath(lib)) if lib else os.path.join(
        HERE, "..", "build")


def main():
    print(f"load average at start: {os.getloadavg()}")
    print(f"library {gmss.library_path} {gmss.library_version()}, numpy "
          f"{np.__version__}, python {sys.version.split()[0]}")
    tmp = None
    if len(sys.argv) > 1:
        path = sys.argv[1]
    else:
        tmp = tempfile.mkdtemp(prefix="gmss_bench_bulk_", dir="/tmp")
        path = os.path.join(tmp, "bulk.op2")
        subprocess.run([os.path.join(build_dir(), "bench_bulk"), "write",
                        path], check=True)
    try:
        run(path)
    finally:
        if tmp:
            shutil.rmtree(tmp)
    print(f"load average at end: {os.getloadavg()}")


def run(path):
    mb = os.path.getsize(path) / 1e6
    t_read, _ = median_time(lambda: gmss.File(path, elements=False,
                                              matrices=False).close())
    f = gmss.File(path, elements=False, matrices=False)
    nmode, npoint = f.nmodes(), f.npoints()
    nbytes = nmode * npoint * 6 * 8
    print(f"file {path}: {mb:.1f} MB, {nmode} modes x {npoint} points; "
          f"shapes {nbytes / 1e6:.1f} MB as float64")
    print(f"  read        {t_read:.4f} s  ({mb / t_read:.0f} MB/s of file)")
    ts = []
    for _ in range(RUNS):  # the array's release is not timed
        t0 = time.perf_counter()
        a = f.shapes()
        ts.append(time.perf_counter() - t0)
        a = None
    t_sh = statistics.median(ts)
    print(f"  shapes      {t_sh:.4f} s  {nbytes / t_sh / 1e9:.2f} GB/s  "
          f"(runs {', '.join(f'{t:.3f}' for t in ts)} s)")
    a = f.shapes()
    t_out, _ = median_time(lambda: f.shapes(out=a))
    print(f"  shapes_out  {t_out:.4f} s  {nbytes / t_out / 1e9:.2f} GB/s")
    # the bulk values against the per-call getter at sampled pairs
    m, p = f.modes()["id"], f.points()["id"]
    ncall = 20000
    ks = (np.arange(ncall) * 7919) % nmode
    ps = (np.arange(ncall) * 104729) % npoint
    pairs = [(int(m[k]), int(p[q])) for k, q in zip(ks, ps)]
    bad = sum(1 for (mid, pid), k, q in zip(pairs[:2000], ks, ps)
              if not np.array_equal(f.shape(mid, pid), a[k, q]))
    if bad:
        print(f"  MISMATCH: {bad} of 2000 sampled rows differ")
    t_pc, _ = median_time(lambda: [f.shape(mid, pid) for mid, pid in pairs],
                          3)
    out = (ctypes.c_double * 6)()
    raw = _lib.lib.gmss_shape_get
    h = f.handle
    t_raw, _ = median_time(lambda: [raw(h, 0, mid, pid, out)
                                    for mid, pid in pairs], 3)
    every = nmode * npoint
    print(f"  percall     File.shape {t_pc / ncall * 1e6:.2f} us/call, "
          f"every pair {t_pc / ncall * every:.1f} s; raw ctypes "
          f"gmss_shape_get {t_raw / ncall * 1e6:.2f} us/call, every pair "
          f"{t_raw / ncall * every:.1f} s  (over {ncall} calls)")
    a = None  # free the 720 MB before the next measurements
    f.close()
    # per stage call: the package's wrapper against the raw ctypes call
    bad_job = b"/nonexistent/bench.ini"
    s = gmss.Session()
    summ = ctypes.c_char_p()

    def wrapped():
        try:
            gmss.run_job(bad_job.decode(), session=s)
        except gmss.GmssError:
            pass

    n = 2000
    t_w, _ = median_time(lambda: [wrapped() for _ in range(n)])
    t_r, _ = median_time(lambda: [_lib.lib.gmss_run_job(
        s.handle, bad_job, ctypes.byref(summ)) for _ in range(n)])
    print(f"  stage       gmss.run_job wrapper {t_w / n * 1e6:.1f} us/call, "
          f"raw ctypes {t_r / n * 1e6:.1f} us/call: Python overhead "
          f"{(t_w - t_r) / n * 1e6:.1f} us per stage call")
    s.close()
    exe = os.path.join(build_dir(), "bench_bulk")
    if os.path.exists(exe):
        c = subprocess.run([exe, "time", path, "200000"], check=True,
                           capture_output=True, text=True).stdout
        print("  C (bench_bulk time):")
        for line in c.splitlines()[1:]:
            print("    " + line)
    pyn = os.environ.get("GMSS_PYNASTRAN_PATH")
    if pyn:
        env = dict(os.environ, PYTHONPATH=pyn)
        r = subprocess.run(["/usr/bin/python3",
                            os.path.join(HERE, "op2_peer.py"), path, "3"],
                           env=env, capture_output=True, text=True)
        lines = [x for x in r.stdout.splitlines()
                 if x.startswith("pynastran ")]
        if r.returncode or not lines:
            print(f"  pyNastran   failed: {r.stderr.strip()[-300:]}")
        else:
            t = float(lines[0].split("median_s=")[1].split()[0])
            print(f"  pyNastran   read_op2 (eigenvectors) {t:.4f} s, median "
                  f"of 3; gmss read + shapes into numpy "
                  f"{t_read + t_sh:.4f} s ({t / (t_read + t_sh):.1f}x)")
    else:
        print("  pyNastran   skipped (GMSS_PYNASTRAN_PATH not set)")


if __name__ == "__main__":
    main()
