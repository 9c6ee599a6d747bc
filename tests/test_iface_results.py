"""test_iface_results.py — issue 16: the interface force and moment bounds
as result sets in the OP2 (OQG1, SPC forces) and punch ($SPCF) outputs.

`gmss demo` runs the sample job (OP2, HDF5, punch and report on; one
interface grid 116, components 123456).  Every bound case's 6 interface
force / moment bounds are read back

  - from the HDF5 output, /GMSS/BOUND/INTERFACE_FORCE (h5py): the reference;
  - from the OP2 with gmss's own reader (python/gmss File.result_sets,
    quantity "spc_force"): the float32 of the HDF5 values, exactly (the
    run's OP2 is 4-byte);
  - from the punch with gmss's own reader: within the punch's 6 digits
    after the point (PUNCH_REL);
  - from the OP2 with pyNastran (OP2.spc_forces), when it is there
    (GMSS_PYNASTRAN or /tmp/pynastran; skipped otherwise): float32 exactly.

TAP output; environment as tests/test_python.py (GMSS_EXE, GMSS_LIBRARY,
PYTHONPATH = python/).
"""
import os
import subprocess
import sys
import tempfile

if "vgpreload" in os.environ.get("LD_PRELOAD", ""):
    # as tests/test_python.py: memcheck over the interpreter checks nothing
    # of gmss; the C tests (op2_write, punch_write, cli) run under valgrind
    print("1..0 # SKIP under valgrind")
    sys.exit(0)

import numpy as np  # noqa: E402

n_ok = 0
n_fail = 0
n_test = 0
# the punch writes %13.6E (7 significant digits): a value is within half a
# unit of its 7th digit, 5e-7 of it; 1e-6 leaves room for the rounding of
# the reference itself
PUNCH_REL = 1e-6


def check(cond, what):
    global n_ok, n_fail, n_test
    n_test += 1
    if cond:
        n_ok += 1
        print(f"ok {n_test} - {what}")
    else:
        n_fail += 1
        print(f"not ok {n_test} - {what}")


def skip(what, why):
    global n_test
    n_test += 1
    print(f"ok {n_test} - {what} # SKIP {why}")


# MSC's OP2 header columns (io/op2_write.c OW_*_CHARS): pyNastran reads
# SUBTITLE columns 68.. as "ADAPTIVITY INDEX=" / "SUPERELEMENT n" and LABEL
# columns 66.. as the subcase text
OP2_COLS = {"title": 128, "subtitle": 67, "label": 65}


def op2_cut(text, width):
    """text as the OP2 writer must store it: whole when it fits, else its
    first width - 3 characters (trailing blanks dropped) and '...'"""
    if len(text) <= width:
        return text
    return text[:width - 3].rstrip() + "..."


def demo_titles(d, pn):
    """session 12: the demo's default sample job has subtitles longer than
    67 characters ("BOUND thrust: SRS-COUPLED / LV RSS / SC RSS / TUNING
    NONE / UNITS NOT STATED"); pyNastran refused its OP2.  Now the OP2
    holds them cut to MSC's columns, the HDF5 whole."""
    import h5py
    with h5py.File(os.path.join(d, "gmss_sample.h5"), "r") as h:
        rs = h["/GMSS/RESULT_SETS"]
        full = {int(sc): {k: rs[k.upper()][i].decode().rstrip()
                          for k in OP2_COLS}
                for i, sc in enumerate(rs["SUBCASE"])}
    longest = max(len(v["subtitle"]) for v in full.values())
    check(longest > OP2_COLS["subtitle"],
          f"HDF5: the demo's subtitles are whole (longest {longest} "
          f"characters, more than the OP2's {OP2_COLS['subtitle']})")
    if not pn:
        skip("pyNastran reads the demo's OP2", "pyNastran absent")
        return
    code = (
        "import sys, json, numpy as np\n"
        "from pyNastran.op2.op2 import read_op2\n"
        "m = read_op2(sys.argv[1], debug=None, log=None)\n"
        "out = {}\n"
        "for sc, res in m.spc_forces.items():\n"
        "    sc = sc if np.ndim(sc) == 0 else sc[0]\n"
        "    out[int(sc)] = {'title': res.title, 'subtitle': res.subtitle,\n"
        "                    'label': res.label}\n"
        "print(json.dumps(out))\n")
    env = dict(os.environ)
    env["PYTHONPATH"] = pn
    env.pop("LD_PRELOAD", None)
    p = subprocess.run(["/usr/bin/python3", "-c", code,
                        os.path.join(d, "gmss_sample.op2")],
                       capture_output=True, text=True, env=env)
    if p.returncode != 0 and "No module named" in p.stderr:
        skip("pyNastran reads the demo's OP2", "pyNastran not importable")
        return
    import json
    try:
        got = {int(k): v for k, v in json.loads(p.stdout).items()}
    except ValueError:
        got = {}
    check(p.returncode == 0 and set(got) == set(full),
          f"pyNastran reads the demo's default OP2 (long subtitles): "
          f"{len(got)} of {len(full)} bound cases (exit {p.returncode}: "
          f"{p.stderr[-300:]!r})".replace("\n", " "))
    bad = [(sc, k, got[sc][k], full[sc][k]) for sc in got if sc in full
           for k in OP2_COLS
           if got[sc][k] != op2_cut(full[sc][k], OP2_COLS[k])]
    check(got and not bad,
          f"pyNastran: every case's title, subtitle and label = the HDF5's "
          f"cut to MSC's columns (title 128, subtitle 67, label 65, '...' "
          f"at a cut){': ' + repr(bad[:2]) if bad else ''}")


