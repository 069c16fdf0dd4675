#!/usr/bin/python3
"""Validation regret of cost-to-go models on one `scout dataset --label cost-to-go`
folder, so that models trained on differently noisy labels are scored on the same
labels (scripts/label_noise_experiment.sh scores every model on the mean of K
rollout seeds).

The validation maps are those of scripts/train_cost_to_go.py (every
`--val-every`-th map index); the regret of a choice is its label minus the best
label of its decision [steps]. The forward pass is the model file's own (numpy,
float64): (x - input_mean) / input_std, Linear + ReLU ..., Linear, times
output_scale plus output_shift; the lowest prediction is chosen.

Prints one JSON object: the regret of a random choice, of cost-utility 1:15's
choice and of each model's choice, and the number of validation decisions.
"""

import argparse
import json
import os
import sys

import numpy as np


def forward(model, x):
    h = (x - np.asarray(model["input_mean"])) / np.asarray(model["input_std"])
    layers = model["layers"]
    for k, layer in enumerate(layers):
        h = h @ np.asarray(layer["weight"]).T + np.asarray(layer["bias"])
        if k + 1 < len(layers):
            h = np.maximum(h, 0)
    return h[:, 0] * model["output_scale"] + model.get("output_shift", 0.0)


def main():
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--data", required=True, help="cost-to-go dataset folder (its labels score)")
    ap.add_argument("--val-every", type=int, default=5)
    ap.add_argument("models", nargs="+", help="model files (.json), as NAME=PATH or PATH")
    args = ap.parse_args()
    if args.val_every < 1:
        sys.exit("--val-every: expected at least 1")
    x = np.load(os.path.join(args.data, "features.npy")).astype(np.float64)
    y = np.load(os.path.join(args.data, "labels.npy")).astype(np.float64)
    ids = np.load(os.path.join(args.data, "decision_ids.npy")).astype(np.int64)
    maps = np.load(os.path.join(args.data, "map_ids.npy")).astype(np.int64)
    val = (maps % args.val_every) == 0
    x, y, ids = x[val], y[val], ids[val]
    decisions = np.unique(ids)
    groups = [np.flatnonzero(ids == d) for d in decisions]

    def regret(score):
        return float(np.mean([y[g][np.argmin(score[g])] - y[g].min() for g in groups]))

    # cost-utility 1:15 from the features (h1 = 100 f0, h2 = L f1, L = 100 f7), as a cost.
    cu = -(100 * x[:, 0] - 15 * x[:, 1] * 100 * x[:, 7])
    out = {"data": os.path.normpath(args.data), "validation_decisions": len(decisions),
           "regret_random_steps": float(np.mean([y[g].mean() - y[g].min() for g in groups])),
           "regret_cost_utility_steps": regret(cu), "models": {}}
    for spec in args.models:
        name, _, path = spec.rpartition("=")
        with open(path) as f:
            model = json.load(f)
        out["models"][name or path] = regret(forward(model, x))
    print(json.dumps(out))


if __name__ == "__main__":
    main()
