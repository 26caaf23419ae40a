#!/usr/bin/env python3
"""Writes the footprint table of the firmware images (docs/footprint.md).

usage: footprint.py [--out docs/footprint.md] BUILD_DIR...   (e.g. build/cortex-m0plus ...)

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


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--out", default="docs/footprint.md")
    ap.add_argument("--library-only", action="append", default=[], metavar="LABEL=BUILD_DIR",
                    help="another build of a board (e.g. -DTOPOGRID_PORTABLE=OFF) for the library-code table")
    ap.add_argument("build_dirs", nargs="+")
    args = ap.parse_args()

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
        "for p in cortex-m0plus cortex-m4 cortex-m7 rv32; do",
        "  cmake --preset $p && cmake --build --preset $p && ctest --test-dir build/$p",
        "done",
        "cmake --preset cortex-m0plus -B build/m0-spec -DTOPOGRID_PORTABLE=OFF && cmake --build build/m0-spec --target fw_int8_128",
        "python3 tests/target/footprint.py --library-only 'cortex-m0plus, TOPOGRID_PORTABLE=OFF=build/m0-spec' \\",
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
    main()
