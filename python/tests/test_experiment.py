"""Experiments from Python: run a config, read the database, the statistics."""

import math

import numpy as np
import pytest

import scout
from conftest import run_cli

CONFIG = """
name = "py"
episodes = 2
baseline = "cu"
[[map_sets]]
name = "rect"
generator = "rectangles"
size = 24
count = 4
base_seed = 100
[[planners]]
name = "cu"
planner = "cost-utility"
[[planners]]
name = "paper"
planner = "paper"
delta = 20
"""


@pytest.fixture(scope="module")
def database(tmp_path_factory):
    d = tmp_path_factory.mktemp("exp")
    (d / "py.toml").write_text(CONFIG)
    summary = scout.experiment.run(d / "py.toml", db=d / "py.db", jobs=2)
    return d, summary


def test_run_stores_every_job_and_resumes(database):
    d, summary = database
    assert summary["ran"] == 16 and summary["jobs_total"] == 16 and summary["failed"] == 0
    again = scout.experiment.run(d / "py.toml", db=d / "py.db", jobs=1)
    assert again["ran"] == 0 and again["already_done"] == 16


def test_results_are_the_databases_and_match_run_episode(database):
    d, _ = database
    rec = scout.experiment.results(d / "py.db")
    assert rec.dtype.names[:3] == ("job_key", "map_set", "map_group")
    assert len(rec) == 16 and set(rec["planner"]) == {"cu", "paper"}
    assert rec["steps"].dtype == np.int64 and np.all(rec["success"])
    # Each row is the episode run_episode gives for its map seed, start and episode seed.
    row = rec[rec["planner"] == "cu"][0]
    grid = scout.generate(size=24, seed=int(row["map_seed"]))
    one = scout.run_episode(grid, start=(int(row["start_x"]), int(row["start_y"])),
                            planner="cost-utility", episode_seed=int(row["episode_seed"]))
    assert one.steps == row["steps"]
    curves = scout.experiment.coverage_curves(d / "py.db")
    np.testing.assert_array_equal(curves[row["job_key"]], one.coverage_curve)


def test_statistics_agree_with_numpy_and_the_report(database, scout_exe):
    d, _ = database
    rec = scout.experiment.results(d / "py.db")
    cu = scout.experiment.per_map_means(rec, "cu")
    paper = scout.experiment.per_map_means(rec, "paper")
    assert len(cu) == 4
    values = np.array(list(cu.values()))
    mu, sigma = scout.experiment.paper_moments(values)
    assert mu == pytest.approx(values.mean()) and sigma == pytest.approx(values.var())
    mi = scout.experiment.mean_interval(values)
    assert mi["sd"] == pytest.approx(values.std(ddof=1))
    assert mi["lo"] < mi["mean"] < mi["hi"]
    s = scout.experiment.improvement(rec, baseline="cu", variant="paper")
    b = np.array([cu[k] for k in sorted(cu)])
    v = np.array([paper[k] for k in sorted(cu)])
    assert s["S"] == pytest.approx((b.mean() - v.mean()) / b.mean() * 100)
    assert s["lo"] <= s["S"] <= s["hi"]
    # The same mu, S and interval are in the CLI's report (to its printed precision).
    report = scout.experiment.report(d / "py.db")
    assert f"| {s['S']:.2f} | [{s['lo']:.2f}, {s['hi']:.2f}] |" in report
    assert f"| {mu:.1f} |" in report
    assert math.isnan(scout.experiment.mean_interval([3.0])["lo"])
    with pytest.raises(ValueError, match="equal length"):
        scout.experiment.paired_improvement([1, 2], [1])


def test_bad_configs_and_databases_name_the_file(tmp_path):
    bad = tmp_path / "bad.toml"
    bad.write_text('name = "x"\nepisodes = "many"\n')
    with pytest.raises(ValueError) as e:
        scout.experiment.run(bad, db=tmp_path / "x.db")
    assert str(bad) in str(e.value)
    with pytest.raises(ValueError, match="nothing.db"):
        scout.experiment.results(tmp_path / "nothing.db")


def test_pandas_frame_when_pandas_is_importable(database):
    pd = pytest.importorskip("pandas")
    d, _ = database
    df = scout.experiment.results(d / "py.db", frame=True)
    assert isinstance(df, pd.DataFrame) and len(df) == 16
