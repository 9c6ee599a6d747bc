#!/usr/bin/python3
"""bench_campaign.py -- throughput of a 100-job campaign on the sample:
serial (one process) against Dask distributed (a LocalCluster of 2 worker
processes), issue 18's goal >= 1.8x (doc/campaign.md).

    GMSS_LIBRARY=build/libgmss.so.1 PYTHONPATH=python \\
        /usr/bin/python3 bench/bench_campaign.py [DIR] [--repeat N]
        [--jobs N] [--workers N]

The campaign: 5 LV configurations (lv_damping 0.01 ... 0.02) x 5
spacecraft variants (default, heavy, tuned, offset, inertia) x 4 events
(thrust, cutoff, resonant, and thrust from q'' alone) = 100 jobs, each a
`gmss run` with one thread writing its HDF5 output.  Prints, per run, the
wall time of the whole campaign and jobs/s, the median seconds of one job
inside its process, the Dask cluster's start-up, the load average before
and after, and checks that the Dask run's bounds equal the serial run's to
the bit (the index files compared byte for byte).
"""
import argparse
import os
import shutil
import statistics
import sys
import subprocess
import time

import gmss
from gmss import campaign

SC_VARIANTS = ("default", "heavy", "tuned", "offset", "inertia")
LV_DAMPING = ("0.01", "0.0125", "0.015", "0.0175", "0.02")


