#!/usr/bin/python3
"""Turns the host benchmark's CSVs (run-host-bench.sh) into the tables of docs/benchmarks.md
(its host-bench block) and the plot docs/img/host-steps.png, a reproduction of the
paper's Figure 4 (time per step against grid pixels, log-log).

  report.py RESULTS_DIR DOCS_DIR

Times are the median thread CPU time of each step (a shared machine: wall time includes the
time the benchmark waited for a core). Ticks per pixel are that CPU time in TSC ticks (times the
TSC rate bench_memory measured): the TSC counts at the nominal clock, so a tick is a proxy for a
cycle, not a cycle; this VM exposes no cycle counter.
"""
import csv
import math
import os
import sys

sys.dont_write_bytecode = True  # no __pycache__ left in the source tree
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
from report_common import replace_block, table  # noqa: E402

SLOPE_RANGE = (300, 4000)
STEPS = ["step1", "step3", "step4", "step5", "step6-10", "total"]
PEERS = ["opencv_dt", "opencv_dt_mt", "scipy_edt", "skimage_skel"]
PEER_TITLES = {"opencv_dt": "OpenCV distanceTransform (1 thread)",
               "opencv_dt_mt": "OpenCV distanceTransform (default threads)",
               "scipy_edt": "scipy distance_transform_edt", "skimage_skel": "scikit-image skeletonize"}

# Bytes each step moves per pixel of the box, int16 mode (6-byte cells: dx, dy, flags; the
# grid: 1 byte). A pass that reads and writes cells counts 6 + 6; neighbour rows are reused
# from cache, so each raster pass costs one sweep of the workspace.
BYTES_MODEL = [
    ("step3", "wavefront", 6 + 1 + 12 + 6 + 1,
     "clear the box (write 6), FIFO: grid (1) + cell read/write (12), seed pass: cell read (6) + grid (1)"),
    ("step3", "all_occupied", 6 + 1 + 12, "clear the box (write 6), one pass: grid (1) + cell read/write (12)"),
    ("step4", "wavefront", 3 * 12, "init, forward, backward passes: each reads and writes the 6-byte cells"),
    ("step5", "wavefront", 12, "one pass: read the cell (6) and write its flags (the line goes back: 6)"),
    # The graph module as measured (up to afba569): seven raster passes; cac6281 made it four.
    ("step6-10", "wavefront", 7 * 6 + 12,
     "7 raster passes reading the flags (a whole 6-byte cell each: they are interleaved), one writing back"),
]


def load(path):
    with open(path) as f:
        return list(csv.DictReader(f))


def ms(ns):
    return "%.3f" % (ns / 1e6) if ns < 1e7 else "%.1f" % (ns / 1e6)


def ratio(a, b):
    return "%.2f" % (a / b) if b > 0 else "-"


def fit_slope(points):
    """Least-squares slope of log(time) over log(pixels)."""
    xs = [math.log(p) for p, _ in points]
    ys = [math.log(t) for _, t in points]
    mx, my = sum(xs) / len(xs), sum(ys) / len(ys)
    sxx = sum((x - mx) ** 2 for x in xs)
    return sum((x - mx) * (y - my) for x, y in zip(xs, ys)) / sxx if sxx > 0 else float("nan")


class results:
    def __init__(self, d):
        self.steps = {(r["grid"], r["mode"], r["step"]): r for r in load(os.path.join(d, "host-steps.csv"))}
        self.peers = {(r["grid"], r["peer"]): r for r in load(os.path.join(d, "host-peers.csv"))}
        self.memory = load(os.path.join(d, "host-memory.csv"))
        self.tsc_per_ns = float(next(r for r in self.memory if r["kind"] == "tsc")["best_GBps"])
        with open(os.path.join(d, "host-machine.txt")) as f:
            self.machine = [line.rstrip("\n") for line in f if line.strip()]
        self.grids = list(dict.fromkeys(g for g, _, _ in self.steps))

    def t(self, grid, mode, step):
        return float(self.steps[(grid, mode, step)]["median_cpu_ns"])

    def row(self, grid, mode="wavefront", step="total"):
        return self.steps[(grid, mode, step)]

    def px(self, grid):
        return float(self.row(grid)["pixels"])

    def ticks_px(self, grid, mode, step="total"):
        return self.t(grid, mode, step) * self.tsc_per_ns / self.px(grid)

    def raw_min_ticks_px(self, grid, mode, step="total"):
        return float(self.row(grid, mode, step)["min_ticks"]) / self.px(grid)

    def peer(self, grid, name):
        r = self.peers.get((grid, name))
        return float(r["median_cpu_ns"]) if r else None

    def synthetic(self):
        sides = sorted(int(g.split(":")[1]) for g in self.grids if g.startswith("synthetic:"))
        return [(s, "synthetic:%d" % s) for s in sides]

    def bandwidth(self, kind, size_bytes):
        rows = [r for r in self.memory if r["kind"] == kind]
        best = min(rows, key=lambda r: abs(math.log(float(r["bytes"]) / size_bytes)))
        return float(best["best_GBps"]), int(best["bytes"])


