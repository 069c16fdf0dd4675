"""Long calls release the GIL and stop on Ctrl-C (KeyboardInterrupt) within a
second."""

import os
import signal
import threading
import time

import pytest

import scout


def interrupt_after(seconds):
    timer = threading.Timer(seconds, lambda: os.kill(os.getpid(), signal.SIGINT))
    timer.start()
    return timer


def test_ctrl_c_stops_a_long_episode_within_a_second():
    # The reference evaluation on a 300 x 300 map takes far longer than 30 s.
    grid = scout.generate(size=300, seed=1)
    timer = interrupt_after(0.5)
    t0 = time.monotonic()
    with pytest.raises(KeyboardInterrupt):
        scout.run_episode(grid, seed=1, reference=True, no_model=True)
    elapsed = time.monotonic() - t0
    timer.join()
    assert elapsed < 0.5 + 1.0, elapsed


def test_the_gil_is_released_while_an_episode_runs():
    # Large enough that the episode takes a while however fast decisions get
    # (120 x 120 took under 50 ms after issue 25's speed work).
    grid = scout.generate(size=250, seed=2)
    ticks = []
    stop = threading.Event()

    def ticker():
        while not stop.is_set():
            ticks.append(time.monotonic())
            time.sleep(0.001)

    t = threading.Thread(target=ticker)
    t.start()
    t0 = time.monotonic()
    scout.run_episode(grid, seed=2, planner="cost-utility")
    elapsed = time.monotonic() - t0
    stop.set()
    t.join()
    # A thread that needs the GIL kept running during the episode.
    during = [x for x in ticks if t0 < x < t0 + elapsed]
    assert elapsed > 0.05 and len(during) > 10, (elapsed, len(during))


def test_ctrl_c_stops_an_experiment_and_keeps_what_was_stored(tmp_path):
    config = tmp_path / "long.toml"
    config.write_text(
        'name = "long"\nepisodes = 400\n[[map_sets]]\nname = "big"\ngenerator = "rectangles"\n'
        "size = 80\ncount = 1\nbase_seed = 1\n[[planners]]\nname = \"cu\"\n"
        'planner = "cost-utility"\n'
    )
    db = tmp_path / "long.db"
    timer = interrupt_after(1.0)
    t0 = time.monotonic()
    with pytest.raises(KeyboardInterrupt):
        scout.experiment.run(config, db=db, jobs=2)
    elapsed = time.monotonic() - t0
    timer.join()
    assert elapsed < 1.0 + 1.0, elapsed
    stored = scout.experiment.results(db)
    assert 0 < len(stored) < 400
