#!/usr/bin/python3
"""test_campaign.py -- gmss.campaign (python/gmss/campaign.py): a campaign
of 6 jobs on the sample (2 LV configurations x 2 spacecraft variants x 2
events, one event on one LV configuration only) run serially, on a Dask
LocalCluster of 2 worker processes and as a Slurm job array, under
`meson test campaign` with Debian's /usr/bin/python3.  Skips (exit 77)
without numpy or h5py; the Dask test skips without python3-distributed.

References, none of them gmss.campaign's own output:
- the sample's own job file (sample.ini, written by the library's
  sample writer, not by the campaign) run by the `gmss` command: the
  campaign's job of the same inputs gives the same bounds to the bit;
- the governing bounds recomputed here from every job's HDF5 output with
  numpy (max and argmax over a stacked array), not the index's loop;
- the summary JSON's Q_s (the library's own JSON writer, 9 digits);
- serial, Dask and Slurm runs of the same jobs: every bound array equal
  to the bit.

Slurm: a private single-node Slurm (munged, slurmctld, slurmd on
127.0.0.1, ports above 40000, every file in a temporary directory) is
started when the binaries are there and we are root; if it is not up
within SLURM_START_S (or GMSS_CAMPAIGN_SLURM=off), the generated script
is run once per task exactly
as the array would (SLURM_ARRAY_TASK_ID and the other array variables
set, same script, same working directory), and the test says which.
"""
import json
import os
import random
import re
import shutil
import socket
import subprocess
import sys
import tempfile
import time
import unittest

if "vgpreload" in os.environ.get("LD_PRELOAD", ""):
    print("1..0 # SKIP under valgrind (the C tests cover the library)")
    sys.exit(77)
try:
    import numpy as np
    import h5py
except ImportError:
    print("1..0 # SKIP numpy or h5py is not importable (apt-get install "
          "python3-numpy python3-h5py)")
    sys.exit(77)
try:
    import distributed
except ImportError:
    distributed = None

import gmss  # noqa: E402
from gmss import campaign  # noqa: E402

EXE = os.environ.get("GMSS_EXE", "gmss")
SOURCE = os.environ.get("GMSS_SOURCE_ROOT",
                        os.path.dirname(os.path.dirname(
                            os.path.abspath(__file__))))
#: how long the private Slurm may take to show its node idle
SLURM_START_S = 60
#: how long the array may take (6 jobs of ~1-5 s on a loaded machine)
SLURM_RUN_S = 600
#: the summary JSON prints Q_s with 9 significant digits
JSON_RTOL = 1e-8
#: environment of every run that compares to the bit (blas_threads)
ONE_THREAD = {"OPENBLAS_NUM_THREADS": "1", "OMP_NUM_THREADS": "1"}

CAMPAIGN = """\
[campaign]
name = ci
dir = {dir}

[bounds]
form = paper, srs-coupled
v0 = srs
combine_lv = rss, qs+rss
combine_sc = rss
base_floor = on
massive_floor = on
response_floor = off

[lv d1]
composite_modes = default/composite_modes.pch
composite_table = default/composite_modes.csv
interface_grid = 116
dummy_modes = default/dummy_modes.csv
dummy_rigid_mass = default/dummy_rigid_mass.csv
recovery.m0 = dummy
recovery.lv_damping = 0.01

[lv d2]
composite_modes = default/composite_modes.pch
composite_table = default/composite_modes.csv
interface_grid = 116
dummy_modes = default/dummy_modes.csv
dummy_rigid_mass = default/dummy_rigid_mass.csv
; a damping table (a file named by an option: relative to the campaign,
; written relative to each job), 2 % at every frequency
recovery.lv_damping = lv_damping_2pct.csv

[spacecraft base]
spacecraft_modes = default/newsc_modes.pch
spacecraft_table = default/newsc_modes.csv
spacecraft_rigid_mass = default/newsc_rigid_mass.csv
spacecraft_ltm = default/newsc_ltm.pch

[spacecraft heavy]
spacecraft_modes = heavy/newsc_modes.pch
spacecraft_table = heavy/newsc_modes.csv
spacecraft_rigid_mass = heavy/newsc_rigid_mass.csv
spacecraft_ltm = heavy/newsc_ltm.pch

[event thrust]
qddot = default/event_qddot.csv
q = default/event_q.csv
qdot = default/event_qdot.csv

[event cutoff]
lv = d1
qddot = cutoff/event_qddot.csv
q = cutoff/event_q.csv
qdot = cutoff/event_qdot.csv
"""

