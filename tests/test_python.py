#!/usr/bin/python3
"""test_python.py -- the Python package gmss (python/gmss) over the built
libgmss.so.1 ($GMSS_LIBRARY), run by `meson test python` with Debian's
/usr/bin/python3.  Skips (exit 77) without numpy.

References are independent of the package: a punch file this test writes
by hand (its values chosen here), the `gmss` command's readings of the
same files ($GMSS_EXE), the peer-data facts pyNastran read
($GMSS_SHARED/peer-data/README.md; skipped when absent), and three
different readers (OP2, HDF5, punch) of the same bound result sets.
"""
import logging
import math
import os
import subprocess
import sys
import tempfile
import unittest

if "vgpreload" in os.environ.get("LD_PRELOAD", ""):
    # memcheck over the interpreter and numpy checks little of gmss and
    # takes many minutes; the plain and ASan passes run this test, and
    # valgrind runs over the C tests of the same calls (abi_host, abi_v1)
    print("1..0 # SKIP under valgrind")
    sys.exit(77)

try:
    import numpy as np
except ImportError:
    print("1..0 # SKIP numpy is not importable (apt-get install "
          "python3-numpy)")
    sys.exit(77)

import gmss  # noqa: E402

EXE = os.environ.get("GMSS_EXE", "gmss")
SHARED = os.environ.get("GMSS_SHARED", "")
PEER = os.path.join(SHARED, "peer-data") if SHARED else ""

# Single-precision files hold floats: two readers of the same float agree
# exactly, a float against a double of the same value to float rounding.
FLOAT_RTOL = 2.0 ** -23
# pyYeti's SolveUnc against the sample generator's exact integration of
# the same piecewise-linear force: both exact for that forcing, so only
# round-off differs: measured 7.1e-10 on Q_s (test_pyyeti_solveunc)
PYYETI_RTOL = 1e-8
# A Craig-Bampton spacecraft whose q-set is rotated by an orthogonal
# matrix against the same model with its modal q-set: the eigen-solution
# (dsygvd) and the OTM products add round-off of order cond * eps; the
# sample's lambda_max / lambda_min is ~1e5 (doc/craig-bampton.md: 1.5e-5
# allowed for 10-digit text); measured: omega_s 4.0e-13, Q_s 1.0e-10
# relative, member / grid bounds 9.0e-13 of each quantity's largest
CB_ROTATED_RTOL = 1e-8
# pyYeti's cbcheck on its own matrices against gmss's CB route on the same
# matrices: a modal q-set gives the same arithmetic (sqrt of the diagonal,
# M_qb times the rigid-body modes), so only summation order differs
# (measured: omega_s, m_si^2 equal, M_ii 1.4e-16 of its largest entry)
CB_PYYETI_RTOL = 1e-12
# M_ii against pyYeti's stiffness-based rigid-body mass (rigid modes from
# K's null space, not from the geometry): measured 2.3e-11 of its largest
CB_PYYETI_RBS_RTOL = 1e-9


def punch_line(out, content):
    out.append(f"{content:<72.72}{len(out) + 1:8d}")


def write_punch(path, subcase, title, modes, points, shapes, dmig=None):
    """A NASTRAN punch file written here, not by gmss: modes [(id, eig)],
    points [(id, 'G'|'S')] (file order), shapes[k][p] 6 (or 1) values,
    dmig (name, [(gj, cj, gi, ci, a)]) as a free-field square matrix."""
    lines = []
    for k, (mid, eig) in enumerate(modes):
        for text in (f"$TITLE   = {title}", "$SUBTITLE=", "$LABEL   =",
                     "$EIGENVECTOR", "$REAL OUTPUT",
                     f"$SUBCASE ID = {subcase:11d}",
                     f"$EIGENVALUE = {eig:15.7E}  MODE = {mid:5d}"):
            punch_line(lines, text)
        for p, (pid, ptype) in enumerate(points):
            v = shapes[k][p] if ptype == "G" else shapes[k][p][:1]
            head = f"{pid:10d}{ptype:>8}" + "".join(f"{x:18.6E}"
                                                     for x in v[:3])
            punch_line(lines, head)
            if len(v) > 3:
                punch_line(lines, "-CONT-            "
                           + "".join(f"{x:18.6E}" for x in v[3:]))
    text = "\n".join(lines) + "\n"
    if dmig:
        name, terms = dmig
        text += f"DMIG,{name},0,1,2,0\n"
        for gj, cj, gi, ci, a in terms:
            text += f"DMIG,{name},{gj},{cj},,{gi},{ci},{a!r}\n"
    with open(path, "w") as f:
        f.write(text)


def cli(*args):
    return subprocess.run([EXE, *args], check=True, capture_output=True,
                          text=True).stdout


