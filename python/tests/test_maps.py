"""Maps through numpy: generators, readers and writers round-trip, and bad
arrays are refused with a ValueError that says what was expected."""

import numpy as np
import pytest

import scout
from conftest import run_cli


@pytest.mark.parametrize("generator", ["rectangles", "rooms", "maze", "floorplan"])
def test_generate_matches_the_cli_and_round_trips_through_every_format(generator, tmp_path, scout_exe):
    grid = scout.generate(generator, size=40, seed=7)
    assert grid.dtype == np.uint8 and grid.shape == (40, 40)
    assert set(np.unique(grid)) <= {scout.FREE, scout.OCCUPIED}
    assert (grid == scout.FREE).any() and (grid == scout.OCCUPIED).any()
    # The CLI's map of the same generator and seed is the same map.
    cli_path = tmp_path / "cli.map"
    run_cli(scout_exe, "map", "generate", "--generator", generator, "--size", 40, "--seed", 7,
            "--out", cli_path)
    np.testing.assert_array_equal(scout.read_map(cli_path), grid)
    for ext in ("map", "yaml", "png", "pgm"):
        path = tmp_path / f"m.{ext}"
        scout.write_map(path, grid)
        np.testing.assert_array_equal(scout.read_map(path), grid, err_msg=ext)


def test_generator_parameters_change_the_map_and_seeds_are_deterministic():
    a = scout.generate("rectangles", size=30, seed=3, density=0.1)
    b = scout.generate("rectangles", size=30, seed=3, density=0.4)
    assert (a == scout.OCCUPIED).sum() < (b == scout.OCCUPIED).sum()
    np.testing.assert_array_equal(a, scout.generate("rectangles", size=30, seed=3, density=0.1))
    r = scout.generate("rooms", width=40, height=24, seed=2)
    assert r.shape == (24, 40)
    bare = scout.generate("floorplan", size=60, seed=5, furniture=0.0)
    furnished = scout.generate("floorplan", size=60, seed=5, furniture=0.3)
    assert (bare == scout.OCCUPIED).sum() < (furnished == scout.OCCUPIED).sum()
    with pytest.raises(ValueError, match="notches"):
        scout.generate("floorplan", size=60, fp_notches=99)


def test_unknown_cells_survive_yaml_only(tmp_path):
    grid = np.full((5, 6), scout.FREE, np.uint8)
    grid[1, 2] = scout.OCCUPIED
    grid[3, 4] = scout.UNKNOWN
    scout.write_map(tmp_path / "u.yaml", grid)
    np.testing.assert_array_equal(scout.read_map(tmp_path / "u.yaml"), grid)
    scout.write_map(tmp_path / "u.map", grid)
    back = scout.read_map(tmp_path / "u.map")
    assert back[3, 4] == scout.OCCUPIED and back[1, 2] == scout.OCCUPIED


@pytest.mark.parametrize(
    "bad, expected",
    [
        (np.ones((4, 4), np.int64), "numpy.uint8"),
        (np.ones((4, 4), bool), "dtype bool"),
        (np.ones((2, 4, 4), np.uint8), "shape (2, 4, 4)"),
        (np.ones((0, 4), np.uint8), "shape (0, 4)"),
        (np.full((3, 3), 7, np.uint8), "got 7 at row 0, column 0"),
        ([[1, 1], [1, 1]], "numpy.uint8 array"),
    ],
)
def test_bad_arrays_are_refused_with_what_was_expected(bad, expected, tmp_path):
    with pytest.raises(ValueError) as e:
        scout.write_map(tmp_path / "x.map", bad)
    assert expected in str(e.value)
    with pytest.raises(ValueError) as e:
        scout.run_episode(bad)
    assert expected in str(e.value)


def test_non_contiguous_arrays_are_read_correctly(tmp_path):
    grid = scout.generate("maze", size=21, seed=1)
    view = grid.T  # a transposed view: not C-contiguous
    scout.write_map(tmp_path / "t.map", view)
    np.testing.assert_array_equal(scout.read_map(tmp_path / "t.map"), grid.T)


def test_bad_files_name_the_file_and_line(tmp_path):
    path = tmp_path / "broken.map"
    path.write_text("type octile\nheight 2\nwidth 3\nmap\n...\n.x.\n")
    with pytest.raises(scout.ParseError) as e:
        scout.read_map(path)
    assert isinstance(e.value, ValueError)
    assert str(e.value).startswith(f"{path}:6:")
    assert e.value.file == str(path) and e.value.line == 6
    with pytest.raises(scout.ParseError) as e:
        scout.read_map(tmp_path / "missing.png")
    assert "missing.png" in str(e.value)


def test_bad_generator_parameters_raise_value_error():
    with pytest.raises(ValueError, match="density_max"):
        scout.generate("rectangles", size=20, density_max=0.95)
    with pytest.raises(ValueError, match="generator"):
        scout.generate("caves")


def test_dungeon_maps_read_with_their_rule_start_and_downsampling():
    import os
    path = os.path.join(os.path.dirname(__file__), "..", "..", "..", "shared", "data", "dungeon",
                        "train", "1.png")
    full = scout.read_map(path)
    assert full.shape == (480, 640)
    assert scout.marked_start(path) == (447, 263)  # the 128th pixel of the marker block
    assert full[263, 447] == scout.FREE
    quarter = scout.read_map(path, downsample=4)
    assert quarter.shape == (120, 160)
    x, y = scout.marked_start(path, downsample=4)
    assert quarter[y, x] == scout.FREE
    assert scout.marked_start(path, image_rule="plain") is None
    with pytest.raises(ValueError, match="image_rule"):
        scout.read_map(path, image_rule="ariadne")
    with pytest.raises(ValueError, match="downsample"):
        scout.read_map(path, downsample=0)
