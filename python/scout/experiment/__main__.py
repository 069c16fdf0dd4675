"""python3 -m scout.experiment: experiments and dataset designs on a Dask cluster.

    python3 -m scout.experiment run CONFIG --db DB --dask tcp://HOST:PORT
    python3 -m scout.experiment run CONFIG --db DB --dask local:2
    python3 -m scout.experiment dataset DESIGN --out DIR --dask local:2

Without --dask, ``run`` runs locally on --jobs threads (as ``scout experiment run``).
"""

import argparse
import sys

from .. import _scout, distributed
from . import generate_dataset, run


def _parser():
    p = argparse.ArgumentParser(prog="python3 -m scout.experiment", description=__doc__,
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = p.add_subparsers(dest="command", required=True)
    r = sub.add_parser("run", help="Run (or resume) an experiment config into a results database")
    r.add_argument("config", help="Experiment config (TOML)")
    r.add_argument("--db", required=True, help="Results database (SQLite; created if missing)")
    r.add_argument("--dask", help="tcp://HOST:PORT of a Dask scheduler, or local:N for a "
                                  "LocalCluster of N worker processes")
    r.add_argument("-j", "--jobs", type=int, default=1, help="Without --dask: worker threads")
    r.add_argument("--min-batch", type=int, default=1, help="--dask: fewest jobs per task")
    r.add_argument("--max-batch", type=int, default=1000, help="--dask: most jobs per task")
    r.add_argument("--extend", action="store_true",
                   help="Allow a config with jobs the database lacks: add them")
    r.add_argument("--dry-run", action="store_true",
                   help="Check the config against the database, run nothing")
    r.add_argument("--allow-other-build", action="store_true",
                   help="Resume (and use workers) although the planners behave differently")
    r.add_argument("-q", "--quiet", action="store_true", help="No progress and no summary")
    d = sub.add_parser("dataset", help="Generate a dataset design (scout dataset --design)")
    d.add_argument("design", help="Dataset design (TOML)")
    d.add_argument("--out", required=True, help="Folder of the design's datasets")
    d.add_argument("--dask", required=True, help="tcp://HOST:PORT or local:N")
    d.add_argument("--quick", action="store_true", help="One map per row (a smoke test)")
    d.add_argument("--maps-per-task", type=int, default=1, help="Maps per Dask task")
    d.add_argument("-q", "--quiet", action="store_true", help="No progress and no summary")
    return p


def main(argv=None):
    args = _parser().parse_args(argv)
    client = None
    try:
        if args.dask:
            client = distributed.connect(args.dask)
        if args.command == "run":
            s = run(args.config, db=args.db, jobs=args.jobs, extend=args.extend,
                    allow_other_build=args.allow_other_build, dry_run=args.dry_run,
                    progress=not args.quiet, client=client, min_batch=args.min_batch,
                    max_batch=args.max_batch)
            if not args.quiet:
                where = f"Dask ({args.dask})" if client is not None else f"{args.jobs} thread(s)"
                print(f"scout experiment: {s['jobs_total']} jobs, {s['already_done']} already "
                      f"done, ran {s['ran']} episodes ({s['failed']} failed) in "
                      f"{s['wall_s']:.2f} s, {s['episodes_per_s']:.1f} episodes/s on {where} "
                      f"into {args.db}", file=sys.stderr)
        else:
            samples = generate_dataset(args.design, args.out, client, quick=args.quick,
                                       progress=not args.quiet,
                                       maps_per_task=args.maps_per_task)
            if not args.quiet:
                print(f"dataset: design {args.design}: {samples} samples into {args.out}",
                      file=sys.stderr)
    except (ValueError, _scout.Error, ImportError, OSError) as e:
        print(f"error: {e}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print("interrupted: the rows stored so far stay; run again to resume", file=sys.stderr)
        return 130
    finally:
        if client is not None:
            distributed.close(client)
    return 0


if __name__ == "__main__":
    sys.exit(main())
