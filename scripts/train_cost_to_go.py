#!/usr/bin/python3
"""Trains the learned planner's cost-to-go model from `scout dataset --label cost-to-go`
folders and writes it as the JSON file that scout's own forward pass reads
(include/scout/learn/cost_to_go_model.hpp).

The network is a small MLP over the 402 CostToGoFeatures (392 for datasets
made before the decision features); its output, times
`output_scale`, is the predicted centred cost-to-go [steps] (label minus the
mean label of the candidate's decision). A planner only ranks the candidates of
one decision, so every loss here looks at decisions:

  regression  mean squared error on the centred labels (scaled to unit std:
              of all datasets together, or of each its own, `--scale`)
  listwise    ListNet: cross-entropy between softmax(-label / tau) and
              softmax(-prediction) over each decision's candidates
  pairwise    RankNet: logistic loss on every ordered pair of a decision whose
              labels differ by more than `--margin` steps

Validation holds out whole maps (every `--val-every`-th map of each dataset)
and reports, besides the loss, the mean regret of the model's choice (its
label minus the decision's best label [steps]) against that of a random
choice and of cost-utility 1:15's choice.

Deterministic: one thread, seeded; the same data and options give the same file.
"""

import argparse
import hashlib
import json
import os
import sys
import time

import numpy as np
import torch

FEATURES = 402  # cost_to_go_features.hpp; datasets of the older layout have 392
OLD_FEATURES = 392


def load(dirs):
    xs, ys, ids, maps, sources, cards = [], [], [], [], [], []
    offset = 0
    for k, d in enumerate(dirs):
        card_path = os.path.join(d, "card.json")
        if not os.path.exists(card_path):
            sys.exit(f"{card_path}: no dataset card (an unfinished or missing dataset)")
        with open(card_path, "rb") as f:
            raw = f.read()
        card = json.loads(raw)
        if card.get("format") != "scout-ctg-dataset":
            sys.exit(f"{card_path}: format is {card.get('format')!r}, expected 'scout-ctg-dataset'")
        x = np.load(os.path.join(d, "features.npy"))
        if x.ndim != 2 or x.shape[1] not in (FEATURES, OLD_FEATURES):
            sys.exit(f"{d}/features.npy: shape {x.shape}, expected [n, {FEATURES}] "
                     f"(or [n, {OLD_FEATURES}], the older layout)")
        if xs and x.shape[1] != xs[0].shape[1]:
            sys.exit(f"{d}/features.npy: {x.shape[1]} features, but {dirs[0]} has "
                     f"{xs[0].shape[1]}: the datasets must share one layout")
        y = np.load(os.path.join(d, "centred.npy"))
        i = np.load(os.path.join(d, "decision_ids.npy")).astype(np.int64)
        m = np.load(os.path.join(d, "map_ids.npy")).astype(np.int64)
        if not (len(y) == len(i) == len(m) == len(x)):
            sys.exit(f"{d}: arrays of different lengths")
        xs.append(x)
        ys.append(y)
        ids.append(i + offset)
        maps.append(m + 1_000_000 * k)
        sources.append(np.full(len(y), k, dtype=np.int64))
        offset += int(i.max()) + 1 if len(i) else 0
        cards.append({"folder": os.path.basename(os.path.normpath(d)),
                      "card_fnv": hashlib.sha1(raw).hexdigest()[:16],
                      "samples": int(len(y))})
    return (np.concatenate(xs), np.concatenate(ys), np.concatenate(ids), np.concatenate(maps),
            np.concatenate(sources), cards)


def group(ids):
    """Padded [D, N] index matrix of the decisions and its mask."""
    order = np.argsort(ids, kind="stable")
    sorted_ids = ids[order]
    starts = np.flatnonzero(np.r_[True, sorted_ids[1:] != sorted_ids[:-1]])
    ends = np.r_[starts[1:], len(ids)]
    width = int((ends - starts).max())
    index = np.zeros((len(starts), width), dtype=np.int64)
    mask = np.zeros((len(starts), width), dtype=bool)
    for r, (a, b) in enumerate(zip(starts, ends)):
        index[r, : b - a] = order[a:b]
        mask[r, : b - a] = True
    return torch.from_numpy(index), torch.from_numpy(mask)


