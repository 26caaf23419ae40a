#!/usr/bin/python3
"""Times the peers of topogrid on one grid, each inside this process and without file I/O:
the grid is read (raw int8 cells, as bench_steps --dump-grid writes them) and binarized before
any timing starts. CSV rows on stdout, one per peer:

  grid,width,height,pixels,peer,threads,repeats,median_cpu_ns,median_ns,min_ns

Binarization is topogrid's (OccupancyGrid values: occupied above 50, unknown -1 counted free),
so every peer sees the pixels topogrid sees:
  scipy_edt        scipy.ndimage.distance_transform_edt(free)       exact EDT, float64
  opencv_dt        cv2.distanceTransform(free, DIST_L2, DIST_MASK_PRECISE), one thread
  opencv_dt_mt     the same with OpenCV's default thread count
  skimage_skel     skimage.morphology.skeletonize(free)             a skeleton, no distances
median_cpu_ns is the process's CPU time (all threads); median_ns and min_ns are wall time.

  peers.py RAWFILE WIDTH HEIGHT GRIDNAME [--budget-s S] [--header] [--versions] [--only PEER,...]
"""
import argparse
import statistics
import sys
import time

import numpy as np


def timed(fn, budget_s, min_repeats=3, max_repeats=51):
    t0 = time.perf_counter_ns()
    fn()  # warm-up (first-touch page faults, OpenCV's thread pool), timed to size the repeats
    once = max(time.perf_counter_ns() - t0, 1)
    repeats = int(min(max_repeats, max(min_repeats, budget_s * 1e9 / once)))
    cpu, wall = [], []
    for _ in range(repeats):
        c0, t0 = time.process_time_ns(), time.perf_counter_ns()
        fn()
        wall.append(time.perf_counter_ns() - t0)
        cpu.append(time.process_time_ns() - c0)
    return repeats, statistics.median(cpu), statistics.median(wall), min(wall)


def peers(free):
    import cv2
    from scipy import ndimage
    from skimage.morphology import skeletonize

    free_u8 = free.astype(np.uint8) * 255
    default_threads = cv2.getNumThreads()

    def opencv(threads):
        def run():
            cv2.setNumThreads(threads)
            cv2.distanceTransform(free_u8, cv2.DIST_L2, cv2.DIST_MASK_PRECISE)
        return run

    return [
        ("scipy_edt", 1, lambda: ndimage.distance_transform_edt(free)),
        ("opencv_dt", 1, opencv(1)),
        ("opencv_dt_mt", default_threads, opencv(default_threads)),
        ("skimage_skel", 1, lambda: skeletonize(free)),
    ]


def versions():
    import cv2
    import scipy
    import skimage
    return "numpy %s, scipy %s, opencv %s, scikit-image %s, python %s" % (
        np.__version__, scipy.__version__, cv2.__version__, skimage.__version__, sys.version.split()[0])


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("raw", nargs="?")
    ap.add_argument("width", nargs="?", type=int)
    ap.add_argument("height", nargs="?", type=int)
    ap.add_argument("grid", nargs="?")
    ap.add_argument("--budget-s", type=float, default=1.0)
    ap.add_argument("--header", action="store_true")
    ap.add_argument("--versions", action="store_true")
    ap.add_argument("--only", help="comma-separated peer names (default: all)")
    a = ap.parse_args()
    if a.versions:
        print(versions())
        return 0
    cells = np.fromfile(a.raw, dtype=np.int8)
    if cells.size != a.width * a.height:
        sys.exit("peers.py: %s holds %d cells, not %d x %d" % (a.raw, cells.size, a.width, a.height))
    free = np.ascontiguousarray(cells.reshape(a.height, a.width) <= 50)
    if a.header:
        print("grid,width,height,pixels,peer,threads,repeats,median_cpu_ns,median_ns,min_ns")
    only = set(a.only.split(",")) if a.only else None
    for name, threads, fn in peers(free):
        if only is not None and name not in only:
            continue
        repeats, cpu, wall, best = timed(fn, a.budget_s)
        print("%s,%d,%d,%d,%s,%d,%d,%.0f,%.0f,%.0f" % (a.grid, a.width, a.height, a.width * a.height, name,
                                                       threads, repeats, cpu, wall, best), flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