def steps_table(R, grids, mode, label):
    rows = []
    for name, g in grids:
        r = R.row(g, mode)
        rows.append([name, "%sx%s" % (r["width"], r["height"]), "%.0f%%" % (100.0 * int(r["reached"]) / R.px(g))] +
                    [ms(R.t(g, mode, s)) for s in STEPS] +
                    ["%.1f" % (R.t(g, mode, "total") / R.px(g)), "%.1f" % R.ticks_px(g, mode)])
    return table([label, "size", "reached", "step 1 (opt.)", "step 3" if mode == "wavefront" else "step 3'",
                  "step 4", "step 5", "steps 6-10", "total 2-10", "ns/px", "ticks/px"], rows)


def slopes(R):
    lo, hi = SLOPE_RANGE
    pts = [(s, g) for s, g in R.synthetic() if lo <= s <= hi]
    out = {}
    for mode in ("wavefront", "all_occupied"):
        for step in STEPS:
            out[(mode, step)] = fit_slope([(R.px(g), R.t(g, mode, step)) for _, g in pts])
    for p in PEERS:
        vals = [(R.px(g), R.peer(g, p)) for _, g in pts if R.peer(g, p)]
        if len(vals) >= 2:
            out[("peer", p)] = fit_slope(vals)
    return out, pts


