#!/usr/bin/python3
"""Notebook-style comparison of two planners from Python: an experiment config
run into a results database, the results as a numpy structured array (or a
pandas DataFrame when pandas is importable), the report's statistics (mu,
sigma, S with its paired interval) and the coverage curves with matplotlib.

    PYTHONPATH=build/python /usr/bin/python3 examples/python/compare_planners.py \
        [--maps 10] [--episodes 2] [--size 50] [--jobs 2] [--out coverage.png]
"""

import argparse
import pathlib
import sys
import tempfile

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import scout  # noqa: E402

# %% Parameters
p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
p.add_argument("--maps", type=int, default=10)
p.add_argument("--episodes", type=int, default=2, help="episodes per map")
p.add_argument("--size", type=int, default=50, help="map side L [cells]")
p.add_argument("--jobs", type=int, default=2, help="worker threads")
p.add_argument("--db", help="results database (default: a temporary one)")
p.add_argument("--out", default="coverage.png")
args = p.parse_args()

# %% The experiment: cost-utility 1:15 (the baseline) against the paper's planner
work = pathlib.Path(tempfile.mkdtemp(prefix="scout-compare-"))
config = work / "compare.toml"
config.write_text(f"""
name = "compare"
episodes = {args.episodes}
start = "per-episode"
baseline = "cu"
[[map_sets]]
name = "rect"
generator = "rectangles"
size = {args.size}
count = {args.maps}
base_seed = 4242
[[planners]]
name = "cu"
planner = "cost-utility"
[[planners]]
name = "paper"
planner = "paper"
gamma = 1
model = "models/h3_d40_T1.pt"
""")
db = pathlib.Path(args.db) if args.db else work / "compare.db"
summary = scout.experiment.run(config, db=db, jobs=args.jobs)
print(f"ran {summary['ran']} episodes in {summary['wall_s']:.1f} s into {db}")

# %% The results: one record per episode
rec = scout.experiment.results(db)
print(f"{len(rec)} records, fields: {', '.join(rec.dtype.names[:8])}, ...")
try:
    df = scout.experiment.results(db, frame=True)
    print(df.groupby("planner")["steps"].describe())
except ImportError:
    print("(pandas not importable: the structured array is all there is)")

# %% Statistics over per-map means (maps are the experimental units)
for planner in ("cu", "paper"):
    means = scout.experiment.per_map_means(rec, planner)
    mu, sigma = scout.experiment.paper_moments(list(means.values()))
    ci = scout.experiment.mean_interval(list(means.values()))
    print(f"{planner:>6}: mu = {mu:7.1f} steps [{ci['lo']:.1f}, {ci['hi']:.1f}],"
          f" sigma = {sigma:9.1f} steps^2")
s = scout.experiment.improvement(rec, baseline="cu", variant="paper")
print(f"S of paper over cu: {s['S']:+.2f} % (95 % interval {s['lo']:+.2f} .. {s['hi']:+.2f} %,"
      f" n = {s['n']} maps)")

# %% Coverage curves: percent of C explored against steps, mean and 10-90 % band
curves = scout.experiment.coverage_curves(db)
fig, ax = plt.subplots(figsize=(6, 4))
for planner in ("cu", "paper"):
    rows = rec[rec["planner"] == planner]
    longest = int(rows["steps"].max()) + 1
    c = np.array([np.pad(100.0 * curves[r["job_key"]] / r["coverable"],
                         (0, longest - len(curves[r["job_key"]])), mode="edge") for r in rows])
    ax.plot(c.mean(axis=0), label=f"{planner} ({len(rows)} episodes)")
    ax.fill_between(np.arange(longest), np.percentile(c, 10, axis=0),
                    np.percentile(c, 90, axis=0), alpha=0.2)
ax.set_xlabel("steps")
ax.set_ylabel("coverage [% of C]")
ax.set_title(f"{args.maps} random-rectangle maps, L = {args.size}")
ax.legend()
fig.tight_layout()
fig.savefig(args.out, dpi=120)
print(f"wrote {args.out}")
sys.exit(0)
