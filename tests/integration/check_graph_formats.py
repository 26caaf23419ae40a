#!/usr/bin/env python3
"""Loads the node-link JSON and GraphML that `topogrid` writes with networkx and checks them
against the project's graph JSON of the same run: same vertices, edges and attributes.

    check_graph_formats.py TOPOGRID MAP OUTDIR [topogrid options...]

Exits 77 (ctest: skipped) with a message when python3-networkx is not installed."""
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
    return a == b if not isinstance(a, float) else math.isclose(a, b, rel_tol=0, abs_tol=1e-12)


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
    graphs = {"node-link": load_node_link(nodelink), "GraphML": nx.read_graphml(graphml, node_type=int, force_multigraph=True)}
    node_keys = ["x", "y", "clearance_px", "degree"] + (["wx", "wy"] if ref["resolution"] else [])
    edge_keys = ["length_px", "min_clearance_px"]
    for name, g in graphs.items():
        assert g.is_multigraph() and not g.is_directed(), name
        assert g.number_of_nodes() == len(ref["vertices"]), (name, g.number_of_nodes())
        assert g.number_of_edges() == len(ref["edges"]), (name, g.number_of_edges())
        assert g.graph["width"] == ref["width"] and g.graph["status"] == ref["status"], (name, g.graph)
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
            for k in edge_keys:
                assert same(d[k], e[k]), (name, e["id"], k, d[k], e[k])
    print(f"networkx {nx.__version__}: node-link JSON and GraphML load with {len(ref['vertices'])} vertices, "
          f"{len(ref['edges'])} edges, {nx.number_connected_components(graphs['GraphML'])} components, "
          "attributes equal to the graph JSON")


if __name__ == "__main__":
    main()
