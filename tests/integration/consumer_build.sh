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
