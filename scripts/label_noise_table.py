#!/usr/bin/python3
"""Markdown table of scripts/label_noise_experiment.sh: S [95 % CI] of every planner
against cost-utility 1:15 and against the shipped model at each map size, from
WORK/LABEL/summary.json and WORK/LABEL_vs_shipped/summary.json.

Usage: label_noise_table.py WORK LABEL"""

import json
import sys


def table(path):
    out = {}
    for r in json.load(open(path))["rows"]:
        c = r.get("comparison")
        if c:
            out.setdefault(r["planner"], {})[r["width"]] = (c["s"], c["s_interval"])
    return out


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    work, label = sys.argv[1:]
    cu = table(f"{work}/{label}/summary.json")
    sh = table(f"{work}/{label}_vs_shipped/summary.json")
    fmt = lambda v: f"{v[0]:+.2f} [{v[1][0]:+.2f}, {v[1][1]:+.2f}]" if v else "-"
    print(f"{label}: S % [95 % CI], paired over maps")
    print("| planner | at 50 vs cu-1:15 | at 100 vs cu-1:15 | mean vs cu-1:15 "
          "| at 50 vs shipped | at 100 vs shipped |")
    print("|---|---|---|---:|---|---|")
    for p, by in cu.items():
        mean = sum(v[0] for v in by.values()) / len(by)
        s = sh.get(p, {})
        print(f"| {p} | {fmt(by.get(50))} | {fmt(by.get(100))} | {mean:+.2f} "
              f"| {fmt(s.get(50))} | {fmt(s.get(100))} |")


if __name__ == "__main__":
    main()
