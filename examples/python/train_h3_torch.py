#!/usr/bin/python3
"""Train the paper planner's H3 in PyTorch from a `scout dataset`, export it as
TorchScript, and run both the Python module and the exported file inside the
C++ planner through scout.run_episode.

    PYTHONPATH=build/python /usr/bin/python3 examples/python/train_h3_torch.py \
        --scout build/scout [--data DIR] [--maps 24] [--epochs 6] [--out h3_torch.pt]

Without --data it first records a small dataset (d = 40, T = 1) with
`scout dataset`. The network is scout's default layout (scout-cnn-v2, the
layout of the shipped models/h3_d40_T1.pt): a fixed 5 x 5 average pool to
[2, 10, 10], conv 3x3 stride 2 pad 1 + ReLU to [8, 5, 5], linear 200 -> 32 +
ReLU, linear 32 -> 1, trained with Adam on the MSE of labels normalised by
their mean and std; the output is de-normalised inside forward(), so it is in
label units, as scout expects. Each phase prints how long it took.
"""

import argparse
import json
import pathlib
import shutil
import subprocess
import sys
import tempfile
import time

import numpy as np
import torch

import scout


class PooledH3(torch.nn.Module):
    """[n, 2, 50, 50] float (0/1) -> [n] H3 in label units."""

    def __init__(self, channels=8, hidden=32, label_mean=0.0, label_std=1.0):
        super().__init__()
        self.pool = torch.nn.AvgPool2d(5)
        self.conv = torch.nn.Conv2d(2, channels, 3, stride=2, padding=1)
        self.fc1 = torch.nn.Linear(channels * 5 * 5, hidden)
        self.fc2 = torch.nn.Linear(hidden, 1)
        self.register_buffer("label_mean", torch.tensor([label_mean]))
        self.register_buffer("label_std", torch.tensor([label_std]))

    def raw(self, x):
        x = torch.relu(self.conv(self.pool(x)))
        x = torch.relu(self.fc1(x.flatten(1)))
        return self.fc2(x).squeeze(1)

    def forward(self, x):
        return self.raw(x) * self.label_std + self.label_mean


def load_dataset(folder):
    folder = pathlib.Path(folder)
    packed = np.load(folder / "states.npy")
    states = np.unpackbits(packed, axis=1).reshape(-1, 2, 50, 50).astype(np.float32)
    labels = np.load(folder / "labels.npy").astype(np.float32)
    map_ids = np.load(folder / "map_ids.npy")
    return states, labels, map_ids


def train(states, labels, map_ids, epochs, seed=1):
    torch.manual_seed(seed)
    rng = np.random.default_rng(seed)
    maps = np.unique(map_ids)
    val_maps = set(rng.choice(maps, size=max(1, len(maps) // 10), replace=False).tolist())
    val = np.isin(map_ids, list(val_maps))
    mean, std = float(labels[~val].mean()), float(labels[~val].std() + 1e-6)
    model = PooledH3(label_mean=mean, label_std=std)
    opt = torch.optim.Adam(model.parameters(), lr=1e-3)
    x_train = torch.from_numpy(states[~val])
    y_train = torch.from_numpy((labels[~val] - mean) / std)
    x_val, y_val = torch.from_numpy(states[val]), torch.from_numpy(labels[val])
    for epoch in range(epochs):
        model.train()
        order = torch.randperm(len(x_train))
        total = 0.0
        for i in range(0, len(order), 256):
            idx = order[i:i + 256]
            loss = torch.nn.functional.mse_loss(model.raw(x_train[idx]), y_train[idx])
            opt.zero_grad()
            loss.backward()
            opt.step()
            total += loss.item() * len(idx)
        model.eval()
        with torch.no_grad():
            val_mse = torch.nn.functional.mse_loss(model(x_val), y_val).item()
        print(f"  epoch {epoch + 1}: train MSE {total / len(order) * std * std:8.2f},"
              f" validation MSE {val_mse:8.2f} (predicting the mean:"
              f" {float(((y_val - mean) ** 2).mean()):8.2f})")
    return model.eval()


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--scout", default="build/scout", help="the scout executable")
    p.add_argument("--data", help="an existing `scout dataset` folder (d = 40)")
    p.add_argument("--maps", type=int, default=24, help="training maps when recording data")
    p.add_argument("--epochs", type=int, default=6)
    p.add_argument("--out", default="h3_torch.pt", help="the TorchScript file to write")
    p.add_argument("--episodes", type=int, default=3, help="evaluation maps (seeds 1 ..)")
    args = p.parse_args()
    torch.set_num_threads(1)

    t0 = time.perf_counter()
    data = args.data
    if data is None:
        data = tempfile.mkdtemp(prefix="scout-h3-data-")
        subprocess.run([args.scout, "dataset", "--d", "40", "--T", "1", "--maps", str(args.maps),
                        "--every", "2", "--quiet", "--out", data], check=True)
    states, labels, map_ids = load_dataset(data)
    if args.data is None:
        shutil.rmtree(data)
    t1 = time.perf_counter()
    print(f"dataset: {len(labels)} states from {len(np.unique(map_ids))} maps ({t1 - t0:.1f} s)")

    model = train(states, labels, map_ids, args.epochs)
    t2 = time.perf_counter()
    print(f"training: {args.epochs} epochs ({t2 - t1:.1f} s)")

    out = pathlib.Path(args.out)
    torch.jit.script(model).save(str(out))
    card = {"format": "torchscript", "d": 40, "T": 1, "objective": "gain",
            "made_by": "examples/python/train_h3_torch.py"}
    (out.parent / (out.stem + ".card.json")).write_text(json.dumps(card, indent=1) + "\n")
    t3 = time.perf_counter()
    print(f"exported TorchScript to {out} ({t3 - t2:.2f} s)")

    print("episodes on 50 x 50 rectangle maps (steps; paper planner 1:12:1:20 with each H3):")
    for seed in range(1, args.episodes + 1):
        grid = scout.generate("rectangles", size=50, seed=seed)
        ta = time.perf_counter()
        a = scout.run_episode(grid, seed=seed, model=model)
        tb = time.perf_counter()
        b = scout.run_episode(grid, seed=seed, model=out)
        tc = time.perf_counter()
        c = scout.run_episode(grid, seed=seed)
        none = scout.run_episode(grid, seed=seed, no_model=True)
        print(f"  seed {seed}: torch module {a.steps} ({tb - ta:.2f} s), TorchScript file"
              f" {b.steps} ({tc - tb:.2f} s), shipped model {c.steps}, no H3 {none.steps}"
              f"{'' if np.array_equal(a.trajectory, b.trajectory) else '  (module and file differ)'}")
    print(f"total {time.perf_counter() - t0:.1f} s")


if __name__ == "__main__":
    sys.exit(main())
