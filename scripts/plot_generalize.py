#!/usr/bin/env python3
"""The figure of `scout reproduce generalize`: S of the learned planners and the
bound against each cell's best classic planner, one panel per planner, a row
per world and a column per map set, each cell annotated with S and its 95 %
interval (hatched where the interval holds 0).

Usage: plot_generalize.py CELLS.csv OUT.png [--title TEXT]
"""
import argparse
import csv
import math

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

CLASSIC_PREFIXES = ("nearest", "explore-lite", "cu-")


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("cells")
    parser.add_argument("out")
    parser.add_argument("--title", default="generalize")
    args = parser.parse_args()
    rows = list(csv.DictReader(open(args.cells)))
    worlds, sets, planners = [], [], []
    for r in rows:
        for value, seen in ((r["world"], worlds), (r["map_set"], sets)):
            if value not in seen:
                seen.append(value)
        if not r["planner"].startswith(CLASSIC_PREFIXES) and r["planner"] not in planners:
            planners.append(r["planner"])
    if not planners:
        raise SystemExit("plot_generalize.py: no learned or look-ahead planner in " + args.cells)
    cols = min(2, len(planners))
    rows_of_panels = math.ceil(len(planners) / cols)
    fig, axes = plt.subplots(rows_of_panels, cols,
                             figsize=(cols * (2.8 + 0.95 * len(sets)),
                                      rows_of_panels * (1.6 + 0.42 * len(worlds))),
                             squeeze=False)
    for ax in axes.flat[len(planners):]:
        ax.axis("off")
    for ax, planner in zip(axes.flat, planners):
        grid = np.full((len(worlds), len(sets)), np.nan)
        for r in rows:
            if r["planner"] != planner or not r["baseline"] or int(r["pairs"]) < 2:
                continue
            i, j = worlds.index(r["world"]), sets.index(r["map_set"])
            grid[i, j] = float(r["s"])
            lo, hi = float(r["s_lo"]), float(r["s_hi"])
            ax.text(j, i, f"{float(r['s']):+.1f}\n[{lo:+.1f}, {hi:+.1f}]", ha="center",
                    va="center", fontsize=6.5)
            if lo <= 0 <= hi:
                ax.add_patch(plt.Rectangle((j - 0.5, i - 0.5), 1, 1, fill=False, hatch="//",
                                           linewidth=0, alpha=0.4))
        finite = grid[np.isfinite(grid)]
        bound = max(5.0, float(np.max(np.abs(finite))) if finite.size else 5.0)
        image = ax.imshow(grid, cmap="RdBu", vmin=-bound, vmax=bound, aspect="auto")
        ax.set_xticks(range(len(sets)), sets, rotation=35, ha="right", fontsize=7)
        ax.set_yticks(range(len(worlds)), worlds, fontsize=7)
        ax.set_title(f"{planner}: S % vs best classic", fontsize=8)
        fig.colorbar(image, ax=ax, shrink=0.8)
    fig.suptitle(args.title, fontsize=9)
    fig.tight_layout()
    fig.savefig(args.out, dpi=130)


if __name__ == "__main__":
    main()