def mlp(hidden, features):
    layers, inputs = [], features
    for h in hidden:
        layers += [torch.nn.Linear(inputs, h), torch.nn.ReLU()]
        inputs = h
    layers.append(torch.nn.Linear(inputs, 1))
    return torch.nn.Sequential(*layers)


def decision_loss(kind, pred, target, mask, tau, margin):
    """pred, target: [B, N] (target in scaled units), mask: [B, N]."""
    big = torch.finfo(pred.dtype).max / 4
    if kind == "regression":
        return ((pred - target) ** 2)[mask].mean()
    if kind == "listwise":
        logp = torch.log_softmax(torch.where(mask, -pred, -big), dim=1)
        q = torch.softmax(torch.where(mask, -target / tau, -big), dim=1)
        return -(q * torch.where(mask, logp, torch.zeros_like(logp))).sum(dim=1).mean()
    # pairwise: i should rank before j when target_i < target_j - margin
    diff_t = target.unsqueeze(2) - target.unsqueeze(1)
    pair = mask.unsqueeze(2) & mask.unsqueeze(1) & (diff_t < -margin)
    diff_p = pred.unsqueeze(2) - pred.unsqueeze(1)
    return torch.nn.functional.softplus(diff_p)[pair].mean()


def regrets(pred, target, mask, cost_utility):
    """Mean regret [target units] of argmin(pred), of a random pick and of the
    cost-utility 1:15 choice (argmin of cost_utility)."""
    big = torch.finfo(pred.dtype).max / 4
    best = torch.where(mask, target, big).min(dim=1).values

    def regret_of(score):
        pick = torch.where(mask, score, big).argmin(dim=1)
        return (target.gather(1, pick.unsqueeze(1)).squeeze(1) - best).mean().item()

    rand = (torch.where(mask, target, torch.zeros_like(target)).sum(1) / mask.sum(1))
    return regret_of(pred), (rand - best).mean().item(), regret_of(cost_utility)


