"""Campaigns: events x spacecraft variants x LV configurations, run as
many independent `gmss run` jobs -- serially, on a Dask distributed
cluster, or as a Slurm job array -- and one index of the governing bounds
(doc/campaign.md).

A campaign is described by an INI file (below) or built in Python::

    from gmss import campaign
    c = campaign.load("sample.campaign")        # or Campaign(...) by hand
    c.expand()                                  # job files + manifest
    campaign.run_serial(c)                      # or run_dask(c, workers=2)
    idx = campaign.build_index(c)               # index.csv + index.h5

The description::

    [campaign]
    name = sample                ; a label
    dir = runs                   ; where jobs and outputs go (created)
    threads = 1                  ; [bounds] threads of every job
    gmss = /usr/bin/gmss         ; the command the Slurm tasks run

    [job] / [recovery] / [srs] / [bounds]   ; copied into every job

    [lv NAME]                    ; one LV configuration
    composite_modes = ...        ; every [inputs] key of the LV side
    dummy_modes = ...
    recovery.lv_damping = 0.02   ; SECTION.KEY: a per-configuration option

    [spacecraft NAME]            ; one spacecraft variant
    spacecraft_modes = ...       ; every [inputs] spacecraft_* key
    bounds.combine_sc = rss      ; SECTION.KEY as above

    [event NAME]                 ; one LV event
    qddot = ...                  ; the keys of a job's [event NAME]
    lv = NAME, NAME              ; the LV configurations it applies to
                                 ; (default: every one)

Every (LV configuration, spacecraft variant, event of that LV) is one job:
``DIR/jobs/ID/ID.ini`` with its outputs ``ID.h5`` (and the run's CSV side
outputs) beside it, ``ID.summary.json`` the run summary.
``DIR/campaign.json`` is the manifest, ``DIR/jobs.txt`` the job files in
task order (line k+1 = Slurm array task k).

Run ``python3 -m gmss.campaign --help`` for the command line.
"""

import argparse
import configparser
import contextlib
import csv
import ctypes
import json
import math
import os
import shlex
import sys
import time
import uuid

__all__ = ["Campaign", "Job", "CampaignError", "load", "expand",
           "run_serial", "run_dask", "run_task", "slurm_script",
           "build_index", "read_job_bounds", "main"]

#: The job file line limit (doc/job-file.md: Debian's libinih, 197
#: characters); a longer line is refused here, never split.
JOB_LINE_MAX = 197

#: [inputs] keys an LV configuration may set (doc/job-file.md).
LV_INPUT_KEYS = ("composite_modes", "composite_subcase", "composite_table",
                 "composite_damping", "interface_grid",
                 "interface_components", "dummy_modes", "dummy_rigid_mass")
#: [inputs] keys a spacecraft variant may set.
SC_INPUT_KEYS = ("spacecraft_modes", "spacecraft_subcase",
                 "spacecraft_table", "spacecraft_rigid_mass",
                 "spacecraft_k", "spacecraft_m", "spacecraft_ltm",
                 "spacecraft_ltm_subcases", "spacecraft_ltm_accel",
                 "gpwg_check")
#: keys of a job's [event NAME] section.
EVENT_KEYS = ("qddot", "q", "qdot", "initial_state")
#: [inputs] / [event] keys whose values are input paths.
PATH_KEYS = {"composite_modes", "composite_table", "dummy_modes",
             "dummy_rigid_mass", "spacecraft_modes", "spacecraft_table",
             "spacecraft_rigid_mass", "spacecraft_k", "spacecraft_m",
             "spacecraft_ltm", "qddot", "q", "qdot"}
#: option keys whose value may be a file (doc/job-file.md), and the
#: keywords that are not files.
OPTION_PATH_KEYS = {"m0": ("zero", "dummy"), "lv_damping": (),
                    "weights": (), "weights_sc": (),
                    "initial_state": ("auto", "rest", "first-sample")}
#: option sections copied into every job (and SECTION.KEY overrides).
OPTION_SECTIONS = ("job", "recovery", "srs", "bounds")
#: keys of [campaign].
CAMPAIGN_KEYS = ("name", "dir", "threads", "gmss", "force")
#: names of LV configurations, variants, events: those of a job's event
#: (1-31 letters, digits, '_', '-', '.'), so a job id built from them is a
#: plain file name.
NAME_CHARS = set("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
                 "0123456789_-.")
NAME_MAX = 31

#: The outputs every job writes: the HDF5 file the index reads (full
#: double precision), nothing else (the OP2 / punch / HTML of every job of
#: a campaign would be hundreds of files nobody opens; a job can be re-run
#: alone for its report).
JOB_OUTPUTS = {"op2": "no", "punch": "no", "hdf5": "yes", "html": "no"}

#: Case subtitles in the result sets: "BOUND EVENT: CASE" (the run's
#: result set SUBTITLE, doc/formats-hdf5.md); the index keys on CASE.
SUBTITLE_PREFIX = "BOUND "
#: what the run appends to every subtitle: " / UNITS SI" (doc/job-file.md)
UNITS_SUFFIX = " / UNITS "

