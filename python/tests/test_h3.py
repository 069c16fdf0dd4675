"""Python callables (and torch modules) as H3 inside the C++ planner."""

import json

import numpy as np
import pytest

import scout


def grid_and_seed():
    return scout.generate(size=30, seed=4), 4


def test_callable_gets_the_state_batch_and_steers_the_planner():
    grid, seed = grid_and_seed()
    batches = []

    def constant(batch):
        batches.append((batch.shape, batch.dtype, set(np.unique(batch)).issubset({0.0, 1.0})))
        return np.zeros(len(batch))

    base = scout.run_episode(grid, seed=seed, no_model=True)
    rec = scout.run_episode(grid, seed=seed, model=constant)
    assert rec.parameters["planner"]["gamma"] == 1
    assert rec.parameters["planner"]["h3_model"].startswith("python:")
    assert len(batches) == rec.decisions
    assert all(s[1:] == (2, 50, 50) and d == np.float32 and ok for s, d, ok in batches)
    # A constant H3 adds the same to every score: the same episode as no H3.
    np.testing.assert_array_equal(rec.trajectory, base.trajectory)

    def prefer_unexplored(batch):  # a strong H3 that differs between candidates
        return 1000.0 * (1.0 - batch[:, 0].mean(axis=(1, 2)))

    steered = scout.run_episode(grid, seed=seed, model=prefer_unexplored)
    assert not np.array_equal(steered.trajectory, base.trajectory)


def test_callable_errors_propagate_and_bad_outputs_are_refused():
    grid, seed = grid_and_seed()

    def broken(batch):
        raise ZeroDivisionError("model bug")

    with pytest.raises(ZeroDivisionError, match="model bug"):
        scout.run_episode(grid, seed=seed, model=broken)
    with pytest.raises(ValueError, match="expected .* values"):
        scout.run_episode(grid, seed=seed, model=lambda b: np.zeros(len(b) + 1))
    with pytest.raises(ValueError, match="non-finite"):
        scout.run_episode(grid, seed=seed, model=lambda b: np.full(len(b), np.nan))
    with pytest.raises(ValueError, match="callable"):
        scout.run_episode(grid, seed=seed, model=42)
    with pytest.raises(ValueError, match="state size"):
        scout.run_episode(grid, seed=seed, model=lambda b: np.zeros(len(b)), state_size=1)


def test_callable_h3_in_the_environments():
    calls = []

    def h3(batch):
        calls.append(len(batch))
        return batch[:, 1].sum(axis=(1, 2))

    grid, seed = grid_and_seed()
    rec = scout.run_episode(grid, seed=seed, model=h3)
    env = scout.ExplorationEnv(grid, model=h3)
    obs, info = env.reset(seed=seed)
    while True:
        obs, r, term, trunc, info = env.step(info["best"])
        if term or trunc:
            break
    np.testing.assert_array_equal(env.trajectory, rec.trajectory)
    venv = scout.VectorEnv(2, seed=seed, threads=2, grid=grid, model=h3)
    obs, infos = venv.reset()
    assert obs["candidates"][:, :, 4].any()  # the H3 column is filled


torch = pytest.importorskip("torch")


class TinyH3(torch.nn.Module):
    def __init__(self):
        super().__init__()
        torch.manual_seed(0)
        self.pool = torch.nn.AvgPool2d(5)
        self.fc = torch.nn.Linear(2 * 10 * 10, 1)

    def forward(self, x):
        return 100.0 * self.fc(self.pool(x).flatten(1)).squeeze(1)


def test_torch_module_and_its_torchscript_export_give_the_same_episode(tmp_path):
    grid, seed = grid_and_seed()
    module = TinyH3()
    rec_module = scout.run_episode(grid, seed=seed, model=module)
    path = tmp_path / "tiny.pt"
    torch.jit.script(module).save(str(path))
    (tmp_path / "tiny.card.json").write_text(json.dumps({"format": "torchscript", "d": 40}))
    rec_file = scout.run_episode(grid, seed=seed, model=path)
    assert rec_file.parameters["planner"]["h3_model"] == str(path)
    np.testing.assert_array_equal(rec_module.trajectory, rec_file.trajectory)
    base = scout.run_episode(grid, seed=seed, no_model=True)
    assert not np.array_equal(rec_module.trajectory, base.trajectory)
