"""Throughput of experiments on Dask against `scout experiment run --jobs N`.

    PYTHONPATH=build/python /usr/bin/python3 bench/dask_throughput.py \
        --scout build/scout --sizes 50 100 --workers 2 --repeats 3

For each map size L: a config of L x L rectangles maps, cost-utility, one
episode per map (--maps-50 / --maps-100 maps, sized for runs of ~15 s on 2
cores). Each repeat runs, back to back into fresh databases, the CLI with
--jobs N (timed from process start to exit) and scout.experiment.run on a
LocalCluster of N one-thread worker processes started beforehand (timed from
the call to its return: session, worker checks, batches, every row stored).
Prints episodes/s of both, their ratio, and the per-task overhead:
(N x wall - sum of the tasks' busy time on the workers) / tasks [us], which
holds the scheduler's and the transfer's time and the workers' idle time at
the start and the end.
"""

import argparse
import os
import pathlib
import statistics
import subprocess
import sys
import tempfile
import time

import scout
import scout.distributed

CONFIG = """
name = "dask-bench-L{L}"
episodes = 1
[[map_sets]]
name = "rect"
generator = "rectangles"
size = {L}
count = {count}
base_seed = 20260101
[[planners]]
name = "cu"
planner = "cost-utility"
"""


def main():
    p = argparse.ArgumentParser(description=__doc__,
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--scout", default="build/scout", help="The scout executable")
    p.add_argument("--sizes", type=int, nargs="+", default=[50, 100])
    p.add_argument("--maps-50", type=int, default=8000, help="Maps at L = 50")
    p.add_argument("--maps-100", type=int, default=900, help="Maps at L = 100")
    p.add_argument("--workers", type=int, default=2)
    p.add_argument("--repeats", type=int, default=3)
    p.add_argument("--overhead-only", action="store_true",
                   help="Only the per-task cost (tasks of no jobs)")
    args = p.parse_args()
    if args.overhead_only:
        args.sizes = [50]
        args.repeats = 0
    import distributed

    cluster = distributed.LocalCluster(n_workers=args.workers, threads_per_worker=1,
                                       processes=True, dashboard_address=None)
    client = distributed.Client(cluster)
    tmp = pathlib.Path(tempfile.mkdtemp(prefix="scout-dask-bench-"))
    print(f"load average before: {os.getloadavg()}", flush=True)
    for L in args.sizes:
        count = args.maps_50 if L == 50 else args.maps_100 if L == 100 else 1000
        config = tmp / f"L{L}.toml"
        config.write_text(CONFIG.format(L=L, count=count))
        local, dask, overheads = [], [], []
        for r in range(args.repeats):
            db = tmp / f"L{L}-local-{r}.db"
            t0 = time.monotonic()
            subprocess.run([args.scout, "experiment", "run", str(config), "--db", str(db),
                            "--jobs", str(args.workers), "--quiet"], check=True)
            local.append(count / (time.monotonic() - t0))
            db = tmp / f"L{L}-dask-{r}.db"
            stats = {}
            t0 = time.monotonic()
            s = scout.distributed.run_experiment(config, db, client, stats=stats)
            wall = time.monotonic() - t0
            assert s["ran"] == count
            dask.append(count / wall)
            overheads.append((args.workers * s["wall_s"] - stats["busy_s"]) / stats["tasks"] * 1e6)
            print(f"L = {L} repeat {r + 1}: local {local[-1]:.1f} episodes/s, dask "
                  f"{dask[-1]:.1f} episodes/s ({dask[-1] / local[-1] * 100:.1f} %), "
                  f"{stats['tasks']} tasks, overhead {overheads[-1]:.0f} us per task, "
                  f"load {os.getloadavg()[0]:.2f}", flush=True)
        if not local:
            continue
        ratios = [d / l * 100 for d, l in zip(dask, local)]
        print(f"L = {L}: {count} episodes; local --jobs {args.workers} "
              f"{statistics.median(local):.1f} episodes/s (min {min(local):.1f}, max "
              f"{max(local):.1f}); dask {statistics.median(dask):.1f} (min {min(dask):.1f}, max "
              f"{max(dask):.1f}); ratio median {statistics.median(ratios):.1f} % (min "
              f"{min(ratios):.1f}, max {max(ratios):.1f}); overhead median "
              f"{statistics.median(overheads):.0f} us per task", flush=True)
    # The per-task cost alone: tasks of no jobs through the same path (two in
    # flight per worker, as a run keeps them).
    session = scout._scout._RunSession(config, tmp / "empty.db", 1, False, False, True)
    spec = {"config_text": session.config_text, "source_name": str(config),
            "base_dir": str(config.parent), "fingerprint": session.fingerprint,
            "version": scout.__version__, "package": os.path.dirname(scout.__file__),
            "behaviour": dict(session.behaviour), "allow_other_build": False}
    client.gather([client.submit(scout.distributed._run_batch, spec, [], pure=False)
                   for _ in range(args.workers * 4)])
    n = 400
    import psutil

    # CPU time of the driver (with the LocalCluster's scheduler in it), the
    # nannies and the workers: the per-task cost apart from the machine's load.
    procs = [psutil.Process()] + psutil.Process().children(recursive=True)

    def cpu():
        total = 0.0
        for proc in procs:
            try:
                t = proc.cpu_times()
                total += t.user + t.system
            except psutil.Error:
                pass
        return total

    cpu0 = cpu()
    t0 = time.monotonic()
    pending = distributed.as_completed()
    for _ in range(2 * args.workers):
        pending.add(client.submit(scout.distributed._run_batch, spec, [], pure=False))
    submitted = 2 * args.workers
    for future in pending:
        future.result()
        if submitted < n:
            pending.add(client.submit(scout.distributed._run_batch, spec, [], pure=False))
            submitted += 1
    per_task = (time.monotonic() - t0) / n * 1e6
    cpu_per_task = (cpu() - cpu0) / n * 1e6
    print(f"empty tasks: {n} in a row, {per_task:.0f} us of wall time per task (two in "
          f"flight per worker), {cpu_per_task:.0f} us of CPU per task (driver, scheduler, "
          f"workers together), load {os.getloadavg()[0]:.2f}", flush=True)
    client.close()
    cluster.close()
    return 0


if __name__ == "__main__":
    sys.exit(main())