#: HDF5 component columns of nodal results, in T1..R3 order.
NODAL_COLUMNS = ("X", "Y", "Z", "RX", "RY", "RZ")
NODAL_COMPONENTS = ("T1", "T2", "T3", "R1", "R2", "R3")
#: index quantities from the nodal tables.
NODAL_QUANTITIES = {"DISPLACEMENT": "displacement",
                    "ACCELERATION": "acceleration"}


class CampaignError(Exception):
    """A bad campaign description, a failed job or an incomplete index;
    the message names the file, section and key (or the job)."""


def _check_name(kind, name, where):
    if not (1 <= len(name) <= NAME_MAX) or not set(name) <= NAME_CHARS:
        raise CampaignError(
            f"{where}: {kind} name {name!r}: 1-{NAME_MAX} letters, digits, "
            "'_', '-', '.' (it names the job and, for an event, the job's "
            "[event] section)")


class Part:
    """An LV configuration, a spacecraft variant or an event: its job
    keys (``inputs``: [inputs] or [event] keys, paths absolute) and its
    option overrides (``options``: {section: {key: value}})."""

    def __init__(self, name, inputs=None, options=None, lv=None):
        self.name = name
        self.inputs = dict(inputs or {})
        self.options = {s: dict(kv) for s, kv in (options or {}).items()}
        self.lv = list(lv) if lv else None    # events only

    def to_dict(self):
        d = {"name": self.name, "inputs": self.inputs,
             "options": self.options}
        if self.lv is not None:
            d["lv"] = self.lv
        return d


class Job:
    """One job of a campaign: (LV configuration, spacecraft variant,
    event), its id, its job file and output basename."""

    def __init__(self, index, lv, spacecraft, event, directory):
        self.index = index
        self.lv, self.spacecraft, self.event = lv, spacecraft, event
        self.id = f"j{index:04d}"
        self.dir = os.path.join(directory, "jobs", self.id)
        self.ini = os.path.join(self.dir, self.id + ".ini")
        self.h5 = os.path.join(self.dir, self.id + ".h5")
        self.summary = os.path.join(self.dir, self.id + ".summary.json")

    def to_dict(self):
        return {"id": self.id, "task": self.index, "lv": self.lv,
                "spacecraft": self.spacecraft, "event": self.event,
                "ini": self.ini, "h5": self.h5, "summary": self.summary}


class Campaign:
    """A campaign: LV configurations, spacecraft variants, events and the
    options every job shares.  ``directory`` is where the jobs go;
    ``options`` {section: {key: value}} for [job] [recovery] [srs]
    [bounds]; ``threads`` the [bounds] threads of each job (default 1: the
    parallelism is across jobs); ``gmss`` the command Slurm tasks run."""

    def __init__(self, directory, name="campaign", options=None,
                 threads=1, gmss=None, force=True, source=None):
        self.directory = os.path.abspath(directory)
        self.name = name
        self.options = {s: dict(kv) for s, kv in (options or {}).items()}
        self.threads = int(threads)
        self.gmss = gmss
        self.force = bool(force)
        self.source = source
        self.lvs, self.spacecraft, self.events = [], [], []

    def _add(self, items, kind, name, part):
        _check_name(kind, name, self.source or "campaign")
        if any(p.name == name for p in items):
            raise CampaignError(f"{self.source or 'campaign'}: {kind} "
                                f"{name!r} given twice")
        items.append(part)
        return part

    def add_lv(self, name, inputs, options=None):
        """Add an LV configuration: [inputs] keys of the LV side
        (:data:`LV_INPUT_KEYS`), option overrides {section: {key: v}}."""
        _check_keys(f"lv {name}", inputs, LV_INPUT_KEYS)
        return self._add(self.lvs, "lv", name, Part(name, inputs, options))

    def add_spacecraft(self, name, inputs, options=None):
        """Add a spacecraft variant (:data:`SC_INPUT_KEYS`)."""
        _check_keys(f"spacecraft {name}", inputs, SC_INPUT_KEYS)
        return self._add(self.spacecraft, "spacecraft", name,
                         Part(name, inputs, options))

    def add_event(self, name, inputs, lv=None, options=None):
        """Add an event (:data:`EVENT_KEYS`); `lv` lists the LV
        configurations it applies to (None: every one)."""
        _check_keys(f"event {name}", inputs, EVENT_KEYS)
        if "qddot" not in inputs:
            raise CampaignError(f"{self.source or 'campaign'}: event "
                                f"{name}: qddot is required")
        return self._add(self.events, "event", name,
                         Part(name, inputs, options, lv))

    def jobs(self):
        """The jobs, in task order: LV configurations, then spacecraft
        variants, then events (each in the order given)."""
        where = self.source or "campaign"
        lv_names = [p.name for p in self.lvs]
        for e in self.events:
            for n in e.lv or ():
                if n not in lv_names:
                    raise CampaignError(
                        f"{where}: event {e.name}: lv {n!r} is not an LV "
                        f"configuration (there are: {', '.join(lv_names)})")
        out = []
        for lv in self.lvs:
            for sc in self.spacecraft:
                for e in self.events:
                    if e.lv is None or lv.name in e.lv:
                        out.append(Job(len(out), lv.name, sc.name, e.name,
                                       self.directory))
        if not out:
            raise CampaignError(f"{where}: no job (needs at least one lv, "
                                "one spacecraft and one event)")
        return out

    def to_dict(self):
        return {"name": self.name, "directory": self.directory,
                "source": self.source, "threads": self.threads,
                "gmss": self.gmss, "force": self.force,
                "options": self.options,
                "lv": [p.to_dict() for p in self.lvs],
                "spacecraft": [p.to_dict() for p in self.spacecraft],
                "events": [p.to_dict() for p in self.events],
                "jobs": [j.to_dict() for j in self.jobs()]}


