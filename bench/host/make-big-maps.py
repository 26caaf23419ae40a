#!/usr/bin/python3
"""Two large maps for timing the whole `topogrid` process (docs/benchmarks.md):

  real-SIZE.pgm  a bundled map (willow_garage by default) scaled to SIZE x SIZE by nearest
                 neighbour, so walls, doors and clutter keep their shapes at a larger scale;
  maze-SIZE.pgm  a maze of corridors CELL pixels apart (walls 2 px thick), every corridor
                 reachable: a dense skeleton, the graph step's worst realistic case.

Both are 8-bit P5 greymaps in map_server's colours (254 free, 0 occupied, 205 unknown).

  bench/host/make-big-maps.py OUT_DIR [--size 4000] [--map willow_garage] [--cell 16] [--seed 1]
"""
import argparse
import os
import random

import numpy as np

FREE, WALL = 254, 0


def read_pgm(path):
    with open(path, "rb") as f:
        data = f.read()
    tokens, pos = [], 0
    while len(tokens) < 4:
        while data[pos:pos + 1].isspace():
            pos += 1
        if data[pos:pos + 1] == b"#":
            pos = data.index(b"\n", pos)
            continue
        start = pos
        while not data[pos:pos + 1].isspace():
            pos += 1
        tokens.append(data[start:pos])
    w, h, maxval = int(tokens[1]), int(tokens[2]), int(tokens[3])
    assert tokens[0] == b"P5" and maxval < 256
    return np.frombuffer(data, np.uint8, w * h, pos + 1).reshape(h, w)


def write_pgm(path, img):
    with open(path, "wb") as f:
        f.write(b"P5\n%d %d\n255\n" % (img.shape[1], img.shape[0]))
        f.write(np.ascontiguousarray(img, np.uint8).tobytes())


def scaled(img, size):
    rows = (np.arange(size) * img.shape[0]) // size
    cols = (np.arange(size) * img.shape[1]) // size
    return img[rows][:, cols]


def maze(size, cell, seed):
    """Depth-first maze on a grid of cells; iterative, so any size works."""
    rng = random.Random(seed)
    n = (size - 2) // cell
    img = np.full((size, size), WALL, np.uint8)
    seen = np.zeros((n, n), bool)
    stack = [(0, 0)]
    seen[0, 0] = True

    def open_cell(cx, cy):
        img[1 + cy * cell + 1:1 + (cy + 1) * cell - 1, 1 + cx * cell + 1:1 + (cx + 1) * cell - 1] = FREE

    open_cell(0, 0)
    while stack:
        cx, cy = stack[-1]
        nxt = [(cx + dx, cy + dy) for dx, dy in ((1, 0), (-1, 0), (0, 1), (0, -1))
               if 0 <= cx + dx < n and 0 <= cy + dy < n and not seen[cy + dy, cx + dx]]
        if not nxt:
            stack.pop()
            continue
        nx, ny = rng.choice(nxt)
        seen[ny, nx] = True
        open_cell(nx, ny)
        # The wall between the two cells opens over the corridor's width.
        x0, x1 = sorted((cx, nx))
        y0, y1 = sorted((cy, ny))
        img[1 + y0 * cell + 1:1 + (y1 + 1) * cell - 1, 1 + x0 * cell + 1:1 + (x1 + 1) * cell - 1] = FREE
        stack.append((nx, ny))
    return img


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    ap = argparse.ArgumentParser()
    ap.add_argument("out_dir")
    ap.add_argument("--size", type=int, default=4000)
    ap.add_argument("--map", default="willow_garage")
    ap.add_argument("--cell", type=int, default=16)
    ap.add_argument("--seed", type=int, default=1)
    a = ap.parse_args()
    os.makedirs(a.out_dir, exist_ok=True)
    src = read_pgm(os.path.join(here, "..", "..", "tests", "data", "maps", a.map + ".pgm"))
    write_pgm(os.path.join(a.out_dir, "real-%d.pgm" % a.size), scaled(src, a.size))
    write_pgm(os.path.join(a.out_dir, "maze-%d.pgm" % a.size), maze(a.size, a.cell, a.seed))


if __name__ == "__main__":
    main()
