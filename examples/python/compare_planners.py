#!/usr/bin/python3
"""Notebook-style comparison of two planners from Python: run both on the same
maps, compare mean steps with the report's statistics (mu, sigma, S with its
paired interval) and plot the coverage curves with matplotlib.

    PYTHONPATH=build/python /usr/bin/python3 examples/python/compare_planners.py \
        [--maps 10] [--size 50] [--out coverage.png]
"""

import argparse
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import scout  # noqa: E402

# %% Parameters
p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
p.add_argument("--maps", type=int, default=10)
p.add_argument("--size", type=int, default=50, help="map side L [cells]")
p.add_argument("--baseline", default="cost-utility")
p.add_argument("--variant", default="paper")
p.add_argument("--out", default="coverage.png")
args = p.parse_args()

# %% Run both planners on the same maps (map seed = start = episode seed)
runs = {args.baseline: [], args.variant: []}
for seed in range(1, args.maps + 1):
    grid = scout.generate("rectangles", size=args.size, seed=seed)
    for planner in runs:
        runs[planner].append(scout.run_episode(grid, planner=planner, seed=seed))

# %% Statistics: per-map steps (one episode per map here)
steps = {planner: np.array([r.steps for r in recs], float) for planner, recs in runs.items()}
for planner, s in steps.items():
    mu, sigma = scout.experiment.paper_moments(s)
    print(f"{planner:>14}: mu = {mu:7.1f} steps, sigma = {sigma:9.1f} steps^2")
s = scout.experiment.paired_improvement(steps[args.baseline], steps[args.variant])
print(f"S of {args.variant} over {args.baseline}: {s['S']:+.1f} % "
      f"(95 % interval {s['lo']:+.1f} .. {s['hi']:+.1f} %, n = {s['n']} maps)")

# %% Coverage curves: percent of C explored against steps, mean over maps
fig, ax = plt.subplots(figsize=(6, 4))
for planner, recs in runs.items():
    longest = max(r.steps for r in recs) + 1
    curves = np.array([np.pad(100.0 * r.coverage_curve / r.coverable_cells,
                              (0, longest - len(r.coverage_curve)), mode="edge") for r in recs])
    ax.plot(curves.mean(axis=0), label=f"{planner} (mean of {len(recs)})")
    ax.fill_between(np.arange(longest), np.percentile(curves, 10, axis=0),
                    np.percentile(curves, 90, axis=0), alpha=0.2)
ax.set_xlabel("steps")
ax.set_ylabel("coverage [% of C]")
ax.set_title(f"{args.maps} random-rectangle maps, L = {args.size}")
ax.legend()
fig.tight_layout()
fig.savefig(args.out, dpi=120)
print(f"wrote {args.out}")
sys.exit(0)
