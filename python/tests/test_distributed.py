"""Experiments and dataset designs on a Dask cluster (scout.distributed): a
LocalCluster of 2 worker processes gives the rows of a local run, loses nothing
when a worker is killed mid-run, refuses workers without scout or with another
one, and generates the dataset a local `scout dataset --design` writes."""

import json
import os
import pathlib
import signal
import sqlite3
import subprocess
import sys
import threading
import time

import numpy as np
import pytest

import scout

distributed = pytest.importorskip("distributed", reason="python3-distributed is not installed")

CONFIG = """
name = "dask"
episodes = 2
baseline = "cu"
[[map_sets]]
name = "rect"
generator = "rectangles"
size = 24
count = 6
base_seed = 100
[[planners]]
name = "cu"
planner = "cost-utility"
[[planners]]
name = "near"
planner = "nearest"
"""

# Long enough (a few seconds on 2 workers) to kill a worker in the middle.
KILL_CONFIG = """
name = "dask-kill"
episodes = 4
[[map_sets]]
name = "rect"
generator = "rectangles"
size = 40
count = 12
base_seed = 300
[[planners]]
name = "cu"
planner = "cost-utility"
"""

DESIGN = """
name = "dask design"
planner = "cost-utility"
rollout_base = "nearest"
every = 3
[[rows]]
name = "rect-square"
generator = "rectangles"
size = 24
count = 3
base_seed = 93990001
sensor = "square"
radius = 3
[[rows]]
name = "rect-circle"
generator = "rectangles"
size = 24
count = 2
base_seed = 93990101
sensor = "circle"
radius = 4
connectivity = 8
"""

TIMING_COLUMNS = {"wall_time_s", "decision_time_s", "finished_at"}


@pytest.fixture(scope="module")
def client():
    cluster = distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                                       dashboard_address=None)
    c = distributed.Client(cluster)
    yield c
    c.close()
    cluster.close()


def outcome_rows(db):
    """Every results column except the timings, row by row in job-key order."""
    con = sqlite3.connect(db)
    try:
        names = [r[1] for r in con.execute("PRAGMA table_info(results)")]
        keep = [n for n in names if n not in TIMING_COLUMNS]
        rows = con.execute(f"SELECT {', '.join(keep)} FROM results ORDER BY job_key").fetchall()
        jobs = con.execute("SELECT * FROM jobs ORDER BY job_key").fetchall()
        fingerprint = con.execute("SELECT value FROM meta WHERE key = 'fingerprint'").fetchone()
    finally:
        con.close()
    return rows, jobs, fingerprint


def local_db(tmp_path, text, name):
    (tmp_path / f"{name}.toml").write_text(text)
    db = tmp_path / f"{name}-local.db"
    s = scout.experiment.run(tmp_path / f"{name}.toml", db=db, jobs=2)
    assert s["failed"] == 0
    return db


def test_dask_run_equals_a_local_run_row_for_row_and_resumes(tmp_path, client):
    local = local_db(tmp_path, CONFIG, "dask")
    db = tmp_path / "dask.db"
    s = scout.experiment.run(tmp_path / "dask.toml", db=db, client=client, progress=True)
    assert s["jobs_total"] == 24 and s["ran"] == 24 and s["failed"] == 0
    rows, jobs, fingerprint = outcome_rows(db)
    assert len(rows) == 24
    assert (rows, jobs, fingerprint) == outcome_rows(local)
    # Stored jobs are skipped; a driver killed mid-run leaves a database like this one.
    again = scout.experiment.run(tmp_path / "dask.toml", db=db, client=client)
    assert again["ran"] == 0 and again["already_done"] == 24
    con = sqlite3.connect(db)
    con.execute("DELETE FROM results WHERE job_key IN "
                "(SELECT job_key FROM results ORDER BY job_key DESC LIMIT 7)")
    con.commit()
    con.close()
    resumed = scout.experiment.run(tmp_path / "dask.toml", db=db, client=client, min_batch=2)
    assert resumed["ran"] == 7 and resumed["already_done"] == 17
    assert outcome_rows(db) == outcome_rows(local)


# Every job on a map of its own: two threads sharing a runner would rebuild its
# map under each other's episodes.
THREADS_CONFIG = """
name = "dask-threads"
episodes = 1
[[map_sets]]
name = "rect"
generator = "rectangles"
size = 32
count = 24
base_seed = 500
[[planners]]
name = "cu"
planner = "cost-utility"
"""


