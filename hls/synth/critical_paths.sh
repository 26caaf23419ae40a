#!/bin/sh
# Summarizes the critical path of each nextpnr run that hls/synth/synth.sh left in
# build-dir/synth: per configuration and seed its delay, how many cells that are not carry
# links it passes (the first one is where it starts, e.g. a RAM's output), how many carry
# chains, and where it starts and ends. Writes build-dir/synth/critical.txt.
#
#   hls/synth/critical_paths.sh [build-dir]
set -eu
root=$(cd "$(dirname "$0")/../.." && pwd)
work=${1:-$root/build/host}/synth
for log in "$work"/*.s[0-9]*.pnr.log; do
  tag=$(basename "$log" .pnr.log)
  start=$(grep -n "Critical path report for clock 'clk" "$log" | tail -1 | cut -d: -f1)
  [ -n "$start" ] || continue
  tail -n +"$start" "$log" | sed 's/^Info: *//' | awk -v tag="$tag" '
    $3 == "Source" { k++; name[k] = $4; if ($4 ~ /COUT$/) { if (!chain) chains++; chain = 1 } else { chain = 0; cells++ } }
    $3 == "Setup" { end = $4; total = $2 }
    /ns logic/ { printf "%s: %s ns, %d cells, %d carry chains: %s -> %s\n", tag, total, cells, chains, name[1], end; exit }' |
    sed 's/_SB_LUT4[^ ]*//g; s/_SB_DFF[^ ]*//g'
done > "$work/critical.txt"
cat "$work/critical.txt"