def main():
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--data", nargs="+", required=True, help="cost-to-go dataset folders")
    ap.add_argument("--out", required=True, help="model file to write (.json)")
    ap.add_argument("--loss", choices=["regression", "listwise", "pairwise"], default="listwise")
    ap.add_argument("--hidden", default="64,32", help="hidden widths, comma separated")
    ap.add_argument("--epochs", type=int, default=30)
    ap.add_argument("--batch", type=int, default=256, help="decisions per batch")
    ap.add_argument("--lr", type=float, default=2e-3)
    ap.add_argument("--weight-decay", type=float, default=1e-4)
    ap.add_argument("--tau", type=float, default=0.25, help="listwise target temperature [label std]")
    ap.add_argument("--margin", type=float, default=0.05, help="pairwise margin [label std]")
    ap.add_argument("--val-every", type=int, default=5, help="every n-th map is validation")
    ap.add_argument("--patience", type=int, default=6)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--select", choices=["regret", "loss", "last"], default="regret",
                    help="which epoch's weights to keep: the lowest validation regret, the "
                         "lowest validation loss, or the last epoch run")
    ap.add_argument("--scale", choices=["pooled", "per-dataset"], default="pooled",
                    help="divide the centred labels by the std of all training labels, or "
                         "each dataset's by its own (so that a map family with larger label "
                         "spread does not dominate the loss)")
    ap.add_argument("--inputs", default="scalars,local,middle,global",
                    help="feature groups (or single feature indices) the network sees; "
                         "the others get zero weights")
    args = ap.parse_args()
    for name in ("epochs", "batch", "val_every", "patience"):
        if getattr(args, name) < 1:
            sys.exit(f"--{name.replace('_', '-')} = {getattr(args, name)}: expected at least 1")
    if not args.out.endswith(".json"):
        sys.exit(f"--out {args.out}: expected a .json file name")
    try:
        hidden = [int(h) for h in args.hidden.split(",") if h]
    except ValueError:
        sys.exit(f"--hidden {args.hidden}: expected comma-separated integers")
    if not hidden or min(hidden) < 1 or max(hidden) > 4096:
        sys.exit(f"--hidden {args.hidden}: expected widths in [1, 4096]")

    groups = {"scalars": range(0, 8), "local": range(8, 136), "middle": range(136, 264),
              "global": range(264, 392), "decision": range(392, 402),
              # the decision features' parts (cost_to_go_features.hpp)
              "relative": range(392, 396), "spread": range(396, 398),
              "windows": range(398, 400), "pocket": range(400, 402)}
    inputs = [g for g in args.inputs.split(",") if g]
    for g in inputs:  # a group's name or one feature's index
        if g not in groups and g.isdigit() and int(g) < FEATURES:
            groups[g] = range(int(g), int(g) + 1)
    if not inputs or any(g not in groups for g in inputs):
        sys.exit(f"--inputs {args.inputs}: expected a comma-separated subset of "
                 + ",".join(groups) + f", or feature indices below {FEATURES}")
    t0 = time.time()
    torch.set_num_threads(1)
    torch.manual_seed(args.seed)
    rng = np.random.default_rng(args.seed)
    x, y, ids, maps, sources, cards = load(args.data)
    features = x.shape[1]
    unused = np.ones(features, dtype=bool)
    for g in inputs:
        if groups[g].stop > features:
            sys.exit(f"--inputs {args.inputs}: the datasets have the older {features}-feature "
                     f"layout, without the {g} features")
        unused[list(groups[g])] = False
    val = (maps % args.val_every) == 0
    if val.all() or not val.any():
        sys.exit("need maps for both training and validation (see --val-every)")
    mean = x[~val].mean(axis=0)
    std = x[~val].std(axis=0)
    std = np.where(std < 1e-4, 1.0, std)
    scale = float(y[~val].std()) or 1.0
    # Per dataset: each one's labels in units of its own spread; the output
    # scale is then the training samples' mean of those spreads [steps].
    label_scale = np.full(len(y), scale)
    if args.scale == "per-dataset":
        for k in range(len(args.data)):
            train_k = (sources == k) & ~val
            label_scale[sources == k] = float(y[train_k].std()) if train_k.any() else 1.0
        label_scale = np.where(label_scale > 0, label_scale, 1.0)
        scale = float(label_scale[~val].mean())
    xt = torch.from_numpy(((x - mean) / std).astype(np.float32))
    xt[:, torch.from_numpy(unused)] = 0
    # The cost-utility 1:15 score from the features (h1 = 100 f0, h2 = L f1, L = 100 f7),
    # negated so that lower is better like a cost.
    cu = torch.from_numpy((-(100 * x[:, 0] - 15 * x[:, 1] * 100 * x[:, 7])).astype(np.float32))
    # Pooled: the float32 division the trainer always did, so that earlier
    # models retrain to the bit.
    yt = torch.from_numpy((y / scale if args.scale == "pooled" else y / label_scale)
                          .astype(np.float32))
    tr = np.flatnonzero(~val)
    va = np.flatnonzero(val)
    train_index, train_mask = group(ids[tr])
    train_index = torch.from_numpy(tr)[train_index]
    val_index, val_mask = group(ids[va])
    val_index = torch.from_numpy(va)[val_index]

    net = mlp(hidden, features)
    opt = torch.optim.Adam(net.parameters(), lr=args.lr, weight_decay=args.weight_decay)

    def evaluate(index, mask):
        with torch.no_grad():
            pred = net(xt[index.reshape(-1)]).reshape(index.shape)
            target = yt[index]
            loss = decision_loss(args.loss, pred, target, mask, args.tau, args.margin).item()
            r = regrets(pred, target, mask, cu[index])
        return loss, r

    best = (float("inf"), None, -1)
    history = []
    for epoch in range(args.epochs):
        perm = torch.from_numpy(rng.permutation(len(train_index)))
        net.train()
        for b in range(0, len(perm), args.batch):
            sel = perm[b:b + args.batch]
            index, mask = train_index[sel], train_mask[sel]
            pred = net(xt[index.reshape(-1)]).reshape(index.shape)
            loss = decision_loss(args.loss, pred, yt[index], mask, args.tau, args.margin)
            opt.zero_grad()
            loss.backward()
            opt.step()
        net.eval()
        vloss, (regret, regret_random, regret_cu) = evaluate(val_index, val_mask)
        history.append({"epoch": epoch + 1, "val_loss": vloss, "val_regret_steps": regret * scale})
        print(f"epoch {epoch + 1}: val loss {vloss:.4f}, regret {regret * scale:.2f} steps "
              f"(random {regret_random * scale:.2f}, cost-utility {regret_cu * scale:.2f})",
              file=sys.stderr)
        criterion = {"regret": regret, "loss": vloss, "last": -epoch}[args.select]
        if criterion < best[0]:
            best = (criterion, {k: v.clone() for k, v in net.state_dict().items()}, epoch + 1)
        elif epoch + 1 - best[2] >= args.patience:
            break
    net.load_state_dict(best[1])
    vloss, (regret, regret_random, regret_cu) = evaluate(val_index, val_mask)

    # The planner mixes the model with cost-utility: it maximises
    # H1 - 15 H2 - gamma * prediction. Validation regret of that choice per gamma.
    mix = {}
    with torch.no_grad():
        pred = net(xt[val_index.reshape(-1)]).reshape(val_index.shape) * scale
        for gamma in (0, 0.5, 1, 2, 4, 8, 16, 1e6):
            score = cu[val_index] + gamma * pred
            mix[str(gamma)] = regrets(score, yt[val_index], val_mask, cu[val_index])[0] * scale
    print("validation regret of H1 - 15 H2 - gamma * prediction [steps]: " +
          ", ".join(f"gamma {g}: {r:.2f}" for g, r in mix.items()), file=sys.stderr)

    # Per dataset, in steps: the model's choice against the nearest frontier's
    # (the candidate with the shortest path) and cost-utility 1:15's, on the
    # validation maps of that dataset alone.
    nearest = torch.from_numpy((x[:, 1] * 100 * x[:, 7]).astype(np.float32))
    steps = torch.from_numpy(y.astype(np.float32))
    by_dataset = {}
    with torch.no_grad():
        pred = net(xt[val_index.reshape(-1)]).reshape(val_index.shape)
        source = torch.from_numpy(sources)[val_index[:, 0]]
        for k, card in enumerate(cards):
            rows = source == k
            if not rows.any():
                continue
            index, mask = val_index[rows], val_mask[rows]
            model_r, random_r, cu_r = regrets(pred[rows], steps[index], mask, cu[index])
            nearest_r = regrets(nearest[index], steps[index], mask, cu[index])[0]
            by_dataset[card["folder"]] = {"decisions": int(rows.sum()), "model": model_r,
                                          "nearest": nearest_r, "cost_utility": cu_r,
                                          "random": random_r}
            print(f"  {card['folder']}: validation regret [steps] model {model_r:.2f}, nearest "
                  f"{nearest_r:.2f}, cost-utility {cu_r:.2f}, random {random_r:.2f} "
                  f"({int(rows.sum())} decisions)", file=sys.stderr)

    linears = [m for m in net if isinstance(m, torch.nn.Linear)]
    with torch.no_grad():
        linears[0].weight[:, torch.from_numpy(unused)] = 0  # the inputs it never saw
    model = {
        "format": "scout-ctg",
        "version": 1,
        "features": features,
        "input_mean": [float(v) for v in mean],
        "input_std": [float(v) for v in std],
        "layers": [{"weight": l.weight.detach().double().tolist(),
                    "bias": l.bias.detach().double().tolist()} for l in linears],
        "output_scale": scale,
        "output_shift": 0.0,
        "card": {
            "made_by": "scripts/train_cost_to_go.py",
            "datasets": cards,
            "samples": int(len(y)),
            "decisions": int(len(np.unique(ids))),
            "validation": f"every {args.val_every}-th map",
            "loss": args.loss, "hidden": hidden, "inputs": inputs, "epochs_run": len(history),
            "best_epoch": best[2], "lr": args.lr, "weight_decay": args.weight_decay,
            "tau": args.tau, "margin": args.margin, "batch": args.batch, "seed": args.seed,
            "select": args.select, "scale": args.scale,
            "label_std_steps": scale,
            "val_loss": vloss,
            "val_regret_steps": regret * scale,
            "val_regret_random_steps": regret_random * scale,
            "val_regret_cost_utility_steps": regret_cu * scale,
            "val_regret_mixed_steps": mix,
            "val_regret_by_dataset_steps": by_dataset,
            "seconds": round(time.time() - t0, 1),
        },
    }
    tmp = args.out + ".tmp"
    with open(tmp, "w") as f:
        json.dump(model, f, separators=(",", ":"))
    os.replace(tmp, args.out)  # never a half-written model under the real name
    print(json.dumps({k: model["card"][k] for k in
                      ("samples", "decisions", "best_epoch", "val_regret_steps",
                       "val_regret_random_steps", "val_regret_cost_utility_steps", "seconds")}))


if __name__ == "__main__":
    main()
