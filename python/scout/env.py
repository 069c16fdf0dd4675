"""Gymnasium-style exploration environments.

``ExplorationEnv`` runs one episode action by action; ``VectorEnv`` steps K
of them in C++ threads with the GIL released. With ``gymnasium`` importable,
ExplorationEnv is a ``gymnasium.Env`` with proper spaces; without it the
class has the same methods and ``spaces`` is None.

Observations (dict of numpy arrays, fresh copies every step, so they stay
valid):

* ``mask``: uint8 (H, W), 1 where explored;
* ``map``: uint8 (H, W), the belief: 0 unknown, 1 free, 2 occupied;
* ``agent``: int32 (2,), the agent's cell (x, y);
* ``candidates``: float32 (N, 9), the decision's evaluated frontier points,
  one row each, columns ``CANDIDATE_FEATURES``: x, y [cells], h1 (cells newly
  explored along the path [cells]), h2 (path length [steps], octile when
  8-connected), h3, h4 (pocket filter, 0/1), path_steps [steps], reachable
  (1; 0 marks a padding row), score (the planner's H). N is ``max_candidates``
  (default the planner's N; 1 for "nearest").

Actions: ``action="candidate"`` (default): an index into the candidate rows
(``gymnasium.spaces.Discrete(N)``); the agent follows that candidate's path
as the planner would. ``action="target"``: a cell (x, y) (MultiDiscrete
[W, H]); the agent walks a shortest path on its belief (unknown as free).
An impossible action (a padding row, an unreachable or occupied target)
moves nothing, costs one step of reward and sets ``info["invalid_action"]``.

Rewards: ``reward="steps"`` (default): minus the steps taken, so an episode's
return is minus its length [steps]; ``reward="coverage"``: newly covered
cells of C minus ``step_cost`` per step.

``terminated``: coverage complete (or no frontier left to reach);
``truncated``: the step cap (``max_steps``, default 20 W H) reached.

``info``: seed, best (the row the planner itself would choose), candidates
(rows in use), steps, steps_taken, decisions, covered, coverable, coverage,
invalid_action, success, failure.
"""

import numpy as np

from . import _scout

CANDIDATE_FEATURES = ("x", "y", "h1", "h2", "h3", "h4", "path_steps", "reachable", "score")

try:  # optional: gymnasium is not a Debian package
    import gymnasium as _gym
    from gymnasium import spaces as _spaces
except ImportError:  # pragma: no cover - depends on the machine
    _gym = None
    _spaces = None

_Base = _gym.Env if _gym is not None else object


def _wrap_model(params):
    if "model" in params:
        from . import _h3_model

        params["model"] = _h3_model(params["model"])
    return params


def _observation_space(width, height, n, batch=None):
    if _spaces is None:
        return None
    lead = () if batch is None else (batch,)
    big = np.finfo(np.float32).max
    return _spaces.Dict(
        {
            "mask": _spaces.Box(0, 1, lead + (height, width), np.uint8),
            "map": _spaces.Box(0, 2, lead + (height, width), np.uint8),
            "agent": _spaces.Box(0, max(width, height) - 1, lead + (2,), np.int32),
            "candidates": _spaces.Box(-big, big, lead + (n, len(CANDIDATE_FEATURES)), np.float32),
        }
    )