def _check_keys(where, inputs, known):
    for k in inputs:
        if k not in known:
            raise CampaignError(f"{where}: unknown key {k!r} (known: "
                                f"{', '.join(known)})")


def _split_list(text):
    return [t.strip() for t in text.split(",") if t.strip()]


def load(path):
    """Read a campaign description (INI, module docstring) from `path`.
    Relative paths resolve against its directory."""
    cp = configparser.ConfigParser(interpolation=None,
                                   inline_comment_prefixes=(";",),
                                   strict=True)
    cp.optionxform = str
    try:
        with open(path, encoding="utf-8") as f:
            cp.read_file(f)
    except (configparser.Error, UnicodeDecodeError) as exc:
        raise CampaignError(f"{path}: {exc}") from None
    base = os.path.dirname(os.path.abspath(path))

    def absolute(p):
        return p if os.path.isabs(p) else os.path.normpath(
            os.path.join(base, p))

    def maybe_path(k, v):
        # a value that is a number or a keyword stays; else it is a file
        # relative to the campaign (the job reader checks it exists)
        if k in OPTION_PATH_KEYS and v not in OPTION_PATH_KEYS[k] \
                and not _numeric(v):
            return absolute(v)
        return v

    head = dict(cp["campaign"]) if cp.has_section("campaign") else {}
    _check_keys(f"{path}: [campaign]", head, CAMPAIGN_KEYS)
    name = head.get("name", os.path.splitext(os.path.basename(path))[0])
    try:
        threads = int(head.get("threads", "1"))
    except ValueError:
        raise CampaignError(f"{path}: [campaign] threads: "
                            f"{head['threads']!r} is not an integer") \
            from None
    force = head.get("force", "yes").lower()
    if force not in ("yes", "no", "true", "false", "on", "off"):
        raise CampaignError(f"{path}: [campaign] force: {force!r} is not "
                            "yes or no")
    c = Campaign(absolute(head.get("dir", name)), name=name,
                 threads=threads, gmss=head.get("gmss"),
                 force=force in ("yes", "true", "on"),
                 source=os.path.abspath(path))
    for sec in cp.sections():
        kv = dict(cp[sec])
        kind, _, pname = sec.partition(" ")
        pname = pname.strip()
        if sec == "campaign":
            continue
        if sec in OPTION_SECTIONS:
            c.options[sec] = {k: maybe_path(k, v) for k, v in kv.items()}
            continue
        if kind not in ("lv", "spacecraft", "event") or not pname:
            raise CampaignError(
                f"{path}: [{sec}]: unknown section (known: [campaign], "
                f"[{'], ['.join(OPTION_SECTIONS)}], [lv NAME], "
                "[spacecraft NAME], [event NAME])")
        inputs, options, lv = {}, {}, None
        for k, v in kv.items():
            if "." in k:
                s, _, key = k.partition(".")
                if s not in OPTION_SECTIONS:
                    raise CampaignError(
                        f"{path}: [{sec}] {k}: {s!r} is not one of "
                        f"{', '.join(OPTION_SECTIONS)}")
                options.setdefault(s, {})[key] = maybe_path(key, v)
            elif kind == "event" and k == "lv":
                lv = _split_list(v)
            else:
                inputs[k] = absolute(v) if k in PATH_KEYS \
                    else maybe_path(k, v)
        try:
            if kind == "lv":
                c.add_lv(pname, inputs, options)
            elif kind == "spacecraft":
                c.add_spacecraft(pname, inputs, options)
            else:
                c.add_event(pname, inputs, lv, options)
        except CampaignError as exc:
            raise CampaignError(f"{path}: [{sec}]: {exc}") from None
    return c


