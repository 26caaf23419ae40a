#!/usr/bin/env bash
# The host benchmark, end to end:
#   1. builds bench_steps and bench_memory (Release) in $TOPOGRID_BENCH_BUILD (build/bench);
#   2. times the pipeline's steps on the 8 bundled maps (whole, and a 300x300 crop of each) and on
#      synthetic squares from 100x100 to 4000x4000 (and 10000x10000 when memory allows), with the
#      wavefront (step 3) and with step 3'; then the peers (peers.py) on the very same cells;
#   3. measures memory bandwidth; writes the CSVs to bench/results/ and, with report.py, the
#      tables of docs/benchmarks.md and the plot docs/img/host-steps.png;
#   4. side by side (side_by_side.py): for 300x300, 1000x1000 and 4000x4000, a real map resampled
#      and the synthetic rooms, the whole `topogrid` process, steps 3-10 in process and OpenCV's
#      distanceTransform (one thread, default threads), as ratios, and the same for the 4000x4000
#      real and maze maps of make-big-maps.py: bench/results/host-side-by-side.csv and its block of
#      docs/benchmarks.md.
# Needs python3-numpy, -scipy, -opencv, -skimage, -matplotlib (Debian packages).
#   bench/host/run-host-bench.sh [--quick]      --quick: sizes up to 1000, short budgets
#   bench/host/run-host-bench.sh --side-by-side only part 4 (a few minutes): rerun it after any
#                                                change to the host program or the core
set -euo pipefail

root=$(cd "$(dirname "$0")/../.." && pwd)
build=${TOPOGRID_BENCH_BUILD:-$root/build/bench}
out=${TOPOGRID_BENCH_OUT:-$root/bench/results}
docs=${TOPOGRID_BENCH_DOCS:-$root/docs}
quick=0
side_only=0
# The Debian interpreter: the peers and matplotlib are Debian packages (a python3 earlier on PATH,
# such as a pyenv shim, would not see them).
python=${TOPOGRID_BENCH_PYTHON:-/usr/bin/python3}
[[ ${1:-} == --quick ]] && quick=1
[[ ${1:-} == --side-by-side ]] && side_only=1

sizes=(100 200 300 500 700 1000 1400 2000 2800 4000)
budget_ms=1000
if ((quick)); then
  sizes=(100 300 1000)
  budget_ms=200
fi
# 10000 x 10000: 600 MB of workspace, 300 MB of grids, and about 2 GB for scipy's EDT.
avail_kb=$(awk '/MemAvailable/ {print $2}' /proc/meminfo)
if ((!quick && avail_kb > 4 * 1024 * 1024)); then sizes+=(10000); fi
maps=(aws_small_house tb3_world nav2_depot nav2_warehouse intel_lab aces3_austin mit_csail willow_garage)

"$root/toolchains/install-deps.sh" base bench
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release -DTOPOGRID_BUILD_TESTS=OFF >/dev/null
cmake --build "$build" -j2 --target bench_steps bench_memory topogrid >/dev/null
steps_bin=$build/bin/bench_steps
mkdir -p "$out"

side_by_side() {
  local sizes=300,1000,4000 big=()
  ((quick)) && sizes=300,1000
  if ((!quick)); then  # the maze and the real map of issue 13's targets, as whole-process inputs
    [[ -f $build/big-maps/maze-4000.pgm ]] || "$python" "$root/bench/host/make-big-maps.py" "$build/big-maps"
    big=(--grid "file:$build/big-maps/real-4000.pgm" --grid "file:$build/big-maps/maze-4000.pgm")
  fi
  "$python" "$root/bench/host/side_by_side.py" --bench-steps "$steps_bin" --topogrid "$build/bin/topogrid" \
    --peers "$root/bench/host/peers.py" --csv "$out/host-side-by-side.csv" --docs "$docs" --sizes "$sizes" "${big[@]}" \
    --rounds "${TOPOGRID_BENCH_ROUNDS:-9}" --commit "$(git -C "$root" rev-parse --short HEAD 2>/dev/null || echo unknown)"
}
if ((side_only)); then
  side_by_side
  echo "bench: wrote $out/host-side-by-side.csv and its block of $docs/benchmarks.md" >&2
  exit 0
fi

tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

{
  echo "date: $(date -u +%Y-%m-%dT%H:%MZ)"
  echo "commit: $(git -C "$root" rev-parse --short HEAD 2>/dev/null || echo unknown)"
  changed=$(git -C "$root" status --short -- core 2>/dev/null | awk '{print $2}' | tr '\n' ' ')
  echo "core/ in the working tree: ${changed:-as committed}"
  echo "cpu: $(lscpu | sed -n 's/^Model name: *//p'), $(nproc) cores, TSC $(grep -qw constant_tsc /proc/cpuinfo && echo constant-rate)"
  echo "memory: $(awk '/MemTotal/ {printf "%.1f GB", $2 / 1048576}' /proc/meminfo)"
  echo "kernel: $(uname -sr)"
  echo "compiler: $(c++ --version | head -1), CMAKE_BUILD_TYPE=Release"
  echo "peers: $("$python" "$root/bench/host/peers.py" --versions)"
  echo "load average at start: $(cut -d' ' -f1-3 /proc/loadavg)"
} >"$tmp/machine.txt"

grids=()
for m in "${maps[@]}"; do grids+=("map:$m" "crop:$m:300"); done
for s in "${sizes[@]}"; do grids+=("synthetic:$s"); done

header=--header
peers_header=--header
for g in "${grids[@]}"; do
  echo "bench: $g" >&2
  repeats=()
  [[ $g == synthetic:10000 ]] && repeats=(--repeats 3)
  raw=$tmp/grid.raw
  for mode in "" --all-occupied; do
    # shellcheck disable=SC2086
    "$steps_bin" "$g" $mode --budget-ms "$budget_ms" "${repeats[@]}" $header --dump-grid "$raw" >>"$tmp/steps.csv"
    header=
  done
  read -r w h < <(grep "^$g," "$tmp/steps.csv" | head -1 | cut -d, -f2,3 | tr , ' ')
  "$python" "$root/bench/host/peers.py" "$raw" "$w" "$h" "$g" --budget-s "$(awk -v b="$budget_ms" 'BEGIN { print b / 1000 }')" \
    $peers_header >>"$tmp/peers.csv"
  peers_header=
done
echo "bench: memory bandwidth" >&2
"$build/bin/bench_memory" >"$tmp/memory.csv"
echo "load average at end: $(cut -d' ' -f1-3 /proc/loadavg)" >>"$tmp/machine.txt"

for f in steps peers memory; do mv "$tmp/$f.csv" "$out/host-$f.csv"; done
mv "$tmp/machine.txt" "$out/host-machine.txt"
"$python" "$root/bench/host/report.py" "$out" "$docs"
side_by_side
echo "bench: wrote $out/host-{steps,peers,memory}.csv, $docs/benchmarks.md, $docs/img/host-steps.png" >&2
