#!/usr/bin/python3 -I
"""conservatism.py — issues 6 and 16: bound / exact coupled-transient peak on
eight generated problems x three pair forms x three LV combination rules x
two spacecraft combination rules, with and without the base-drive floor,
relative and absolute accelerations, written into doc/conservatism.md.

Only the gmss CLI is called (no library internals, no peers):

  for each problem (sample variant default, heavy, tuned, offset, inertia,
  resonant, cutoff, truncated):
    gmss demo --variant V DIR --verbose        writes the problem + sample.ini
    six jobs = sample.ini with [bounds] tuning = none and
      rel:        spacecraft_modes = newsc_modes.pch (no geometry: relative
                  accelerations), form = paper,exact,srs-coupled,
                  combine_lv = abs,rss,qs+rss, combine_sc = abs,rss,cqc,dsc,
                  base_floor = off
      abs:        spacecraft_modes = newsc_modes.op2 (geometry: the
                  truncation data, absolute accelerations), combine_lv =
                  abs,rss, combine_sc = abs,rss,cqc,dsc, the three forms,
                  base_floor = off
      abs+floor:  abs with [bounds] base_floor = on
      abs+floor+massive: abs+floor with [bounds] massive_floor = on (the
                  session-10 default; the jobs above set massive_floor = off)
      abs+floors+response: abs+floor+massive with response_floor = on
      abs+massive+response: the same with base_floor = off, LV rules ABS,
                  RSS and QS+RSS (its paper / QS+RSS / RSS case is the job
                  default since session 12; session 11: paper /
                  ABS / RSS case is the job default since session 11)
    the bounds of the last three also over the generator's physical
    references (ref_coupled_*.csv)
    gmss verify JOB --json                     bound + exact transient; every
                                               item in BASENAME_EVENT_verify.csv
  The truncated problem's bounds (12 of 60 modes, truncation corrections)
  are compared with the DEFAULT problem's exact peaks (the full 60-mode
  spacecraft, same event): the truncated run's own transient has 12 modes.

Usage: bench/conservatism.py [--gmss PATH] [--work DIR] [--out FILE] [--problems V1,V2,...]
Defaults: ./build/gmss, a temporary directory, doc/conservatism.md (paths
relative to the source root = the parent of this file's directory).
Standard library only; deterministic (the runs are).  Run it with nice.
"""
import csv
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
    ("cutoff", "cutoff: an engine cut-off event that starts from the "
               "steady-thrust equilibrium (not at rest)"),
    ("truncated", "truncated: the default problem with the lowest 20 % of "
                  "the spacecraft's modes (12 of 60, up to 39.6 Hz) and the "
                  "truncation corrections (LTM run, geometry); compared "
                  "with the default problem's full 60-mode exact peaks"),
]
JOBS = [
    ("rel", {"spacecraft_modes": "newsc_modes.pch",
             "form": "paper,exact,srs-coupled",
             "combine_lv": "abs,rss,qs+rss", "combine_sc": "abs,rss,cqc,dsc"},
     "base_floor = off\nmassive_floor = off\nresponse_floor = off"),
    ("abs", {"spacecraft_modes": "newsc_modes.op2",
             "form": "paper,exact,srs-coupled",
             "combine_lv": "abs,rss", "combine_sc": "abs,rss,cqc,dsc"},
     "base_floor = off\nmassive_floor = off\nresponse_floor = off"),
    ("abs+floor", {"spacecraft_modes": "newsc_modes.op2",
                   "form": "paper,exact,srs-coupled",
                   "combine_lv": "abs,rss", "combine_sc": "abs,rss,cqc,dsc"},
     "base_floor = on\nmassive_floor = off\nresponse_floor = off"),
    # issue 16, the massive-mode floor (doc/bounds.md): the job default
    ("abs+floor+massive", {"spacecraft_modes": "newsc_modes.op2",
                           "form": "paper,exact,srs-coupled",
                           "combine_lv": "abs,rss", "combine_sc": "abs,rss,cqc,dsc"},
     "base_floor = on\nmassive_floor = on\nresponse_floor = off"),
    # issue 16, session 11: the response floor (doc/bounds.md "Response
    # floor"): every member load, displacement, acceleration and interface
    # force >= the massive-mode floor's transients' peaks
    ("abs+floors+response", {"spacecraft_modes": "newsc_modes.op2",
                             "form": "paper,srs-coupled",
                             "combine_lv": "abs,rss",
                             "combine_sc": "abs,rss,cqc,dsc"},
     "base_floor = on\nmassive_floor = on\nresponse_floor = on"),
    # its paper / QS+RSS / RSS case is the job default since session 12
    ("abs+massive+response", {"spacecraft_modes": "newsc_modes.op2",
                              "form": "paper,srs-coupled",
                              "combine_lv": "abs,rss,qs+rss",
                              "combine_sc": "abs,rss,cqc,dsc"},
     "base_floor = off\nmassive_floor = on\nresponse_floor = on"),
]
# the jobs whose bounds are also compared with the sample generator's
# physical references (ref_coupled_*.csv: the assembled physical model's
# own exact transient, no recovered LV modes): the independent evidence
PHYS_JOBS = ("abs+floor+massive", "abs+floors+response",
             "abs+massive+response")