def _job_text(c, job):
    """The job file of `job` (doc/job-file.md), paths relative to its
    directory."""
    lv = next(p for p in c.lvs if p.name == job.lv)
    sc = next(p for p in c.spacecraft if p.name == job.spacecraft)
    ev = next(p for p in c.events if p.name == job.event)
    options = {s: dict(kv) for s, kv in c.options.items()}
    for part in (lv, sc, ev):               # later parts override
        for s, kv in part.options.items():
            options.setdefault(s, {}).update(kv)
    options.setdefault("bounds", {}).setdefault("threads", str(c.threads))
    options.setdefault("job", {}).setdefault(
        "title", f"{c.name} {job.id}: lv {job.lv}, spacecraft "
        f"{job.spacecraft}, event {job.event}")

    def value(k, v):
        if k in PATH_KEYS or (k in OPTION_PATH_KEYS and os.path.isabs(v)):
            v = os.path.relpath(v, job.dir)
            if v == os.path.basename(v) and _numeric(v):
                v = "./" + v
        return v

    lines = [f"; gmss campaign {c.name}: job {job.id} (lv {job.lv}, "
             f"spacecraft {job.spacecraft}, event {job.event})",
             "; written by gmss.campaign (doc/campaign.md)", ""]

    def section(name, kv):
        lines.append(f"[{name}]")
        lines.extend(f"{k} = {value(k, v)}" for k, v in kv.items())
        lines.append("")

    section("job", options.pop("job"))
    inputs = dict(lv.inputs)
    inputs.update(sc.inputs)
    section("inputs", inputs)
    section(f"event {ev.name}", ev.inputs)
    for s in ("recovery", "srs", "bounds"):
        if s in options:
            section(s, options[s])
    section("outputs", dict(dir=".", basename=job.id,
                            force="yes" if c.force else "no",
                            **JOB_OUTPUTS))
    for n, line in enumerate(lines, 1):
        if len(line) > JOB_LINE_MAX:
            raise CampaignError(
                f"{job.ini}:{n}: {len(line)} characters, more than the job "
                f"file's {JOB_LINE_MAX}: {line[:60]}... (put the campaign "
                "directory nearer its inputs)")
    return "\n".join(lines)


def _numeric(text):
    try:
        float(text)
        return True
    except ValueError:
        return False


def _write_atomic(path, text):
    tmp = f"{path}.part-{os.getpid()}"
    with open(tmp, "w", encoding="utf-8") as f:
        f.write(text)
    os.replace(tmp, path)


def expand(c):
    """Write every job file, ``DIR/jobs.txt`` and the manifest
    ``DIR/campaign.json``; return the jobs.  Inputs are checked to exist
    (the job reader checks them again, with its own messages)."""
    jobs = c.jobs()
    for part in c.lvs + c.spacecraft + c.events:
        for k, v in part.inputs.items():
            if k in PATH_KEYS and not os.path.isfile(v):
                raise CampaignError(f"{c.source or 'campaign'}: {part.name}: "
                                    f"{k} = {v}: no such file")
    os.makedirs(c.directory, exist_ok=True)
    for j in jobs:
        os.makedirs(j.dir, exist_ok=True)
        _write_atomic(j.ini, _job_text(c, j) + "\n")
    _write_atomic(os.path.join(c.directory, "jobs.txt"),
                  "".join(j.ini + "\n" for j in jobs))
    _write_atomic(os.path.join(c.directory, "campaign.json"),
                  json.dumps(c.to_dict(), indent=1) + "\n")
    return jobs


# --------------------------------------------------------------- running

#: OpenBLAS libraries whose thread count a job fixes (libgmss links
#: libopenblas.so.0; numpy Debian's libblas.so.3).
BLAS_LIBRARIES = ("libopenblas.so.0", "libblas.so.3")


@contextlib.contextmanager
def blas_threads(n):
    """Run the block with every loaded OpenBLAS at `n` threads, restoring
    the old counts after.  Needed for equal results: OpenBLAS splits its
    sums by thread, so a job run with 2 BLAS threads and the same job
    with 1 differ in the last digits (measured on the sample: 1040 of
    1088 bounds, up to 2e-11 relative).  Libraries not loaded, or not
    OpenBLAS, are left alone (then OPENBLAS_NUM_THREADS decides)."""
    old = []
    for name in BLAS_LIBRARIES:
        try:
            h = ctypes.CDLL(name, mode=os.RTLD_NOLOAD | os.RTLD_LOCAL)
            get = h.openblas_get_num_threads
            put = h.openblas_set_num_threads
        except (OSError, AttributeError):
            continue
        get.restype = ctypes.c_int
        put.argtypes = [ctypes.c_int]
        old.append((put, get()))
        put(int(n))
    try:
        yield [n for _, n in old]
    finally:
        for put, k in old:
            put(k)


