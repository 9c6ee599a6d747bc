#!/usr/bin/python3 -I
"""conservatism.py — issues 6 and 16: bound / exact coupled-transient peak on
six generated problems x three pair forms x three LV combination rules x two
spacecraft combination rules, written into doc/conservatism.md.

Only the gmss CLI is called (no library internals, no peers):

  for each problem (sample variant default, heavy, tuned, offset, inertia,
  resonant):
    gmss demo --variant V DIR --verbose        writes the problem + sample.ini
    DIR/conservatism.ini = sample.ini with
        [bounds] form = paper,exact,srs-coupled
                 combine_lv = abs,rss,qs+rss   combine_sc = abs,rss
                 tuning = none (the job default, written out)
    gmss verify DIR/conservatism.ini --json    bound + exact transient

Usage: bench/conservatism.py [--gmss PATH] [--work DIR] [--out FILE]
Defaults: ./build/gmss, a temporary directory, doc/conservatism.md (paths
relative to the source root = the parent of this file's directory).
Standard library only; deterministic (the runs are).
"""
import json
import os
import re
import subprocess
import sys
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
PROBLEMS = [
    ("default", "the sample (doc/sample.md)"),
    ("heavy", "heavy spacecraft: mass and stiffness x f, "
              "||M_ii||_F / ||M_RR||_F = 0.1"),
    ("tuned", "tuned: the spacecraft's main axial mode 1 % above the driven "
              "LV + M0 mode"),
    ("offset", "offset: an asymmetric spacecraft, centre of gravity 0.69 m "
               "off the axis (a 20x heavier and stiffer +y antenna)"),
    ("inertia", "inertia: the spacecraft's roll inertia about the interface "
                "10x the LV's"),
    ("resonant", "resonant: the thrust and lateral oscillations exactly on "
                 "LV + M0 modes, sustained (5 % and 2 % of the plateau)"),
]
SC_RULES = "abs,rss"
FORMS = ["paper", "exact", "srs-coupled"]
RULES = ["ABS", "RSS", "QS+RSS"]
KINDS = [("q_s", "q_s"), ("members", "member loads"),
         ("displacements", "displacements"),
         ("accelerations", "accelerations")]
# CBAR force columns as the punch reader names them (V1..V8, file order)
CBAR = {"V1": "BM1A", "V2": "BM2A", "V3": "BM1B", "V4": "BM2B", "V5": "TS1",
        "V6": "TS2", "V7": "AF", "V8": "TRQ"}
NWORST_DOC = 5
MARKER = "<!-- hand-written analysis below: kept by bench/conservatism.py -->"


def run(cmd):
    p = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                       text=True)
    if p.returncode != 0:
        sys.exit("conservatism.py: %s failed (%d): %s" %
                 (" ".join(cmd), p.returncode, p.stderr[-2000:]))
    return p.stdout, p.stderr


def job_text(sample_ini):
    t = open(sample_ini).read()
    repl = {"form": "paper,exact,srs-coupled", "combine_lv": "abs,rss,qs+rss",
            "combine_sc": SC_RULES, "tuning": "none", "basename": "conservatism",
            "html": "yes", "hdf5": "yes", "op2": "no", "punch": "no"}
    for k, v in repl.items():
        t, n = re.subn(r"(?m)^%s\s*=.*$" % re.escape(k), "%s = %s" % (k, v), t)
        if n != 1:
            sys.exit("conservatism.py: %s: key %s found %d times" %
                     (sample_ini, k, n))
    return t


def item_name(kind, w):
    if kind == "q_s":
        return "mode %d (%.4g Hz)" % (w["mode"], w["hz"])
    s = w["item"]
    if kind == "members":
        parts = s.split()
        if len(parts) == 3 and parts[2] in CBAR:
            s = "CBAR %s %s" % (parts[1], CBAR[parts[2]])
    return s.replace("grid ", "")


def fmt_stat(d, nkey):
    if not d or d.get(nkey, 0) == 0:
        return "-"
    return "%.3g / %.3g / %.3g (%d/%d)" % (d["min"], d["median"], d["max"],
                                          d["below_1"], d[nkey])


def main():
    args = sys.argv[1:]
    gmss = os.path.join(ROOT, "build", "gmss")
    work = None
    out = os.path.join(ROOT, "doc", "conservatism.md")
    while args:
        a = args.pop(0)
        if a == "--gmss":
            gmss = args.pop(0)
        elif a == "--work":
            work = args.pop(0)
        elif a == "--out":
            out = args.pop(0)
        else:
            sys.exit(__doc__)
    tmp = None
    if work is None:
        tmp = tempfile.TemporaryDirectory(prefix="gmss_conservatism_")
        work = tmp.name
    version = run([gmss, "--version"])[0].strip()
    results = []
    for variant, what in PROBLEMS:
        d = os.path.join(work, variant)
        os.makedirs(d, exist_ok=True)
        _, log = run([gmss, "demo", d, "--variant", variant, "--verbose"])
        m = re.search(r"sample problem \((\w+) variant: new-SC mass x "
                      r"([0-9.eE+-]+), stiffness x ([0-9.eE+-]+), mass ratio "
                      r"([0-9.eE+-]+)\)", log)
        info = {"variant": variant, "what": what,
                "mass_scale": float(m.group(2)) if m else float("nan"),
                "stiff_scale": float(m.group(3)) if m else float("nan"),
                "mass_ratio": float(m.group(4)) if m else float("nan")}
        job = os.path.join(d, "conservatism.ini")
        with open(job, "w") as f:
            f.write(job_text(os.path.join(d, "sample.ini")))
        t0 = time.time()
        js, vlog = run([gmss, "verify", job, "--json"])
        info["seconds"] = time.time() - t0
        summary = json.loads(js)
        if summary.get("status") != "ok":
            sys.exit("conservatism.py: %s: %s" % (job, summary.get("error")))
        info["summary"] = summary
        info["warnings"] = [l for l in vlog.splitlines() if "warning" in l]
        results.append(info)
        sys.stderr.write("%s: verify %.1f s\n" % (variant, info["seconds"]))
    write_doc(out, results, version)
    if tmp:
        tmp.cleanup()