def test_a_worker_of_two_threads_gives_the_same_rows(tmp_path):
    # Each thread its own runner (a runner keeps its last map and models). A
    # runner shared by the threads races: this test then fails, though not every time.
    local = local_db(tmp_path, THREADS_CONFIG, "threads")
    cluster = distributed.LocalCluster(n_workers=1, threads_per_worker=2, processes=True,
                                       dashboard_address=None)
    c = distributed.Client(cluster)
    try:
        s = scout.experiment.run(tmp_path / "threads.toml", db=tmp_path / "threads.db",
                                 client=c, max_batch=1)
    finally:
        c.close()
        cluster.close()
    assert s["ran"] == 24
    assert outcome_rows(tmp_path / "threads.db") == outcome_rows(local)


def test_the_command_line_runs_on_a_local_cluster(tmp_path):
    local = local_db(tmp_path, CONFIG, "dask")
    db = tmp_path / "cli.db"
    r = subprocess.run([sys.executable, "-m", "scout.experiment", "run", str(tmp_path / "dask.toml"),
                        "--db", str(db), "--dask", "local:2"], capture_output=True, text=True,
                       timeout=300)
    assert r.returncode == 0, r.stderr
    assert "ran 24 episodes" in r.stderr and "episodes/s" in r.stderr
    assert outcome_rows(db) == outcome_rows(local)
    bad = subprocess.run([sys.executable, "-m", "scout.experiment", "run",
                          str(tmp_path / "dask.toml"), "--db", str(db), "--dask", "local:0"],
                         capture_output=True, text=True, timeout=60)
    assert bad.returncode == 2 and "local:N with N in 1 .. 256" in bad.stderr


def test_a_worker_killed_mid_run_loses_nothing(tmp_path, client):
    local = local_db(tmp_path, KILL_CONFIG, "kill")
    db = tmp_path / "kill.db"
    pids = client.run(os.getpid)
    killed = {}

    def kill_when_rows_appear():
        deadline = time.monotonic() + 60
        while time.monotonic() < deadline:
            if db.exists():
                try:
                    con = sqlite3.connect(db, timeout=1)
                    n = con.execute("SELECT count(*) FROM results").fetchone()[0]
                    con.close()
                except sqlite3.OperationalError:
                    n = 0
                if n >= 3:
                    address, pid = sorted(pids.items())[0]
                    os.kill(pid, signal.SIGKILL)
                    killed.update(address=address, rows=n)
                    return
            time.sleep(0.01)

    watcher = threading.Thread(target=kill_when_rows_appear)
    watcher.start()
    s = scout.experiment.run(tmp_path / "kill.toml", db=db, client=client, max_batch=2)
    watcher.join()
    assert killed, "the worker was not killed"
    assert killed["rows"] < 48, "the worker was killed after the run"
    assert s["failed"] == 0
    rows, _, _ = outcome_rows(db)
    assert len(rows) == 48 and len({r[0] for r in rows}) == 48
    assert outcome_rows(db) == outcome_rows(local)
    client.wait_for_workers(2, timeout=60)  # the nanny restarts it for the tests after


