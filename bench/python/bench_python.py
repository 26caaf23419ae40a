#!/usr/bin/python3
"""The Python package's cost over the C++ pipeline, and scikit-image's skeletonize beside it.

    PYTHONPATH=build/python/python /usr/bin/python3 bench/python/bench_python.py [--repeats N] [--write-doc]

Grids: 1000 x 1000 crops of the three bundled maps that are that large (centred, cells
outside the map unknown), and the eight bundled maps whole. Each grid is an int8 numpy array
read in place; lengths in pixels: D = 4 px, origin and range the defaults (the free pixel
nearest the centre where the robot fits, r = min(w, h)), unknown cells free, int16 workspace.

  call       thread CPU time of topogrid.extract() as a Python caller sees it
             (time.thread_time_ns): the arguments, the command line's option parser, the
             pipeline, the numpy arrays of the Graph
  pipeline   thread CPU time of the C++ run_pipeline inside that same call (measured in the
             extension around it, with the GIL released)
  overhead   median over the calls of (call - pipeline) / pipeline
  skeletonize  skimage.morphology.skeletonize(free) on the same cells binarized by topogrid's
             rule (occupied above 50, unknown free), thread CPU time: a skeleton image, no
             distances, no graph

Thread CPU time, not wall time: the machine is shared, and wall time would count the time a
run waited for a core (both pipelines and skeletonize run on one thread). Every figure is a
median over --repeats runs after one warm-up run. Nothing is asserted.
--write-doc replaces the python-bench block of docs/benchmarks.md and writes
bench/python/results.csv.
"""

import argparse
import csv
import os
import pathlib
import platform
import statistics
import subprocess
import sys
import time

import numpy as np

import topogrid

ROOT = pathlib.Path(__file__).resolve().parents[2]
MAPS = ROOT / "tests" / "data" / "maps"
ROBOT_RADIUS_PX = 4
BEGIN, END = "<!-- python-bench begin -->", "<!-- python-bench end -->"


def crop(cells, side):
    """A side x side window centred on the map; outside the map is unknown (-1)."""
    out = np.full((side, side), -1, np.int8)
    h, w = cells.shape
    y0, x0 = (h - side) // 2, (w - side) // 2
    sy, sx = max(y0, 0), max(x0, 0)
    ey, ex = min(y0 + side, h), min(x0 + side, w)
    out[sy - y0 : ey - y0, sx - x0 : ex - x0] = cells[sy:ey, sx:ex]
    return out


def grids():
    maps = {p.stem: topogrid.load_map(p).cells.copy() for p in sorted(MAPS.glob("*.yaml"))}
    for name, cells in maps.items():
        if min(cells.shape) >= 1000:
            yield f"crop:{name}:1000", crop(cells, 1000)
    for name, cells in maps.items():
        yield f"map:{name}", cells


def time_extract(cells, repeats):
    topogrid.extract(cells, ROBOT_RADIUS_PX)  # warm-up
    calls, pipes, ratios = [], [], []
    g = None
    for _ in range(repeats):
        # The previous run's buffers are freed before the clock starts, as the command line
        # frees its run after run_pipeline has returned.
        g = None
        t0 = time.thread_time_ns()
        g = topogrid.extract(cells, ROBOT_RADIUS_PX)
        call = time.thread_time_ns() - t0
        pipe = g._cpu_ns
        calls.append(call)
        pipes.append(pipe)
        ratios.append((call - pipe) / pipe)
    return g, statistics.median(calls), statistics.median(pipes), statistics.median(ratios)


def time_skeletonize(cells, repeats):
    from skimage.morphology import skeletonize

    free = ~(cells > 50)  # topogrid's binarization: occupied above 50, unknown (-1) free
    skel = skeletonize(free)  # warm-up
    walls = []
    for _ in range(repeats):
        t0 = time.thread_time_ns()
        skeletonize(free)
        walls.append(time.thread_time_ns() - t0)
    return int(skel.sum()), statistics.median(walls)


def machine():
    import skimage

    cpu = "unknown CPU"
    try:
        for line in open("/proc/cpuinfo"):
            if line.startswith("model name"):
                cpu = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    commit = subprocess.run(["git", "rev-parse", "--short", "HEAD"], cwd=ROOT, capture_output=True, text=True).stdout.strip()
    load = os.getloadavg()[0]
    return (
        f"commit {commit or '?'}, {cpu}, Python {platform.python_version()}, numpy {np.__version__}, "
        f"scikit-image {skimage.__version__}, load average {load:.1f} at the start"
    )


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--repeats", type=int, default=21)
    ap.add_argument("--write-doc", action="store_true")
    args = ap.parse_args()

    header = ["grid", "pixels", "pipeline_ms", "call_ms", "overhead_pct", "skeletonize_ms",
              "skeletonize_per_extract", "skimage_skeleton_px", "topogrid_skeleton_px", "vertices", "edges"]
    rows = []
    about = machine()
    for name, cells in grids():
        g, call, pipe, ratio = time_extract(cells, args.repeats)
        skel_px, skel = time_skeletonize(cells, max(3, args.repeats // 3))
        rows.append([name, cells.size, pipe / 1e6, call / 1e6, 100 * ratio, skel / 1e6, skel / call,
                     skel_px, g.counts["kept_pixels"], len(g.vertices), len(g.edges)])
        print(",".join(f"{v:.3f}" if isinstance(v, float) else str(v) for v in rows[-1]), flush=True)

    lines = [
        f"Measured by `bench/python/bench_python.py --repeats {args.repeats}` ({about}).",
        "",
        "Thread CPU time, medians.",
        "",
        "| grid | pixels | C++ pipeline (ms) | Python call (ms) | overhead | skimage skeletonize (ms) "
        "| skeletonize / call | skeleton px: skimage | topogrid (kept) | vertices | edges |",
        "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|",
    ]
    for r in rows:
        lines.append(f"| {r[0]} | {r[1]} | {r[2]:.2f} | {r[3]:.2f} | {r[4]:+.2f} % | {r[5]:.1f} | {r[6]:.2f} "
                     f"| {r[7]} | {r[8]} | {r[9]} | {r[10]} |")
    block = "\n".join(lines)
    print()
    print(block)
    if args.write_doc:
        with open(ROOT / "bench" / "python" / "results.csv", "w", newline="") as f:
            w = csv.writer(f)
            w.writerow(header)
            w.writerows(rows)
        doc = ROOT / "docs" / "benchmarks.md"
        text = doc.read_text()
        if BEGIN in text:
            head, rest = text.split(BEGIN, 1)
            text = head + BEGIN + "\n" + block + "\n" + END + rest.split(END, 1)[1]
        else:
            sys.exit(f"{doc}: no {BEGIN} block")
        doc.write_text(text)


if __name__ == "__main__":
    main()
