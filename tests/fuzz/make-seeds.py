#!/usr/bin/env python3
"""Seed corpora for the fuzz targets, cut from the project's maps (tests/data/maps).

    make-seeds.py OUT_DIR     writes OUT_DIR/{core,graph,readers}/seed-*

core, graph: small crops of each map in the targets' input layout (fuzz_core.cpp,
fuzz_graph.cpp): option bytes, then one bit per pixel (occupied = the map's dark pixels).
readers: the first byte picks the reader (fuzz_readers.cpp), the rest is a small file:
PGM crops (binary and plain), the same crops as PNG, map_server YAML texts, raw grids, and
the PGM crops under every file kind and an odd name (reader 5).
"""
import os
import struct
import sys
import zlib

HERE = os.path.dirname(os.path.abspath(__file__))
MAPS = os.path.join(HERE, "..", "data", "maps")
sys.path.insert(0, os.path.join(HERE, "..", "target"))
from embed_map import read_pgm  # noqa: E402  (the firmware tests' PGM reader)


def crops(w, h, pixels, side):
    """Crops of side x side around a few places with both walls and free space."""
    out = []
    for fx, fy in ((0.5, 0.5), (0.3, 0.4), (0.7, 0.6)):
        x0 = max(0, min(w - side, int(w * fx) - side // 2))
        y0 = max(0, min(h - side, int(h * fy) - side // 2))
        cw, ch = min(side, w), min(side, h)
        rows = [pixels[(y0 + y) * w + x0:(y0 + y) * w + x0 + cw] for y in range(ch)]
        out.append((cw, ch, rows))
    return out


def free_origin(cw, ch, rows):
    """A free pixel near the crop's centre (the fuzzers take origin modulo the size)."""
    best = None
    for y in range(ch):
        for x in range(cw):
            if rows[y][x] > 250:
                d = (x - cw // 2) ** 2 + (y - ch // 2) ** 2
                if best is None or d < best[0]:
                    best = (d, x, y)
    return (best[1], best[2]) if best else (cw // 2, ch // 2)


def bit_grid(cw, ch, rows):
    bits = bytearray((cw * ch + 7) // 8)
    for y in range(ch):
        for x in range(cw):
            if rows[y][x] < 100:  # dark: occupied
                i = y * cw + x
                bits[i // 8] |= 1 << (i % 8)
    return bytes(bits)


def core_seed(cw, ch, rows, opt, rng, robot):
    ox, oy = free_origin(cw, ch, rows)
    # opt, width-1, height-1, threshold (log-odds) or nothing, origin, range, robot, egvg
    head = bytes([opt, cw - 1, ch - 1])
    if not opt & 0x02:
        head += bytes([0])
    head += bytes([ox, oy, rng, robot, 20])
    return head + bit_grid(cw, ch, rows)


def png_bytes(cw, ch, rows):
    raw = b"".join(b"\x00" + bytes(r) for r in rows)
    def chunk(kind, body):
        return struct.pack(">I", len(body)) + kind + body + struct.pack(">I", zlib.crc32(kind + body) & 0xFFFFFFFF)
    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", cw, ch, 8, 0, 0, 0, 0)) +
            chunk(b"IDAT", zlib.compress(raw)) + chunk(b"IEND", b""))


def main():
    out = sys.argv[1]
    for d in ("core", "graph", "readers"):
        os.makedirs(os.path.join(out, d), exist_ok=True)
    n = 0
    for name in sorted(os.listdir(MAPS)):
        if not name.endswith(".pgm"):
            continue
        w, h, pixels = read_pgm(os.path.join(MAPS, name))
        stem = name[:-4]
        for k, (cw, ch, rows) in enumerate(crops(w, h, pixels, 64)):
            for opt in (0x00, 0x02, 0x03, 0x0A):
                seed = core_seed(cw, ch, rows, opt, 40, 4)
                open(os.path.join(out, "core", f"seed-{stem}-{k}-{opt:02x}"), "wb").write(seed)
            for pools in (0, 1):  # graph: large pools, tiny pools
                seed = bytes([pools, 0]) + core_seed(cw, ch, rows, 0x02, 60, 4)
                open(os.path.join(out, "graph", f"seed-{stem}-{k}-{pools}"), "wb").write(seed)
            n += 1
        cw, ch, rows = crops(w, h, pixels, 24)[0]
        body = b"".join(bytes(r) for r in rows)
        files = {
            "pgm": b"\x00" + b"P5\n%d %d\n255\n" % (cw, ch) + body,
            "pgm-plain": b"\x00" + b"P2\n%d %d\n255\n" % (cw, ch) + b" ".join(b"%d" % v for v in body[:200]),
            "png": b"\x01" + png_bytes(cw, ch, rows),
            "yaml": b"\x02" + open(os.path.join(MAPS, stem + ".yaml"), "rb").read().replace(
                (stem + ".pgm").encode(), b"image.pgm"),
            "raw-occ": b"\x03" + bytes([cw, ch, 1]) + bytes(0 if v > 250 else 100 if v < 100 else 255 for v in body),
            "raw-lo16": b"\x04" + bytes([cw, ch, 1]) + body + body,
        }
        # Paths and file kinds (fuzz_readers.cpp, reader 5): each kind of file, a name that is
        # not UTF-8, directly and through a YAML.
        for k in range(8):
            for via_yaml in (0, 1):
                name = b"map \xff\xfe\n" if not via_yaml else b"map-1"
                files[f"kind{k}-{via_yaml}"] = bytes([5, k, 0, via_yaml, len(name)]) + name + files["pgm"][1:]
        for kind, data in files.items():
            open(os.path.join(out, "readers", f"seed-{stem}-{kind}"), "wb").write(data)
    print(f"seeds: {n} crops from {MAPS} into {out}")


if __name__ == "__main__":
    main()
