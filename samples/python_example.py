#!/usr/bin/python3
"""python_example.py [DIR] -- the sample problem from Python (doc/python.md).

    GMSS_LIBRARY=build/libgmss.so.1 PYTHONPATH=python \\
        /usr/bin/python3 samples/python_example.py /tmp/gmss_example

(After `meson install` neither variable is needed.)  Steps:

 1. gmss.sample_write + the sample job: the files `gmss demo` writes
    (composite modes, dummy and spacecraft deliveries, the event).
 2. Read them as numpy arrays: the composite modes and their interface
    rows, the spacecraft's shapes, the event's modal accelerations.
 3. Run the job (recovery, spectra, bounds) and read the bound result set
    back: interface-relative accelerations and member loads with labels.
 4. When pyYeti is importable (a coupled-loads workflow's usual tool): its
    ode.SolveUnc integrates the composite modal equations under the event's
    engine force; its q, qdot, qddot go to gmss as the event (as CSV: the
    ABI reads events from files only) and the run is repeated on them.
    Skipped otherwise.
"""
import logging
import os
import sys

import numpy as np

import gmss

ENGINE_GRID = 101    # samples/README.md: the event's load point
INTERFACE_GRID = 116  # sample.ini: interface_grid


def write_event_csv(path, name, t, x, comment):
    """A time-history CSV as doc/formats-text.md: `time` first."""
    with open(path, "w") as f:
        f.write(f"# {comment}\n")
        f.write(",".join(["time"] + [f"{name}_{i + 1}"
                                     for i in range(x.shape[0])]) + "\n")
        np.savetxt(f, np.column_stack([t, x.T]), delimiter=",", fmt="%.17g")


def main():
    d = os.path.abspath(sys.argv[1] if len(sys.argv) > 1
                        else "gmss_python_example")
    os.makedirs(d, exist_ok=True)
    logging.basicConfig(level=logging.WARNING,
                        format="gmss %(levelname)s: %(message)s")
    session = gmss.Session(threads=0)

    # 1. the sample's files and its job
    gmss.sample_write(d, session=session)
    job = os.path.join(d, "sample.ini")
    src_ini = os.path.join(os.path.dirname(os.path.abspath(__file__)),
                           "sample.ini")
    if os.path.exists(src_ini):
        with open(src_ini) as fi, open(job, "w") as fo:
            fo.write(fi.read())
    else:  # installed without the source tree: the demo writes it
        gmss.demo(d, session=session)

    # 2. deliveries as arrays
    with gmss.File(os.path.join(d, "composite_modes.pch")) as comp:
        modes = comp.modes()
        phi_if = comp.point_rows(INTERFACE_GRID)      # (nmode, 6)
        phi_eng = comp.point_rows(ENGINE_GRID)[:, :3]  # (nmode, 3)
        print(f"composite modes: {len(modes)}, "
              f"{modes['cycles'][modes['cycles'] > 0.1][:3].round(3)} Hz "
              f"first elastic; interface rows {phi_if.shape}")
    with gmss.File(os.path.join(d, "newsc_modes.op2")) as sc:
        shapes = sc.shapes()
        print(f"spacecraft: {shapes.shape[0]} modes x {shapes.shape[1]} "
              f"points, element blocks "
              f"{[(b.etype, b.values.shape) for b in sc.element_results()]}")
    qdd = gmss.File(os.path.join(d, "event_qddot.csv")).series[0]
    force = gmss.File(os.path.join(d, "event_force.csv")).series[0]
    print(f"event: {qdd.data.shape[0]} samples, {qdd.data.shape[1] - 1} "
          f"modal accelerations")

    # 3. run the job and read the bounds back
    summary = gmss.run_job(job, session=session)
    print(f"run: {', '.join(sorted(summary)[:6])} ...")
    with gmss.File(os.path.join(d, "gmss_sample.op2")) as out:
        for rs in out.result_sets:
            acc = rs.grid("acceleration")
            bar = rs.elements[0]
            i = int(np.argmax(acc.values[:, 2]))
            print(f"  bound case {rs.subcase} {rs.subtitle}: max T3 accel "
                  f"{acc.values[i, 2]:.4g} at grid {acc.ids[i]}; max |"
                  f"{bar.components[6]}| {np.nanmax(bar.values[:, 6]):.4g} "
                  f"({bar.etype} {bar.eid[np.nanargmax(bar.values[:, 6])]})")
    bounds_sample = out_bounds(d)

    # 4. pyYeti's integration handed to gmss
    try:
        from pyyeti import ode
    except ImportError:
        print("pyYeti is not importable: its part skipped")
        return
    t = force.data[:, 0]
    fmodal = phi_eng @ force.data[:, 1:4].T       # (nmode, nt)
    lam = modes["eigenvalue"].clip(min=0.0)        # rigid modes: 0
    # the composite modes' damping (the job's recovered_damping = table)
    table = gmss.File(os.path.join(d, "composite_modes.csv")).series[0]
    zeta = table.data[:, table.columns.index("zeta")]
    k = lam
    b = 2 * zeta * np.sqrt(lam)
    ts = ode.SolveUnc(None, b, k, t[1] - t[0], order=1)
    sol = ts.tsolve(fmodal, d0=None, v0=None)
    diff = np.abs(sol.a - qdd.data[:, 1:].T).max() / np.abs(sol.a).max()
    print(f"pyYeti SolveUnc q'' against the sample's own: max difference "
          f"{diff:.2e} of the peak")
    for name, x in (("q", sol.d), ("qd", sol.v), ("qdd", sol.a)):
        write_event_csv(os.path.join(d, f"pyyeti_{name}.csv"), name, t, x,
                        "pyYeti ode.SolveUnc of the composite modes under "
                        "the sample's engine force")
    with open(job) as fi:
        text = fi.read()
    text = (text.replace("event_qddot.csv", "pyyeti_qdd.csv")
                .replace("event_qdot.csv", "pyyeti_qd.csv")
                .replace("event_q.csv", "pyyeti_q.csv")
                .replace("basename = gmss_sample", "basename = pyyeti"))
    job2 = os.path.join(d, "pyyeti.ini")
    with open(job2, "w") as fo:
        fo.write(text)
    gmss.run_job(job2, session=session)
    bounds_pyyeti = out_bounds(d, "pyyeti")
    rel = np.abs(bounds_pyyeti - bounds_sample).max() / bounds_sample.max()
    print(f"bounds from pyYeti's q'' against the sample's: max difference "
          f"{rel:.2e} of the largest")


def out_bounds(d, base="gmss_sample"):
    """Every bound case's accelerations, stacked (ncase, npoint, 6)."""
    with gmss.File(os.path.join(d, base + ".op2")) as f:
        return np.stack([rs.grid("acceleration").values
                         for rs in f.result_sets])


if __name__ == "__main__":
    main()