def run_task(job_ini, threads=1):
    """Run one job file in this process through the library
    (gmss.run_job), with OpenBLAS at `threads` threads
    (:func:`blas_threads`), and write its summary beside it as
    ``ID.summary.json``.  Returns a small record: id, status ('ok' or
    'error'), seconds, cpu_seconds, warnings, error text.  Never raises for a failed
    job (the record says so): one bad job must not stop a campaign."""
    import gmss
    jid = os.path.splitext(os.path.basename(job_ini))[0]
    summary_path = os.path.join(os.path.dirname(job_ini),
                                jid + ".summary.json")
    t0, c0 = time.perf_counter(), time.thread_time()
    rec = {"id": jid, "ini": job_ini, "pid": os.getpid(),
           "host": os.uname().nodename}
    try:
        # errors only on the log: every warning is in the summary
        # (warning_list), and the record counts them
        with gmss.Session(log_level=1) as s, blas_threads(threads):
            summary = gmss.run_job(job_ini, session=s)
        rec.update(status="ok", warnings=summary.get("warnings", 0))
    except gmss.GmssError as exc:
        summary = getattr(exc, "summary", None) or {"status": "error"}
        summary.setdefault("error", str(exc))
        rec.update(status="error", error=str(exc))
    # wall and CPU seconds of the job (the calling thread's CPU: the
    # job's own with threads = 1)
    rec["seconds"] = time.perf_counter() - t0
    rec["cpu_seconds"] = time.thread_time() - c0
    _write_atomic(summary_path, json.dumps(summary) + "\n")
    return rec


def _check_records(records):
    bad = [r for r in records if r["status"] != "ok"]
    if bad:
        raise CampaignError(
            f"{len(bad)} of {len(records)} jobs failed: "
            + "; ".join(f"{r['id']}: {r.get('error', '?')}" for r in bad[:5]))
    return records


def run_serial(c, check=True):
    """Run every job one after the other in this process; return the
    records (:func:`run_task`).  `check`: raise CampaignError when a job
    failed."""
    jobs = c.jobs()
    records = [run_task(j.ini, c.threads) for j in jobs]
    return _check_records(records) if check else records


def run_dask(c, workers=2, client=None, check=True):
    """Run every job on Dask distributed: on `client` (a
    ``distributed.Client`` of any cluster), or on a LocalCluster of
    `workers` worker processes, one thread each (each job runs in a
    worker process of its own library instance: no two jobs share a
    process at once).  Return the records in task order."""
    try:
        import distributed
    except ImportError:
        raise CampaignError("run_dask needs Dask distributed (Debian: "
                            "apt-get install python3-distributed)") \
            from None
    jobs = c.jobs()
    token = uuid.uuid4().hex[:8]       # keys unique per call on a cluster
    own = client is None
    cluster = None
    if own:
        # the worker processes' BLAS and OpenMP at the jobs' thread count
        # from their start (Dask's nanny sets 1 by default; said here)
        env = {k: str(c.threads) for k in THREAD_ENV}
        cluster = distributed.LocalCluster(
            n_workers=workers, threads_per_worker=1, processes=True,
            dashboard_address=None, silence_logs=40, env=env)
        client = distributed.Client(cluster)
    try:
        keys = [f"gmss-{c.name}-{j.id}-{token}" for j in jobs]
        futures = client.map(run_task, [j.ini for j in jobs],
                             threads=c.threads, pure=False, key=keys)
        records = client.gather(futures)
    finally:
        if own:
            client.close()
            cluster.close()
    return _check_records(records) if check else records


#: environment variables that set a job's BLAS / OpenMP threads.
THREAD_ENV = ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS")


