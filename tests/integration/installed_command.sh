#!/bin/sh
# The installed `topogrid` command on a map: it runs from the prefix alone and writes a graph.
#   installed_command.sh PREFIX MAP.yaml OUT_DIR
set -eu
prefix=$1 map=$2 out=$3
rm -rf "$out"
mkdir -p "$out"
"$prefix/bin/topogrid" "$map" --robot-radius 0.1 --json "$out/graph.json"
grep -q '"vertices"' "$out/graph.json"
echo "installed topogrid wrote $(wc -c <"$out/graph.json") bytes"
