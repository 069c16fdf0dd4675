#!/usr/bin/env python3
"""Plots of a scout experiment report (called by `scout experiment report`).

Reads summary.csv and coverage_bands.csv as written by the report and draws,
as PNG and SVG into --out:
  s_vs_size.{png,svg}            S [%] against the map side, with the 95 % (or
                                 --level) interval as error bars, one line per
                                 (map set, planner, baseline); only when the
                                 report has comparisons.
  beyond_s_vs_size.{png,svg}     with --panels: one panel per map-set family
                                 (FAMILY-la-L sets belong to FAMILY)
  coverage_<set>_<group>.{png,svg}
                                 coverage of C [%] against steps: the mean over
                                 episodes per planner, with a band from the
                                 10 % to the 90 % quantile.
Needs only matplotlib (Debian: python3-matplotlib).
"""

import argparse
import csv
import math
import os
import re
import sys
from collections import OrderedDict

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

# Reproducible SVGs: no random ids, no timestamps.
plt.rcParams["svg.hashsalt"] = "scout"
METADATA = {"svg": {"Date": None}, "png": {"Software": None}}


def number(text):
    return float(text) if text not in ("", None) else math.nan


def read_csv(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def save(fig, out_dir, stem, written):
    for ext in ("png", "svg"):
        path = os.path.join(out_dir, f"{stem}.{ext}")
        fig.savefig(path, dpi=150, bbox_inches="tight", metadata=METADATA[ext])
        written.append(path)
    plt.close(fig)


def safe(name):
    return re.sub(r"[^A-Za-z0-9_.+-]", "_", name)


def plot_s_vs_size(rows, out_dir, written):
    series = OrderedDict()
    level = None
    for r in rows:
        if not r["baseline"] or int(r["width"]) <= 0:
            continue
        level = number(r["level"])
        key = (r["map_set"], r["planner"], r["baseline"])
        side = math.sqrt(int(r["width"]) * int(r["height"]))
        series.setdefault(key, []).append(
            (side, number(r["s"]), number(r["s_lo"]), number(r["s_hi"])))
    if not series:
        return
    fig, ax = plt.subplots(figsize=(6.4, 4.2))
    several_sets = len({k[0] for k in series}) > 1
    for (map_set, planner, baseline), points in series.items():
        points.sort()
        x = [p[0] for p in points]
        y = [p[1] for p in points]
        lower = [p[1] - p[2] if not math.isnan(p[2]) else 0 for p in points]
        upper = [p[3] - p[1] if not math.isnan(p[3]) else 0 for p in points]
        label = f"{planner} vs {baseline}" + (f" ({map_set})" if several_sets else "")
        ax.errorbar(x, y, yerr=[lower, upper], marker="o", capsize=4, label=label)
    ax.axhline(0, color="0.6", linewidth=0.8)
    ax.set_xlabel("map side L [cells]")
    ax.set_ylabel("S = (mu_b - mu) / mu_b [%]")
    pct = f"{100 * level:.0f} %" if level else "95 %"
    ax.set_title(f"Improvement over the baseline ({pct} intervals, paired over maps)")
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize="small")
    save(fig, out_dir, "s_vs_size", written)


def plot_panels(rows, out_dir, written, published):
    """beyond_s_vs_size: one panel per map-set family (set FAMILY-la-L belongs to
    FAMILY), one line per planner against its baseline (bound-hH is the bound),
    and the paper's published S as a dashed line where given."""
    families = OrderedDict()
    for r in rows:
        if not r["baseline"] or int(r["width"]) <= 0:
            continue
        family = r["map_set"].split("-la-")[0]
        planner = r["planner"]
        if family != r["map_set"] and not planner.startswith(("bound", "rollout")):
            continue  # the look-ahead sets are there for the look-ahead planners
        if planner.startswith("bound"):
            planner = "bound"
        if planner.startswith("rollout"):
            planner = "rollout"
        key = (planner, r["baseline"])
        families.setdefault(family, OrderedDict()).setdefault(key, []).append(
            (int(r["width"]), number(r["s"]), number(r["s_lo"]), number(r["s_hi"])))
    if not families:
        return
    fig, axes = plt.subplots(1, len(families), figsize=(4.6 * len(families), 4.2), sharey=False)
    if len(families) == 1:
        axes = [axes]
    for ax, (family, series) in zip(axes, families.items()):
        for (planner, baseline), points in series.items():
            points.sort()
            x = [p[0] for p in points]
            y = [p[1] for p in points]
            lower = [p[1] - p[2] if not math.isnan(p[2]) else 0 for p in points]
            upper = [p[3] - p[1] if not math.isnan(p[3]) else 0 for p in points]
            ax.errorbar(x, y, yerr=[lower, upper], marker="o", capsize=3,
                        label=f"{planner} vs {baseline}")
        if family in published:
            xs = sorted(published[family])
            ax.plot(xs, [published[family][v] for v in xs], "k--", marker="s",
                    label="paper H3 + H4 (published)")
        ax.axhline(0, color="0.6", linewidth=0.8)
        ax.set_title(family)
        ax.set_xlabel("map side L [cells]")
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize="x-small")
    axes[0].set_ylabel("S [%], 95 % intervals paired over maps")
    save(fig, out_dir, "beyond_s_vs_size", written)


def plot_bands(bands, out_dir, written):
    groups = OrderedDict()
    for r in bands:
        key = (r["map_set"], r["map_group"])
        groups.setdefault(key, OrderedDict()).setdefault(r["planner"], []).append(
            (int(r["step"]), number(r["mean"]), number(r["p10"]), number(r["p90"])))
    for (map_set, group), planners in groups.items():
        fig, ax = plt.subplots(figsize=(6.4, 4.2))
        for planner, points in planners.items():
            steps = [p[0] for p in points]
            line, = ax.plot(steps, [p[1] for p in points], label=planner, linewidth=1.4)
            ax.fill_between(steps, [p[2] for p in points], [p[3] for p in points],
                            color=line.get_color(), alpha=0.18, linewidth=0)
        ax.set_xlabel("step")
        ax.set_ylabel("coverage of C [%]")
        ax.set_ylim(0, 101)
        ax.set_title(f"{map_set} {group}: mean coverage, band 10 % .. 90 % of episodes")
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize="small", loc="lower right")
        save(fig, out_dir, f"coverage_{safe(map_set)}_{safe(group)}", written)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--summary", required=True, help="summary.csv of the report")
    parser.add_argument("--bands", required=True, help="coverage_bands.csv of the report")
    parser.add_argument("--out", required=True, help="folder for the PNG and SVG files")
    parser.add_argument("--panels", action="store_true",
                        help="also beyond_s_vs_size: one panel per map-set family")
    parser.add_argument("--published", default="",
                        help="FAMILY:L=S,L=S,... published S to draw in a panel")
    args = parser.parse_args()
    written = []
    plot_s_vs_size(read_csv(args.summary), args.out, written)
    if args.panels:
        published = {}
        if args.published:
            family, values = args.published.split(":", 1)
            published[family] = {int(k): float(v) for k, v in
                                 (item.split("=") for item in values.split(","))}
        plot_panels(read_csv(args.summary), args.out, written, published)
    plot_bands(read_csv(args.bands), args.out, written)
    for path in written:
        print(f"plot_report: wrote {path}", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
