"""scout.run_episode: the same episode as `scout run`, the record's fields, the
output files, and bad parameters refused with the CLI's own message."""

import json

import numpy as np
import pytest

import scout
from conftest import cli_summary, run_cli, trajectory_csv

CASES = [
    # (scout run arguments, run_episode keywords)
    (["--size", 40, "--seed", 3], dict(seed=3)),
    (["--size", 40, "--seed", 4, "--planner", "cost-utility", "--replan", "receding"],
     dict(seed=4, planner="cost-utility", replan="receding")),
    (["--size", 36, "--seed", 5, "--planner", "nearest", "--connectivity", 8, "--sensor", "circle",
      "-r", 4], dict(seed=5, planner="nearest", connectivity=8, sensor="circle", radius=4)),
    (["--size", 40, "--seed", 6, "--no-model", "--alpha", 2, "--beta", 10, "--delta", 5, "-N", 9,
      "-k", 4, "--filter-mask", "temp", "--episode-seed", 77, "--occlusion"],
     dict(seed=6, no_model=True, alpha=2, beta=10, delta=5, N=9, k=4, filter_mask="temp",
          episode_seed=77, occlusion=True)),
    (["--size", 40, "--seed", 8, "--max-steps", 50], dict(seed=8, max_steps=50)),
    (["--size", 40, "--seed", 9, "--start", "3,4", "--planner", "max-gain"],
     dict(seed=9, start=(3, 4), planner="max-gain")),
    (["--size", 24, "--seed", 3, "--planner", "bound", "--horizon", 20],
     dict(seed=3, planner="bound", horizon=20)),
    (["--size", 40, "--seed", 11, "--no-model", "--delta", 20, "--filter-reading",
      "temp.any.larger.explored.ge"],
     dict(seed=11, no_model=True, delta=20, filter_reading="temp.any.larger.explored.ge")),
    (["--size", 40, "--seed", 12, "--no-model", "--delta", 5, "--filter-combine", "count",
      "--filter-counts", "free", "--filter-compare", "gt"],
     dict(seed=12, no_model=True, delta=5, filter_combine="count", filter_counts="free",
          filter_compare="gt")),
    (["--size", 40, "--seed", 13, "--planner", "cost-utility", "--sensor", "laser", "--range", 8,
      "--fov", 180, "--beams", 90, "--range-noise", 1.5, "--noise-seed", 4],
     dict(seed=13, planner="cost-utility", sensor="laser", range=8, fov=180, beams=90,
          range_noise=1.5, noise_seed=4)),
]


@pytest.mark.parametrize("cli_args, kwargs", CASES)
def test_run_episode_equals_scout_run(cli_args, kwargs, tmp_path, scout_exe):
    summary = cli_summary(scout_exe, tmp_path / "cli", *cli_args)
    size = int(cli_args[cli_args.index("--size") + 1])
    if kwargs.get("planner") == "bound":
        assert summary["planner"]["lookahead"]["horizon"] == 20
    grid = scout.generate("rectangles", size=size, seed=kwargs["seed"])
    if "start" in kwargs and kwargs["start"] == (3, 4):
        grid[4, 3] = scout.FREE
        scout.write_map(tmp_path / "m.map", grid)
        summary = cli_summary(scout_exe, tmp_path / "cli2", *cli_args, "--map", tmp_path / "m.map")
    rec = scout.run_episode(grid, **kwargs)
    expected = summary["result"]
    for key in ("success", "failure", "steps", "decisions", "replans", "fallbacks",
                "exhaustive_decisions", "expansions", "reachable_cells", "coverable_cells",
                "steps_to_90", "steps_to_95", "steps_to_99", "steps_to_100"):
        assert getattr(rec, key) == expected[key], key
    assert rec.coverage == pytest.approx(expected["coverage"])
    np.testing.assert_array_equal(rec.coverage_curve, expected["coverage_curve"])
    cli_traj = trajectory_csv(tmp_path / ("cli2" if "start" in kwargs else "cli") / "trajectory.csv")
    assert [tuple(c) for c in rec.trajectory.tolist()] == cli_traj
    # The parameters are summary.json's too (the map source aside).
    params = rec.parameters
    for key in ("start", "start_rule", "episode_seed", "planner", "sensor", "connectivity",
                "replan", "max_steps"):
        assert params[key] == summary[key], key


