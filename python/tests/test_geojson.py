"""Graph.to_geojson(): the command line's --geojson bytes, and a file the Nav2 Route Server's loader
accepts (tests/host/nav2_route_check.py's rules); the checker itself refuses broken files."""

import copy
import json
import math
import sys

import numpy as np
import pytest

import topogrid
from conftest import MAPS, ROBOT_RADIUS_M, ROOT, YAML_MAPS, refusal

sys.path.insert(0, str(ROOT / "tests" / "host"))
import nav2_route_check  # noqa: E402


def vedm_bytes(g):
    field = g.vedm()
    return b"TGVEDM1\n%d %d\n" % (g.width, g.height) + field.astype("<i2").tobytes()


def s_bend(width=240, height=120):
    y, x = np.mgrid[0:height, 0:width]
    free = (np.abs(y - 60 - 35 * np.sin((x - 20) / 200 * 2 * math.pi)) <= 10) & (x >= 10) & (x <= 230)
    return np.where(free, np.int8(0), np.int8(100))


@pytest.mark.parametrize("yaml", YAML_MAPS, ids=lambda p: p.stem)
def test_the_file_is_the_command_lines(yaml, cli, tmp_path):
    g = topogrid.extract(topogrid.load_map(str(yaml)), ROBOT_RADIUS_M)
    for cost, extra in ((False, ()), (True, ("--geojson-cost",))):
        out = tmp_path / f"route{cost}.geojson"
        cli.run(str(yaml), "--robot-radius", str(ROBOT_RADIUS_M), "--geojson", str(out), *extra)
        assert g.to_geojson(cost=cost) == out.read_text()


@pytest.mark.parametrize("yaml", YAML_MAPS, ids=lambda p: p.stem)
def test_every_bundled_map_conforms(yaml):
    g = topogrid.extract(topogrid.load_map(str(yaml)), ROBOT_RADIUS_M, keep="all")
    n = nav2_route_check.check(g.to_geojson(), vedm_bytes(g), g.to_json())
    assert n["segments"] >= n["graph_edges"] and n["intermediate"] >= 0


def test_a_curved_corridor_gets_intermediate_nodes():
    g = topogrid.extract(s_bend(), 0.2, resolution=0.05, map_origin=(-2.0, -1.0))
    n = nav2_route_check.check(g.to_geojson(), vedm_bytes(g), g.to_json())
    assert n["intermediate"] >= 4  # one straight segment would cut through the bends' walls
    doc = json.loads(g.to_geojson(cost=True))
    edges = [f for f in doc["features"] if f["geometry"]["type"] == "LineString"]
    assert all(f["properties"]["cost"] == f["properties"]["metadata"]["length_m"] for f in edges)
    assert "cost" not in json.loads(g.to_geojson())["features"][-1]["properties"]


def test_a_grid_without_resolution_has_no_route():
    g = topogrid.extract(s_bend(), 4)
    e = refusal(g.to_geojson)
    assert e.status == "bad_argument" and "resolution" in str(e)


def broken(text, change):
    doc = json.loads(text)
    change(doc)
    return json.dumps(doc)


def test_the_checker_refuses_what_the_loader_refuses():
    g = topogrid.extract(s_bend(), 0.2, resolution=0.05)
    text, field, graph = g.to_geojson(), vedm_bytes(g), g.to_json()
    nav2_route_check.check(text, field, graph)
    nodes = lambda d: [f for f in d["features"] if f["geometry"]["type"] == "Point"]  # noqa: E731
    edges = lambda d: [f for f in d["features"] if f["geometry"]["type"] == "LineString"]  # noqa: E731

    def one_way(d):
        d["features"].remove(edges(d)[1])  # the way back of the first segment

    def chord(d):
        # The curved edge as one straight segment between its vertices: through the walls.
        ends = [f["properties"]["id"] for f in nodes(d) if not f["properties"]["metadata"]["intermediate"]]
        keep = [f for f in nodes(d) if not f["properties"]["metadata"]["intermediate"]]
        e = copy.deepcopy(edges(d)[0])
        e["properties"].update(startid=ends[0], endid=ends[1])
        back = copy.deepcopy(e)
        back["properties"].update(id=e["properties"]["id"] + 1, startid=ends[1], endid=ends[0])
        d["features"] = keep + [e, back]

    cases = {
        "used twice": lambda d: edges(d)[0]["properties"].update(id=0),
        "names no node": lambda d: edges(d)[0]["properties"].update(endid=10**6),
        "no unsigned integer": lambda d: nodes(d)[0]["properties"].update(id=-1),
        "one way only": one_way,
        "no number, bool or string": lambda d: edges(d)[0]["properties"]["metadata"].update(x=None),
        "array of non-primitives": lambda d: edges(d)[0]["properties"]["metadata"].update(x=[[1, 2]]),
        "clearance": chord,
        "without nodes or without edges": lambda d: d.update(features=nodes(d)),
    }
    for words, change in cases.items():
        with pytest.raises(nav2_route_check.Problem, match=words):
            nav2_route_check.check(broken(text, change), field, graph)
