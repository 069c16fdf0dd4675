"""The learned planner's training scripts end to end on a tiny dataset:
scripts/train_cost_to_go.py trains members, scripts/ensemble_cost_to_go.py
averages them into one network, and scout's planner reads the result."""

import json
import subprocess
import sys

import numpy as np
import pytest

from conftest import run_cli

PYTHON = "/usr/bin/python3"


def forward(model, x):
    """The scout-ctg network in numpy (include/scout/learn/cost_to_go_model.hpp)."""
    h = (x - np.array(model["input_mean"])) / np.array(model["input_std"])
    layers = model["layers"]
    for i, layer in enumerate(layers):
        h = h @ np.array(layer["weight"]).T + np.array(layer["bias"])
        if i < len(layers) - 1:
            h = np.maximum(h, 0)
    return h[:, 0] * model["output_scale"] + model["output_shift"]


@pytest.fixture(scope="module")
def members(scout_exe, source_dir, tmp_path_factory):
    work = tmp_path_factory.mktemp("ctg")
    data = work / "data"
    run_cli(scout_exe, "dataset", "--label", "cost-to-go", "--planner", "cost-utility",
            "--size", 20, "--maps", 6, "--every", 1, "--base-seed", 92000001, "--out", data, "-q")
    paths = []
    for seed in (1, 2):
        out = work / f"member{seed}.json"
        subprocess.run([PYTHON, str(source_dir / "scripts" / "train_cost_to_go.py"),
                        "--data", str(data), "--out", str(out), "--loss", "regression",
                        "--inputs", "decision,6", "--epochs", "2", "--select", "last",
                        "--val-every", "3", "--seed", str(seed)],
                       check=True, capture_output=True, text=True)
        paths.append(out)
    return work, data, paths


def test_ensemble_predicts_the_members_mean(members, source_dir, scout_exe):
    work, data, paths = members
    out = work / "ensemble.json"
    subprocess.run([PYTHON, str(source_dir / "scripts" / "ensemble_cost_to_go.py"),
                    "--out", str(out), *map(str, paths)], check=True, capture_output=True)
    ensemble = json.loads(out.read_text())
    models = [json.loads(p.read_text()) for p in paths]
    assert ensemble["features"] == 402
    assert [len(l["weight"]) for l in ensemble["layers"]] == [128, 64, 1]
    x = np.load(data / "features.npy").astype(np.float64)
    mean = np.mean([forward(m, x) for m in models], axis=0)
    assert np.abs(forward(ensemble, x) - mean).max() < 1e-6 * (1 + np.abs(mean).max())
    assert np.std(mean) > 0  # the members do not predict a constant
    # The members read the decision features and the unknown share only.
    first = np.array(models[0]["layers"][0]["weight"])
    used = np.flatnonzero(np.abs(first).sum(axis=0) > 0)
    assert set(used) <= {6} | set(range(392, 402))
    assert set(range(398, 400)) <= set(used)
    # scout's planner reads it and finishes an episode.
    r = run_cli(scout_exe, "run", "--planner", "learned", "--model", out, "-N", 30, "-k", 24,
                "--size", 30, "--quiet", "--no-gif", "--snapshots", "end", "--out", work / "run")
    assert r.returncode == 0, r.stderr
    summary = json.loads((work / "run" / "summary.json").read_text())
    assert summary["result"]["success"] is True
    assert summary["planner"]["N"] == 30
    assert summary["planner"]["h3_model"].endswith("ensemble.json")


def test_ensemble_refuses_members_of_other_data(members, source_dir):
    work, _, paths = members
    other = json.loads(paths[1].read_text())
    other["input_mean"][3] += 1.0
    odd = work / "odd.json"
    odd.write_text(json.dumps(other))
    r = subprocess.run([PYTHON, str(source_dir / "scripts" / "ensemble_cost_to_go.py"),
                        "--out", str(work / "bad.json"), str(paths[0]), str(odd)],
                       capture_output=True, text=True)
    assert r.returncode != 0
    assert "input_mean" in r.stderr and "odd.json" in r.stderr
    assert not (work / "bad.json").exists()


def test_trainer_names_a_bad_input_group(members, source_dir):
    work, data, _ = members
    r = subprocess.run([PYTHON, str(source_dir / "scripts" / "train_cost_to_go.py"),
                        "--data", str(data), "--out", str(work / "x.json"),
                        "--inputs", "decision,nonsense"], capture_output=True, text=True)
    assert r.returncode != 0
    assert "--inputs" in r.stderr and "pocket" in r.stderr


def test_per_dataset_scale_gives_each_dataset_unit_spread(members, source_dir):
    """A copy of the data with its centred labels times 4 (a power of two, so
    that the scaled targets are equal to the bit): pooled scaling lets it
    dominate the loss; per-dataset scaling trains on exactly the targets of two
    plain copies (the same weights), with the output scale the mean spread."""
    import shutil
    work, data, _ = members
    quadrupled = work / "quadrupled"
    if not quadrupled.exists():
        shutil.copytree(data, quadrupled)
        np.save(quadrupled / "centred.npy", 4 * np.load(data / "centred.npy"))

    def train(second, scale, name):
        out = work / name
        subprocess.run([PYTHON, str(source_dir / "scripts" / "train_cost_to_go.py"),
                        "--data", str(data), str(second), "--out", str(out),
                        "--loss", "regression", "--inputs", "decision,6", "--epochs", "2",
                        "--select", "last", "--val-every", "3", "--seed", "1",
                        "--scale", scale], check=True, capture_output=True, text=True)
        return json.loads(out.read_text())

    copies = train(data, "per-dataset", "copies.json")
    balanced = train(quadrupled, "per-dataset", "balanced.json")
    pooled = train(quadrupled, "pooled", "pooled.json")
    assert balanced["card"]["scale"] == "per-dataset"
    for a, b in zip(copies["layers"], balanced["layers"]):
        assert np.array_equal(np.array(a["weight"]), np.array(b["weight"]))
    # The output scale: the training samples' mean of their dataset's spread
    # (validation: every 3rd map, dataset k's map ids offset by 10^6 k).
    y = np.load(data / "centred.npy")
    maps = np.load(data / "map_ids.npy").astype(np.int64)
    spreads, counts = [], []
    for k, factor in ((0, 1), (1, 4)):
        train_rows = (maps + 1_000_000 * k) % 3 != 0
        spreads.append(float((factor * y)[train_rows].std()))
        counts.append(int(train_rows.sum()))
    expected = np.dot(spreads, counts) / sum(counts)
    assert balanced["output_scale"] == pytest.approx(expected, rel=1e-6)
    assert not np.array_equal(np.array(pooled["layers"][0]["weight"]),
                              np.array(balanced["layers"][0]["weight"]))