def test_the_paper_planner_uses_the_shipped_model_like_the_cli(tmp_path, scout_exe, source_dir):
    summary = cli_summary(scout_exe, tmp_path / "cli", "--size", 30, "--seed", 2)
    rec = scout.run_episode(scout.generate(size=30, seed=2), seed=2)
    assert rec.parameters["planner"]["gamma"] == 1
    assert rec.parameters["planner"]["h3_model"] == summary["planner"]["h3_model"]
    assert rec.steps == summary["result"]["steps"]
    no_model = scout.run_episode(scout.generate(size=30, seed=2), seed=2, no_model=True)
    assert no_model.parameters["planner"]["gamma"] == 0


def test_record_fields_are_consistent():
    rec = scout.run_episode(scout.generate(size=30, seed=11), seed=11, planner="cost-utility")
    assert rec.success and rec.failure == ""
    assert rec.trajectory.dtype == np.int32 and rec.trajectory.shape == (rec.steps + 1, 2)
    assert rec.coverage_curve.dtype == np.uint32 and rec.coverage_curve.shape == (rec.steps + 1,)
    assert rec.coverage_curve[-1] == rec.coverable_cells
    assert np.all(np.diff(rec.coverage_curve.astype(np.int64)) >= 0)
    steps = np.abs(np.diff(rec.trajectory, axis=0)).sum(axis=1)
    assert np.all(steps == 1)  # 4-connected unit moves
    assert rec.steps_to_100 == rec.steps
    s = rec.summary()
    assert s["result"]["steps"] == rec.steps and s["planner"]["name"] == "cost-utility"
    # Copies: changing one does not change the record.
    t = rec.trajectory
    t[:] = -1
    assert rec.trajectory.min() >= 0


def test_outputs_are_the_clis_files(tmp_path, scout_exe):
    run_cli(scout_exe, "run", "--quiet", "--size", 24, "--seed", 5, "--planner", "nearest",
            "--out", tmp_path / "cli")
    grid = scout.generate(size=24, seed=5)
    scout.run_episode(grid, seed=5, planner="nearest", out=str(tmp_path / "py"))
    cli_files = sorted(p.name for p in (tmp_path / "cli").iterdir())
    py_files = sorted(p.name for p in (tmp_path / "py").iterdir())
    assert py_files == cli_files and "episode.gif" in py_files
    for name in cli_files:
        if name.endswith((".png", ".gif", ".csv")):
            assert (tmp_path / "py" / name).read_bytes() == (tmp_path / "cli" / name).read_bytes(), name
    a = json.loads((tmp_path / "cli" / "summary.json").read_text())
    b = json.loads((tmp_path / "py" / "summary.json").read_text())
    for d in (a, b):
        d.pop("map")
        for key in ("wall_time_s", "decision_time_s", "mean_decision_us"):
            d["result"].pop(key)
    assert a == b
    # record.write does the same afterwards, with its own picture options.
    rec = scout.run_episode(grid, seed=5, planner="nearest")
    written = rec.write(tmp_path / "later", snapshots="end", gif=False)
    assert sorted(p.rsplit("/", 1)[-1] for p in map(str, written)) == sorted(
        ["trajectory.csv", f"snapshot_end_step{rec.steps}.png", "summary.json", "replay.html"])
    assert rec.write(tmp_path / "no-replay", snapshots="", gif=False, replay=False) and not (
        tmp_path / "no-replay" / "replay.html").exists()


def varints(text):
    """A replay's integer list: LEB128 varints in base64."""
    import base64
    out, value, shift = [], 0, 0
    for byte in base64.b64decode(text):
        value |= (byte & 127) << shift
        shift += 7
        if not byte & 128:
            out.append(value)
            value, shift = 0, 0
    return out


def replay_data(path):
    """The JSON that replay.html embeds (include/scout/viewer/replay_document.hpp)."""
    html = path.read_text()
    start = html.index('<script type="application/json" id="scout-replay">')
    start = html.index(">", start) + 1
    return json.loads(html[start:html.index("</script>", start)])


