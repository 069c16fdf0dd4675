"""Experiments from Python: run a config into a results database, read the
results, and the report's statistics.

    summary = scout.experiment.run("configs/example.toml", db="results.db", jobs=2)
    summary = scout.experiment.run("configs/example.toml", db="results.db",
                                   client=dask.distributed.Client("tcp://host:8786"))
    scout.experiment.generate_dataset("configs/generalize_train.toml", out="data",
                                      client=client)    # a design's maps as Dask tasks
    rec = scout.experiment.results("results.db")          # numpy structured array
    df = scout.experiment.results("results.db", frame=True)  # pandas, if importable
    means = scout.experiment.per_map_means(rec, "paper")
    mu, sigma = scout.experiment.paper_moments(list(means.values()))
    s = scout.experiment.improvement(rec, baseline="cost-utility", variant="paper")
"""

import os

import numpy as np

from .. import _scout
from .._scout import mean_interval, paired_improvement, paper_moments, wilcoxon

__all__ = [
    "coverage_curves",
    "generate_dataset",
    "improvement",
    "mean_interval",
    "paired_improvement",
    "paper_moments",
    "per_map_means",
    "report",
    "results",
    "run",
    "wilcoxon",
]

_STRING_COLUMNS = ("job_key", "map_set", "map_group", "planner", "failure", "finished_at")


def run(config_path, db, jobs=1, *, extend=False, allow_other_build=False, dry_run=False,
        progress=False, client=None, min_batch=1, max_batch=1000):
    """Runs the experiment config (TOML, as ``scout experiment run``) into the results
    database ``db``, resuming: jobs already stored are skipped. jobs: worker threads.
    Returns the run's summary (counts, and wall_s, episode_s, write_s [s]).
    Releases the GIL; Ctrl-C stops after the running episodes (stored ones stay).

    client: a dask.distributed Client: the jobs run as tasks on its workers, in
    batches of min_batch .. max_batch consecutive jobs, and this process alone
    writes their rows (the same rows as a local run; scout.distributed has the
    details, and raises scout.distributed.WorkerRefused for a worker that must
    not run them). ``jobs`` is then unused. progress: tqdm where importable,
    else a plain line, with episodes/s and the time left."""
    if client is not None:
        from .. import distributed

        return distributed.run_experiment(config_path, db, client, extend=extend,
                                          allow_other_build=allow_other_build,
                                          dry_run=dry_run, progress=progress,
                                          min_batch=min_batch, max_batch=max_batch)
    return _scout._experiment_run(os.fspath(config_path), os.fspath(db), jobs, extend,
                                  allow_other_build, dry_run, progress)


def generate_dataset(design, out, client, *, quick=False, progress=False, maps_per_task=1):
    """Generates a dataset design (``scout dataset --design DESIGN --out OUT``, the
    cost-to-go labels included) with its maps as tasks on the Dask cluster of
    ``client``; the folders are a local run's (see scout.distributed.generate_design).
    Returns the number of samples."""
    from .. import distributed

    return distributed.generate_design(design, out, client, quick=quick, progress=progress,
                                       maps_per_task=maps_per_task)


def _columns(db):
    columns, planners = _scout._read_results(os.fspath(db))
    return columns, planners


def results(db, frame=False):
    """The results table: one record per episode, ordered by job key.

    Returns a numpy structured array (fields: job_key, map_set, map_group, map_index,
    planner, episode, map_seed, episode_seed, width, height [cells], start_x, start_y,
    success, failure, steps [steps], decisions, replans, fallbacks, exhaustive,
    expansions, reachable, coverable [cells], steps_to_90/95/99/100 [steps, -1 never],
    wall_time_s, decision_time_s [s], finished_at), or with frame=True a pandas
    DataFrame with those columns plus coverage_curve (ImportError without pandas).
    Coverage curves: coverage_curves(db)."""
    columns, _ = _columns(db)
    curves = columns.pop("coverage_curve")
    if frame:
        import pandas as pd

        df = pd.DataFrame({k: np.asarray(v) for k, v in columns.items()})
        df["coverage_curve"] = curves
        return df
    n = len(columns["job_key"])
    dtype = []
    for name, values in columns.items():
        if name in _STRING_COLUMNS:
            width = max([len(s) for s in values] + [1])
            dtype.append((name, f"U{width}"))
        else:
            dtype.append((name, np.asarray(values).dtype))
    out = np.empty(n, dtype=dtype)
    for name, values in columns.items():
        out[name] = values
    return out


def coverage_curves(db):
    """{job_key: uint32 array of explored cells of C after each step [cells]}."""
    columns, _ = _columns(db)
    return dict(zip(columns["job_key"], columns["coverage_curve"]))


def per_map_means(records, planner, map_set=None, map_group=None):
    """{(map_set, map_group, map_index): mean steps [steps]} of one planner: the
    per-map values the report's statistics use (maps are the experimental units)."""
    sel = records["planner"] == planner
    if map_set is not None:
        sel &= records["map_set"] == map_set
    if map_group is not None:
        sel &= records["map_group"] == map_group
    r = records[sel]
    out = {}
    for key in sorted(set(zip(r["map_set"], r["map_group"], r["map_index"].tolist()))):
        m = (r["map_set"] == key[0]) & (r["map_group"] == key[1]) & (r["map_index"] == key[2])
        out[key] = float(np.mean(r["steps"][m]))
    return out


def improvement(records, baseline, variant, map_set=None, map_group=None, level=0.95):
    """S [%] of ``variant`` over ``baseline`` with its paired interval, over the maps
    both ran: dict n, S, se, lo, hi (see paired_improvement)."""
    b = per_map_means(records, baseline, map_set, map_group)
    v = per_map_means(records, variant, map_set, map_group)
    keys = sorted(set(b) & set(v))
    return paired_improvement([b[k] for k in keys], [v[k] for k in keys], level)


def report(db, level=0.95):
    """The report of ``scout experiment report`` as Markdown text."""
    return _scout._report_markdown(os.fspath(db), level)
