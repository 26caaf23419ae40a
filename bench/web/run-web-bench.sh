#!/usr/bin/env bash
# The web page's numbers of docs/benchmarks.md ("The web page"), on this machine:
#   - the module's size: topogrid.wasm and its loader topogrid.js, raw and gzip -9;
#   - the native command line on the two 4000 x 4000 maps of bench/host/make-big-maps.py, D = 5 px,
#     writing the graph JSON, node-link JSON and GraphML (ROUNDS runs a map before the rest and
#     ROUNDS after, so that a drift of the machine shows in the medians);
#   - the module under node (bench/web/node_bench.mjs): ROUNDS processes that open the map and
#     run it four times, the first run in V8's baseline code, and ROUNDS that warm up first as the
#     page's first worker does;
#   - the page in headless chromium (tests/web/browser_test.mjs --bench): opening aws_small_house
#     to its first drawn graph, then each big map in ROUNDS rounds of fresh pages (opened at once,
#     later runs, a worker that replaces a cancelled run, a page given 3 s);
#   - a summary: medians, and each wasm CPU time against the native command line's median CPU
#     time (user + system), which waiting for a core does not inflate on a shared machine.
#   bench/web/run-web-bench.sh [ROUNDS]     (default 3; needs the presets wasm and host built:
#                                             tests/run-tests.sh wasm)
set -euo pipefail
cd "$(dirname "$0")/../.."
rounds=${1:-3}
site=build/wasm/site cli=build/host/bin/topogrid maps=build/big-maps
[[ -f $site/topogrid.wasm && -x $cli ]] || { echo "run-web-bench: build the presets wasm and host first" >&2; exit 1; }
[[ -f $maps/maze-4000.pgm && -f $maps/real-4000.pgm ]] || /usr/bin/python3 bench/host/make-big-maps.py "$maps"

wasm=$(stat -c %s $site/topogrid.wasm) js=$(stat -c %s $site/topogrid.js)
gz() { gzip -9 -c "$1" | wc -c; }
echo "module: topogrid.wasm $wasm B + topogrid.js $js B = $((wasm + js)) B (gzip -9: $(gz $site/topogrid.wasm) + $(gz $site/topogrid.js) B)"

out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
log=$out/log
native() {
  for map in real maze; do
    for _ in $(seq "$rounds"); do
      /usr/bin/time -f "native $map-4000.pgm cpu %U %S wall %e" "$cli" "$maps/$map-4000.pgm" -r 5 -o "$out/g.json" \
        --nodelink "$out/g.nl.json" --graphml "$out/g.graphml" 2>&1 | grep '^native'
    done
  done
}
node_runs() {
  for map in real maze; do
    for _ in $(seq "$rounds"); do
      node --no-experimental-fetch bench/web/node_bench.mjs $site/topogrid.js "$maps/$map-4000.pgm" 5 | sed 's/^node /node cold /'
      node --no-experimental-fetch bench/web/node_bench.mjs $site/topogrid.js "$maps/$map-4000.pgm" 5 \
        tests/data/maps/aws_small_house.pgm | sed 's/^node /node warmed /'
    done
  done
}
{
  native
  node_runs
  node tests/web/browser_test.mjs --site $site --cli $cli --maps tests/data/maps --npm build/wasm/web/npm \
    --bench $maps/real-4000.pgm --bench $maps/maze-4000.pgm --rounds "$rounds" | grep '^bench'
  native
} | tee "$log"

echo "---- summary (ms, medians; ratio: wasm CPU / native CPU)"
/usr/bin/python3 - "$log" <<'EOF'
import re, statistics, sys
med = statistics.median
native, node, page = {}, {}, {}
for line in open(sys.argv[1]):
    if line.startswith("bench aws_small_house"):
        print(line.strip()[len("bench "):])
    m = re.match(r"native (\S+) cpu ([\d.]+) ([\d.]+) wall ([\d.]+)", line)
    if m:
        native.setdefault(m[1], []).append((1000 * (float(m[2]) + float(m[3])), 1000 * float(m[4])))
    m = re.match(r"node (cold|warmed) (\S+) (open|run \d)\S*: .*cpu (\d+) ms", line)
    if m:
        key = "open" if m[3] == "open" else ("first run" if m[3] == "run 1" else "later runs")
        node.setdefault(m[2], {}).setdefault((m[1], key), []).append(int(m[4]))
    m = re.match(r"bench (\S+) (.+?) \(ms, median and all\): run in the worker \d+ \(([\d, ]+)\); to the drawn graph \d+ "
                 r"\(([\d, ]+)\); worker CPU \d+ \(([\d, ]+)\); renderer CPU \d+ \(([\d, ]+)\)", line)
    if m:
        nums = [[int(x) for x in g.split(", ")] for g in m.groups()[2:]]
        page.setdefault(m[1], {})[m[2]] = nums
for name, runs in native.items():
    cpu = med(r[0] for r in runs)
    print(f"{name}: native CPU {cpu:.0f} (wall {med(r[1] for r in runs):.0f}, {len(runs)} runs)")
    n = node.get(name, {})
    if n:
        open_cpu = med(n[("cold", "open")])
        for kind in ("cold", "warmed"):
            for key in ("first run", "later runs"):
                v = n.get((kind, key), [])
                if v:
                    label = {"cold": "no warm-up", "warmed": "after the warm-up"}[kind]
                    print(f"  node, {key} ({label}): open {open_cpu:.0f} + run {med(v):.0f} CPU = ratio "
                          f"{(open_cpu + med(v)) / cpu:.2f} ({len(v)} runs)")
    for kind, (run, drawn, worker, renderer) in page.get(name, {}).items():
        print(f"  page, {kind}: worker thread CPU {med(worker):.0f} = ratio {med(worker) / cpu:.2f}; renderer CPU "
              f"{med(renderer):.0f}; run in the worker {med(run):.0f}, to the drawn graph {med(drawn):.0f} wall "
              f"({len(run)} runs)")
EOF