class ExplorationEnv(_Base):
    """One exploration episode as an environment.

    ExplorationEnv(grid=None, start=None, planner="paper", *, generator="rectangles",
    size=50, action="candidate", reward="steps", step_cost=1.0,
    max_candidates=None, **params)

    grid: a fixed map (uint8 (H, W)); without one, every reset(seed=s) generates
    the map of seed s with ``generator`` / ``size`` and its parameters (as
    scout.generate). The seed also draws the start (unless ``start``) and
    seeds the frontier sampling, so reset(seed=s) followed by always taking
    ``info["best"]`` reproduces ``run_episode(grid, seed=s, ...)``.
    params: run_episode's planner, sensor and motion keywords.
    """

    metadata = {"render_modes": []}

    def __init__(self, grid=None, start=None, planner="paper", **params):
        self._core = _scout._EnvCore(grid, start, planner, **_wrap_model(params))
        self._seed = None
        w, h, n = self._core.width, self._core.height, self._core.max_candidates
        self.observation_space = _observation_space(w, h, n)
        if _spaces is None:
            self.action_space = None
        elif self._core.target_actions:
            self.action_space = _spaces.MultiDiscrete([w, h])
        else:
            self.action_space = _spaces.Discrete(n)

    @property
    def max_candidates(self):
        """Rows of the candidate table: the number of discrete actions N."""
        return self._core.max_candidates

    @property
    def cpp_time_s(self):
        """Time spent inside C++ reset/step calls [s], summed over the env's life."""
        return self._core.cpp_time_s

    @property
    def decision_time_s(self):
        """Time inside the planner's decisions in the current episode [s]."""
        return self._core.decision_time_s

    @property
    def trajectory(self):
        """The current episode's agent cells, int32 (steps + 1, 2), columns x, y."""
        return self._core.trajectory

    def reset(self, *, seed=None, options=None):
        """Starts the episode of ``seed`` (default: the previous seed + 1, first 1).
        Returns (obs, info)."""
        if seed is None:
            seed = 1 if self._seed is None else self._seed + 1
        self._seed = int(seed)
        return self._core.reset_result(self._seed)

    def step(self, action):
        """Acts; returns (obs, reward, terminated, truncated, info)."""
        return self._core.step_result(action)

    def close(self):
        pass


class VectorEnv:
    """K ExplorationEnvs stepped together in C++ threads (GIL released).

    VectorEnv(num_envs, seed=1, threads=0, grid=None, start=None, planner="paper",
    **params) with ExplorationEnv's keywords. Environment i plays the seeds
    seed + i, seed + i + K, seed + i + 2K, ...: when one ends it is reset to
    its next seed at once (auto-reset), and step() reports the finished
    episode in ``infos["final_info"][i]`` (a dict with its info, reward,
    terminated, truncated and trajectory). An episode depends only on its seed,
    never on K or the thread count (threads=0: one per core, at most K).

    Observations are ExplorationEnv's, stacked: mask (K, H, W), ...,
    candidates (K, N, 9). Actions: int array (K,) of candidate rows, or
    (K, 2) target cells.
    """

    def __init__(self, num_envs, seed=1, threads=0, grid=None, start=None, planner="paper",
                 **params):
        self._core = _scout._VectorCore(num_envs, seed, threads, grid, start, planner,
                                        **_wrap_model(params))
        self._seed = seed
        self.num_envs = num_envs
        w, h, n = self._core.width, self._core.height, self._core.max_candidates
        self.single_observation_space = _observation_space(w, h, n)
        self.observation_space = _observation_space(w, h, n, num_envs)
        if _spaces is None:
            self.single_action_space = None
        elif self._core.target_actions:
            self.single_action_space = _spaces.MultiDiscrete([w, h])
        else:
            self.single_action_space = _spaces.Discrete(n)

    @property
    def cpp_time_s(self):
        """Time spent inside C++ by all environments [s], summed."""
        return self._core.cpp_time_s

    def reset(self, *, seed=None, options=None):
        """Resets every environment (environment i to seed + i). Returns (obs, infos)."""
        if seed is not None:
            self._seed = int(seed)
        self._core.reset(self._seed)
        return self._core.observation(), self._core.infos()

    def step(self, actions):
        """Steps all K. Returns (obs, rewards (K,), terminated (K,), truncated (K,),
        infos) with infos['best'], ['candidates'], ['seed'], ['steps'] as (K,)
        arrays and infos['final_info'] a list of K dicts or None."""
        reward, terminated, truncated, final_info = self._core.step(np.asarray(actions))
        infos = self._core.infos()
        infos["final_info"] = final_info
        return self._core.observation(), reward, terminated, truncated, infos

    def close(self):
        pass
