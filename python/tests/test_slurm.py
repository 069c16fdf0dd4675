"""`scout experiment slurm`: the generated job-array scripts, run without Slurm
(each array task as SLURM_ARRAY_TASK_ID=I bash array.sbatch, then the merge
step), give the database of a local run."""

import os
import sqlite3
import subprocess
import time

from conftest import run_cli

CONFIG = """
name = "slurm"
episodes = 2
[[map_sets]]
name = "rect"
generator = "rectangles"
size = 24
count = 5
base_seed = 200
[[planners]]
name = "cu"
planner = "cost-utility"
[[planners]]
name = "near"
planner = "nearest"
"""

TIMING_COLUMNS = {"wall_time_s", "decision_time_s", "finished_at"}


def outcome_rows(db):
    con = sqlite3.connect(db)
    try:
        names = [r[1] for r in con.execute("PRAGMA table_info(results)")]
        keep = ", ".join(n for n in names if n not in TIMING_COLUMNS)
        rows = con.execute(f"SELECT {keep} FROM results ORDER BY job_key").fetchall()
        jobs = con.execute("SELECT * FROM jobs ORDER BY job_key").fetchall()
        meta = con.execute("SELECT value FROM meta WHERE key = 'fingerprint'").fetchone()
    finally:
        con.close()
    return rows, jobs, meta


def test_the_generated_array_and_merge_give_the_local_database(tmp_path, scout_exe):
    config = tmp_path / "slurm.toml"
    config.write_text(CONFIG)
    run_cli(scout_exe, "experiment", "run", config, "--db", tmp_path / "local.db", "--jobs", "2",
            "--quiet")
    out = tmp_path / "scripts"
    r = run_cli(scout_exe, "experiment", "slurm", config, "--db", tmp_path / "merged.db",
                "--array", "3", "--cpus", "1", "--time", "0:10:00", "--out", out)
    assert r.returncode == 0, r.stderr
    array = (out / "array.sbatch").read_text()
    assert "#SBATCH --array=1-3" in array and "#SBATCH --time=0:10:00" in array
    assert "--shard \"${I}/3\"" in array
    assert "--dependency=afterok" in (out / "submit.sh").read_text()
    for i in (1, 2, 3):
        env = dict(os.environ, SLURM_ARRAY_TASK_ID=str(i))
        t = subprocess.run(["bash", str(out / "array.sbatch")], env=env, capture_output=True,
                           text=True, timeout=300)
        assert t.returncode == 0, t.stderr
    shards = sorted((tmp_path / "merged-shards").glob("shard-*-of-3.db"))
    assert len(shards) == 3
    # Every shard ran a part: the shards are disjoint and together the job list.
    counts = [len(outcome_rows(s)[0]) for s in shards]
    assert all(c > 0 for c in counts) and sum(counts) == 20
    m = subprocess.run(["bash", str(out / "merge.sbatch")], capture_output=True, text=True,
                       timeout=300)
    assert m.returncode == 0, m.stderr
    rows, jobs, meta = outcome_rows(tmp_path / "merged.db")
    assert len(rows) == 20
    assert (rows, jobs, meta) == outcome_rows(tmp_path / "local.db")
    # Without the array's task id the script says how it is meant to run.
    bad = subprocess.run(["bash", str(out / "array.sbatch")], capture_output=True, text=True,
                         env={k: v for k, v in os.environ.items() if k != "SLURM_ARRAY_TASK_ID"})
    assert bad.returncode != 0 and "SLURM_ARRAY_TASK_ID" in bad.stderr


def test_bad_options_name_the_option_and_range(tmp_path, scout_exe):
    config = tmp_path / "slurm.toml"
    config.write_text(CONFIG)
    r = run_cli(scout_exe, "experiment", "slurm", config, "--db", tmp_path / "m.db", "--array",
                "0", check=False)
    assert r.returncode != 0 and "--array" in r.stderr and "[1, 100000]" in r.stderr
    r = run_cli(scout_exe, "experiment", "slurm", config, "--db", tmp_path / "m.db", "--array",
                "2", "--time", "1 hour", check=False)
    assert r.returncode != 0 and "--time" in r.stderr


def slurm_up():
    try:
        r = subprocess.run(["sinfo", "-h", "-o", "%T"], capture_output=True, text=True,
                           timeout=20)
    except (OSError, subprocess.TimeoutExpired):
        return False
    return r.returncode == 0 and "idle" in r.stdout


def test_a_real_slurm_runs_the_array_then_the_merge(tmp_path, scout_exe):
    """On a running Slurm (scripts/slurm_one_node.sh starts a one-node one;
    CTest's python_slurm_one_node does, with SCOUT_REQUIRE_SLURM=1)."""
    if not slurm_up():
        if os.environ.get("SCOUT_REQUIRE_SLURM") == "1":
            raise AssertionError("no Slurm answers sinfo (SLURM_CONF "
                                 f"{os.environ.get('SLURM_CONF')})")
        import pytest

        pytest.skip("no Slurm cluster (scripts/slurm_one_node.sh starts one)")
    config = tmp_path / "slurm.toml"
    config.write_text(CONFIG)
    run_cli(scout_exe, "experiment", "run", config, "--db", tmp_path / "local.db", "--jobs", "2",
            "--quiet")
    out = tmp_path / "scripts"
    run_cli(scout_exe, "experiment", "slurm", config, "--db", tmp_path / "merged.db", "--array",
            "3", "--time", "0:05:00", "--out", out)
    r = subprocess.run(["bash", str(out / "submit.sh")], capture_output=True, text=True,
                       timeout=60)
    assert r.returncode == 0, r.stderr
    words = r.stdout.split()
    array, merge = words[words.index("array") + 2], words[words.index("merge") + 2]
    deadline = time.monotonic() + 180
    while time.monotonic() < deadline:
        q = subprocess.run(["squeue", "-h", "-j", f"{array},{merge}"], capture_output=True,
                           text=True)
        if q.returncode == 0 and not q.stdout.strip():
            break
        time.sleep(0.5)
    else:
        raise AssertionError(f"the Slurm jobs {array} and {merge} did not finish")
    logs = tmp_path / "merged-shards" / "logs"
    assert sorted(p.name for p in logs.iterdir()) == [
        "scout-slurm-1.out", "scout-slurm-2.out", "scout-slurm-3.out", "scout-slurm-merge.out"]
    assert "merged 3 databases" in (logs / "scout-slurm-merge.out").read_text()
    assert outcome_rows(tmp_path / "merged.db") == outcome_rows(tmp_path / "local.db")
