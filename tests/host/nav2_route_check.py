#!/usr/bin/env python3
"""Conformance of `topogrid --geojson` with the Nav2 Route Server's GeoJSON loader (docs/ros.md).

Written from the loader's rules, not from the writer (port/host/src/route_geojson.cpp): the file
is parsed and every rule checked (a FeatureCollection; Point features are nodes, LineString and
MultiLineString features edges; unsigned integer ids, unique over nodes and edges; edges whose
startid and endid name nodes; optional cost a number and overridable a bool; metadata values
numbers, bools, strings, objects of those or arrays of primitives, never null nor an array of
arrays; at least one node and one edge); every passage is written both ways; every segment,
rasterized onto the map by sampling it every 1/64 px, keeps the robot's clearance in the run's
distance map (the --dump-vedm file): at least D, or the narrowest clearance of the chain pixels
it stands for where the graph's chain itself is narrower than that (docs/ros.md); and the route graph's connectivity (components,
cycle rank, the graph vertices' degrees) is the topogrid graph's (the --json file).

    nav2_route_check.py TOPOGRID [MAP_DIR]      runs every bundled map and synthetic curved
                                                 corridors, prints one line per case
check() is also imported by python/tests/test_geojson.py for Graph.to_geojson().
"""

import json
import math
import pathlib
import struct
import subprocess
import sys
import tempfile

UINT_MAX = 2**32 - 1


class Problem(AssertionError):
    pass


def need(ok, what):
    if not ok:
        raise Problem(what)


def is_uint(v):
    return isinstance(v, int) and not isinstance(v, bool) and 0 <= v <= UINT_MAX


def is_number(v):
    return isinstance(v, (int, float)) and not isinstance(v, bool) and math.isfinite(v)


def is_primitive(v):
    return is_number(v) or isinstance(v, (bool, str))


def check_metadata(meta, where):
    need(isinstance(meta, dict), f"{where}: metadata is not an object")
    for key, value in meta.items():
        if isinstance(value, dict):
            check_metadata(value, f"{where}.{key}")
        elif isinstance(value, list):
            need(all(is_primitive(x) for x in value), f"{where}.{key}: an array of non-primitives")
        else:
            need(is_primitive(value), f"{where}.{key}: {value!r} is no number, bool or string")


def read_vedm(data):
    """(width, height, list of (dx, dy) row-major) from a TGVEDM1 dump (docs/design.md)."""
    header_end = data.index(b"\n", data.index(b"\n") + 1) + 1
    magic, size = data[:header_end].decode().split("\n")[:2]
    need(magic == "TGVEDM1", "not a vEDM dump")
    w, h = map(int, size.split())
    values = struct.unpack(f"<{2 * w * h}h", data[header_end:])
    return w, h, values


def clearance2(vedm, x, y):
    w, h, values = vedm
    if x < 0 or y < 0 or x >= w or y >= h:
        return 0
    dx, dy = values[2 * (y * w + x)], values[2 * (y * w + x) + 1]
    if dx == -32768:
        return 0  # no vector: not reached
    return dx * dx + dy * dy


def sampled_pixels(x0, y0, x1, y1):
    steps = max(1, int(math.ceil(64 * math.hypot(x1 - x0, y1 - y0))))
    seen = set()
    for k in range(steps + 1):
        t = k / steps
        seen.add((int(math.floor(x0 + (x1 - x0) * t + 0.5)), int(math.floor(y0 + (y1 - y0) * t + 0.5))))
    return seen


def components(nodes, edges):
    parent = {n: n for n in nodes}

    def root(n):
        while parent[n] != n:
            parent[n] = parent[parent[n]]
            n = parent[n]
        return n

    for a, b in edges:
        parent[root(a)] = root(b)
    return len({root(n) for n in nodes})


