#!/usr/bin/env python3
# Usage: python3 bench/replay_cost.py BUILD/python
# The cost of writing replay.html against the episode's own wall time, L = 50:
# rec.write with and without the replay (no pictures), medians of repeats.
import statistics, sys, tempfile, time
sys.path.insert(0, sys.argv[1])
import scout
rows = []
for seed in range(1, 6):
    grid = scout.generate(size=50, seed=seed)
    for planner in ("cost-utility", "paper"):
        rec = scout.run_episode(grid, seed=seed, planner=planner)
        t = {True: [], False: []}
        for _ in range(7):
            for replay in (True, False):
                with tempfile.TemporaryDirectory() as d:
                    t0 = time.perf_counter()
                    rec.write(d, snapshots="", gif=False, replay=replay)
                    t[replay].append(time.perf_counter() - t0)
        extra = statistics.median(t[True]) - statistics.median(t[False])
        rows.append((planner, seed, rec.wall_time_s * 1e3, extra * 1e3))
        print(f"{planner:13s} seed {seed}: episode {rec.wall_time_s*1e3:7.1f} ms, replay.html +{extra*1e3:5.2f} ms ({100*extra/rec.wall_time_s:4.1f} %)")
