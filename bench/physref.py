#!/usr/bin/python3 -I
"""physref.py — issue 16, session 12: the default job's bounds and gmss
verify's exact coupled transient over the sample generator's PHYSICAL
model (ref_coupled_*.csv: the assembled LV + spacecraft, all modes, its
own transient; shares nothing with the recovery).

For each problem: gmss demo --variant V; the sample's job with every
[bounds] rule key removed (the job defaults) and the OP2 spacecraft
(geometry: absolute accelerations, as bench/conservatism.py's abs jobs);
gmss verify; then per item class

  bound / physical peak      (the bound against the independent model)
  verify / physical peak     (gmss verify's exact transient against it:
                              the difference of the two transients)

for q_s of the modes with >= 0.5 % of the mass, the member loads and the
interface grid's absolute accelerations: min (item) / max.

Usage: bench/physref.py [--gmss PATH] [--problems V1,V2,...] [--keep DIR]
Standard library only.  Run it with nice.
"""
import csv
import os
import re
import shutil
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
PROBLEMS = ["default", "tuned", "offset", "inertia", "resonant", "cutoff"]
MASS_SHARE = 0.005
CBAR = ["BM1A", "BM2A", "BM1B", "BM2B", "TS1", "TS2", "AF", "TRQ"]
DOF = ["T1", "T2", "T3", "R1", "R2", "R3"]
DROP = ("form", "combine_lv", "combine_sc", "tuning", "base_floor",
        "massive_floor", "response_floor", "basename", "op2", "punch",
        "html")


def run(cmd):
    p = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                       text=True)
    if p.returncode:
        sys.exit("physref.py: %s failed (%d): %s" % (" ".join(cmd),
                                                     p.returncode,
                                                     p.stderr[-1500:]))
    return p.stdout, p.stderr


def write_job(d, extra=""):
    out = []
    for line in open(os.path.join(d, "sample.ini")):
        k = line.split("=")[0].strip()
        if k in DROP:
            continue
        if k == "spacecraft_modes":
            line = "spacecraft_modes = newsc_modes.op2\n"
        out.append(line)
        if line.startswith("[outputs]"):
            out.append("basename = pr\nop2 = no\npunch = no\nhtml = no\n")
        if line.startswith("[bounds]") and extra:
            out.append(extra + "\n")
    p = os.path.join(d, "pr.ini")
    open(p, "w").write("".join(out))
    return p


def refs(d):
    def rows(name):
        with open(os.path.join(d, name)) as f:
            return list(csv.DictReader(l for l in f if not l.startswith("#")))
    mem = {}
    for r in rows("ref_coupled_member_peaks.csv"):
        for c in CBAR:
            mem[(int(r["eid"]), c)] = float(r["peak_" + c])
    acc = {int(r["comp"]): float(r["peak_abs_accel"])
           for r in rows("ref_coupled_iface_accel.csv")}
    qs = {int(r["mode"]): float(r["peak_abs_q"])
          for r in rows("ref_coupled_qs_peaks.csv")}
    ig = int(re.search(r"(?m)^interface_grid\s*=\s*(\d+)",
                       open(os.path.join(d, "sample.ini")).read()).group(1))
    return mem, acc, qs, ig


def measure(d, csvp):
    mem, acc, qs, ig = refs(d)
    out = {"q_s": [], "members": [], "iface": []}
    with open(csvp) as f:
        for r in csv.DictReader(f):
            b, x = float(r["bound"]), float(r["exact_peak"])
            pk, cls = None, None
            if r["kind"] == "members":
                pk, cls = mem.get((int(r["id"]), r["component"])), "members"
            elif r["kind"] == "accelerations" and int(r["id"]) == ig:
                pk, cls = acc.get(DOF.index(r["component"]) + 1), "iface"
            elif (r["kind"] == "q_s" and r["mass_share"] and
                  float(r["mass_share"]) >= MASS_SHARE):
                pk, cls = qs.get(int(r["id"])), "q_s"
            if pk:
                out[cls].append((b / pk, x / pk, r["item"]))
    return out


def fmt(v, i):
    v = sorted(v, key=lambda t: t[i])
    return "%.4f (%s) / %.4f" % (v[0][i], v[0][2], v[-1][i]) if v else "-"


def main():
    a = sys.argv[1:]
    gmss = os.path.join(ROOT, "build", "gmss")
    probs, keep, extra = PROBLEMS, None, ""
    while a:
        o = a.pop(0)
        if o == "--gmss":
            gmss = a.pop(0)
        elif o == "--problems":
            probs = a.pop(0).split(",")
        elif o == "--keep":
            keep = a.pop(0)
        elif o == "--bounds":
            extra = a.pop(0).replace(";", "\n")
        else:
            sys.exit(__doc__)
    top = keep or tempfile.mkdtemp(prefix="gmss_physref_")
    print("| problem | class | bound / physical: min (item) / max | "
          "verify / physical: min (item) / max | bound < 1 x physical |")
    print("|---|---|---|---|---|")
    for v in probs:
        d = os.path.join(top, v)
        os.makedirs(d, exist_ok=True)
        run([gmss, "demo", d, "--variant", v, "--quiet"])
        job = write_job(d, extra)
        run([gmss, "verify", job, "--quiet"])
        m = measure(d, os.path.join(d, "pr_thrust_verify.csv"))
        for cls in ("q_s", "members", "iface"):
            below = sum(1 for t in m[cls] if t[0] < 1)
            print("| %s | %s | %s | %s | %d of %d |" % (
                v, cls, fmt(m[cls], 0), fmt(m[cls], 1), below,
                len(m[cls])))
        sys.stdout.flush()
    if not keep:
        shutil.rmtree(top)


if __name__ == "__main__":
    main()
