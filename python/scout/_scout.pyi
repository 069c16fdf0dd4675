"""Type stub of scout's C++ extension (scout._scout)."""

import os
from typing import Any, Callable, Optional, Sequence, Tuple, Union

import numpy as np
import numpy.typing as npt

PathLike = Union[str, "os.PathLike[str]"]
Grid = npt.NDArray[np.uint8]
H3Callable = Callable[[npt.NDArray[np.float32]], Any]

UNKNOWN: int
FREE: int
OCCUPIED: int

class Error(RuntimeError): ...

class ParseError(ValueError):
    file: str
    line: int

def generator_names() -> list[str]: ...
def planner_names() -> list[str]: ...
def generate(
    generator: str = "rectangles",
    *,
    size: int = 50,
    seed: int = 1,
    width: int = 0,
    height: int = 0,
    density: float = -1.0,
    density_min: float = -1.0,
    density_max: float = -1.0,
    max_obstacle: int = 7,
    min_room: int = 5,
    max_room: int = 14,
    door: int = 2,
    corridor: int = 2,
    wall: int = 1,
    loops: float = 0.0,
    fp_corridor: int = 2,
    fp_min_room: int = 4,
    fp_max_room: int = 12,
    fp_door: int = 2,
    fp_notches: int = 2,
    fp_notch_size: float = 0.35,
    furniture: float = 0.05,
) -> Grid: ...
def read_map(path: PathLike, *, image_rule: str = "auto", downsample: int = 1) -> Grid: ...
def marked_start(
    path: PathLike, *, image_rule: str = "auto", downsample: int = 1
) -> Optional[Tuple[int, int]]: ...
def write_map(path: PathLike, grid: Grid) -> None: ...

class EpisodeRecord:
    success: bool
    failure: str
    steps: int
    decisions: int
    replans: int
    fallbacks: int
    exhaustive_decisions: int
    expansions: int
    wall_time_s: float
    decision_time_s: float
    mean_decision_us: float
    reachable_cells: int
    coverable_cells: int
    coverage: float
    steps_to_90: Optional[int]
    steps_to_95: Optional[int]
    steps_to_99: Optional[int]
    steps_to_100: Optional[int]
    coverage_curve: npt.NDArray[np.uint32]
    trajectory: npt.NDArray[np.int32]
    parameters: dict[str, Any]
    def summary(self) -> dict[str, Any]: ...
    def write(
        self,
        out: PathLike,
        *,
        snapshots: str = "0,c25,c50,c75,end",
        overlay: bool = True,
        scale: int = 0,
        gif: bool = True,
        gif_every: int = 0,
    ) -> list[str]: ...

def run_episode(
    grid: Grid, start: Optional[Sequence[int]] = None, planner: str = "paper", seed: int = 1, **params: Any
) -> EpisodeRecord: ...

class _EnvCore:
    def __init__(self, grid: Optional[Grid] = None, start: Optional[Sequence[int]] = None,
                 planner: str = "paper", **params: Any) -> None: ...
    def reset(self, seed: int) -> None: ...
    def step(self, action: Any) -> None: ...
    def observation(self) -> dict[str, np.ndarray]: ...
    def info(self) -> dict[str, Any]: ...
    def step_result(self, action: Any) -> tuple[dict[str, np.ndarray], float, bool, bool, dict[str, Any]]: ...
    def reset_result(self, seed: int) -> tuple[dict[str, np.ndarray], dict[str, Any]]: ...
    reward: float
    terminated: bool
    truncated: bool
    width: int
    height: int
    max_candidates: int
    target_actions: bool
    cpp_time_s: float
    decision_time_s: float
    trajectory: npt.NDArray[np.int32]

class _VectorCore:
    def __init__(self, num_envs: int, seed: int = 1, threads: int = 0, grid: Optional[Grid] = None,
                 start: Optional[Sequence[int]] = None, planner: str = "paper", **params: Any) -> None: ...
    def reset(self, seed: int) -> None: ...
    def step(self, actions: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray, list[Optional[dict[str, Any]]]]: ...
    def observation(self) -> dict[str, np.ndarray]: ...
    def infos(self) -> dict[str, Any]: ...
    num_envs: int
    width: int
    height: int
    max_candidates: int
    target_actions: bool
    cpp_time_s: float

def _experiment_run(config_path: str, db: str, jobs: int = 1, extend: bool = False,
                    allow_other_build: bool = False, dry_run: bool = False,
                    progress: bool = False) -> dict[str, Any]: ...
def _read_results(db: str) -> tuple[dict[str, Any], list[str]]: ...
def _report_markdown(db: str, level: float = 0.95) -> str: ...
def paper_moments(per_map_means: Sequence[float]) -> tuple[float, float]: ...
def mean_interval(values: Sequence[float], level: float = 0.95) -> dict[str, float]: ...
def paired_improvement(baseline: Sequence[float], variant: Sequence[float],
                       level: float = 0.95) -> dict[str, float]: ...
def wilcoxon(differences: Sequence[float]) -> dict[str, Any]: ...

__version__: str

class _RunSession:
    def __init__(self, config_path: str, db: str, jobs: int = 1, extend: bool = False,
                 allow_other_build: bool = False, dry_run: bool = False) -> None: ...
    def todo(self) -> list[str]: ...
    def store(self, outcomes: bytes) -> int: ...
    fingerprint: str
    config_text: str
    config_name: str
    behaviour: dict[str, str]
    def summary(self) -> dict[str, Any]: ...
    def set_wall(self, wall_s: float) -> None: ...

class _JobWorker:
    def __init__(self, config_text: str, source_name: str, base_dir: str) -> None: ...
    def run(self, keys: list[str]) -> bytes: ...
    fingerprint: str
    behaviour: dict[str, str]

def _read_text(path: str) -> str: ...
def _design_rows(design_text: str, source_name: str, base_dir: str, quick: bool) -> list[str]: ...
def _design_pending(design_text: str, source_name: str, base_dir: str, quick: bool, row: int,
                    dir: str) -> list[int]: ...
def _design_map(design_text: str, source_name: str, base_dir: str, quick: bool, row: int, j: int,
                shards: str) -> int: ...
def _design_finish(design_text: str, source_name: str, base_dir: str, quick: bool,
                   out: str) -> int: ...
