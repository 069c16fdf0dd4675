"""Experiments and label generation on a Dask cluster (dask.distributed).

    from dask.distributed import Client
    client = Client("tcp://scheduler:8786")        # or Client(LocalCluster(...))
    scout.experiment.run("configs/example.toml", db="results.db", client=client)
    scout.dataset.generate("configs/generalize_train.toml", out="data", client=client)

How it runs. The driver (this process) opens the results database, lists the
jobs still to do and sends them to the workers in batches of consecutive jobs
(they mostly share a map). Each worker imports scout, parses the config from
the text the driver sends, and runs its batch in C++ with the GIL released; it
sends the outcomes back as bytes, and the driver alone writes them into the
database, one transaction per job, through the same C++ code as a local run:
job keys, fingerprints and rows are those of ``scout experiment run``. Jobs
already stored are skipped, so a driver killed mid-run resumes on its next
start, and a batch that ran twice (its worker died after finishing it) keeps
the first row of each job.

Workers are checked before the first batch and again by every batch: a worker
that cannot import scout, runs another scout version, reads the config into
another job list (another map file on its machine) or whose planners behave
differently (another build; ``allow_other_build`` accepts that, as locally) is
refused with WorkerRefused naming the worker and both sides.

Map files and models named by the config must be at the same path on every
worker (a shared file system); the config itself travels as text.
"""

import math
import os
import pathlib
import shutil
import sys
import tempfile
import threading
import time

from . import _scout

__all__ = ["WorkerRefused", "check_workers", "close", "connect", "generate_design",
           "run_experiment"]


class WorkerRefused(_scout.Error):
    """A Dask worker that must not run scout's jobs (see the module comment)."""


_SETUP_HINT = ("dask.distributed is needed for client=/--dask: install Debian's "
               "python3-distributed (scripts/install-deps.sh)")


def _distributed():
    try:
        import distributed
    except ImportError as e:
        raise ImportError(_SETUP_HINT) from e
    return distributed


def connect(address):
    """A dask.distributed Client for ``address``: "tcp://HOST:PORT" (a running
    scheduler) or "local:N" (a LocalCluster of N one-thread worker processes on
    this machine, closed with the client). Raises ValueError for another form."""
    distributed = _distributed()
    if not isinstance(address, str) or not address:
        raise ValueError(f"--dask: {address!r}: expected tcp://HOST:PORT or local:N")
    if address.startswith("local:"):
        text = address[len("local:"):]
        if not text.isdigit() or not 1 <= int(text) <= 256:
            raise ValueError(f"--dask: {address!r}: expected local:N with N in 1 .. 256 "
                             "(worker processes)")
        cluster = distributed.LocalCluster(n_workers=int(text), threads_per_worker=1,
                                           processes=True, dashboard_address=None)
        client = distributed.Client(cluster)
        client._scout_cluster = cluster
        return client
    if "://" not in address:
        raise ValueError(f"--dask: {address!r}: expected tcp://HOST:PORT or local:N")
    return distributed.Client(address)


def close(client):
    """Closes a client from connect() and, for local:N, its cluster."""
    cluster = getattr(client, "_scout_cluster", None)
    client.close()
    if cluster is not None:
        cluster.close()


# ---------------------------------------------------------------------------
# The worker's side. Module-level functions: Dask sends them by reference, so
# the worker runs its own installed scout.

# Per worker thread (a runner keeps its last map and models: one per thread of
# a worker with --nthreads > 1): the driver's job-list fingerprint -> the runner
# made for it; per process, the fingerprints already accepted.
_local = threading.local()
_accepted = set()


def _runners():
    if not hasattr(_local, "runners"):
        _local.runners = {}
    return _local.runners


def _worker_name():
    try:
        from distributed import get_worker
        return get_worker().address
    except (ImportError, ValueError):
        return f"pid {os.getpid()}"


def _job_worker(spec):
    """The worker's runner for the driver's config, made once per process and
    checked against the driver (WorkerRefused when it must not run the jobs)."""
    fingerprint = spec["fingerprint"]
    if fingerprint not in _accepted or fingerprint not in _runners():
        refusal = _refusal(spec, _identity(spec), _worker_name())
        if refusal:
            raise WorkerRefused(refusal)
        _accepted.add(fingerprint)
    return _runners()[fingerprint]