def slurm_script(c, gmss=None, max_parallel=None, partition=None,
                 time_limit=None, extra=()):
    """Write the Slurm job array ``DIR/campaign.sbatch`` (task k runs
    ``gmss run`` on line k+1 of jobs.txt, its summary with --json to
    ``ID.summary.json``) and ``DIR/index.sbatch`` (the index, after the
    array), and ``DIR/submit.sh`` submitting both; return the paths."""
    jobs = c.jobs()
    exe = gmss or c.gmss or os.environ.get("GMSS_EXE") or "gmss"
    if os.sep in exe:               # the tasks run in their job's directory
        exe = os.path.abspath(exe)
    d = c.directory
    if any(ch.isspace() for ch in d):
        raise CampaignError(f"{d}: a blank in the campaign directory "
                            "cannot be written on an #SBATCH line")
    os.makedirs(os.path.join(d, "logs"), exist_ok=True)
    arr = f"0-{len(jobs) - 1}" + (f"%{max_parallel}" if max_parallel else "")
    head = ["#!/bin/bash",
            f"#SBATCH --job-name=gmss-{c.name}",
            f"#SBATCH --array={arr}",
            f"#SBATCH --output={d}/logs/%A_%a.out",
            f"#SBATCH --cpus-per-task={max(c.threads, 1)}",
            f"#SBATCH --chdir={d}"]
    if partition:
        head.append(f"#SBATCH --partition={partition}")
    if time_limit:
        head.append(f"#SBATCH --time={time_limit}")
    head.extend(f"#SBATCH {x}" for x in extra)
    q = shlex.quote
    body = [
        f"# gmss campaign {c.name}: {len(jobs)} jobs, one array task each",
        "# (doc/campaign.md); task k runs line k+1 of jobs.txt.",
        "set -eu",
        "# BLAS and OpenMP threads as in every other runner of the campaign",
        "# (equal results to the last digit: gmss.campaign.blas_threads)",
    ] + [f"export {k}={c.threads}" for k in THREAD_ENV] + [
        f"GMSS={q(exe)}",
        f"LIST={q(os.path.join(d, 'jobs.txt'))}",
        ': "${SLURM_ARRAY_TASK_ID:?not set: run this under sbatch '
        '(or set it to a task number)}"',
        'JOB=$(sed -n "$((SLURM_ARRAY_TASK_ID + 1))p" "$LIST")',
        '[ -n "$JOB" ] || { echo "task $SLURM_ARRAY_TASK_ID: no line '
        '$((SLURM_ARRAY_TASK_ID + 1)) in $LIST" >&2; exit 2; }',
        'DIR=$(dirname "$JOB"); ID=$(basename "$JOB" .ini)',
        'cd "$DIR"',
        "# the summary (also on failure) to ID.summary.json, whole or not",
        "# at all; the exit status is gmss's (1 bad input, 3 strict)",
        'rc=0',
        '"$GMSS" run "$JOB" --json --quiet > "$ID.summary.json.part" || '
        'rc=$?',
        'mv -f "$ID.summary.json.part" "$ID.summary.json"',
        'echo "task $SLURM_ARRAY_TASK_ID: $ID exit $rc on $(hostname)"',
        'exit $rc']
    script = os.path.join(d, "campaign.sbatch")
    _write_atomic(script, "\n".join(head + [""] + body) + "\n")
    os.chmod(script, 0o755)
    py = sys.executable or "/usr/bin/python3"
    # the package and library of this process, as absolute paths (the
    # index job runs in DIR)
    env = []
    if os.environ.get("PYTHONPATH"):
        pp = os.pathsep.join(os.path.abspath(x) for x in
                             os.environ["PYTHONPATH"].split(os.pathsep) if x)
        env.append(f"export PYTHONPATH={q(pp)}")
    lib = os.environ.get("GMSS_LIBRARY")
    if lib:
        lib = os.path.abspath(lib) if os.sep in lib else lib
        env.append(f"export GMSS_LIBRARY={q(lib)}")
    idx = os.path.join(d, "index.sbatch")
    _write_atomic(idx, "\n".join([
        "#!/bin/bash", f"#SBATCH --job-name=gmss-{c.name}-index",
        f"#SBATCH --output={d}/logs/index-%j.out", f"#SBATCH --chdir={d}",
        "set -eu"] + env + [
        f"exec {q(py)} -m gmss.campaign index {q(d)}"]) + "\n")
    os.chmod(idx, 0o755)
    sub = os.path.join(d, "submit.sh")
    _write_atomic(sub, "\n".join([
        "#!/bin/sh", "# submit the array, then the index once every task "
        "succeeded", "set -eu",
        f"jid=$(sbatch --parsable {q(script)})",
        f"sbatch --dependency=afterok:\"$jid\" {q(idx)}",
        'echo "array $jid"']) + "\n")
    os.chmod(sub, 0o755)
    return script, idx, sub


# ----------------------------------------------------------------- index

def read_job_bounds(h5_path):
    """Every bound of one job's HDF5 output, as {(case, quantity, id,
    component): value}: quantity 'q_s' (id = spacecraft mode s, 1-based,
    component ''), 'displacement' / 'acceleration' (id = grid, T1..R3)
    and 'force:ETYPE' / 'stress:ETYPE' / 'strain:ETYPE' (id = element,
    component = the column name).  NaN (no bound) entries are left out.
    `case` is the result set's SUBTITLE after 'BOUND EVENT: '."""
    import h5py
    import numpy as np
    out = {}
    with h5py.File(h5_path, "r") as f:
        rs = f["GMSS/RESULT_SETS"][()]
        case_of = {}
        for r in rs:
            sub = r["SUBTITLE"].decode()
            if not sub.startswith(SUBTITLE_PREFIX) or ": " not in sub:
                raise CampaignError(f"{h5_path}: /GMSS/RESULT_SETS: "
                                    f"subtitle {sub!r} is not 'BOUND "
                                    "EVENT: CASE'")
            case = sub.split(": ", 1)[1]
            # the job's units close the subtitle (" / UNITS SI"): a job
            # property, not part of the case
            if UNITS_SUFFIX in case:
                case = case.rsplit(UNITS_SUFFIX, 1)[0]
            case_of[int(r["DOMAIN_ID"])] = case
        for k, case in enumerate(case_of[d] for d in sorted(case_of)):
            qs = f[f"GMSS/BOUND/CASE{k + 1}/Q_S"][()]
            for s, v in enumerate(qs, 1):
                if not math.isnan(v):
                    out[(case, "q_s", s, "")] = float(v)
        nodal = f.get("NASTRAN/RESULT/NODAL")
        for tname, qname in NODAL_QUANTITIES.items():
            if nodal is None or tname not in nodal:
                continue
            t = nodal[tname][()]
            for row in t:
                case = case_of[int(row["DOMAIN_ID"])]
                for col, comp in zip(NODAL_COLUMNS, NODAL_COMPONENTS):
                    v = float(row[col])
                    if not math.isnan(v):
                        out[(case, qname, int(row["ID"]), comp)] = v
        el = f.get("NASTRAN/RESULT/ELEMENTAL")
        if el is not None:
            for kind in el:
                kname = {"ELEMENT_FORCE": "force", "STRESS": "stress",
                         "STRAIN": "strain"}.get(kind, kind.lower())
                for etype in el[kind]:
                    t = el[kind][etype][()]
                    names = t.dtype.names
                    key = "EID" if "EID" in names else "ID"
                    cols = [n for n in names
                            if n not in (key, "DOMAIN_ID")
                            and np.issubdtype(t.dtype[n], np.floating)]
                    for row in t:
                        case = case_of[int(row["DOMAIN_ID"])]
                        for col in cols:
                            v = float(row[col])
                            if not math.isnan(v):
                                out[(case, f"{kname}:{etype}",
                                     int(row[key]), col)] = v
    return out


