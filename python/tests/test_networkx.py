"""networkx: shortest paths in metres on a ROS map, and the same graph as the command line's
node-link file."""

import json
import math

import networkx as nx
import numpy as np
import pytest

import topogrid
from conftest import MAPS, assert_rounds_to, output_decimals


@pytest.fixture(scope="module")
def depot():
    m = topogrid.load_map(MAPS / "nav2_depot.yaml")
    return m, topogrid.extract(m, 0.25)


def test_shortest_paths_are_in_metres(depot):
    m, g = depot
    nxg = g.to_networkx()
    res = m.resolution
    # The two vertices farthest apart in the world, joined by the shortest path.
    wx, wy = g.vertices.wx, g.vertices.wy
    component = max(nx.connected_components(nxg), key=len)
    ids = sorted(component)
    d2 = (wx[ids, None] - wx[None, ids]) ** 2 + (wy[ids, None] - wy[None, ids]) ** 2
    i, j = np.unravel_index(np.argmax(d2), d2.shape)
    s, t = ids[i], ids[j]
    path = nx.shortest_path(nxg, s, t, weight="weight")
    metres = nx.shortest_path_length(nxg, s, t, weight="weight")
    straight = math.hypot(wx[s] - wx[t], wy[s] - wy[t])
    # A path along corridors is at least the straight line, and not absurdly longer.
    assert straight > 10 and straight <= metres < 3 * straight
    # The weight is the edge length in metres: px length * resolution, edge by edge.
    along = 0.0
    for u, v in zip(path, path[1:]):
        data = nxg.get_edge_data(u, v)
        best = min(data.values(), key=lambda d: d["weight"]) if nxg.is_multigraph() else data
        assert best["weight"] == best["length_m"] == best["length_px"] * res
        along += best["weight"]
    assert along == pytest.approx(metres, rel=1e-12)
    # Each edge carries its polyline, in pixels and in metres.
    first = nxg.get_edge_data(path[0], path[1])
    first = next(iter(first.values())) if nxg.is_multigraph() else first
    assert len(first["pixels"]) >= 1
    assert first["polyline_m"].shape == first["polyline_px"].shape == (first["pixel_count"], 2)
    assert np.array_equal(first["polyline_m"], g.edges.world(first["id"]))


def test_nodes_and_edges_carry_the_jsons_attributes(depot):
    # Full precision in networkx, rounded in the JSON (README, "Outputs").
    m, g = depot
    nxg = g.to_networkx()
    doc = json.loads(g.to_json())
    res = m.resolution
    assert nxg.number_of_nodes() == len(doc["vertices"]) and nxg.number_of_edges() == len(doc["edges"])
    for jv in doc["vertices"]:
        n = nxg.nodes[jv["id"]]
        for key, value in jv.items():
            if key != "id":
                assert_rounds_to(n[key], value, output_decimals(key, res), key)
        assert n["pos"] == (n["wx"], n["wy"])
        assert n["degree"] == nxg.degree(jv["id"])
    assert nxg.graph["resolution"] == m.resolution and nxg.graph["status"] == "ok"
    assert nxg.graph["origin_px"] == tuple(doc["origin_px"])
    for je in doc["edges"]:
        d = nxg.edges[je["a"], je["b"], je["id"]] if nxg.is_multigraph() else nxg.edges[je["a"], je["b"]]
        for key, value in je.items():
            if key not in ("a", "b"):
                assert_rounds_to(d[key], value, output_decimals(key, res), key)


@pytest.mark.parametrize("name, radius", [("nav2_depot.yaml", "0.25"), ("intel_lab.pgm", "4")])
def test_the_graph_equals_the_command_lines_node_link_file(name, radius, cli):
    # Every attribute of the --nodelink file (graph, nodes, edges), with the file's value once
    # rounded as the file rounds it; in metres on a YAML map, in pixels on a plain image.
    m = topogrid.load_map(MAPS / name)
    ours = topogrid.extract(m, float(radius)).to_networkx()
    data = json.loads(cli.run(str(MAPS / name), "--robot-radius", radius, outputs=("nodelink",))["nodelink"])
    expected = nx.node_link_graph(data, link="edges")
    res = m.resolution
    assert expected.is_multigraph() and ours.number_of_nodes() == expected.number_of_nodes()
    assert ours.number_of_edges() == expected.number_of_edges() > 0
    assert expected.graph["weight_unit"] == ("px" if res is None else "m")
    for key, value in expected.graph.items():
        assert_rounds_to(ours.graph[key], value, output_decimals(key, res), f"graph {key}")
    for n, attrs in expected.nodes(data=True):
        for key, value in attrs.items():
            assert_rounds_to(ours.nodes[n][key], value, output_decimals(key, res), f"node {n} {key}")
    by_id = {d["id"]: (u, v, d) for u, v, d in ours.edges(data=True)}
    for u, v, d in expected.edges(data=True):
        ou, ov, od = by_id[d["id"]]
        assert {ou, ov} == {u, v}
        for key, value in d.items():
            assert_rounds_to(od[key], value, output_decimals(key, res), f"edge {d['id']} {key}")


def test_parallel_edges_make_a_multigraph_and_pixel_graphs_weigh_pixels():
    # A pillar in a room: two passages join the same two vertices around it, or a cycle.
    grid = np.zeros((60, 60), np.int8)
    grid[0, :] = grid[-1, :] = grid[:, 0] = grid[:, -1] = 100
    grid[25:35, 25:35] = 100
    g = topogrid.extract(grid, 2, origin=(10, 10))
    nxg = g.to_networkx()
    pairs = [tuple(sorted(p)) for p in zip(g.edges.a.tolist(), g.edges.b.tolist())]
    assert nxg.is_multigraph() == (len(set(pairs)) < len(pairs))
    assert g.counts["cycles"] >= 1 and nx.cycle_basis(nx.Graph(nxg)) or nxg.is_multigraph()
    for _, _, d in nxg.edges(data=True):
        assert d["weight"] == d["length_px"] and "length_m" not in d
    for _, n in nxg.nodes(data=True):
        assert n["pos"] == (n["x"], n["y"]) and "wx" not in n