def _identity(spec):
    """What the driver compares: the version and, for an experiment, the job
    list's fingerprint and the planners' behaviour."""
    out = {"version": _scout.__version__, "package": os.path.dirname(__file__),
           "python": sys.executable}
    if "config_text" in spec:
        worker = _runners().get(spec["fingerprint"])
        if worker is None:
            worker = _scout._JobWorker(spec["config_text"], spec["source_name"],
                                       spec["base_dir"])
            _runners()[spec["fingerprint"]] = worker
        out.update(fingerprint=worker.fingerprint, behaviour=dict(worker.behaviour))
    return out


def _run_batch(spec, keys):
    """Runs a batch of jobs; returns (outcomes as bytes, seconds busy, jobs)."""
    t0 = time.perf_counter()
    worker = _job_worker(spec)
    out = worker.run(keys)
    return out, time.perf_counter() - t0, len(keys)


def _refusal(spec, identity, name):
    """Why the worker `name` with `identity` must not run the driver's jobs, or ""."""
    if "error" in identity:
        return (f"Dask worker {name} cannot run scout jobs: {identity['error']} (the driver "
                f"runs scout {spec['version']} from {spec['package']}); install scout "
                f"{spec['version']} on it")
    if identity.get("version") != spec["version"]:
        return (f"Dask worker {name} runs scout {identity.get('version')} (from "
                f"{identity.get('package')}), the driver scout {spec['version']} (from "
                f"{spec['package']}): results of other versions cannot be mixed; run the same "
                "scout on every worker")
    if "fingerprint" not in spec:
        return ""
    if identity.get("fingerprint") != spec["fingerprint"]:
        return (f"Dask worker {name} reads config {spec['source_name']} into another job list "
                f"(fingerprint {identity.get('fingerprint')}, the driver's "
                f"{spec['fingerprint']}): a map file or model differs on its machine; "
                "give every worker the same files")
    if not spec["allow_other_build"]:
        theirs = identity.get("behaviour", {})
        for label, ours in spec["behaviour"].items():
            if theirs.get(label) != ours:
                return (f"Dask worker {name} runs another build of scout {spec['version']}: "
                        f"planner {label} gives probe episode {theirs.get(label)} there and "
                        f"{ours} on the driver, so its results would differ; run the same "
                        "build everywhere, or allow_other_build=True (--allow-other-build) "
                        "to mix them anyway")
    return ""


# Sent by value (cloudpickle pickles a function of no importable module by
# value), so that it runs on a worker whose scout is missing or another one.
_PROBE_SOURCE = '''
def probe(spec):
    import os, sys
    try:
        import scout.distributed as d
    except Exception as e:
        return {"error": "it cannot import scout (%s: %s; python %s)"
                         % (type(e).__name__, e, sys.executable)}
    try:
        return d._identity(spec)
    except Exception as e:
        version = getattr(__import__("scout"), "__version__", "unknown")
        return {"version": version, "package": os.path.dirname(d.__file__),
                "fingerprint": "(%s: %s)" % (type(e).__name__, e)}
'''


def _probe_function():
    namespace = {}
    exec(compile(_PROBE_SOURCE, "<scout worker probe>", "exec"), namespace)
    return namespace["probe"]


def check_workers(client, spec):
    """Probes every worker of the cluster; raises WorkerRefused naming each one
    that must not run the jobs. Returns the number of worker threads."""
    identities = client.run(_probe_function(), spec)
    refusals = [r for r in (_refusal(spec, identity, name)
                            for name, identity in sorted(identities.items())) if r]
    if refusals:
        raise WorkerRefused("; ".join(refusals))
    threads = sum(w.get("nthreads", 1) for w in client.scheduler_info()["workers"].values())
    if threads == 0:
        raise _scout.Error("the Dask cluster has no workers")
    return threads


# ---------------------------------------------------------------------------
# Progress: tqdm where importable, else one line (redrawn on a terminal, every
# 10 % or 30 s in a log).