#: The index columns (CSV header, HDF5 compound fields).
INDEX_FIELDS = ("case", "quantity", "id", "component", "max", "job",
                "event", "spacecraft", "lv", "jobs_bounding", "second",
                "second_job")


def build_index(c, write=True):
    """The index of a campaign: for every bounded item (case, quantity,
    id, component) the largest bound over the jobs and the job that
    governs it (ties: the first job in task order), the number of jobs
    that bound the item and the runner-up.  Written as
    ``DIR/index.csv`` and ``DIR/index.h5`` (h5py) when `write`.  Raises
    CampaignError when a job has no HDF5 output or its summary says it
    failed: an index without a job could understate a governing bound."""
    if isinstance(c, str):
        c = load_manifest(c)
    jobs = c.jobs()
    missing = []
    for j in jobs:
        ok = os.path.isfile(j.h5) and os.path.isfile(j.summary)
        if ok:
            try:
                with open(j.summary, encoding="utf-8") as f:
                    ok = json.load(f).get("status") == "ok"
            except ValueError:      # empty or cut: the task died
                ok = False
        if not ok:
            missing.append(j.id)
    if missing:
        raise CampaignError(
            f"{c.directory}: {len(missing)} of {len(jobs)} jobs have no "
            f"successful result ({', '.join(missing[:10])}"
            f"{' ...' if len(missing) > 10 else ''}): no index written "
            "(it could understate a governing bound); re-run them")
    best = {}     # key -> [max, job, n, second, second_job]
    for j in jobs:
        for key, v in read_job_bounds(j.h5).items():
            b = best.get(key)
            if b is None:
                best[key] = [v, j, 1, float("nan"), None]
                continue
            b[2] += 1
            if v > b[0]:
                b[3], b[4] = b[0], b[1]
                b[0], b[1] = v, j
            elif b[4] is None or v > b[3]:
                b[3], b[4] = v, j
    rows = []
    for key in sorted(best, key=lambda k: (k[0], k[1], k[2], k[3])):
        v, j, n, v2, j2 = best[key]
        rows.append({"case": key[0], "quantity": key[1], "id": key[2],
                     "component": key[3], "max": v, "job": j.id,
                     "event": j.event, "spacecraft": j.spacecraft,
                     "lv": j.lv, "jobs_bounding": n, "second": v2,
                     "second_job": j2.id if j2 else ""})
    if write:
        _write_index(c, jobs, rows)
    return rows


def _write_index(c, jobs, rows):
    import h5py
    import numpy as np
    d = c.directory
    tmp = os.path.join(d, f"index.csv.part-{os.getpid()}")
    with open(tmp, "w", newline="", encoding="utf-8") as f:
        f.write(f"# gmss campaign {c.name}: governing bounds over "
                f"{len(jobs)} jobs (doc/campaign.md)\n")
        w = csv.writer(f)
        w.writerow(INDEX_FIELDS)
        for r in rows:
            w.writerow([repr(r[k]) if isinstance(r[k], float) else r[k]
                        for k in INDEX_FIELDS])
    os.replace(tmp, os.path.join(d, "index.csv"))

    def smax(key):
        return max([len(str(r[key]).encode()) for r in rows] + [1])

    dt = np.dtype([("case", f"S{smax('case')}"),
                   ("quantity", f"S{smax('quantity')}"),
                   ("id", "<i8"), ("component", f"S{smax('component')}"),
                   ("max", "<f8"), ("job", f"S{smax('job')}"),
                   ("event", f"S{smax('event')}"),
                   ("spacecraft", f"S{smax('spacecraft')}"),
                   ("lv", f"S{smax('lv')}"), ("jobs_bounding", "<i8"),
                   ("second", "<f8"), ("second_job", "S8")])
    a = np.zeros(len(rows), dtype=dt)
    for i, r in enumerate(rows):
        a[i] = tuple(r[k].encode() if isinstance(r[k], str) else r[k]
                     for k in INDEX_FIELDS)
    jt = np.dtype([("id", "S8"), ("task", "<i8"),
                   ("lv", f"S{max(len(j.lv) for j in jobs)}"),
                   ("spacecraft",
                    f"S{max(len(j.spacecraft) for j in jobs)}"),
                   ("event", f"S{max(len(j.event) for j in jobs)}")])
    ja = np.array([(j.id.encode(), j.index, j.lv.encode(),
                    j.spacecraft.encode(), j.event.encode())
                   for j in jobs], dtype=jt)
    tmp = os.path.join(d, f"index.h5.part-{os.getpid()}")
    with h5py.File(tmp, "w") as f:
        ds = f.create_dataset("INDEX", data=a)
        ds.attrs["description"] = (
            "per bounded item (case, quantity, id, component) the largest "
            "bound over the campaign's jobs and the job that governs it")
        f.create_dataset("JOBS", data=ja)
        f.attrs["campaign"] = c.name
        f.attrs["jobs"] = len(jobs)
    os.replace(tmp, os.path.join(d, "index.h5"))