class Punch(unittest.TestCase):
    """A punch file with values chosen here (exact at 7 digits)."""

    @classmethod
    def setUpClass(cls):
        cls.dir = tempfile.TemporaryDirectory(prefix="gmss_py_")
        cls.path = os.path.join(cls.dir.name, "hand.pch")
        cls.modes = [(3, 400.0), (1, 0.0), (2, 100.0)]  # out of id order
        cls.points = [(30, "G"), (10, "G"), (20, "S")]
        cls.shape = [[[0.5 * (k + 1) + p + 0.125 * c for c in range(6)]
                      for p in range(3)] for k in range(3)]
        cls.dmig = ("KSQ", [(10, 1, 10, 1, 2.5), (10, 1, 30, 2, -0.75),
                            (30, 2, 30, 2, 4.0)])
        write_punch(cls.path, 5, "HAND PUNCH", cls.modes, cls.points,
                    cls.shape, cls.dmig)
        cls.f = gmss.File(cls.path)

    @classmethod
    def tearDownClass(cls):
        cls.f.close()
        cls.dir.cleanup()

    def test_format_and_subcases(self):
        self.assertEqual(self.f.format.format, "punch")
        self.assertEqual(self.f.subcases, [5])
        self.assertEqual(self.f.title(5), "HAND PUNCH")

    def test_modes_table(self):
        m = self.f.modes()
        self.assertEqual(m.dtype.names, ("id", "eigenvalue", "radians",
                                         "cycles", "genmass"))
        self.assertEqual(list(m["id"]), [1, 2, 3])  # ascending
        self.assertEqual(list(m["eigenvalue"]), [0.0, 100.0, 400.0])
        self.assertEqual(m["radians"][2], 20.0)
        self.assertAlmostEqual(m["cycles"][2], 20.0 / (2 * math.pi),
                               places=14)
        self.assertTrue(np.isnan(m["genmass"]).all())  # punch: none

    def test_points(self):
        p = self.f.points()
        self.assertEqual(list(p["id"]), [10, 20, 30])
        self.assertEqual(list(p["kind"]), [1, 2, 1])

    def test_shapes_bulk_as_written(self):
        phi = self.f.shapes()
        self.assertEqual(phi.shape, (3, 3, 6))
        self.assertTrue(phi.flags.c_contiguous and phi.flags.owndata)
        fk = {1: 1, 2: 2, 3: 0}   # mode id -> file position
        fp = {10: 1, 20: 2, 30: 0}  # point id -> file position
        for k, mid in enumerate([1, 2, 3]):
            for p, pid in enumerate([10, 20, 30]):
                want = list(self.shape[fk[mid]][fp[pid]])
                if pid == 20:  # scalar point: first value, the rest 0
                    want = want[:1] + [0.0] * 5
                self.assertEqual(list(phi[k, p]), want, (mid, pid))

    def test_shapes_slices_and_out(self):
        phi = self.f.shapes()
        np.testing.assert_array_equal(self.f.shapes(modes=1), phi[1])
        np.testing.assert_array_equal(self.f.shapes(modes=slice(1, 3)),
                                      phi[1:3])
        buf = np.zeros((3, 3, 6))
        got = self.f.shapes(out=buf)
        self.assertTrue(np.shares_memory(got, buf))
        np.testing.assert_array_equal(buf, phi)
        with self.assertRaises(ValueError):
            self.f.shapes(out=np.zeros((3, 3, 5)))

    def test_per_call_and_point_rows(self):
        phi = self.f.shapes()
        np.testing.assert_array_equal(self.f.shape(2, 30), phi[1, 2])
        np.testing.assert_array_equal(self.f.point_rows(30), phi[:, 2, :])

    def test_matrix(self):
        self.assertEqual(self.f.matrix_names, ["KSQ"])
        m = self.f.matrix("KSQ")
        dense = m.toarray()
        self.assertEqual(dense.shape, (2, 2))
        # rows / columns: (10,1) then (30,2)
        self.assertEqual(dense.tolist(), [[2.5, 0.0], [-0.75, 4.0]])

    def test_errors_carry_the_message(self):
        with self.assertRaises(gmss.NotFoundError) as cm:
            self.f.shape(2, 999)
        self.assertIn("no point 999", str(cm.exception))
        self.assertEqual(cm.exception.status, -8)
        with self.assertRaises(gmss.NotFoundError) as cm:
            self.f.modes(subcase=6)
        self.assertIn("no subcase 6", cm.exception.message)
        with self.assertRaises(IndexError):
            self.f.shapes(modes=3)
        with self.assertRaises(KeyError):
            self.f.matrix("NOPE")


class Errors(unittest.TestCase):
    def test_missing_file(self):
        with self.assertRaises(gmss.GmssIOError) as cm:
            gmss.File("/nonexistent/x.op2")
        self.assertIn("/nonexistent/x.op2", str(cm.exception))
        self.assertIsInstance(cm.exception, OSError)
        self.assertEqual(cm.exception.status_name, "GMSS_E_IO")

    def test_empty_file(self):
        with tempfile.NamedTemporaryFile(suffix=".op2") as t:
            with self.assertRaises(gmss.FormatError) as cm:
                gmss.File(t.name)
            self.assertIn("empty", str(cm.exception))

    def test_bad_param(self):
        s = gmss.Session()
        with self.assertRaises(gmss.ArgumentError) as cm:
            s.set_param("threads", -3)
        self.assertIn("GMSS_PARAM_THREADS", str(cm.exception))
        self.assertIsInstance(cm.exception, ValueError)
        with self.assertRaises(KeyError):
            s.set_param("no_such", 1)
        s.set_param("threads", 2)
        self.assertEqual(s.get_param("threads"), 2)
        self.assertEqual(s.params()["read_shapes"], 1)

    def test_missing_job(self):
        with self.assertRaises(gmss.GmssError) as cm:
            gmss.run_job("/nonexistent/job.ini")
        self.assertIn("/nonexistent/job.ini", str(cm.exception))


