#!/usr/bin/python3
"""Turns the QEMU logs of the firmware images (run-target-bench.sh) into instruction counts per
step and per pixel: a CSV and the target-bench block of docs/benchmarks.md.

  report_target.py CSV_OUT BENCHMARKS_MD TARGET:IMAGE:LOG...

The logs are read by tests/target/footprint.py's parser (ticks of SysTick or mtime under
QEMU -icount shift=7 -> instructions = ticks * (1e9 / tick_hz) / 128). They are instruction
counts, not cycles: QEMU does not model the timing of a core.
"""
import os
import subprocess
import sys

here = os.path.dirname(os.path.abspath(__file__))
sys.dont_write_bytecode = True  # no __pycache__ left in the source tree
sys.path.insert(0, os.path.join(here, ".."))
sys.path.insert(0, os.path.join(here, "..", "..", "tests", "target"))
from footprint import parse_log  # noqa: E402
from report_common import replace_block, table  # noqa: E402

STEPS = ["wavefront", "vedm", "edge", "graph"]


def main():
    if len(sys.argv) < 4:
        sys.exit("usage: report_target.py CSV_OUT BENCHMARKS_MD TARGET:IMAGE:LOG...")
    csv_out, md = sys.argv[1], sys.argv[2]
    rows, md_rows = [], []
    for spec in sys.argv[3:]:
        target, image, log = spec.split(":", 2)
        mode = "int8" if "int8" in image else "int16"
        cases, _ = parse_log(log)
        for name, c in sorted(cases.items()):
            if "wavefront" not in c:
                continue
            counts = [c.get(s) for s in STEPS]
            core = sum(counts[:3])
            whole = core + (counts[3] or 0)
            rows.append([target, mode, name, c["box"], c["reached"]] + ["" if v is None else v for v in counts] +
                        [core, whole])
            md_rows.append([target, mode, name, c["box"], c["reached"]] +
                           ["%.1f" % (v / c["box"]) if v is not None else "n/a" for v in counts] +
                           ["%.1f" % (core / c["box"]), "%.1f" % (whole / c["box"])])
    os.makedirs(os.path.dirname(os.path.abspath(csv_out)), exist_ok=True)
    with open(csv_out, "w") as f:
        f.write("target,mode,case,box_pixels,reached,step3_insn,step4_insn,step5_insn,step6_10_insn,"
                "steps3_5_insn,steps3_10_insn\n")
        for r in rows:
            f.write(",".join(str(v) for v in r) + "\n")
    m4 = [r for r in md_rows if r[0] == "cortex-m4"]
    commit = subprocess.run(["git", "-C", here, "rev-parse", "--short", "HEAD"], capture_output=True,
                            text=True).stdout.strip() or "unknown"
    lines = ["Instructions (not cycles) per pixel of the zone box, counted by QEMU 7.2 with "
             "`-icount shift=7,align=off,sleep=off` from the SysTick (Cortex-M) or mtime (RV32) ticks the "
             "firmware prints around each step. Images from tests/target, MinSizeRel (-Os), D = 5 px; "
             "cortex-m0plus code runs on the mps2-an385 model (a Cortex-M3 running ARMv6-M code), cortex-m4 on "
             "mps2-an386, cortex-m7 on mps2-an500, rv32 on virt. Steps 6-10 keep the largest component and "
             "judge dead ends by the robot (step 5's D), without merging. "
             "Built at commit %s." % commit, ""]
    lines += table(["target", "mode", "case", "box px", "reached", "step 3", "step 4", "step 5", "steps 6-10",
                    "steps 3-5", "steps 3-10"], md_rows)
    if m4:
        lines.append("")
        for mode, goal in (("int16", 400), ("int8", 450)):
            rows = [r for r in m4 if r[1] == mode]
            if rows:
                worst = max(float(r[-1]) for r in rows)
                lines.append("Goal of issue 13, Cortex-M4 %s steps 3-10 under %d instructions per pixel: worst "
                             "case %.1f, %s." % (mode, goal, worst, "met" if worst < goal else "not met"))
        worst = max(float(r[-1]) for r in m4)
        lines.append("Goal of issue 6, within 100 instructions per pixel on Cortex-M4 (steps 3-10): "
                     "worst case %.1f, %s." % (worst, "met" if worst <= 100 else "not met"))
    replace_block(md, "target-bench", lines)
    return 0


if __name__ == "__main__":
    sys.exit(main())
