#!/usr/bin/env python3
"""Writes the footprint table of the firmware images (docs/footprint.md).

usage: footprint.py [--out docs/footprint.md] BUILD_DIR...   (e.g. build/cortex-m0plus ...)
       footprint.py --check-library LIMIT_BYTES ELF [TOOL_PREFIX]   (exit 1 when the library's code
                    is larger; TOOL_PREFIX of nm, default arm-none-eabi-)

Run after `ctest --test-dir BUILD_DIR` for each: the stack depth (stack painting) and the
instruction counts come from the QEMU logs the target tests leave in tests/target/.

Columns: flash = text + rodata (+ .data's load image); static RAM = data + bss, with the
workspace and the graph pools shown apart (their symbols' sizes); stack = the reserved stack
and the deepest use seen by painting; RAM all told = data + bss + reserved stack.
Instruction counts: QEMU runs with -icount shift=7, i.e. 128 ns of virtual time per guest
instruction, so instructions = ticks * (1e9 / tick_hz) / 128. These are instruction counts,
not cycle counts.
"""
import argparse
import os
import re
import subprocess
import sys

IMAGES = ["fw_int16_300", "fw_int8_128"]
TOOL_PREFIX = {"rv32": "riscv64-unknown-elf-"}


def sections(tool, elf):
    out = subprocess.run([tool + "size", "-A", elf], capture_output=True, text=True, check=True).stdout
    sizes = {}
    for line in out.splitlines():
        parts = line.split()
        if len(parts) >= 2 and parts[0].startswith(".") and parts[1].isdigit():
            sizes[parts[0]] = int(parts[1])
    return sizes


def symbol_size(tool, elf, pattern):
    out = subprocess.run([tool + "nm", "-S", "-C", elf], capture_output=True, text=True, check=True).stdout
    total = 0
    for line in out.splitlines():
        parts = line.split(None, 3)
        if len(parts) == 4 and re.search(pattern, parts[3]):
            total += int(parts[1], 16)
    return total


def library_code(tool, elf):
    """The library's own code and constants in an image, apart from the harness and the test maps:
    the sizes of the symbols whose demangled names hold `topogrid`, by module."""
    out = subprocess.run([tool + "nm", "-S", "-C", elf], capture_output=True, text=True, check=True).stdout
    sizes = {"core": 0, "graph": 0, "c": 0}
    for line in out.splitlines():
        parts = line.split(None, 3)
        if len(parts) < 4 or parts[2] not in "tTrRwWvV" or "topogrid" not in parts[3]:
            continue
        name = parts[3]
        if name.startswith("topogrid_"):
            module = "c"
        elif "graph_detail" in name or "build_graph" in name or "graph_pool" in name or "carve_graph" in name:
            module = "graph"
        else:
            module = "core"
        sizes[module] += int(parts[1], 16)
    return sizes


def library_row(label, tool, elf):
    c = library_code(tool, elf)
    total = c["core"] + c["graph"] + c["c"]
    return f"| {label} | {c['core']} | {c['graph']} | {c['c']} | {total} | {total / 1024:.1f} |"


def parse_log(path):
    """Per case: reached pixels, box pixels, instructions per step; and the stack depth."""
    cases, stack = {}, None
    if not os.path.exists(path):
        return cases, stack
    for line in open(path):
        fields = dict(kv.split("=", 1) for kv in line.split()[2:] if "=" in kv)
        words = line.split()
        if line.startswith("measure stack_bytes="):
            stack = int(line.split("=")[1])
        elif words[0] == "result" and "reached" in fields:
            cases.setdefault(words[1], {})["reached"] = int(fields["reached"])
        elif words[0] == "measure" and "tick_hz" in fields:
            hz = int(fields["tick_hz"])
            c = cases.setdefault(words[1], {})
            c["box"] = int(fields["box_pixels"])
            for step in ("wavefront", "vedm", "edge"):
                c[step] = int(fields[step + "_ticks"]) * 10**9 // hz // 128
            c["hz"] = hz
        elif words[0] == "measure" and "graph_ticks" in fields:
            c = cases.setdefault(words[1], {})
            c["graph"] = int(fields["graph_ticks"]) * 10**9 // c["hz"] // 128
    return cases, stack