def write_doc(path, results, version):
    L = []
    w = L.append
    w("# Conservatism on %d problems (issues 6 and 16)" % len(results))
    w("")
    w("Generated by `bench/conservatism.py` (%s) — re-run it to reproduce; "
      "every number below is from that run. Each problem is written by "
      "`gmss demo --variant V`, its job is the sample's job with `[bounds] "
      "form = paper,exact,srs-coupled`, `combine_lv = abs,rss,qs+rss`, "
      "`combine_sc = abs,rss` and `tuning = none` (the job default: no "
      "frequency tuning, alpha = 1), and `gmss verify` compares every bound "
      "with the peak of the same quantity in the exact coupled transient "
      "(method §9; `doc/verification.md`)." % version)
    w("")
    w("Quantities (the transient side; the bound side is method §8 with "
      "the SC rule of the row):")
    w("")
    w("- **q_s**: max |q_s(t)| for the 60 spacecraft modes;")
    w("- **member loads**: the 80 CBAR force components (10 elements x "
      "BM1A BM2A BM1B BM2B TS1 TS2 AF TRQ), Σ_s (C_ab φ_bs) q_s(t);")
    w("- **displacements**: T1..R3 at the 10 spacecraft grids, Σ_s φ_bs "
      "q_s(t) (relative to the interface);")
    w("- **accelerations**: the same DOFs, Σ_s φ_bs q̈_s(t), relative to "
      "the interface like the bound ω_s² φ_bs Q_s (the run has no "
      "truncation data, so the bound is the relative one).")
    w("")
    w("Cells are `min / median / max (items below 1 / items)` of bound / "
      "exact peak. Items whose exact peak is below 1e-9 of the largest of "
      "their kind and component are left out (the 6 interface DOFs of grid "
      "116, where both are 0). A ratio below 1 means the bound is not a "
      "bound for that item.")
    for r in results:
        s = r["summary"]
        ev = s["events"][0]
        v = ev["verify"]
        w("")
        w("## %s — %s" % (r["variant"], r["what"]))
        w("")
        w("New-SC mass x %.6g, stiffness x %.6g; mass ratio "
          "‖M_ii‖_F/‖M_RR‖_F = %.4g; spacecraft mass %.6g kg. Exact "
          "coupled interface acceleration peaks T1..R3: %s. gmss verify "
          "took %.1f s." % (r["mass_scale"], r["stiff_scale"],
                            r["mass_ratio"], s["spacecraft"]["mass"],
                            ", ".join("%.4g" % a
                                      for a in v["interface_accel_peak"]),
                            r["seconds"]))
        w("")
        w("| form | LV rule | SC rule | q_s | member loads | displacements "
          "| accelerations |")
        w("|---|---|---|---|---|---|---|")
        for c in v["cases"]:
            w("| %s | %s | %s | %s | %s | %s | %s |" % (
                c["form"], c["lv"], c.get("sc", "?"), fmt_stat(c, "modes"),
                fmt_stat(c.get("members"), "items"),
                fmt_stat(c.get("displacements"), "items"),
                fmt_stat(c.get("accelerations"), "items")))
        w("")
        w("Worst %d items per quantity (ratio):" % NWORST_DOC)
        w("")
        w("| form | LV rule | SC rule | q_s | member loads | displacements "
          "| accelerations |")
        w("|---|---|---|---|---|---|---|")
        for c in v["cases"]:
            cells = []
            for key, _ in KINDS:
                d = c if key == "q_s" else c.get(key, {})
                ws = d.get("worst", [])[:NWORST_DOC]
                cells.append("; ".join("%s: %.3g" % (item_name(key, x),
                                                     x["ratio"]) for x in ws)
                             or "-")
            w("| %s | %s | %s | %s |" % (c["form"], c["lv"], c.get("sc", "?"),
                                         " | ".join(cells)))
        if r["warnings"]:
            w("")
            w("Warnings of the run: " + " ".join(
                "`%s`" % x.strip() for x in sorted(set(r["warnings"]))))
    w("")
    # the hand-written analysis after MARKER is kept from the existing file
    tail = ""
    if os.path.exists(path):
        old = open(path).read()
        k = old.find(MARKER)
        if k >= 0:
            tail = old[k:]
    if not tail:
        tail = MARKER + "\n\n(analysis to be written)\n"
    with open(path + ".part", "w") as f:
        f.write("\n".join(L) + "\n" + tail)
    os.replace(path + ".part", path)


if __name__ == "__main__":
    main()
