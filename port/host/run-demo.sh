#!/usr/bin/env bash
# The README's main command: builds the host tools and runs topogrid on a bundled real map
# (the AWS small house, MIT-0), writing the graph JSON and pictures into out/.
set -euo pipefail
cd "$(dirname "$0")/../.."
toolchains/install-deps.sh base
cmake --preset host >/dev/null
cmake --build --preset host --target topogrid
mkdir -p out
map=tests/data/maps/aws_small_house.yaml
build/host/bin/topogrid "$map" --robot-radius 0.2 --json out/aws_small_house.json \
  --svg out/aws_small_house.svg --png out/aws_small_house.png --time "$@"
echo "wrote out/aws_small_house.json, out/aws_small_house.svg, out/aws_small_house.png"
