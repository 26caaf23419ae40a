#!/usr/bin/env bash
# The whole `topogrid` process on the two 4000 x 4000 maps of make-big-maps.py (a bundled map
# scaled up, and a maze), with JSON output: the median of RUNS runs of user+system CPU seconds,
# wall seconds and peak memory, as /usr/bin/time reports them.
#   bench/host/time-whole-process.sh [TOPOGRID] [RUNS]    (default build/host/bin/topogrid, 5)
# Extra topogrid options go in TOPOGRID_ARGS (default "--robot-radius 5").
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
bin=${1:-$root/build/host/bin/topogrid}
runs=${2:-5}
args=${TOPOGRID_ARGS:---robot-radius 5}
maps=${TOPOGRID_BIG_MAPS:-$root/build/big-maps}
[[ -f $maps/maze-4000.pgm && -f $maps/real-4000.pgm ]] || /usr/bin/python3 "$root/bench/host/make-big-maps.py" "$maps"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
median() { sort -g | awk '{v[NR] = $1} END {print v[int((NR + 1) / 2)]}'; }
for map in real maze; do
  : >"$tmp/times"
  for ((i = 0; i < runs; ++i)); do
    # shellcheck disable=SC2086
    /usr/bin/time -f '%U %S %e %M' -a -o "$tmp/times" "$bin" "$maps/$map-4000.pgm" $args --json "$tmp/g.json" 2>/dev/null
  done
  printf '%s-4000  cpu %s s  wall %s s  peak %s MiB  (median of %d)\n' "$map" \
    "$(awk '{print $1 + $2}' "$tmp/times" | median)" "$(awk '{print $3}' "$tmp/times" | median)" \
    "$(awk '{print int($4 / 1024)}' "$tmp/times" | median)" "$runs"
done