EXPECTED_JOBS = [("d1", "base", "thrust"), ("d1", "base", "cutoff"),
                 ("d1", "heavy", "thrust"), ("d1", "heavy", "cutoff"),
                 ("d2", "base", "thrust"), ("d2", "heavy", "thrust")]


def h5_tables(path):
    """Every bound array of one job's HDF5 output, read here with h5py:
    {name: numpy array}."""
    out = {}
    with h5py.File(path, "r") as f:
        def visit(name, obj):
            if isinstance(obj, h5py.Dataset) and (
                    name.startswith("NASTRAN/RESULT/")
                    or name.startswith("GMSS/BOUND/")):
                out[name] = obj[()]
        f.visititems(visit)
    return out


def write_campaign(root, name):
    path = os.path.join(root, name + ".campaign")
    with open(path, "w") as f:
        f.write(CAMPAIGN.format(dir=name))
    c = campaign.load(path)
    campaign.expand(c)
    return c


class LocalSlurm:
    """A private single-node Slurm in `root` (munge key, slurm.conf,
    state, spool, logs all there); start() is False when it does not come
    up within SLURM_START_S.  stop() ends exactly the daemons it started
    (by their pid files)."""

    def __init__(self, root):
        self.root = root
        self.env = dict(os.environ, SLURM_CONF=os.path.join(root,
                                                            "slurm.conf"))
        self.pidfiles = []
        self.why = ""

    def start(self):
        if os.environ.get("GMSS_CAMPAIGN_SLURM") == "off":
            self.why = "GMSS_CAMPAIGN_SLURM=off"
            return False
        tools = ["munged", "mungekey", "slurmctld", "slurmd", "sbatch",
                 "sinfo"]
        missing = [t for t in tools if not shutil.which(t)
                   and not os.path.exists("/usr/sbin/" + t)]
        if missing:
            self.why = "not installed: " + ", ".join(missing)
            return False
        if os.geteuid() != 0:
            self.why = "slurmd needs root"
            return False
        r = self.root
        md = os.path.join(r, "munge")
        os.makedirs(md, mode=0o700)
        for d in ("state", "spool"):
            os.makedirs(os.path.join(r, d))
        key = os.path.join(md, "munge.key")
        sock = os.path.join(md, "sock")
        try:
            subprocess.run(["mungekey", "--create", f"--keyfile={key}"],
                           check=True, capture_output=True, timeout=30,
                           env=self.daemon_env())
            os.chmod(key, 0o600)
            self.pidfiles.append(os.path.join(md, "pid"))
            subprocess.run(["munged", "--force", f"--key-file={key}",
                            f"--socket={sock}",
                            f"--pid-file={self.pidfiles[-1]}",
                            f"--log-file={md}/log",
                            f"--seed-file={md}/seed"],
                           check=True, capture_output=True, timeout=30,
                           env=self.daemon_env())
        except (subprocess.SubprocessError, OSError) as exc:
            self.why = f"munged: {exc}"
            return False
        host = socket.gethostname().split(".")[0]
        port = random.randrange(40000, 60000, 2)
        conf = f"""\
ClusterName=gmssci
SlurmctldHost={host}(127.0.0.1)
SlurmctldPort={port}
SlurmdPort={port + 1}
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket={sock}
CredType=cred/munge
StateSaveLocation={r}/state
SlurmdSpoolDir={r}/spool
SlurmctldPidFile={r}/slurmctld.pid
SlurmdPidFile={r}/slurmd.pid
SlurmctldLogFile={r}/slurmctld.log
SlurmdLogFile={r}/slurmd.log
ProctrackType=proctrack/pgid
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
SchedulerType=sched/builtin
MpiDefault=none
ReturnToService=2
JobCompType=jobcomp/none
AccountingStorageType=accounting_storage/none
JobAcctGatherType=jobacct_gather/none
InactiveLimit=0
KillWait=5
MinJobAge=300
NodeName={host} NodeAddr=127.0.0.1 CPUs={os.cpu_count() or 1} State=UNKNOWN
PartitionName=ci Nodes={host} Default=YES MaxTime=INFINITE State=UP
"""
        with open(self.env["SLURM_CONF"], "w") as f:
            f.write(conf)
        for daemon, pid in (("slurmctld", "slurmctld.pid"),
                            ("slurmd", "slurmd.pid")):
            self.pidfiles.append(os.path.join(r, pid))
            p = subprocess.run([daemon, "-f", self.env["SLURM_CONF"]],
                               env=self.daemon_env(), capture_output=True, text=True,
                               timeout=60)
            if p.returncode:
                self.why = f"{daemon} exit {p.returncode}: {p.stderr[-300:]}"
                return False
        t0 = time.monotonic()
        while time.monotonic() - t0 < SLURM_START_S:
            p = subprocess.run(["sinfo", "-h", "-o", "%T"], env=self.env,
                               capture_output=True, text=True, timeout=30)
            if p.returncode == 0 and p.stdout.strip() == "idle":
                self.started_s = time.monotonic() - t0
                return True
            time.sleep(1)
        self.why = f"node not idle after {SLURM_START_S} s"
        return False

    def daemon_env(self):
        """the daemons are not gmss: no sanitizer runtime preloaded (the
        tasks get it, through sbatch's environment)"""
        return {k: v for k, v in self.env.items()
                if k not in ("LD_PRELOAD", "ASAN_OPTIONS")}

    def sbatch_wait(self, script, *args):
        """submit and wait for the job (every array task) to end; returns
        0 when every task COMPLETED.  Polled here every 0.25 s rather than
        with `sbatch --wait`, whose sleeps grow 2, 8, 32 s: the 6-task
        array ended ~30 s before sbatch noticed (session 13, CI time)."""
        env = dict(self.env, **ONE_THREAD)
        p = subprocess.run(["sbatch", "--parsable", *args, script], env=env,
                           capture_output=True, text=True, timeout=60)
        if p.returncode:
            return p
        jid = p.stdout.strip().split(";")[0]
        t0 = time.monotonic()
        while True:
            q = subprocess.run(["squeue", "-h", "-j", jid, "-o", "%T"],
                               env=self.env, capture_output=True, text=True,
                               timeout=30)
            if q.returncode == 0 and not q.stdout.strip():
                break
            if time.monotonic() - t0 > SLURM_RUN_S:
                return subprocess.CompletedProcess(
                    p.args, 1, p.stdout, f"job {jid} not done after "
                    f"{SLURM_RUN_S} s: {q.stdout}{q.stderr}")
            time.sleep(0.25)
        s = subprocess.run(["scontrol", "-o", "show", "job", jid],
                           env=self.env, capture_output=True, text=True,
                           timeout=30)
        states = re.findall(r"JobState=(\S+)", s.stdout)
        ok = s.returncode == 0 and states and all(
            x == "COMPLETED" for x in states)
        return subprocess.CompletedProcess(
            p.args, 0 if ok else 1, p.stdout,
            "" if ok else f"job {jid}: {s.stdout}{s.stderr}")

    def stop(self):
        for pf in reversed(self.pidfiles):
            try:
                with open(pf) as f:
                    pid = int(f.read().split()[0])
                os.kill(pid, 15)
            except (OSError, ValueError, IndexError):
                pass