KINDS = [("q_s", "q_s"), ("q_s_massive", "q_s (≥ 0.5 % mass)"),
         ("members", "member loads"), ("displacements", "displacements"),
         ("accelerations", "accelerations"),
         ("interface_force", "interface forces")]
MASS_SHARE = 0.005
# CBAR force columns as the punch reader names them (V1..V8, file order)
CBAR = {"V1": "BM1A", "V2": "BM2A", "V3": "BM1B", "V4": "BM2B", "V5": "TS1",
        "V6": "TS2", "V7": "AF", "V8": "TRQ"}
NWORST_DOC = 3
MARKER = "<!-- hand-written analysis below: kept by bench/conservatism.py -->"


def run(cmd):
    p = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                       text=True)
    if p.returncode != 0:
        sys.exit("conservatism.py: %s failed (%d): %s" %
                 (" ".join(cmd), p.returncode, p.stderr[-2000:]))
    return p.stdout, p.stderr


def job_text(sample_ini, name, keys, extra):
    t = open(sample_ini).read()
    repl = {"tuning": "none", "basename": "cons_" + name.replace("+", "_"),
            "html": "no", "hdf5": "yes", "op2": "no", "punch": "no"}
    repl.update(keys)
    # [bounds] keys the sample job leaves to the defaults (form,
    # combine_lv, combine_sc since session 10) are added to its section
    bounds_keys = ("form", "combine_lv", "combine_sc", "tuning")
    for k, v in repl.items():
        t, n = re.subn(r"(?m)^%s\s*=.*$" % re.escape(k), "%s = %s" % (k, v), t)
        if n == 0 and k in bounds_keys and t.count("[bounds]\n") == 1:
            t = t.replace("[bounds]\n", "[bounds]\n%s = %s\n" % (k, v), 1)
            n = 1
        if n != 1:
            sys.exit("conservatism.py: %s: key %s found %d times" %
                     (sample_ini, k, n))
    if extra:
        t = t.replace("[bounds]\n", "[bounds]\n%s\n" % extra, 1)
    return t


def read_items(path):
    """{(form, lv, sc): {kind: {item: (bound, peak, share)}}}"""
    out = {}
    with open(path) as f:
        for r in csv.DictReader(f):
            key = (r["form"], r["lv_rule"], r["sc_rule"])
            share = float(r["mass_share"]) if r["mass_share"] else None
            out.setdefault(key, {}).setdefault(r["kind"], {})[r["item"]] = (
                float(r["bound"]), float(r["exact_peak"]), share)
    return out


def read_phys(d):
    """The sample generator's physical references of problem dir d (the
    assembled model's exact coupled transient, samples/README.md):
    ({(eid, comp): peak}, {comp 1..6: peak}, {mode: peak}, interface grid)
    or None when absent."""
    try:
        mem, acc, qs = {}, {}, {}
        with open(os.path.join(d, "ref_coupled_member_peaks.csv")) as f:
            rows = [l for l in f if not l.startswith("#")]
        for r in csv.DictReader(rows):
            for k, v in r.items():
                if k.startswith("peak_"):
                    mem[(int(r["eid"]), k[5:])] = float(v)
        with open(os.path.join(d, "ref_coupled_iface_accel.csv")) as f:
            rows = [l for l in f if not l.startswith("#")]
        for r in csv.DictReader(rows):
            acc[int(r["comp"])] = float(r["peak_abs_accel"])
        with open(os.path.join(d, "ref_coupled_qs_peaks.csv")) as f:
            rows = [l for l in f if not l.startswith("#")]
        for r in csv.DictReader(rows):
            qs[int(r["mode"])] = float(r["peak_abs_q"])
        ig = int(re.search(r"(?m)^interface_grid\s*=\s*(\d+)",
                           open(os.path.join(d, "sample.ini")).read()).group(1))
        return mem, acc, qs, ig
    except (OSError, KeyError, ValueError, AttributeError):
        return None


