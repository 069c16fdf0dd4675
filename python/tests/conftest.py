"""Shared fixtures: the scout executable (for comparisons with the CLI) and the
source tree. CTest sets SCOUT_EXECUTABLE and SCOUT_SOURCE_DIR; run by hand,
they default to the build tree next to this file."""

import json
import os
import pathlib
import subprocess

import pytest

SOURCE_DIR = pathlib.Path(os.environ.get("SCOUT_SOURCE_DIR", pathlib.Path(__file__).parents[2]))


@pytest.fixture(scope="session")
def scout_exe():
    exe = os.environ.get("SCOUT_EXECUTABLE", str(SOURCE_DIR / "build" / "scout"))
    if not os.path.exists(exe):
        pytest.fail(f"scout executable not found at {exe} (set SCOUT_EXECUTABLE)")
    return exe


@pytest.fixture(scope="session")
def source_dir():
    return SOURCE_DIR


def run_cli(exe, *args, check=True):
    r = subprocess.run([exe, *map(str, args)], capture_output=True, text=True, timeout=600)
    if check and r.returncode not in (0, 1):
        raise AssertionError(f"scout {' '.join(map(str, args))} failed:\n{r.stdout}\n{r.stderr}")
    return r


def cli_summary(exe, out_dir, *args):
    run_cli(exe, "run", "--quiet", "--no-gif", "--snapshots", "end", "--out", out_dir, *args)
    with open(pathlib.Path(out_dir) / "summary.json") as f:
        return json.load(f)


def trajectory_csv(path):
    rows = pathlib.Path(path).read_text().splitlines()[1:]
    return [tuple(int(v) for v in row.split(",")[1:3]) for row in rows]
