#!/usr/bin/python3
"""Speed of scout's Python environments (a benchmark, not a test).

    PYTHONPATH=build/python /usr/bin/python3 bench/python_env_bench.py [--planner paper]
        [--size 50] [--steps 3000]

Reports
  * env steps per second of scout.VectorEnv for K = 1, 2, 8 (one step = one
    decision of every environment, counted K times), the policy being the
    planner's own best candidate (infos["best"]), environments auto-resetting;
  * for K = 1 (scout.ExplorationEnv), the Python overhead per step: wall time
    per step minus the time spent inside the C++ reset/step calls, against the
    C++ decision time per step (time inside the planner's decide()). The
    issue's target is an overhead of at most 25 % of the decision time.
"""

import argparse
import os
import sys
import time

import numpy as np

import scout


def bench_single(planner, size, steps, extra):
    env = scout.ExplorationEnv(size=size, planner=planner, **extra)
    obs, info = env.reset(seed=1)
    n = 0
    decision_s = 0.0
    cpp0 = env.cpp_time_s
    t0 = time.perf_counter()
    while n < steps:
        obs, reward, terminated, truncated, info = env.step(info["best"])
        n += 1
        if terminated or truncated:
            decision_s += env.decision_time_s
            obs, info = env.reset()
    wall = time.perf_counter() - t0
    decision_s += env.decision_time_s
    cpp = env.cpp_time_s - cpp0
    return wall, cpp, decision_s, n


def bench_vector(k, planner, size, steps, threads, extra):
    venv = scout.VectorEnv(k, seed=1, threads=threads, size=size, planner=planner, **extra)
    obs, infos = venv.reset()
    calls = max(1, steps // k)
    t0 = time.perf_counter()
    for _ in range(calls):
        obs, reward, terminated, truncated, infos = venv.step(infos["best"])
    wall = time.perf_counter() - t0
    return calls * k / wall


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--planner", default="paper")
    p.add_argument("--size", type=int, default=50, help="map side L [cells]")
    p.add_argument("--steps", type=int, default=3000, help="env steps per measurement")
    p.add_argument("--threads", type=int, default=0, help="VectorEnv threads (0: one per core)")
    p.add_argument("--no-model", action="store_true", help="paper without the shipped H3")
    args = p.parse_args()
    extra = {"no_model": True} if args.no_model else {}

    print(f"scout Python environments: planner {args.planner}{' (no model)' if args.no_model else ''},"
          f" L = {args.size}, {os.cpu_count()} cores, {args.steps} env steps per row")
    bench_single(args.planner, args.size, min(200, args.steps), extra)  # warm-up
    wall, cpp, decision, n = bench_single(args.planner, args.size, args.steps, extra)
    per_step_us = wall / n * 1e6
    overhead_us = (wall - cpp) / n * 1e6
    decision_us = decision / n * 1e6
    print(f"ExplorationEnv (K = 1): {n / wall:8.0f} steps/s, {per_step_us:7.1f} us per step:"
          f" C++ {cpp / n * 1e6:7.1f} us (decision {decision_us:6.1f} us),"
          f" Python overhead {overhead_us:5.1f} us = {100 * overhead_us / decision_us:4.1f} %"
          f" of the decision time")
    for k in (1, 2, 8):
        rate = bench_vector(k, args.planner, args.size, args.steps, args.threads, extra)
        print(f"VectorEnv K = {k}: {rate:8.0f} env steps/s")


if __name__ == "__main__":
    sys.exit(main())