def test_write_replay_html(tmp_path, scout_exe):
    """rec.write writes replay.html with every decision, as `scout run --out` does."""
    grid = scout.generate(size=30, seed=4)
    rec = scout.run_episode(grid, seed=4, planner="cost-utility")
    rec.write(tmp_path / "py", snapshots="", gif=False)
    run_cli(scout_exe, "run", "--quiet", "--size", 30, "--seed", 4, "--planner", "cost-utility",
            "--out", tmp_path / "cli", "--snapshots", "", "--no-gif")
    py = replay_data(tmp_path / "py" / "replay.html")
    cli = replay_data(tmp_path / "cli" / "replay.html")
    assert py["format"] == "scout-replay" and py["width"] == 30 and py["height"] == 30
    episode = py["episodes"][0]
    assert episode["name"] == "cost-utility"
    decisions = episode["decisions"]  # column by column (docs/viewer.md)
    assert decisions["count"] == rec.decisions
    assert len(episode["moves"]) == rec.steps  # one move per step (unit steps)
    chosen = varints(decisions["chosen"])  # the chosen candidate + 1
    counts = varints(decisions["candidate_counts"])
    assert len(chosen) == rec.decisions and all(1 <= c <= n for c, n in zip(chosen, counts))
    assert len(decisions["score"].split(",")) == sum(counts)
    # The same episode from Python and from the CLI: the same replay, but for the
    # map's description (a numpy array here, a generator there).
    for data in (py, cli):
        data["episodes"][0]["summary"].pop("map")
    assert py == cli
    # Written again: the same bytes.
    rec.write(tmp_path / "again", snapshots="", gif=False)
    assert (tmp_path / "again" / "replay.html").read_bytes() == (tmp_path / "py" / "replay.html").read_bytes()


BAD = [
    # (scout run arguments, run_episode keywords)
    (["-N", 5, "-k", 8], dict(N=5, k=8)),
    (["-r", 0], dict(radius=0)),
    (["--beta", -1], dict(beta=-1)),
    (["--planner", "teleport"], dict(planner="teleport")),
    (["--sensor", "circle", "-r", 1, "--connectivity", 8], dict(sensor="circle", radius=1, connectivity=8)),
    (["--snapshots", "c150"], dict(snapshots="c150")),
    (["--gamma", 1, "--no-model"], dict(gamma=1, no_model=True)),
    (["--filter-mask", "past"], dict(filter_mask="past")),
    (["--filter-reading", "temp.any"], dict(filter_reading="temp.any")),
    (["--replan", "sometimes"], dict(replan="sometimes")),
    (["--connectivity", 6], dict(connectivity=6)),
    (["--sensor", "laser", "--beams", 0], dict(sensor="laser", beams=0)),
    (["--sensor", "laser", "--range-noise", 20], dict(sensor="laser", range_noise=20)),
    (["--scale", 100], dict(scale=100)),
    (["--max-steps", -3], dict(max_steps=-3)),
    (["--start", "0,0", "--map", "WALLS"], dict(start=(0, 0))),
]


@pytest.mark.parametrize("cli_args, kwargs", BAD)
def test_bad_parameters_raise_value_error_with_the_cli_message(cli_args, kwargs, tmp_path, scout_exe):
    grid = scout.generate(size=20, seed=1)
    if "WALLS" in cli_args:
        grid = np.full((3, 3), scout.FREE, np.uint8)
        grid[0, 0] = scout.OCCUPIED
        scout.write_map(tmp_path / "walls.map", grid)
        cli_args = [str(tmp_path / "walls.map") if a == "WALLS" else a for a in cli_args]
    else:
        cli_args = ["--size", 20] + cli_args
    r = run_cli(scout_exe, "run", "--quiet", *cli_args, check=False)
    assert r.returncode != 0
    with pytest.raises(ValueError) as e:
        scout.run_episode(grid, **kwargs)
    message = str(e.value)
    assert message.startswith("invalid parameter"), message
    assert message in r.stderr, (message, r.stderr)


def test_unknown_keywords_and_wrong_types_raise_type_error():
    grid = scout.generate(size=20, seed=1)
    with pytest.raises(TypeError, match="unexpected keyword argument 'radios'"):
        scout.run_episode(grid, radios=3)
    with pytest.raises(TypeError, match="radius"):
        scout.run_episode(grid, radius="three")
    with pytest.raises(ValueError, match="start"):
        scout.run_episode(grid, start=(1, 2, 3))
