"""The graph from Python is the command line's graph: the same JSON, the same numbers."""

import json

import numpy as np
import pytest

import topogrid
from conftest import MAPS, ROBOT_RADIUS_M, YAML_MAPS, assert_rounds_to, graph_lists, metre_decimals, output_decimals


@pytest.mark.parametrize("yaml", YAML_MAPS, ids=lambda p: p.stem)
def test_every_bundled_map_gives_the_command_lines_json(yaml, cli):
    expected = cli.json_text(str(yaml), "--robot-radius", str(ROBOT_RADIUS_M))
    g = topogrid.extract(topogrid.load_map(str(yaml)), ROBOT_RADIUS_M)
    assert g.to_json() == expected
    assert len(g.edges) > 0


@pytest.mark.parametrize("yaml", YAML_MAPS, ids=lambda p: p.stem)
def test_numpy_arrays_hold_the_jsons_values(yaml, cli):
    # The arrays keep full precision; the JSON rounds (README, "Outputs"): every JSON number is
    # the array's value rounded to the documented decimals, pixel positions and lengths exactly.
    doc = json.loads(cli.json_text(str(yaml), "--robot-radius", str(ROBOT_RADIUS_M)))
    g = topogrid.extract(topogrid.load_map(str(yaml)), ROBOT_RADIUS_M)
    v, e, res = g.vertices, g.edges, g.resolution
    assert res is not None and len(v) == len(doc["vertices"]) and len(e) == len(doc["edges"])
    vertex_keys = ("id", "x", "y", "clearance_px", "clearance_m", "degree", "wx", "wy")
    edge_keys = ("id", "a", "b", "length_px", "length_m", "min_clearance_px", "min_clearance_m")
    assert set(doc["vertices"][0]) == set(vertex_keys)
    assert set(doc["edges"][0]) == set(edge_keys) | {"pixels", "wx", "wy"}
    for name in vertex_keys:
        assert_rounds_to(getattr(v, name), [jv[name] for jv in doc["vertices"]], output_decimals(name, res), name)
    for name in edge_keys:
        assert_rounds_to(getattr(e, name), [je[name] for je in doc["edges"]], output_decimals(name, res), name)
    for arrays, key, name in ((v, "vertices", "x"), (v, "vertices", "y"), (e, "edges", "length_px")):
        # Multiples of 1/16 px: the JSON holds them exactly.
        assert getattr(arrays, name).tolist() == [j[name] for j in doc[key]], name
    md = metre_decimals(res)
    for i, je in enumerate(doc["edges"]):
        assert e.pixels(i).tolist() == je["pixels"]
        assert_rounds_to(e.world(i)[:, 0], je["wx"], md, f"edge {i} wx")
        assert_rounds_to(e.world(i)[:, 1], je["wy"], md, f"edge {i} wy")
    # The metre twins are the pixel values times the resolution, unrounded.
    assert np.array_equal(e.length_m, e.length_px * res)
    assert np.array_equal(v.clearance_m, v.clearance_px * res)
    assert np.array_equal(v.clearance_px, np.sqrt(np.rint(v.clearance_px**2)))  # roots of integers
    wx, wy = topogrid.load_map(str(yaml)).pixel_to_world(v.x, v.y)
    assert np.array_equal(v.wx, wx) and np.array_equal(v.wy, wy)


OPTION_CASES = {
    "origin": (dict(origin=(250, 240)), ["--origin", "250,240"]),
    "origin_world": (dict(origin_world=(0.3, -0.4)), ["--origin-world", "0.3,-0.4"]),
    "range_egvg": (dict(range=6.0, egvg=0.5), ["--range", "6.0", "--egvg", "0.5"]),
    "px": (dict(px=True, range=120), ["--px", "--range", "120"]),
    "unknown_keep": (dict(unknown="occupied", keep="all"), ["--unknown", "occupied", "--keep", "all"]),
    "largest": (dict(keep="largest"), ["--keep", "largest"]),
    "all_occupied": (dict(all_occupied=True), ["--all-occupied"]),
    "filters": (dict(median=3, smooth=5), ["--median", "3", "--smooth", "5"]),
    "leaves_paper": (dict(leaves="paper"), ["--leaves", "paper"]),
    "leaves_paper_merge": (dict(leaves="paper", merge=True), ["--leaves", "paper", "--merge"]),
    "leaves_robot_merge": (dict(leaves="robot", merge=True), ["--leaves", "robot", "--merge"]),
    "no_merge": (dict(merge=False), ["--no-merge"]),
}


@pytest.mark.parametrize("case", sorted(OPTION_CASES))
def test_keywords_are_the_command_lines_options(case, cli):
    kwargs, flags = OPTION_CASES[case]
    yaml = MAPS / "aws_small_house.yaml"
    radius = 4 if kwargs.get("px") else ROBOT_RADIUS_M
    expected = cli.json_text(str(yaml), "--robot-radius", str(radius), *flags)
    assert topogrid.extract(topogrid.load_map(yaml), radius, **kwargs).to_json() == expected


def test_an_array_with_a_resolution_is_the_yaml_map(cli):
    yaml = MAPS / "tb3_world.yaml"
    m = topogrid.load_map(yaml)
    expected = cli.json_text(str(yaml), "--robot-radius", "0.15")
    g = topogrid.extract(m.cells, 0.15, resolution=m.resolution, map_origin=m.origin)
    assert graph_lists(g.to_json()) == graph_lists(expected)


def test_a_plain_image_and_its_grey_array_are_the_command_lines_pgm(cli):
    pgm = MAPS / "intel_lab.pgm"
    expected = cli.json_text(str(pgm), "--robot-radius", "4")
    assert topogrid.extract(topogrid.load_map(pgm), 4).to_json() == expected
    grey = read_pgm(pgm)
    g = topogrid.extract(grey, 4)  # uint8: read as the command line reads the PGM
    assert graph_lists(g.to_json()) == graph_lists(expected)
    assert g.resolution is None and g.vertices.wx is None


def read_pgm(path):
    """The PGM as a uint8 array, decoded by Pillow (matplotlib's image reader), not by topogrid."""
    from PIL import Image

    grey = np.asarray(Image.open(path))
    assert grey.dtype == np.uint8 and grey.ndim == 2
    return grey


def test_vedm_is_the_command_lines_dump(cli):
    yaml = MAPS / "aws_small_house.yaml"
    dump = cli.run(str(yaml), "--robot-radius", "0.2", outputs=("vedm",))["vedm"]
    header_end = dump.index(b"\n", dump.index(b"\n") + 1) + 1
    assert dump[:header_end] == b"TGVEDM1\n500 500\n"
    expected = np.frombuffer(dump[header_end:], dtype="<i2").reshape(500, 500, 2)
    field = topogrid.vedm(topogrid.load_map(yaml), 0.2)
    assert field.dtype == np.int16 and field.shape == (500, 500, 2)
    assert np.array_equal(field, expected)
    g = topogrid.extract(topogrid.load_map(yaml), 0.2)
    assert np.array_equal(g.vedm(), field)
    none = (field == topogrid.NO_VECTOR).all(axis=2)
    assert np.array_equal(~none, g.reached | g.seeds)  # on this map every reached pixel has one
    assert (field[g.seeds] == 0).all()