def test_a_driver_killed_mid_run_resumes_on_the_next_start(tmp_path, client):
    local = local_db(tmp_path, KILL_CONFIG, "kill")
    db = tmp_path / "driver.db"
    # The driver with its own LocalCluster, in a process group of its own: the
    # kill takes the driver and its workers at once.
    driver = subprocess.Popen([sys.executable, "-m", "scout.experiment", "run",
                               str(tmp_path / "kill.toml"), "--db", str(db), "--dask", "local:2",
                               "--max-batch", "2", "-q"], start_new_session=True,
                              stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    stored = 0
    try:
        deadline = time.monotonic() + 120
        while time.monotonic() < deadline and driver.poll() is None:
            if db.exists():
                try:
                    con = sqlite3.connect(db, timeout=1)
                    stored = con.execute("SELECT count(*) FROM results").fetchone()[0]
                    con.close()
                except sqlite3.OperationalError:
                    stored = 0
                if stored >= 3:
                    break
            time.sleep(0.01)
    finally:
        os.killpg(driver.pid, signal.SIGKILL)
        driver.wait(timeout=30)
    assert 3 <= stored < 48, f"the driver was not killed mid-run ({stored} rows)"
    s = scout.experiment.run(tmp_path / "kill.toml", db=db, client=client)
    assert s["already_done"] >= stored and s["already_done"] + s["ran"] == 48
    assert outcome_rows(db) == outcome_rows(local)


def start_worker(scheduler, env, name, cwd):
    # In `cwd`: python -m puts the current folder first on sys.path, and CTest's
    # (build/python) holds the real package.
    return subprocess.Popen([sys.executable, "-m", "distributed.cli.dask_worker", scheduler,
                             "--nthreads", "1", "--no-nanny", "--no-dashboard", "--name", name],
                            env=env, cwd=cwd, stdout=subprocess.DEVNULL,
                            stderr=subprocess.DEVNULL)


@pytest.mark.parametrize("kind", ["other-version", "no-scout"])
def test_a_worker_with_another_scout_or_none_is_refused(tmp_path, kind):
    (tmp_path / "dask.toml").write_text(CONFIG)
    env = dict(os.environ)
    if kind == "other-version":
        fake = tmp_path / "fake" / "scout"
        fake.mkdir(parents=True)
        (fake / "__init__.py").write_text('__version__ = "0.0.0-other"\n')
        (fake / "distributed.py").write_text(
            "import os\n"
            "def _identity(spec):\n"
            "    return {'version': '0.0.0-other', 'package': os.path.dirname(__file__)}\n")
        env["PYTHONPATH"] = str(tmp_path / "fake")
    else:
        env.pop("PYTHONPATH", None)
    cluster = distributed.LocalCluster(n_workers=1, threads_per_worker=1, processes=True,
                                       dashboard_address=None)
    c = distributed.Client(cluster)
    worker = start_worker(cluster.scheduler_address, env, f"odd-{kind}", tmp_path)
    try:
        c.wait_for_workers(2, timeout=60)
        odd = [a for a, w in c.scheduler_info()["workers"].items()
               if w.get("name") == f"odd-{kind}"]
        assert len(odd) == 1
        with pytest.raises(scout.distributed.WorkerRefused) as refused:
            scout.experiment.run(tmp_path / "dask.toml", db=tmp_path / "r.db", client=c)
        message = str(refused.value)
        assert odd[0] in message and scout.__version__ in message
        if kind == "other-version":
            assert "runs scout 0.0.0-other" in message
        else:
            assert "cannot import scout" in message
        assert isinstance(refused.value, scout.Error)
        # Nothing ran: the database has its job list and no results.
        con = sqlite3.connect(tmp_path / "r.db")
        assert con.execute("SELECT count(*) FROM results").fetchone()[0] == 0
        con.close()
    finally:
        worker.terminate()
        worker.wait(timeout=30)
        c.close()
        cluster.close()


def test_bad_parameters_name_the_parameter_and_range(tmp_path, client):
    (tmp_path / "dask.toml").write_text(CONFIG)
    with pytest.raises(ValueError, match=r"min_batch: 0: expected an integer in 1 \.\. 100000"):
        scout.experiment.run(tmp_path / "dask.toml", db=tmp_path / "x.db", client=client,
                             min_batch=0)
    with pytest.raises(ValueError, match="min_batch <= max_batch"):
        scout.experiment.run(tmp_path / "dask.toml", db=tmp_path / "x.db", client=client,
                             min_batch=5, max_batch=2)
    with pytest.raises(ValueError, match=r"local:N with N in 1 \.\. 256"):
        scout.distributed.connect("local:0")
    with pytest.raises(ValueError, match="tcp://HOST:PORT or local:N"):
        scout.distributed.connect("somewhere")


def dataset_files(out):
    """{relative path: bytes} of every file, and the cards without their timings."""
    files, cards = {}, {}
    for p in sorted(pathlib.Path(out).rglob("*")):
        if not p.is_file():
            continue
        rel = str(p.relative_to(out))
        if p.name == "card.json":
            card = json.loads(p.read_text())
            card.pop("generation_seconds")
            cards[rel] = card
        else:
            files[rel] = p.read_bytes()
    return files, cards


def test_a_design_on_dask_is_the_local_dataset(tmp_path, client, scout_exe):
    design = tmp_path / "design.toml"
    design.write_text(DESIGN)
    r = subprocess.run([scout_exe, "dataset", "--design", str(design), "--out",
                        str(tmp_path / "local"), "--jobs", "2", "--quiet"],
                       capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stderr
    samples = scout.experiment.generate_dataset(design, tmp_path / "dask", client=client)
    local_files, local_cards = dataset_files(tmp_path / "local")
    dask_files, dask_cards = dataset_files(tmp_path / "dask")
    assert sorted(local_files) == sorted(dask_files)
    assert any(name.endswith("features.npy") for name in local_files)
    for name in local_files:
        assert local_files[name] == dask_files[name], name
    assert local_cards == dask_cards and len(dask_cards) == 2
    labels = np.load(tmp_path / "dask" / "rect-square" / "labels.npy")
    assert samples == sum(c["counts"]["samples"] for c in dask_cards.values()) and len(labels) > 0
    # Finished: a second run generates nothing and changes nothing.
    assert scout.experiment.generate_dataset(design, tmp_path / "dask", client=client) == samples
