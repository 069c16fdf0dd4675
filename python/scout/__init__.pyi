"""Type stub of the scout package."""

from typing import Any, Optional, Sequence

from . import experiment as experiment
from ._scout import (
    FREE as FREE,
    OCCUPIED as OCCUPIED,
    UNKNOWN as UNKNOWN,
    EpisodeRecord as EpisodeRecord,
    Error as Error,
    Grid,
    ParseError as ParseError,
    generate as generate,
    generator_names as generator_names,
    planner_names as planner_names,
    read_map as read_map,
    write_map as write_map,
)
from .env import ExplorationEnv as ExplorationEnv, VectorEnv as VectorEnv

def run_episode(
    grid: Grid,
    start: Optional[Sequence[int]] = None,
    planner: str = "paper",
    seed: int = 1,
    *,
    episode_seed: Optional[int] = None,
    alpha: Optional[float] = None,
    beta: Optional[float] = None,
    gamma: Optional[float] = None,
    delta: Optional[float] = None,
    N: int = 15,
    k: int = 12,
    filter_mask: str = "current",
    reference: bool = False,
    radius: int = 3,
    sensor: str = "square",
    occlusion: bool = False,
    connectivity: int = 4,
    replan: str = "follow",
    max_steps: int = 0,
    model: Any = None,
    no_model: bool = False,
    state_size: int = 0,
    base: str = "cost-utility",
    horizon: int = 0,
    rollout_seeds: int = 1,
    samples: int = 4,
    prior: str = "rectangles",
    budget_ms: float = 0.0,
    rollout_threads: int = 1,
    out: Optional[str] = None,
    snapshots: str = "0,c25,c50,c75,end",
    overlay: bool = True,
    scale: int = 0,
    gif: bool = True,
    gif_every: int = 0,
) -> EpisodeRecord: ...