class CampaignTest(unittest.TestCase):

    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.mkdtemp(prefix="gmss-campaign-")
        for v in ("default", "heavy", "cutoff"):
            d = os.path.join(cls.tmp, v)
            os.mkdir(d)
            gmss.sample_write(d, variant=v)
        with open(os.path.join(cls.tmp, "lv_damping_2pct.csv"), "w") as f:
            f.write("freq_hz,zeta\n0,0.02\n1000,0.02\n")
        cls.serial = write_campaign(cls.tmp, "serial")
        t0 = time.perf_counter()
        cls.serial_records = campaign.run_serial(cls.serial)
        cls.serial_s = time.perf_counter() - t0
        cls.index = campaign.build_index(cls.serial)

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.tmp, ignore_errors=True)

    def assert_same_results(self, other):
        """every bound array of every job equal to the serial run's"""
        for a, b in zip(self.serial.jobs(), other.jobs()):
            ta, tb = h5_tables(a.h5), h5_tables(b.h5)
            self.assertEqual(sorted(ta), sorted(tb))
            self.assertGreater(len(ta), 8)
            for name in ta:
                self.assertTrue(np.array_equal(ta[name], tb[name]),
                                f"{b.h5} {name} differs from {a.h5}")
        with open(os.path.join(self.serial.directory, "index.csv")) as f:
            ia = f.read().splitlines()[1:]
        with open(os.path.join(other.directory, "index.csv")) as f:
            ib = f.read().splitlines()[1:]
        self.assertEqual(ia, ib)

    def test_expand(self):
        jobs = self.serial.jobs()
        self.assertEqual([(j.lv, j.spacecraft, j.event) for j in jobs],
                         EXPECTED_JOBS)
        with open(os.path.join(self.serial.directory, "jobs.txt")) as f:
            self.assertEqual(f.read().split("\n")[:-1], [j.ini for j in jobs])
        with open(jobs[4].ini) as f:          # d2: the table, relative
            self.assertIn("lv_damping = ../../../lv_damping_2pct.csv\n",
                          f.read())
        for r in self.serial_records:
            self.assertEqual(r["status"], "ok", r)

    def test_job_equals_sample_job(self):
        # the sample's seed job file (samples/sample_seed.ini, which `gmss
        # demo` writes beside sample.ini: the campaign's [bounds] are its
        # seed rules and floors), one thread as the campaign's jobs,
        # outputs elsewhere: run by the gmss command
        src = os.path.join(SOURCE, "samples", "sample_seed.ini")
        with open(src) as f:
            text = f.read()
        self.assertIn("combine_sc = rss\n", text)
        text = text.replace("combine_sc = rss\n",
                            "combine_sc = rss\nthreads = 1\n")
        ini = os.path.join(self.tmp, "default", "sample_1thread.ini")
        with open(ini, "w") as f:
            f.write(text)
        out = os.path.join(self.tmp, "ref")
        os.mkdir(out)
        subprocess.run([EXE, "run", ini, "--quiet", "--outdir", out,
                        "--basename", "ref"], check=True,
                       capture_output=True, env=dict(os.environ,
                                                     **ONE_THREAD))
        ref = h5_tables(os.path.join(out, "ref.h5"))
        mine = h5_tables(self.serial.jobs()[0].h5)    # d1, base, thrust
        self.assertEqual(sorted(ref), sorted(mine))
        for name in ref:
            self.assertTrue(np.array_equal(ref[name], mine[name]), name)

    def test_index_independent(self):
        jobs = self.serial.jobs()
        rows = {(r["case"], r["quantity"], r["id"], r["component"]): r
                for r in self.index}
        # recomputed here: per case and table, stack the six jobs' arrays
        cases = None
        tables = [h5_tables(j.h5) for j in jobs]
        with h5py.File(jobs[0].h5, "r") as f:
            # the subtitle ends with the job's units (" / UNITS ..."),
            # which the index leaves out of the case
            subs = [s.decode().split(": ", 1)[1].split(" / UNITS ")[0]
                    for s in f["GMSS/RESULT_SETS"]["SUBTITLE"]]
            cases = subs
        self.assertEqual(len(cases), 4)
        checked = 0
        for k, case in enumerate(cases):
            qs = np.stack([t[f"GMSS/BOUND/CASE{k + 1}/Q_S"] for t in tables])
            for s in range(qs.shape[1]):
                r = rows[(case, "q_s", s + 1, "")]
                self.assertEqual(r["max"], qs[:, s].max())
                self.assertEqual(r["job"], jobs[int(qs[:, s].argmax())].id)
                self.assertEqual(r["jobs_bounding"], len(jobs))
                checked += 1
            for tname, qname in (("DISPLACEMENT", "displacement"),
                                 ("ACCELERATION", "acceleration")):
                full = [t[f"NASTRAN/RESULT/NODAL/{tname}"] for t in tables]
                part = np.stack([a[a["DOMAIN_ID"] == k + 1] for a in full])
                for col, comp in zip(("X", "Y", "Z", "RX", "RY", "RZ"),
                                     ("T1", "T2", "T3", "R1", "R2", "R3")):
                    for p in range(part.shape[1]):
                        r = rows[(case, qname, int(part[0, p]["ID"]), comp)]
                        v = part[:, p][col]
                        self.assertEqual(r["max"], v.max())
                        # the first job of the largest value governs
                        self.assertEqual(r["job"], jobs[int(v.argmax())].id)
                        checked += 1
            full = [t["NASTRAN/RESULT/ELEMENTAL/ELEMENT_FORCE/BAR"]
                    for t in tables]
            part = np.stack([a[a["DOMAIN_ID"] == k + 1] for a in full])
            for col in ("BM1A", "BM2A", "BM1B", "BM2B", "TS1", "TS2", "AF",
                        "TRQ"):
                for e in range(part.shape[1]):
                    r = rows[(case, "force:BAR", int(part[0, e]["EID"]), col)]
                    v = part[:, e][col]
                    self.assertEqual(r["max"], v.max())
                    self.assertEqual(r["job"], jobs[int(v.argmax())].id)
                    second = np.sort(v)[-2]
                    self.assertEqual(r["second"], second)
                    checked += 1
        self.assertEqual(checked, len(rows))
        # the governing job's Q_s against its summary JSON (the library's
        # own writer, 9 digits); the job's labels from the manifest
        with open(os.path.join(self.serial.directory, "campaign.json")) as f:
            manifest = {j["id"]: j for j in json.load(f)["jobs"]}
        for r in self.index:
            if r["quantity"] != "q_s" or r["id"] > 3:
                continue
            with open(manifest[r["job"]]["summary"]) as f:
                ev = json.load(f)["events"][0]
            case = [c for c in ev["cases"]
                    if f"{c['form'].upper()} / LV {c['lv']} / SC {c['sc']}"
                    f" / TUNING {c['tuning'].upper()}" == r["case"]]
            self.assertEqual(len(case), 1, r["case"])
            self.assertLess(abs(case[0]["Q_s"][r["id"] - 1] - r["max"]),
                            JSON_RTOL * r["max"])
            self.assertEqual(ev["event"], r["event"])
            self.assertEqual(manifest[r["job"]]["spacecraft"],
                             r["spacecraft"])
        # the HDF5 index holds the same rows as the CSV
        with h5py.File(os.path.join(self.serial.directory, "index.h5")) as f:
            a = f["INDEX"][()]
            self.assertEqual(len(f["JOBS"]), len(jobs))
        self.assertEqual(len(a), len(self.index))
        for x, r in zip(a, self.index):
            self.assertEqual(x["max"], r["max"])
            self.assertEqual(x["job"].decode(), r["job"])
            self.assertEqual(x["case"].decode(), r["case"])
        # the CSV round-trips the doubles exactly
        import csv
        with open(os.path.join(self.serial.directory, "index.csv")) as f:
            next(f)
            got = list(csv.DictReader(f))
        self.assertEqual([float(g["max"]) for g in got],
                         [r["max"] for r in self.index])
        # 4 cases x the sample spacecraft's 60 modes
        self.assertEqual(sum(1 for r in self.index
                             if r["quantity"] == "q_s"), 4 * 60)

    def test_incomplete_refused(self):
        j = self.serial.jobs()[3]
        os.rename(j.h5, j.h5 + ".away")
        try:
            with self.assertRaisesRegex(campaign.CampaignError,
                                        f"1 of 6 jobs .*{j.id}"):
                campaign.build_index(self.serial, write=False)
        finally:
            os.rename(j.h5 + ".away", j.h5)

    def test_bad_descriptions(self):
        bad = os.path.join(self.tmp, "bad.campaign")
        for text, msg in (
                ("[lv a]\ncomposite_mode = x\n", "unknown key 'composite_mode'"),
                ("[lv a b]\n", "lv name 'a b'"),
                ("[flight x]\n", "unknown section"),
                ("[spacecraft s]\nbound.form = paper\n", "'bound' is not"),
                ("[lv a]\n[spacecraft s]\n[event e]\nqddot = q.csv\nlv = b\n",
                 "lv 'b' is not an LV configuration"),
                ("[event e]\nq = x.csv\n", "qddot is required")):
            with open(bad, "w") as f:
                f.write(text)
            with self.assertRaisesRegex(campaign.CampaignError, msg):
                campaign.load(bad).jobs()
        with open(bad, "w") as f:
            f.write(CAMPAIGN.format(dir="bad").replace(
                "heavy/newsc_ltm.pch", "heavy/none.pch"))
        with self.assertRaisesRegex(campaign.CampaignError,
                                    "spacecraft_ltm = .*none.pch: no such"):
            campaign.expand(campaign.load(bad))

    @unittest.skipIf(distributed is None, "python3-distributed is absent")
    def test_dask_equals_serial(self):
        c = write_campaign(self.tmp, "dask")
        t0 = time.perf_counter()
        recs = campaign.run_dask(c, workers=2)
        dask_s = time.perf_counter() - t0
        pids = {r["pid"] for r in recs}
        self.assertNotIn(os.getpid(), pids)
        self.assertEqual(len(pids), 2, recs)
        campaign.build_index(c)
        self.assert_same_results(c)
        print(f"\n# serial {self.serial_s:.1f} s, dask (2 workers) "
              f"{dask_s:.1f} s", file=sys.stderr)

    def test_slurm_array(self):
        c = write_campaign(self.tmp, "slurm")
        script, index_script, _ = campaign.slurm_script(c, gmss=EXE)
        slurm = LocalSlurm(os.path.join(self.tmp, "slurmd"))
        try:
            up = slurm.start()
            if up:
                p = slurm.sbatch_wait(script)
                self.assertEqual(p.returncode, 0, p.stderr)
                p = slurm.sbatch_wait(index_script)
                self.assertEqual(p.returncode, 0, p.stderr)
                how = f"local Slurm (up in {slurm.started_s:.0f} s)"
        finally:
            slurm.stop()
        if not up:
            # exactly as the array would: same script, one process per
            # task, the array's variables, the script's working directory
            n = len(c.jobs())
            for k in range(n):
                env = dict(os.environ, SLURM_ARRAY_TASK_ID=str(k),
                           SLURM_ARRAY_JOB_ID="1", SLURM_JOB_ID=str(k + 1),
                           SLURM_ARRAY_TASK_COUNT=str(n),
                           SLURM_ARRAY_TASK_MIN="0",
                           SLURM_ARRAY_TASK_MAX=str(n - 1))
                subprocess.run(["bash", script], cwd=c.directory, env=env,
                               check=True, capture_output=True)
            subprocess.run(["bash", index_script], cwd=c.directory,
                           check=True, capture_output=True)
            how = f"tasks run as the array would ({slurm.why})"
        print(f"\n# slurm: {how}", file=sys.stderr)
        for j in c.jobs():
            with open(j.summary) as f:
                self.assertEqual(json.load(f)["status"], "ok")
        self.assert_same_results(c)


if __name__ == "__main__":
    unittest.main(verbosity=2)