def check(geojson_text, vedm_bytes, graph_json_text):
    """Raises Problem at the first broken rule; returns the case's numbers."""
    doc = json.loads(geojson_text)
    graph = json.loads(graph_json_text)
    need(isinstance(doc, dict) and doc.get("type") == "FeatureCollection", "not a FeatureCollection")
    features = doc.get("features")
    need(isinstance(features, list), "no features array")
    nodes, edges, ids = {}, [], set()
    for i, f in enumerate(features):
        need(isinstance(f, dict) and f.get("type") == "Feature", f"feature {i}: not a Feature")
        geometry, props = f.get("geometry"), f.get("properties")
        need(isinstance(geometry, dict) and isinstance(props, dict), f"feature {i}: geometry or properties missing")
        kind = geometry.get("type")
        need(kind in ("Point", "LineString", "MultiLineString"), f"feature {i}: geometry {kind!r} is neither")
        need(is_uint(props.get("id")), f"feature {i}: id {props.get('id')!r} is no unsigned integer")
        need(props["id"] not in ids, f"feature {i}: id {props['id']} used twice")
        ids.add(props["id"])
        if "metadata" in props:
            check_metadata(props["metadata"], f"feature {i}")
        if kind == "Point":
            c = geometry.get("coordinates")
            need(isinstance(c, list) and len(c) >= 2 and all(is_number(v) for v in c[:2]), f"node {i}: coordinates")
            need(isinstance(props.get("frame", "map"), str), f"node {i}: frame is no string")
            nodes[props["id"]] = (c[0], c[1], props.get("metadata", {}), props.get("frame", "map"))
        else:
            for key in ("startid", "endid"):
                need(is_uint(props.get(key)), f"edge {i}: {key} {props.get(key)!r} is no unsigned integer")
            need("cost" not in props or is_number(props["cost"]), f"edge {i}: cost is no number")
            need("overridable" not in props or isinstance(props["overridable"], bool), f"edge {i}: overridable")
            edges.append((props["startid"], props["endid"], props.get("metadata", {})))
    need(nodes and edges, "a file without nodes or without edges is refused")
    for s, e, _ in edges:
        need(s in nodes and e in nodes, f"edge {s}->{e} names no node")
        need(s != e, f"edge {s}->{e} goes nowhere")
    need({n[3] for n in nodes.values()} == {"map"}, "nodes not all in the map frame")

    # Both directions, and the undirected segments (each once).
    directed = {(s, e) for s, e, _ in edges}
    need(len(directed) == len(edges), "a directed edge written twice")
    need(all((e, s) in directed for s, e in directed), "a passage written one way only")
    segments = {}
    for s, e, meta in edges:
        segments.setdefault((min(s, e), max(s, e)), meta)

    # Clearance, on the run's distance map, in pixels (the map frame back to pixel centres).
    res = graph["resolution"]
    need(res is not None, "the graph JSON has no resolution")
    ox, oy, _ = graph["map"]["origin"]
    height = graph["height"]
    vedm = read_vedm(vedm_bytes)

    def to_px(node):
        return (node[0] - ox) / res - 0.5, height - (node[1] - oy) / res - 0.5

    d2 = graph["params"]["robot_radius_px"] ** 2  # D: a multiple of 1/2 px, exact
    margins, below = [], 0
    for (a, b), meta in segments.items():
        (x0, y0), (x1, y1) = to_px(nodes[a]), to_px(nodes[b])
        least = min(clearance2(vedm, x, y) for x, y in sampled_pixels(x0, y0, x1, y1))
        # The chain pixels the segment stands for: its ends located on the graph edge's chain
        # (0 = vertex a, n + 1 = vertex b, k = the k-th pixel).
        need("graph_edge" in meta, f"segment {a}-{b}: no graph_edge")
        e = graph["edges"][meta["graph_edge"]]
        chain = [tuple(p) for p in e["pixels"]]

        def chain_index(node_id):
            m = nodes[node_id][2]
            if m.get("graph_vertex") == e["a"]:
                return 0
            if m.get("graph_vertex") == e["b"]:
                return len(chain) + 1
            need(m.get("intermediate"), f"segment {a}-{b}: an end on no chain of edge {meta['graph_edge']}")
            x, y = to_px(nodes[node_id])
            return chain.index((round(x), round(y))) + 1

        i, j = sorted((chain_index(a), chain_index(b)))
        spanned = [clearance2(vedm, *chain[k - 1]) for k in range(max(i, 1), min(j, len(chain)) + 1)]
        floor2 = min([d2] + spanned)
        # Two consecutive points of the chain are joined whatever their clearance: nothing is between.
        need(least >= floor2 or j == i + 1,
             f"segment {a}-{b}: clearance {math.sqrt(least):.2f} px < {math.sqrt(floor2):.2f} px")
        if least >= d2:
            margins.append(math.sqrt(least) - math.sqrt(d2))
        else:
            below += 1

    # Connectivity: the route graph against the topogrid graph.
    gv, ge = len(graph["vertices"]), [(e["a"], e["b"]) for e in graph["edges"]]
    gc = components(range(gv), ge)
    rv, re_ = list(nodes), list(segments)
    rc = components(rv, re_)
    need(rc == gc, f"route components {rc} != graph components {gc}")
    need(len(re_) - len(rv) + rc == len(ge) - gv + gc, "route cycle rank differs from the graph's")
    degree = {n: 0 for n in nodes}
    for a, b in re_:
        degree[a] += 1
        degree[b] += 1
    vertex_nodes = {m[2]["graph_vertex"]: n for n, m in nodes.items() if "graph_vertex" in m[2]}
    need(sorted(vertex_nodes) == list(range(gv)), "not every graph vertex has its node")
    for v, n in vertex_nodes.items():
        need(degree[n] == graph["vertices"][v]["degree"], f"vertex {v}: degree {degree[n]} in the route")
    for n, m in nodes.items():
        need(isinstance(m[2].get("intermediate"), bool), f"node {n}: intermediate not said")
        need(m[2]["intermediate"] == ("graph_vertex" not in m[2]), f"node {n}: intermediate and graph_vertex")
        if m[2]["intermediate"]:
            need(degree[n] == 2, f"intermediate node {n}: degree {degree[n]}")
    return {
        "nodes": len(nodes),
        "intermediate": len(nodes) - gv,
        "segments": len(segments),
        "graph_edges": len(ge),
        "below_d": below,
        "min_margin_px": min(margins) if margins else None,
    }