def describe(root, name, njobs):
    lines = [f"[campaign]\nname = {name}\ndir = {name}\n",
             "[bounds]\nform = paper, srs-coupled\ncombine_lv = rss, qs+rss"
             "\ncombine_sc = rss\n"]
    for k, z in enumerate(LV_DAMPING):
        lines.append(
            f"[lv z{k}]\ncomposite_modes = default/composite_modes.pch\n"
            "composite_table = default/composite_modes.csv\n"
            "interface_grid = 116\ndummy_modes = default/dummy_modes.csv\n"
            "dummy_rigid_mass = default/dummy_rigid_mass.csv\n"
            f"recovery.lv_damping = {z}\n")
    for v in SC_VARIANTS:
        lines.append(
            f"[spacecraft {v}]\nspacecraft_modes = {v}/newsc_modes.pch\n"
            f"spacecraft_table = {v}/newsc_modes.csv\n"
            f"spacecraft_rigid_mass = {v}/newsc_rigid_mass.csv\n"
            f"spacecraft_ltm = {v}/newsc_ltm.pch\n")
    for e, v in (("thrust", "default"), ("cutoff", "cutoff"),
                 ("resonant", "resonant")):
        lines.append(f"[event {e}]\nqddot = {v}/event_qddot.csv\n"
                     f"q = {v}/event_q.csv\nqdot = {v}/event_qdot.csv\n")
    lines.append("[event thrust_qdd]\nqddot = default/event_qddot.csv\n")
    path = os.path.join(root, name + ".campaign")
    with open(path, "w") as f:
        f.write("\n".join(lines))
    c = campaign.load(path)
    jobs = c.jobs()
    if njobs < len(jobs):       # fewer LV configurations for a short run
        keep = max(1, njobs // (len(jobs) // len(c.lvs)))
        c.lvs = c.lvs[:keep]
    campaign.expand(c)
    return c


def load():
    return " ".join(f"{x:.2f}" for x in os.getloadavg())


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("dir", nargs="?", default="/tmp/gmss-bench-campaign")
    ap.add_argument("--repeat", type=int, default=1)
    ap.add_argument("--jobs", type=int, default=100)
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument("--modes", default="serial,dask,dask-sessions",
                    help="serial: one process; dask: a LocalCluster (its "
                    "workers in this process's session); dask-sessions: "
                    "dask-scheduler and one dask-worker per worker, each "
                    "in a session of its own (setsid)")
    a = ap.parse_args()
    import distributed
    root = os.path.abspath(a.dir)
    os.makedirs(root, exist_ok=True)
    for v in set(SC_VARIANTS) | {"cutoff", "resonant"}:
        d = os.path.join(root, v)
        if not os.path.isfile(os.path.join(d, "newsc_ltm.pch")):
            os.makedirs(d, exist_ok=True)
            gmss.sample_write(d, variant=v)
    print(f"gmss {gmss.library_version()}, {os.cpu_count()} cores, "
          f"distributed {distributed.__version__}")
    modes = a.modes.split(",")
    res = {m: [] for m in modes}
    for rep in range(a.repeat):
        for mode in modes:
            name = f"{mode}{rep}"
            shutil.rmtree(os.path.join(root, name), ignore_errors=True)
            c = describe(root, name, a.jobs)
            n = len(c.jobs())
            la0 = load()
            t0 = time.perf_counter()
            up = 0.0
            procs = []
            if mode == "serial":
                recs = campaign.run_serial(c)
            elif mode == "dask-sessions":
                procs, client = sessions_cluster(root, a.workers)
                up = time.perf_counter() - t0
                recs = campaign.run_dask(c, client=client)
            else:
                cl = distributed.LocalCluster(
                    n_workers=a.workers, threads_per_worker=1,
                    processes=True, dashboard_address=None, silence_logs=40,
                    env={k: "1" for k in campaign.THREAD_ENV})
                client = distributed.Client(cl)
                up = time.perf_counter() - t0
                recs = campaign.run_dask(c, client=client)
            wall = time.perf_counter() - t0
            if mode == "dask":
                client.close()
                cl.close()
            elif procs:
                client.close()
                for p in procs:         # the processes started above
                    p.terminate()
                for p in procs:         # SIGTERM, then SIGKILL: a
                    try:                # --no-nanny worker ignored SIGTERM
                        p.wait(timeout=30)  # for > 60 s (session 12)
                    except subprocess.TimeoutExpired:
                        p.kill()
                        p.wait()
            campaign.build_index(c)
            med = statistics.median(r["seconds"] for r in recs)
            cpu = statistics.median(r["cpu_seconds"] for r in recs)
            res[mode].append(wall)
            print(f"{mode:6s} run {rep}: {n} jobs {wall:7.1f} s "
                  f"({n / wall:.3f} jobs/s), one job median {med:.2f} s "
                  f"(CPU {cpu:.2f} s)"
                  + (f", cluster start {up:.1f} s, "
                     f"{len({r['pid'] for r in recs})} worker processes"
                     if mode != "serial" else "")
                  + f"; load {la0} -> {load()}", flush=True)
        idx = []
        for mode in modes:     # the first line names the run
            with open(os.path.join(root, f"{mode}{rep}", "index.csv")) as f:
                idx.append(f.read().split("\n", 1)[1])
        same = all(x == idx[0] for x in idx)
        print(f"index of {', '.join(modes)} (run {rep}) equal: {same}",
              flush=True)
        if not same:
            return 1
    med = {m: statistics.median(v) for m, v in res.items()}
    for m in modes:
        if m != "serial" and "serial" in med:
            print(f"median wall: serial {med['serial']:.1f} s, {m} "
                  f"{med[m]:.1f} s: speed-up {med['serial'] / med[m]:.2f}x "
                  "(goal 1.8x)")
    return 0


def sessions_cluster(root, workers):
    """dask-scheduler and `workers` dask-worker processes on 127.0.0.1,
    each in a session (and so a scheduler autogroup) of its own, as
    workers on separate machines would be; returns (processes, client)."""
    import subprocess
    import distributed
    sf = os.path.join(root, "scheduler.json")
    if os.path.exists(sf):
        os.remove(sf)
    env = dict(os.environ, **{k: "1" for k in campaign.THREAD_ENV})
    log = open(os.path.join(root, "dask-sessions.log"), "w")
    procs = [subprocess.Popen(
        ["dask-scheduler", "--host", "127.0.0.1", "--port", "0",
         "--no-dashboard", "--scheduler-file", sf], env=env,
        start_new_session=True, stdout=log, stderr=log)]
    t0 = time.monotonic()
    while not os.path.exists(sf) and time.monotonic() - t0 < 120:
        time.sleep(0.2)
    for _ in range(workers):
        procs.append(subprocess.Popen(
            ["dask-worker", "--scheduler-file", sf, "--nworkers", "1",
             "--nthreads", "1", "--no-dashboard", "--no-nanny"], env=env,
            start_new_session=True, stdout=log, stderr=log))
    client = distributed.Client(scheduler_file=sf)
    client.wait_for_workers(workers, timeout=180)
    return procs, client


if __name__ == "__main__":
    sys.exit(main())
