"""ExplorationEnv and VectorEnv: an episode driven by the planner's own best
candidate is run_episode's; VectorEnv episodes depend on their seed only."""

import numpy as np
import pytest

import scout
from scout.env import CANDIDATE_FEATURES


def drive_best(env, seed):
    obs, info = env.reset(seed=seed)
    total = 0.0
    steps = 0
    while True:
        obs, reward, terminated, truncated, info = env.step(info["best"])
        total += reward
        steps += 1
        if terminated or truncated:
            return env.trajectory, total, info, terminated, truncated


@pytest.mark.parametrize(
    "kwargs",
    [
        dict(planner="paper"),
        dict(planner="paper", no_model=True),
        dict(planner="cost-utility", replan="receding"),
        dict(planner="nearest", connectivity=8),
        dict(planner="max-gain", sensor="circle", radius=4, occlusion=True),
        dict(planner="paper", max_steps=60),
    ],
)
def test_best_candidate_episode_is_run_episode(kwargs):
    for seed in (1, 2):
        env = scout.ExplorationEnv(size=40, **kwargs)
        traj, ret, info, terminated, truncated = drive_best(env, seed)
        rec = scout.run_episode(scout.generate(size=40, seed=seed), seed=seed, **kwargs)
        np.testing.assert_array_equal(traj, rec.trajectory)
        assert ret == -rec.steps  # default reward: minus the steps taken
        assert info["steps"] == rec.steps and info["decisions"] == rec.decisions
        assert terminated == rec.success and truncated == (not rec.success)


def test_fixed_grid_and_given_start():
    grid = scout.generate("rooms", size=30, seed=4)
    start = tuple(int(v) for v in np.argwhere(grid == scout.FREE)[5][::-1])
    env = scout.ExplorationEnv(grid, start=start, planner="cost-utility")
    traj, _, _, _, _ = drive_best(env, 9)
    rec = scout.run_episode(grid, start=start, planner="cost-utility", seed=9)
    np.testing.assert_array_equal(traj, rec.trajectory)
    assert tuple(traj[0]) == start


def test_observations_spaces_and_copies():
    env = scout.ExplorationEnv(size=30, planner="cost-utility")
    assert env.max_candidates == 15
    obs, info = env.reset(seed=3)
    assert obs["mask"].shape == (30, 30) and obs["mask"].dtype == np.uint8
    assert obs["map"].shape == (30, 30) and set(np.unique(obs["map"])) <= {0, 1, 2}
    np.testing.assert_array_equal(obs["mask"] == 1, obs["map"] != scout.UNKNOWN)
    assert obs["agent"].dtype == np.int32 and obs["map"][obs["agent"][1], obs["agent"][0]] == scout.FREE
    c = obs["candidates"]
    assert c.shape == (15, len(CANDIDATE_FEATURES)) and c.dtype == np.float32
    n = info["candidates"]
    assert 1 <= n <= 15
    reachable = c[:, CANDIDATE_FEATURES.index("reachable")]
    assert np.all(reachable[:n] == 1) and np.all(c[n:] == 0)
    # The planner's best is the highest score (ties to the earlier row).
    score = c[:n, CANDIDATE_FEATURES.index("score")]
    assert info["best"] == int(np.argmax(score))
    # Path steps reach at least the Manhattan distance to the point.
    xy = c[:n, :2]
    manhattan = np.abs(xy - obs["agent"]).sum(axis=1)
    assert np.all(c[:n, CANDIDATE_FEATURES.index("path_steps")] >= manhattan)
    before = obs["mask"].copy()
    obs2, *_ = env.step(info["best"])
    np.testing.assert_array_equal(obs["mask"], before)  # the old observation is untouched
    assert obs2["mask"].sum() > before.sum()


def test_other_choices_change_the_episode_and_invalid_actions_cost_a_step():
    env = scout.ExplorationEnv(size=30, planner="paper", no_model=True)
    obs, info = env.reset(seed=5)
    worst = int(np.argmin(obs["candidates"][: info["candidates"], 8]))
    obs, reward, *_ , info2 = env.step(worst)
    assert reward < 0 and info2["steps_taken"] == -reward
    obs, reward, terminated, truncated, info3 = env.step(99)  # no such row
    assert info3["invalid_action"] and reward == -1 and info3["steps"] == info2["steps"]


def test_target_actions_and_coverage_reward():
    env = scout.ExplorationEnv(size=30, planner="cost-utility", action="target",
                               reward="coverage", step_cost=0.5)
    obs, info = env.reset(seed=2)
    agent = obs["agent"]
    target = obs["candidates"][info["best"], :2].astype(int)
    covered = info["covered"]
    obs, reward, terminated, truncated, info = env.step(target)
    assert not info["invalid_action"]
    assert reward == pytest.approx(info["covered"] - covered - 0.5 * info["steps_taken"])
    # Walking onto a known wall is refused.
    walls = np.argwhere(obs["map"] == scout.OCCUPIED)
    if len(walls):
        _, reward, _, _, info = env.step((int(walls[0][1]), int(walls[0][0])))
        assert info["invalid_action"] and reward == pytest.approx(-0.5)
    with pytest.raises(ValueError, match="action"):
        scout.ExplorationEnv(size=20, action="teleport")
    with pytest.raises(ValueError, match="reward"):
        scout.ExplorationEnv(size=20, reward="joy")
    with pytest.raises(ValueError, match="sensor radius"):
        scout.ExplorationEnv(size=20, radius=0)


def test_step_after_the_end_and_before_reset_raise():
    env = scout.ExplorationEnv(size=16, planner="nearest")
    with pytest.raises(RuntimeError):
        env.step(0)
    drive_best(env, 1)
    with pytest.raises(RuntimeError, match="reset"):
        env.step(0)


def run_vector(k, episodes, threads=0, **kwargs):
    """Per seed: (steps, trajectory bytes) of the first `episodes` finished episodes."""
    venv = scout.VectorEnv(k, seed=10, threads=threads, size=30, **kwargs)
    obs, infos = venv.reset()
    done = {}
    while len(done) < episodes:
        obs, reward, terminated, truncated, infos = venv.step(infos["best"])
        for f in infos["final_info"]:
            if f is not None:
                done[f["seed"]] = (f["steps"], f["trajectory"].tobytes())
    return done


def test_vector_env_results_do_not_depend_on_k_or_threads():
    one = run_vector(1, 6, planner="cost-utility")
    assert sorted(one) == list(range(10, 16))
    for k, threads in ((2, 2), (3, 1), (4, 4), (8, 2)):
        many = run_vector(k, 6, threads=threads, planner="cost-utility")
        for seed, value in one.items():
            if seed in many:
                assert many[seed] == value, (k, threads, seed)
        assert len(set(one) & set(many)) >= 3
    # And they are run_episode's episodes.
    rec = scout.run_episode(scout.generate(size=30, seed=12), seed=12, planner="cost-utility")
    assert one[12] == (rec.steps, rec.trajectory.tobytes())


def test_vector_env_shapes_and_bad_actions():
    venv = scout.VectorEnv(3, size=24, planner="nearest")
    obs, infos = venv.reset(seed=1)
    assert obs["mask"].shape == (3, 24, 24) and obs["candidates"].shape == (3, 1, 9)
    assert list(infos["seed"]) == [1, 2, 3]
    with pytest.raises(ValueError, match="num_envs"):
        venv.step([0, 0])
    obs, reward, terminated, truncated, infos = venv.step([0, 0, 0])
    assert reward.shape == (3,) and np.all(reward < 0)
