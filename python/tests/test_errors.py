"""Every error path: files -> OSError, bad arguments and refused runs -> StatusError (a
ValueError naming the core's status), wrong types -> TypeError."""

import numpy as np
import pytest

import topogrid
from conftest import MAPS, refusal


def test_a_missing_file_is_file_not_found(tmp_path):
    with pytest.raises(FileNotFoundError) as e:
        topogrid.load_map(tmp_path / "nope.yaml")
    assert "no such file" in str(e.value)


def test_a_yaml_whose_image_is_missing_is_file_not_found(tmp_path):
    yaml = tmp_path / "m.yaml"
    yaml.write_text("image: gone.pgm\nresolution: 0.05\norigin: [0, 0, 0]\n")
    with pytest.raises(FileNotFoundError, match="gone.pgm"):
        topogrid.load_map(yaml)


@pytest.mark.parametrize(
    "name, content",
    [
        ("broken.yaml", "image: [unclosed\n"),
        ("nores.yaml", "image: ../x.pgm\norigin: [0, 0, 0]\n"),
        ("bad.pgm", "P5 10 10\n"),
        ("noise.png", "not a png at all"),
    ],
)
def test_a_malformed_file_is_an_os_error(tmp_path, name, content):
    path = tmp_path / name
    path.write_text(content)
    with pytest.raises(OSError) as e:
        topogrid.load_map(path)
    assert not isinstance(e.value, FileNotFoundError) or name == "nores.yaml"
    assert str(path) in str(e.value)


def test_a_folder_is_an_os_error(tmp_path):
    with pytest.raises(OSError, match="directory"):
        topogrid.load_map(tmp_path)


def status_of(call):
    return refusal(call).status


def test_the_core_statuses_are_named(house):
    grid = np.zeros((20, 30), np.int8)
    wall = grid.copy()
    wall[:, 10] = 100
    cases = {
        "bad_robot_radius": [
            lambda: topogrid.extract(house, -0.2),
            lambda: topogrid.extract(house, 0.01),  # under one pixel
            lambda: topogrid.extract(grid, 40000),
        ],
        "bad_range": [lambda: topogrid.extract(house, 0.2, range=0), lambda: topogrid.extract(house, 0.2, range=-1)],
        "origin_outside": [lambda: topogrid.extract(grid, 1, origin=(30, 0)), lambda: topogrid.extract(grid, 1, origin=(-1, 3))],
        "origin_occupied": [
            lambda: topogrid.extract(wall, 1, origin=(10, 5)),
            lambda: topogrid.extract(np.full((5, 5), 100, np.int8), 1),  # no free pixel at all
        ],
        "zone_too_large": [lambda: topogrid.extract(house, 0.2, workspace="int8")],
        "bad_size": [lambda: topogrid.extract(np.zeros((1, 40000), np.int8), 1)],
        "bad_argument": [
            lambda: topogrid.extract(house, 0.2, origin=(1, 2), origin_world=(0.0, 0.0)),
            lambda: topogrid.extract(grid, 1, origin_world=(0.0, 0.0)),  # no world frame
            lambda: topogrid.extract(grid, 1, origin=(1.5, 2)),
            lambda: topogrid.extract(house, 0.2, egvg=0),
            lambda: topogrid.extract(house, 0.2, median=4),
            lambda: topogrid.extract(house, 0.2, unknown="maybe"),
            lambda: topogrid.extract(house, 0.2, keep="some"),
            lambda: topogrid.extract(house, 0.2, leaves="both"),
            lambda: topogrid.extract(house, 0.2, workspace="int32"),
            lambda: topogrid.extract(house, 0.2, resolution=0.05),  # a Map has its own
            lambda: topogrid.extract(grid, 1, resolution=-1.0),
            lambda: topogrid.extract(grid, 1, map_origin=(1.0, 2.0, 3.0, 4.0)),
            lambda: topogrid.extract(np.full((3, 3), 120, np.int16), 1),
        ],
    }
    for expected, calls in cases.items():
        for call in calls:
            assert status_of(call) == expected


def test_the_message_is_the_command_lines(house):
    with pytest.raises(topogrid.StatusError, match=r"aws_small_house.yaml: origin \(0, 0\) is an occupied pixel|"
                                                   r"aws_small_house.yaml: .*origin"):
        topogrid.extract(house, 0.2, origin=(0, 0), unknown="occupied")


def test_wrong_types_are_type_errors(house):
    with pytest.raises(TypeError):
        topogrid.extract(house, "0.2")
    with pytest.raises(TypeError):
        topogrid.extract(house, 0.2, merge="yes")
    with pytest.raises(TypeError):
        topogrid.extract(np.zeros((4, 4)), 1)  # float64
    with pytest.raises(TypeError):
        topogrid.extract(house, 0.2, range=None, egvg=[1])


def test_a_world_frame_is_needed_for_world_coordinates():
    g = topogrid.extract(np.zeros((20, 20), np.int8), 2, origin=(10, 10))
    assert g.resolution is None
    with pytest.raises(ValueError):
        g.edges.world(0)