class _Progress:
    def __init__(self, total, label, enabled):
        self.total, self.label, self.enabled = total, label, enabled and total > 0
        self.done = 0
        self.t0 = self.last = time.monotonic()
        self.last_line = 0
        self.bar = None
        if not self.enabled:
            return
        try:
            from tqdm import tqdm
            self.bar = tqdm(total=total, desc=label, unit="ep", smoothing=0.1)
        except ImportError:
            self.tty = sys.stderr.isatty()

    def update(self, n):
        if not self.enabled or n == 0:
            return
        self.done += n
        if self.bar is not None:
            self.bar.update(n)
            return
        now = time.monotonic()
        step = max(1, self.total // 10)
        if self.tty:
            if now - self.last < 0.2 and self.done < self.total:
                return
        elif self.done < self.total and self.done - self.last_line < step and now - self.last < 30:
            return
        self.last, self.last_line = now, self.done
        rate = self.done / max(now - self.t0, 1e-9)
        left = (self.total - self.done) / rate if rate > 0 else math.inf
        line = (f"{self.label}: {self.done}/{self.total} episodes, {rate:.1f} episodes/s, "
                f"{_duration(left)} left")
        if self.tty:
            sys.stderr.write("\r" + line + "\033[K")
        else:
            sys.stderr.write(line + "\n")
        sys.stderr.flush()

    def close(self):
        if self.bar is not None:
            self.bar.close()
        elif self.enabled and self.tty:
            sys.stderr.write("\n")


def _duration(seconds):
    if not math.isfinite(seconds):
        return "?"
    s = int(round(seconds))
    if s < 60:
        return f"{s} s"
    h, rest = divmod(s, 3600)
    m, s = divmod(rest, 60)
    return f"{h}:{m:02d}:{s:02d}" if h else f"{m}:{s:02d}"


# ---------------------------------------------------------------------------
# The driver.

class _Batches:
    """Consecutive jobs in shrinking batches (guided self-scheduling): each is
    1/(4 threads) of what is left, so the first batches keep the per-task
    overhead small and the last ones balance the workers' end; and none shorter
    than about TARGET_S of work once the jobs' time is known, nor outside
    min_batch .. max_batch jobs."""

    TARGET_S = 0.1

    def __init__(self, keys, threads, min_batch, max_batch):
        self.keys, self.threads = keys, threads
        self.min_batch, self.max_batch = min_batch, max_batch
        self.at = 0
        self.jobs_timed = 0
        self.busy_s = 0.0

    def timed(self, jobs, seconds):
        self.jobs_timed += jobs
        self.busy_s += seconds

    def next(self):
        left = len(self.keys) - self.at
        if left <= 0:
            return None
        floor = self.min_batch
        if self.jobs_timed > 0 and self.busy_s > 0:
            floor = max(floor, math.ceil(self.TARGET_S * self.jobs_timed / self.busy_s))
        size = min(self.max_batch, max(floor, math.ceil(left / (4 * self.threads))))
        batch = self.keys[self.at:self.at + size]
        self.at += len(batch)
        return batch


def run_experiment(config_path, db, client, *, extend=False, allow_other_build=False,
                   dry_run=False, progress=False, min_batch=1, max_batch=1000, stats=None):
    """Runs the config's unfinished jobs on the Dask cluster of ``client`` into
    ``db`` (see the module comment); returns the run's summary as
    scout.experiment.run does, wall_s from the first batch sent to the last row
    stored. min_batch, max_batch: jobs per task, 1 .. 100000 (between them,
    batches shrink towards the end, none under about 0.1 s). ``stats``: a dict
    filled with the tasks' count and busy seconds (for overhead figures)."""
    _distributed()
    for name, value in (("min_batch", min_batch), ("max_batch", max_batch)):
        if not isinstance(value, int) or not 1 <= value <= 100000:
            raise ValueError(f"{name}: {value!r}: expected an integer in 1 .. 100000")
    if min_batch > max_batch:
        raise ValueError(f"min_batch, max_batch: {min_batch} > {max_batch}: expected "
                         "min_batch <= max_batch")
    from distributed import as_completed

    config_path = pathlib.Path(os.fspath(config_path)).absolute()
    session = _scout._RunSession(config_path, os.fspath(db), 1, extend, allow_other_build,
                                 dry_run)
    todo = session.todo()
    if dry_run or not todo:
        return session.summary()
    spec = {"config_text": session.config_text, "source_name": str(config_path),
            "base_dir": str(config_path.parent), "fingerprint": session.fingerprint,
            "version": _scout.__version__, "package": os.path.dirname(__file__),
            "behaviour": dict(session.behaviour), "allow_other_build": allow_other_build}
    threads = check_workers(client, spec)

    batches = _Batches(todo, threads, min_batch, max_batch)
    bar = _Progress(len(todo), "scout experiment", progress)
    t0 = time.monotonic()
    tasks = busy = 0
    pending = as_completed()

    def submit():
        keys = batches.next()
        if keys is None:
            return False
        # pure=False: a batch is never taken for another one's cached result.
        pending.add(client.submit(_run_batch, spec, keys, pure=False))
        return True

    try:
        # Two batches per worker thread in flight: the next is there when one ends.
        for _ in range(2 * threads):
            if not submit():
                break
        for future in pending:
            try:
                outcomes, seconds, jobs = future.result()
            except WorkerRefused:
                raise
            except Exception as e:
                _explain_failure(client, spec, e)
                raise
            session.store(outcomes)
            tasks += 1
            busy += seconds
            batches.timed(jobs, seconds)
            bar.update(jobs)
            submit()
    finally:
        bar.close()
        session.set_wall(time.monotonic() - t0)
        for future in list(pending.futures):
            future.cancel()
    if stats is not None:
        stats.update(tasks=tasks, busy_s=busy, threads=threads)
    return session.summary()


def _explain_failure(client, spec, error):
    """A task failed: when a worker is the reason (scout missing or another one
    there), raise WorkerRefused naming it instead of the bare error."""
    try:
        identities = client.run(_probe_function(), spec)
    except Exception:
        return
    refusals = [r for r in (_refusal(spec, identity, name)
                            for name, identity in sorted(identities.items())) if r]
    if refusals:
        raise WorkerRefused("; ".join(refusals)) from error


# ---------------------------------------------------------------------------
# Label generation: the maps of a dataset design as tasks.

def _design_spec(design_path, quick):
    design_path = pathlib.Path(os.fspath(design_path)).absolute()
    return {"text": _scout._read_text(design_path), "source_name": str(design_path),
            "base_dir": str(design_path.parent), "quick": bool(quick),
            "version": _scout.__version__, "package": os.path.dirname(__file__)}


def _design_maps(spec, row, js):
    """Generates maps js of a row on a worker; returns (row, {j: {file name: bytes}})."""
    if _scout.__version__ != spec["version"]:
        raise WorkerRefused(
            f"Dask worker {_worker_name()} runs scout {_scout.__version__} (from "
            f"{os.path.dirname(__file__)}), the driver scout {spec['version']} (from "
            f"{spec['package']}): datasets of other versions cannot be mixed")
    out = {}
    with tempfile.TemporaryDirectory(prefix="scout-dataset-") as tmp:
        for j in js:
            shards = pathlib.Path(tmp) / str(j)
            _scout._design_map(spec["text"], spec["source_name"], spec["base_dir"],
                               spec["quick"], row, j, shards)
            out[j] = {p.name: p.read_bytes() for p in shards.iterdir()}
    return row, out


def _write_map(shards, files):
    """Writes one map's files into the dataset's shards folder, each atomically
    and its .json last (a map counts as done only with every array)."""
    shards.mkdir(parents=True, exist_ok=True)
    for name in sorted(files, key=lambda n: n.endswith(".json")):
        partial = shards / (name + ".partial")
        partial.write_bytes(files[name])
        os.replace(partial, shards / name)


def generate_design(design_path, out, client, *, quick=False, progress=False, maps_per_task=1):
    """Generates every row of a dataset design (``scout dataset --design``) into
    ``out``, its maps as Dask tasks, then finishes each row here: the folders
    are those a local ``scout dataset --design DESIGN --out OUT`` writes (the
    timings in the cards aside). Resumes as locally: maps already in a row's
    shards/ are not generated again. Returns the total number of samples.
    The driver does not apply the CLI's check of evaluation seeds: use
    ``scout dataset --design DESIGN --out OUT --quick`` once to check a design."""
    _distributed()
    if not isinstance(maps_per_task, int) or not 1 <= maps_per_task <= 100000:
        raise ValueError(f"maps_per_task: {maps_per_task!r}: expected an integer in 1 .. 100000")
    from distributed import as_completed

    spec = _design_spec(design_path, quick)
    check_workers(client, spec)
    out = pathlib.Path(os.fspath(out))
    rows = _scout._design_rows(spec["text"], spec["source_name"], spec["base_dir"], quick)
    work = []
    for r, name in enumerate(rows):
        js = _scout._design_pending(spec["text"], spec["source_name"], spec["base_dir"], quick,
                                    r, out / name)
        for at in range(0, len(js), maps_per_task):
            work.append((r, js[at:at + maps_per_task]))
    total = sum(len(js) for _, js in work)
    bar = _Progress(total, "scout dataset", progress)
    futures = [client.submit(_design_maps, spec, r, js, pure=False) for r, js in work]
    try:
        for future in as_completed(futures):
            r, maps = future.result()
            for files in maps.values():
                _write_map(out / rows[r] / "shards", files)
            bar.update(len(maps))
    finally:
        bar.close()
        for future in futures:
            future.cancel()
    return _scout._design_finish(spec["text"], spec["source_name"], spec["base_dir"], quick,
                                 out)