# What a build without each of the graph module's optional features cannot do
# (cmake/topogrid_graph_features.cmake); build_graph refuses those parameters with unsupported.
FEATURES = {
    "TOPOGRID_GRAPH_ROBOT_LEAVES": "`leaf_rule::robot`, the default (dead ends and fragments judged by the "
                                   "robot's size, docs/graph.md): only `leaf_rule::paper`",
    "TOPOGRID_GRAPH_MERGE": "`merge_degree2 = true`: no merging of degree-2 chains",
    "TOPOGRID_GRAPH_LOOPS": "`loop_min_chain` other than `graph_no_loops` (the default is 12): every loop "
                            "from a cluster back to itself and every closed ring is pruned, as in the paper",
    "TOPOGRID_GRAPH_EDGE_LIST": "nothing (the same graph): steps 7-9 scan the skeleton's box instead of "
                                "visiting step 6's list of edge pixels, slower on every grid, most on large ones",
}


def graph_instructions(build):
    """Steps 6-10 per case of the int8 image's QEMU log of a build, as 'a / b', or 'n/a'."""
    cases, _ = parse_log(os.path.join(build, "tests", "target", "int8_128.qemu.log"))
    counts = [str(c["graph"]) for c in cases.values() if "graph" in c]
    return " / ".join(counts) if counts else "n/a"


def feature_rows(base, builds):
    """One row per build without some features (OPTIONS=BUILD_DIR, OPTIONS joined by '+'): what it
    cannot do, its library code, the bytes saved against `base` and its steps 6-10 instructions."""
    tool = "arm-none-eabi-"
    base_code = library_code(tool, os.path.join(base, "bin", "fw_int8_128.elf"))
    base_total = sum(base_code.values())
    rows = [f"| none (TOPOGRID_PORTABLE=OFF) | - | {base_total} | - | {graph_instructions(base)} |"]
    for entry in builds:
        options, build = entry.rsplit("=", 1)
        names = options.split("+")
        what = "; ".join(f"`{n}`: {FEATURES[n]}" if len(names) > 1 else FEATURES[n] for n in names)
        label = " + ".join(f"`{n}`" for n in names) if len(names) < len(FEATURES) else \
            "all four (preset `cortex-m0plus-small`)"
        total = sum(library_code(tool, os.path.join(build, "bin", "fw_int8_128.elf")).values())
        rows.append(f"| {label} | {what if len(names) == 1 else 'all of the above'} | {total} | "
                    f"{base_total - total} | {graph_instructions(build)} |")
    return rows


def check_library(limit, elf, tool):
    """The library's own code in one image against a limit in bytes (target.library_footprint)."""
    c = library_code(tool, elf)
    total = c["core"] + c["graph"] + c["c"]
    print(f"{elf}: library code {total} bytes (core {c['core']}, graph {c['graph']}, C API {c['c']}), "
          f"limit {limit}: {'ok' if total <= limit else 'FAILED'}")
    return 0 if total <= limit else 1


