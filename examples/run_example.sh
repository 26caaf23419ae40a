#!/bin/sh
# Runs an example and checks it: exit status 0 within 300 s, an "example ok" line, and, when
# EXPECTED is not "-", the same graph lines (status, skeleton, graph, vertex, edge) as EXPECTED
# (the host build of the same example).
#   run_example.sh LOG EXPECTED COMMAND...
set -u
log=$1 expected=$2
shift 2
timeout 300 "$@" >"$log" 2>&1
rc=$?
cat "$log"
[ "$rc" -eq 0 ] || { echo "FAIL: exit status $rc (124 = timeout)"; exit 1; }
grep -q '^example ok$' "$log" || { echo "FAIL: no 'example ok' line"; exit 1; }
if [ "$expected" != "-" ]; then
  graph_lines() { grep -E '^(status|skeleton|graph|vertex|edge)' "$1"; }
  graph_lines "$expected" >"$log.expected"
  graph_lines "$log" | diff -u "$log.expected" - || { echo "FAIL: differs from $expected"; exit 1; }
  echo "same graph as $expected ($(wc -l <"$log.expected") lines)"
fi
