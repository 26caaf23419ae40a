#!/usr/bin/env bash
# The web page's numbers of docs/benchmarks.md ("The web page"), on this machine:
#   - the module's size: topogrid.wasm and its loader topogrid.js, raw and gzip -9;
#   - opening aws_small_house to its first drawn graph in headless chromium (three times);
#   - the two 4000 x 4000 maps of bench/host/make-big-maps.py, D = 5 px, in the page (one open,
#     three runs; the run in the worker holds the steps and the three writers: JSON, node-link,
#     GraphML) against the native command line writing the same three outputs (three runs before
#     and three after the browser's, so that a drift of the machine shows), and the module under
#     node (bench/web/node_bench.mjs), whose CPU time is comparable with the native one on a
#     machine that other work shares (the page gives wall times only).
#   bench/web/run-web-bench.sh        (needs the wasm and host presets built: tests/run-tests.sh wasm)
set -euo pipefail
cd "$(dirname "$0")/../.."
site=build/wasm/site cli=build/host/bin/topogrid maps=build/big-maps
[[ -f $site/topogrid.wasm && -x $cli ]] || { echo "run-web-bench: build the presets wasm and host first" >&2; exit 1; }
[[ -f $maps/maze-4000.pgm && -f $maps/real-4000.pgm ]] || /usr/bin/python3 bench/host/make-big-maps.py "$maps"

wasm=$(stat -c %s $site/topogrid.wasm) js=$(stat -c %s $site/topogrid.js)
gz() { gzip -9 -c "$1" | wc -c; }
echo "module: topogrid.wasm $wasm B + topogrid.js $js B = $((wasm + js)) B (gzip -9: $(gz $site/topogrid.wasm) + $(gz $site/topogrid.js) B)"

out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
native() {
  for map in real maze; do
    for i in 1 2 3; do
      /usr/bin/time -f "native $map-4000 wall %e s cpu %U+%S s" "$cli" "$maps/$map-4000.pgm" -r 5 -o "$out/g.json" \
        --nodelink "$out/g.nl.json" --graphml "$out/g.graphml" --time 2>&1 |
        awk '/^time (step|writing|origin)/ {sub(/^time /, ""); steps = steps "; " $0} /^native/ {line = $0}
             END {print line steps}'
    done
  done
}
native
for map in real maze; do
  node --no-experimental-fetch bench/web/node_bench.mjs $site/topogrid.js "$maps/$map-4000.pgm" 5
  node --no-experimental-fetch bench/web/node_bench.mjs $site/topogrid.js "$maps/$map-4000.pgm" 5 \
    tests/data/maps/aws_small_house.pgm | grep -E 'warm-up|run 1:'
done
node tests/web/browser_test.mjs --site $site --cli $cli --maps tests/data/maps --npm build/wasm/web/npm \
  --bench $maps/real-4000.pgm --bench $maps/maze-4000.pgm | grep '^bench'
native