def curved_maps(folder):
    """Synthetic maps with curved corridors (PGM + YAML at 0.05 m/px): a ring, an S bend, a spiral."""
    maps = []

    def save(name, w, h, free):
        rows = bytes(254 if free(x, y) else 0 for y in range(h) for x in range(w))
        pgm = folder / f"{name}.pgm"
        pgm.write_bytes(b"P5\n%d %d\n255\n" % (w, h) + rows)
        yaml = folder / f"{name}.yaml"
        yaml.write_text(f"image: {name}.pgm\nresolution: 0.05\norigin: [-2.0, -1.0, 0.0]\nnegate: 0\n"
                        "occupied_thresh: 0.65\nfree_thresh: 0.196\n")
        maps.append(yaml)

    save("ring", 160, 160, lambda x, y: 40 <= math.hypot(x - 80, y - 80) <= 62)
    save("s_bend", 240, 120, lambda x, y: abs(y - 60 - 35 * math.sin((x - 20) / 200 * 2 * math.pi)) <= 10
         and 10 <= x <= 230)
    save("spiral", 200, 200, lambda x, y: spiral_free(x - 100, y - 100))
    return maps


def spiral_free(x, y):
    r, a = math.hypot(x, y), math.atan2(y, x) % (2 * math.pi)
    # An Archimedean spiral corridor 14 px wide with 30 px between turns, out to r = 90.
    for turn in range(4):
        centre = 10 + 30 * (turn + a / (2 * math.pi))
        if abs(r - centre) <= 7 and centre <= 90:
            return True
    return False


def main():
    topogrid = sys.argv[1]
    root = pathlib.Path(__file__).resolve().parents[2]
    maps = sorted((root / "tests" / "data" / "maps").glob("*.yaml"))
    failures = 0
    with tempfile.TemporaryDirectory() as tmp:
        tmp = pathlib.Path(tmp)
        cases = [(m, "0.2") for m in maps] + [(m, "0.3") for m in maps[:3]] + [(m, "0.2") for m in curved_maps(tmp)]
        for yaml, radius in cases:
            out = {k: tmp / f"out.{k}" for k in ("geojson", "vedm", "json")}
            done = subprocess.run([topogrid, str(yaml), "-r", radius, "--keep", "all", "--geojson", str(out["geojson"]),
                                   "--dump-vedm", str(out["vedm"]), "-o", str(out["json"])],
                                  capture_output=True, text=True)
            name = f"{yaml.stem} -r {radius}"
            if done.returncode != 0:
                print(f"FAIL {name}: topogrid exit {done.returncode}: {done.stderr.strip()}")
                failures += 1
                continue
            try:
                n = check(out["geojson"].read_text(), out["vedm"].read_bytes(), out["json"].read_text())
            except Problem as p:
                print(f"FAIL {name}: {p}")
                failures += 1
                continue
            margin = "-" if n["min_margin_px"] is None else f"{n['min_margin_px']:.2f} px"
            print(f"ok   {name}: {n['graph_edges']} graph edges -> {n['segments']} segments, {n['nodes']} nodes "
                  f"({n['intermediate']} intermediate), {n['below_d']} under D, least margin over D {margin}")
    print(f"nav2_route_check: {len(cases)} cases, {failures} failed")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
