#!/usr/bin/env bash
# Builds the libFuzzer targets with clang++ and runs each for a given time.
#
#   tests/fuzz/run-fuzz.sh SECONDS [TARGET ...]      TARGET: core graph readers (default: all)
#
# The targets are compiled here, by clang++ directly on the sources, not by CMake: the normal
# build stays g++ (the toolchain every preset uses) and needs no clang, and the fuzz flags
# (-fsanitize=fuzzer, which brings its own main) touch nothing else. The same fuzz_*.cpp files
# are also built by tests/fuzz/CMakeLists.txt with a replay main, so the regression inputs in
# tests/fuzz/regressions/ run under ctest with any compiler.
#
# Work files go to build/fuzz (FUZZ_DIR overrides): binaries, the corpus (seeded from the
# project's maps by make-seeds.py, plus the committed seeds and regressions), logs, and crash
# inputs (artifacts/TARGET/crash-*). Exit status: 0 when every run ended without a crash or an
# invariant failure, 1 otherwise. Each run's last lines (execs, cov:, ft:) are printed.
set -uo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
seconds=${1:?usage: run-fuzz.sh SECONDS [core graph readers]}
shift
targets=("$@")
[[ ${#targets[@]} -gt 0 ]] || targets=(core graph readers)
out=${FUZZ_DIR:-$root/build/fuzz}
cxx=${FUZZ_CXX:-clang++}
mkdir -p "$out"

flags=(-std=c++17 -g -O1 -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined
       -fno-omit-frame-pointer -DTOPOGRID_VARIANT_PORTABLE=1 -DTOPOGRID_VARIANT_SSE2=1 -DTOPOGRID_VARIANT_AVX2=0 -DTOPOGRID_VARIANT_ARM_DSP=0
       -I"$root/core/skeleton/include" -I"$root/core/skeleton/internal" -I"$root/core/skeleton/src" -I"$root/core/graph/include")
core_src=($(find "$root/core/skeleton/src" -name "*.cpp" ! -name "*_avx2.cpp" ! -name "*_arm_dsp.cpp" | sort))
graph_src=($(find "$root/core/graph/src" -name "*.cpp" | sort))  # scans/ holds the variant files
host_src=("$root"/port/host/src/{file_bytes,numbers,atomic_file,pgm,png,occupancy,map_files,big_buffer}.cpp)

build() {
  local t=$1 bin=$out/fuzz_$1
  case $t in
    core) "$cxx" "${flags[@]}" "$here/fuzz_core.cpp" "${core_src[@]}" -o "$bin" ;;
    graph) "$cxx" "${flags[@]}" -I"$root/tests/graph" -I"$root/tests/support" "$here/fuzz_graph.cpp" "${core_src[@]}" "${graph_src[@]}" -o "$bin" ;;
    readers) "$cxx" "${flags[@]}" -I"$root/port/host/include" -I"$root/port/host/src" "$here/fuzz_readers.cpp" \
               "${host_src[@]}" $(pkg-config --cflags --libs libpng) -lyaml-cpp -o "$bin" ;;
    *) echo "unknown target $t (core graph readers)"; return 2 ;;
  esac
}

python3 "$here/make-seeds.py" "$out/seeds" >/dev/null || { echo "make-seeds.py failed"; exit 1; }
failed=0
for t in "${targets[@]}"; do
  echo "=== fuzz $t: build"
  if ! build "$t" >"$out/build-$t.log" 2>&1; then
    tail -n 30 "$out/build-$t.log"; echo "fuzz $t: build FAILED"; failed=1; continue
  fi
  corpus=$out/corpus/$t
  mkdir -p "$corpus" "$out/artifacts/$t"
  cp -n "$out/seeds/$t"/* "$corpus"/ 2>/dev/null
  for d in "$here/seeds/$t" "$here/regressions/$t"; do [[ -d $d ]] && cp -n "$d"/* "$corpus"/ 2>/dev/null; done
  echo "=== fuzz $t: ${seconds}s"
  log=$out/fuzz-$t.log
  "$out/fuzz_$t" -max_total_time="$seconds" -max_len=8192 -timeout=20 -rss_limit_mb=2048 -print_final_stats=1 \
    -artifact_prefix="$out/artifacts/$t/" "$corpus" >"$log" 2>&1
  rc=$?
  grep -E 'cov: [0-9]+' "$log" | tail -n 1
  grep -E '^(stat::number_of_executed_units|stat::peak_rss_mb|Done)' "$log"
  if [[ $rc -ne 0 ]]; then
    grep -E 'ERROR|invariant failed|runtime error|SUMMARY|Test unit written' "$log" | head -n 20
    echo "fuzz $t: FAILED (rc=$rc, log: $log)"; failed=1
  else
    echo "fuzz $t: ok"
  fi
done
exit $failed