def phys_ratios(d, csvp):
    """{(form, lv, sc): {"members": [(ratio, item)], "iface_acc": [...],
    "q_s_massive": [...]}}: bounds of the verify CSV over the physical
    references (None without them)."""
    ph = read_phys(d)
    if ph is None:
        return None
    mem, acc, qs, ig = ph
    comps = ["T1", "T2", "T3", "R1", "R2", "R3"]
    out = {}
    with open(csvp) as f:
        for r in csv.DictReader(f):
            key = (r["form"], r["lv_rule"], r["sc_rule"])
            o = out.setdefault(key, {"members": [], "iface_acc": [],
                                     "q_s_massive": []})
            b = float(r["bound"])
            if r["kind"] == "members":
                pk = mem.get((int(r["id"]), r["component"]))
                if pk:
                    o["members"].append((b / pk, r["item"]))
            elif r["kind"] == "accelerations" and int(r["id"]) == ig:
                pk = acc.get(comps.index(r["component"]) + 1)
                if pk:
                    o["iface_acc"].append((b / pk, r["item"]))
            elif (r["kind"] == "q_s" and r["mass_share"] and
                  float(r["mass_share"]) >= MASS_SHARE):
                pk = qs.get(int(r["id"]))
                if pk:
                    o["q_s_massive"].append((b / pk, r["item"]))
    for o in out.values():
        for v in o.values():
            v.sort()
    return out


def stats(items, ref=None, massive=False):
    """ratios of one kind: [(ratio, item)] ascending; with ref (the same
    kind's items of another run), bound / ref peak."""
    rs = []
    for it, (b, pk, share) in items.items():
        if massive and not (share is not None and share >= MASS_SHARE):
            continue
        if ref is not None:
            if it not in ref:
                continue
            pk = ref[it][1]
        if pk > 0:
            rs.append((b / pk, it))
    rs.sort()
    return rs


def fmt(rs):
    if not rs:
        return "-"
    n = len(rs)
    return "%.3g / %.3g / %.3g (%d/%d)" % (rs[0][0], rs[n // 2][0],
                                          rs[-1][0],
                                          sum(1 for r in rs if r[0] < 1), n)


def item_name(kind, s):
    if kind == "members":
        parts = s.split()
        if len(parts) == 3 and parts[2] in CBAR:
            s = "CBAR %s %s" % (parts[1], CBAR[parts[2]])
    return s.replace("grid ", "")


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
        elif a == "--problems":  # a comma list of variants (default: all)
            keep = args.pop(0).split(",")
            PROBLEMS[:] = [p for p in PROBLEMS if p[0] in keep]
        elif a == "--jobs":  # a comma list of job names (default: all)
            keepj = args.pop(0).split(",")
            JOBS[:] = [j for j in JOBS if j[0] in keepj]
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
                "mass_ratio": float(m.group(4)) if m else float("nan"),
                "jobs": {}, "seconds": 0.0, "warnings": set()}
        for name, keys, extra in JOBS:
            job = os.path.join(d, "cons_%s.ini" % name.replace("+", "_"))
            with open(job, "w") as f:
                f.write(job_text(os.path.join(d, "sample.ini"), name, keys,
                                 extra))
            t0 = time.time()
            js, vlog = run([gmss, "verify", job, "--json"])
            info["seconds"] += time.time() - t0
            summary = json.loads(js)
            if summary.get("status") != "ok":
                sys.exit("conservatism.py: %s: %s" % (job,
                                                      summary.get("error")))
            ev = summary["events"][0]
            csvp = os.path.join(d, "cons_%s_%s_verify.csv" %
                                (name.replace("+", "_"), ev["event"]))
            info["jobs"][name] = {"summary": summary,
                                  "items": read_items(csvp),
                                  "phys": phys_ratios(d, csvp)}
            info["warnings"].update(l.strip() for l in vlog.splitlines()
                                    if "warning" in l)
        results.append(info)
        sys.stderr.write("%s: verify %.1f s\n" % (variant, info["seconds"]))
    write_doc(out, results, version)
    if tmp:
        tmp.cleanup()


