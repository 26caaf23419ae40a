#!/bin/sh
# Configures and builds the consumer project from scratch, then runs its programs.
#   consumer_build.sh SOURCE BUILD [cmake arguments...]
set -eu
src=$1 build=$2
shift 2
rm -rf "$build"
cmake -S "$src" -B "$build" "$@"
cmake --build "$build" -j2
"$build/consumer_cpp"
"$build/consumer_c"
"$build/consumer_example_c" | tail -n 1 | grep -x 'example ok'
if [ -x "$build/consumer_host" ]; then "$build/consumer_host"; fi
