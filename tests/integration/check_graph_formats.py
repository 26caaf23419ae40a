#!/usr/bin/env python3
"""Loads the node-link JSON and GraphML that `topogrid` writes with networkx and checks them
against the project's graph JSON of the same run: same vertices, edges, attributes and
polylines, and networkx's weighted shortest paths (its default attribute name, `weight`) equal
to Dijkstra's over the graph JSON's edge lengths (length_m with a resolution, else length_px).

    check_graph_formats.py TOPOGRID MAP OUTDIR [topogrid options...]

Exits 77 (ctest: skipped) with a message when python3-networkx is not installed."""
import heapq
import json
import math
import os
import subprocess
import sys

try:
    import networkx as nx
    from networkx.readwrite import json_graph
except ImportError:
    print("SKIPPED: python3-networkx is not installed (apt-get install -y python3-networkx)")
    sys.exit(77)


def load_node_link(path):
    with open(path) as f:
        data = json.load(f)
    assert "edges" in data and "links" not in data, "node-link JSON must use the 'edges' key"
    try:  # networkx >= 3.4 names the key argument `edges`; older versions call it `link`
        return json_graph.node_link_graph(data, edges="edges")
    except TypeError:
        return json_graph.node_link_graph(data, link="edges")


def same(a, b):
    # Every format prints the same digits, so equal means equal.
    return a == b


def polyline(value):
    """[[x, y], ...] from node-link, "x,y x,y" from GraphML."""
    if isinstance(value, str):
        return [[float(c) for c in p.split(",")] for p in value.split()] if value else []
    return [[float(c) for c in p] for p in value]


def dijkstra(ref, source, weight_key):
    adjacency = {v["id"]: [] for v in ref["vertices"]}
    for e in ref["edges"]:
        adjacency[e["a"]].append((e["b"], e[weight_key]))
        adjacency[e["b"]].append((e["a"], e[weight_key]))
    dist = {source: 0.0}
    heap = [(0.0, source)]
    while heap:
        d, v = heapq.heappop(heap)
        if d > dist[v]:
            continue
        for w, length in adjacency[v]:
            if d + length < dist.get(w, math.inf):
                dist[w] = d + length
                heapq.heappush(heap, (d + length, w))
    return dist


def main():
    topogrid, map_path, outdir = sys.argv[1:4]
    os.makedirs(outdir, exist_ok=True)
    nodelink = os.path.join(outdir, "graph.nodelink.json")
    graphml = os.path.join(outdir, "graph.graphml")
    own = os.path.join(outdir, "graph.json")
    subprocess.run([topogrid, map_path, *sys.argv[4:], "--nodelink", nodelink, "--graphml", graphml,
                    "--json", own], check=True)
    with open(own) as f:
        ref = json.load(f)
    assert ref["version"] == 2, ref["version"]
    world = ref["resolution"] is not None
    graphs = {"node-link": load_node_link(nodelink),
              "GraphML": nx.read_graphml(graphml, node_type=int, force_multigraph=True)}
    node_keys = ["x", "y", "clearance_px", "degree"] + (["wx", "wy", "clearance_m"] if world else [])
    edge_keys = ["length_px", "min_clearance_px"] + (["length_m", "min_clearance_m"] if world else [])
    weight_key = "length_m" if world else "length_px"
    for name, g in graphs.items():
        assert g.is_multigraph() and not g.is_directed(), name
        assert g.number_of_nodes() == len(ref["vertices"]), (name, g.number_of_nodes())
        assert g.number_of_edges() == len(ref["edges"]), (name, g.number_of_edges())
        gg = g.graph
        assert gg["width"] == ref["width"] and gg["status"] == ref["status"], (name, gg)
        assert [gg["wavefront_origin_x_px"], gg["wavefront_origin_y_px"]] == ref["origin_px"], (name, gg)
        assert "origin_x" not in gg, (name, "the wavefront origin must be named as such")
        assert gg["weight_unit"] == ("m" if world else "px"), (name, gg)
        if world:
            assert [gg["map_origin_x"], gg["map_origin_y"], gg["map_origin_yaw"]] == ref["map"]["origin"], name
            assert gg["robot_radius_m"] == ref["params"]["robot_radius_m"], (name, gg)
        for v in ref["vertices"]:
            attrs = g.nodes[v["id"]]
            for k in node_keys:
                assert same(attrs[k], v[k]), (name, v["id"], k, attrs[k], v[k])
            assert g.degree(v["id"]) == v["degree"], (name, v["id"], g.degree(v["id"]))
        by_id = {d["id"]: (a, b, d) for a, b, d in g.edges(data=True)}
        for e in ref["edges"]:
            a, b, d = by_id[e["id"]]
            assert {a, b} == {e["a"], e["b"]}, (name, e["id"], a, b)
            assert d["pixel_count"] == len(e["pixels"]), (name, e["id"])
            assert same(d["weight"], e[weight_key]), (name, e["id"], d["weight"], e[weight_key])
            for k in edge_keys:
                assert same(d[k], e[k]), (name, e["id"], k, d[k], e[k])
            assert polyline(d["polyline_px"]) == e["pixels"], (name, e["id"], "polyline_px")
            if world:
                assert polyline(d["polyline_m"]) == [list(p) for p in zip(e["wx"], e["wy"])], (name, e["id"])
        # Weighted shortest paths from a few sources: networkx with its default `weight`
        # attribute against Dijkstra over the graph JSON's lengths. Hop counts would differ.
        sources = sorted({e["a"] for e in ref["edges"]})[:: max(1, len(ref["edges"]) // 8)][:8]
        assert sources, "the run must give edges to compare paths on"
        hops_differ = False
        for s in sources:
            expected = dijkstra(ref, s, weight_key)
            got = nx.single_source_dijkstra_path_length(g, s)  # weight="weight" by default
            assert set(got) == set(expected), (name, s)
            for t, d in expected.items():
                assert math.isclose(got[t], d, rel_tol=1e-12, abs_tol=1e-9), (name, s, t, got[t], d)
            hops = nx.single_source_shortest_path_length(g, s)
            hops_differ = hops_differ or any(not math.isclose(hops[t], expected[t]) for t in expected)
        assert hops_differ, (name, "weights equal to hop counts: the test would not see a missing weight")
    print(f"networkx {nx.__version__}: node-link JSON and GraphML load with {len(ref['vertices'])} vertices, "
          f"{len(ref['edges'])} edges, {nx.number_connected_components(graphs['GraphML'])} components, "
          f"attributes and polylines equal to the graph JSON, weighted shortest paths ({weight_key}) equal")


if __name__ == "__main__":
    main()