def write_summary(w, results):
    """Issue 16: where the member-load medians come from, and the
    candidates over all problems (generated)."""
    probs = [r for r in results if r["variant"] != "truncated"]
    if not probs:
        return

    def med(r, job, key, kind="members"):
        it = r["jobs"].get(job, {}).get("items", {}).get(key, {})
        rs = stats(it.get("q_s" if kind == "q_s_massive" else kind, {}),
                   None, kind == "q_s_massive")
        return rs[len(rs) // 2][0] if rs else float("nan")

    w("")
    w("## Where the member-load medians come from (generated)")
    w("")
    w("Median of bound / exact peak over the member loads, paper form. "
      "*none*: job *abs* (no floor); *+base*: *abs+floor*; *+both*: "
      "*abs+floor+massive*. The factor of ABS over LV modes is ABS/ABS "
      "over RSS/ABS, that of ABS over spacecraft modes ABS/ABS over "
      "ABS/RSS, that of the floors *+both* over *none*.")
    w("")
    w("| problem | ABS/ABS none | RSS/ABS none | ABS/RSS none | RSS/RSS none "
      "| ABS/ABS +base | ABS/ABS +both | RSS/RSS +both | LV ABS factor | "
      "SC ABS factor | floors factor (ABS/ABS) | floors factor (RSS/RSS) |")
    w("|---|" + "---|" * 11)
    for r in probs:
        a = {k: med(r, j, ("paper",) + k2) for k, (j, k2) in {
            "aa": ("abs", ("ABS", "ABS")), "ra": ("abs", ("RSS", "ABS")),
            "ar": ("abs", ("ABS", "RSS")), "rr": ("abs", ("RSS", "RSS")),
            "aab": ("abs+floor", ("ABS", "ABS")),
            "aam": ("abs+floor+massive", ("ABS", "ABS")),
            "rrm": ("abs+floor+massive", ("RSS", "RSS"))}.items()}
        w("| %s | %s |" % (r["variant"], " | ".join("%.3g" % x for x in (
            a["aa"], a["ra"], a["ar"], a["rr"], a["aab"], a["aam"],
            a["rrm"], a["aa"] / a["ra"], a["aa"] / a["ar"],
            a["aam"] / a["aa"], a["rrm"] / a["rr"]))))
    cands = []
    for name in PHYS_JOBS:
        keys = []
        for r in probs:
            for k in r["jobs"].get(name, {}).get("items", {}):
                if k not in keys:
                    keys.append(k)
        cands += [(name, k) for k in keys]
    if not cands:
        return
    w("")
    w("## Candidates for the recommended analysis over the problems "
      "(generated)")
    w("")
    w("Per problem: member-load median of bound / `gmss verify` peak; "
      "then the items below 1 against verify over q_s (≥ 0.5 %% mass), "
      "member loads, displacements, accelerations and interface forces; "
      "then the smallest member-load ratio against the physical model "
      "(`ref_coupled_member_peaks.csv`); then how many member loads "
      "the response floor set (ratio 1 x verify or more by construction; "
      "`-`: no response floor). Problems: %s." %
      ", ".join(r["variant"] for r in probs))
    w("")
    w("| job | form | LV | SC | " + " | ".join(r["variant"] for r in probs) +
      " | largest median |")
    w("|---|---|---|---|" + "---|" * (len(probs) + 1))
    for name, key in cands:
        cells, worst = [], 0.0
        for r in probs:
            jb = r["jobs"].get(name)
            if not jb or key not in jb["items"]:
                cells.append("-")
                continue
            m = med(r, name, key)
            worst = max(worst, m)
            below = 0
            for kind in ("q_s_massive", "members", "displacements",
                         "accelerations", "interface_force"):
                k2 = "q_s" if kind == "q_s_massive" else kind
                below += sum(1 for x in stats(jb["items"][key].get(k2, {}),
                                              None, kind == "q_s_massive")
                             if x[0] < 1)
            pm = "-"
            if jb["phys"] and key in jb["phys"] and jb["phys"][key]["members"]:
                pm = "%.3g" % jb["phys"][key]["members"][0][0]
            nby = "-"
            for cs in jb["summary"]["events"][0].get("verify", {}).get(
                    "cases", []):
                if (cs.get("form"), cs.get("lv"), cs.get("sc")) == key and \
                        "set_by_response_floor" in cs.get("members", {}):
                    nby = "%d" % cs["members"]["set_by_response_floor"]
            cells.append("%.3g; %d; %s; %s" % (m, below, pm, nby))
        w("| %s | %s | %s | %s | %s | %.3g |" % (name, key[0], key[1], key[2],
                                                " | ".join(cells), worst))


def write_expected(w, results):
    """Issue 16, session 12: the run's own estimate of the member-load
    median (summary JSON expected_conservatism: bound / the response
    floor's coupled-transient envelope) beside verify's, for the default
    case (paper / QS+RSS / RSS of abs+massive+response)."""
    key = ("paper", "QS+RSS", "RSS")
    rows = []
    for r in results:
        jb = r["jobs"].get("abs+massive+response")
        if not jb or key not in jb["items"]:
            continue
        rs = stats(jb["items"][key].get("members", {}))
        vmed = rs[len(rs) // 2][0] if rs else float("nan")
        est = None
        for o in jb["summary"]["events"][0].get("expected_conservatism", []):
            if (o.get("form"), o.get("lv"), o.get("sc")) == key:
                est = o
        rows.append((r["variant"], vmed, est))
    if not rows:
        return
    w("")
    w("## Expected conservatism (generated)")
    w("")
    w("The job default (paper / QS+RSS / RSS, massive and response "
      "floors): the member-load median of bound / `gmss verify` peak, the "
      "run's own estimate of it before verify (summary JSON "
      "`expected_conservatism`: bound / the response floor's "
      "coupled-transient envelope, doc/bounds.md \"Expected "
      "conservatism\"), whether the run warned (estimate above 2.5), and "
      "the massive mode that carries it with its dominant LV term.")
    w("")
    w("| problem | verify median | run's estimate | warned | mode (Hz, "
      "share) | its Q_s / coupled peak | dominant LV term (Hz, share of "
      "Q_s²) |")
    w("|---|---|---|---|---|---|---|")
    for v, vmed, o in rows:
        if not o:
            w("| %s | %.3g | - | - | - | - | - |" % (v, vmed))
            continue
        mode = "-" if "mode" not in o else "%d (%.4g, %.2g %s)" % (
            o["mode"], o["mode_hz"], o["mode_share"], o["mode_dir"])
        lv = "-" if o.get("lv_term") is None else "%d (%.4g, %.2g)" % (
            o["lv_term"], o["lv_hz"], o["lv_share"])
        w("| %s | %.3g | %.3g | %s | %s | %.3g | %s |" % (
            v, vmed, o["member_median_over_floor"] or float("nan"),
            "yes" if o["warned"] else "no", mode,
            o.get("mode_Q_over_peak", float("nan")), lv))



def write_per_term(w, results):
    """Issue 16, session 13: where the named mode's dominant LV term is too
    large (summary JSON expected_conservatism, core/bound.c
    gm_bound_pair_terms_eval PT-1), the default case of
    abs+massive+response."""
    key = ("paper", "QS+RSS", "RSS")
    rows = []
    for r in results:
        jb = r["jobs"].get("abs+massive+response")
        if not jb:
            continue
        for o in jb["summary"]["events"][0].get("expected_conservatism", []):
            if (o.get("form"), o.get("lv"), o.get("sc")) == key and \
                    o.get("mode") is not None:
                rows.append((r["variant"], o))
    if not rows:
        return

    def g(o, k):
        v = o.get(k)
        return "-" if v is None else "%.4g" % v

    def q(a, b):
        return "-" if a is None or b is None or not b else "%.3g" % (a / b)
    w("")
    w("## Per-term measurement (generated)")
    w("")
    w("The job default (paper / QS+RSS / RSS, floors), the massive mode "
      "the expected-conservatism figure names and its dominant LV term l "
      "(summary JSON `expected_conservatism`; doc/bounds.md \"Per-term "
      "parts\"): Q_s of the mode and its coupled-transient envelope "
      "Q_s,massive; the term Q_sl in the paper and the exact (impulse) "
      "forms from the same v0; the pair alone driven by its own LV + M0 "
      "forcing F_l(t) (PT-1; for the rigid-body term the rigid-body modes "
      "with the mode); R = ω1/ω_s, μ; the v0 spectrum's peak frequency; "
      "every term of the mode forced alone, QS+RSS, over Q_s,massive "
      "(below 1: pairs alone are no bound).")
    w("")
    w("| problem | mode (Hz) | l (Hz, share) | Q_s / Q_s,massive | paper / "
      "exact | Q_sl / pair forced | R | μ | v0 peak Hz | forced QS+RSS / "
      "Q_s,massive |")
    w("|---|---|---|---|---|---|---|---|---|---|")
    for v, o in rows:
        lv = "rigid-body term" if not o.get("lv_hz") else "%d (%.4g, %.2g)" \
            % (o["lv_term"], o["lv_hz"], o["lv_share"])
        if not o.get("lv_hz") and o.get("lv_share") is not None:
            lv += " (%.2g)" % o["lv_share"]
        w("| %s | %d (%.4g) | %s | %s | %s | %s | %s | %s | %s | %s |" % (
            v, o["mode"], o["mode_hz"], lv,
            q(o.get("mode_Q"), o.get("mode_Q_massive")),
            q(o.get("lv_term_Q_paper"), o.get("lv_term_Q_exact")),
            q(o.get("lv_term_Q"), o.get("lv_term_Q_forced")),
            g(o, "lv_term_R"), g(o, "lv_term_mu"),
            g(o, "lv_term_f_peak_hz") if o.get("lv_hz") else "-",
            q(o.get("mode_Q_forced_qsrss"), o.get("mode_Q_massive"))))


def write_doc(path, results, version):
    L = []
    w = L.append
    w("# Conservatism on %d problems (issues 6 and 16)" % len(results))
    w("")
    w("Generated by `bench/conservatism.py` (%s) — re-run it to reproduce; "
      "every number below is from that run. Each problem is written by "
      "`gmss demo --variant V`; its jobs are the sample's job with "
      "`tuning = none` and: **rel** — `base_floor = off`, the punch "
      "spacecraft (no geometry, "
      "accelerations relative to the interface), `form = "
      "paper,exact,srs-coupled`, `combine_lv = abs,rss,qs+rss`, `combine_sc "
      "= abs,rss,cqc,dsc`; **abs** — the OP2 spacecraft with geometry (truncation "
      "data: accelerations absolute), LV rules ABS and RSS, `base_floor = "
      "off`; **abs+floor** — "
      "abs with `base_floor = on` (doc/bounds.md, \"Base-drive floor\"); "
      "**abs+floor+massive** — abs+floor with `massive_floor = on` "
      "(doc/bounds.md, \"Massive-mode floor\"; the job default of "
      "session 10); **abs+floors+response** — abs+floor+massive with "
      "`response_floor = on` (doc/bounds.md, \"Response floor\"), forms "
      "paper and srs-coupled; **abs+massive+response** — the same with "
      "`base_floor = off` and LV rules ABS, RSS and QS+RSS (its paper / "
      "QS+RSS / RSS row is the job default since session 12; session 11: "
      "paper / ABS / RSS). The jobs before them set `massive_floor = off` "
      "or `response_floor = off`. "
      "`gmss verify` compares every bound with the peak of the same "
      "quantity in the exact coupled transient (method §9; "
      "`doc/verification.md`); the numbers here are read from its "
      "`BASENAME_EVENT_verify.csv` (every item, full precision)." % version)
    w("")
    w("Quantities: **q_s** every spacecraft mode; **q_s (≥ 0.5 %% mass)** "
      "the modes with max_i m_si²/M_ii(i,i) ≥ %g (the issue-16 goal); "
      "**member loads** the 80 CBAR force components; **displacements** "
      "T1..R3 at the spacecraft grids (relative to the interface); "
      "**accelerations** the same DOFs, relative in *rel*, absolute (with "
      "the interface grid's own motion) in *abs*; **interface forces** "
      "the spacecraft's 6 interface force and moment components "
      "(doc/bounds.md \"Interface force and moment\"). Cells are `min / median "
      "/ max (items below 1 / items)` of bound / exact peak. Items whose "
      "exact peak is below 1e-9 of the largest of their kind and component "
      "are left out. A ratio below 1 means the bound is not a bound for "
      "that item." % MASS_SHARE)
    ref_items = None
    for r in results:
        w("")
        w("## %s — %s" % (r["variant"], r["what"]))
        w("")
        s0 = r["jobs"][JOBS[0][0]]["summary"]
        v = s0["events"][0]["verify"]
        w("New-SC mass x %.6g, stiffness x %.6g; mass ratio "
          "‖M_ii‖_F/‖M_RR‖_F = %.4g; spacecraft mass %.6g kg, %d modes. "
          "Exact coupled interface acceleration peaks T1..R3: %s. The %d "
          "gmss verify runs took %.1f s." % (
              r["mass_scale"], r["stiff_scale"], r["mass_ratio"],
              s0["spacecraft"]["mass"], s0["spacecraft"]["modes"],
              ", ".join("%.4g" % a for a in v["interface_accel_peak"]),
              len(r["jobs"]), r["seconds"]))
        if r["variant"] == "default":
            ref_items = {k: r["jobs"][k]["items"] for k in r["jobs"]}
        use_ref = r["variant"] == "truncated" and ref_items is not None
        if use_ref:
            w("")
            w("Ratios: this run's bounds over the **default** problem's "
              "exact peaks (all 60 modes); q_s over the 12 kept modes.")
        w("")
        w("| job | form | LV rule | SC rule | " +
          " | ".join(k[1] for k in KINDS) + " |")
        w("|---|---|---|---|" + "---|" * len(KINDS))
        worst_rows = []
        for name, _, _ in JOBS:
            items = r["jobs"][name]["items"]
            for key in items:
                cells = []
                wc = []
                for kind, _ in KINDS:
                    k2 = "q_s" if kind == "q_s_massive" else kind
                    it = items[key].get(k2, {})
                    ref = None
                    if use_ref:
                        ref = ref_items[name].get(key, {}).get(k2, {})
                    rs = stats(it, ref, kind == "q_s_massive")
                    cells.append(fmt(rs))
                    wc.append("; ".join("%s: %.3g" % (item_name(k2, x[1]),
                                                      x[0])
                                        for x in rs[:NWORST_DOC]) or "-")
                w("| %s | %s | %s | %s | %s |" % (name, key[0], key[1],
                                                  key[2], " | ".join(cells)))
                worst_rows.append((name, key, wc))
        w("")
        w("Worst %d items per quantity (ratio):" % NWORST_DOC)
        w("")
        w("| job | form | LV rule | SC rule | " +
          " | ".join(k[1] for k in KINDS) + " |")
        w("|---|---|---|---|" + "---|" * len(KINDS))
        for name, key, wc in worst_rows:
            w("| %s | %s | %s | %s | %s |" % (name, key[0], key[1], key[2],
                                              " | ".join(wc)))
        prow = [(name, key, r["jobs"][name]["phys"][key])
                for name in PHYS_JOBS if name in r["jobs"] and
                r["jobs"][name]["phys"] for key in r["jobs"][name]["phys"]]
        if prow and not use_ref:
            w("")
            w("Against the physical model (the generator's "
              "`ref_coupled_*.csv`: the assembled model's own exact coupled "
              "transient, no recovered LV modes — independent of `gmss "
              "verify` and of the response floor):")
            w("")
            w("| job | form | LV rule | SC rule | q_s (≥ 0.5 % mass) | "
              "member loads | interface grid absolute accelerations |")
            w("|---|---|---|---|---|---|---|")
            for name, key, o in prow:
                w("| %s | %s | %s | %s | %s | %s | %s |" % (
                    name, key[0], key[1], key[2], fmt(o["q_s_massive"]),
                    fmt(o["members"]), fmt(o["iface_acc"])))
        if r["warnings"]:
            w("")
            w("Warnings of the runs: " + " ".join(
                "`%s`" % x for x in sorted(r["warnings"])))
    write_summary(w, results)
    write_expected(w, results)
    write_per_term(w, results)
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