def load_manifest(directory):
    """The campaign of an expanded directory (its campaign.json)."""
    path = os.path.join(directory, "campaign.json")
    try:
        with open(path, encoding="utf-8") as f:
            m = json.load(f)
    except OSError as exc:
        raise CampaignError(f"{path}: {exc.strerror} (expand the campaign "
                            "first)") from None
    c = Campaign(m["directory"], name=m["name"], options=m["options"],
                 threads=m["threads"], gmss=m["gmss"], force=m["force"],
                 source=m.get("source"))
    for p in m["lv"]:
        c.add_lv(p["name"], p["inputs"], p["options"])
    for p in m["spacecraft"]:
        c.add_spacecraft(p["name"], p["inputs"], p["options"])
    for p in m["events"]:
        c.add_event(p["name"], p["inputs"], p.get("lv"), p["options"])
    if [j.id for j in c.jobs()] != [j["id"] for j in m["jobs"]]:
        raise CampaignError(f"{path}: the job list does not match the "
                            "description it holds")
    return c


# ----------------------------------------------------------- command line

def main(argv=None):
    """python3 -m gmss.campaign COMMAND ... (see --help)."""
    ap = argparse.ArgumentParser(
        prog="python3 -m gmss.campaign",
        description="gmss campaigns: expand a description into job files, "
        "run them (serially, on Dask, as a Slurm array) and index the "
        "governing bounds (doc/campaign.md)")
    sub = ap.add_subparsers(dest="cmd", required=True)
    p = sub.add_parser("expand", help="write the job files and manifest")
    p.add_argument("campaign")
    p = sub.add_parser("run", help="expand, run every job, write the index")
    p.add_argument("campaign")
    p.add_argument("--dask", type=int, metavar="N", default=0,
                   help="on a Dask LocalCluster of N worker processes")
    p.add_argument("--scheduler", metavar="ADDR",
                   help="on the Dask cluster whose scheduler is ADDR")
    p = sub.add_parser("slurm", help="expand and write the sbatch scripts")
    p.add_argument("campaign")
    p.add_argument("--gmss", help="the gmss command the tasks run")
    p.add_argument("--max-parallel", type=int)
    p.add_argument("--partition")
    p.add_argument("--time")
    p = sub.add_parser("index", help="index an expanded, run campaign")
    p.add_argument("directory")
    a = ap.parse_args(argv)
    try:
        if a.cmd == "index":
            rows = build_index(a.directory)
            print(f"{a.directory}/index.csv, index.h5: {len(rows)} items")
            return 0
        c = load(a.campaign)
        jobs = expand(c)
        if a.cmd == "expand":
            print(f"{c.directory}: {len(jobs)} jobs")
        elif a.cmd == "slurm":
            paths = slurm_script(c, gmss=a.gmss, max_parallel=a.max_parallel,
                                 partition=a.partition, time_limit=a.time)
            print(f"{len(jobs)} jobs; sbatch {paths[0]}, then sbatch "
                  f"{paths[1]} (or sh {paths[2]})")
        else:
            t0 = time.perf_counter()
            if a.scheduler:
                import distributed
                with distributed.Client(a.scheduler) as client:
                    recs = run_dask(c, client=client, check=False)
            elif a.dask:
                recs = run_dask(c, workers=a.dask, check=False)
            else:
                recs = run_serial(c, check=False)
            bad = [r for r in recs if r["status"] != "ok"]
            for r in bad:
                print(f"{r['id']}: {r['error']}", file=sys.stderr)
            warned = sum(1 for r in recs if r.get("warnings"))
            print(f"{len(recs) - len(bad)} of {len(recs)} jobs ok in "
                  f"{time.perf_counter() - t0:.1f} s; {warned} with "
                  "warnings (each job's ID.summary.json: warning_list)")
            if bad:
                return 1
            rows = build_index(c)
            print(f"{c.directory}/index.csv, index.h5: {len(rows)} items")
    except CampaignError as exc:
        print(f"gmss.campaign: {exc}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
