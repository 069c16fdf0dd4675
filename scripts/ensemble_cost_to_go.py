#!/usr/bin/python3
"""Combines cost-to-go models (scripts/train_cost_to_go.py) trained on the same
data with different seeds into one model file whose prediction is their mean.

The members' layers are stacked block-diagonally: the first layers side by
side (they read the same inputs), each deeper layer in its own block, and the
output layer averaging. So the result is an ordinary scout-ctg network that
scout's forward pass reads unchanged (include/scout/learn/cost_to_go_model.hpp),
and its output equals the mean of the members' outputs up to float rounding.

The members must share the input normalisation and the output scale, which
they do when trained on the same datasets.

  scripts/ensemble_cost_to_go.py --out ens.json a.json b.json c.json
"""

import argparse
import json
import os
import sys


def load(path):
    try:
        with open(path) as f:
            model = json.load(f)
    except (OSError, json.JSONDecodeError) as e:
        sys.exit(f"{path}: {e}")
    if model.get("format") != "scout-ctg":
        sys.exit(f"{path}: format is {model.get('format')!r}, expected 'scout-ctg'")
    return model


def main():
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--out", required=True, help="model file to write (.json)")
    ap.add_argument("members", nargs="+", help="models to average (at least 2)")
    args = ap.parse_args()
    if len(args.members) < 2:
        sys.exit("expected at least 2 member models")
    if not args.out.endswith(".json"):
        sys.exit(f"--out {args.out}: expected a .json file name")
    models = [load(p) for p in args.members]
    first = models[0]
    for path, m in zip(args.members[1:], models[1:]):
        for key in ("features", "input_mean", "input_std", "output_scale", "output_shift"):
            if m.get(key) != first.get(key):
                sys.exit(f"{path}: {key} differs from {args.members[0]}'s "
                         "(the members must be trained on the same data)")
        if len(m["layers"]) != len(first["layers"]):
            sys.exit(f"{path}: {len(m['layers'])} layers, {args.members[0]} has "
                     f"{len(first['layers'])}")
    k = len(models)
    layers = []
    depth = len(first["layers"])
    for l in range(depth):
        blocks = [m["layers"][l] for m in models]
        if l == 0:  # side by side over the same inputs
            weight = [row for b in blocks for row in b["weight"]]
        else:  # block-diagonal over the previous layer's stacked outputs
            widths = [len(b["weight"][0]) for b in blocks]
            weight = []
            offset = 0
            for b, width in zip(blocks, widths):
                for row in b["weight"]:
                    weight.append([0.0] * offset + list(row) +
                                  [0.0] * (sum(widths) - offset - width))
                offset += width
        bias = [v for b in blocks for v in b["bias"]]
        if l == depth - 1:  # one output: the mean of the members' (their rows do not overlap)
            if len(weight) != k:
                sys.exit("the members' last layers must have 1 output each")
            weight = [[sum(column) / k for column in zip(*weight)]]
            bias = [sum(bias) / k]
        layers.append({"weight": weight, "bias": bias})
    out = dict(first)
    out["layers"] = layers
    out["card"] = {"made_by": "scripts/ensemble_cost_to_go.py",
                   "members": [{"file": os.path.basename(p), "card": m.get("card", {})}
                               for p, m in zip(args.members, models)]}
    tmp = args.out + ".tmp"
    with open(tmp, "w") as f:
        json.dump(out, f, separators=(",", ":"))
    os.replace(tmp, args.out)
    print(json.dumps({"members": k, "hidden": [len(l["weight"]) for l in layers[:-1]]}))


if __name__ == "__main__":
    main()
