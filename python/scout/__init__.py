"""scout: frontier-based exploration of 2-D grid worlds, from Python.

Maps are numpy ``uint8`` arrays of shape ``(height, width)``, indexed
``grid[y, x]``, with the cell values

* ``scout.UNKNOWN`` = 0 (only in maps read from ROS files, and in beliefs),
* ``scout.FREE`` = 1,
* ``scout.OCCUPIED`` = 2.

Cells (start, trajectory rows, candidate points) are ``(x, y)`` [cells].

Everything heavy runs in C++ (scout's library) with the GIL released. Bad
parameters raise ``ValueError`` with the message ``scout run`` prints; bad
files raise ``scout.ParseError`` (a ``ValueError``) naming the file and line.
Arrays returned are copies: they stay valid and are never changed by later
calls.
"""

import sys as _sys

from . import _scout
from ._scout import (
    FREE,
    OCCUPIED,
    UNKNOWN,
    EpisodeRecord,
    Error,
    ParseError,
    generate,
    generator_names,
    marked_start,
    planner_names,
    read_map,
    write_map,
)
from .env import ExplorationEnv, VectorEnv
from . import distributed, experiment

__version__ = _scout.__version__

__all__ = [
    "FREE",
    "OCCUPIED",
    "UNKNOWN",
    "EpisodeRecord",
    "Error",
    "ExplorationEnv",
    "ParseError",
    "VectorEnv",
    "distributed",
    "experiment",
    "generate",
    "generator_names",
    "marked_start",
    "planner_names",
    "read_map",
    "run_episode",
    "write_map",
]


def _h3_model(model):
    """A torch.nn.Module becomes a numpy -> numpy callable (see torch_h3)."""
    torch = _sys.modules.get("torch")
    if torch is not None and isinstance(model, torch.nn.Module):
        from .torch_h3 import TorchH3

        return TorchH3(model)
    return model


def run_episode(grid, start=None, planner="paper", seed=1, **params):
    """Runs one episode exactly as ``scout run`` does and returns its record.

    grid: uint8 array (height, width), 1 free, 2 occupied (0 reads as occupied).
    start: (x, y) [cells]; default: the start-cell rule drawn from ``seed``.
    planner: "paper", "cost-utility", "max-gain", "nearest", "explore-lite",
        "bound", "rollout" or "learned".
    seed: the map seed of ``scout run``: it picks the start cell and, unless
        ``episode_seed`` is given, seeds the frontier sampling.

    Keywords are ``scout run``'s options: episode_seed, alpha, beta, gamma,
    delta (weights of H1 [cells], H2 [steps], H3, H4), N, k (frontier points
    per decision, of which the nearest k), H4's reading (filter_mask
    "current" | "temp" | "temp-without-point", filter_combine "any" | "all" |
    "count" | "fraction", filter_set "all" | "larger", filter_counts
    "explored" | "free", filter_compare "ge" | "gt", or all five at once as
    filter_reading, e.g. "temp.any.larger.explored.ge"), reference, radius [cells], sensor ("square" | "circle"), occlusion,
    connectivity (4 | 8), replan ("follow" | "receding"), max_steps [steps]
    (0: 20 W H), model, no_model, state_size [cells], the look-ahead planners'
    base, horizon [steps], rollout_seeds, samples, prior, budget_ms [ms],
    rollout_threads, explore-lite's potential_scale, gain_scale,
    min_frontier_size [m] and explore_resolution [m / cell], and the outputs: out
    (a folder for summary.json, trajectory.csv, PNG snapshots and the GIF),
    snapshots, overlay, scale [pixels per cell], gif, gif_every [steps].

    model: a model file (scout's or TorchScript), or H3 as a Python callable
    mapping a float32 array [n, 2, 50, 50] to n values, or a torch.nn.Module
    (called on torch.from_numpy(batch) under torch.no_grad()). With a model,
    "paper" defaults to gamma = 1. state_size: the window d [cells] the
    callable's states are cut with (default 40, the shipped model's).

    ``grid = scout.generate("rectangles", size=50, seed=1)`` then
    ``run_episode(grid, seed=1)`` equals ``scout run --size 50 --seed 1``.

    Releases the GIL while running; Ctrl-C raises KeyboardInterrupt.
    """
    if "model" in params:
        params["model"] = _h3_model(params["model"])
    return _scout.run_episode(grid, start, planner, seed, **params)
