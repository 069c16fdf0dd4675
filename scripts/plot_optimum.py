#!/usr/bin/env python3
"""The figure of `scout reproduce optimum`: each planner's steps / UB against the
map side L, one line per planner over the random-rectangles sets, with its 95 %
interval over maps as error bars; the other families (rooms) as separate
markers at their L. Points at 1 would take as many steps as the feasible walk
that knows the map.

Usage: plot_optimum.py OPTIMUM.csv OUT.png [--title TEXT]
"""
import argparse
import csv

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def number(text):
    return float(text) if text not in ("", None) else float("nan")


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("table")
    parser.add_argument("out")
    parser.add_argument("--title", default="how far from optimal")
    args = parser.parse_args()
    with open(args.table) as f:
        rows = list(csv.DictReader(f))
    if not rows:
        raise SystemExit("plot_optimum.py: no rows in " + args.table)
    planners = []
    for r in rows:
        if r["planner"] not in planners:
            planners.append(r["planner"])
    generators = []
    for r in rows:
        if r["generator"] not in generators:
            generators.append(r["generator"])
    fig, ax = plt.subplots(figsize=(7.5, 4.6))
    colours = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    markers = ["o", "s", "^", "D", "v", "P", "X"]
    for i, planner in enumerate(planners):
        colour = colours[i % len(colours)]
        for g, generator in enumerate(generators):
            points = sorted((int(r["width"]), number(r["steps_over_ub"]),
                             number(r["steps_over_ub_lo"]), number(r["steps_over_ub_hi"]))
                            for r in rows if r["planner"] == planner and r["generator"] == generator)
            if not points:
                continue
            xs = [p[0] + (g * 1.5) for p in points]
            ys = [p[1] for p in points]
            lo = [p[1] - p[2] if p[2] == p[2] else 0 for p in points]
            hi = [p[3] - p[1] if p[3] == p[3] else 0 for p in points]
            ax.errorbar(xs, ys, yerr=[lo, hi], color=colour, marker=markers[g % len(markers)],
                        linestyle="-" if g == 0 else "none", capsize=3,
                        mfc=colour if g == 0 else "none",
                        label=planner if g == 0 or planner not in
                        [r["planner"] for r in rows if r["generator"] == generators[0]]
                        else None)
    ax.axhline(1.0, color="grey", linewidth=0.8, linestyle=":")
    families = generators[0] + ": filled, lines"
    if len(generators) > 1:
        families += "; " + ", ".join(generators[1:]) + ": hollow"
    ax.set_xlabel("map side L [cells] (" + families + ")")
    ax.set_ylabel("steps / UB (mean over maps, 95 % CI)")
    ax.set_title(args.title)
    ax.legend(fontsize=8, ncol=2)
    ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(args.out, dpi=150)


if __name__ == "__main__":
    main()
