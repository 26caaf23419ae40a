"""docs/python.md's worked example: a ROS map, its graph, a shortest path, a picture.

    PYTHONPATH=build/python/python /usr/bin/python3 python/examples/worked_example.py [OUT.png]
"""

import sys

import matplotlib

matplotlib.use("Agg")  # no display needed
import matplotlib.pyplot as plt
import networkx as nx
import numpy as np

import topogrid

# 1. The map, read as `topogrid` reads it (YAML + PGM, map_server thresholds).
m = topogrid.load_map("tests/data/maps/aws_small_house.yaml")

# 2. The graph for a robot of radius 0.2 m (metres: the map has a resolution).
g = topogrid.extract(m, robot_radius=0.2)
print(g, f"{g.counts['cycles']} cycles")

# 3. A shortest path in metres between the vertices nearest two places of the house.
G = g.to_networkx()
v = g.vertices


def nearest_vertex(x, y):
    return int(np.argmin(np.hypot(v.wx - x, v.wy - y)))


start, goal = nearest_vertex(-4.0, -3.5), nearest_vertex(6.5, 2.5)
path = nx.shortest_path(G, start, goal, weight="weight")
metres = nx.shortest_path_length(G, start, goal, weight="weight")
print(f"path {start} -> {goal}: {len(path) - 1} edges, {metres:.2f} m")

# 4. The map with the graph and the path, in world coordinates (metres).
x0, y0, _ = m.origin
extent = (x0, x0 + m.width * m.resolution, y0, y0 + m.height * m.resolution)
grey = np.where(m.cells < 0, 0.75, 1.0 - m.cells / 100.0)  # unknown grey, occupied black
fig, ax = plt.subplots(figsize=(7, 7))
ax.imshow(grey, cmap="gray", vmin=0, vmax=1, extent=extent, interpolation="nearest")
for i in range(len(g.edges)):
    w = g.edges.world(i)
    ax.plot(w[:, 0], w[:, 1], color="tab:blue", lw=1.2)
for u, w_ in zip(path, path[1:]):
    data = G.get_edge_data(u, w_)
    best = min(data.values(), key=lambda d: d["weight"]) if G.is_multigraph() else data
    ax.plot(best["polyline_m"][:, 0], best["polyline_m"][:, 1], color="tab:red", lw=3)
ax.scatter(v.wx, v.wy, s=14, c=v.degree, cmap="viridis", zorder=3, label="vertices (colour: degree)")
ax.scatter(v.wx[[start, goal]], v.wy[[start, goal]], s=80, marker="*", color="tab:red", zorder=4)
ax.set_xlim(-7.5, 9)
ax.set_ylim(-7, 6.5)
ax.set_xlabel("x (m)")
ax.set_ylabel("y (m)")
ax.set_title(f"AWS small house, robot radius 0.2 m: {len(g.vertices)} vertices, {len(g.edges)} edges;\n"
             f"shortest path {metres:.2f} m (red)")
ax.legend(loc="lower left", fontsize=8)
fig.tight_layout()
out = sys.argv[1] if len(sys.argv) > 1 else "docs/img/python_worked_example.png"
fig.savefig(out, dpi=100)
print("wrote", out)