def main():
    try:
        import h5py
    except ImportError:
        print("1..0 # SKIP h5py absent")
        return 0
    import gmss
    exe = os.environ.get("GMSS_EXE", "gmss")
    with tempfile.TemporaryDirectory(prefix="gmss_iface_") as d:
        r = subprocess.run([exe, "demo", d], capture_output=True, text=True)
        check(r.returncode == 0, f"gmss demo ran (exit {r.returncode}: "
              f"{r.stderr[-300:]!r})")
        if r.returncode:
            return 1
        pn = os.environ.get("GMSS_PYNASTRAN") or (
            "/tmp/pynastran:/tmp/cpylog" if os.path.isdir("/tmp/pynastran")
            else "")
        demo_titles(d, pn)
        # the run below keeps the subtitles short (paper form only, units
        # SI; same interface force rows otherwise) so that its OP2 read
        # by pyNastran also held them whole before session 12
        ini = os.path.join(d, "sample.ini")
        with open(ini) as f:
            txt = f.read()
        txt = txt.replace("[job]\n", "[job]\nunits = SI\n", 1)
        txt = txt.replace("form = paper,srs-coupled", "form = paper", 1)
        with open(ini, "w") as f:
            f.write(txt)
        r = subprocess.run([exe, "run", ini], capture_output=True, text=True)
        check(r.returncode == 0, f"gmss run of the sample job, paper form, "
              f"units SI (exit {r.returncode}: {r.stderr[-300:]!r})")
        if r.returncode:
            return 1
        with h5py.File(os.path.join(d, "gmss_sample.h5"), "r") as h:
            ifc = np.array(h["/GMSS/BOUND/INTERFACE_FORCE"])
        ref = {int(row[0]): row[2:8] for row in ifc}
        check(len(ref) >= 1 and all(np.all(np.isfinite(v)) and
                                    np.all(v > 0) for v in ref.values()),
              f"HDF5: {len(ref)} bound cases with 6 positive interface force "
              f"bounds each")

        def from_gmss(path):
            f = gmss.File(path)
            out = {}
            for rs in f.result_sets:
                g = rs.grid("spc_force")
                out[rs.subcase] = (list(g.ids), np.array(g.values))
            return out

        op2 = from_gmss(os.path.join(d, "gmss_sample.op2"))
        ids_ok = all(v[0] == [116] for v in op2.values())
        exact = all(sc in op2 and np.array_equal(
            op2[sc][1][0], np.float32(ref[sc]).astype(np.float64))
            for sc in ref)
        check(set(op2) == set(ref) and ids_ok and exact,
              f"OP2 (gmss reader): OQG1 of every bound case ({len(op2)}) at "
              f"grid 116 = the float32 of the HDF5 values, exactly "
              f"(e.g. subcase {min(ref)}: "
              f"{np.array2string(op2.get(min(ref), ([], np.zeros((1, 6))))[1][0], max_line_width=10**6)} "
              f"vs {np.array2string(ref[min(ref)], max_line_width=10**6)})")
        pch = from_gmss(os.path.join(d, "gmss_sample.pch"))
        worst = max(float(np.max(np.abs(pch[sc][1][0] - ref[sc]) /
                                 np.abs(ref[sc])))
                    for sc in ref if sc in pch) if pch else float("inf")
        check(set(pch) == set(ref) and
              all(v[0] == [116] for v in pch.values()) and
              worst <= PUNCH_REL,
              f"punch (gmss reader): $SPCF of every bound case at grid 116 "
              f"= the HDF5 values within {PUNCH_REL:g} (worst {worst:.2g})")

        if not pn:
            skip("pyNastran reads the OQG1", "pyNastran absent")
        else:
            code = (
                "import sys, numpy as np\n"
                "from pyNastran.op2.op2 import read_op2\n"
                "m = read_op2(sys.argv[1], debug=None, log=None)\n"
                "for sc, res in sorted(m.spc_forces.items()):\n"
                "    sc = sc if np.ndim(sc) == 0 else sc[0]\n"
                "    print(int(sc), int(res.node_gridtype[0, 0]), "
                "' '.join(repr(float(x)) for x in res.data[0, 0, :6]))\n")
            env = dict(os.environ)
            env["PYTHONPATH"] = pn
            env.pop("LD_PRELOAD", None)
            p = subprocess.run(["/usr/bin/python3", "-c", code,
                                os.path.join(d, "gmss_sample.op2")],
                               capture_output=True, text=True, env=env)
            got = {}
            for line in p.stdout.splitlines():
                w = line.split()
                if len(w) == 8:
                    got[int(w[0])] = (int(w[1]), np.array(w[2:], float))
            if p.returncode != 0 and "No module named" in p.stderr:
                skip("pyNastran reads the OQG1", "pyNastran not importable")
            else:
                ok = set(got) == set(ref) and all(
                    got[sc][0] == 116 and np.array_equal(
                        got[sc][1], np.float32(ref[sc]).astype(np.float64))
                    for sc in ref)
                check(ok, f"pyNastran: spc_forces of every bound case at "
                      f"grid 116 = the float32 of the HDF5 values (exit "
                      f"{p.returncode}, {len(got)} subcases: "
                      f"{p.stderr[-300:]!r})".replace("\n", " "))
    print(f"1..{n_test}")
    return 1 if n_fail else 0


if __name__ == "__main__":
    sys.exit(main())