def main():
    if len(sys.argv) in (4, 5) and sys.argv[1] == "--check-library":
        return check_library(int(sys.argv[2]), sys.argv[3], sys.argv[4] if len(sys.argv) == 5 else "arm-none-eabi-")
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--out", default="docs/footprint.md")
    ap.add_argument("--library-only", action="append", default=[], metavar="LABEL=BUILD_DIR",
                    help="another build of a board (e.g. -DTOPOGRID_PORTABLE=OFF) for the library-code table")
    ap.add_argument("--features-base", metavar="BUILD_DIR",
                    help="the cortex-m0plus build with TOPOGRID_PORTABLE=OFF and every graph feature")
    ap.add_argument("--features-off", action="append", default=[], metavar="OPTION[+OPTION...]=BUILD_DIR",
                    help="the same build with those TOPOGRID_GRAPH_* options OFF")
    ap.add_argument("build_dirs", nargs="+")
    args = ap.parse_args()
    features = feature_rows(args.features_base, args.features_off) if args.features_base else []

    size_rows, insn_rows, library_rows = [], [], []
    for build in args.build_dirs:
        preset = os.path.basename(os.path.normpath(build))
        tool = TOOL_PREFIX.get(preset, "arm-none-eabi-")
        for image in IMAGES:
            elf = os.path.join(build, "bin", image + ".elf")
            s = sections(tool, elf)
            text = sum(v for k, v in s.items() if k in (".isr_vector", ".text", ".init_array", ".ARM.exidx"))
            rodata = s.get(".rodata", 0)
            data, bss, stack_reserved = s.get(".data", 0), s.get(".bss", 0), s.get(".stack", 0)
            if image == "fw_int8_128":
                library_rows.append(library_row(f"{preset}, default", tool, elf))
            workspace = symbol_size(tool, elf, r"g_workspace")
            pools = symbol_size(tool, elf, r"g_pools")
            log = os.path.join(build, "tests", "target", image[3:] + ".qemu.log")
            cases, stack_used = parse_log(log)
            size_rows.append(
                f"| {preset} | {image} | {text} | {rodata} | {text + rodata + data} | {data} | {bss} | "
                f"{workspace} | {pools} | {bss - workspace - pools} | {stack_reserved} | "
                f"{stack_used if stack_used is not None else 'n/a'} | {data + bss + stack_reserved} |")
            for name, c in cases.items():
                if "wavefront" not in c:
                    continue
                core = c["wavefront"] + c["vedm"] + c["edge"]
                graph = c.get("graph")
                insn_rows.append(
                    f"| {preset} | {name} | {c['reached']} | {c['wavefront']} | {c['vedm']} | {c['edge']} | "
                    f"{core / c['reached']:.1f} | {core / c['box']:.1f} | "
                    f"{graph if graph is not None else 'n/a'} |")

    for extra in args.library_only:
        label, build = extra.rsplit("=", 1)
        preset = os.path.basename(os.path.normpath(build))
        library_rows.append(library_row(label, TOOL_PREFIX.get(preset, "arm-none-eabi-"),
                                        os.path.join(build, "bin", "fw_int8_128.elf")))

    lines = [
        "# Firmware footprint and instruction counts",
        "",
        "Written by `tests/target/footprint.py`; regenerate with:",
        "",
        "```sh",
        "for p in cortex-m0plus cortex-m4 cortex-m7 rv32 cortex-m0plus-small; do",
        "  cmake --preset $p && cmake --build --preset $p && ctest --test-dir build/$p",
        "done",
        "m0() {  # a cortex-m0plus build with TOPOGRID_PORTABLE=OFF and the given options, its int8 image run",
        "  cmake --preset cortex-m0plus -B build/$1 -DTOPOGRID_PORTABLE=OFF \"${@:2}\" &&",
        "    cmake --build build/$1 --target fw_int8_128 int8_128_reference && ctest --test-dir build/$1 -R 'target.int8_128$'",
        "}",
        "m0 m0-spec",
        "for o in ROBOT_LEAVES MERGE LOOPS EDGE_LIST; do m0 m0-no-$o -DTOPOGRID_GRAPH_$o=OFF; done",
        "python3 tests/target/footprint.py --library-only 'cortex-m0plus, TOPOGRID_PORTABLE=OFF=build/m0-spec' \\",
        "  --library-only 'cortex-m0plus, smallest (preset cortex-m0plus-small)=build/cortex-m0plus-small' \\",
        "  --features-base build/m0-spec \\",
        "  $(for o in ROBOT_LEAVES MERGE LOOPS EDGE_LIST; do echo --features-off TOPOGRID_GRAPH_$o=build/m0-no-$o; done) \\",
        "  --features-off TOPOGRID_GRAPH_ROBOT_LEAVES+TOPOGRID_GRAPH_MERGE+TOPOGRID_GRAPH_LOOPS+TOPOGRID_GRAPH_EDGE_LIST=build/cortex-m0plus-small \\",
        "  build/cortex-m0plus build/cortex-m4 build/cortex-m7 build/rv32",
        "```",
        "",
        "Images (tests/target/CMakeLists.txt): `fw_int16_300` runs two 300x300 crops of real maps in",
        "int16 mode, `fw_int8_128` two 128x128 crops in int8 mode, each through steps 3-5 and, when the",
        "graph module is built, steps 6-10. Boards: cortex-m0plus on mps2-an385, cortex-m4 on",
        "mps2-an386, cortex-m7 on mps2-an500, rv32 on the RISC-V virt machine (QEMU 7.2). MinSizeRel (-Os).",
        "",
        "## Memory (bytes)",
        "",
        "Flash = text + rodata (+ the load image of .data). Static RAM = data + bss; bss includes the",
        "workspace and the graph pools (shown apart) and `other` is the rest of bss. The stack is",
        "reserved by the linker script (`.stack`); `stack used` is the deepest use found by painting",
        "it at reset (includes interrupt frames of the SysTick counter). RAM total = data + bss + stack",
        "reserved; the int8 image is linked with `--defsym=__ram_budget=65536`, so it cannot exceed",
        "64 KiB without the link failing. On rv32 everything is in RAM; the flash columns say what a",
        "flash part would hold.",
        "",
        "| target | image | text | rodata | flash | data | bss | workspace | pools | other bss | stack reserved | stack used | RAM total |",
        "| --- | --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |",
        *size_rows,
        "",
        "## The library's own code (bytes)",
        "",
        "The symbols of topogrid in `fw_int8_128` (one cell width, steps 3-10, -Os), apart from the",
        "harness and the test maps: code and constants of the core (steps 3-5), the graph module",
        "(steps 6-10) and the C API. A build holds each step's plain specification and the variants",
        "of the levels it keeps (docs/design.md, \"How the core is organised\"): the portable ones by",
        "default (`TOPOGRID_PORTABLE=ON`: the run-ahead step 4 and step 5 rows, faster on every grid,",
        "most on large ones), the DSP ones on the Cortex-M4/M7. `TOPOGRID_PORTABLE=OFF` keeps only",
        "the specifications where no SIMD variant exists, for the smallest parts.",
        "",
        "| build | core | graph | C API | total | KiB |",
        "| --- | ---: | ---: | ---: | ---: | ---: |",
        *library_rows,
        "",
        "## Leaving features out",
        "",
        "The graph module's optional features are CMake options, each ON by default",
        "(`cmake/topogrid_graph_features.cmake`, `core/graph/src/features.h`). A build with one OFF",
        "leaves its code out of the image, and `build_graph` refuses the parameters that ask for it",
        "with `unsupported` (-11), never with another graph; for every other parameter it builds the",
        "graph a full build builds. Below, each on the Cortex-M0+ with `TOPOGRID_PORTABLE=OFF`: the",
        "library's code in `fw_int8_128` as in the table above, the bytes it saves, and steps 6-10 of",
        "the image's two maps (house_128 / intel_lab_128, instructions) with the parameters such a",
        "build accepts (the image's: the largest component, no merging; the paper's dead ends without",
        "the robot rule, no loop without the loops: then a graph of its own, the host reference's for",
        "the same parameters).",
        "",
        "The preset `cortex-m0plus-small` is the smallest library: the plain specification of every",
        "step (`TOPOGRID_PORTABLE=OFF`) and the paper's graph (every option below OFF). Its ctest",
        "`target.library_footprint` fails when the library's code in `fw_int8_128` is over 16 384",
        "bytes (`TOPOGRID_LIBRARY_LIMIT_BYTES`), and the cortex-m0plus preset's",
        "`target.smallest_footprint` builds it beside itself and runs that check and its int8 image",
        "under QEMU against the host reference, which holds every feature.",
        "",
        "| option OFF | what a build without it cannot do | library code | saved | steps 6-10 |",
        "| --- | --- | ---: | ---: | ---: |",
        *features,
        "",
        "## Instruction counts (QEMU -icount shift=7; instructions, not cycles)",
        "",
        "Per step, for each map: instructions = SysTick (mtime on rv32) ticks x (1e9 / tick rate) / 128.",
        "Per-pixel figures divide steps 3-5 by the reached pixels and by the zone box pixels. DWT",
        "CYCCNT reads 0 under QEMU (not modelled), so no cycle count is given for M4/M7; real cycles",
        'on a Cortex-M4 are roughly 1.1-1.6 times these counts ([design.md](design.md), "Measuring under QEMU").',
        "",
        "| target | map | reached | step 3 | step 4 | step 5 | 3-5 per reached px | 3-5 per box px | steps 6-10 |",
        "| --- | --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: |",
        *insn_rows,
        "",
    ]
    with open(args.out, "w") as f:
        f.write("\n".join(lines))


if __name__ == "__main__":
    sys.exit(main())