def goals(R, sl):
    lines = []
    both = [g for g in R.grids if R.peer(g, "opencv_dt")]
    met = [g for g in both if R.t(g, "wavefront", "total") <= R.peer(g, "opencv_dt")]
    met3p = [g for g in both if R.t(g, "all_occupied", "total") <= R.peer(g, "opencv_dt")]
    worst = max(both, key=lambda g: R.t(g, "wavefront", "total") / R.peer(g, "opencv_dt"))
    best = min(both, key=lambda g: R.t(g, "wavefront", "total") / R.peer(g, "opencv_dt"))
    lines.append(["whole pipeline (steps 2-10) no slower than OpenCV distanceTransform (1 thread) on the same grid",
                  "%d of %d grids with step 3, %d of %d with step 3'; pipeline / OpenCV from %.2f (%s) to %.2f (%s)" % (
                      len(met), len(both), len(met3p), len(both),
                      R.t(best, "wavefront", "total") / R.peer(best, "opencv_dt"), best,
                      R.t(worst, "wavefront", "total") / R.peer(worst, "opencv_dt"), worst),
                  "yes" if len(met) == len(both) else "no"])
    crops = [g for g in R.grids if g.startswith("crop:") and g.endswith(":300")]
    tpx = sorted((R.ticks_px(g, "wavefront"), g) for g in crops)
    med = tpx[len(tpx) // 2][0]
    lines.append(["300x300 real map within 20 host cycles per pixel (TSC ticks of CPU time as the proxy)",
                  "steps 2-10: median of the 8 crops %.1f ticks/px (from %.1f, %s, to %.1f, %s); fastest raw TSC run of the median crop %.1f" % (
                      med, tpx[0][0], tpx[0][1], tpx[-1][0], tpx[-1][1],
                      R.raw_min_ticks_px(tpx[len(tpx) // 2][1], "wavefront")),
                  "yes" if tpx[-1][0] <= 20 else ("for some crops" if tpx[0][0] <= 20 else "no")])
    s3, s3p = sl[("wavefront", "total")], sl[("all_occupied", "total")]
    lines.append(["near-linear scaling: slope of log(time) over log(pixels) within 1.05, %dx%d to %dx%d" % (
                  SLOPE_RANGE[0], SLOPE_RANGE[0], SLOPE_RANGE[1], SLOPE_RANGE[1]),
                  "total: %.3f with step 3, %.3f with step 3'" % (s3, s3p),
                  "yes" if max(s3, s3p) <= 1.05 else "no"])
    return table(["goal (issue 6)", "measured", "met"], lines)


def roofline(R):
    big = "synthetic:4000" if ("synthetic:4000", "wavefront", "total") in R.steps else R.synthetic()[-1][1]
    small = "synthetic:300"
    dram, dram_bytes = R.bandwidth("copy", 512 << 20)
    cache, cache_bytes = R.bandwidth("copy", 6 * R.px(small))
    rows = []
    total_bytes = {"wavefront": 0, "all_occupied": 0}

    def add(label, mode, step, b, why):
        ns_small, ns_big = R.t(small, mode, step) / R.px(small), R.t(big, mode, step) / R.px(big)
        rows.append([label, b, why, "%.2f" % ns_small, "%.2f" % (b / cache), "%.2f" % ns_big, "%.2f" % (b / dram),
                     "%.0f%%" % (100 * b / dram / ns_big)])

    for step, mode, b, why in BYTES_MODEL:
        for m in ([mode] if step == "step3" else ["wavefront", "all_occupied"]):
            total_bytes[m] += b
        add(step + ("'" if mode == "all_occupied" else ""), mode, step, b, why)
    for m in ("wavefront", "all_occupied"):
        add("total 2-10 (%s)" % ("3" if m == "wavefront" else "3'"), m, "total", total_bytes[m], "sum of the above")
    head = ["Memory bandwidth measured by bench_memory (one thread, memcpy, best of 7, counting bytes read + "
            "written): %.1f GB/s at %d MB (DRAM), %.1f GB/s at %d KB (cache; a %s workspace is %d KB)." % (
                dram, dram_bytes >> 20, cache, cache_bytes >> 10, small, 6 * R.px(small) / 1024),
            "Bound = bytes per pixel / that bandwidth: the time moving the bytes alone would take. The share "
            "is the DRAM bound over the measured time on %s (%d MB of workspace, far beyond the caches)." % (
                big, 6 * R.px(big) / 2 ** 20), ""]
    return head + table(["step", "bytes/px", "what moves", "ns/px " + small, "cache bound ns/px",
                         "ns/px " + big, "DRAM bound ns/px", "share"], rows)


def peers_table(R):
    rows = []
    for g in R.grids:
        if not R.peer(g, "opencv_dt"):
            continue
        v, tot, tot3p = R.t(g, "wavefront", "step4"), R.t(g, "wavefront", "total"), R.t(g, "all_occupied", "total")
        row = [g, "%.0f" % R.px(g), ms(v), ms(tot), ms(tot3p)]
        for p in ["opencv_dt", "scipy_edt", "skimage_skel"]:
            pt = R.peer(g, p)
            row += [ms(pt), ratio(pt, v), ratio(pt, tot)]
        row.insert(8, ms(R.peer(g, "opencv_dt_mt")))
        rows.append(row)
    return table(["grid", "pixels", "topogrid vEDM (step 4)", "topogrid total (3)", "topogrid total (3')",
                  "OpenCV DT 1 thread", "/ vEDM", "/ total", "OpenCV DT default threads",
                  "scipy EDT", "/ vEDM", "/ total", "skimage skeletonize", "/ vEDM", "/ total"], rows)


def plot(R, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    syn = R.synthetic()
    fig, axes = plt.subplots(1, 2, figsize=(11, 4.5), sharey=True)
    names = {"step1": "step 1 (optional)", "step3": "step 3", "step4": "step 4 (vEDM)", "step5": "step 5",
             "step6-10": "steps 6-10", "total": "total (2-10)"}
    for ax, mode, title in ((axes[0], "wavefront", "(a) with step 3 (wavefront)"),
                            (axes[1], "all_occupied", "(b) with step 3' (all occupied pixels seeds)")):
        for s in STEPS:
            label = names[s] if s != "step3" or mode == "wavefront" else "step 3'"
            ax.plot([R.px(g) for _, g in syn], [R.t(g, mode, s) / 1e6 for _, g in syn], marker="o", ms=3,
                    lw=2.2 if s == "total" else 1.2, ls=":" if s == "step1" else "-", label=label)
        for p, style in (("opencv_dt", "k--"), ("scipy_edt", "k-."), ("skimage_skel", "k:")):
            pts = [(R.px(g), R.peer(g, p) / 1e6) for _, g in syn if R.peer(g, p)]
            ax.plot([a for a, _ in pts], [b for _, b in pts], style, lw=0.9, alpha=0.7, label=PEER_TITLES[p])
        maps = [g for g in R.grids if g.startswith("map:")]
        ax.plot([R.px(g) for g in maps], [R.t(g, mode, "total") / 1e6 for g in maps], "rx", label="total, real maps")
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlabel("grid size (pixels)")
        ax.set_title(title, fontsize=10)
        ax.grid(True, which="both", alpha=0.3)
    axes[0].set_ylabel("time (ms, median thread CPU time)")
    axes[1].legend(fontsize=7, loc="upper left")
    fig.suptitle("topogrid on the host: time per step against grid size (cf. the paper's Figure 4)", fontsize=11)
    fig.tight_layout()
    fig.savefig(path, dpi=110)


def block(R):
    sl, pts = slopes(R)
    out = ["### Machine and run", ""]
    out += ["- " + line for line in R.machine]
    out += ["- TSC rate measured: %.4f ticks/ns. Times are median thread CPU times; ticks/px = that time in "
            "TSC ticks per grid pixel (a proxy for cycles: the TSC counts at the nominal clock; no cycle "
            "counter in this VM, so no `perf stat` cycles)." % R.tsc_per_ns, ""]
    out += ["### Goals", ""] + goals(R, sl) + [""]
    out += ["### Synthetic squares, step 3 (wavefront), times in ms", ""]
    out += steps_table(R, [(g.split(":")[1], g) for _, g in R.synthetic()], "wavefront", "side") + [""]
    out += ["### Synthetic squares, step 3' (every occupied pixel a seed), times in ms", ""]
    out += steps_table(R, [(g.split(":")[1], g) for _, g in R.synthetic()], "all_occupied", "side") + [""]
    maps = [(g[4:], g) for g in R.grids if g.startswith("map:")]
    crops = [(g[5:], g) for g in R.grids if g.startswith("crop:")]
    for mode, label in (("wavefront", "step 3"), ("all_occupied", "step 3'")):
        out += ["### Bundled real maps, whole, %s, times in ms" % label, ""] + steps_table(R, maps, mode, "map") + [""]
    for mode, label in (("wavefront", "step 3"), ("all_occupied", "step 3'")):
        out += ["### 300x300 crops of the real maps (around the central free pixel), %s, times in ms" % label, ""]
        out += steps_table(R, crops, mode, "crop") + [""]
    out += ["### Peers on the same grids (ms; ratio = peer time / topogrid time, above 1: topogrid is faster)", ""]
    out += peers_table(R) + [""]
    out += ["### Scaling: slope of log(time) over log(pixels), synthetic %s" % ", ".join(str(s) for s, _ in pts), ""]
    rows = [[m if m != "all_occupied" else "step 3'", s, "%.3f" % v] for (m, s), v in sl.items() if m != "peer"]
    rows += [[PEER_TITLES[s], "", "%.3f" % v] for (m, s), v in sl.items() if m == "peer"]
    out += table(["mode / peer", "step", "slope"], rows) + [""]
    out += ["### Roofline estimate (int16 mode)", ""] + roofline(R) + [""]
    out += ["![time per step against grid size](img/host-steps.png)"]
    return out


def main():
    if len(sys.argv) != 3:
        sys.exit("usage: report.py RESULTS_DIR DOCS_DIR")
    R = results(sys.argv[1])
    docs = sys.argv[2]
    os.makedirs(os.path.join(docs, "img"), exist_ok=True)
    plot(R, os.path.join(docs, "img", "host-steps.png"))
    replace_block(os.path.join(docs, "benchmarks.md"), "host-bench", block(R))
    return 0


if __name__ == "__main__":
    sys.exit(main())