class Sample(unittest.TestCase):
    """The sample problem: gmss demo's files, one run of its job."""

    @classmethod
    def setUpClass(cls):
        cls.dir = tempfile.TemporaryDirectory(prefix="gmss_py_sample_")
        d = cls.dir.name
        cls.s = gmss.Session(threads=2)
        cls.s.logger = logging.getLogger("gmss.test")
        cls.records = []

        class Keep(logging.Handler):
            def emit(h, record):
                cls.records.append(record)

        cls.s.logger.addHandler(Keep())
        cls.s.logger.setLevel(logging.DEBUG)
        cls.s.logger.propagate = False
        cls.stages = []
        cls.s.progress = lambda st, fr: cls.stages.append((st, fr)) and False
        gmss.sample_write(d, session=cls.s)
        # the seed's job the demo writes (samples/sample_seed.ini, built
        # into the library; its 4 cases: sample.ini runs the recommended
        # analysis, one case): gmss demo would also run the verification
        src = os.environ.get("GMSS_SOURCE_ROOT", "")
        with open(os.path.join(src, "samples", "sample_seed.ini")) as fi, \
                open(os.path.join(d, "sample.ini"), "w") as fo:
            fo.write(fi.read())
        cls.summary = gmss.run_job(os.path.join(d, "sample.ini"),
                                   session=cls.s)

    @classmethod
    def tearDownClass(cls):
        cls.s.close()
        cls.dir.cleanup()

    def p(self, name):
        return os.path.join(self.dir.name, name)

    def test_summary_and_callbacks(self):
        self.assertIsInstance(self.summary, dict)
        self.assertTrue(any(r.levelno == logging.WARNING
                            for r in self.records),
                        "the run's warnings reach Python logging")
        self.assertTrue(self.stages, "progress reported")
        self.assertTrue(all(0.0 <= fr <= 1.0 for _, fr in self.stages))

    def test_modes_against_cli(self):
        f = gmss.File(self.p("newsc_modes.op2"))
        m = f.modes()
        rows = [r for r in cli("modes", self.p("newsc_modes.op2"),
                               "--csv").splitlines()[1:] if r]
        self.assertEqual(len(rows), len(m))
        for r, row in zip(m, rows):
            v = row.split(",")
            self.assertEqual(int(v[0]), r["id"])
            self.assertEqual(float(v[1]), r["eigenvalue"])
            self.assertEqual(float(v[3]), r["cycles"])

    def test_shapes_against_cli(self):
        path = self.p("newsc_modes.op2")
        f = gmss.File(path)
        m, pts, phi = f.modes(), f.points(), f.shapes()
        for k in (0, len(m) // 2, len(m) - 1):
            for p in (0, len(pts) - 1):
                out = cli("shape", path, "--mode", str(m["id"][k]),
                          "--grid", str(pts["id"][p]))
                want = [float(line.split()[1]) for line in out.splitlines()]
                self.assertEqual(list(phi[k, p]), want)

    def test_op2_and_punch_readers_agree(self):
        a = gmss.File(self.p("newsc_modes.op2"))
        b = gmss.File(self.p("newsc_modes.pch"))
        pa, pb = a.shapes(), b.shapes()
        self.assertEqual(pa.shape, pb.shape)
        # punch keeps 7 significant digits (%E, 6 decimals)
        scale = np.abs(pa).max(axis=(1, 2), keepdims=True)
        self.assertLess(np.abs(pa - pb).max() / scale.min(), 1e-6)
        ea = a.element_results()[0]
        eb = b.element_results()[0]
        np.testing.assert_array_equal(ea.eid, eb.eid)
        self.assertEqual(ea.values.shape, (len(a.modes()), len(ea.eid), 8))
        np.testing.assert_allclose(eb.values, ea.values, rtol=1e-6,
                                   atol=1e-6 * np.abs(ea.values).max())

    def test_result_sets_three_readers(self):
        sets = {}
        for ext in ("op2", "h5", "pch"):
            with gmss.File(self.p("gmss_sample." + ext)) as f:
                sets[ext] = f.result_sets
        op2 = sets["op2"]
        self.assertEqual(len(op2), 4)
        self.assertEqual([r.subcase for r in op2], [1, 2, 3, 4])
        for ext in ("h5", "pch"):
            self.assertEqual(len(sets[ext]), len(op2), ext)
            for ra, rb in zip(op2, sets[ext]):
                self.assertEqual(ra.title, rb.title)
                for q in ("displacement", "acceleration"):
                    ga, gb = ra.grid(q), rb.grid(q)
                    np.testing.assert_array_equal(ga.ids, gb.ids)
                    tol = 1e-6 if ext == "pch" else FLOAT_RTOL
                    np.testing.assert_allclose(
                        ga.values, gb.values, rtol=tol,
                        atol=tol * np.abs(ga.values).max(), err_msg=ext)
                ea, eb = ra.elements[0], rb.elements[0]
                self.assertEqual(ea.components[:2], eb.components[:2])
                np.testing.assert_array_equal(ea.eid, eb.eid)
                ok = ~np.isnan(ea.values)
                np.testing.assert_allclose(
                    ea.values[ok], eb.values[ok], rtol=1e-6,
                    atol=1e-6 * np.abs(ea.values[ok]).max())
        acc = op2[0].grid("acceleration")
        self.assertEqual(acc.values.shape, (len(acc.ids), 6))
        self.assertTrue((acc.values >= 0).all(), "bounds are magnitudes")

    def test_gpwg_against_rigid_mass(self):
        """The OP2's GPWG (about the origin, single precision) moved to
        the interface grid by the rigid-body transformation (closed form)
        is the sample's own M_ii about grid 116 (newsc_rigid_mass.csv)."""
        f = gmss.File(self.p("newsc_modes.op2"))
        mo, ref = f.gpwg()
        self.assertEqual(ref, 0)
        g = f.grids
        self.assertEqual(g.dtype.names, ("id", "cp", "cd", "x"))
        x116 = g["x"][g["id"] == 116][0]
        d = -x116  # from grid 116 to the reference point (the origin)
        skew = np.array([[0, -d[2], d[1]], [d[2], 0, -d[0]],
                         [-d[1], d[0], 0]])
        t = np.eye(6)
        t[:3, 3:] = -skew  # u_O = u_P + theta x (O - P)
        want = gmss.File(self.p("newsc_rigid_mass.csv")).series[0].data
        # the GPWG's entries are floats: 4 float roundings of its largest
        np.testing.assert_allclose(t.T @ mo @ t, want, rtol=0,
                                   atol=4 * FLOAT_RTOL * np.abs(mo).max())
        self.assertIsNone(gmss.File(self.p("composite_modes.pch")).gpwg())

    def test_series(self):
        s = gmss.File(self.p("event_qddot.csv")).series[0]
        self.assertEqual(s.columns[0], "time")
        self.assertEqual(s.data[0, 0], 0.0)
        self.assertAlmostEqual(s.data[1, 0], 0.0002, places=15)

    def test_srs(self):
        out = self.p("qdd_srs.csv")
        s = gmss.srs(self.p("event_qddot.csv"), out, q=10, fmin=5,
                     fmax=100, npoints=20, force=True)
        self.assertEqual(s.columns[0], "freq_hz")
        self.assertEqual(s.data.shape[0], 20)
        self.assertAlmostEqual(s.data[0, 0], 5.0, places=12)
        self.assertAlmostEqual(s.data[-1, 0], 100.0, places=10)
        with self.assertRaises(gmss.GmssIOError):
            gmss.srs(self.p("event_qddot.csv"), out, q=10)  # exists

    def test_convert_and_cancel(self):
        out = self.p("newsc_copy.h5")
        gmss.convert(self.p("newsc_modes.op2"), out)
        np.testing.assert_array_equal(gmss.File(out).shapes(),
                                      gmss.File(self.p(
                                          "newsc_modes.op2")).shapes())
        s = gmss.Session(progress=lambda st, fr: True)
        with self.assertRaises(gmss.CancelledError):
            gmss.File(out, session=s)

        def boom(st, fr):
            raise RuntimeError("host stops here")
        s.progress = boom
        with self.assertRaises(RuntimeError):
            gmss.File(out, session=s)
        s.progress = None
        gmss.File(out, session=s).close()

    def test_read_options(self):
        f = gmss.File(self.p("newsc_modes.op2"), session=self.s,
                      shapes=False)
        with self.assertRaises(gmss.NotFoundError):
            f.shapes()
        self.assertEqual(self.s.get_param("read_shapes"), 1, "restored")


@unittest.skipUnless(PEER and os.path.isdir(PEER),
                     "peer data ($GMSS_SHARED/peer-data) absent")
class PeerData(unittest.TestCase):
    """Facts pyNastran read (peer-data/README.md)."""

    def test_femap_exhaust(self):
        f = gmss.File(os.path.join(PEER, "femap_exhaust",
                                   "modal_example.op2"))
        m, pts, phi = f.modes(), f.points(), f.shapes()
        self.assertEqual(phi.shape, (10, 4472, 6))
        np.testing.assert_allclose(m["cycles"][:4],
                                   [3.502451, 71.9576, 93.66592, 101.43599],
                                   rtol=2e-6)
        p = int(np.searchsorted(pts["id"], 17366))
        self.assertEqual(pts["id"][p], 17366)
        np.testing.assert_allclose(
            phi[0, p], [0.455657, 0.815538, -3.547661, -0.574404, -0.063125,
                        -0.086632], rtol=2e-6, atol=1e-6)
        self.assertAlmostEqual(np.abs(phi[0]).max(), 7.7721, places=4)

    def test_beam_modes(self):
        f = gmss.File(os.path.join(PEER, "beam_modes", "beam_modes_m1.op2"))
        m, pts, phi = f.modes(), f.points(), f.shapes()
        self.assertEqual(phi.shape, (10, 12, 6))
        np.testing.assert_allclose(m["genmass"][:3],
                                   [0.008719, 0.008719, 0.017141], rtol=1e-4)
        p = int(np.searchsorted(pts["id"], 7))
        np.testing.assert_allclose(
            phi[0, p], [6.744972e-17, 6.822230e-02, 4.572994e-01,
                        3.267388e-16, -1.231883e-01, 1.837788e-02],
            rtol=2e-6, atol=1e-12)
        self.assertEqual(np.abs(phi[0]).max(), 1.0)
        tables = {(b.table, b.etype) for b in f.element_results()}
        self.assertIn(("OEF1X", "CBAR"), tables)


class Stages(unittest.TestCase):
    """The analysis as stages on numpy arrays (gmss.LVModes ... gmss.bound)
    against the sample job run through gmss_run_job: the same numbers,
    bitwise (the stages are the runner's functions; doc/stages.md), read
    from the run's HDF5 with h5py (an independent reader)."""

    @classmethod
    def setUpClass(cls):
        cls.dir = tempfile.TemporaryDirectory(prefix="gmss_py_stages_")
        d = cls.dir.name
        cls.s = gmss.Session(threads=2)
        gmss.sample_write(d, session=cls.s)
        src = os.environ.get("GMSS_SOURCE_ROOT", "")
        with open(os.path.join(src, "samples", "sample_seed.ini")) as fi, \
                open(os.path.join(d, "sample.ini"), "w") as fo:
            fo.write(fi.read())
        cls.job = os.path.join(d, "sample.ini")
        # with its verification: BASENAME_EVENT_verify.csv (gmss verify)
        gmss.run_job(cls.job, session=cls.s, verify=True)
        # the seed job's [recovery], [srs], [bounds]
        cls.opts = gmss.Options(
            recovery={"m0": "dummy", "recovered_damping": "table",
                      "lv_damping": 0.01, "route": "forcing"},
            srs={"damping": "spacecraft", "points": 50},
            bounds={"form": ["paper", "srs-coupled"], "v0": "srs",
                    "tuning": "none", "combine_lv": "rss,qs+rss",
                    "combine_sc": "rss", "base_floor": "on",
                    "massive_floor": "on", "response_floor": "off"})
        lv0 = gmss.LVModes.from_job(cls.job, session=cls.s)
        cls.lva = lv0.arrays()
        cls.sca = gmss.Spacecraft.from_job(cls.job, session=cls.s).arrays()
        cls.ha = gmss.History.from_job(cls.job, 0, session=cls.s).arrays()

    @classmethod
    def tearDownClass(cls):
        cls.s.close()
        cls.dir.cleanup()

    def h5(self, name):
        try:
            import h5py
        except ImportError:
            self.skipTest("h5py is not importable (apt-get install "
                          "python3-h5py)")
        with h5py.File(os.path.join(self.dir.name, "gmss_sample.h5"),
                       "r") as f:
            return f[name][()]

    def stages(self, ha=None):
        a = self.lva
        lv = gmss.LVModes(a["omega_c"], a["xi_c"], a["phi_ic"],
                          a["omega_d"], a["xi_d"], a["m_di"], a["M_iid"],
                          M0=a["M0"])
        c = self.sca
        sc = gmss.Spacecraft(c["omega_s"], c["xi_s"], c["m_si"], c["M_ii"])
        h = ha or self.ha
        ev = gmss.History(h["qdd"], h["dt"], qd=h["qd"], q=h["q"],
                          name="thrust")
        rec = gmss.recover(lv, self.opts, session=self.s)
        acc = gmss.accelerations(rec, ev, self.opts, session=self.s)
        return rec, acc, sc

    def test_stages_equal_the_job_bitwise(self):
        rec, acc, sc = self.stages()
        np.testing.assert_array_equal(
            rec.omega / (2 * math.pi), self.h5("/GMSS/RECOVERY/FREQUENCY"))
        np.testing.assert_array_equal(rec.psi, self.h5("/GMSS/RECOVERY/PSI"))
        b = gmss.bound(acc, sc, self.opts, session=self.s)
        self.assertEqual([(c["form"], c["lv"]) for c in b.cases],
                         [("paper", "RSS"), ("paper", "QS+RSS"),
                          ("srs-coupled", "RSS"), ("srs-coupled", "QS+RSS")])
        for k in range(4):
            np.testing.assert_array_equal(
                b.q_s[k], self.h5(f"/GMSS/BOUND/CASE{k + 1}/Q_S"))
        v0 = gmss.spectra(acc, sc, self.opts, session=self.s)
        self.assertEqual(v0.columns[-1], "v0")
        self.assertEqual(v0.table.shape, (rec.omega.size, 11))

    def test_arrays_in_and_out(self):
        rec, acc, sc = self.stages()
        self.assertEqual(acc.qdd.shape, (self.ha["qdd"].shape[0],
                                         rec.omega.size))
        self.assertTrue(acc.qdd.flags["C_CONTIGUOUS"])
        # Fortran-ordered and float32 input arrays are converted, not
        # refused; a wrong shape is a ValueError naming the array
        a = self.lva
        with self.assertRaises(ValueError) as cm:
            gmss.LVModes(a["omega_c"], a["xi_c"], a["phi_ic"][:, :5],
                         a["omega_d"], a["xi_d"], a["m_di"], a["M_iid"])
        self.assertIn("phi_ic", str(cm.exception))

    def test_errors_carry_the_message(self):
        lv = gmss.LVModes(**{k: v for k, v in self.lva.items()})
        with self.assertRaises(gmss.FormatError) as cm:
            gmss.recover(lv)  # the defaults need lv_damping
        self.assertIn("lv_damping", str(cm.exception))
        with self.assertRaises(gmss.FormatError) as cm:
            gmss.Options(bounds={"frm": "paper"})
        self.assertIn("unknown key", str(cm.exception))
        with self.assertRaises(gmss.ArgumentError) as cm:
            gmss.History(np.zeros((1, 3)), 0.1)
        self.assertIn("samples", str(cm.exception))

    def job_objects(self):
        lv = gmss.LVModes.from_job(self.job, session=self.s)
        sc = gmss.Spacecraft.from_job(self.job, session=self.s)
        ev = gmss.History.from_job(self.job, 0, session=self.s)
        rec = gmss.recover(lv, self.opts, session=self.s)
        acc = gmss.accelerations(rec, ev, self.opts, session=self.s)
        return acc, sc

    def verify_vs_csv(self, b, v, path):
        """Every row of a job's verify CSV against b, v: (rows, differing)."""
        import csv
        rows = {(v.kind[j], int(v.id[j]), int(v.sub[j]), v.component[j]): j
                for j in range(len(v.kind))}
        kinds = {"members": "member", "displacements": "displacement",
                 "accelerations": "acceleration",
                 "interface_force": "interface_force"}
        n, bad = 0, []
        with open(path) as f:
            for r in csv.DictReader(f):
                k = int(r["subcase"]) - 1
                if r["kind"] == "q_s":
                    s_ = int(r["id"]) - 1     # the sample's modes are 1..S
                    got = (b.q_s[k, s_], v.peak_q[s_], v.qs_ratio[k, s_])
                else:
                    j = rows[(kinds[r["kind"]], int(r["id"]), int(r["sub"]),
                              r["component"])]
                    got = (v.bound[k, j], v.peak[j], v.ratio[k, j])
                want = (float(r["bound"]), float(r["exact_peak"]),
                        float(r["ratio"]))
                n += 1
                if got != want:
                    bad.append((r, got))
        return n, bad

    def test_verify_quasi_static_start(self):
        """The sample's engine cut-off (issue 15: the event starts in the
        quasi-static equilibrium under the steady thrust; the transient
        starts from the coupled static state): gmss.verify on the job's
        objects equals that job's _thrust_verify.csv bitwise."""
        with tempfile.TemporaryDirectory(prefix="gmss_py_cut_") as d:
            s = gmss.Session(threads=2, sample_variant=3)
            gmss.sample_write(d, session=s)
            job = os.path.join(d, "sample.ini")
            with open(self.job) as fi, open(job, "w") as fo:
                fo.write(fi.read())
            gmss.run_job(job, session=s, verify=True)
            lv = gmss.LVModes.from_job(job, session=s)
            sc = gmss.Spacecraft.from_job(job, session=s)
            ev = gmss.History.from_job(job, 0, session=s)
            rec = gmss.recover(lv, self.opts, session=s)
            acc = gmss.accelerations(rec, ev, self.opts, session=s)
            self.assertEqual(acc.start, 1)
            b = gmss.bound(acc, sc, self.opts, session=s)
            v = gmss.verify(b, session=s)
            n, bad = self.verify_vs_csv(
                b, v, os.path.join(d, "gmss_sample_thrust_verify.csv"))
            s.close()
        self.assertGreater(n, 1000)
        self.assertEqual(bad, [])

    def test_verify_equals_gmss_verify_bitwise(self):
        """gmss.verify on the job's objects: every row of the job's
        _thrust_verify.csv (bound, exact peak, ratio at %.17g, which
        round-trips) bitwise; its bounds' member and grid result sets equal
        the job's HDF5 result sets read by gmss.File."""
        acc, sc = self.job_objects()
        b = gmss.bound(acc, sc, self.opts, session=self.s)
        v = gmss.verify(b, session=self.s)
        n, bad = self.verify_vs_csv(
            b, v, os.path.join(self.dir.name, "gmss_sample_thrust_verify.csv"))
        self.assertEqual(bad, [])
        self.assertGreater(n, 1000)
        with gmss.File(os.path.join(self.dir.name, "gmss_sample.h5")) as f:
            fsets = {rs.subcase: rs for rs in f.result_sets}
        for rs in b.result_sets:
            ref = fsets[rs.subcase]
            for q in ("displacement", "acceleration"):
                np.testing.assert_array_equal(rs.grid(q).ids, ref.grid(q).ids)
                np.testing.assert_array_equal(rs.grid(q).values,
                                              ref.grid(q).values)
            self.assertEqual(len(rs.elements), len(ref.elements))
            for e, r in zip(rs.elements, ref.elements):
                self.assertEqual(e.components, r.components)
                np.testing.assert_array_equal(e.eid, r.eid)
                np.testing.assert_array_equal(e.values, r.values)

    def test_verify_floor_flags(self):
        """gmss_verification_floors_copy (Verification.by_response_floor,
        by_massive_floor) with the response floor on: both floors set some
        items, every flagged ratio is >= 1 (a floor integrates the same
        coupled transient verify does: >= 1 by construction), and the
        rule's own bounds (unflagged) are there too; with the response
        floor off (the class's options) no row is flagged."""
        acc, sc = self.job_objects()
        opts = gmss.Options(
            recovery={"m0": "dummy", "recovered_damping": "table",
                      "lv_damping": 0.01, "route": "forcing"},
            srs={"damping": "spacecraft", "points": 50},
            bounds={"form": "paper", "v0": "srs", "tuning": "none",
                    "combine_lv": "qs+rss", "combine_sc": "rss",
                    "massive_floor": "on", "response_floor": "on"})
        v = gmss.verify(gmss.bound(acc, sc, opts, session=self.s),
                        session=self.s)
        fr, fm = v.by_response_floor, v.by_massive_floor
        self.assertEqual(fr.shape, v.ratio.shape)
        self.assertEqual(fm.shape, v.qs_ratio.shape)
        fin = np.isfinite(v.ratio)
        self.assertGreater(int((fr & fin).sum()), 0)
        self.assertGreater(int((~fr & fin).sum()), 0)
        self.assertGreater(int(fm.sum()), 0)
        self.assertTrue(np.all(v.ratio[fr & fin] >= 1 - 1e-12))
        qf = fm & np.isfinite(v.qs_ratio)
        self.assertTrue(np.all(v.qs_ratio[qf] >= 1 - 1e-12))
        v0 = gmss.verify(gmss.bound(acc, sc, self.opts, session=self.s),
                         session=self.s)
        self.assertEqual(int(v0.by_response_floor.sum()), 0)

    def test_spacecraft_rows_from_arrays(self):
        """The job's spacecraft's recovery rows (Spacecraft.rows) into a
        spacecraft from arrays: the same member-load and grid bounds and
        exact peaks, bitwise (truncation off for both: no LTM from
        arrays)."""
        acc, sc0 = self.job_objects()
        a, r = sc0.arrays(), sc0.rows()
        sc = gmss.Spacecraft(a["omega_s"], a["xi_s"], a["m_si"], a["M_ii"])
        sc.set_shapes(r["grid"], r["shapes"])
        for e in r["elements"]:
            sc.add_elements(e.etype, e.components, e.eid, e.values, e.sub)
        self.assertEqual(len(sc.rows()["elements"]), len(r["elements"]))
        opts = gmss.Options(
            recovery={"m0": "dummy", "lv_damping": 0.01},
            srs={"damping": "spacecraft", "points": 50},
            bounds={"form": ["paper", "srs-coupled"], "v0": "srs",
                    "tuning": "none", "combine_lv": "rss,qs+rss",
                    "combine_sc": "rss", "truncation": "off"})
        b1 = gmss.bound(acc, sc, opts, session=self.s)
        b2 = gmss.bound(acc, sc0, opts, session=self.s)
        np.testing.assert_array_equal(b1.q_s, b2.q_s)
        for x, y in zip(b1.result_sets, b2.result_sets):
            self.assertTrue(x.grids and x.elements)
            for g, h in zip(x.grids, y.grids):
                np.testing.assert_array_equal(g.values, h.values)
            for e, f in zip(x.elements, y.elements):
                np.testing.assert_array_equal(e.values, f.values)
        # truncation on (the default): said, as the job's reader says it
        # of a modes file without geometry (no LTM / rigid-body data)
        with gmss.Session(threads=2, log_level=4) as si, \
                self.assertLogs("gmss", level="INFO") as lg:
            gmss.bound(acc, sc, self.opts, session=si)
        self.assertTrue(any("truncation data: none (a spacecraft from arrays"
                            in m for m in lg.output), lg.output[:3])
        v1 = gmss.verify(b1, session=self.s)
        v2 = gmss.verify(b2, session=self.s)
        self.assertEqual(v1.kind, v2.kind)
        self.assertIn("member", v1.kind)
        np.testing.assert_array_equal(v1.peak, v2.peak)
        np.testing.assert_array_equal(v1.ratio, v2.ratio)
        with self.assertRaises(gmss.ArgumentError) as cm:
            sc.set_shapes(r["grid"], r["shapes"])  # a result holds it
        self.assertIn("holds it", str(cm.exception))

    # ---- session 12: truncation data and a Craig-Bampton spacecraft from
    # arrays, against the job's routes ----

    def variant(self, name, sc_lines, base, drop_ltm=False):
        """The seed job with its spacecraft_modes line replaced."""
        out = os.path.join(self.dir.name, name)
        with open(self.job) as fi, open(out, "w") as fo:
            for line in fi:
                if line.startswith("spacecraft_modes"):
                    fo.write(sc_lines + "\n")
                elif drop_ltm and line.startswith("spacecraft_ltm"):
                    continue
                elif line.startswith("basename"):
                    fo.write(f"basename = {base}\n")
                else:
                    fo.write(line)
        return out

    def op2_spacecraft(self):
        """The sample's spacecraft from its OP2 modes file, which carries
        the geometry (phi_R) besides the LTM run's LTM_static / DTM_static."""
        j = self.variant("py_op2.ini", "spacecraft_modes = newsc_modes.op2",
                         "py_op2")
        return gmss.Spacecraft.from_job(j, session=self.s)

    def assert_bounds_equal(self, b1, b2):
        np.testing.assert_array_equal(b1.q_s, b2.q_s)
        n = 0
        for x, y in zip(b1.result_sets, b2.result_sets):
            self.assertTrue(x.grids and x.elements)
            for g, h in zip(x.grids, y.grids):
                np.testing.assert_array_equal(g.values, h.values)
                n += g.values.size
            for e, f in zip(x.elements, y.elements):
                np.testing.assert_array_equal(e.values, f.values)
                n += e.values.size
        return n

    def test_truncation_from_arrays(self):
        """The job's spacecraft's truncation data (Spacecraft.truncation)
        into a spacecraft from arrays (set_truncation): with truncation on
        the same member-load and grid bounds and exact peaks, bitwise."""
        acc, _ = self.job_objects()
        sc0 = self.op2_spacecraft()
        a, r, t = sc0.arrays(), sc0.rows(), sc0.truncation()
        self.assertEqual(t["ni"], 6)
        self.assertIsNotNone(t["phi_R"])
        self.assertIsNotNone(t["dtm_static"])
        self.assertTrue(all(x is not None for x in t["ltm_static"]))
        sc = gmss.Spacecraft(a["omega_s"], a["xi_s"], a["m_si"], a["M_ii"])
        sc.set_shapes(r["grid"], r["shapes"])
        for e in r["elements"]:
            sc.add_elements(e.etype, e.components, e.eid, e.values, e.sub)
        sc.set_truncation(t["phi_R"], t["dtm_static"], t["ltm_static"])
        t2 = sc.truncation()
        np.testing.assert_array_equal(t2["phi_R"], t["phi_R"])
        np.testing.assert_array_equal(t2["ltm_static"][0],
                                      t["ltm_static"][0])
        b1 = gmss.bound(acc, sc, self.opts, session=self.s)
        b2 = gmss.bound(acc, sc0, self.opts, session=self.s)
        self.assertGreater(self.assert_bounds_equal(b1, b2), 800)
        v1 = gmss.verify(b1, session=self.s)
        v2 = gmss.verify(b2, session=self.s)
        np.testing.assert_array_equal(v1.peak, v2.peak)
        with self.assertRaises(gmss.ArgumentError) as cm:
            sc0.set_truncation(t["phi_R"])
        self.assertIn("read from", str(cm.exception))

    @staticmethod
    def write_op4(path, mats):
        """Binary OUTPUT4 (little-endian, 4-byte words, real double, dense
        columns: NASTRAN's layout, doc/formats-text.md "OP4"): every double
        as written, so a reader gets the arrays back bitwise."""
        import struct
        with open(path, "wb") as f:
            def rec(body):
                f.write(struct.pack("<i", len(body)) + body +
                        struct.pack("<i", len(body)))
            for name, a, form in mats:
                nrow, ncol = a.shape
                rec(struct.pack("<4i", ncol, nrow, form, 2) +
                    name.ljust(8).encode())
                for j in range(ncol):
                    nz = np.nonzero(a[:, j])[0]
                    if nz.size == 0:
                        continue
                    v = np.ascontiguousarray(a[nz[0]:nz[-1] + 1, j],
                                             dtype="<f8")
                    rec(struct.pack("<3i", j + 1, int(nz[0]) + 1, 2 * v.size)
                        + v.tobytes())
                rec(struct.pack("<3i", ncol + 1, 1, 1) +
                    struct.pack("<d", 1.0))

    def test_craig_bampton_from_arrays(self):
        """The sample's spacecraft as a Craig-Bampton model (q-set = its
        modes: K = diag(0, omega^2), M = [M_ii m^T; m I], MUG1 = [phi_R |
        shapes], MEF1 = [0 | modal forces]) as numpy arrays and as binary
        OP4 files of a CB job: Spacecraft.craig_bampton gives the CB job's
        spacecraft's bounds bitwise (keep 20 modes: the truncation terms
        carry the other 40), and, with every mode, the modal route's with
        its LTM run to 1e-7 (measured 2.7e-8 in test_stages)."""
        acc, _ = self.job_objects()
        sc0 = self.op2_spacecraft()
        a, r, t = sc0.arrays(), sc0.rows(), sc0.truncation()
        S, npt = a["omega_s"].size, r["grid"].size
        n = 6 + S
        K = np.zeros((n, n))
        K[6:, 6:] = np.diag(a["omega_s"] ** 2)
        M = np.zeros((n, n))
        M[:6, :6] = a["M_ii"]
        M[6:, :6] = a["m_si"]
        M[:6, 6:] = a["m_si"].T
        M[6:, 6:] = np.eye(S)
        D = np.zeros((6 * npt, n))
        D[:, :6] = t["phi_R"].reshape(6 * npt, 6)
        D[:, 6:] = r["shapes"].reshape(S, 6 * npt).T
        dg = np.repeat(r["grid"], 6)
        dc = np.tile(np.arange(1, 7), npt)
        (e,) = r["elements"]
        nf = e.eid.size * len(e.components)
        F = np.zeros((nf, n))
        F[:, 6:] = e.values.reshape(S, nf).T
        fe = np.repeat(e.eid, len(e.components))
        ft = [e.etype] * nf
        fc = list(e.components) * e.eid.size
        d = self.dir.name
        self.write_op4(os.path.join(d, "py_cb.op4"),
                       [("KAA", K, 6), ("MAA", M, 6)])
        self.write_op4(os.path.join(d, "py_mug1.op4"), [("MUG1", D, 2)])
        self.write_op4(os.path.join(d, "py_mef1.op4"), [("MEF1", F, 2)])
        with open(os.path.join(d, "py_mug1.csv"), "w") as f:
            f.write("grid,component\n")
            f.writelines(f"{g},{c}\n" for g, c in zip(dg, dc))
        with open(os.path.join(d, "py_mef1.csv"), "w") as f:
            f.write("element,type,component\n")
            f.writelines(f"{i},{ty},{c}\n" for i, ty, c in zip(fe, ft, fc))
        keys = ("spacecraft_cb_k = py_cb.op4\nspacecraft_cb_m = py_cb.op4\n"
                "spacecraft_cb_bset = 1-6\n"
                "spacecraft_otm_disp = py_mug1.op4\n"
                "spacecraft_otm_disp_rows = py_mug1.csv\n"
                "spacecraft_otm_force = py_mef1.op4\n"
                "spacecraft_otm_force_rows = py_mef1.csv\n"
                "spacecraft_cb_keep_modes = 20")
        j = self.variant("py_cb.ini", keys, "py_cb", drop_ltm=True)
        scj = gmss.Spacecraft.from_job(j, session=self.s)
        sca = gmss.Spacecraft.craig_bampton(
            K, M, np.arange(6), D, dg, dc, force_otm=F, force_eid=fe,
            force_type=ft, force_comp=fc, keep_modes=20,
            xi_s=a["xi_s"][:20])
        for k in ("omega_s", "xi_s", "m_si", "M_ii"):
            np.testing.assert_array_equal(sca.arrays()[k], scj.arrays()[k])
        self.assertEqual(sca.arrays()["omega_s"].size, 20)
        ta, tj = sca.truncation(), scj.truncation()
        np.testing.assert_array_equal(ta["dtm_static"], tj["dtm_static"])
        np.testing.assert_array_equal(ta["ltm_static"][0],
                                      tj["ltm_static"][0])
        b1 = gmss.bound(acc, sca, self.opts, session=self.s)
        b2 = gmss.bound(acc, scj, self.opts, session=self.s)
        self.assertGreater(self.assert_bounds_equal(b1, b2), 800)
        # every mode: the CB model's static part (a modal sum over the
        # complete q-set) vs the modal route's LTM run
        sc_all = gmss.Spacecraft.craig_bampton(
            K, M, np.arange(6), D, dg, dc, force_otm=F, force_eid=fe,
            force_type=ft, force_comp=fc, xi_s=a["xi_s"])
        b3 = gmss.bound(acc, sc_all, self.opts, session=self.s)
        b0 = gmss.bound(acc, sc0, self.opts, session=self.s)
        for x, y in zip(b3.result_sets, b0.result_sets):
            for g, h in zip(x.grids + x.elements, y.grids + y.elements):
                ok = np.isfinite(h.values)
                big = np.abs(h.values[ok]).max()
                self.assertLessEqual(
                    np.abs(g.values[ok] - h.values[ok]).max(), 1e-7 * big)
        # the q-set rotated by an orthogonal Q (not modal any more: the
        # q-set eigen-solution and OTM_q X by dgemm): the same modes up to
        # sign and round-off, so the same bounds to CB_ROTATED_RTOL
        Q, _ = np.linalg.qr(np.random.default_rng(18).standard_normal((S, S)))
        T = np.eye(n)
        T[6:, 6:] = Q
        Kr, Mr = T.T @ K @ T, T.T @ M @ T
        Kr, Mr = (Kr + Kr.T) / 2, (Mr + Mr.T) / 2
        Kr[:6, 6:] = Kr[6:, :6] = 0  # exact CB form, as NASTRAN writes it
        sc_rot = gmss.Spacecraft.craig_bampton(
            Kr, Mr, np.arange(6), D @ T, dg, dc, force_otm=F @ T,
            force_eid=fe, force_type=ft, force_comp=fc, xi_s=a["xi_s"])
        np.testing.assert_allclose(sc_rot.arrays()["omega_s"],
                                   sc_all.arrays()["omega_s"],
                                   rtol=CB_ROTATED_RTOL)
        b4 = gmss.bound(acc, sc_rot, self.opts, session=self.s)
        np.testing.assert_allclose(b4.q_s, b3.q_s, rtol=CB_ROTATED_RTOL)
        for x, y in zip(b4.result_sets, b3.result_sets):
            for g, h in zip(x.grids + x.elements, y.grids + y.elements):
                ok = np.isfinite(h.values)
                big = np.abs(h.values[ok]).max()
                self.assertLessEqual(
                    np.abs(g.values[ok] - h.values[ok]).max(),
                    CB_ROTATED_RTOL * big)
        with self.assertRaises(gmss.FormatError) as cm:
            K2 = K.copy()
            K2[3, n - 1] = K2[n - 1, 3] = 1e3
            gmss.Spacecraft.craig_bampton(K2, M, np.arange(6), D, dg, dc)
        self.assertIn("Craig-Bampton form", str(cm.exception))

    def test_pyyeti_solveunc_to_gmss(self):
        """pyYeti's coupled-loads workflow handed straight to gmss: the
        composite modal equations integrated by pyYeti's ode.SolveUnc under
        the sample's engine force, its modal accelerations (and velocities,
        displacements) given to gmss as arrays.  Reference: the job run on
        the sample's own histories (integrated exactly by gmss's sample
        generator), to PYYETI_RTOL (1e-8) relative on every Q_s (two exact integrators
        of the same piecewise-linear forcing)."""
        try:
            from pyyeti import ode
        except ImportError:
            self.skipTest("pyYeti is not importable (PYTHONPATH="
                          "/tmp/pyyeti_py)")
        d = self.dir.name
        force = np.loadtxt(os.path.join(d, "event_force.csv"),
                           delimiter=",", comments="#", skiprows=3)
        t, F = force[:, 0], force[:, 1:4]
        with gmss.File(os.path.join(d, "composite_modes.pch")) as f:
            pts = f.points()
            phi = f.shapes()              # (C, npoint, 6), unit modal mass
        p101 = int(np.searchsorted(pts["id"], 101))
        self.assertEqual(pts["id"][p101], 101)
        om, xi = self.lva["omega_c"], self.lva["xi_c"]
        P = phi[:, p101, :3] @ F.T          # modal forces (C, nt)
        dt = t[1] - t[0]
        ts = ode.SolveUnc(np.ones_like(om), 2 * xi * om, om ** 2, dt)
        sol = ts.tsolve(P)
        ha = {"qdd": np.ascontiguousarray(sol.a.T), "qd": sol.v.T,
              "q": sol.d.T, "dt": dt}
        rec, acc, sc = self.stages(ha)
        b = gmss.bound(acc, sc, self.opts, session=self.s)
        for k in range(4):
            np.testing.assert_allclose(
                b.q_s[k], self.h5(f"/GMSS/BOUND/CASE{k + 1}/Q_S"),
                rtol=PYYETI_RTOL)


def _pyyeti_path():
    """pyYeti's work tree ($GMSS_PYYETI, else /tmp/pyyeti_py) on sys.path
    (meson's PYTHONPATH holds python/ only); None when absent."""
    root = os.environ.get("GMSS_PYYETI", "/tmp/pyyeti_py")
    data = os.path.join(root, "pyyeti", "tests", "nas2cam_extseout")
    if not os.path.isfile(os.path.join(data, "inboard.op4")):
        return None
    if root not in sys.path:
        sys.path.append(root)
    return data


class PyYetiCB(unittest.TestCase):
    """Issue 18: the array Craig-Bampton route (gmss.Spacecraft.
    craig_bampton) on a real NASTRAN EXTSEOUT model, pyYeti's
    nas2cam_extseout/inboard (KXX, MXX, MUG1 of 24 b-set rows at 4 grids,
    one in a non-basic output system, and 8 q-set modes; read by pyYeti's
    op4 and bulk readers, never copied into the tree), against pyYeti's
    own Craig-Bampton checks (pyyeti.cb.cbcheck) as the reference.

    gmss's array route takes a b-set of one grid (6 rows), so the
    4-grid boundary is carried to one point, grid 3 at (600, 0, 300), by
    pyYeti's geometric rigid-body modes T (n2p.rbgeom_uset, 24 x 6):
    K1 = [T'K_bb T, 0; 0, K_qq], M1 = [T'M_bb T, T'M_bq; M_qb T, M_qq]
    -- the spacecraft's modes, participation and rigid mass about that
    point are what cbcheck reports for the 24-row b-set: cb_frq, effmass
    = (M_qb T)^2 and the rigid mass T'M_bb T (and the same mass from
    stiffness-based rigid modes, K's null space, a second reference).
    With the q-set rotated by an orthogonal matrix, gmss must solve the
    eigenproblem (not modal any more) and give the same numbers to
    CB_ROTATED_RTOL."""

    @classmethod
    def setUpClass(cls):
        cls.data = _pyyeti_path()
        if cls.data is None:
            raise unittest.SkipTest("pyYeti's nas2cam_extseout data absent "
                                    "(GMSS_PYYETI or /tmp/pyyeti_py)")
        try:
            import pandas  # noqa: F401  (pyYeti's cb needs it)
            from pyyeti import cb
            from pyyeti.nastran import bulk, n2p, op4
        except ImportError as ex:
            raise unittest.SkipTest(f"pyYeti is not importable ({ex})")
        d = cls.data
        uset, _, b = bulk.asm2uset(os.path.join(d, "inboard.asm"))
        m = op4.read(os.path.join(d, "inboard.op4"))
        cls.K, cls.M, cls.D = m["kxx"], m["mxx"], m["mug1"]
        cls.tug1 = bulk.rddtipch(os.path.join(d, "inboard.pch"))
        cls.bi, cls.qi = np.nonzero(b)[0], np.nonzero(~b)[0]
        uref = (600.0, 0.0, 300.0)  # grid 3, the first b-set grid (basic)
        import contextlib
        import io
        # cbcheck's free-free eigsh prints its iterations on stdout
        with open(os.devnull, "w") as f, \
                contextlib.redirect_stdout(io.StringIO()):
            cls.chk = cb.cbcheck(f, cls.M, cls.K, cls.bi, cls.bi[:6], uset,
                                 uref=uref)
        cls.T = n2p.rbgeom_uset(uset.iloc[cls.bi], uref)

    def one_point(self, Q=None):
        """K1, M1, MUG1 of the model with its boundary carried to one
        point by T, and its q-set rotated by Q (None: as delivered)."""
        bi, qi, T = self.bi, self.qi, self.T
        nq = qi.size
        Q = np.eye(nq) if Q is None else Q
        n = 6 + nq

        def one(A):
            B = np.zeros((n, n))
            B[:6, :6] = T.T @ A[np.ix_(bi, bi)] @ T
            B[:6, 6:] = T.T @ A[np.ix_(bi, qi)] @ Q
            B[6:, :6] = B[:6, 6:].T
            B[6:, 6:] = Q.T @ A[np.ix_(qi, qi)] @ Q
            return (B + B.T) / 2  # products leave 1e-16 asymmetry

        D1 = np.hstack([self.D[:, bi] @ T, self.D[:, qi] @ Q])
        return one(self.K), one(self.M), D1

    def spacecraft(self, Q=None):
        K1, M1, D1 = self.one_point(Q)
        sc = gmss.Spacecraft.craig_bampton(K1, M1, np.arange(6), D1,
                                           self.tug1[:, 0], self.tug1[:, 1])
        return sc.arrays()

    def check_against_pyyeti(self, a, rtol):
        chk = self.chk
        S = self.qi.size
        self.assertEqual(a["omega_s"].size, S)
        np.testing.assert_allclose(a["omega_s"] / (2 * math.pi), chk.cb_frq,
                                   rtol=rtol)
        em = chk.effmass.values  # (M_qb T)^2 per mode and direction
        self.assertEqual(em.shape, (S, 6))
        self.assertLessEqual(np.abs(a["m_si"] ** 2 - em).max(),
                             rtol * em.max())
        mg = self.T.T @ self.M[np.ix_(self.bi, self.bi)] @ self.T
        self.assertLessEqual(np.abs(a["M_ii"] - mg).max(),
                             rtol * np.abs(mg).max())
        ms = chk.rbs.T @ chk.m @ chk.rbs  # stiffness-based rigid modes
        self.assertLessEqual(np.abs(a["M_ii"] - ms).max(),
                             CB_PYYETI_RBS_RTOL * np.abs(ms).max())

    def test_modal_qset(self):
        """As delivered (a modal q-set): omega_s, m_si^2, M_ii = cbcheck's
        cb_frq, effmass, rigid mass to CB_PYYETI_RTOL."""
        self.assertEqual((self.bi.size, self.qi.size), (24, 8))
        self.check_against_pyyeti(self.spacecraft(), CB_PYYETI_RTOL)

    def test_rotated_qset(self):
        """The q-set rotated by an orthogonal Q (K_qq, M_qq full): gmss's
        eigen-solution gives cbcheck's numbers of the delivered model to
        CB_ROTATED_RTOL (modes 1 and 2 are 1.3e-4 apart in frequency;
        measured omega_s 4.6e-14, m_si^2 5.0e-11 of the largest)."""
        nq = self.qi.size
        Q, _ = np.linalg.qr(np.random.default_rng(17).standard_normal(
            (nq, nq)))
        K1, _, _ = self.one_point(Q)
        self.assertGreater(np.abs(K1[6:, 6:] - np.diag(np.diag(
            K1[6:, 6:]))).max(), 1e3)  # not modal any more
        self.check_against_pyyeti(self.spacecraft(Q), CB_ROTATED_RTOL)


if __name__ == "__main__":
    unittest.main(verbosity=2)
