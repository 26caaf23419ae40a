#!/usr/bin/env bash
# The target benchmark: builds the firmware images of tests/target (fw_int16_300: two 300x300
# real-map crops in int16 mode; fw_int8_128: two 128x128 crops in int8 mode) for Cortex-M0+,
# M4, M7 and RV32 in $TOPOGRID_BENCH_TARGET_BUILD/<target> (build/bench-target/...), runs each
# under QEMU with -icount shift=7,align=off,sleep=off (the port's command line), and turns the
# SysTick / mtime counts the firmware prints into INSTRUCTION counts (not cycles: QEMU models
# no cycle timing) per step and per pixel: bench/results/target-steps.csv and the target table
# of docs/benchmarks.md.
#   bench/target/run-target-bench.sh [TARGET...]      default: cortex-m0plus cortex-m4 cortex-m7 rv32
set -euo pipefail

root=$(cd "$(dirname "$0")/../.." && pwd)
build_root=${TOPOGRID_BENCH_TARGET_BUILD:-$root/build/bench-target}
out=${TOPOGRID_BENCH_OUT:-$root/bench/results}
docs=${TOPOGRID_BENCH_DOCS:-$root/docs}
python=${TOPOGRID_BENCH_PYTHON:-/usr/bin/python3}
targets=("$@")
((${#targets[@]})) || targets=(cortex-m0plus cortex-m4 cortex-m7 rv32)
images=(fw_int16_300 fw_int8_128)

"$root/toolchains/install-deps.sh" base cross
mkdir -p "$out"
logs=()
for t in "${targets[@]}"; do
  b=$build_root/$t
  echo "bench: building $t" >&2
  # The presets' build type (MinSizeRel, -Os): the numbers are those of the shipped images.
  cmake -S "$root" -B "$b" --toolchain "$root/toolchains/$t.cmake" -DCMAKE_BUILD_TYPE=MinSizeRel \
    -DTOPOGRID_BUILD_TESTS=ON >/dev/null
  cmake --build "$b" -j2 --target "${images[@]}" >/dev/null
  # The command that runs an image, as the port's CMake code wrote it (a ;-separated list).
  qemu=$(sed -n 's/^TOPOGRID_QEMU_COMMAND:INTERNAL=//p' "$b/CMakeCache.txt" | tr ';' ' ')
  for img in "${images[@]}"; do
    log=$b/$img.bench.log
    echo "bench: $t $img: $qemu $b/bin/$img.elf" >&2
    # shellcheck disable=SC2086
    timeout 900 $qemu "$b/bin/$img.elf" >"$log" 2>&1 || { echo "bench: $t $img failed, see $log" >&2; exit 1; }
    logs+=("$t:$img:$log")
  done
done
"$python" "$root/bench/target/report_target.py" "$out/target-steps.csv" "$docs/benchmarks.md" "${logs[@]}"
echo "bench: wrote $out/target-steps.csv and the target table of $docs/benchmarks.md" >&2
